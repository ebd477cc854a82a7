// The page's speed in headless Chromium: time to the first drawn frame, and frames per second
// with 50 drones playing at 1x, measured in the page over 10 s. Needs `npm run build` first.
// node scripts/bench-web.mjs
import { chromium } from '@playwright/test';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join } from 'node:path';

const root = new URL('../www/dist/', import.meta.url).pathname;
const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.wasm': 'application/wasm' };
const server = createServer(async (req, res) => {
  try {
    const p = join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname).replace(/\/$/, '/index.html'));
    const body = await readFile(p);
    res.writeHead(200, { 'content-type': types[extname(p)] ?? 'application/octet-stream' });
    res.end(body);
  } catch { res.writeHead(404); res.end(); }
}).listen(0, '127.0.0.1');
await new Promise((r) => server.on('listening', r));
const url = `http://127.0.0.1:${server.address().port}/`;
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox', '--headless=new', '--disable-gpu', '--disable-dev-shm-usage', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'] });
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
server.close();
