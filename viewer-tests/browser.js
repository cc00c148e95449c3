// The headless chromium the viewer's tests and pictures use (Debian's, with
// SwiftShader WebGL), and a page opened with the network shut: every request
// that is not file:, data: or blob: is refused and recorded.
'use strict';
const assert = require('node:assert/strict');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { chromium } = require('playwright-core');

// A persistent context in a fresh profile: { context, close }.
async function launch() {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'sfv-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1100, height: 900 },
    args: ['--headless', '--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  return {
    context,
    close: async () => {
      await context.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

// Opens a viewer page: { page, errors (console), attempted (requests refused) }.
async function open(context, file) {
  assert.ok(fs.existsSync(file), file + ' missing: run scripts/test.d/viewer.sh');
  const page = await context.newPage();
  const errors = [];
  const attempted = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) attempted.push(r.url()); });
  await page.route('**', (route) => {
    const url = route.request().url();
    if (/^(file|data|blob):/.test(url)) return route.continue();
    attempted.push(url);
    return route.abort();
  });
  await page.goto('file://' + file);
  await page.waitForFunction(() => window.steadfastViewer && window.steadfastViewer.state.ready, null, { timeout: 30000 });
  return { page, errors, attempted };
}

module.exports = { launch, open };
