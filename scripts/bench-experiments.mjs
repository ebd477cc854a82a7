// The experiments' wall time in the page (headless Chromium, one worker per core) against the
// command line (every core), median of three each. Needs `npm run build` and
// `cargo build --release` first. The machine may be shared: the ratio is what to read.
// node scripts/bench-experiments.mjs
import { execFileSync } from 'node:child_process';
import { serveDist, launch } from './chromium.mjs';

const cli = new URL('../target/release/dffp', import.meta.url).pathname;
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const native = (args) => {
  const t0 = process.hrtime.bigint();
  execFileSync(cli, [...args, '--json'], { stdio: ['ignore', 'ignore', 'inherit'] });
  return Number(process.hrtime.bigint() - t0) / 1e9;
};

const { url, close } = await serveDist();
const browser = await launch();
const page = await browser.newPage();
await page.goto(url);
await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
const inPage = (kind) =>
  page.evaluate(async (k) => {
    const t0 = performance.now();
    await window.dffp[k]();
    return (performance.now() - t0) / 1000;
  }, kind);

const out = { workers: await page.evaluate(() => window.dffp.experiments.size()) };
for (const [kind, args] of [['table', ['table']], ['random', ['random']], ['sweep', ['sweep']]]) {
  const p = [], n = [];
  for (let k = 0; k < 3; k++) {
    p.push(await inPage(kind));
    n.push(native(args));
  }
  out[kind] = { page_s: Number(median(p).toFixed(3)), cli_s: Number(median(n).toFixed(3)), ratio: Number((median(p) / median(n)).toFixed(2)) };
}
console.log(JSON.stringify(out));
await browser.close();
close();
