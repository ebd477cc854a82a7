// The field view: each plan shaded by the repulsion a test drone would feel at every point,
// with iso-lines. The core works the numbers out (Sim.fieldMap, src/sim/field_map.rs: the
// protocol's own control step at every cell of a grid); this file only draws them: a colour per
// cell, scaled up with smoothing, marching squares for the iso-lines, and a legend.

import { wasmMemory } from '../../core';
import { t } from '../../i18n';
import type { Pane } from '../../model/sim';
import { FIELD_HEAD, FIELD_ROW, type Scenario } from '../../types';
import type { Camera } from '../camera';
import type { Labels } from './labels';
import { font, ISO_LEVELS } from './style';

/** CSS px per cell: a quarter of the screen's resolution along each axis. Smoothing hides the
 * cells; 2 px would cost four times as much for edges that move a pixel. */
export const FIELD_CELL_PX = 4;

/** Viridis (van der Walt and Smith), strong to weak: perceptually even, ordered by lightness, and
 * readable with every common colour-vision deficiency and in grey. Weak fields are light. */
const RAMP = ['#440154', '#482878', '#3e4989', '#31688e', '#26828e', '#1f9e89', '#35b779', '#6ece58', '#b5de2b', '#fde725'];
/** The most a cell covers the ground: drones and their words stay readable over the strongest. */
const MAX_ALPHA = 0.62;
const ISO_COLOUR = 'rgba(20, 20, 40, 0.7)';

/** 256 RGBA entries from weak (0) to full push (255): colour from the ramp, opacity rising
 * over the first fifth so that an empty sky stays the ground's colour. */
function makeLut(): Uint8ClampedArray {
  const lut = new Uint8ClampedArray(256 * 4);
  const rgb = RAMP.map((h) => [1, 3, 5].map((k) => Number.parseInt(h.slice(k, k + 2), 16)));
  for (let k = 0; k < 256; k++) {
    const v = k / 255;
    const pos = (1 - v) * (rgb.length - 1);
    const a = Math.floor(pos), b = Math.min(rgb.length - 1, a + 1), f = pos - a;
    for (let c = 0; c < 3; c++) lut[k * 4 + c] = rgb[a]![c]! * (1 - f) + rgb[b]![c]! * f;
    lut[k * 4 + 3] = k === 0 ? 0 : 255 * MAX_ALPHA * Math.min(1, 0.25 + v * 3.75);
  }
  return lut;
}
const LUT = makeLut();

/** What the last map of a pane was made with: its grid, its test drone and what it heard, and a
 * copy of its values (m/s), for the legend and the tests. */
export interface FieldMapShot {
  x0: number;
  y0: number;
  cell: number;
  nx: number;
  ny: number;
  /** The drone the test drone stands for, or null for one outside the scenario. */
  drone: number | null;
  z: number;
  heading: number;
  targetZ: number;
  floor: number;
  ceiling: number;
  heard: { pos: [number, number, number]; heading: number }[];
  /** The repulsion at full push, m/s: one obstacle in a lobe or a disc. */
  full: number;
  /** Where the legend was drawn, CSS px (null: not yet). */
  legend: { x: number; y: number; w: number; h: number } | null;
  values: Float32Array;
}

/** One plan's field view: it keeps its image buffers from frame to frame. */
export class FieldMapLayer {
  readonly #canvas = document.createElement('canvas');
  #image: ImageData | null = null;
  /** The last map drawn (null: none, the pane's protocol flies no field). */
  shot: FieldMapShot | null = null;

  /** Has the core map pane `pane`'s field over `view` for drone `drone`'s place (null: a drone
   * outside the scenario), keeping a copy. Before reading the pane's frame: the call may grow
   * the core's memory, which detaches every view into it. */
  compute(pane: Pane, view: Camera, drone: number | null): void {
    const nx = Math.ceil(view.width / FIELD_CELL_PX), ny = Math.ceil(view.height / FIELD_CELL_PX);
    const cell = FIELD_CELL_PX / view.scale;
    const x0 = view.wx(0), y0 = view.wy(ny * FIELD_CELL_PX);
    // A pane laid out with no area (a collapsed view, a window being resized) has nothing to map.
    if (nx < 1 || ny < 1) {
      this.shot = null;
      return;
    }
    let head: Float64Array;
    try {
      head = pane.sim.fieldMap(x0, y0, cell, nx, ny, drone, null, null);
    } catch {
      // The core refuses a grid it cannot map (panned or zoomed past the coordinates it
      // accepts, more cells than its cap): the pane then shows no field, as over open sky.
      this.shot = null;
      return;
    }
    const values = new Float32Array(wasmMemory().buffer, pane.sim.fieldPtr(), pane.sim.fieldLen());
    const heard = [];
    for (let k = FIELD_HEAD.STRIDE; k + FIELD_ROW.STRIDE <= head.length; k += FIELD_ROW.STRIDE) {
      const p = k + FIELD_ROW.POS;
      heard.push({ pos: [head[p]!, head[p + 1]!, head[p + 2]!] as [number, number, number], heading: head[k + FIELD_ROW.HEADING]! });
    }
    this.shot = {
      x0, y0, cell, nx, ny, drone, heard, full: head[FIELD_HEAD.PUSH_SCALE]!, legend: null,
      z: head[FIELD_HEAD.Z]!,
      heading: head[FIELD_HEAD.HEADING]!,
      targetZ: head[FIELD_HEAD.TARGET_Z]!,
      floor: head[FIELD_HEAD.FLOOR]!,
      ceiling: head[FIELD_HEAD.CEILING]!,
      values: values.slice(),
    };
  }

  /** Draws the last map computed, iso-lines included, under whatever comes next. */
  draw(ctx: CanvasRenderingContext2D, lw: number): void {
    const s = this.shot;
    if (!s) return;
    this.#paint(ctx, s.values, s.nx, s.ny, s.full);
    drawIsoLines(ctx, s.values, s.nx, s.ny, ISO_LEVELS.map((l) => l * s.full), lw);
  }

  #paint(ctx: CanvasRenderingContext2D, values: Float32Array, nx: number, ny: number, full: number): void {
    const c = this.#canvas;
    if (c.width !== nx || c.height !== ny || !this.#image) {
      c.width = nx;
      c.height = ny;
      this.#image = new ImageData(nx, ny);
    }
    const px = this.#image.data;
    const k255 = 255 / Math.max(full, 1e-9);
    // Row j of the grid runs north: it is image row ny - 1 - j.
    for (let j = 0; j < ny; j++) {
      const row = (ny - 1 - j) * nx * 4;
      for (let i = 0; i < nx; i++) {
        const v = values[j * nx + i]!;
        const k = v <= 0 ? 0 : Math.max(1, Math.min(255, Math.round(v * k255))) * 4;
        const o = row + i * 4;
        px[o] = LUT[k]!;
        px[o + 1] = LUT[k + 1]!;
        px[o + 2] = LUT[k + 2]!;
        px[o + 3] = LUT[k + 3]!;
      }
    }
    c.getContext('2d')?.putImageData(this.#image, 0, 0);
    ctx.save();
    ctx.imageSmoothingEnabled = true;
    ctx.imageSmoothingQuality = 'low';
    ctx.drawImage(c, 0, 0, nx * FIELD_CELL_PX, ny * FIELD_CELL_PX);
    ctx.restore();
  }

  /** The legend: the ramp with the iso-lines' levels (m/s) and whose field it is, in the top
   * corner the fixed words (the time, the selection's box) leave free, the right one first;
   * with both taken, on the right under them. */
  drawLegend(ctx: CanvasRenderingContext2D, view: Camera, scenario: Scenario, lw: number, labels: Labels): void {
    const s = this.shot;
    if (!s) return;
    const w = 132 * lw, barH = 8 * lw, fs = 11 * lw, pad = 6 * lw;
    const who = s.drone === null ? t('fieldmap.free', { z: Math.round(s.z) }) : t('fieldmap.by', { drone: scenario.drones[s.drone]?.id ?? '' });
    ctx.font = font(fs);
    const bw = Math.max(w, ctx.measureText(who).width, ctx.measureText(t('fieldmap.unit')).width) + 2 * pad;
    const bh = fs * 3 + barH + 4 * pad;
    const words = labels.boxes.filter((b) => b.kind === 'text');
    const clear = (x: number, y: number) => !words.some((o) => x < o.x + o.w && o.x < x + bw && y < o.y + o.h && o.y < y + bh);
    const right = view.width - bw - 10 * lw;
    const corner = ([[right, 8 * lw], [8 * lw, 28 * lw]] as const).find(([x, y]) => clear(x, y));
    const below = Math.max(8 * lw, ...words.filter((o) => o.x + o.w > right && o.y < view.height / 2).map((o) => o.y + o.h + 4 * lw));
    const [x, y] = corner ?? [right, below];
    ctx.fillStyle = 'rgba(255, 255, 255, 0.88)';
    ctx.fillRect(x, y, bw, bh);
    ctx.strokeStyle = '#999';
    ctx.lineWidth = lw;
    ctx.strokeRect(x, y, bw, bh);
    ctx.fillStyle = '#222';
    ctx.textBaseline = 'alphabetic';
    ctx.fillText(t('fieldmap.unit'), x + pad, y + pad + fs);
    const bx = x + pad, by = y + 2 * pad + fs;
    for (let k = 0; k < w; k++) {
      const e = Math.round((k / (w - 1)) * 255) * 4;
      ctx.fillStyle = `rgba(${LUT[e]}, ${LUT[e + 1]}, ${LUT[e + 2]}, ${(LUT[e + 3]! / 255).toFixed(3)})`;
      ctx.fillRect(bx + k, by, 1.5, barH);
    }
    ctx.strokeStyle = ISO_COLOUR;
    ctx.strokeRect(bx, by, w, barH);
    ctx.fillStyle = '#222';
    ctx.textAlign = 'center';
    const ticks = [0, ...ISO_LEVELS.map((l) => l * s.full).sort((a, b) => a - b)];
    for (const v of ticks) {
      const tx = bx + (v / s.full) * w;
      ctx.beginPath();
      ctx.moveTo(tx, by);
      ctx.lineTo(tx, by + barH + 2 * lw);
      ctx.stroke();
    }
    // Words only where they fit: the ends and the middle level.
    ctx.fillText('0', bx, by + barH + fs + 2 * lw);
    ctx.fillText(`${Math.round(ISO_LEVELS[1]! * s.full)}`, bx + ISO_LEVELS[1]! * w, by + barH + fs + 2 * lw);
    ctx.textAlign = 'right';
    ctx.fillText(`${Math.round(s.full)}+`, bx + w + pad, by + barH + fs + 2 * lw);
    ctx.textAlign = 'left';
    ctx.fillText(who, x + pad, y + bh - pad);
    labels.block(x, y, bw, bh);
    s.legend = { x, y, w: bw, h: bh };
  }
}

/** The iso-lines of `values` (nx x ny, row j northward, m/s) at `levels`, by marching squares
 * over the cells' centres, in screen px. */
function drawIsoLines(ctx: CanvasRenderingContext2D, values: Float32Array, nx: number, ny: number, levels: number[], lw: number): void {
  const path = new Path2D();
  const c = FIELD_CELL_PX;
  // Screen place of cell (i, j)'s centre.
  const sx = (i: number) => (i + 0.5) * c;
  const sy = (j: number) => (ny - j - 0.5) * c;
  for (const level of levels) {
    for (let j = 0; j + 1 < ny; j++) {
      for (let i = 0; i + 1 < nx; i++) {
        const a = values[j * nx + i]!, b = values[j * nx + i + 1]!;
        const d = values[(j + 1) * nx + i]!, e = values[(j + 1) * nx + i + 1]!;
        const code = (a >= level ? 1 : 0) | (b >= level ? 2 : 0) | (e >= level ? 4 : 0) | (d >= level ? 8 : 0);
        if (code === 0 || code === 15) continue;
        // Where the level crosses each edge: bottom (a-b), right (b-e), top (d-e), left (a-d).
        const at = (p: number, q: number) => (level - p) / (q - p);
        const pts: [number, number][] = [];
        if ((code & 1) !== (code & 2) >> 1) pts.push([sx(i + at(a, b)), sy(j)]);
        if ((code & 2) >> 1 !== (code & 4) >> 2) pts.push([sx(i + 1), sy(j + at(b, e))]);
        if ((code & 8) >> 3 !== (code & 4) >> 2) pts.push([sx(i + at(d, e)), sy(j + 1)]);
        if ((code & 1) !== (code & 8) >> 3) pts.push([sx(i), sy(j + at(a, d))]);
        for (let k = 0; k + 1 < pts.length; k += 2) {
          path.moveTo(pts[k]![0], pts[k]![1]);
          path.lineTo(pts[k + 1]![0], pts[k + 1]![1]);
        }
      }
    }
  }
  ctx.strokeStyle = ISO_COLOUR;
  ctx.lineWidth = lw;
  ctx.stroke(path);
}
