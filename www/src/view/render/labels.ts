// The words in a pane: each drone's name and altitude beside it (placed so that no two cover
// each other), the scale bar, the time and north.

import { num, t } from '../../i18n';
import type { FrameState } from '../../model/frame';
import type { Scenario } from '../../types';
import type { Camera } from '../camera';
import { nice } from './background';
import type { Spots } from './batch';
import { font } from './style';

/** A box of the pane's text or a drone, CSS px: left, top, width, height, and what it is. */
export interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
  /** 'label' (placed), 'text' (fixed: the time, a tag, a letter, a box) or 'drone' (an icon). */
  kind: 'label' | 'text' | 'drone';
}

const overlaps = (a: Box, b: Box) => a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;

/** Where a label may go round its anchor, tried in order: beside it right then left, above and
 * below, then the same further out (with a leader line back to the drone). */
const SPOTS: [number, number][] = [
  [1, -1], [-1, -1], [1, 1], [-1, 1], [1, 0], [-1, 0], [0, -1], [0, 1],
];

/** The pane's words laid out so that none covers another or a drone: the fixed ones (the time,
 * the selection's box, the vectors' letters, the limits' tags) and the drones are blocked
 * first, then each label takes the first free place round its drone. The boxes stay readable
 * (`boxes`) for the tests that check nothing overlaps. */
export class Labels {
  readonly boxes: Box[] = [];

  /** Reserves a box (fixed text, or a drone's icon). */
  block(x: number, y: number, w: number, h: number, kind: 'text' | 'drone' = 'text'): void {
    this.boxes.push({ x, y, w, h, kind });
  }

  /** Whether `b` lies inside (0, 0, right, bottom) clear of every box so far. */
  free(b: Box, right = Infinity, bottom = Infinity): boolean {
    return b.x >= 0 && b.y >= 0 && b.x + b.w <= right && b.y + b.h <= bottom && !this.boxes.some((o) => overlaps(b, o));
  }

  /** Draws `text` near (x, y), the drone's centre, `gap` px clear of it; returns its box. */
  place(ctx: CanvasRenderingContext2D, text: string, x: number, y: number, gap: number, right: number, bottom: number): Box {
    const w = ctx.measureText(text).width;
    const h = (Number.parseInt(ctx.font, 10) || 11) + 1;
    let best: Box | null = null;
    let far = false;
    for (let ring = 0; ring < 6 && !best; ring++) {
      const d = gap + ring * (h + 2);
      for (const [sx, sy] of SPOTS) {
        const bx = sx > 0 ? x + d : sx < 0 ? x - d - w : x - w / 2;
        const by = sy === 0 ? y - h / 2 : sy < 0 ? y - d * (sx === 0 ? 1 : 0.6) - h : y + d * (sx === 0 ? 1 : 0.6);
        const b: Box = { x: bx, y: by, w, h, kind: 'label' };
        if (this.free(b, right, bottom)) {
          best = b;
          far = ring > 0;
          break;
        }
      }
    }
    // Nowhere free (a crowd in a corner): beside the drone all the same.
    const b = best ?? { x: Math.max(0, Math.min(x + gap, right - w)), y: Math.max(0, y - gap - h), w, h, kind: 'label' as const };
    this.boxes.push(b);
    if (far) {
      // A leader line from the label back to its drone.
      const save = ctx.strokeStyle;
      ctx.strokeStyle = 'rgba(0,0,0,0.35)';
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(x, y);
      ctx.lineTo(Math.max(b.x, Math.min(x, b.x + w)), Math.max(b.y, Math.min(y, b.y + h)));
      ctx.stroke();
      ctx.strokeStyle = save;
    }
    ctx.fillText(text, b.x, b.y + h - 3);
    return b;
  }
}

/** Each airborne drone's id and altitude (and "stalled"), beside its icon, clear of the other
 * words and drones laid out in `labels`. */
export function drawDroneLabels(ctx: CanvasRenderingContext2D, f: FrameState, spots: Spots, scenario: Scenario, width: number, height: number, lw: number, labels: Labels): void {
  const { xs, ys, n } = spots;
  ctx.font = font(11 * lw);
  ctx.fillStyle = '#333';
  for (let i = 0; i < n; i++) {
    // A drone off the view has no label (it would pile up at the edge).
    if (f.landed(i) || xs[i]! < 0 || xs[i]! > width || ys[i]! < 0 || ys[i]! > height) continue;
    labels.place(ctx, `${scenario.drones[i]!.id} ${num(f.z(i), 0)} m${f.stalled(i) ? ` ${t('label.stalled')}` : ''}`, xs[i]!, ys[i]!, 12 * lw, width, height);
  }
}

/** Blocks each airborne drone's icon (`r` px round its centre) for the labels. */
export function blockDrones(labels: Labels, f: FrameState, spots: Spots, r: number): void {
  for (let i = 0; i < spots.n; i++) if (!f.landed(i)) labels.block(spots.xs[i]! - r, spots.ys[i]! - r, 2 * r, 2 * r, 'drone');
}

/** The scale bar (bottom left), the time and north (top left), blocked in `labels`. */
export function drawScale(ctx: CanvasRenderingContext2D, view: Camera, time: number, lw: number, labels: Labels): void {
  const bar = nice(110 / view.scale);
  const bx = 14, by = view.height - 16;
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
  ctx.font = font(12 * lw);
  const fs = 12 * lw;
  const barText = `${bar} m`, timeText = `t = ${time.toFixed(1)} s   N ↑`;
  ctx.fillText(barText, bx + 4, by - 6);
  ctx.fillText(timeText, 12, 18 * lw);
  labels.block(bx, by - 6 - fs, Math.max(bar * view.scale, ctx.measureText(barText).width + 4), fs + 10);
  labels.block(12, 18 * lw - fs, ctx.measureText(timeText).width, fs + 3);
}
