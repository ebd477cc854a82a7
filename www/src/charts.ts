// The separation chart: the closest distance between two airborne drones over time, one line
// per pane, with the collision distance (uPlot, bundled). Its buffer is bounded: past
// MAX_POINTS samples every other one is dropped, so an hour-long run costs what a minute does.

import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import type { Lab } from './sim';
import { STATE } from './types';

const MAX_POINTS = 1200;
const COLOURS = ['#0072b2', '#e69f00', '#009e73', '#cc79a7'];

type Series = (number | null)[];

export class SeparationChart {
  private plot: uPlot | null = null;
  private t: number[] = [];
  private lines: Series[] = [];
  private limit: Series = [];
  private safety = 10;
  /** Minimum time between two samples, s; doubles each time the buffer is thinned. */
  private every = 0.2;
  private readonly el: HTMLElement;
  private labels: string[] = [];

  constructor(el: HTMLElement) {
    this.el = el;
    new ResizeObserver(() => this.plot?.setSize(this.size())).observe(el);
  }

  private size(): { width: number; height: number } {
    return { width: Math.max(300, this.el.clientWidth - 8), height: 170 };
  }

  private build(): void {
    this.plot?.destroy();
    const opts: uPlot.Options = {
      ...this.size(),
      title: 'Closest pair now (m)',
      scales: {
        x: { time: false, range: (_u, _min, max) => [0, Math.max(10, Number.isFinite(max) ? max : 10)] },
        y: { range: (_u, _min, max) => [0, Math.max(50, Math.min(300, Number.isFinite(max) ? max * 1.1 : 50))] },
      },
      axes: [{ label: 's' }, { label: 'm' }],
      series: [
        { label: 't (s)', value: (_u, v) => (v === null ? '—' : v.toFixed(1)) },
        ...this.labels.map((label, k) => ({
          label,
          stroke: COLOURS[k % COLOURS.length]!,
          width: 2,
          value: (_u: uPlot, v: number | null) => (v === null ? '—' : `${v.toFixed(1)} m`),
        })),
        { label: 'collision distance', stroke: '#d55e00', dash: [4, 4], width: 1, value: () => `${this.safety} m` },
      ],
      legend: { show: true, live: true },
      // No drag-to-zoom: the time axis always runs from 0 to now, so no selection can leave it
      // a degenerate range (and the chart is read at a glance, not explored).
      cursor: { drag: { x: false, y: false, setScale: false } },
    };
    this.plot = new uPlot(opts, this.data(), this.el);
  }

  private data(): uPlot.AlignedData {
    return [this.t, ...this.lines, this.limit] as uPlot.AlignedData;
  }

  /** Starts a new run: one line per pane, labelled. */
  reset(labels: string[], safety: number): void {
    this.safety = safety;
    this.t = [];
    this.lines = labels.map(() => []);
    this.limit = [];
    this.every = 0.2;
    if (this.plot === null || labels.join() !== this.labels.join()) {
      this.labels = labels;
      this.build();
    } else this.plot.setData(this.data());
  }

  sample(lab: Lab): void {
    const time = lab.time;
    const last = this.t[this.t.length - 1];
    if (last !== undefined && time < last + this.every) return;
    this.t.push(time);
    lab.panes.forEach((p, k) => {
      const st = p.state;
      let m = Infinity;
      for (let o = 0; o < st.length; o += STATE.STRIDE) {
        const v = st[o + STATE.NEAREST]!;
        if (v >= 0 && v < m) m = v;
      }
      this.lines[k]?.push(Number.isFinite(m) ? m : null);
    });
    this.limit.push(this.safety);
    if (this.t.length > MAX_POINTS) this.thin();
    this.plot?.setData(this.data());
  }

  /** Keeps every other sample, and samples half as often from now on. */
  private thin(): void {
    const keep = <T>(a: T[]) => a.filter((_, i) => i % 2 === 0);
    this.t = keep(this.t);
    this.lines = this.lines.map(keep);
    this.limit = keep(this.limit);
    this.every *= 2;
  }

  /** Samples held now (for the bounded-memory test). */
  get points(): number {
    return this.t.length;
  }
}
