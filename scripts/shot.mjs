// Screenshots of the built page, per scenario: node scripts/shot.mjs [outdir]
// (serves www/dist itself on a free loopback port). For each guided scenario: the page at its
// first key moment with the inspector open (NAME.png), the law's plots there (NAME-law.png) and
// both panes with their side views (NAME-panes.png); plus the first-visit overlay (intro.png),
// and the whole page at 1366x768, at 1920x1080 in projector mode and in Spanish (page-*.png).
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
page.on('response', (r) => {
  if (r.status() >= 400) console.log('status', r.status(), r.url());
});
await page.goto(url);
await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
await page.waitForTimeout(300);
await page.screenshot({ path: `${out}/intro.png` });
await page.evaluate(() => localStorage.setItem('dffp-intro-seen', '1'));
for (const [name, moment] of [['CR90', 'lobe'], ['SD45', 'lobe'], ['OD45', 'lobe'], ['HO', 'lobe'], ['TO', 'lobe'], ['3D', 'closest-1']]) {
  await page.goto(`${url}?scenario=${name}`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  const tick = await page.evaluate((m) => window.dffp.lab.jump(m), moment);
  console.log(name, moment, 'at', (tick * 0.02).toFixed(2), 's');
  // The result line comes from a worker: wait for it.
  await page.waitForFunction(() => !document.getElementById('result-line').textContent.includes('flying it'), null, { timeout: 20_000 });
  await page.waitForTimeout(300);
  await page.screenshot({ path: `${out}/${name}.png` });
  const law = page.locator('#law');
  await law.scrollIntoViewIfNeeded();
  await law.screenshot({ path: `${out}/${name}-law.png` });
  await page.locator('#panes').screenshot({ path: `${out}/${name}-panes.png` });
}
for (const [tag, w, h, query, projector] of [['1366', 1366, 768, '?scenario=CR90', false], ['1920-projector', 1920, 1080, '?scenario=CR90', true], ['1366-es', 1366, 768, '?scenario=HO&lang=es', false]]) {
  await page.setViewportSize({ width: w, height: h });
  await page.goto(`${url}${query}`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await page.evaluate(() => window.dffp.lab.jump('closest-1'));
  if (projector) {
    // The projector switch sits in the toolbar of either view; a click through the DOM works
    // whichever view the page remembered.
    await page.evaluate(() => document.getElementById('projector')?.click());
    await page.mouse.move(w / 2, h / 2);
  }
  await page.waitForTimeout(800);
  await page.screenshot({ path: `${out}/page-${tag}.png` });
}
// The first view (simple) in English and Spanish, a lesson's question and CR90's closest
// approach in D-FFP, at the
// two screens the page is laid out for.
for (const [w, h] of [[1366, 768], [1920, 1080]]) {
  const ctx = await browser.newContext({ viewport: { width: w, height: h } });
  await ctx.addInitScript(() => localStorage.setItem('dffp-intro-seen', '1'));
  const p = await ctx.newPage();
  p.on('pageerror', (e) => console.log('pageerror:', e.message));
  const ready = () => p.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  await p.goto(url);
  await ready();
  await p.waitForTimeout(800);
  await p.screenshot({ path: `${out}/first-${w}x${h}.png` });
  await p.goto(`${url}?lang=es`);
  await ready();
  await p.waitForTimeout(800);
  await p.screenshot({ path: `${out}/first-es-${w}x${h}.png` });
  await p.goto(`${url}?lesson=head`);
  await ready();
  await p.waitForFunction(async () => (await window.dffp.lesson())?.phase === 'question', null, { timeout: 20_000 });
  await p.screenshot({ path: `${out}/lesson-question-${w}x${h}.png` });
  await p.locator('#lesson button[data-choice]').first().click();
  await p.getByRole('button', { name: 'Go to the moment' }).click();
  await p.waitForTimeout(500);
  await p.screenshot({ path: `${out}/lesson-explained-${w}x${h}.png` });
  await p.goto(`${url}?scenario=CR90`);
  await ready();
  await p.waitForFunction(() => window.dffp.lab.ahead()?.complete === true, null, { timeout: 20_000 });
  await p.evaluate(() => window.dffp.lab.seek(window.dffp.lab.ahead().approaches[1].tick));
  await p.waitForTimeout(300);
  await p.screenshot({ path: `${out}/CR90-closest-${w}x${h}.png` });
  await ctx.close();
}
await browser.close();
close();
