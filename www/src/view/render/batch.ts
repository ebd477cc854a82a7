// Drawing many drones cheaply: their screen places computed once a frame (`Spots`), and one
// path per kind and colour beyond a few dozen drones (`batched`).

import { COLOURS, colourOf } from './style';

/** Up to this many drones each is drawn on its own, in turn, exactly as one would by hand (where
 * two fields or icons overlap, the later one is on top and the tints add up). Beyond it the
 * drones are drawn in batches, one path per kind and colour: the same shapes, a few dozen
 * canvas calls a frame instead of tens of thousands, so 1,000 drones still play smoothly. */
export const PER_DRONE_MAX = 60;

/** The groups of the drones being batched (reused: batches do not nest). */
let groupOf = new Int32Array(0);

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
  // Each drone's group worked out once, not once per group.
  if (groupOf.length < n) groupOf = new Int32Array(n);
  const of = groupOf;
  for (let i = 0; i < n; i++) of[i] = group(i);
  for (let g = 0; g < groups; g++) {
    let first = -1;
    for (let i = 0; i < n; i++) {
      if (of[i] !== g) continue;
      if (first < 0) {
        first = i;
        ctx.beginPath();
      }
      add(i);
    }
    if (first >= 0) paint(first);
  }
}

/** `batched` by drone colour, each group stroked in its colour after `style()`. */
export function strokeByColour(ctx: CanvasRenderingContext2D, n: number, add: (i: number) => void, style: () => void = () => {}): void {
  batched(ctx, n, COLOURS.length, colourOf, add, (first) => {
    ctx.strokeStyle = COLOURS[colourOf(first)]!;
    style();
    ctx.stroke();
  });
}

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
