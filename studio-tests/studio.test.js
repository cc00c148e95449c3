// Browser tests of `steadfast studio`'s static mode (docs/studio.md), with
// the harness of support.js. STS_SHOTS=DIR saves the screenshot of docs/img
// there, STS_TIMING=FILE writes the timing figures.
'use strict';
const { test } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const path = require('node:path');
const { spawnSync } = require('node:child_process');
const { env, open, cliCheck, close, median } = require('./support');
const { ROOT, CASE1, BLANK, BIN, SHOTS, TIMING } = env;

test('the page works offline: no request, no console error, a drawn scene and the default box', async () => {
  const { page, errors, attempted } = await open(BLANK);
  const a = await page.evaluate(() => window.studio.answer());
  assert.equal(a.ok, true, JSON.stringify(a.error));
  const s = await page.evaluate(() => window.studio.state());
  assert.equal(s.contacts.length, 4);
  assert.equal(a.report.potential.verdict, 'stable');
  assert.equal(a.support_polygon.length, 4);
  // A non-blank WebGL canvas: the luminance varies.
  const spread = await page.evaluate(() => {
    const src = document.getElementById('sts-canvas');
    const c = document.createElement('canvas'); c.width = src.width; c.height = src.height;
    const g = c.getContext('2d'); g.drawImage(src, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let n = 0, s = 0, s2 = 0;
    for (let i = 0; i < d.length; i += 16) { const l = 0.3 * d[i] + 0.59 * d[i + 1] + 0.11 * d[i + 2]; n++; s += l; s2 += l * l; }
    return Math.sqrt(s2 / n - (s / n) ** 2);
  });
  assert.ok(spread > 5, 'canvas luminance spread ' + spread);
  assert.deepEqual(errors, []);
  assert.deepEqual(attempted, []);
  await page.close();
});

// Where the line y = y0 leaves the region polygon towards +x.
function regionExit(vertices, y0) {
  let x = -Infinity;
  vertices.forEach((v, i) => {
    const [ax, ay] = v.com, [bx, by] = vertices[(i + 1) % vertices.length].com;
    if ((ay - y0) * (by - y0) <= 0 && ay !== by) x = Math.max(x, ax + (y0 - ay) * (bx - ax) / (by - ay));
  });
  return x;
}

test('dragging Case 1\'s centre of mass out across its support edge flips the verdict within 1 mm of the CLI\'s boundary', async () => {
  const { page, errors } = await open(CASE1);
  // From the centre (x = 0.03 m) past the +x support edge (0.06 m), by the
  // mouse on the CoM's sphere (contact P5 lies under it, on the ground), in
  // 0.2 mm steps.
  const start = await page.evaluate(() => { window.studio.resetView(); return window.studio.state().loads.center_of_mass; });
  const from = await page.evaluate((p) => window.studio.screenPoint(p), start);
  const to = await page.evaluate((p) => window.studio.screenPoint([0.07, p[1], p[2]]), start);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  const steps = 200;
  let before = null, afterFlip = null;
  for (let k = 1; k <= steps; k++) {
    await page.mouse.move(from.x + (to.x - from.x) * k / steps, from.y + (to.y - from.y) * k / steps);
    const a = await page.evaluate(() => window.studio.settled());
    const s = await page.evaluate(() => window.studio.state());
    const v = a.report.potential.verdict;
    if (v === 'stable' && !afterFlip) before = { x: s.loads.center_of_mass[0], state: s };
    else if (v === 'unstable' && before && !afterFlip) afterFlip = { x: s.loads.center_of_mass[0], state: s };
  }
  await page.mouse.up();
  assert.ok(before && afterFlip, 'the drag crossed the boundary');
  assert.ok(afterFlip.x > before.x && afterFlip.x - before.x < 1e-3, `flip between x = ${before.x} and ${afterFlip.x}`);
  const end = (await page.evaluate(() => window.studio.state())).loads.center_of_mass;
  assert.ok(Math.abs(end[0] - 0.07) < 3e-3 && Math.abs(end[1] - start[1]) < 1e-3 && end[2] === start[2], 'the drag moved the CoM to ' + end);
  // Undo takes the whole drag back in one step; redo brings it again.
  await page.evaluate(() => window.studio.undo());
  assert.deepEqual((await page.evaluate(() => window.studio.state())).loads.center_of_mass, start);
  await page.evaluate(() => window.studio.redo());
  assert.deepEqual((await page.evaluate(() => window.studio.state())).loads.center_of_mass, end);
  // The CLI on the exports of both sides of the page's flip.
  await page.evaluate((s) => window.studio.setState(s), before.state);
  assert.equal((await cliCheck(page, 'toml')).potential.verdict, 'stable');
  await page.evaluate((s) => window.studio.setState(s), afterFlip.state);
  assert.equal((await cliCheck(page, 'toml')).potential.verdict, 'unstable');
  // The equilibrium region's edge lies between them as well.
  const a = await page.evaluate(() => window.studio.answer());
  const edge = regionExit(a.region.vertices, start[1]);
  assert.ok(edge >= before.x - 1e-9 && edge <= afterFlip.x + 1e-9, `region edge ${edge}, flip in [${before.x}, ${afterFlip.x}]`);
  if (SHOTS) {
    await page.evaluate((s) => window.studio.setState(s), before.state);
    await page.evaluate((c) => window.studio.edit((s) => { s.loads.center_of_mass = c; }), start);
    await page.evaluate(() => window.studio.resetView());
    await page.screenshot({ path: path.join(SHOTS, 'studio-case1.png') });
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('μ just below and just above μ_min flips the verdict at μ_min to 1e-6 (Case 1), as the CLI says', async () => {
  const { page } = await open(CASE1);
  const muMin = (await page.evaluate(() => window.studio.answer())).report.mu_min;
  assert.ok(Math.abs(muMin - 0.2357022606) < 1e-9, 'mu_min ' + muMin);
  for (const [mu, verdict] of [[muMin - 1e-6, 'unstable'], [muMin + 1e-6, 'stable']]) {
    const a = await page.evaluate((m) => window.studio.edit((s) => { s.mu = m; }), mu);
    assert.equal(a.report.potential.verdict, verdict, 'μ = ' + mu);
    assert.equal((await cliCheck(page, 'json')).potential.verdict, verdict, 'CLI at μ = ' + mu);
  }
  await page.close();
});

// A seeded generator (mulberry32), so a failure can be replayed.
function rng(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
function randomScene(r, k) {
  const round = (x) => Math.round(x * 1e4) / 1e4;
  const models = ['pyramid:4', 'pyramid:6', 'pyramid:8', 'outer:4', 'cone'];
  const friction = models[Math.floor(r() * models.length)];
  // The cone's PS is exact up to n_z = 3, so it gets at most 6 contacts.
  const n = 3 + Math.floor(r() * (friction === 'cone' ? 4 : 6));
  const contacts = [];
  for (let i = 0; i < n; i++) {
    const c = { position: [round(r() * 0.2), round(r() * 0.2), 0] };
    if (r() < 0.3) c.mu = round(0.1 + r() * 0.9);
    contacts.push(c);
  }
  const loads = { mass: round(0.5 + 2.5 * r()), center_of_mass: [round(0.02 + r() * 0.16), round(0.02 + r() * 0.16), round(0.02 + r() * 0.1)] };
  if (r() < 0.4) loads.forces = [{ force: [round(r() - 0.5), round(r() - 0.5), round(-r())], point: [round(r() * 0.2), round(r() * 0.2), round(r() * 0.1)] }];
  if (r() < 0.4) loads.moments = [[0, 0, round((r() - 0.5) * 0.2)]];
  return { name: 'random scene ' + k, mu: round(0.1 + r() * 0.9), friction, contacts, loads };
}

test('20 random static scenes: the CLI on the page\'s export gives the page\'s verdict, PS and μ_min', async () => {
  const { page, errors } = await open(BLANK);
  const r = rng(25);
  const seen = new Set();
  for (let k = 0; k < 20; k++) {
    const scene = randomScene(r, k);
    const a = await page.evaluate((s) => window.studio.setState(s), scene);
    assert.equal(a.ok, true, 'scene ' + k + ': ' + JSON.stringify(a.error));
    const cli = await cliCheck(page, k % 2 ? 'json' : 'toml');
    const p = a.report, tag = 'scene ' + k + ' ' + JSON.stringify(scene);
    assert.equal(p.potential.verdict, cli.potential.verdict, tag);
    seen.add(p.potential.verdict);
    assert.ok(close(p.percentage && p.percentage.value, cli.percentage && cli.percentage.value, 1e-9), tag + ': PS ' + JSON.stringify([p.percentage && p.percentage.value, cli.percentage && cli.percentage.value]));
    assert.equal(p.mu_min_status, cli.mu_min_status, tag);
    assert.ok(close(p.mu_min, cli.mu_min, 1e-8), tag + ': mu_min ' + p.mu_min + ' vs ' + cli.mu_min);
    assert.equal(JSON.stringify(p.guaranteed && p.guaranteed.verdict), JSON.stringify(cli.guaranteed && cli.guaranteed.verdict), tag);
  }
  // The scenes are not all of one kind.
  assert.ok(seen.has('stable') && seen.has('unstable'), [...seen].join(','));
  assert.deepEqual(errors, []);
  await page.close();
});

test('undo, redo and the URL fragment give back the states; a bad field is named in the answer', async () => {
  const { page } = await open(CASE1);
  const s0 = await page.evaluate(() => window.studio.state());
  await page.evaluate(() => window.studio.edit((s) => { s.loads.center_of_mass[1] = 0.02; }));
  const s1 = await page.evaluate(() => window.studio.state());
  await page.evaluate(() => window.studio.undo());
  assert.deepEqual(await page.evaluate(() => window.studio.state()), s0);
  await page.evaluate(() => window.studio.redo());
  assert.deepEqual(await page.evaluate(() => window.studio.state()), s1);
  const hash = await page.evaluate(() => location.hash);
  const again = await open(CASE1, hash);
  assert.deepEqual(await again.page.evaluate(() => window.studio.state()), s1);
  await again.page.close();
  const a = await page.evaluate(() => window.studio.edit((s) => { s.contacts[2].mu = -0.5; }));
  assert.equal(a.ok, false);
  assert.equal(a.error.field, 'contacts[2].mu');
  assert.match(await page.textContent('#sts-answer'), /contacts\[2\]\.mu/);
  await assert.rejects(page.evaluate(() => window.studio.export('toml')), /contacts\[2\]\.mu/);
  // The numeric field of the panel edits the state too.
  await page.evaluate(() => window.studio.undo());
  await page.fill('#sts-mu', '0.1');
  await page.press('#sts-mu', 'Enter');
  const b = await page.evaluate(() => window.studio.settled());
  assert.equal((await page.evaluate(() => window.studio.state())).mu, 0.1);
  assert.equal(b.report.potential.verdict, 'unstable');
  await page.close();
});

test('edit → drawn answer: the median time of 40 CoM moves on Case 1, on 10 and on 16 contacts, as edits and as drag frames', async () => {
  const { page } = await open(BLANK);
  const figures = {};
  for (const [label, n, side] of [['case1', 5], ['grid10', 10, [5, 2]], ['grid16', 16, [4, 4]]]) {
    if (n === 5) {
      await page.evaluate((t) => window.studio.open(t, 'case1.toml'), fs.readFileSync(path.join(ROOT, 'scenarios/thesis/case1-torque.toml'), 'utf8'));
    } else {
      const contacts = [];
      for (let i = 0; i < side[0]; i++) for (let j = 0; j < side[1]; j++) contacts.push({ position: [i * 0.03, j * 0.03, 0] });
      const com = [0.015 * (side[0] - 1), 0.015 * (side[1] - 1), 0.05];
      await page.evaluate(([c, m]) => window.studio.setState({ name: 'contacts on a grid', mu: 0.5, friction: 'pyramid:4', contacts: c, loads: { mass: 1, center_of_mass: m } }), [contacts, com]);
    }
    // Edits (each an undo step, drawn at once), then a drag's intermediate
    // frames (drawn at the next animation frame: their wait is the
    // browser's frame clock, headless here).
    for (const how of ['edit', 'dragFrame']) {
      const from = (await page.evaluate(() => window.studio.timings())).length;
      for (let k = 0; k < 40; k++) {
        await page.evaluate(([dx, h]) => window.studio[h]((s) => { s.loads.center_of_mass[0] += dx; }), [k % 2 ? 0.0005 : -0.0005, how]);
      }
      const t = (await page.evaluate(() => window.studio.timings())).slice(from);
      const key = how === 'edit' ? label : label + ' drag';
      figures[key] = { contacts: n, edits: t.length };
      for (const k of ['wait_ms', 'analyze_ms', 'layers_ms', 'draw_ms', 'total_ms']) figures[key]['median_' + k] = median(t.map((x) => x[k]));
      assert.equal(t.length, 40);
    }
  }
  const size = fs.statSync(BLANK).size;
  figures.page_bytes = size;
  console.log('studio timing ' + JSON.stringify(figures));
  if (TIMING) fs.writeFileSync(TIMING, JSON.stringify(figures, null, 2) + '\n');
  assert.ok(size <= 3e6, 'page ' + size + ' bytes');
  await page.close();
});

test('the layers on the ground: the guaranteed pieces are `steadfast region`\'s, and the PS contours are drawn at the levels PS reaches', async () => {
  const { page, errors } = await open(CASE1);
  const file = path.join(ROOT, 'docs/img/regions/case1-mu0.5.toml');
  const region = JSON.parse(spawnSync(BIN, ['region', file, '--what', 'guaranteed,ps', '--grid', '24', '--format', 'json'], { encoding: 'utf8' }).stdout);
  await page.evaluate((t) => window.studio.open(t, 'case1-mu0.5.toml'), fs.readFileSync(file, 'utf8'));
  const a = await page.evaluate(() => window.studio.setLayers({ guaranteed: true, contours: true, grid: 24 }));
  assert.equal(a.layers.ok, true, JSON.stringify(a.layers));
  assert.equal(a.layers.guaranteed.kind, region.guaranteed.kind);
  assert.equal(a.layers.guaranteed.pieces.length, region.guaranteed.pieces.length);
  a.layers.guaranteed.pieces.forEach((q, k) => q.forEach((v, j) => v.forEach((x, c) => assert.ok(Math.abs(x - region.guaranteed.pieces[k][j][c]) < 1e-12))));
  // A level is crossed on the map exactly when some grid value is on each
  // side of it; the page draws a contour then, and none otherwise.
  const vals = region.ps_map.values.filter((x) => x != null);
  for (const c of a.layers.contours) {
    const crossed = vals.some((x) => x >= c.level) && vals.some((x) => x < c.level);
    assert.equal(c.segments.length > 0, crossed, 'level ' + c.level);
  }
  // Case 1 as printed (μ = 0.3): PS below 47 % everywhere, the guaranteed
  // region empty, exactly.
  await page.evaluate((t) => window.studio.open(t, 'case1.toml'), fs.readFileSync(path.join(ROOT, 'scenarios/thesis/case1-torque.toml'), 'utf8'));
  const b = await page.evaluate(() => window.studio.answer());
  assert.equal(b.layers.guaranteed.kind, 'exact');
  assert.equal(b.layers.guaranteed.pieces.length, 0);
  assert.deepEqual(b.layers.contours.map((c) => c.segments.length > 0), [true, false, false, false]);
  await page.evaluate(() => window.studio.setLayers({ contours: false }));
  assert.deepEqual(errors, []);
  await page.close();
});
