// The dangerous moment, impossible to miss: the closest pair of a pane joined by a line with
// their distance written on it, and that distance large in the pane's corner, red with a
// warning sign while the core says the pair is inside the collision distance.

import type { ClosestPair } from '../../model/closest';
import { num, t } from '../../i18n';
import type { Spots } from './batch';
import type { Labels } from './labels';
import { font } from './style';

/** Red for "inside the collision distance" (the page's --bad, on white 6.5:1). */
export const DANGER = '#b3261e';

/** The pair is joined by its line once within this many collision distances: farther apart
 * the line crosses the pane and says little (the read-out still gives the distance). */
const LINE_WITHIN = 5;

/** Draws the line joining pair `c` (screen places in `spots`) while they are within
 * `LINE_WITHIN` collision distances `cd` (m): under the inspector's lines, which say more
 * about the same pair. Its distance is written by `drawPairDistance`, once the drones and the
 * selection's vector letters have their places. */
export function drawPairLine(ctx: CanvasRenderingContext2D, c: ClosestPair, spots: Spots, cd: number, lw: number): void {
  if (c.b < 0 || c.distance > LINE_WITHIN * cd) return;
  const ax = spots.xs[c.a]!, ay = spots.ys[c.a]!, bx = spots.xs[c.b]!, by = spots.ys[c.b]!;
  ctx.save();
  ctx.strokeStyle = c.inside ? DANGER : '#1d1d1b';
  ctx.lineWidth = (c.inside ? 2.5 : 1.5) * lw;
  ctx.setLineDash(c.inside ? [] : [4, 4]);
  ctx.beginPath();
  ctx.moveTo(ax, ay);
  ctx.lineTo(bx, by);
  ctx.stroke();
  ctx.restore();
}

/** Writes the distance of pair `c` beside the middle of its line, on whichever side is clear
 * of the pane's other words and icons (`labels`: the drones, the vector letters), and leaves
 * it out when neither is: the read-out in the corner gives it too. */
export function drawPairDistance(ctx: CanvasRenderingContext2D, c: ClosestPair, spots: Spots, cd: number, lw: number, labels: Labels): void {
  const colour = c.inside ? DANGER : '#1d1d1b';
  const text = `${num(c.distance, 1)} m`;
  if (c.b >= 0 && c.distance <= LINE_WITHIN * cd) {
    const ax = spots.xs[c.a]!, ay = spots.ys[c.a]!, bx = spots.xs[c.b]!, by = spots.ys[c.b]!;
    ctx.save();
    // The distance beside the middle of the line, on a white patch clear of the line.
    const mx = (ax + bx) / 2, my = (ay + by) / 2;
    const len = Math.hypot(bx - ax, by - ay) || 1;
    ctx.font = font(13 * lw, true);
    const w = ctx.measureText(text).width;
    const nx = -(by - ay) / len, ny = (bx - ax) / len;
    const off = 6 * lw + Math.abs(nx) * (w / 2 + 3) + Math.abs(ny) * 9 * lw;
    for (const side of [1, -1]) {
      const ox = side * nx * off, oy = side * ny * off;
      const box = { x: mx + ox - w / 2 - 3, y: my + oy - 9 * lw, w: w + 6, h: 18 * lw, kind: 'text' as const };
      if (!labels.free(box)) continue;
      labels.block(box.x, box.y, box.w, box.h);
      ctx.fillStyle = 'rgba(255,255,255,0.85)';
      ctx.fillRect(box.x, box.y, box.w, box.h);
      ctx.fillStyle = colour;
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText(text, mx + ox, my + oy);
      break;
    }
    ctx.restore();
  }
}

/** Draws the read-out of pair `c` at the bottom right of the pane (the top holds the time and
 * the inspector's key, the bottom left the scale); `cd`: the collision distance, m, written
 * under it while the pair is inside it. Its box is blocked in `labels` so that no drone's
 * label is placed under it. */
export function drawDanger(ctx: CanvasRenderingContext2D, c: ClosestPair, width: number, height: number, cd: number, lw: number, labels: Labels): void {
  const colour = c.inside ? DANGER : '#1d1d1b';
  const text = `${num(c.distance, 1)} m`;
  // The read-out: "closest" over the distance, large; under it, while inside, the limit.
  ctx.save();
  ctx.textAlign = 'right';
  ctx.textBaseline = 'top';
  const x = width - 10 * lw;
  const big = font(28 * lw, true);
  ctx.font = big;
  const main = c.inside ? `⚠ ${text}` : text;
  const head = t('danger.closest');
  const limit = t('danger.inside', { cd });
  ctx.font = font(12 * lw, true);
  const small = Math.max(ctx.measureText(head).width, c.inside ? ctx.measureText(limit).width : 0);
  ctx.font = big;
  const w = Math.max(ctx.measureText(main).width, small, 96 * lw);
  const h = (c.inside ? 62 : 48) * lw;
  const top = height - h - 6 * lw;
  labels.block(x - w - 8 * lw, top, w + 14 * lw, h);
  ctx.fillStyle = c.inside ? 'rgba(255,235,232,0.92)' : 'rgba(255,255,255,0.85)';
  ctx.fillRect(x - w - 8 * lw, top, w + 14 * lw, h);
  if (c.inside) {
    ctx.strokeStyle = DANGER;
    ctx.lineWidth = 2 * lw;
    ctx.strokeRect(x - w - 8 * lw, top, w + 14 * lw, h);
  }
  ctx.fillStyle = colour;
  ctx.font = font(12 * lw, true);
  ctx.fillText(head, x, top + 4 * lw);
  ctx.font = big;
  ctx.fillText(main, x, top + 16 * lw);
  if (c.inside) {
    ctx.font = font(12 * lw, true);
    ctx.fillText(limit, x, top + 46 * lw);
  }
  ctx.restore();
}
