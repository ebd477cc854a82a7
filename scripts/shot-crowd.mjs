// Screenshots of the level of detail, at 1366x768: the page with 1,000 random drones seen whole
// and zoomed in, 10,000 (past the cap, with its warning), and a 5-drone random run at the
// normal zoom, each before (`?lod=off`) and after. node scripts/shot-crowd.mjs [outdir [name ...]]
import { mkdir } from 'node:fs/promises';
import { serveDist, launch } from './chromium.mjs';

const out = process.argv[2] ?? 'www/screenshots';
const only = process.argv.slice(3);
const { url, close } = await serveDist();
await mkdir(out, { recursive: true });
const browser = await launch();
const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
await page.addInitScript(() => {
  localStorage.setItem('dffp-intro-seen', '1');
  localStorage.setItem('dffp-advanced', '1');
});
for (const [name, query, zoom] of [
  ['crowd-1000', 'drones=1000&seed=5', 0],
  ['crowd-1000-zoomed', 'drones=1000&seed=5', 14],
  ['crowd-10000', 'drones=10000&seed=5', 0],
  ['crowd-5', 'drones=5&seed=5', 0],
]) {
  if (only.length && !only.includes(name)) continue;
  for (const lod of ['on', 'off']) {
    await page.goto(`${url}?scenario=random&${query}${lod === 'off' ? '&lod=off' : ''}`);
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true', null, { timeout: 120_000 });
    // A few seconds into the run, paused.
    await page.evaluate(() => window.dffp.lab.seek?.(250) ?? window.dffp.lab.playTo(250));
    const box = await page.locator('.pane[data-pane="1"] canvas.plan-canvas').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    for (let k = 0; k < zoom; k++) await page.mouse.wheel(0, -100);
    await page.waitForTimeout(400);
    await page.screenshot({ path: `${out}/${name}${lod === 'off' ? '-before' : ''}.png` });
    console.log(name, lod, JSON.stringify((await page.evaluate(() => window.dffp.lab.drawn()))[1]));
  }
}
await browser.close();
close();
