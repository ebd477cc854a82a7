// Canvas drawing of one pane, in metres with a scale bar. Drawing only: every position,
// vector and iso-line comes from the core.

import type { Pane } from './sim';
import { STATE, STATUS, type Params, type Scenario } from './types';
import type { View } from './view';

export const COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#e377c2', '#8c564b', '#bcbd22', '#7f7f7f'];

export const VECTOR_M_PER_MPS = 3; // a 10 m/s vector is drawn 30 m long
/** The background grid never has more lines than this per axis, whatever the zoom. */
const MAX_GRID_LINES = 200;

export interface DrawOptions {
  vectors: boolean;
  fields: boolean;
  trails: boolean;
  routes: boolean;
}

/** The D-FFP iso-lines for the current parameters, in the drone frame (x right, y forward). */
export interface FieldShapes {
  levels: number[];
  lines: Float64Array[];
}

/** Levels drawn: three inside the lobe (above the 0.2 floor) and one omnidirectional ring. */
export const ISO_LEVELS = [0.9, 0.6, 0.3, 0.1];
/** The lobe is filled down to this level, the level the pixel test looks for. */
export const LOBE_FILL_LEVEL = 0.3;
export const LOBE_FILL = 'rgba(255, 140, 0, 0.28)';
/** The square round a stalled drone. */
export const STALL_COLOUR = '#d98c00';

function nice(m: number): number {
  const steps = [1, 2, 5];
  let best = 1;
  for (let e = 0; e < 7; e++) for (const s of steps) if (s * 10 ** e <= m) best = s * 10 ** e;
  return best;
}

function arrow(ctx: CanvasRenderingContext2D, x: number, y: number, dx: number, dy: number, colour: string): void {
  const len = Math.hypot(dx, dy);
  if (len < 2) return;
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(x + dx, y + dy);
  ctx.stroke();
  const ux = dx / len, uy = dy / len, h = Math.min(8, len / 2);
  ctx.beginPath();
  ctx.moveTo(x + dx, y + dy);
  ctx.lineTo(x + dx - ux * h - uy * h * 0.5, y + dy - uy * h + ux * h * 0.5);
  ctx.lineTo(x + dx - ux * h + uy * h * 0.5, y + dy - uy * h - ux * h * 0.5);
  ctx.closePath();
  ctx.fill();
}

/** Traces an iso-line (drone frame) around a drone at (px, py) with compass heading h. */
function traceIso(ctx: CanvasRenderingContext2D, line: Float64Array, px: number, py: number, h: number, scale: number): void {
  const s = Math.sin(h), c = Math.cos(h);
  ctx.beginPath();
  for (let k = 0; k < line.length; k += 2) {
    const rx = line[k]!, fy = line[k + 1]!;
    // Drone frame (right, forward) to world (east, north), then to the screen (y down).
    const ex = rx * c + fy * s;
    const ny = -rx * s + fy * c;
    const X = px + ex * scale, Y = py - ny * scale;
    if (k === 0) ctx.moveTo(X, Y); else ctx.lineTo(X, Y);
  }
  ctx.closePath();
}

export function drawPane(
  ctx: CanvasRenderingContext2D,
  pane: Pane,
  scenario: Scenario,
  view: View,
  params: Params,
  field: FieldShapes | null,
  opt: DrawOptions,
  title: string,
): void {
  const st = pane.state;
  const n = scenario.drones.length;
  const W = view.width, H = view.height;
  ctx.fillStyle = '#fbfbf8';
  ctx.fillRect(0, 0, W, H);

  // Light 100 m grid, for a sense of scale under the routes.
  const g = nice(120 / view.scale);
  ctx.strokeStyle = '#ecece6';
  ctx.lineWidth = 1;
  ctx.beginPath();
  // Counted, not stepped by adding g: x += g stops moving once x is large against g.
  const gx0 = Math.floor(view.wx(0) / g), gy0 = Math.floor(view.wy(H) / g);
  const nx = Math.min(MAX_GRID_LINES, Math.ceil((view.wx(W) - gx0 * g) / g));
  const ny = Math.min(MAX_GRID_LINES, Math.ceil((view.wy(0) - gy0 * g) / g));
  for (let k = 0; k <= nx; k++) { const x = view.sx((gx0 + k) * g); ctx.moveTo(x, 0); ctx.lineTo(x, H); }
  for (let k = 0; k <= ny; k++) { const y = view.sy((gy0 + k) * g); ctx.moveTo(0, y); ctx.lineTo(W, y); }
  ctx.stroke();

  const section = pane.protocol === 'ffp' ? 'ffp' : 'dffp';
  const fr = params[section].fr_dist, alpha = params[section].alpha;
  const safety = params.metrics.collision_distance_m;

  const live = (i: number) => st[i * STATE.STRIDE + STATE.STATUS] !== STATUS.Landed;
  const avoids = (i: number) => st[i * STATE.STRIDE + STATE.AVOIDS] === 1;

  // Fields first, under everything else.
  if (opt.fields) {
    for (let i = 0; i < n; i++) {
      if (!live(i) || !avoids(i)) continue;
      const o = i * STATE.STRIDE;
      const px = view.sx(st[o + STATE.X]!), py = view.sy(st[o + STATE.X + 1]!), h = st[o + STATE.HEADING]!;
      ctx.fillStyle = pane.protocol === 'ffp' ? 'rgba(70, 110, 200, 0.10)' : 'rgba(70, 110, 200, 0.07)';
      ctx.beginPath(); ctx.arc(px, py, fr * view.scale, 0, 2 * Math.PI); ctx.fill();
      ctx.strokeStyle = 'rgba(70, 110, 200, 0.45)';
      ctx.setLineDash([4, 4]);
      ctx.lineWidth = 1;
      ctx.beginPath(); ctx.arc(px, py, (fr + alpha) * view.scale, 0, 2 * Math.PI); ctx.stroke();
      ctx.setLineDash([]);
      if (field) {
        field.levels.forEach((level, k) => {
          const line = field.lines[k]!;
          traceIso(ctx, line, px, py, h, view.scale);
          if (level === LOBE_FILL_LEVEL) { ctx.fillStyle = LOBE_FILL; ctx.fill(); }
          ctx.strokeStyle = level > 0.2 ? 'rgba(200, 90, 0, 0.8)' : 'rgba(200, 90, 0, 0.4)';
          ctx.lineWidth = 1;
          ctx.stroke();
        });
      }
    }
  }

  if (opt.routes) {
    for (let i = 0; i < n; i++) {
      const r = scenario.drones[i]!.route;
      ctx.strokeStyle = COLOURS[i % COLOURS.length]!;
      ctx.globalAlpha = 0.45;
      ctx.setLineDash([6, 5]);
      ctx.lineWidth = 1.2;
      ctx.beginPath();
      for (const [k, p] of r.entries()) {
        if (k === 0) ctx.moveTo(view.sx(p[0]), view.sy(p[1]));
        else ctx.lineTo(view.sx(p[0]), view.sy(p[1]));
      }
      ctx.stroke();
      ctx.setLineDash([]);
      for (let k = 1; k < r.length; k++) {
        const p = r[k]!;
        ctx.beginPath();
        ctx.arc(view.sx(p[0]), view.sy(p[1]), 4, 0, 2 * Math.PI);
        ctx.stroke();
      }
      ctx.globalAlpha = 1;
    }
  }

  if (opt.trails) {
    for (let i = 0; i < n; i++) {
      const t = pane.trails[i]!;
      if (t.length < 2) continue;
      ctx.strokeStyle = COLOURS[i % COLOURS.length]!;
      ctx.lineWidth = 2;
      ctx.beginPath();
      for (let k = 0; k < t.length; k++) {
        const j = t.at(k);
        if (k === 0) ctx.moveTo(view.sx(t.xs[j]!), view.sy(t.ys[j]!));
        else ctx.lineTo(view.sx(t.xs[j]!), view.sy(t.ys[j]!));
      }
      const o = i * STATE.STRIDE;
      if (live(i)) ctx.lineTo(view.sx(st[o + STATE.X]!), view.sy(st[o + STATE.X + 1]!));
      ctx.stroke();
    }
  }

  const small = n > 60;
  for (let i = 0; i < n; i++) {
    const o = i * STATE.STRIDE;
    const px = view.sx(st[o + STATE.X]!), py = view.sy(st[o + STATE.X + 1]!), h = st[o + STATE.HEADING]!;
    const colour = COLOURS[i % COLOURS.length]!;
    if (!live(i)) {
      ctx.strokeStyle = '#999';
      ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.moveTo(px - 4, py - 4); ctx.lineTo(px + 4, py + 4); ctx.moveTo(px + 4, py - 4); ctx.lineTo(px - 4, py + 4); ctx.stroke();
      continue;
    }
    const violating = st[o + STATE.VIOLATING] === 1;
    ctx.strokeStyle = violating ? '#e00000' : 'rgba(0,0,0,0.35)';
    ctx.fillStyle = violating ? 'rgba(230, 0, 0, 0.25)' : 'transparent';
    ctx.lineWidth = violating ? 2 : 1;
    ctx.beginPath(); ctx.arc(px, py, Math.max(3, safety * view.scale), 0, 2 * Math.PI); ctx.fill(); ctx.stroke();

    if (opt.vectors && avoids(i)) {
      const k = VECTOR_M_PER_MPS * view.scale;
      arrow(ctx, px, py, st[o + STATE.ATTRACTION]! * k, -st[o + STATE.ATTRACTION + 1]! * k, '#1f5fd6');
      arrow(ctx, px, py, st[o + STATE.REPULSION]! * k, -st[o + STATE.REPULSION + 1]! * k, '#d62020');
      arrow(ctx, px, py, st[o + STATE.COMMAND]! * k, -st[o + STATE.COMMAND + 1]! * k, '#16a016');
    }

    // The icon: an arrowhead along the heading.
    const size = small ? 6 : 10;
    const fx = Math.sin(h), fy = -Math.cos(h);
    ctx.beginPath();
    ctx.moveTo(px + fx * size * 1.4, py + fy * size * 1.4);
    ctx.lineTo(px - fx * size * 0.8 - fy * size * 0.8, py - fy * size * 0.8 + fx * size * 0.8);
    ctx.lineTo(px - fx * size * 0.4, py - fy * size * 0.4);
    ctx.lineTo(px - fx * size * 0.8 + fy * size * 0.8, py - fy * size * 0.8 - fx * size * 0.8);
    ctx.closePath();
    ctx.fillStyle = avoids(i) ? colour : '#ffffff';
    ctx.strokeStyle = st[o + STATE.HELD] === 1 ? '#000' : avoids(i) ? '#ffffff' : colour;
    ctx.lineWidth = st[o + STATE.HELD] === 1 ? 3 : 1.5;
    ctx.fill();
    ctx.stroke();
    // Stalled (no progress toward its waypoint for metrics.stall_s): an amber square round it.
    const stalled = st[o + STATE.STALLED] === 1;
    if (stalled) {
      const r = size * 1.8;
      ctx.strokeStyle = STALL_COLOUR;
      ctx.lineWidth = 2;
      ctx.strokeRect(px - r, py - r, 2 * r, 2 * r);
    }
    if (!small) {
      ctx.fillStyle = '#333';
      ctx.font = '11px system-ui, sans-serif';
      ctx.fillText(`${scenario.drones[i]!.id} ${st[o + STATE.X + 2]!.toFixed(0)} m${stalled ? ' stalled' : ''}`, px + 12, py - 8);
    }
  }

  // Scale bar and title.
  const bar = nice(110 / view.scale);
  const bx = 14, by = H - 16;
  ctx.strokeStyle = '#222';
  ctx.fillStyle = '#222';
  ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(bx, by); ctx.lineTo(bx + bar * view.scale, by); ctx.moveTo(bx, by - 5); ctx.lineTo(bx, by + 3); ctx.moveTo(bx + bar * view.scale, by - 5); ctx.lineTo(bx + bar * view.scale, by + 3); ctx.stroke();
  ctx.font = '12px system-ui, sans-serif';
  ctx.fillText(`${bar} m`, bx + 4, by - 6);
  ctx.font = 'bold 15px system-ui, sans-serif';
  ctx.fillText(title, 12, 22);
  ctx.font = '12px system-ui, sans-serif';
  ctx.fillText(`t = ${pane.sim.time().toFixed(1)} s   N ↑`, 12, 40);
}
