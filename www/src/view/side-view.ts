// The side view under each pane: altitude against the distance along one drone's track (the
// selected drone, else the first that avoids), every drone projected onto that vertical plane.
//
// Why along-track rather than altitude over time (the thesis's figure 5.8): the obstacles are
// in the same picture as the climb they cause, so the 3D scenario shows the D-FFP drone going
// over the first climber and under the descender, inside its virtual floor and ceiling; at its
// near-constant speed the along-track axis is figure 5.8's time axis too. And a drone can be
// dragged up and down where it is drawn. The selected D-FFP drone's virtual floor and ceiling
// are drawn now (a band round it) and as they were along its track (dashed).

import { num, t as words } from '../i18n';
import type { Pane, Trail } from '../model/sim';
import { MAX_PAGE_DRONES, type Params, type Scenario } from '../types';
import { batched, Spots } from './render/batch';
import { Labels } from './render/labels';
import { CROWD_SPACING_PX, DOT_RADIUS_PX, detailFor, spacingOf } from './render/lod';
import { COLOURS, GROUND, OI, colourOf, font, type DrawOptions } from './render/style';
import { addTrail, trailCap } from './render/trails';

/** Drones further than this from the plane, m, are drawn faint: they are not on this track. */
const OFF_PLANE_M = 120;
/** The band of the current virtual limits reaches this far along the track each side, m. */
const BAND_HALF_M = 80;
const MARGIN = { left: 40, right: 10, top: 22, bottom: 18 };

interface Axis {
  ox: number;
  oy: number;
  /** Unit vector along the track (east, north). */
  ux: number;
  uy: number;
}

function axisOf(scenario: Scenario, i: number): Axis {
  const tryDrone = (k: number): Axis | null => {
    const r = scenario.drones[k]?.route;
    if (!r || r.length < 2) return null;
    const a = r[0]!, b = r[r.length - 1]!;
    const dx = b[0] - a[0], dy = b[1] - a[1], len = Math.hypot(dx, dy);
    return len > 1e-6 ? { ox: a[0], oy: a[1], ux: dx / len, uy: dy / len } : null;
  };
  const first = scenario.drones.findIndex((d) => d.avoids);
  const r0 = scenario.drones[0]?.route[0] ?? [0, 0, 0];
  return tryDrone(i) ?? tryDrone(Math.max(0, first)) ?? { ox: r0[0], oy: r0[1], ux: 0, uy: 1 };
}

/** The side strip under one pane: its canvas, the vertical plane along a drone's track, and
 * its drawing. */
export class SideView {
  #axis: Axis = { ox: 0, oy: 0, ux: 0, uy: 1 };
  /** The drones' places in the side view (CSS px) and which way they point (±1), reused. */
  readonly #spots = new Spots();
  #far = new Uint8Array(0);
  #s0 = 0;
  #s1 = 1;
  #zTop = 60;
  #width = 1;
  #height = 1;
  /** The words and drones of the last frame, as laid out (read by the tests). */
  labels = new Labels();

  constructor(readonly canvas: HTMLCanvasElement) {}

  /** Draws pane `pane` along drone `ref`'s track on the canvas, at its size. */
  paint(pane: Pane, scenario: Scenario, ref: number, params: Params, opt: DrawOptions): void {
    const c = this.canvas;
    const ctx = c.getContext('2d');
    if (!ctx) return;
    const dpr = c.width / Math.max(1, c.clientWidth);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.#draw(ctx, pane, scenario, c.clientWidth, c.clientHeight, ref, params, opt);
  }

  /** Where a world point is drawn, in client (page viewport) pixels. */
  toClient(x: number, y: number, z: number): { x: number; y: number } {
    const r = this.canvas.getBoundingClientRect();
    const p = this.toScreen(x, y, z);
    return { x: r.left + p.x, y: r.top + p.y };
  }

  /** Along-track distance and cross-track offset (to the right) of a world point, m. */
  project(x: number, y: number): { s: number; c: number } {
    const a = this.#axis, dx = x - a.ox, dy = y - a.oy;
    return { s: dx * a.ux + dy * a.uy, c: dx * a.uy - dy * a.ux };
  }

  /** Along-track distance of a world point, m (project's `s`, with nothing made per call). */
  #along(x: number, y: number): number {
    return (x - this.#axis.ox) * this.#axis.ux + (y - this.#axis.oy) * this.#axis.uy;
  }

  /** The world point at along-track `s` and cross-track `c`, m. */
  unproject(s: number, c: number): { x: number; y: number } {
    const a = this.#axis;
    return { x: a.ox + a.ux * s + a.uy * c, y: a.oy + a.uy * s - a.ux * c };
  }

  #px(s: number): number {
    return MARGIN.left + ((s - this.#s0) / (this.#s1 - this.#s0)) * (this.#width - MARGIN.left - MARGIN.right);
  }

  #py(z: number): number {
    return this.#height - MARGIN.bottom - (z / this.#zTop) * (this.#height - MARGIN.top - MARGIN.bottom);
  }

  /** Screen point (CSS px in the side canvas) of a world point. */
  toScreen(x: number, y: number, z: number): { x: number; y: number } {
    return { x: this.#px(this.project(x, y).s), y: this.#py(z) };
  }

  /** Along-track distance and altitude (m) under a screen point. */
  fromScreen(px: number, py: number): { s: number; z: number } {
    const s = this.#s0 + ((px - MARGIN.left) / (this.#width - MARGIN.left - MARGIN.right)) * (this.#s1 - this.#s0);
    const z = ((this.#height - MARGIN.bottom - py) / (this.#height - MARGIN.top - MARGIN.bottom)) * this.#zTop;
    return { s, z };
  }

  /** Index of the live drone drawn nearest to (px, py) within `radius` px, or -1. */
  nearest(pane: Pane, px: number, py: number, radius: number): number {
    const f = pane.frame;
    let best = -1, bestD = radius;
    for (let i = 0; i < pane.n; i++) {
      if (f.landed(i)) continue;
      const p = this.toScreen(f.x(i), f.y(i), f.z(i));
      const d = Math.hypot(p.x - px, p.y - py);
      if (d <= bestD) {
        bestD = d;
        best = i;
      }
    }
    return best;
  }

  /** Fits the axis to drone `ref`'s track and the ranges to every route. */
  #layout(scenario: Scenario, ref: number, width: number, height: number): void {
    this.#axis = axisOf(scenario, ref);
    this.#width = width;
    this.#height = height;
    let s0 = Infinity, s1 = -Infinity, z1 = 0;
    for (const d of scenario.drones) {
      for (const p of d.route) {
        const { s } = this.project(p[0], p[1]);
        s0 = Math.min(s0, s);
        s1 = Math.max(s1, s);
        z1 = Math.max(z1, p[2]);
      }
    }
    const pad = Math.max(20, (s1 - s0) * 0.04);
    this.#s0 = s0 - pad;
    this.#s1 = Math.max(s0 + 1, s1) + pad;
    this.#zTop = Math.max(60, Math.ceil((z1 + 15) / 10) * 10);
  }

  #draw(
    ctx: CanvasRenderingContext2D,
    pane: Pane,
    scenario: Scenario,
    width: number,
    height: number,
    ref: number,
    params: Params,
    opt: DrawOptions,
  ): void {
    this.#layout(scenario, ref, width, height);
    const lw = opt.scale;
    const f = pane.frame;
    ctx.fillStyle = GROUND;
    ctx.fillRect(0, 0, width, height);
    // Altitude grid, labelled every 10 or 20 m.
    const stepZ = this.#zTop > 100 ? 20 : 10;
    ctx.font = font(10 * lw);
    for (let z = 0; z <= this.#zTop; z += stepZ) {
      const y = this.#py(z);
      ctx.strokeStyle = z === 0 ? '#8a6d3b' : '#e6e6df';
      ctx.lineWidth = z === 0 ? 2 : 1;
      ctx.beginPath();
      ctx.moveTo(MARGIN.left, y);
      ctx.lineTo(width - MARGIN.right, y);
      ctx.stroke();
      ctx.fillStyle = '#555';
      ctx.fillText(`${z} m`, 4, y + 3);
    }
    const hScale = (width - MARGIN.left - MARGIN.right) / (this.#s1 - this.#s0);
    const vScale = (height - MARGIN.top - MARGIN.bottom) / this.#zTop;
    const id = scenario.drones[ref]?.id ?? '';
    ctx.fillStyle = '#222';
    ctx.font = font(11 * lw);
    const note = pane.protocol === 'ffp' ? words('side.ffp') : '';
    ctx.fillText(words('side.title', { id, k: num(vScale / hScale, 1) }) + note, MARGIN.left, 14);
    // The words go where nothing else is: the title and the altitude axis, the limits' tags and
    // the drones first, then each drone's name.
    const labels = new Labels();
    this.labels = labels;
    labels.block(0, 0, width, MARGIN.top - 4);
    labels.block(0, MARGIN.top - 4, MARGIN.left, height);

    // Everything below stays inside the plot (the limits start at 10 and 120 m, off the top).
    ctx.save();
    ctx.beginPath();
    ctx.rect(MARGIN.left, MARGIN.top - 4, width - MARGIN.left - MARGIN.right, height - MARGIN.top - MARGIN.bottom + 8);
    ctx.clip();
    // Which drones are far from the plane, worked out once a frame.
    if (this.#far.length < pane.n) this.#far = new Uint8Array(pane.n);
    const far = this.#far;
    for (let i = 0; i < pane.n; i++) {
      const a = this.#axis, dx = f.x(i) - a.ox, dy = f.y(i) - a.oy;
      far[i] = Math.abs(dx * a.uy - dy * a.ux) > OFF_PLANE_M ? 1 : 0;
    }
    const faint = (i: number) => far[i] === 1;
    // A crowd (as the plan's level of detail has it): the traces short and thin, the drones dots.
    const crowd = opt.lod && (pane.n > MAX_PAGE_DRONES || spacingOf(width - MARGIN.left - MARGIN.right, height - MARGIN.top - MARGIN.bottom, pane.n) < CROWD_SPACING_PX);
    // Altitude traces up to now, by colour, near the plane (solid) and far from it (faint).
    const nearFar = (i: number) => 2 * colourOf(i) + (faint(i) ? 1 : 0);
    if (opt.trails) {
      const now = pane.tick;
      // Half the plan's points: the side view is a strip a hundred pixels high.
      const cap = Math.max(2, Math.floor(trailCap(pane.n, crowd) / 2));
      let t: Trail = pane.trails[0]!;
      const sx = (j: number) => this.#px(this.#along(t.xs[j]!, t.ys[j]!)), sy = (j: number) => this.#py(t.zs[j]!);
      ctx.lineWidth = (crowd ? 1 : 1.5) * lw;
      batched(
        ctx,
        pane.n,
        2 * COLOURS.length,
        nearFar,
        (i) => {
          t = pane.trails[i]!;
          addTrail(ctx, t, now, cap, sx, sy, null, 0);
        },
        (first) => {
          ctx.globalAlpha = faint(first) ? 0.3 : 1;
          ctx.strokeStyle = COLOURS[colourOf(first)]!;
          ctx.stroke();
          ctx.globalAlpha = 1;
        },
      );
    }
    // The reference drone's virtual limits (D-FFP only): as they were, dashed, and now, a band.
    const refLive = ref < pane.n && !f.landed(ref) && f.avoids(ref);
    if (pane.protocol === 'dffp' && refLive) {
      const t = pane.trails[ref]!;
      const upTo = t.countUpTo(pane.tick);
      const firstPeriod = Math.round(params.control.period_s / params.drone.physics_dt_s);
      ctx.strokeStyle = OI.vermillion;
      ctx.lineWidth = 1.5 * lw;
      ctx.setLineDash([5, 4]);
      for (const arr of [t.floors, t.ceilings]) {
        ctx.beginPath();
        let first = true;
        for (let k = 0; k < upTo; k++) {
          const j = t.at(k);
          // Until a drone's first control step (within the first period) its limits are still
          // floor_min and ceiling_max: the trace starts after it.
          if (t.ticks[j]! < firstPeriod) continue;
          const p = this.toScreen(t.xs[j]!, t.ys[j]!, arr[j]!);
          if (first) ctx.moveTo(p.x, p.y);
          else ctx.lineTo(p.x, p.y);
          first = false;
        }
        ctx.stroke();
      }
      ctx.setLineDash([]);
      const { s } = this.project(f.x(ref), f.y(ref));
      const floor = f.floor(ref), ceiling = f.ceiling(ref);
      const x0 = this.#px(s - BAND_HALF_M), x1 = this.#px(s + BAND_HALF_M);
      const yc = this.#py(Math.min(ceiling, this.#zTop)), yf = this.#py(floor);
      ctx.fillStyle = 'rgba(213, 94, 0, 0.08)';
      ctx.fillRect(x0, yc, x1 - x0, yf - yc);
      ctx.strokeStyle = OI.vermillion;
      ctx.lineWidth = 2 * lw;
      ctx.beginPath();
      ctx.moveTo(x0, yc);
      ctx.lineTo(x1, yc);
      ctx.moveTo(x0, yf);
      ctx.lineTo(x1, yf);
      ctx.stroke();
      ctx.fillStyle = '#8a3300';
      ctx.font = font(10 * lw);
      // Right of the band, or left of it near the right edge.
      const tw = ctx.measureText('ceiling 000.0 m').width;
      const lx = x1 + 4 + tw > width - MARGIN.right ? x0 - tw - 4 : x1 + 4;
      const tag = (text: string, y: number) => {
        ctx.fillStyle = 'rgba(251, 251, 248, 0.9)';
        ctx.fillRect(lx - 2, y - 8 * lw, ctx.measureText(text).width + 4, 11 * lw);
        labels.block(lx - 2, y - 8 * lw, ctx.measureText(text).width + 4, 11 * lw);
        ctx.fillStyle = '#8a3300';
        ctx.fillText(text, lx, y + 2);
      };
      if (ceiling <= this.#zTop) tag(words('side.ceiling', { v: num(ceiling, 1) }), yc);
      tag(words('side.floor', { v: num(floor, 1) }), yf);
    }
    // The drones, pointing along or against the track: their 10 m spheres (stretched by the
    // vertical exaggeration), clear or violated, near the plane or faint; then the icons.
    const safety = params.metrics.collision_distance_m;
    const live = (i: number) => !f.landed(i);
    const spots = this.#spots;
    spots.size(pane.n);
    for (let i = 0; i < pane.n; i++) {
      spots.xs[i] = this.#px(this.#along(f.x(i), f.y(i)));
      spots.ys[i] = this.#py(f.z(i));
      const h = f.heading(i);
      spots.hs[i] = Math.sin(h) * this.#axis.ux + Math.cos(h) * this.#axis.uy >= 0 ? 1 : -1;
    }
    const { xs, ys, hs } = spots;
    const rx = Math.max(2, safety * hScale), ry = Math.max(2, safety * vScale);
    // The level of detail as in the plan, from the strip's own sizes: a crowd is dots, and the
    // clear spheres go once smaller than a few pixels (the violated ones always show).
    let inView = 0;
    for (let i = 0; i < pane.n; i++) if (live(i) && xs[i]! >= MARGIN.left && xs[i]! <= width - MARGIN.right) inView++;
    const detail = opt.lod
      ? detailFor({ spacingPx: spacingOf(width - MARGIN.left - MARGIN.right, height - MARGIN.top - MARGIN.bottom, inView), safetyPx: Math.min(rx, ry), fieldPx: 0, ringPx: 0, drones: pane.n, cap: MAX_PAGE_DRONES })
      : null;
    const dots = detail?.drone === 'dot';
    batched(
      ctx,
      pane.n,
      4,
      (i) => (!live(i) || (detail && !detail.safety && !f.violating(i)) ? -1 : (f.violating(i) ? 2 : 0) + (faint(i) ? 1 : 0)),
      (i) => {
        ctx.moveTo(xs[i]! + rx, ys[i]!);
        ctx.ellipse(xs[i]!, ys[i]!, rx, ry, 0, 0, 2 * Math.PI);
      },
      (first) => {
        ctx.globalAlpha = faint(first) ? 0.35 : 1;
        ctx.strokeStyle = f.violating(first) ? OI.vermillion : 'rgba(0,0,0,0.3)';
        ctx.lineWidth = (f.violating(first) ? 2.5 : 1) * lw;
        ctx.stroke();
      },
    );
    // A crowd: a dot per drone, one path per colour, kind and faintness.
    const r = DOT_RADIUS_PX * lw;
    if (dots)
      batched(
        ctx,
        pane.n,
        4 * COLOURS.length,
        (i) => (!live(i) ? -1 : 4 * colourOf(i) + (f.avoids(i) ? 0 : 2) + (faint(i) ? 1 : 0)),
        (i) => {
          ctx.moveTo(xs[i]! + r, ys[i]!);
          ctx.arc(xs[i]!, ys[i]!, r, 0, 2 * Math.PI);
        },
        (first) => {
          const colour = COLOURS[colourOf(first)]!;
          ctx.globalAlpha = faint(first) ? 0.35 : 1;
          ctx.fillStyle = f.avoids(first) ? colour : '#fff';
          ctx.fill();
          if (!f.avoids(first)) {
            ctx.strokeStyle = colour;
            ctx.lineWidth = lw;
            ctx.stroke();
          }
        },
      );
    // Otherwise the icons one by one (as in the plan: faster so for Skia than one path of many
    // parts).
    const size = 7 * lw;
    ctx.lineWidth = 1.5 * lw;
    for (let i = 0; i < pane.n && !dots; i++) {
      if (!live(i)) continue;
      const x = xs[i]!, y = ys[i]!, dir = hs[i]!;
      const colour = COLOURS[colourOf(i)]!;
      ctx.globalAlpha = faint(i) ? 0.35 : 1;
      ctx.beginPath();
      ctx.moveTo(x + dir * size * 1.3, y);
      ctx.lineTo(x - dir * size * 0.8, y - size * 0.7);
      ctx.lineTo(x - dir * size * 0.8, y + size * 0.7);
      ctx.closePath();
      ctx.fillStyle = f.avoids(i) ? colour : '#fff';
      ctx.strokeStyle = f.avoids(i) ? '#fff' : colour;
      ctx.fill();
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
    if (ref < pane.n && live(ref)) {
      ctx.globalAlpha = faint(ref) ? 0.35 : 1;
      ctx.strokeStyle = '#000';
      ctx.lineWidth = 1.5 * lw;
      ctx.beginPath();
      ctx.arc(xs[ref]!, ys[ref]!, 11 * lw, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
    if (pane.n <= 12) {
      for (let i = 0; i < pane.n; i++) {
        // The reference drone with its ring.
        const r = i === ref ? 12 * lw : size;
        if (live(i)) labels.block(xs[i]! - r, ys[i]! - r, 2 * r, 2 * r, 'drone');
      }
      ctx.fillStyle = '#333';
      ctx.font = font(10 * lw);
      for (let i = 0; i < pane.n; i++) {
        if (!live(i)) continue;
        ctx.globalAlpha = faint(i) ? 0.35 : 1;
        labels.place(ctx, scenario.drones[i]!.id, xs[i]!, ys[i]!, size + 2, width - MARGIN.right, height - MARGIN.bottom + 4);
      }
      ctx.globalAlpha = 1;
    }
    ctx.restore();
  }
}
