// The separation chart: the closest distance between two airborne drones over time, FFP and
// D-FFP on one plot with the 10 m line (uPlot, bundled).

import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import type { Lab } from './sim';
import { layout } from './sim';

export class SeparationChart {
  private plot: uPlot;
  private data: [number[], (number | null)[], (number | null)[], (number | null)[]] = [[], [], [], []];
  private safety = 10;

  constructor(el: HTMLElement) {
    const opts: uPlot.Options = {
      width: Math.max(300, el.clientWidth),
      height: 160,
      title: 'Closest pair now (m)',
      scales: { x: { time: false }, y: { range: (_u, _min, max) => [0, Math.max(50, Math.min(300, max * 1.1))] } },
      axes: [{ label: 's' }, { label: 'm' }],
      series: [
        { label: 't' },
        { label: 'FFP', stroke: '#466ec8', width: 2 },
        { label: 'D-FFP', stroke: '#e07000', width: 2 },
        { label: 'collision distance', stroke: '#e00000', dash: [4, 4], width: 1 },
      ],
      legend: { show: true },
    };
    this.plot = new uPlot(opts, this.data as uPlot.AlignedData, el);
    new ResizeObserver(() => this.plot.setSize({ width: Math.max(300, el.clientWidth), height: 160 })).observe(el);
  }

  reset(safety: number): void {
    this.safety = safety;
    this.data = [[], [], [], []];
    this.plot.setData(this.data as uPlot.AlignedData);
  }

  sample(lab: Lab): void {
    const L = layout();
    const closest = lab.panes.map((p) => {
      let m = Infinity;
      for (let o = 0; o < p.state.length; o += L.stride) {
        const v = p.state[o + L.nearest]!;
        if (v >= 0 && v < m) m = v;
      }
      return Number.isFinite(m) ? m : null;
    });
    const t = lab.time;
    const xs = this.data[0];
    if (xs.length && t <= xs[xs.length - 1]!) return;
    xs.push(t);
    this.data[1].push(closest[0] ?? null);
    this.data[2].push(closest[1] ?? null);
    this.data[3].push(this.safety);
    this.plot.setData(this.data as uPlot.AlignedData);
  }
}
