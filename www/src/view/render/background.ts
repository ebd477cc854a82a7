// The still part of a pane: the ground, the grid and the routes with their waypoints, drawn once
// per view and kept as a picture (a thousand routes cost a software canvas more than everything
// that moves).

import type { Scenario } from '../../types';
import type { Camera } from '../camera';
import { strokeByColour } from './batch';
import { type Detail, FULL, routeShown } from './lod';
import { GROUND, type DrawOptions } from './style';

/** The background grid never has more lines than this per axis, whatever the zoom. */
const MAX_GRID_LINES = 200;

/** The largest 1, 2 or 5 × 10^k not above `m` (a grid step, a scale bar). */
export function nice(m: number): number {
  const steps = [1, 2, 5];
  let best = 1;
  for (let e = 0; e < 7; e++) for (const s of steps) if (s * 10 ** e <= m) best = s * 10 ** e;
  return best;
}

function drawGrid(ctx: CanvasRenderingContext2D, view: Camera): void {
  const W = view.width, H = view.height;
  const g = nice(120 / view.scale);
  ctx.strokeStyle = '#ecece6';
  ctx.lineWidth = 1;
  ctx.beginPath();
  // Counted, not stepped by adding g: x += g stops moving once x is large against g.
  const gx0 = Math.floor(view.wx(0) / g), gy0 = Math.floor(view.wy(H) / g);
  const nx = Math.min(MAX_GRID_LINES, Math.ceil((view.wx(W) - gx0 * g) / g));
  const ny = Math.min(MAX_GRID_LINES, Math.ceil((view.wy(0) - gy0 * g) / g));
  for (let k = 0; k <= nx; k++) {
    const x = view.sx((gx0 + k) * g);
    ctx.moveTo(x, 0);
    ctx.lineTo(x, H);
  }
  for (let k = 0; k <= ny; k++) {
    const y = view.sy((gy0 + k) * g);
    ctx.moveTo(0, y);
    ctx.lineTo(W, y);
  }
  ctx.stroke();
}

/** Whether route `r` spans enough of the screen to be drawn. */
function shown(r: readonly (readonly number[])[], view: Camera): boolean {
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const p of r) {
    x0 = Math.min(x0, p[0]!);
    x1 = Math.max(x1, p[0]!);
    y0 = Math.min(y0, p[1]!);
    y1 = Math.max(y1, p[1]!);
  }
  return routeShown(Math.max(x1 - x0, y1 - y0) * view.scale);
}

function drawRoutes(ctx: CanvasRenderingContext2D, scenario: Scenario, view: Camera, lw: number, detail: Detail): void {
  const drones = scenario.drones;
  ctx.globalAlpha = 0.45;
  ctx.lineWidth = 1.2 * lw;
  // The routes, dashed, and their waypoints, circles (in a crowd: solid, and no waypoints).
  strokeByColour(
    ctx,
    drones.length,
    (i) => {
      const r = drones[i]!.route;
      if (!shown(r, view)) return;
      for (let k = 0; k < r.length; k++) {
        const p = r[k]!;
        if (k === 0) ctx.moveTo(view.sx(p[0]), view.sy(p[1]));
        else ctx.lineTo(view.sx(p[0]), view.sy(p[1]));
      }
    },
    () => ctx.setLineDash(detail.routeDash ? [6, 5] : []),
  );
  ctx.setLineDash([]);
  if (detail.waypoints)
    strokeByColour(ctx, drones.length, (i) => {
    const r = drones[i]!.route;
    for (let k = 1; k < r.length; k++) {
      const x = view.sx(r[k]![0]), y = view.sy(r[k]![1]);
      ctx.moveTo(x + 4, y);
      ctx.arc(x, y, 4, 0, 2 * Math.PI);
    }
  });
  ctx.globalAlpha = 1;
}

function paint(ctx: CanvasRenderingContext2D, scenario: Scenario, view: Camera, opt: DrawOptions, detail: Detail): void {
  ctx.fillStyle = GROUND;
  ctx.fillRect(0, 0, view.width, view.height);
  drawGrid(ctx, view);
  if (opt.routes) drawRoutes(ctx, scenario, view, opt.scale, detail);
}

/** One pane's background picture, painted again only when the view, the size, the options or
 * the scenario change. */
export class Background {
  #key = '';
  #scenario: Scenario | null = null;
  readonly #canvas = document.createElement('canvas');

  draw(ctx: CanvasRenderingContext2D, scenario: Scenario, view: Camera, opt: DrawOptions, detail: Detail = FULL): void {
    const W = view.width, H = view.height;
    const m = ctx.getTransform();
    const key = `${view.cx} ${view.cy} ${view.scale} ${W} ${H} ${m.a} ${m.d} ${opt.scale} ${opt.routes} ${detail.routeDash} ${detail.waypoints}`;
    const b = this.#canvas.getContext('2d', { alpha: false });
    if (!b) {
      paint(ctx, scenario, view, opt, detail);
      return;
    }
    if (this.#key !== key || this.#scenario !== scenario) {
      this.#canvas.width = Math.max(1, Math.round(W * m.a));
      this.#canvas.height = Math.max(1, Math.round(H * m.d));
      b.setTransform(m.a, 0, 0, m.d, 0, 0);
      paint(b, scenario, view, opt, detail);
      this.#key = key;
      this.#scenario = scenario;
    }
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.#canvas, m.e, m.f);
    ctx.restore();
  }
}
