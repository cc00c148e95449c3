// The harness of the browser tests: Debian's chromium driven by
// playwright-core, one persistent context per test file, pages opened from
// file:// with every other request refused and recorded, and the CLI run on
// the pages' exports. The pages and the CLI binary come from
// scripts/studio.sh (STS_* variables).
'use strict';
const { before, after } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { spawnSync } = require('node:child_process');
const { chromium } = require('playwright-core');

const ROOT = path.resolve(__dirname, '..');
const OUT = path.join(ROOT, 'target/studio-tests');
const env = {
  ROOT,
  CASE1: process.env.STS_CASE1 || path.join(OUT, 'case1.html'),
  BLANK: process.env.STS_BLANK || path.join(OUT, 'blank.html'),
  CASE3: process.env.STS_CASE3 || path.join(OUT, 'case3.html'),
  MOVES: process.env.STS_MOVES || path.join(OUT, 'moves'),
  BIN: process.env.STS_BIN || path.join(ROOT, 'target/debug/steadfast'),
  SHOTS: process.env.STS_SHOTS,
  TIMING: process.env.STS_TIMING,
};

let context, profile, work;
before(async () => {
  profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sts-chromium-'));
  work = fs.mkdtempSync(path.join(os.tmpdir(), 'sts-exports-'));
  context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: ['--headless', '--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
});
after(async () => {
  if (context) await context.close();
  for (const d of [profile, work]) if (d) fs.rmSync(d, { recursive: true, force: true });
});

// Opens a page with the network shut: the page, its console errors and the
// requests it attempted beyond file:, data: and blob:.
async function open(file, hash) {
  assert.ok(fs.existsSync(file), file + ' missing: run scripts/studio.sh');
  const page = await context.newPage();
  const errors = [];
  const attempted = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.route('**', (route) => {
    const url = route.request().url();
    if (/^(file|data|blob):/.test(url)) return route.continue();
    attempted.push(url);
    return route.abort();
  });
  await page.goto('file://' + file + (hash || ''));
  await page.waitForFunction(() => window.studio && window.studio.ready, null, { timeout: 30000 });
  await page.evaluate(() => window.studio.ready);
  return { page, errors, attempted };
}

// The CLI on the page's export (TOML or JSON): `steadfast COMMAND FILE
// --format json`, parsed.
let exported = 0;
async function cliOn(page, command, format) {
  const text = await page.evaluate((f) => window.studio.export(f), format);
  const file = path.join(work, 'scene-' + (exported++) + '.' + format);
  fs.writeFileSync(file, text);
  const r = spawnSync(env.BIN, [command, file, '--format', 'json'], { encoding: 'utf8', maxBuffer: 1 << 28 });
  assert.equal(r.status, 0, command + ' ' + file + ': ' + r.stderr);
  return JSON.parse(r.stdout);
}
const cliCheck = (page, format) => cliOn(page, 'check', format);

const close = (a, b, tol) => (a == null && b == null) || (a != null && b != null && Math.abs(a - b) <= tol * Math.max(1, Math.abs(b)));

function median(xs) {
  const s = xs.slice().sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

module.exports = { env, open, cliOn, cliCheck, close, median };
