// The fields round the drones: the full-repulsion discs, the dashed rings where the fields end
// and, for D-FFP's field, the lobes' iso-lines (from the core, in the drone frame), placed round
// each drone with a transform.

import { core } from '../../core';
import type { Params } from '../../types';
import { PER_DRONE_MAX, Spots } from './batch';
import { type Detail, FULL } from './lod';
import { ISO_LEVELS, LOBE_FILL, LOBE_FILL_LEVEL } from './style';

const LOBE_LINE = 'rgba(170, 105, 0, 0.85)';
const LOBE_RING = 'rgba(170, 105, 0, 0.45)';
const FIELD_FILL = { ffp: 'rgba(0, 114, 178, 0.10)', dffp: 'rgba(0, 114, 178, 0.06)' };
const FIELD_RING = 'rgba(0, 114, 178, 0.5)';
const FIELD_RING_CROWD = 'rgba(0, 114, 178, 0.3)';

/** The iso-lines are drawn with points at most about this far apart on the screen, CSS px: a
 * lobe a few pixels across needs a dozen points, not 240 (most of a lobe's cost is its points). */
const ISO_STEP_PX = 5;

/** The D-FFP iso-lines for one set of parameters, in the drone frame (m, x right, y forward),
 * with their paths made once per level of detail (every 1st, 2nd, 4th … point). */
export class FieldShapes {
  readonly #radius: number;
  readonly #byStride = new Map<number, Path2D[]>();

  constructor(
    readonly levels: number[],
    readonly lines: Float64Array[],
  ) {
    let radius = 0;
    for (const line of lines) for (let k = 0; k + 1 < line.length; k += 2) radius = Math.max(radius, Math.hypot(line[k]!, line[k + 1]!));
    this.#radius = radius;
  }

  /** The paths, one per level, with enough points for `pxPerM` px per metre. */
  paths(pxPerM: number): Path2D[] {
    const points = Math.max(1, ...this.lines.map((l) => l.length / 2));
    const wanted = Math.max(16, Math.ceil((2 * Math.PI * this.#radius * pxPerM) / ISO_STEP_PX));
    let stride = 1;
    while (stride < 16 && points / (stride * 2) >= wanted) stride *= 2;
    let paths = this.#byStride.get(stride);
    if (!paths) {
      paths = this.lines.map((line) => {
        const p = new Path2D();
        for (let k = 0; k + 1 < line.length; k += 2 * stride) {
          if (k === 0) p.moveTo(line[k]!, line[k + 1]!);
          else p.lineTo(line[k]!, line[k + 1]!);
        }
        p.closePath();
        return p;
      });
      this.#byStride.set(stride, paths);
    }
    return paths;
  }
}

/** Points per iso-line the core computes for the panes' lobes. */
const ISO_POINTS = 240;

/** D-FFP's lobes for parameters `p`, from the core, `points` per iso-line. */
export function lobeShapes(p: Params, points = ISO_POINTS): FieldShapes {
  return new FieldShapes(ISO_LEVELS, ISO_LEVELS.map((l) => core.isoLine(l, p, points)));
}

/** The fields of drones `use(i)` among `spots` (px): the full-repulsion discs, the dashed
 * rings where the fields end and, for D-FFP, the lobes' iso-lines, as far as `detail` allows.
 * `pxPerM` is the view's scale. */
export function drawFields(
  ctx: CanvasRenderingContext2D,
  spots: Spots,
  use: (i: number) => boolean,
  pxPerM: number,
  frDist: number,
  alpha: number,
  field: FieldShapes | null,
  lw: number,
  detail: Detail = FULL,
): void {
  const { xs, ys, hs, n } = spots;
  const paths = field ? field.paths(pxPerM) : [];
  const m = new DOMMatrix();
  /** The matrix from drone i's frame (m) to the screen (px). */
  const place = (i: number): DOMMatrix => {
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
    for (let i = from; i < to && detail.discs; i++) {
      if (!use(i)) continue;
      ctx.beginPath();
      ctx.arc(xs[i]!, ys[i]!, frDist * pxPerM, 0, 2 * Math.PI);
      ctx.fill();
    }
    // The rings in one path; dashed up to PER_DRONE_MAX drones, beyond it solid and fainter
    // (dashing a thousand rings costs more than the rest of the fields together, and a crowd of
    // dashes reads as noise anyway).
    if (detail.rings) {
      const dashed = detail.ringDash;
      ctx.strokeStyle = dashed ? FIELD_RING : FIELD_RING_CROWD;
      if (dashed) ctx.setLineDash([4, 4]);
      ctx.lineWidth = lw;
      ctx.beginPath();
      for (let i = from; i < to; i++) {
        if (!use(i)) continue;
        ctx.moveTo(xs[i]! + (frDist + alpha) * pxPerM, ys[i]!);
        ctx.arc(xs[i]!, ys[i]!, (frDist + alpha) * pxPerM, 0, 2 * Math.PI);
      }
      ctx.stroke();
      if (dashed) ctx.setLineDash([]);
    }
    if (!field || detail.lobes === 'none') continue;
    // The lobes, each level in one path (a fill one drone at a time would cost Skia less, but
    // a thousand setTransform calls cost the page more).
    field.levels.forEach((level, k) => {
      // In a crowd only the filled level is drawn: four nested lines round a thousand lobes a
      // few pixels wide are noise, and each costs as much as the fill.
      if (detail.lobes !== 'all' && level !== LOBE_FILL_LEVEL) return;
      const all = new Path2D();
      for (let i = from; i < to; i++) if (use(i)) all.addPath(paths[k]!, place(i));
      if (level === LOBE_FILL_LEVEL) {
        ctx.fillStyle = LOBE_FILL;
        ctx.fill(all);
      }
      if (detail.lobes === 'fill') return;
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
  const one = new Spots();
  one.size(1);
  one.xs[0] = px;
  one.ys[0] = py;
  one.hs[0] = heading;
  drawFields(ctx, one, () => true, pxPerM, frDist, alpha, field, lw);
}
