// The page's speed in headless Chromium (software rendering), in one run, side by side:
//  1. For 50, 200, 1,000 and 10,000 random drones playing at 1x with both panes and side views
//     drawing, the renderer at the level of detail the screen allows ("lod") and drawing every
//     drone at full detail as it did before ("full", the page's `?lod=off`): frames per second,
//     real-time factor (simulated s per wall-clock s) and the frame split into simulation,
//     drawing (the page's own script) and the rest (Chromium's raster and compositing, the time
//     of a frame outside the page's script), measured over BENCH_SECONDS after 1 s of warm-up.
//  2. A probe of the GPU path: 1,000 and 10,000 discs drawn with the canvas 2-D API against
//     instanced quads in WebGL2 on a bare page of the same size (frames per second).
//  3. The page against the command line on the same work, wall time: `dffp.run` of random 200
//     (through its worker, the messaging included) against `dffp run --json`, the 324-mission
//     sweep with the workers warm against `dffp sweep --json`, and the first call's worker start.
// Needs `bash scripts/build.sh` and `cargo build --release` first.
// node scripts/bench-web.mjs [N ...]   (default 50 200 1000 10000; BENCH_SECONDS=5,
//   BENCH_VIEWPORT=1366x768, BENCH_SKIP=probe,native to leave parts out)
import { execFileSync } from 'node:child_process';
import os from 'node:os';
import { serveDist, launch } from './chromium.mjs';

const counts = process.argv.slice(2).map(Number).filter((n) => n > 0);
const NS = counts.length ? counts : [50, 200, 1000, 10000];
const SECONDS = Number(process.env.BENCH_SECONDS ?? 5);
const [VW, VH] = (process.env.BENCH_VIEWPORT ?? '1366x768').split('x').map(Number);
const SKIP = new Set((process.env.BENCH_SKIP ?? '').split(',').filter(Boolean));
const WARMUP_MS = 1000;
const cli = new URL('../target/release/dffp', import.meta.url).pathname;
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const fix = (v, d = 1) => (typeof v === 'number' && Number.isFinite(v) ? Number(v.toFixed(d)) : v);

const { url, close } = await serveDist();
const browser = await launch();
const page = await browser.newPage({ viewport: { width: VW, height: VH } });
const ready = () => page.waitForFunction(() => document.documentElement.dataset.ready === 'true', null, { timeout: 120_000 });
console.log(`headless Chromium ${browser.version()}, viewport ${VW}x${VH}, ${os.cpus().length} cores, load average ${os.loadavg()[0].toFixed(1)} at the start, ${SECONDS} s per row`);
await page.goto(url);
await ready();
console.log(`first frame ${Math.round(await page.evaluate(() => window.dffp.lab.firstFrameAt()))} ms after navigation (CR90)`);

/** One row: N drones, the renderer `lod` ('on' or 'off'). */
async function measure(n, lod) {
  await page.goto(`${url}?scenario=random&drones=${n}&seed=5&speed=1${lod === 'off' ? '&lod=off' : ''}`);
  await ready();
  return page.evaluate(
    async ({ seconds, warmup }) => {
      const lab = window.dffp.lab;
      // The run flown ahead at a load (for the time line) shares the main thread for its first
      // seconds: it is left to finish (at most 30 s) so that the row measures playing alone.
      const a0 = performance.now();
      for (let last = -1; performance.now() - a0 < 30_000; ) {
        const now = lab.perf().aheadMs;
        if (now === last) break;
        last = now;
        await new Promise((r) => setTimeout(r, 400));
      }
      const ahead = (performance.now() - a0) / 1000;
      const warning = document.getElementById('crowd-warning')?.textContent ?? '';
      lab.play();
      await new Promise((r) => setTimeout(r, warmup));
      const p0 = lab.perf();
      const f0 = lab.frames(), s0 = lab.time(), t0 = performance.now();
      await new Promise((r) => setTimeout(r, seconds * 1000));
      const wall = (performance.now() - t0) / 1000;
      const p1 = lab.perf();
      const frames = lab.frames() - f0;
      const df = Math.max(1, p1.frames - p0.frames);
      const frame = (wall * 1000) / Math.max(1, frames);
      const sim = (p1.stepMs - p0.stepMs) / df, draw = (p1.drawMs - p0.drawMs) / df;
      lab.pause();
      return { ahead, fps: frames / wall, rtf: (lab.time() - s0) / wall, frame, sim, draw, rest: Math.max(0, frame - sim - draw), drawn: lab.drawn?.()[0] ?? null, warning };
    },
    { seconds: SECONDS, warmup: WARMUP_MS },
  );
}

console.log('\n1. Both panes and side views playing at 1x, random scenario, seed 5 (full: `?lod=off`, every drone at full detail as before; lod: the level of detail)');
console.log('drones  renderer    fps    rtf   frame ms   sim ms  draw ms  rest ms   drawn (pane 0)');
const rows = [];
for (const n of NS) {
  for (const lod of ['off', 'on']) {
    const r = await measure(n, lod);
    rows.push({ drones: n, renderer: lod === 'off' ? 'full' : 'lod', ...r });
    const d = r.drawn ? `${r.drawn.drone} ${r.drawn.lobes} lobes, rings ${r.drawn.rings ? 'on' : 'off'}, labels ${r.drawn.labels ? 'on' : 'off'}` : '';
    console.log(
      `${String(n).padStart(6)}  ${(lod === 'off' ? 'full' : 'lod').padEnd(8)} ${r.fps.toFixed(1).padStart(6)} ${r.rtf.toFixed(2).padStart(6)} ${r.frame.toFixed(1).padStart(10)} ${r.sim.toFixed(1).padStart(8)} ${r.draw.toFixed(1).padStart(8)} ${r.rest.toFixed(1).padStart(8)}   ${d}`,
    );
    if (r.warning && lod === 'on') console.log(`        the page says: ${r.warning}`);
  }
}

if (!SKIP.has('probe')) {
  // The GPU probe: the same number of 8 px discs each frame, canvas 2-D against WebGL2
  // instancing, on a blank page of the panes' size, for 3 s each.
  await page.goto(`${url}?scenario=CR90`);
  await ready();
  const probe = await page.evaluate(async () => {
    const W = 660, H = 420, out = {};
    const time = async (draw) => {
      let frames = 0, on = true;
      const t0 = performance.now();
      const tick = () => {
        draw(frames++);
        if (on) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
      await new Promise((r) => setTimeout(r, 3000));
      on = false;
      return (frames * 1000) / (performance.now() - t0);
    };
    for (const n of [1000, 10000]) {
      const xs = Float32Array.from({ length: n }, () => Math.random() * W), ys = Float32Array.from({ length: n }, () => Math.random() * H);
      const c2 = Object.assign(document.createElement('canvas'), { width: W, height: H });
      document.body.append(c2);
      const ctx = c2.getContext('2d', { alpha: false });
      out[`canvas2d_${n}`] = await time((k) => {
        ctx.fillStyle = '#fbfbf8';
        ctx.fillRect(0, 0, W, H);
        ctx.fillStyle = '#0072B2';
        ctx.beginPath();
        for (let i = 0; i < n; i++) {
          const x = (xs[i] + k) % W;
          ctx.moveTo(x + 8, ys[i]);
          ctx.arc(x, ys[i], 8, 0, 2 * Math.PI);
        }
        ctx.fill();
      });
      c2.remove();
      const cg = Object.assign(document.createElement('canvas'), { width: W, height: H });
      document.body.append(cg);
      const gl = cg.getContext('webgl2');
      if (!gl) {
        out[`webgl2_${n}`] = null;
        continue;
      }
      const sh = (type, src) => {
        const s = gl.createShader(type);
        gl.shaderSource(s, src);
        gl.compileShader(s);
        return s;
      };
      const prog = gl.createProgram();
      gl.attachShader(prog, sh(gl.VERTEX_SHADER, `#version 300 es
        in vec2 corner; in vec2 at; uniform vec2 size; uniform float shift; out vec2 uv;
        void main() { uv = corner; vec2 p = vec2(mod(at.x + shift, size.x), at.y) + corner * 8.0;
          gl_Position = vec4(p / size * 2.0 - 1.0, 0.0, 1.0); }`));
      gl.attachShader(prog, sh(gl.FRAGMENT_SHADER, `#version 300 es
        precision mediump float; in vec2 uv; out vec4 o;
        void main() { if (dot(uv, uv) > 1.0) discard; o = vec4(0.0, 0.447, 0.698, 1.0); }`));
      gl.linkProgram(prog);
      gl.useProgram(prog);
      const quad = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, quad);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), gl.STATIC_DRAW);
      const cl = gl.getAttribLocation(prog, 'corner');
      gl.enableVertexAttribArray(cl);
      gl.vertexAttribPointer(cl, 2, gl.FLOAT, false, 0, 0);
      const inst = gl.createBuffer();
      const at = new Float32Array(2 * n);
      for (let i = 0; i < n; i++) {
        at[2 * i] = xs[i];
        at[2 * i + 1] = ys[i];
      }
      gl.bindBuffer(gl.ARRAY_BUFFER, inst);
      gl.bufferData(gl.ARRAY_BUFFER, at, gl.DYNAMIC_DRAW);
      const al = gl.getAttribLocation(prog, 'at');
      gl.enableVertexAttribArray(al);
      gl.vertexAttribPointer(al, 2, gl.FLOAT, false, 0, 0);
      gl.vertexAttribDivisor(al, 1);
      gl.uniform2f(gl.getUniformLocation(prog, 'size'), W, H);
      const shift = gl.getUniformLocation(prog, 'shift');
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      out.webgl_renderer = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
      out[`webgl2_${n}`] = await time((k) => {
        // The positions change every frame, as the drones' do.
        gl.bufferSubData(gl.ARRAY_BUFFER, 0, at);
        gl.clearColor(0.98, 0.98, 0.97, 1);
        gl.clear(gl.COLOR_BUFFER_BIT);
        gl.uniform1f(shift, k);
        gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, n);
      });
      cg.remove();
    }
    return out;
  });
  console.log('\n2. GPU probe, 660x420 px, 8 px discs moving each frame, fps:');
  console.log(`   discs     canvas 2-D   WebGL2 instanced (${probe.webgl_renderer ?? 'no WebGL2'})`);
  for (const n of [1000, 10000]) console.log(`   ${String(n).padStart(6)} ${fix(probe[`canvas2d_${n}`]).toString().padStart(12)} ${String(fix(probe[`webgl2_${n}`])).padStart(12)}`);
}

if (!SKIP.has('native')) {
  const native = (args) => {
    const t0 = process.hrtime.bigint();
    execFileSync(cli, [...args, '--json'], { stdio: ['ignore', 'ignore', 'inherit'], maxBuffer: 1 << 28 });
    return Number(process.hrtime.bigint() - t0) / 1e9;
  };
  // A fresh page: its first call starts the worker.
  await page.goto(url);
  await ready();
  const REQ = { scenario: 'random', drones: 200, seed: 5 };
  const page3 = await page.evaluate(async (req) => {
    const d = window.dffp;
    const timed = async (f) => {
      const t0 = performance.now();
      await f();
      return (performance.now() - t0) / 1000;
    };
    // The worker's start: the first small run on a fresh page less the second.
    const tiny = { scenario: 'CR90' };
    const first = await timed(() => d.run(tiny));
    const again = await timed(() => d.run(tiny));
    const cold = await timed(() => d.run(req));
    const runs = [], sweeps = [];
    for (let k = 0; k < 3; k++) runs.push(await timed(() => d.run(req)));
    await d.sweep();
    for (let k = 0; k < 3; k++) sweeps.push(await timed(() => d.sweep()));
    const med = (xs) => [...xs].sort((a, b) => a - b)[1];
    return { start: first - again, first, again, cold, run: med(runs), sweep: med(sweeps), workers: d.experiments.size() };
  }, REQ);
  const nRun = median([0, 1, 2].map(() => native(['run', '--scenario', 'random', '--drones', '200', '--seed', '5'])));
  const nSweep = median([0, 1, 2].map(() => native(['sweep'])));
  console.log(`\n3. The page against the command line, wall time, median of 3 (the page's ${page3.workers} workers, warm):`);
  console.log('   work                                   page s    CLI s   page/CLI');
  console.log(`   dffp.run random 200, seed 5           ${page3.run.toFixed(3).padStart(7)} ${nRun.toFixed(3).padStart(8)} ${(page3.run / nRun).toFixed(2).padStart(9)}x`);
  console.log(`   the 324-mission sweep                 ${page3.sweep.toFixed(3).padStart(7)} ${nSweep.toFixed(3).padStart(8)} ${(page3.sweep / nSweep).toFixed(2).padStart(9)}x`);
  console.log(`   the worker's start: the first dffp.run of CR90 on a fresh page ${page3.first.toFixed(3)} s, the second ${page3.again.toFixed(3)} s: ${page3.start.toFixed(3)} s to start`);
}
console.log(JSON.stringify({ load_average: os.loadavg().map((v) => fix(v, 2)), rows: rows.map((r) => Object.fromEntries(Object.entries(r).map(([k, v]) => [k, fix(v, 2)]))) }));
await browser.close();
close();
