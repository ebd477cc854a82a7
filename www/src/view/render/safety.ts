// The circles of the collision distance round the drones: thin when clear; thick, dashed and
// marked "!" while another drone is inside.

import type { FrameState } from '../../model/frame';
import { batched, type Spots } from './batch';
import { OI, font } from './style';

export function safetyPath(ctx: CanvasRenderingContext2D, px: number, py: number, r: number): void {
  const R = Math.max(3, r);
  ctx.moveTo(px + R, py);
  ctx.arc(px, py, R, 0, 2 * Math.PI);
}

export function paintSafety(ctx: CanvasRenderingContext2D, violating: boolean, lw: number): void {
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

export function safetyMark(ctx: CanvasRenderingContext2D, px: number, py: number, r: number, lw: number): void {
  ctx.fillStyle = OI.vermillion;
  ctx.font = font(14 * lw, true);
  ctx.fillText('!', px + Math.max(3, r) + 2, py + 5);
}

/** One drone's circle of radius `r` px at (px, py). */
export function drawSafety(ctx: CanvasRenderingContext2D, px: number, py: number, r: number, violating: boolean, lw: number): void {
  ctx.beginPath();
  safetyPath(ctx, px, py, r);
  paintSafety(ctx, violating, lw);
  if (violating) safetyMark(ctx, px, py, r, lw);
}

/** Every airborne drone's circle in `spots`: the clear ones (one batch; left out when `clear`
 * is false), then those another drone is inside, each marked. */
export function drawSafetyCircles(ctx: CanvasRenderingContext2D, f: FrameState, spots: Spots, r: number, lw: number, clear = true): void {
  const { xs, ys, n } = spots;
  batched(
    ctx,
    n,
    2,
    (i) => (f.landed(i) ? -1 : f.violating(i) ? 1 : clear ? 0 : -1),
    (i) => safetyPath(ctx, xs[i]!, ys[i]!, r),
    (first) => paintSafety(ctx, f.violating(first), lw),
  );
  for (let i = 0; i < n; i++) if (!f.landed(i) && f.violating(i)) safetyMark(ctx, xs[i]!, ys[i]!, r, lw);
}
