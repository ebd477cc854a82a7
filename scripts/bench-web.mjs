// The page's speed in headless Chromium: time to the first drawn frame, then for 50, 200 and
// 1,000 random drones playing at 1x with both panes drawing: frames per second, frame time,
// simulation and drawing time per frame and the simulation's real-time factor (simulated
// seconds per wall-clock second), measured in the page over 5 s after 1 s of warm-up.
// Needs `bash scripts/build.sh` first.
// node scripts/bench-web.mjs [N ...]        (default 50 200 1000; BENCH_SECONDS=5 to change)
import { serveDist, launch } from './chromium.mjs';

const counts = process.argv.slice(2).map(Number).filter((n) => n > 0);
const NS = counts.length ? counts : [50, 200, 1000];
const SECONDS = Number(process.env.BENCH_SECONDS ?? 5);
const WARMUP_MS = 1000;

const { url, close } = await serveDist();
const browser = await launch();
const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
await page.goto(url);
await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
const firstFrame = await page.evaluate(() => window.dffp.lab.firstFrameAt());
console.log(JSON.stringify({ first_frame_ms: Math.round(firstFrame) }));
const rows = [];
for (const n of NS) {
  await page.goto(`${url}?scenario=random&drones=${n}&seed=5&speed=1`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  const r = await page.evaluate(
    async ({ seconds, warmup }) => {
      const lab = window.dffp.lab;
      lab.play();
      await new Promise((r) => setTimeout(r, warmup));
      const perf0 = lab.perf?.() ?? null;
      const f0 = lab.frames(), s0 = lab.time(), t0 = performance.now();
      // Frame times from requestAnimationFrame itself: the longest tells of stalls.
      const gaps = [];
      let last = t0, on = true;
      const tick = (now) => {
        gaps.push(now - last);
        last = now;
        if (on) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
      await new Promise((r) => setTimeout(r, seconds * 1000));
      on = false;
      const wall = (performance.now() - t0) / 1000;
      const frames = lab.frames() - f0;
      const perf1 = lab.perf?.() ?? null;
      gaps.sort((a, b) => a - b);
      const out = {
        fps: frames / wall,
        frame_ms: (wall * 1000) / Math.max(1, frames),
        frame_p95_ms: gaps[Math.floor(gaps.length * 0.95)] ?? null,
        rtf: (lab.time() - s0) / wall,
        done: lab.time() - s0 === 0,
      };
      if (perf0 && perf1) {
        const df = Math.max(1, perf1.frames - perf0.frames);
        out.step_ms = (perf1.stepMs - perf0.stepMs) / df;
        out.draw_ms = (perf1.drawMs - perf0.drawMs) / df;
        out.metrics_ms = (perf1.metricsMs - perf0.metricsMs) / df;
      }
      lab.pause();
      return out;
    },
    { seconds: SECONDS, warmup: WARMUP_MS },
  );
  const row = { drones: n };
  for (const [k, v] of Object.entries(r)) row[k] = typeof v === 'number' ? Number(v.toFixed(k === 'rtf' ? 3 : 1)) : v;
  rows.push(row);
  console.log(JSON.stringify(row));
}
const os = await import('node:os');
console.log(JSON.stringify({ load_average: os.loadavg().map((v) => Number(v.toFixed(2))), cpus: os.cpus().length }));
await browser.close();
close();
