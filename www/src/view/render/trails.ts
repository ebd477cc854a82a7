// The trails behind the drones, up to the step shown (after stepping back, the points beyond it
// stay in the ring but are not drawn). Shared by the plan and the side view.

import type { Pane, Trail } from '../../model/sim';
import type { Camera } from '../camera';
import { type Spots, strokeByColour } from './batch';

/** Trail points nearer than this to the last one drawn (CSS px) are skipped: invisible. */
const TRAIL_MIN_PX = 1.5;
/** Trail points looked at per pane and frame, all drones together: beyond it each drone's
 * trail is drawn over its most recent points only (1,000 drones: the last 4 s). */
export const TRAIL_DRAW_BUDGET = 40_000;

/** In a crowd (lod.ts) a quarter of the budget, drawn 1 px wide: each trail is a short tail
 * a few pixels long, and a thousand of them cost the rasteriser more than the drones. */
const CROWD_TRAIL_SHARE = 0.25;

/** Trail points drawn per drone in a pane of `n` drones (see TRAIL_DRAW_BUDGET; `crowd`: a
 * crowd's share of it). */
export const trailCap = (n: number, crowd = false) => Math.max(2, Math.floor((TRAIL_DRAW_BUDGET * (crowd ? CROWD_TRAIL_SHARE : 1)) / Math.max(1, n)));

/** Adds drone i's trail up to step `now` to the path: screen point k of at most `cap` recent
 * ones by `at(k)`, skipping points within TRAIL_MIN_PX of the last one kept; `last` closes it
 * at the drone (null: landed). */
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

/** The plan view's trails, each ending at its drone's place in `spots` (`crowd`: short and
 * thin). */
export function drawTrails(ctx: CanvasRenderingContext2D, pane: Pane, view: Camera, spots: Spots, lw: number, crowd = false): void {
  const f = pane.frame;
  const now = pane.tick;
  const cap = trailCap(pane.n, crowd);
  let t: Trail = pane.trails[0]!;
  const sx = (j: number) => view.sx(t.xs[j]!), sy = (j: number) => view.sy(t.ys[j]!);
  ctx.lineWidth = (crowd ? 1 : 2) * lw;
  strokeByColour(ctx, pane.n, (i) => {
    t = pane.trails[i]!;
    addTrail(ctx, t, now, cap, sx, sy, f.landed(i) ? null : spots.xs[i]!, spots.ys[i]!);
  });
}
