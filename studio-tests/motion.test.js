// Browser tests of `steadfast studio`'s motion mode (docs/studio.md): thesis
// Case 3 (§6.5) analysed and played in the page, its export re-analysed by
// `steadfast analyze`, and a plan's exported moves played in turn. With the
// harness of support.js; STS_SHOTS=DIR saves the motion screenshot there,
// STS_TIMING=FILE adds the Case 3 timing to the figures.
'use strict';
const { test } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const path = require('node:path');
const { spawnSync } = require('node:child_process');
const { env, open, cliOn, close, median } = require('./support');
const { CASE3, MOVES, BIN, SHOTS, TIMING } = env;

// Case 3's boundary as the thesis' analysis finds it (unstable until then,
// guaranteed after), and `analyze`'s refinement tolerance (s).
const BOUNDARY = 5.90784;
const TOLERANCE = 1e-6;

// The page's motion answer against `steadfast analyze` on its export: the
// same intervals, verdict and per-instant classes and PS.
function sameAnalysis(a, cli, what) {
  assert.equal(a.ok, true, what + ': ' + JSON.stringify(a.error));
  const r = a.report;
  assert.equal(r.executable, cli.executable, what + ': executable');
  assert.equal(r.instants, cli.instants, what + ': instants');
  assert.equal(r.intervals.length, cli.intervals.length, what + ': ' + JSON.stringify([r.intervals, cli.intervals]));
  r.intervals.forEach((iv, k) => {
    assert.equal(iv.class, cli.intervals[k].class, what + ': interval ' + k);
    assert.ok(close(iv.from, cli.intervals[k].from, 1e-12) && close(iv.to, cli.intervals[k].to, 1e-12), what + ': interval ' + k + ' ' + JSON.stringify([iv, cli.intervals[k]]));
  });
  r.steps.forEach((s, k) => {
    assert.equal(s.class, cli.steps[k].class, what + ': instant ' + k);
    assert.ok(close(s.percentage, cli.steps[k].percentage, 1e-9), what + ': PS at instant ' + k);
  });
}

test('Case 3 in the page: the CLI\'s intervals on its export, the boundary at 5.90784 s, and the verdict while playing', async () => {
  const { page, errors, attempted } = await open(CASE3);
  assert.equal(await page.evaluate(() => window.studio.mode()), 'motion');
  let a = await page.evaluate(() => window.studio.answer());
  sameAnalysis(a, await cliOn(page, 'analyze', 'toml'), 'Case 3, h = 2 s');
  const iv = a.report.intervals;
  assert.deepEqual(iv.map((i) => i.class), ['unstable', 'guaranteed']);
  assert.ok(Math.abs(iv[0].to - BOUNDARY) <= TOLERANCE + 5e-6, String(iv[0].to));
  assert.equal(a.report.executable, false);
  // At h = 10 ms (1 001 instants): the same boundary, and playing shows the
  // class flip between the drawn instants that bracket it.
  a = await page.evaluate(() => window.studio.edit((s) => { s.discretisation.h = 0.01; }));
  sameAnalysis(a, await cliOn(page, 'analyze', 'json'), 'Case 3, h = 10 ms');
  assert.equal(a.report.instants, 1001);
  const to = a.report.intervals[0].to;
  assert.ok(Math.abs(to - BOUNDARY) <= TOLERANCE + 5e-6, String(to));
  await page.evaluate(() => window.studio.showFrame(0));
  const shown = await page.evaluate(() => window.studio.play(4));
  assert.ok(shown.length >= 5, 'frames drawn while playing: ' + shown.length);
  const flips = shown.filter((f, k) => k > 0 && f.class !== shown[k - 1].class).map((f) => [shown.indexOf(f) - 1, shown.indexOf(f)]);
  assert.equal(flips.length, 1, JSON.stringify(shown.map((f) => [f.t, f.class])));
  const [before, after] = flips[0].map((k) => shown[k]);
  assert.deepEqual([before.class, after.class], ['unstable', 'guaranteed']);
  assert.ok(before.t <= to && to <= after.t, JSON.stringify([before, to, after]));
  // Each drawn frame's class is the page's answer at that instant, which is
  // the CLI's (checked above): the instant right before the boundary and
  // right after it, drawn by hand.
  const k = a.frames.findIndex((f) => f.t > to);
  const fb = await page.evaluate((i) => window.studio.showFrame(i), k - 1);
  const fa = await page.evaluate((i) => window.studio.showFrame(i), k);
  assert.deepEqual([fb.class, fa.class], ['unstable', 'guaranteed']);
  assert.equal(await page.evaluate(() => window.studio.verdictClass()), 'guaranteed');
  if (SHOTS) {
    await page.evaluate((i) => window.studio.showFrame(i), Math.round(0.45 * a.frames.length));
    await page.screenshot({ path: path.join(SHOTS, 'studio-case3.png') });
  }
  // Re-analysis of the 1 001 instants, edit to drawn answer (μ nudged so
  // that every edit is a new state).
  const times = [];
  for (let k = 1; k <= 9; k++) {
    await page.evaluate((m) => window.studio.edit((s) => { s.mu = m; }), 0.3 + k * 1e-9);
    times.push(await page.evaluate(() => window.studio.timings().slice(-1)[0]));
  }
  const figure = { instants: 1001, median_analyze_ms: median(times.map((t) => t.analyze_ms)), median_total_ms: median(times.map((t) => t.total_ms)) };
  console.log('Case 3 at h = 10 ms, re-analysed:', JSON.stringify(figure));
  if (TIMING && fs.existsSync(TIMING)) {
    const all = JSON.parse(fs.readFileSync(TIMING, 'utf8'));
    all['Case 3, h = 10 ms'] = figure;
    fs.writeFileSync(TIMING, JSON.stringify(all, null, 2) + '\n');
  }
  assert.deepEqual(errors, []);
  assert.deepEqual(attempted, []);
  await page.close();
});

test('a joint\'s quintic edited in the page (q0, qf, t_f, h) re-analyses as the CLI does on the export; undo and the URL fragment give it back', async () => {
  const { page, errors } = await open(CASE3);
  const cases = [
    (s) => { s.motion[0].qf = -Math.PI / 4; },
    (s) => { s.motion[0].t_f = 4; s.discretisation.t_f = 4; s.discretisation.h = 0.05; },
    (s) => { s.motion[0].q0 = -0.3; s.mu = 0.2; s.friction = 'cone'; },
  ];
  for (const [k, f] of cases.entries()) {
    const a = await page.evaluate((src) => window.studio.edit(eval(src)), f.toString());
    sameAnalysis(a, await cliOn(page, 'analyze', k % 2 ? 'json' : 'toml'), 'edit ' + k);
  }
  const s = await page.evaluate(() => window.studio.state());
  const hash = await page.evaluate(() => location.hash);
  const again = await open(CASE3, hash);
  assert.deepEqual(await again.page.evaluate(() => window.studio.state()), s);
  await again.page.close();
  const undone = await page.evaluate(async () => { await window.studio.undo(); await window.studio.undo(); return window.studio.state(); });
  assert.equal(undone.motion[0].qf, -Math.PI / 4);
  assert.equal(undone.motion[0].t_f, 10);
  // A field the engine refuses is named.
  const bad = await page.evaluate(() => window.studio.edit((s) => { s.discretisation.h = -1; }));
  assert.equal(bad.ok, false);
  assert.match(bad.error.field, /discretisation/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a plan\'s exported moves open as a sequence: each move\'s verdict is the CLI\'s, and they play in order', async () => {
  const names = fs.readdirSync(MOVES).filter((n) => n.endsWith('.toml')).sort();
  assert.ok(names.length >= 5, 'moves in ' + MOVES + ': ' + names.length);
  const files = names.map((name) => ({ name, text: fs.readFileSync(path.join(MOVES, name), 'utf8') }));
  const { page, errors } = await open(CASE3);
  await page.evaluate((fs) => window.studio.openMany(fs), files);
  assert.equal((await page.evaluate(() => window.studio.moves())).length, names.length);
  for (let k = 0; k < names.length; k++) {
    const a = await page.evaluate((i) => window.studio.selectMove(i), k);
    const r = spawnSync(BIN, ['analyze', path.join(MOVES, names[k]), '--format', 'json'], { encoding: 'utf8', maxBuffer: 1 << 26 });
    assert.equal(r.status, 0, r.stderr);
    sameAnalysis(a, JSON.parse(r.stdout), names[k]);
    assert.equal(a.report.executable, true, names[k] + ': the planner certified it');
  }
  await page.evaluate(() => window.studio.selectMove(0));
  const shown = await page.evaluate(() => window.studio.play(40));
  const order = shown.map((f) => f.move).filter((m, k, all) => k === 0 || m !== all[k - 1]);
  assert.deepEqual(order, names.map((_, k) => k));
  assert.deepEqual(errors, []);
  await page.close();
});

test('a URDF robot opens with its URDF file: the page\'s answer is `steadfast analyze`\'s, and without the file the field is named', async () => {
  const dir = fs.mkdtempSync(path.join(require('node:os').tmpdir(), 'sts-urdf-'));
  const ARM = process.env.STS_ARM || path.join(env.ROOT, 'target/studio-tests/arm.html');
  const { page, errors } = await open(ARM);
  assert.equal(await page.evaluate(() => window.studio.mode()), 'motion');
  const a = await page.evaluate(() => window.studio.answer());
  assert.equal(a.ok, true, JSON.stringify(a.error));
  // The export beside a copy of the URDF it names, for the CLI to read.
  fs.copyFileSync(path.join(env.ROOT, 'scenarios/urdf/arm/box-arm.urdf'), path.join(dir, 'box-arm.urdf'));
  for (const format of ['toml', 'json']) {
    const file = path.join(dir, 'arm.' + format);
    fs.writeFileSync(file, await page.evaluate((f) => window.studio.export(f), format));
    const r = spawnSync(BIN, ['analyze', file, '--format', 'json'], { encoding: 'utf8', maxBuffer: 1 << 26 });
    assert.equal(r.status, 0, r.stderr);
    sameAnalysis(a, JSON.parse(r.stdout), 'the arm, ' + format);
  }
  const b = await page.evaluate(() => window.studio.edit((s) => { s.motion.elbow.qf = 0.4; }));
  const file = path.join(dir, 'arm-edited.json');
  fs.writeFileSync(file, await page.evaluate(() => window.studio.export('json')));
  const r = spawnSync(BIN, ['analyze', file, '--format', 'json'], { encoding: 'utf8', maxBuffer: 1 << 26 });
  sameAnalysis(b, JSON.parse(r.stdout), 'the arm, elbow edited');
  const none = await page.evaluate(() => window.studio.setUrdf(null));
  assert.equal(none.ok, false);
  assert.equal(none.error.field, 'robot.urdf');
  const back = await page.evaluate((t) => window.studio.setUrdf({ name: 'box-arm.urdf', text: t }), fs.readFileSync(path.join(dir, 'box-arm.urdf'), 'utf8'));
  assert.equal(back.ok, true);
  fs.rmSync(dir, { recursive: true, force: true });
  assert.deepEqual(errors, []);
  await page.close();
});
