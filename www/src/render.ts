// Canvas drawing of one pane's plan view, in metres with a scale bar. Drawing only: every
// position, vector and iso-line comes from the core. One pass per kind of thing (fields, routes,
// trails, safety circles, vectors, icons), each a function, so each can be batched later.
//
// The palette is Okabe and Ito's, safe for the common colour-vision deficiencies, and no meaning
// rests on colour alone: the vectors differ in dash and label, a violated 10 m circle is thick,
// dashed and marked "!", and the lines to the obstacles a drone hears differ in dash by what
// caught them.

import type { Pane, Trail } from './sim';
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
const FIELD_RING_CROWD = 'rgba(0, 114, 178, 0.3)';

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

/** Up to this many drones each is drawn on its own, in turn, exactly as one would by hand (where
 * two fields or icons overlap, the later one is on top and the tints add up). Beyond it the
 * drones are drawn in batches, one path per kind and colour: the same shapes, a few dozen
 * canvas calls a frame instead of tens of thousands, so 1,000 drones still play smoothly. */
export const PER_DRONE_MAX = 60;
/** Trail points nearer than this to the last one drawn (CSS px) are skipped: invisible. */
const TRAIL_MIN_PX = 1.5;
/** Trail points looked at per pane and frame, all drones together: beyond it each drone's
 * trail is drawn over its most recent points only (1,000 drones: the last 4 s). */
export const TRAIL_DRAW_BUDGET = 40_000;

/** Calls `add(i)` for every drone whose `group(i)` is g, in one path per g (from 0 to
 * `groups` - 1), then `paint(first)` with the group's first drone; -1 leaves a drone out. Up to
 * PER_DRONE_MAX drones each drone is a group of its own, painted in drone order. */
export function batched(
  ctx: CanvasRenderingContext2D,
  n: number,
  groups: number,
  group: (i: number) => number,
  add: (i: number) => void,
  paint: (first: number) => void,
): void {
  if (n <= PER_DRONE_MAX) {
    for (let i = 0; i < n; i++) {
      if (group(i) < 0) continue;
      ctx.beginPath();
      add(i);
      paint(i);
    }
    return;
  }
  for (let g = 0; g < groups; g++) {
    let first = -1;
    for (let i = 0; i < n; i++) {
      if (group(i) !== g) continue;
      if (first < 0) {
        first = i;
        ctx.beginPath();
      }
      add(i);
    }
    if (first >= 0) paint(first);
  }
}

/** The iso-lines are drawn with points at most about this far apart on the screen, CSS px: a
 * lobe a few pixels across needs a dozen points, not 240 (most of a lobe's cost is its points). */
const ISO_STEP_PX = 5;

/** The iso-lines as paths in the drone frame (m, x right, y forward), made once per set of
 * parameters and per level of detail (every 1st, 2nd, 4th … point), placed round each drone
 * with a transform. */
const isoPaths = new WeakMap<FieldShapes, { radius: number; byStride: Map<number, Path2D[]> }>();
function pathsOf(field: FieldShapes, pxPerM: number): Path2D[] {
  let entry = isoPaths.get(field);
  if (!entry) {
    let radius = 0;
    for (const line of field.lines) for (let k = 0; k + 1 < line.length; k += 2) radius = Math.max(radius, Math.hypot(line[k]!, line[k + 1]!));
    entry = { radius, byStride: new Map() };
    isoPaths.set(field, entry);
  }
  const points = Math.max(1, ...field.lines.map((l) => l.length / 2));
  const wanted = Math.max(16, Math.ceil((2 * Math.PI * entry.radius * pxPerM) / ISO_STEP_PX));
  let stride = 1;
  while (stride < 16 && points / (stride * 2) >= wanted) stride *= 2;
  let paths = entry.byStride.get(stride);
  if (!paths) {
    paths = field.lines.map((line) => {
      const p = new Path2D();
      for (let k = 0; k + 1 < line.length; k += 2 * stride) {
        if (k === 0) p.moveTo(line[k]!, line[k + 1]!);
        else p.lineTo(line[k]!, line[k + 1]!);
      }
      p.closePath();
      return p;
    });
    entry.byStride.set(stride, paths);
  }
  return paths;
}
/** One matrix, reused: drone frame (m) to the screen round one drone. */
const placeAt = typeof DOMMatrix === 'undefined' ? null : new DOMMatrix();

/** Where the drones are drawn this frame (CSS px) and their headings, reused frame to frame. */
export class Spots {
  xs = new Float64Array(0);
  ys = new Float64Array(0);
  hs = new Float64Array(0);
  n = 0;

  size(n: number): void {
    if (this.xs.length < n) {
      this.xs = new Float64Array(n);
      this.ys = new Float64Array(n);
      this.hs = new Float64Array(n);
    }
    this.n = n;
  }
}
const single = new Spots();

/** The fields of drones `use(i)` among `spots` (px): the full-repulsion discs, the dashed
 * rings where the fields end and, for D-FFP, the lobes' iso-lines. `pxPerM` is the view's
 * scale. */
export function drawFields(
  ctx: CanvasRenderingContext2D,
  spots: Spots,
  use: (i: number) => boolean,
  pxPerM: number,
  frDist: number,
  alpha: number,
  field: FieldShapes | null,
  lw: number,
): void {
  const { xs, ys, hs, n } = spots;
  const paths = field ? pathsOf(field, pxPerM) : [];
  /** The matrix from drone i's frame (m) to the screen (px). */
  const place = (i: number): DOMMatrix => {
    const m = placeAt!;
    const s = Math.sin(hs[i]!) * pxPerM, c = Math.cos(hs[i]!) * pxPerM;
    // Drone frame (right, forward) to world (east, north), then to the screen (y down).
    m.a = c;
    m.b = s;
    m.c = s;
    m.d = -c;
    m.e = xs[i]!;
    m.f = ys[i]!;
    return m;
  };
  const each = n <= PER_DRONE_MAX;
  // One drone at a time (disc, ring, lobe), or each kind for all of them at once.
  const ranges = each ? n : 1;
  for (let r = 0; r < ranges; r++) {
    const from = each ? r : 0, to = each ? r + 1 : n;
    if (each && !use(r)) continue;
    // The discs one by one: Skia fills many overlapping discs faster so than as one path
    // (whose winding it must work out), and the tints add up as they always did.
    ctx.fillStyle = field ? FIELD_FILL.dffp : FIELD_FILL.ffp;
    for (let i = from; i < to; i++) {
      if (!use(i)) continue;
      ctx.beginPath();
      ctx.arc(xs[i]!, ys[i]!, frDist * pxPerM, 0, 2 * Math.PI);
      ctx.fill();
    }
    // The rings in one path; dashed up to PER_DRONE_MAX drones, beyond it solid and fainter
    // (dashing a thousand rings costs more than the rest of the fields together, and a crowd of
    // dashes reads as noise anyway).
    ctx.strokeStyle = each ? FIELD_RING : FIELD_RING_CROWD;
    if (each) ctx.setLineDash([4, 4]);
    ctx.lineWidth = lw;
    ctx.beginPath();
    for (let i = from; i < to; i++) {
      if (!use(i)) continue;
      ctx.moveTo(xs[i]! + (frDist + alpha) * pxPerM, ys[i]!);
      ctx.arc(xs[i]!, ys[i]!, (frDist + alpha) * pxPerM, 0, 2 * Math.PI);
    }
    ctx.stroke();
    ctx.setLineDash([]);
    if (!field) continue;
    // The lobes, each level in one path (a fill one drone at a time would cost Skia less, but
    // a thousand setTransform calls cost the page more).
    field.levels.forEach((level, k) => {
      // In a crowd only the filled level is drawn: four nested lines round a thousand lobes a
      // few pixels wide are noise, and each costs as much as the fill.
      if (!each && level !== LOBE_FILL_LEVEL) return;
      const all = new Path2D();
      for (let i = from; i < to; i++) if (use(i) && placeAt) all.addPath(paths[k]!, place(i));
      if (level === LOBE_FILL_LEVEL) {
        ctx.fillStyle = LOBE_FILL;
        ctx.fill(all);
      }
      ctx.strokeStyle = level > 0.2 ? LOBE_LINE : LOBE_RING;
      ctx.lineWidth = lw;
      ctx.stroke(all);
    });
  }
}

/** One drone's field at (px, py) px with compass heading `heading` (see drawFields). */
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
  single.size(1);
  single.xs[0] = px;
  single.ys[0] = py;
  single.hs[0] = heading;
  drawFields(ctx, single, () => true, pxPerM, frDist, alpha, field, lw);
}

/** The circle of the collision distance round a drone; thick, dashed and marked while another
 * drone is inside it. */
export function drawSafety(ctx: CanvasRenderingContext2D, px: number, py: number, r: number, violating: boolean, lw: number): void {
  ctx.beginPath();
  safetyPath(ctx, px, py, r);
  paintSafety(ctx, violating, lw);
  if (violating) safetyMark(ctx, px, py, r, lw);
}

function safetyPath(ctx: CanvasRenderingContext2D, px: number, py: number, r: number): void {
  const R = Math.max(3, r);
  ctx.moveTo(px + R, py);
  ctx.arc(px, py, R, 0, 2 * Math.PI);
}

function paintSafety(ctx: CanvasRenderingContext2D, violating: boolean, lw: number): void {
  if (violating) {
    ctx.fillStyle = 'rgba(213, 94, 0, 0.22)';
    ctx.fill();
    ctx.strokeStyle = OI.vermillion;
    ctx.lineWidth = 3 * lw;
    ctx.setLineDash([5, 3]);
    ctx.stroke();
    ctx.setLineDash([]);
  } else {
    ctx.strokeStyle = 'rgba(0,0,0,0.35)';
    ctx.lineWidth = lw;
    ctx.stroke();
  }
}

function safetyMark(ctx: CanvasRenderingContext2D, px: number, py: number, r: number, lw: number): void {
  ctx.fillStyle = OI.vermillion;
  ctx.font = `bold ${Math.round(14 * lw)}px system-ui, sans-serif`;
  ctx.fillText('!', px + Math.max(3, r) + 2, py + 5);
}

/** Adds the drone icon's outline (an arrowhead along compass heading `h`) to the path. */
function iconPath(ctx: CanvasRenderingContext2D, px: number, py: number, h: number, size: number): void {
  const fx = Math.sin(h), fy = -Math.cos(h);
  ctx.moveTo(px + fx * size * 1.4, py + fy * size * 1.4);
  ctx.lineTo(px - fx * size * 0.8 - fy * size * 0.8, py - fy * size * 0.8 + fx * size * 0.8);
  ctx.lineTo(px - fx * size * 0.4, py - fy * size * 0.4);
  ctx.lineTo(px - fx * size * 0.8 + fy * size * 0.8, py - fy * size * 0.8 - fx * size * 0.8);
  ctx.closePath();
}

function paintIcon(ctx: CanvasRenderingContext2D, colour: string, avoids: boolean, held: boolean, lw: number): void {
  ctx.fillStyle = avoids ? colour : '#ffffff';
  ctx.strokeStyle = held ? '#000' : avoids ? '#ffffff' : colour;
  ctx.lineWidth = (held ? 3 : 1.5) * lw;
  ctx.fill();
  ctx.stroke();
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
  ctx.beginPath();
  iconPath(ctx, px, py, h, size);
  paintIcon(ctx, colour, avoids, held, lw);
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

/** The colour index of drone i (drones i, i + 10, i + 20 … share a colour). */
export const colourOf = (i: number) => i % COLOURS.length;

/** `batched` by drone colour, each group stroked in its colour after `style()`. */
function strokeByColour(ctx: CanvasRenderingContext2D, n: number, add: (i: number) => void, style: () => void = () => {}): void {
  batched(ctx, n, COLOURS.length, colourOf, add, (first) => {
    ctx.strokeStyle = COLOURS[colourOf(first)]!;
    style();
    ctx.stroke();
  });
}

function drawRoutes(ctx: CanvasRenderingContext2D, scenario: Scenario, view: View, lw: number): void {
  const drones = scenario.drones;
  ctx.globalAlpha = 0.45;
  ctx.lineWidth = 1.2 * lw;
  // The routes, dashed, and their waypoints, circles.
  strokeByColour(
    ctx,
    drones.length,
    (i) => {
      const r = drones[i]!.route;
      for (let k = 0; k < r.length; k++) {
        const p = r[k]!;
        if (k === 0) ctx.moveTo(view.sx(p[0]), view.sy(p[1]));
        else ctx.lineTo(view.sx(p[0]), view.sy(p[1]));
      }
    },
    () => ctx.setLineDash([6, 5]),
  );
  ctx.setLineDash([]);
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

/** Adds drone i's trail up to step `now` to the path: screen point k of at most `cap` recent
 * ones by `at(k)`, skipping points within TRAIL_MIN_PX of the last one kept; `last` closes it
 * at the drone (null: landed). Shared by the plan and the side view. */
export function addTrail(
  ctx: CanvasRenderingContext2D,
  t: Trail,
  now: number,
  cap: number,
  sx: (j: number) => number,
  sy: (j: number) => number,
  lastX: number | null,
  lastY: number,
): void {
  const upTo = t.countUpTo(now);
  if (upTo < 2) return;
  let lx = 0, ly = 0;
  for (let k = Math.max(0, upTo - cap); k < upTo; k++) {
    const j = t.at(k);
    const x = sx(j), y = sy(j);
    if (k === Math.max(0, upTo - cap)) ctx.moveTo(x, y);
    else if (k === upTo - 1 || Math.abs(x - lx) + Math.abs(y - ly) >= TRAIL_MIN_PX) ctx.lineTo(x, y);
    else continue;
    lx = x;
    ly = y;
  }
  if (lastX !== null) ctx.lineTo(lastX, lastY);
}

/** Trail points drawn per drone in a pane of `n` drones (see TRAIL_DRAW_BUDGET). */
export const trailCap = (n: number) => Math.max(2, Math.floor(TRAIL_DRAW_BUDGET / Math.max(1, n)));

function drawTrails(ctx: CanvasRenderingContext2D, pane: Pane, view: View, spots: Spots, lw: number): void {
  const st = pane.state;
  const now = pane.tick;
  const cap = trailCap(pane.n);
  let t: Trail = pane.trails[0]!;
  const sx = (j: number) => view.sx(t.xs[j]!), sy = (j: number) => view.sy(t.ys[j]!);
  ctx.lineWidth = 2 * lw;
  strokeByColour(ctx, pane.n, (i) => {
    t = pane.trails[i]!;
    const live = st[i * STATE.STRIDE + STATE.STATUS] !== STATUS.Landed;
    addTrail(ctx, t, now, cap, sx, sy, live ? spots.xs[i]! : null, spots.ys[i]!);
  });
}

/** The still part of a pane (ground, grid, routes and waypoints), drawn once per view and kept
 * as a picture: a thousand routes cost a software canvas more than everything that moves. */
interface Background {
  key: string;
  scenario: Scenario | null;
  canvas: HTMLCanvasElement;
}
const backgrounds = new WeakMap<CanvasRenderingContext2D, Background>();

function drawBackground(ctx: CanvasRenderingContext2D, scenario: Scenario, view: View, opt: DrawOptions): void {
  const W = view.width, H = view.height, lw = opt.scale;
  const m = ctx.getTransform();
  const key = `${view.cx} ${view.cy} ${view.scale} ${W} ${H} ${m.a} ${m.d} ${lw} ${opt.routes}`;
  let bg = backgrounds.get(ctx);
  if (!bg && typeof document !== 'undefined') {
    bg = { key: '', scenario: null, canvas: document.createElement('canvas') };
    backgrounds.set(ctx, bg);
  }
  const b = bg?.canvas.getContext('2d', { alpha: false });
  if (!bg || !b) {
    paintBackground(ctx, scenario, view, opt, lw);
    return;
  }
  if (bg.key !== key || bg.scenario !== scenario) {
    bg.canvas.width = Math.max(1, Math.round(W * m.a));
    bg.canvas.height = Math.max(1, Math.round(H * m.d));
    b.setTransform(m.a, 0, 0, m.d, 0, 0);
    paintBackground(b, scenario, view, opt, lw);
    bg.key = key;
    bg.scenario = scenario;
  }
  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(bg.canvas, m.e, m.f);
  ctx.restore();
}

function paintBackground(ctx: CanvasRenderingContext2D, scenario: Scenario, view: View, opt: DrawOptions, lw: number): void {
  ctx.fillStyle = '#fbfbf8';
  ctx.fillRect(0, 0, view.width, view.height);
  drawGrid(ctx, view);
  if (opt.routes) drawRoutes(ctx, scenario, view, lw);
}

/** The vectors drawn for every drone with "vectors" ticked: unlettered, at their state offsets. */
const PLAIN_VECTORS = (['attraction', 'repulsion', 'command'] as const).map((key) => ({
  at: key === 'attraction' ? STATE.ATTRACTION : key === 'repulsion' ? STATE.REPULSION : STATE.COMMAND,
  style: { ...VECTOR_STYLE[key], letter: '' },
}));
/** The drones' screen places, reused by every pane and frame. */
const paneSpots = new Spots();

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
  const H = view.height;
  const lw = opt.scale;
  drawBackground(ctx, scenario, view, opt);

  // SD-FFP flies D-FFP's field; ORCA and no avoidance have none to draw.
  const key = fieldSection(pane.protocol);
  const section = key === null ? null : params[key];
  const safety = params.metrics.collision_distance_m;
  const live = (i: number) => st[i * STATE.STRIDE + STATE.STATUS] !== STATUS.Landed;
  const avoids = (i: number) => st[i * STATE.STRIDE + STATE.AVOIDS] === 1;
  const flag = (i: number, at: number) => st[i * STATE.STRIDE + at] === 1;
  // Every drone's place on the screen, once.
  const spots = paneSpots;
  spots.size(n);
  for (let i = 0; i < n; i++) {
    const o = i * STATE.STRIDE;
    spots.xs[i] = view.sx(st[o + STATE.X]!);
    spots.ys[i] = view.sy(st[o + STATE.X + 1]!);
    spots.hs[i] = st[o + STATE.HEADING]!;
  }
  const { xs, ys, hs } = spots;

  if (opt.fields && section !== null) {
    drawFields(ctx, spots, (i) => live(i) && avoids(i), view.scale, section.fr_dist, section.alpha, field, lw);
  }
  if (opt.trails) drawTrails(ctx, pane, view, spots, lw);

  // The safety circles: the clear ones (group 0), then those another drone is inside (1).
  const r = safety * view.scale;
  batched(
    ctx,
    n,
    2,
    (i) => (!live(i) ? -1 : flag(i, STATE.VIOLATING) ? 1 : 0),
    (i) => safetyPath(ctx, xs[i]!, ys[i]!, r),
    (first) => paintSafety(ctx, flag(first, STATE.VIOLATING), lw),
  );
  for (let i = 0; i < n; i++) if (live(i) && flag(i, STATE.VIOLATING)) safetyMark(ctx, xs[i]!, ys[i]!, r, lw);
  if (opt.vectors) {
    const k = VECTOR_M_PER_MPS * view.scale;
    for (let i = 0; i < n; i++) {
      if (!live(i) || !avoids(i) || i === sel?.drone) continue;
      const o = i * STATE.STRIDE;
      for (const v of PLAIN_VECTORS) arrow(ctx, xs[i]!, ys[i]!, st[o + v.at]! * k, -st[o + v.at + 1]! * k, v.style, 2 * lw);
    }
  }
  if (sel) drawSelection(ctx, pane, view, sel, lw);

  const small = n > PER_DRONE_MAX;
  const size = (small ? 6 : 10) * lw;
  // The landed drones, crosses.
  ctx.strokeStyle = '#999';
  ctx.lineWidth = 1.5 * lw;
  ctx.beginPath();
  for (let i = 0; i < n; i++) {
    if (live(i)) continue;
    const px = xs[i]!, py = ys[i]!;
    ctx.moveTo(px - 4, py - 4);
    ctx.lineTo(px + 4, py + 4);
    ctx.moveTo(px + 4, py - 4);
    ctx.lineTo(px - 4, py + 4);
  }
  ctx.stroke();
  // The icons one by one: Skia fills a thousand small shapes faster one at a time than as one
  // path with a thousand parts (measured: 6.6 against 12 ms).
  for (let i = 0; i < n; i++) {
    if (live(i)) drawIcon(ctx, xs[i]!, ys[i]!, hs[i]!, size, COLOURS[colourOf(i)]!, avoids(i), flag(i, STATE.HELD), lw);
  }
  // Stalled (no progress toward its waypoint for metrics.stall_s): an amber square round it.
  ctx.strokeStyle = STALL_COLOUR;
  ctx.lineWidth = 2 * lw;
  ctx.beginPath();
  const rs = size * 1.8;
  for (let i = 0; i < n; i++) if (live(i) && flag(i, STATE.STALLED)) ctx.rect(xs[i]! - rs, ys[i]! - rs, 2 * rs, 2 * rs);
  ctx.stroke();
  if (!small) {
    ctx.font = `${Math.round(11 * lw)}px system-ui, sans-serif`;
    ctx.fillStyle = '#333';
    const labels = new Labels();
    for (let i = 0; i < n; i++) {
      if (!live(i)) continue;
      const o = i * STATE.STRIDE;
      labels.place(ctx, `${scenario.drones[i]!.id} ${st[o + STATE.X + 2]!.toFixed(0)} m${flag(i, STATE.STALLED) ? ' stalled' : ''}`, xs[i]! + 12 * lw, ys[i]! - 8 * lw, view.width);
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
