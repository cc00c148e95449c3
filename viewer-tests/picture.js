// A picture of a viewer page for the guide: `node picture.js PAGE.html
// OUT.png [T]` draws the page at time T (s; its last instant by default)
// and saves the viewer's panel. Fails on a console error or a request
// attempted beyond the page itself.
'use strict';
const { launch, open } = require('./browser');

(async () => {
  const [file, out, at] = process.argv.slice(2);
  if (!file || !out) throw new Error('usage: node picture.js PAGE.html OUT.png [T]');
  const { context, close } = await launch();
  try {
    const { page, errors, attempted } = await open(context, file);
    await page.evaluate((t) => {
      const v = window.steadfastViewer;
      v.setTime(t === null ? v.data.t_f : Math.min(t, v.data.t_f));
    }, at === undefined ? null : Number(at));
    await page.locator('#sfv-root').screenshot({ path: out });
    if (errors.length || attempted.length) throw new Error(file + ': ' + JSON.stringify({ errors, attempted }));
  } finally {
    await close();
  }
})().catch((e) => {
  console.error(String(e.message || e));
  process.exit(1);
});
