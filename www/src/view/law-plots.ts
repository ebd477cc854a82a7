// The law, plotted live from the core's own functions (`lawCurves`): the repulsion pattern F(θ)
// round a drone's heading as a polar plot (thesis figure 3.3; FFP's is 1 in every direction),
// with the lobe half-width π/(2·dir_factor) and the omnidirectional floor marked, and γ(d)
// against distance for both protocols (uPlot). While a drone is inspected, each obstacle it
// heard is a dot on both: where it sits in the pattern, and at its distance.
//
// The polar plot is drawn by hand on a canvas: a chart library's axes do not fit a polar
// pattern (uPlot has none), and it is a few rings and spokes.

import uPlot from 'uplot';
import { core } from '../core';
import { num, t } from '../i18n';
import type { LabModel } from '../model/lab';
import { LAW, type Inspection } from '../types';
import { byId, canvas2d } from './dom';
import { fixed } from './format';
import type { Panes } from './panes';
import { OI } from './render/style';

const SAMPLES = 361;
const DEG = 180 / Math.PI;

/** The law's curves, decoded from the core's flat record. */
export interface Curves {
  theta: number[];
  dffpF: number[];
  distance: number[];
  ffpGamma: number[];
  dffpGamma: number[];
  halfWidth: number;
  floor: number;
  reach: [number, number];
  full: [number, number];
}

export function decodeCurves(v: ArrayLike<number>): Curves {
  const n = v[LAW.N]!;
  const curve = (k: number) => Array.from({ length: n }, (_, j) => v[LAW.STRIDE + k * n + j]!);
  // The sample points, as the core placed them: evenly from 0 to pi and from 0 to TOP.
  const grid = (span: number) => Array.from({ length: n }, (_, j) => (span * j) / (n - 1));
  return {
    theta: grid(Math.PI),
    dffpF: curve(0),
    distance: grid(v[LAW.TOP]!),
    ffpGamma: curve(1),
    dffpGamma: curve(2),
    halfWidth: v[LAW.HALF_WIDTH]!,
    floor: v[LAW.FLOOR]!,
    reach: [v[LAW.REACH_FFP]!, v[LAW.REACH_DFFP]!],
    full: [v[LAW.FULL_FFP]!, v[LAW.FULL_DFFP]!],
  };
}

/** One obstacle of the inspected drone, as a dot: the signed angle from the heading (negative
 * to the left), its value in the pattern, its distance and γ, and the protocol. */
export interface Dot {
  angle: number;
  value: number;
  /** The same from the obstacle's heading (D-FFP's F2), or null for FFP. */
  otherAngle: number | null;
  otherValue: number | null;
  distance: number;
  gamma: number;
  strength: number;
  protocol: string;
}

/** The angle of `d` from heading `h`, signed: negative when `d` is to the left (rad). */
function signedTheta(theta: number, h: number, dx: number, dy: number): number {
  const cross = Math.sin(h) * dy - Math.cos(h) * dx;
  return cross > 0 ? -theta : theta;
}

export function dotsOf(ins: Inspection | null): Dot[] {
  if (!ins) return [];
  const e = ins.explanation;
  return e.obstacles.map((o) => {
    const dx = o.pos[0] - e.pos[0], dy = o.pos[1] - e.pos[1];
    const dffp = e.protocol === 'dffp';
    return {
      angle: signedTheta(o.theta_self, e.heading, dx, dy),
      value: dffp ? (o.f1 ?? 0) : 1,
      otherAngle: dffp ? signedTheta(o.theta_other, o.heading, -dx, -dy) : null,
      otherValue: dffp ? o.f2 : null,
      distance: o.distance,
      gamma: o.gamma,
      strength: o.strength,
      protocol: e.protocol,
    };
  });
}

export class LawPlots {
  readonly #model: LabModel;
  readonly #polar: HTMLCanvasElement;
  readonly #gammaEl: HTMLElement;
  #plot: uPlot | null = null;
  curves: Curves;
  dots: Dot[] = [];
  #key = '';

  constructor(model: LabModel, panes: Panes) {
    this.#model = model;
    this.#polar = byId<HTMLCanvasElement>('polar');
    this.#gammaEl = byId('gamma-chart');
    this.curves = this.#compute();
    model.on('changed', () => this.#refresh(true));
    model.on('loaded', () => this.#refresh(true));
    panes.on('frame', () => this.#refresh(false));
    new ResizeObserver(() => {
      this.#plot?.setSize(this.#size());
      this.drawPolar();
    }).observe(this.#gammaEl);
    this.#build();
    this.drawPolar();
  }

  #compute(): Curves {
    return decodeCurves(core.lawCurves(this.#model.params, SAMPLES));
  }

  #size(): { width: number; height: number } {
    return { width: Math.max(220, this.#gammaEl.clientWidth - 4), height: 150 };
  }

  #build(): void {
    this.#plot?.destroy();
    const c = this.curves;
    const marks = (u: uPlot) => {
      const ctx = u.ctx;
      const dpr = devicePixelRatio || 1;
      ctx.save();
      const vline = (d: number, colour: string) => {
        const x = u.valToPos(d, 'x', true);
        ctx.strokeStyle = colour;
        ctx.setLineDash([3, 3]);
        ctx.beginPath();
        ctx.moveTo(x, u.bbox.top);
        ctx.lineTo(x, u.bbox.top + u.bbox.height);
        ctx.stroke();
      };
      vline(this.curves.reach[0], OI.blue);
      vline(this.curves.reach[1], OI.orange);
      ctx.setLineDash([]);
      for (const d of this.dots) {
        const x = u.valToPos(d.distance, 'x', true);
        const colour = d.protocol === 'ffp' ? OI.blue : OI.orange;
        ctx.fillStyle = colour;
        ctx.beginPath();
        ctx.arc(x, u.valToPos(d.gamma, 'y', true), 5 * dpr, 0, 2 * Math.PI);
        ctx.fill();
        if (d.protocol === 'dffp') {
          ctx.strokeStyle = '#000';
          ctx.lineWidth = 1.5 * dpr;
          ctx.beginPath();
          ctx.rect(x - 4 * dpr, u.valToPos(d.strength, 'y', true) - 4 * dpr, 8 * dpr, 8 * dpr);
          ctx.stroke();
        }
      }
      ctx.restore();
    };
    const opts: uPlot.Options = {
      ...this.#size(),
      scales: { x: { time: false }, y: { range: [0, 1.05] } },
      axes: [{ label: t('law.axisD') }, { label: 'γ(d)' }],
      series: [
        { label: 'd', value: (_u, v) => fixed(v, 0, ' m') },
        { label: 'FFP γ', stroke: OI.blue, width: 2, value: (_u, v) => fixed(v, 2) },
        { label: 'D-FFP γ', stroke: OI.orange, width: 2, dash: [8, 3], value: (_u, v) => fixed(v, 2) },
        { label: t('law.offLobe'), stroke: OI.sky, width: 2, dash: [2, 3], value: (_u, v) => fixed(v, 2) },
      ],
      // Names only: values at the cursor would read "—" most of the time.
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      hooks: { draw: [marks] },
    };
    this.#plot = new uPlot(opts, this.#data(c), this.#gammaEl);
  }

  #data(c: Curves): uPlot.AlignedData {
    return [c.distance, c.ffpGamma, c.dffpGamma, c.dffpGamma.map((g) => g * c.floor)];
  }

  #refresh(force: boolean): void {
    const m = this.#model;
    const pane = m.inspectPane;
    // The curves hang on the parameters only, the dots on the selected drone's step: with no
    // drone selected the plots stay as they are while the clock runs (no redraw every frame).
    const key = `${m.paramsVersion}:${m.generation}:${m.selected === null ? '' : m.lab.tick}:${m.selected}:${pane}`;
    if (!force && key === this.#key) return;
    this.#key = key;
    if (force) {
      this.curves = this.#compute();
      this.#plot?.setData(this.#data(this.curves));
    }
    this.dots = dotsOf(m.inspections()[pane] ?? null);
    this.#plot?.redraw(false, false);
    this.drawPolar();
    this.#caption();
  }

  #caption(): void {
    const c = this.curves;
    const { max_speed, repulsion_gain } = this.#model.params.control;
    const max = max_speed * repulsion_gain;
    byId('polar-caption').textContent =
      t('law.polar', { hw: num(c.halfWidth * DEG, 1), floor: num(c.floor, 2), push: num(c.floor * max, 1) }) + (this.dots.length ? t('law.polarDots') : '');
    // The distances as the core gives them, shortest decimal (120.5, 40), in the page's sign.
    const d = (v: number) => num(v, Number.isInteger(v) ? 0 : (String(v).split('.')[1]?.length ?? 0));
    byId('gamma-caption').textContent =
      t('law.gamma', { f0: d(c.full[0]), f1: d(c.full[1]), r0: d(c.reach[0]), r1: d(c.reach[1]) }) + (this.dots.length ? t('law.gammaDots') : '');
  }

  /** The polar plot's centre and unit radius, CSS px in its canvas. */
  #polarFrame(): { cx: number; cy: number; R: number } {
    const w = this.#polar.clientWidth, h = this.#polar.clientHeight;
    return { cx: w / 2, cy: h * 0.53, R: Math.min(w * 0.4, h * 0.4) };
  }

  /** Where the polar plot draws value `r` at signed angle `angle` from the heading, in client
   * px (for the tests). */
  polarToClient(angle: number, r: number): { x: number; y: number } {
    const { cx, cy, R } = this.#polarFrame();
    const b = this.#polar.getBoundingClientRect();
    return { x: b.left + cx + Math.sin(angle) * r * R, y: b.top + cy - Math.cos(angle) * r * R };
  }

  /** The polar plot: F(θ) with the heading up, mirrored (the pattern is symmetric). */
  drawPolar(): void {
    const c2 = canvas2d(this.#polar, '#fff');
    if (!c2) return;
    const ctx = c2.ctx;
    const { cx, cy, R } = this.#polarFrame();
    const at = (angle: number, r: number) => ({ x: cx + Math.sin(angle) * r * R, y: cy - Math.cos(angle) * r * R });
    const c = this.curves;
    // Rings and their values.
    ctx.font = '10px system-ui, sans-serif';
    for (const r of [0.5, 1]) {
      ctx.strokeStyle = '#ddd';
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.arc(cx, cy, r * R, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.fillStyle = '#777';
      ctx.fillText(num(r, 1), cx + r * R * 0.71 + 2, cy + r * R * 0.71 + 10);
    }
    // FFP: 1 in every direction.
    ctx.strokeStyle = OI.blue;
    ctx.lineWidth = 2;
    ctx.setLineDash([6, 4]);
    ctx.beginPath();
    ctx.arc(cx, cy, R, 0, 2 * Math.PI);
    ctx.stroke();
    // The floor.
    ctx.strokeStyle = OI.sky;
    ctx.setLineDash([2, 3]);
    ctx.beginPath();
    ctx.arc(cx, cy, c.floor * R, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([]);
    // D-FFP's pattern, both sides of the heading.
    ctx.beginPath();
    const n = c.theta.length;
    for (let k = 0; k < 2 * n - 1; k++) {
      const j = k < n ? n - 1 - k : k - n + 1;
      const angle = k < n ? -c.theta[j]! : c.theta[j]!;
      const p = at(angle, c.dffpF[j]!);
      if (k === 0) ctx.moveTo(p.x, p.y);
      else ctx.lineTo(p.x, p.y);
    }
    ctx.closePath();
    ctx.fillStyle = 'rgba(230, 159, 0, 0.35)';
    ctx.fill();
    ctx.strokeStyle = '#aa6900';
    ctx.lineWidth = 2;
    ctx.stroke();
    // The lobe's half-width.
    ctx.strokeStyle = '#555';
    ctx.lineWidth = 1;
    ctx.setLineDash([4, 3]);
    for (const s of [-1, 1]) {
      const p = at(s * c.halfWidth, 1.08);
      ctx.beginPath();
      ctx.moveTo(cx, cy);
      ctx.lineTo(p.x, p.y);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.fillStyle = '#333';
    const edge = at(c.halfWidth, 0.7);
    ctx.fillText(t('law.lobe', { hw: num(c.halfWidth * DEG, 1) }), edge.x + 8, edge.y);
    ctx.fillText(t('law.floor', { v: num(c.floor, 2) }), cx + c.floor * R + 3, cy + 12);
    ctx.fillText(t('law.heading'), cx - 70, cy - R - 4);
    // The inspected drone's obstacles.
    for (const d of this.dots) {
      const p = at(d.angle, d.value);
      ctx.fillStyle = d.protocol === 'ffp' ? OI.blue : OI.orange;
      ctx.strokeStyle = '#000';
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.arc(p.x, p.y, 5, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
      if (d.otherAngle !== null && d.otherValue !== null) {
        const q = at(d.otherAngle, d.otherValue);
        ctx.strokeStyle = OI.purple;
        ctx.lineWidth = 2.5;
        ctx.beginPath();
        ctx.arc(q.x, q.y, 6, 0, 2 * Math.PI);
        ctx.stroke();
      }
    }
  }
}
