// Browser tests of the steadfast 3-D viewer: Debian's chromium driven by
// playwright-core, with every request that is not file: or data: refused and
// recorded. The pages come from scripts/test.d/viewer.sh (SFV_CASE3,
// SFV_CASE1, SFV_REPORT, SFV_PLAN); SFV_SHOTS=DIR also saves the screenshots of docs/img there.
'use strict';
const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const path = require('node:path');
const { launch, open: openPage } = require('./browser');

const ROOT = path.resolve(__dirname, '..');
const CASE3 = process.env.SFV_CASE3 || path.join(ROOT, 'target/viewer-tests/case3.html');
const CASE1 = process.env.SFV_CASE1 || path.join(ROOT, 'target/viewer-tests/case1.html');
const REPORT = process.env.SFV_REPORT || path.join(ROOT, 'target/viewer-tests/report-case3/report.html');
const PLAN = process.env.SFV_PLAN || path.join(ROOT, 'target/viewer-tests/plan-first-cube.html');
const SHOTS = process.env.SFV_SHOTS;

let context, closeBrowser;
before(async () => {
  ({ context, close: closeBrowser } = await launch());
});
after(async () => {
  if (closeBrowser) await closeBrowser();
});

const open = (file) => openPage(context, file);

// Median RGB of a (2r+1)² patch of the WebGL canvas around canvas pixel (x, y).
function patch(page, x, y, r) {
  return page.evaluate(({ x, y, r }) => {
    const src = window.steadfastViewer.canvas;
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const d = g.getImageData(Math.round(x) - r, Math.round(y) - r, 2 * r + 1, 2 * r + 1).data;
    const ch = [[], [], []];
    for (let i = 0; i < d.length; i += 4) for (let k = 0; k < 3; k++) ch[k].push(d[i + k]);
    return ch.map((v) => v.sort((a, b) => a - b)[v.length >> 1]);
  }, { x, y, r });
}

// Standard deviation of the canvas' luminance, every 4th pixel.
function luminanceSpread(page) {
  return page.evaluate(() => {
    const src = window.steadfastViewer.canvas;
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let n = 0, s = 0, s2 = 0;
    for (let i = 0; i < d.length; i += 16) {
      const l = 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2];
      n++; s += l; s2 += l * l;
    }
    return Math.sqrt(Math.max(0, s2 / n - (s / n) * (s / n)));
  });
}

// Where the passive cube's front face (y = 0, facing the default camera) is
// on the canvas: a point left of its centre, clear of the F_R arrow.
async function passiveFacePixel(page) {
  return page.evaluate(() => {
    const v = window.steadfastViewer;
    const i = v.bodies.findIndex((b) => b.system.kind === 'passive');
    const p = v.project(v.bodyPoint(i, [-0.016, -0.0301, 0.006]));
    return { x: p.px, y: p.py, i };
  });
}

test('Case 3 at h = 1 ms: no console errors, no network, a non-blank WebGL canvas', async () => {
  const { page, errors, attempted } = await open(CASE3);
  const size = fs.statSync(CASE3).size;
  assert.ok(size <= 2 * 1024 * 1024, 'page is ' + size + ' bytes');
  const webgl = await page.evaluate(() => !!window.steadfastViewer.canvas.getContext('webgl2'));
  assert.ok(webgl, 'a WebGL2 context');
  const spread = await luminanceSpread(page);
  assert.ok(spread > 8, 'luminance spread ' + spread);
  assert.deepEqual(errors, []);
  assert.deepEqual(attempted, []);
  await page.close();
});

test('Case 3: scrubbing to t = 2 s then t = 8 s turns the passive body from unstable to guaranteed', async () => {
  const { page, errors, attempted } = await open(CASE3);
  const scrub = async (t) => {
    // Through the scrubber itself, as a user would.
    await page.evaluate((t) => {
      const s = document.getElementById('sfv-scrub');
      s.value = String(t);
      s.dispatchEvent(new Event('input', { bubbles: true }));
    }, t);
    return page.evaluate(() => Object.assign({}, window.steadfastViewer.state));
  };
  const at2 = await scrub(2);
  assert.equal(at2.cls, 'unstable');
  assert.equal(at2.frameClass, 'unstable');
  assert.ok(Math.abs(at2.t - 2) < 1e-9 && Math.abs(at2.frameT - 2) < 0.01, JSON.stringify(at2));
  const p2 = await passiveFacePixel(page);
  const c2 = await patch(page, p2.x, p2.y, 3);

  const at8 = await scrub(8);
  assert.equal(at8.cls, 'guaranteed');
  assert.equal(at8.frameClass, 'guaranteed');
  assert.equal(at8.ps, 100);
  const p8 = await passiveFacePixel(page);
  const c8 = await patch(page, p8.x, p8.y, 3);
  if (SHOTS) await page.locator('#sfv-root').screenshot({ path: path.join(SHOTS, 'viewer-case3.png') });

  // Unstable is drawn red, guaranteed green (viewer.js CLASS_COLOUR).
  assert.ok(c2[0] > 1.5 * c2[1] && c2[0] > 100, 'at t = 2 s the passive cube is ' + c2);
  assert.ok(c8[1] > 1.5 * c8[0] && c8[1] > 80, 'at t = 8 s the passive cube is ' + c8);
  assert.deepEqual(errors, []);
  assert.deepEqual(attempted, []);
  await page.close();
});

test('Case 3: the timeline bands are the analysis intervals and playing advances time', async () => {
  const { page, errors } = await open(CASE3);
  const info = await page.evaluate(() => {
    const d = window.steadfastViewer.data;
    const lastUnstable = d.frames.filter((f) => f.class === 'unstable').pop();
    const firstGuaranteed = d.frames.find((f) => f.class === 'guaranteed');
    return { iv: d.report.intervals, tf: d.t_f, frames: d.frames.length, instants: d.report.instants,
      lo: lastUnstable.t, hi: firstGuaranteed.t, h: d.report.h };
  });
  assert.deepEqual(info.iv.map((i) => i.class), ['unstable', 'guaranteed']);
  // The refined boundary lies between the two frames either side of it, one step apart.
  const b = info.iv[0].to;
  assert.ok(info.lo < b && b < info.hi && info.hi - info.lo < 1.5 * info.h, JSON.stringify(info));
  assert.equal(info.instants, 10001);
  assert.ok(info.frames < info.instants);
  await page.evaluate(() => { window.steadfastViewer.setTime(1); document.getElementById('sfv-speed').value = '4'; document.getElementById('sfv-speed').dispatchEvent(new Event('change')); });
  await page.click('#sfv-play');
  await page.waitForFunction(() => window.steadfastViewer.state.t > 1.5, null, { timeout: 10000 });
  await page.click('#sfv-play');
  const s = await page.evaluate(() => window.steadfastViewer.state.playing);
  assert.equal(s, false);
  assert.deepEqual(errors, []);
  await page.close();
});

test('static Case 1: five contact markers, drawn where the contacts are', async () => {
  const { page, errors, attempted } = await open(CASE1);
  const s = await page.evaluate(() => {
    const v = window.steadfastViewer;
    return {
      markers: v.state.contactMarkers,
      at: v.data.contacts.map((c) => v.project(c.position)),
      w: v.canvas.width, h: v.canvas.height,
      witness: v.data.witness && v.data.witness.length,
      region: v.state.regionVertices,
      guaranteed: v.state.guaranteedPieces,
    };
  });
  assert.equal(s.markers, 5);
  assert.equal(s.witness, 5);
  // Case 1's CoM region: a diamond, and no guaranteed piece (docs/regions.md).
  assert.equal(s.region, 4);
  assert.equal(s.guaranteed, 0);
  for (const p of s.at) {
    assert.ok(p.px > 0 && p.px < s.w && p.py > 0 && p.py < s.h, JSON.stringify(p));
    const c = await patch(page, p.px, p.py, 1);
    // A dark marker, seen through the translucent body at worst.
    assert.ok(c[0] + c[1] + c[2] < 3 * 150, 'marker pixel ' + c);
  }
  const spread = await luminanceSpread(page);
  assert.ok(spread > 8, 'luminance spread ' + spread);
  if (SHOTS) await page.locator('#sfv-root').screenshot({ path: path.join(SHOTS, 'viewer-case1.png') });
  assert.deepEqual(errors, []);
  assert.deepEqual(attempted, []);
  await page.close();
});

test('the report of Case 3 embeds a working viewer', async () => {
  const { page, errors, attempted } = await open(REPORT);
  assert.ok(await page.locator('h2', { hasText: 'Intervals' }).count() > 0, 'the report itself');
  const s = await page.evaluate(() => Object.assign({}, window.steadfastViewer.state));
  assert.equal(s.kind, 'motion');
  assert.equal(s.contactMarkers, 4);
  await page.evaluate(() => window.steadfastViewer.setTime(8));
  assert.equal(await page.evaluate(() => window.steadfastViewer.state.cls), 'guaranteed');
  await page.locator('#sfv-canvas').scrollIntoViewIfNeeded();
  const spread = await luminanceSpread(page);
  assert.ok(spread > 8, 'luminance spread ' + spread);
  assert.deepEqual(errors, []);
  assert.deepEqual(attempted, []);
  await page.close();
});

test('a plan ending with a tilt: at its end one cube is drawn on the step top, level', async () => {
  const { page, errors, attempted } = await open(PLAN);
  const s = await page.evaluate(() => {
    const v = window.steadfastViewer;
    v.setTime(v.data.t_f);
    const d = 0.06;
    // Each cube's centre and the lowest of its corners, as drawn now.
    const cubes = v.bodies.map((b, i) => i).filter((i) => {
      const dims = v.data.bodies[i].dims;
      return dims && dims.every((e) => Math.abs(e - d) < 1e-9);
    }).map((i) => {
      const c = v.bodyPoint(i, [0, 0, 0]);
      let low = Infinity;
      for (const x of [-d / 2, d / 2]) for (const y of [-d / 2, d / 2]) for (const z of [-d / 2, d / 2]) {
        low = Math.min(low, v.bodyPoint(i, [x, y, z])[2]);
      }
      return { c, low };
    });
    return { n: v.bodies.length, cubes, state: Object.assign({}, v.state), terrain: v.data.terrain };
  });
  // Four cubes and four links of two sub-links each.
  assert.equal(s.n, 12);
  assert.equal(s.cubes.length, 4);
  // One cube rests on the step top (height d, the step from x = 7d) with its
  // bottom face level; the others are where the lattice plan left them.
  const onTop = s.cubes.filter((q) => Math.abs(q.low - 0.06) < 1e-5 && Math.abs(q.c[2] - 0.09) < 1e-5);
  assert.equal(onTop.length, 1, JSON.stringify(s.cubes));
  assert.ok(onTop[0].c[0] - 0.03 > 0.42, JSON.stringify(onTop[0]));
  // The step drawn is the one it rests on: its top at the cube's bottom,
  // its face at x = 7d, under the whole cube.
  assert.equal(s.terrain.length, 1);
  const [lo, hi] = s.terrain[0];
  assert.ok(Math.abs(hi[2] - onTop[0].low) < 1e-5 && Math.abs(lo[0] - 0.42) < 1e-12, JSON.stringify(s.terrain));
  assert.ok(hi[0] > onTop[0].c[0] + 0.03, JSON.stringify(s.terrain));
  assert.equal(s.state.cls, 'guaranteed');
  const spread = await luminanceSpread(page);
  assert.ok(spread > 8, 'luminance spread ' + spread);
  if (SHOTS) await page.locator('#sfv-root').screenshot({ path: path.join(SHOTS, 'viewer-plan-first-cube.png') });
  assert.deepEqual(errors, []);
  assert.deepEqual(attempted, []);
  await page.close();
});
