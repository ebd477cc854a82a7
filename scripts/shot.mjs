// Screenshots of the built page, one per scenario: node scripts/shot.mjs [outdir]
// (serves www/dist itself on a free loopback port).
import { mkdir } from 'node:fs/promises';
import { serveDist, launch } from './chromium.mjs';

const out = process.argv[2] ?? 'www/screenshots';
const { url, close } = await serveDist();
await mkdir(out, { recursive: true });
const browser = await launch();
const page = await browser.newPage({ viewport: { width: 1400, height: 1050 } });
page.on('console', (m) => console.log('console:', m.type(), m.text()));
page.on('pageerror', (e) => console.log('pageerror:', e.message));
page.on('requestfailed', (r) => console.log('failed:', r.url()));
page.on('response', (r) => { if (r.status() >= 400) console.log('status', r.status(), r.url()); });
for (const [name, t] of [['CR90', 24], ['SD45', 26], ['OD45', 22], ['HO', 25], ['TO', 140], ['3D', 50]]) {
  await page.goto(`${url}?scenario=${name}`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await page.evaluate(async (t) => { const l = window.dffp.lab; while (l.time() < t) l.step(); }, t);
  await page.waitForTimeout(300);
  await page.screenshot({ path: `${out}/${name}.png` });
}
await browser.close();
close();
