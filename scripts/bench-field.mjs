// The field view's speed in headless Chromium at 1366x768: for each scenario, both panes
// playing at 1x, frames per second and drawing time per frame with the field map off and on,
// over BENCH_SECONDS (5) after 1 s of warm-up; with SHOTS=DIR, a screenshot of each with the
// field on. Needs `bash scripts/build.sh` first.
// node scripts/bench-field.mjs [SCENARIO ...]   (default: the five, CR90 SD45 OD45 HO TO, and RING8;
// random:N for N random drones at seed 5)
import { mkdir } from 'node:fs/promises';
import { serveDist, launch } from './chromium.mjs';

const names = process.argv.slice(2);
const NAMES = names.length ? names : ['CR90', 'SD45', 'OD45', 'HO', 'TO', 'RING8'];
const SECONDS = Number(process.env.BENCH_SECONDS ?? 5);
const SHOTS = process.env.SHOTS;
if (SHOTS) await mkdir(SHOTS, { recursive: true });

const { url, close } = await serveDist();
const browser = await launch();
const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
// The field map's box is in the Advanced view.
await page.addInitScript(() => {
  localStorage.setItem('dffp-intro-seen', '1');
  localStorage.setItem('dffp-advanced', '1');
});
for (const name of NAMES) {
  const row = { scenario: name };
  for (const on of [false, true]) {
    const [scenario, drones] = name.split(':');
    await page.goto(`${url}?scenario=${scenario}${drones ? `&drones=${drones}&seed=5` : ''}&speed=1`);
    await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
    if (on) await page.locator('#show-fieldmap').check();
    const r = await page.evaluate(async (seconds) => {
      const lab = window.dffp.lab;
      lab.play();
      await new Promise((r) => setTimeout(r, 1000));
      const p0 = lab.perf(), f0 = lab.frames(), t0 = performance.now();
      await new Promise((r) => setTimeout(r, seconds * 1000));
      const wall = (performance.now() - t0) / 1000, p1 = lab.perf();
      const frames = lab.frames() - f0, df = Math.max(1, p1.frames - p0.frames);
      lab.pause();
      const map = lab.fieldMap(1);
      return { fps: frames / wall, draw_ms: (p1.drawMs - p0.drawMs) / df, cells: map ? map.nx * map.ny : 0 };
    }, SECONDS);
    const tag = on ? 'on' : 'off';
    row[`fps_${tag}`] = Number(r.fps.toFixed(1));
    row[`draw_ms_${tag}`] = Number(r.draw_ms.toFixed(2));
    if (on) row.cells_per_pane = r.cells;
    if (on && SHOTS) await page.screenshot({ path: `${SHOTS}/field-${name.replace(':', '-')}.png` });
  }
  console.log(JSON.stringify(row));
}
const os = await import('node:os');
console.log(JSON.stringify({ load_average: os.loadavg().map((v) => Number(v.toFixed(2))), cpus: os.cpus().length }));
await browser.close();
close();
