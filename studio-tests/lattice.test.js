// Browser tests of `steadfast studio`'s lattice mode (docs/studio.md): the
// 3L3C group of scenarios/planning/3l3c-translate.toml, its moves previewed
// as motions and re-analysed by `steadfast analyze`, a move applied, and the
// planner run in the page against `steadfast plan`; a plan ending with a
// tilt plays it as a URDF motion, from the page and from its export. With
// the harness of support.js; STS_SHOTS=DIR saves the lattice screenshot there.
'use strict';
const { test } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { spawnSync } = require('node:child_process');
const { env, open, cliOn, close } = require('./support');
const { ROOT, BIN, SHOTS } = env;
const LATTICE = process.env.STS_LATTICE || path.join(ROOT, 'target/studio-tests/lattice.html');
const PROBLEM = path.join(ROOT, 'scenarios/planning/3l3c-translate.toml');

function cli(args) {
  const r = spawnSync(BIN, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
  assert.equal(r.status, 0, args.join(' ') + ': ' + r.stderr);
  return JSON.parse(r.stdout);
}

test('each rotation the page offers, previewed, is what `steadfast analyze` finds on its scenario; applying a move gives its group', async () => {
  const { page, errors, attempted } = await open(LATTICE);
  assert.equal(await page.evaluate(() => window.studio.mode()), 'lattice');
  const a = await page.evaluate(() => window.studio.answer());
  assert.equal(a.ok, true, JSON.stringify(a.error));
  assert.equal(a.parts.length, 3 + 2 * 3);
  const rotations = a.moves.map((m, k) => [m, k]).filter(([m]) => m.move.kind === 'rotate');
  assert.ok(rotations.length >= 3, JSON.stringify(a.moves.map((m) => m.label)));
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sts-lattice-'));
  for (const [m, k] of rotations) {
    const motion = await page.evaluate((i) => window.studio.previewMove(i), k);
    const file = path.join(dir, 'move-' + k + '.json');
    fs.writeFileSync(file, JSON.stringify(await page.evaluate(() => window.studio.previewScenario())));
    const c = cli(['analyze', file, '--format', 'json']);
    assert.equal(motion.report.executable, c.executable, m.label);
    assert.equal(m.stability.executable, c.executable, m.label + ': the certification offered');
    assert.deepEqual(motion.report.intervals.map((i) => i.class), c.intervals.map((i) => i.class), m.label);
    motion.report.intervals.forEach((iv, j) => assert.ok(close(iv.to, c.intervals[j].to, 1e-12), m.label));
  }
  fs.rmSync(dir, { recursive: true, force: true });
  if (SHOTS) {
    const k = rotations.find(([m]) => m.stability.executable)[1];
    await page.evaluate((i) => window.studio.previewMove(i), k);
    await page.evaluate(() => window.studio.showFrame(5));
    await page.screenshot({ path: path.join(SHOTS, 'studio-lattice.png') });
  }
  const [m, k] = rotations[0];
  const after = await page.evaluate((i) => window.studio.applyMove(i), k);
  assert.equal(after.ok, true);
  assert.deepEqual((await page.evaluate(() => window.studio.state())).start, m.after);
  const back = await page.evaluate(() => window.studio.undo());
  assert.deepEqual(back.moves.map((x) => x.label), a.moves.map((x) => x.label));
  // A cube moved onto another is refused, naming the field.
  const bad = await page.evaluate(() => window.studio.edit((s) => { s.start.cubes[1] = s.start.cubes[0].slice(); }));
  assert.equal(bad.ok, false);
  assert.match(bad.error.field, /^start/);
  assert.deepEqual(errors, []);
  assert.deepEqual(attempted, []);
  await page.close();
});

test('the planner run in the page finds `steadfast plan`\'s plan, on the page\'s export too, and its rotations play in turn', async () => {
  const { page, errors } = await open(LATTICE);
  const cliPlan = cli(['plan', PROBLEM, '--format', 'json']);
  const exported = await cliOn(page, 'plan', 'toml');
  const { result } = await page.evaluate(() => window.studio.plan());
  for (const p of [cliPlan, exported]) {
    assert.equal(result.outcome, p.outcome);
    assert.equal(result.total_rotations, p.total_rotations);
    assert.equal(result.executable, p.executable);
    assert.deepEqual(result.moves.map((m) => [m.kind, m.link, m.joint, m.turns, m.side, m.end]), p.moves.map((m) => [m.kind, m.link, m.joint, m.turns, m.side, m.end]));
    assert.deepEqual(result.moves.map((m) => m.after), p.moves.map((m) => m.after));
  }
  assert.equal(result.total_rotations, 10);
  assert.equal(await page.evaluate(() => window.studio.mode()), 'motion');
  const moves = await page.evaluate(() => window.studio.moves());
  assert.equal(moves.length, result.moves.filter((m) => m.kind === 'rotate').length);
  const shown = await page.evaluate(() => window.studio.play(40));
  const order = shown.map((f) => f.move).filter((x, k, all) => k === 0 || x !== all[k - 1]);
  assert.deepEqual(order, moves.map((_, k) => k));
  assert.ok(shown.every((f) => f.class !== 'unstable'), 'a certified plan never tips');
  // Back to the group: undo.
  await page.evaluate(() => window.studio.undo());
  assert.equal(await page.evaluate(() => window.studio.mode()), 'lattice');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a plan ending with a tilt plays it as a URDF motion of boxes, as `steadfast analyze` finds it, from the page and from its export', async () => {
  const { page, errors } = await open(LATTICE);
  // The raised pivot of 4l4c-step-first-cube.toml as the start: the plan is
  // the tilt that sets a cube on the step of height d.
  const text = fs.readFileSync(path.join(ROOT, 'scenarios/planning/4l4c-step-first-cube.toml'), 'utf8');
  await page.evaluate((t) => window.studio.open(t, 'first-cube.toml'), text);
  await page.evaluate(() => window.studio.edit((s) => { s.start = s.goal.configuration; }));
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sts-tilt-'));
  const problem = path.join(dir, 'tilt.toml');
  fs.writeFileSync(problem, await page.evaluate(() => window.studio.export('toml')));
  const { result } = await page.evaluate(() => window.studio.plan());
  assert.equal(result.tilt.move.stability.executable, true);
  const moves = await page.evaluate(() => window.studio.moves());
  assert.equal(moves.length, 1);
  assert.match(moves[0].name, /^move 1: tilt: link\d_J1 -30°, link\d_J3 \+30°$/);
  assert.equal(moves[0].urdf.name, moves[0].scenario.robot.urdf);
  const a = await page.evaluate(() => window.studio.answer());
  assert.equal(a.ok, true, JSON.stringify(a.error));
  assert.equal(a.bodies.length, 4 + 2 * 4);
  assert.ok(a.bodies.every((b) => Array.isArray(b.dims)), 'every part drawn as its box');
  // The CLI's export of the same problem: the tilt's files, analysed by
  // `steadfast analyze` and opened in the page as a sequence.
  const out = path.join(dir, 'export');
  const r = spawnSync(BIN, ['plan', problem, '--export', out, '--format', 'json'], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  const names = fs.readdirSync(out).filter((n) => /\.(toml|urdf)$/.test(n)).sort();
  assert.deepEqual(names, ['tilt-move-01.toml', 'tilt-move-01.urdf']);
  const c = cli(['analyze', path.join(out, 'tilt-move-01.toml'), '--format', 'json']);
  assert.equal(a.report.executable, c.executable);
  assert.deepEqual(a.report.intervals.map((i) => i.class), c.intervals.map((i) => i.class));
  const read = (n) => ({ name: n, text: fs.readFileSync(path.join(out, n), 'utf8') });
  // Two copies of the tilt as a sequence, with the URDF they name.
  const again = await page.evaluate((f) => window.studio.openMany(f.files, f.urdfs), { files: [read('tilt-move-01.toml'), { ...read('tilt-move-01.toml'), name: 'tilt-move-02.toml' }], urdfs: [read('tilt-move-01.urdf')] });
  assert.equal(again.ok, true, JSON.stringify(again.error));
  assert.deepEqual(again.report.intervals.map((i) => i.class), c.intervals.map((i) => i.class));
  // Without the URDF file, the sequence is refused, naming the file.
  const refused = await page.evaluate((f) => window.studio.openMany(f).then(() => 'opened', (e) => String(e.message)), [read('tilt-move-01.toml'), { ...read('tilt-move-01.toml'), name: 'tilt-move-02.toml' }]);
  assert.match(refused, /robot\.urdf: open the URDF file tilt-move-01\.urdf/);
  fs.rmSync(dir, { recursive: true, force: true });
  assert.deepEqual(errors, []);
  await page.close();
});
