// The page's own speed: frame time, simulation step time and drawing time per frame, counted
// by the clock, and a read-out of them (the "perf" box, or the p key) refreshed a few times a
// second. The bench (scripts/bench-web.mjs) reads the same counters through dffp.lab.perf().

import type { App } from './app';
import { byId } from './dom';

/** The read-out is refreshed this often, ms: often enough to follow, rarely enough to cost
 * nothing (it is text, and a screen reader would chatter at 60 Hz). */
const READOUT_MS = 500;

/** Running totals since the page opened; differences over an interval give the averages. */
export class PerfCounters {
  frames = 0;
  /** Simulation steps (both panes), ms in all. */
  stepMs = 0;
  /** Drawing (panes, side views, chart, metrics, inspector, plots), ms in all. */
  drawMs = 0;
  /** Of which the figures (reports, metrics text, chart; a few times a second), ms in all. */
  metricsMs = 0;
}

/** Shows the counters' averages over the last interval while the "perf" box is ticked. */
export function wirePerf(app: App): { toggle(): void } {
  const box = byId<HTMLInputElement>('show-perf');
  const out = byId('perf-readout');
  let last = { t: performance.now(), frames: 0, stepMs: 0, drawMs: 0 };
  let timer: number | null = null;
  const show = () => {
    const c = app.perf, t = performance.now();
    const frames = c.frames - last.frames;
    // No frame since the last refresh (a frame longer than READOUT_MS): wait for one, so every
    // figure shown is measured over whole frames.
    if (frames === 0) return;
    const per = (v: number) => v / frames;
    const fps = (frames * 1000) / Math.max(1, t - last.t);
    const values = {
      fps: fps.toFixed(1),
      frame: ((t - last.t) / frames).toFixed(1),
      step: per(c.stepMs - last.stepMs).toFixed(2),
      draw: per(c.drawMs - last.drawMs).toFixed(2),
      drones: String(app.lab.n),
    };
    out.replaceChildren(
      ...(['fps', 'frame', 'step', 'draw', 'drones'] as const).map((k) => {
        const s = document.createElement('span');
        const v = document.createElement('span');
        v.dataset.perf = k;
        v.textContent = values[k];
        s.append(`${k === 'fps' ? '' : `${k} `}`, v, k === 'fps' ? ' fps' : k === 'drones' ? '' : ' ms');
        return s;
      }),
    );
    last = { t, frames: c.frames, stepMs: c.stepMs, drawMs: c.drawMs };
  };
  const set = (on: boolean) => {
    box.checked = on;
    out.hidden = !on;
    if (timer !== null) clearInterval(timer);
    timer = null;
    if (on) {
      last = { t: performance.now(), frames: app.perf.frames, stepMs: app.perf.stepMs, drawMs: app.perf.drawMs };
      out.textContent = 'measuring…';
      timer = window.setInterval(show, READOUT_MS);
    }
  };
  box.addEventListener('change', () => set(box.checked));
  set(box.checked);
  return { toggle: () => set(!box.checked) };
}
