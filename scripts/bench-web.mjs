// The page's speed in headless Chromium: time to the first drawn frame, and frames per second
// with 50 drones playing at 1x, measured in the page over 10 s. Needs `npm run build` first.
// node scripts/bench-web.mjs
import { serveDist, launch } from './chromium.mjs';

const { url, close } = await serveDist();
const browser = await launch();
const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
await page.goto(url);
await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
const firstFrame = await page.evaluate(() => window.dffp.lab.firstFrameAt());
await page.evaluate(() => { window.dffp.lab.load('random', { drones: 50, seed: 5 }); window.dffp.lab.play(); });
const fps = await page.evaluate(async () => {
  const f0 = window.dffp.lab.frames(), t0 = performance.now();
  await new Promise((r) => setTimeout(r, 10_000));
  return ((window.dffp.lab.frames() - f0) * 1000) / (performance.now() - t0);
});
console.log(JSON.stringify({ first_frame_ms: Math.round(firstFrame), fps_50_drones_1x: Number(fps.toFixed(1)) }));
await browser.close();
close();
