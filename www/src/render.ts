// Canvas drawing of one pane's plan view, in metres with a scale bar. Drawing only: every
// position, vector and iso-line comes from the core. One pass per kind of thing (fields, routes,
// trails, safety circles, vectors, icons), each a function, so each can be batched later.
//
// The palette is Okabe and Ito's, safe for the common colour-vision deficiencies, and no meaning
// rests on colour alone: the vectors differ in dash and label, a violated 10 m circle is thick,
// dashed and marked "!", and the lines to the obstacles a drone hears differ in dash by what
// caught them.

import type { Pane } from './sim';
import { STATE, STATUS, type Catch, type Inspection, type Params, type Scenario } from './types';
import type { View } from './view';
import { fieldSection } from './protocols';

/** Okabe-Ito colours by name. */
export const OI = {
  blue: '#0072B2',
  orange: '#E69F00',
  sky: '#56B4E9',
  green: '#009E73',
  yellow: '#F0E442',
  vermillion: '#D55E00',
  purple: '#CC79A7',
  black: '#000000',
  grey: '#7a7a7a',
} as const;

/** One colour per drone, in scenario order (Okabe-Ito, then Tol's muted extras). */
export const COLOURS = [OI.blue, OI.vermillion, OI.green, OI.purple, OI.orange, OI.sky, '#332288', '#999933', '#882255', '#44AA99'];

export const VECTOR_M_PER_MPS = 3; // a 10 m/s vector is drawn 30 m long
/** The selected drone's vectors are drawn this much larger, so they read at any zoom. */
const SELECTED_VECTOR_GAIN = 2;
/** The background grid never has more lines than this per axis, whatever the zoom. */
const MAX_GRID_LINES = 200;

export interface DrawOptions {
  vectors: boolean;
  fields: boolean;
  trails: boolean;
  routes: boolean;
  /** Line widths and type are multiplied by this (projector mode draws larger). */
  scale: number;
}

/** The D-FFP iso-lines for the current parameters, in the drone frame (x right, y forward). */
export interface FieldShapes {
  levels: number[];
  lines: Float64Array[];
}

/** The drone being inspected, and its step in this pane (null when it has none to show). */
export interface Selection {
  drone: number;
  inspection: Inspection | null;
}

/** Levels drawn: three inside the lobe (above the 0.2 floor) and one omnidirectional ring. */
export const ISO_LEVELS = [0.9, 0.6, 0.3, 0.1];
/** The lobe is filled down to this level, the level the pixel test looks for. */
export const LOBE_FILL_LEVEL = 0.3;
export const LOBE_FILL = 'rgba(230, 159, 0, 0.30)';
/** The square round a stalled drone. */
export const STALL_COLOUR = '#d98c00';
const LOBE_LINE = 'rgba(170, 105, 0, 0.85)';
const LOBE_RING = 'rgba(170, 105, 0, 0.45)';
const FIELD_FILL = { ffp: 'rgba(0, 114, 178, 0.10)', dffp: 'rgba(0, 114, 178, 0.06)' };
const FIELD_RING = 'rgba(0, 114, 178, 0.5)';

/** How each kind of catch is drawn from the inspected drone to the obstacle. */
export const CATCH_STYLE: Record<Catch, { colour: string; dash: number[]; label: string }> = {
  own: { colour: OI.orange, dash: [], label: 'its own lobe' },
  other: { colour: OI.purple, dash: [10, 5], label: "the other's lobe" },
  floor: { colour: OI.sky, dash: [2, 4], label: 'omni floor' },
  omni: { colour: OI.blue, dash: [], label: 'omnidirectional' },
  none: { colour: OI.grey, dash: [1, 6], label: 'out of reach' },
};

/** The three vectors: colour, dash and the letter at the tip. */
export const VECTOR_STYLE = {
  attraction: { colour: OI.blue, dash: [6, 4], letter: 'A', name: 'attraction' },
  repulsion: { colour: OI.vermillion, dash: [], letter: 'R', name: 'repulsion' },
  command: { colour: OI.black, dash: [], letter: 'C', name: 'command' },
} as const;

/** Drone labels that do not cover each other: a label that would overlap one already placed
 * moves down a line, and one that would run off the right edge goes left of its drone. */
export class Labels {
  private boxes: [number, number, number, number][] = [];

  place(ctx: CanvasRenderingContext2D, text: string, x: number, y: number, right: number): void {
    const w = ctx.measureText(text).width;
    const h = Number.parseInt(ctx.font, 10) || 11;
    let lx = x + w > right - 4 ? x - w - 24 : x;
    let ly = y;
    for (let tries = 0; tries < 6; tries++) {
      const hit = this.boxes.some(([bx, by, bw, bh]) => lx < bx + bw && bx < lx + w && ly - h < by && by - bh < ly);
      if (!hit) break;
      ly += h + 2;
    }
    lx = Math.max(2, lx);
    this.boxes.push([lx, ly, w, h]);
    ctx.fillText(text, lx, ly);
  }
}

function nice(m: number): number {
  const steps = [1, 2, 5];
  let best = 1;
  for (let e = 0; e < 7; e++) for (const s of steps) if (s * 10 ** e <= m) best = s * 10 ** e;
  return best;
}

/** An arrow from (x, y) by (dx, dy) px; `letter` is written past its tip. */
export function arrow(
  ctx: CanvasRenderingContext2D,
  x: number,
  y: number,
  dx: number,
  dy: number,
  style: { colour: string; dash: readonly number[]; letter?: string },
  width: number,
): void {
  const len = Math.hypot(dx, dy);
  if (len < 2) return;
  ctx.strokeStyle = style.colour;
  ctx.fillStyle = style.colour;
  ctx.lineWidth = width;
  ctx.setLineDash(style.dash as number[]);
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(x + dx, y + dy);
  ctx.stroke();
  ctx.setLineDash([]);
  const ux = dx / len, uy = dy / len, h = Math.min(6 + 2 * width, len / 2);
  ctx.beginPath();
  ctx.moveTo(x + dx, y + dy);
  ctx.lineTo(x + dx - ux * h - uy * h * 0.5, y + dy - uy * h + ux * h * 0.5);
  ctx.lineTo(x + dx - ux * h + uy * h * 0.5, y + dy - uy * h - ux * h * 0.5);
  ctx.closePath();
  ctx.fill();
  if (style.letter) {
    ctx.font = `bold ${Math.round(9 + 2 * width)}px system-ui, sans-serif`;
    ctx.fillText(style.letter, x + dx + ux * 6 - 4, y + dy + uy * 6 + 4);
  }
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
    if (k === 0) ctx.moveTo(X, Y);
    else ctx.lineTo(X, Y);
  }
  ctx.closePath();
}

/** One drone's field at (px, py) px: the full-repulsion disc, the dashed ring where the field
 * ends and, for D-FFP, the lobe's iso-lines. `pxPerM` is the view's scale. */
export function drawField(
  ctx: CanvasRenderingContext2D,
  px: number,
  py: number,
  heading: number,
  pxPerM: number,
  frDist: number,
  alpha: number,
  field: FieldShapes | null,
  lw: number,
): void {
  ctx.fillStyle = field ? FIELD_FILL.dffp : FIELD_FILL.ffp;
  ctx.beginPath();
  ctx.arc(px, py, frDist * pxPerM, 0, 2 * Math.PI);
  ctx.fill();
  ctx.strokeStyle = FIELD_RING;
  ctx.setLineDash([4, 4]);
  ctx.lineWidth = lw;
  ctx.beginPath();
  ctx.arc(px, py, (frDist + alpha) * pxPerM, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.setLineDash([]);
  if (!field) return;
  field.levels.forEach((level, k) => {
    traceIso(ctx, field.lines[k]!, px, py, heading, pxPerM);
    if (level === LOBE_FILL_LEVEL) {
      ctx.fillStyle = LOBE_FILL;
      ctx.fill();
    }
    ctx.strokeStyle = level > 0.2 ? LOBE_LINE : LOBE_RING;
    ctx.lineWidth = lw;
    ctx.stroke();
  });
}

/** The circle of the collision distance round a drone; thick, dashed and marked while another
 * drone is inside it. */
export function drawSafety(ctx: CanvasRenderingContext2D, px: number, py: number, r: number, violating: boolean, lw: number): void {
  ctx.beginPath();
  ctx.arc(px, py, Math.max(3, r), 0, 2 * Math.PI);
  if (violating) {
    ctx.fillStyle = 'rgba(213, 94, 0, 0.22)';
    ctx.fill();
    ctx.strokeStyle = OI.vermillion;
    ctx.lineWidth = 3 * lw;
    ctx.setLineDash([5, 3]);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = OI.vermillion;
    ctx.font = `bold ${Math.round(14 * lw)}px system-ui, sans-serif`;
    ctx.fillText('!', px + Math.max(3, r) + 2, py + 5);
  } else {
    ctx.strokeStyle = 'rgba(0,0,0,0.35)';
    ctx.lineWidth = lw;
    ctx.stroke();
  }
}

/** The drone icon: an arrowhead along compass heading `h`, filled if it avoids. */
export function drawIcon(
  ctx: CanvasRenderingContext2D,
  px: number,
  py: number,
  h: number,
  size: number,
  colour: string,
  avoids: boolean,
  held: boolean,
  lw: number,
): void {
  const fx = Math.sin(h), fy = -Math.cos(h);
  ctx.beginPath();
  ctx.moveTo(px + fx * size * 1.4, py + fy * size * 1.4);
  ctx.lineTo(px - fx * size * 0.8 - fy * size * 0.8, py - fy * size * 0.8 + fx * size * 0.8);
  ctx.lineTo(px - fx * size * 0.4, py - fy * size * 0.4);
  ctx.lineTo(px - fx * size * 0.8 + fy * size * 0.8, py - fy * size * 0.8 - fx * size * 0.8);
  ctx.closePath();
  ctx.fillStyle = avoids ? colour : '#ffffff';
  ctx.strokeStyle = held ? '#000' : avoids ? '#ffffff' : colour;
  ctx.lineWidth = (held ? 3 : 1.5) * lw;
  ctx.fill();
  ctx.stroke();
}

function drawGrid(ctx: CanvasRenderingContext2D, view: View): void {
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

function drawRoutes(ctx: CanvasRenderingContext2D, scenario: Scenario, view: View, lw: number): void {
  scenario.drones.forEach((d, i) => {
    const r = d.route;
    ctx.strokeStyle = COLOURS[i % COLOURS.length]!;
    ctx.globalAlpha = 0.45;
    ctx.setLineDash([6, 5]);
    ctx.lineWidth = 1.2 * lw;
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
  });
}

function drawTrails(ctx: CanvasRenderingContext2D, pane: Pane, view: View, lw: number): void {
  const st = pane.state;
  const now = pane.tick;
  for (let i = 0; i < pane.n; i++) {
    const t = pane.trails[i]!;
    const upTo = t.countUpTo(now);
    if (upTo < 2) continue;
    ctx.strokeStyle = COLOURS[i % COLOURS.length]!;
    ctx.lineWidth = 2 * lw;
    ctx.beginPath();
    for (let k = 0; k < upTo; k++) {
      const j = t.at(k);
      if (k === 0) ctx.moveTo(view.sx(t.xs[j]!), view.sy(t.ys[j]!));
      else ctx.lineTo(view.sx(t.xs[j]!), view.sy(t.ys[j]!));
    }
    const o = i * STATE.STRIDE;
    if (st[o + STATE.STATUS] !== STATUS.Landed) ctx.lineTo(view.sx(st[o + STATE.X]!), view.sy(st[o + STATE.X + 1]!));
    ctx.stroke();
  }
}

/** The inspected drone: a line to each obstacle it heard (at the heard position), styled by
 * what caught it, with the push it gave; its three vectors, larger, lettered. */
function drawSelection(ctx: CanvasRenderingContext2D, pane: Pane, view: View, sel: Selection, lw: number): void {
  const st = pane.state;
  const o = sel.drone * STATE.STRIDE;
  if (sel.drone >= pane.n || st[o + STATE.STATUS] === STATUS.Landed) return;
  const px = view.sx(st[o + STATE.X]!), py = view.sy(st[o + STATE.X + 1]!);
  // A halo, so the selected drone stands out in both panes.
  ctx.strokeStyle = '#000';
  ctx.lineWidth = 2 * lw;
  ctx.beginPath();
  ctx.arc(px, py, 17 * lw, 0, 2 * Math.PI);
  ctx.stroke();
  const ins = sel.inspection;
  if (!ins) return;
  const e = ins.explanation;
  for (const t of e.obstacles) {
    const style = CATCH_STYLE[t.catch];
    ctx.strokeStyle = style.colour;
    ctx.lineWidth = (t.catch === 'none' ? 1 : 2.5) * lw;
    ctx.setLineDash(style.dash);
    ctx.beginPath();
    ctx.moveTo(px, py);
    ctx.lineTo(view.sx(t.pos[0]), view.sy(t.pos[1]));
    ctx.stroke();
    ctx.setLineDash([]);
  }
  const k = VECTOR_M_PER_MPS * SELECTED_VECTOR_GAIN * view.scale;
  for (const [key, v] of [['attraction', e.attraction], ['repulsion', e.repulsion], ['command', e.command]] as const) {
    arrow(ctx, px, py, v[0] * k, -v[1] * k, VECTOR_STYLE[key], 3 * lw);
  }
  // What each line means, in a box in the corner: at a close approach there is no room by the
  // drones, and the labels would hide them.
  const lines = e.obstacles.slice(0, 6).map((t) => {
    const push = Math.hypot(t.push[0], t.push[1], t.push[2]);
    return { style: CATCH_STYLE[t.catch], text: `${ins.beacons.find((b) => b.index === t.index)?.id ?? t.index}: ${CATCH_STYLE[t.catch].label}, ${push.toFixed(1)} m/s` };
  });
  const rows = [{ style: null, text: `${ins.id} hears (${Math.hypot(...e.command).toFixed(1)} m/s command):` }, ...lines];
  if (!e.obstacles.length) rows.push({ style: null, text: 'nothing within reach' });
  const fs = Math.round(11 * lw);
  ctx.font = `${fs}px system-ui, sans-serif`;
  const boxW = Math.max(...rows.map((r) => ctx.measureText(r.text).width)) + 36;
  const x0 = view.width - boxW - 8, y0 = 8;
  ctx.fillStyle = 'rgba(255,255,255,0.9)';
  ctx.fillRect(x0, y0, boxW, rows.length * (fs + 5) + 6);
  rows.forEach((r, j) => {
    const y = y0 + 4 + (j + 1) * (fs + 5) - 4;
    if (r.style) {
      ctx.strokeStyle = r.style.colour;
      ctx.lineWidth = 2.5 * lw;
      ctx.setLineDash(r.style.dash);
      ctx.beginPath();
      ctx.moveTo(x0 + 6, y - fs / 3);
      ctx.lineTo(x0 + 26, y - fs / 3);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.fillStyle = '#222';
    ctx.fillText(r.text, x0 + (r.style ? 30 : 6), y);
  });
}

export function drawPane(
  ctx: CanvasRenderingContext2D,
  pane: Pane,
  scenario: Scenario,
  view: View,
  params: Params,
  field: FieldShapes | null,
  opt: DrawOptions,
  sel: Selection | null,
): void {
  const st = pane.state;
  const n = scenario.drones.length;
  const W = view.width, H = view.height;
  const lw = opt.scale;
  ctx.fillStyle = '#fbfbf8';
  ctx.fillRect(0, 0, W, H);
  drawGrid(ctx, view);

  // SD-FFP flies D-FFP's field; ORCA and no avoidance have none to draw.
  const key = fieldSection(pane.protocol);
  const section = key === null ? null : params[key];
  const safety = params.metrics.collision_distance_m;
  const live = (i: number) => st[i * STATE.STRIDE + STATE.STATUS] !== STATUS.Landed;
  const avoids = (i: number) => st[i * STATE.STRIDE + STATE.AVOIDS] === 1;

  if (opt.fields && section !== null) {
    for (let i = 0; i < n; i++) {
      if (!live(i) || !avoids(i)) continue;
      const o = i * STATE.STRIDE;
      drawField(ctx, view.sx(st[o + STATE.X]!), view.sy(st[o + STATE.X + 1]!), st[o + STATE.HEADING]!, view.scale, section.fr_dist, section.alpha, field, lw);
    }
  }
  if (opt.routes) drawRoutes(ctx, scenario, view, lw);
  if (opt.trails) drawTrails(ctx, pane, view, lw);

  for (let i = 0; i < n; i++) {
    if (!live(i)) continue;
    const o = i * STATE.STRIDE;
    drawSafety(ctx, view.sx(st[o + STATE.X]!), view.sy(st[o + STATE.X + 1]!), safety * view.scale, st[o + STATE.VIOLATING] === 1, lw);
  }
  if (opt.vectors) {
    const k = VECTOR_M_PER_MPS * view.scale;
    for (let i = 0; i < n; i++) {
      if (!live(i) || !avoids(i) || i === sel?.drone) continue;
      const o = i * STATE.STRIDE;
      const px = view.sx(st[o + STATE.X]!), py = view.sy(st[o + STATE.X + 1]!);
      for (const [key, at] of [['attraction', STATE.ATTRACTION], ['repulsion', STATE.REPULSION], ['command', STATE.COMMAND]] as const) {
        arrow(ctx, px, py, st[o + at]! * k, -st[o + at + 1]! * k, { ...VECTOR_STYLE[key], letter: '' }, 2 * lw);
      }
    }
  }
  if (sel) drawSelection(ctx, pane, view, sel, lw);

  const small = n > 60;
  ctx.font = `${Math.round(11 * lw)}px system-ui, sans-serif`;
  const labels = new Labels();
  for (let i = 0; i < n; i++) {
    const o = i * STATE.STRIDE;
    const px = view.sx(st[o + STATE.X]!), py = view.sy(st[o + STATE.X + 1]!);
    if (!live(i)) {
      ctx.strokeStyle = '#999';
      ctx.lineWidth = 1.5 * lw;
      ctx.beginPath();
      ctx.moveTo(px - 4, py - 4);
      ctx.lineTo(px + 4, py + 4);
      ctx.moveTo(px + 4, py - 4);
      ctx.lineTo(px - 4, py + 4);
      ctx.stroke();
      continue;
    }
    const size = (small ? 6 : 10) * lw;
    drawIcon(ctx, px, py, st[o + STATE.HEADING]!, size, COLOURS[i % COLOURS.length]!, avoids(i), st[o + STATE.HELD] === 1, lw);
    // Stalled (no progress toward its waypoint for metrics.stall_s): an amber square round it.
    const stalled = st[o + STATE.STALLED] === 1;
    if (stalled) {
      const r = size * 1.8;
      ctx.strokeStyle = STALL_COLOUR;
      ctx.lineWidth = 2 * lw;
      ctx.strokeRect(px - r, py - r, 2 * r, 2 * r);
    }
    if (!small) {
      ctx.fillStyle = '#333';
      labels.place(ctx, `${scenario.drones[i]!.id} ${st[o + STATE.X + 2]!.toFixed(0)} m${stalled ? ' stalled' : ''}`, px + 12 * lw, py - 8 * lw, view.width);
    }
  }

  // Scale bar, time and north.
  const bar = nice(110 / view.scale);
  const bx = 14, by = H - 16;
  ctx.strokeStyle = '#222';
  ctx.fillStyle = '#222';
  ctx.lineWidth = 2 * lw;
  ctx.beginPath();
  ctx.moveTo(bx, by);
  ctx.lineTo(bx + bar * view.scale, by);
  ctx.moveTo(bx, by - 5);
  ctx.lineTo(bx, by + 3);
  ctx.moveTo(bx + bar * view.scale, by - 5);
  ctx.lineTo(bx + bar * view.scale, by + 3);
  ctx.stroke();
  ctx.font = `${Math.round(12 * lw)}px system-ui, sans-serif`;
  ctx.fillText(`${bar} m`, bx + 4, by - 6);
  ctx.fillText(`t = ${pane.sim.time().toFixed(1)} s   N ↑`, 12, 18 * lw);
}
