// The drones themselves: an arrowhead along the heading (filled if it avoids, white if it does
// not, outlined black while held), a grey cross once landed, an amber square while stalled.

import type { FrameState } from '../../model/frame';
import type { Spots } from './batch';
import { DOT_RADIUS_PX, TICK_PX } from './lod';
import { COLOURS, STALL_COLOUR, colourOf } from './style';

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

/** Every drone of the frame at its place in `spots`, icons `size` px (`only`: that drone
 * alone). */
export function drawDrones(ctx: CanvasRenderingContext2D, f: FrameState, spots: Spots, size: number, lw: number, only?: number): void {
  const { xs, ys, hs } = spots;
  const from = only ?? 0;
  const n = only === undefined ? spots.n : only + 1;
  // The landed drones, crosses.
  ctx.strokeStyle = '#999';
  ctx.lineWidth = 1.5 * lw;
  ctx.beginPath();
  for (let i = from; i < n; i++) {
    if (!f.landed(i)) continue;
    const px = xs[i]!, py = ys[i]!;
    ctx.moveTo(px - 4, py - 4);
    ctx.lineTo(px + 4, py + 4);
    ctx.moveTo(px + 4, py - 4);
    ctx.lineTo(px - 4, py + 4);
  }
  ctx.stroke();
  // The icons one by one: Skia fills a thousand small shapes faster one at a time than as one
  // path with a thousand parts (measured: 6.6 against 12 ms).
  for (let i = from; i < n; i++) {
    if (!f.landed(i)) drawIcon(ctx, xs[i]!, ys[i]!, hs[i]!, size, COLOURS[colourOf(i)]!, f.avoids(i), f.held(i), lw);
  }
  // Stalled (no progress toward its waypoint for metrics.stall_s): an amber square round it.
  ctx.strokeStyle = STALL_COLOUR;
  ctx.lineWidth = 2 * lw;
  ctx.beginPath();
  const rs = size * 1.8;
  for (let i = from; i < n; i++) if (!f.landed(i) && f.stalled(i)) ctx.rect(xs[i]! - rs, ys[i]! - rs, 2 * rs, 2 * rs);
  ctx.stroke();
}

/** The crowd seen whole: every airborne drone (but `skip`) a dot in its colour, filled if it
 * avoids and white ringed in its colour if not, with a tick along its heading; a black ring
 * while held, an amber square while stalled, a grey cross once landed. One path per colour and
 * kind: a few dozen canvas calls whatever the number of drones, and no per-drone state. */
export function drawDots(ctx: CanvasRenderingContext2D, f: FrameState, spots: Spots, lw: number, skip?: number): void {
  const { xs, ys, hs, n } = spots;
  const r = DOT_RADIUS_PX * lw, tick = TICK_PX * lw;
  const live = (i: number) => i !== skip && !f.landed(i);
  ctx.strokeStyle = '#999';
  ctx.lineWidth = lw;
  ctx.beginPath();
  for (let i = 0; i < n; i++) {
    if (!f.landed(i)) continue;
    ctx.moveTo(xs[i]! - 2, ys[i]! - 2);
    ctx.lineTo(xs[i]! + 2, ys[i]! + 2);
    ctx.moveTo(xs[i]! + 2, ys[i]! - 2);
    ctx.lineTo(xs[i]! - 2, ys[i]! + 2);
  }
  ctx.stroke();
  for (let c = 0; c < COLOURS.length; c++) {
    const colour = COLOURS[c]!;
    // The avoiding drones: filled dots.
    ctx.fillStyle = colour;
    ctx.beginPath();
    for (let i = c; i < n; i += COLOURS.length) {
      if (!live(i) || !f.avoids(i)) continue;
      ctx.moveTo(xs[i]! + r, ys[i]!);
      ctx.arc(xs[i]!, ys[i]!, r, 0, 2 * Math.PI);
    }
    ctx.fill();
    // The others (they fly their routes blind): white dots ringed in the colour.
    ctx.beginPath();
    let blind = false;
    for (let i = c; i < n; i += COLOURS.length) {
      if (!live(i) || f.avoids(i)) continue;
      ctx.moveTo(xs[i]! + r, ys[i]!);
      ctx.arc(xs[i]!, ys[i]!, r, 0, 2 * Math.PI);
      blind = true;
    }
    if (blind) {
      ctx.fillStyle = '#ffffff';
      ctx.fill();
    }
    // The ticks, from the dot's edge along the heading, and the blind drones' rings.
    ctx.beginPath();
    for (let i = c; i < n; i += COLOURS.length) {
      if (!live(i)) continue;
      const fx = Math.sin(hs[i]!), fy = -Math.cos(hs[i]!);
      ctx.moveTo(xs[i]! + fx * r, ys[i]! + fy * r);
      ctx.lineTo(xs[i]! + fx * (r + tick), ys[i]! + fy * (r + tick));
      if (!f.avoids(i)) {
        ctx.moveTo(xs[i]! + r, ys[i]!);
        ctx.arc(xs[i]!, ys[i]!, r, 0, 2 * Math.PI);
      }
    }
    ctx.strokeStyle = colour;
    ctx.lineWidth = 1.5 * lw;
    ctx.stroke();
  }
  // Held (dragged by hand) and stalled drones, each kind in one path.
  ctx.strokeStyle = '#000';
  ctx.lineWidth = 2 * lw;
  ctx.beginPath();
  for (let i = 0; i < n; i++) {
    if (!live(i) || !f.held(i)) continue;
    ctx.moveTo(xs[i]! + r + 2, ys[i]!);
    ctx.arc(xs[i]!, ys[i]!, r + 2, 0, 2 * Math.PI);
  }
  ctx.stroke();
  ctx.strokeStyle = STALL_COLOUR;
  ctx.lineWidth = 1.5 * lw;
  ctx.beginPath();
  const rs = r + 3;
  for (let i = 0; i < n; i++) if (live(i) && f.stalled(i)) ctx.rect(xs[i]! - rs, ys[i]! - rs, 2 * rs, 2 * rs);
  ctx.stroke();
}
