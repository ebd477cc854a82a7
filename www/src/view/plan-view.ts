// One pane's plan: its canvas, its camera (zoom and pan), its painter, and what is under a
// pointer.

import type { ClosestPair } from '../model/closest';
import type { Pane } from '../model/sim';
import type { Params, Scenario } from '../types';
import { Camera } from './camera';
import type { FieldShapes } from './render/fields';
import type { FieldMapShot } from './render/fieldmap';
import { type Drawn, PlanPainter } from './render/plan';
import type { Selection } from './render/selection';
import type { DrawOptions } from './render/style';

/** Drawn over a pane after it, with its camera (the scenario editor's waypoints). */
export type Overlay = (ctx: CanvasRenderingContext2D, pane: number, camera: Camera) => void;

export class PlanView {
  readonly camera = new Camera();
  readonly #painter = new PlanPainter();
  /** The words and drones of the last frame, as laid out. */
  get labels() {
    return this.#painter.labels;
  }

  constructor(readonly canvas: HTMLCanvasElement) {}

  /** The field map as last drawn (null: off, or the pane flies no field). */
  get fieldMap(): FieldMapShot | null {
    return this.#painter.fieldMap.shot;
  }

  /** The closest pair as last drawn, and whether it was drawn red (inside the collision distance). */
  get closest(): ClosestPair | null {
    return this.#painter.closest;
  }

  /** What the last frame drew, at which level of detail. */
  get drawn(): Drawn | null {
    return this.#painter.drawn;
  }

  /** `lod`: at the level of detail the screen allows (false: every drone at full detail). */
  draw(k: number, pane: Pane, scenario: Scenario, params: Params, lobes: FieldShapes, opt: DrawOptions, sel: Selection | null, overlays: readonly Overlay[], lod = true): void {
    const c = this.canvas;
    const ctx = c.getContext('2d');
    if (!ctx) return;
    const dpr = c.width / Math.max(1, c.clientWidth);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.#painter.draw(ctx, pane, scenario, this.camera, params, lobes, opt, sel, lod);
    for (const o of overlays) o(ctx, k, this.camera);
  }

  /** Index of the airborne drone drawn nearest to a canvas point within `radius` px, or -1. */
  nearest(pane: Pane, px: number, py: number, radius: number): number {
    const f = pane.frame;
    const v = this.camera;
    let best = -1, bestD = radius;
    for (let i = 0; i < f.n; i++) {
      if (f.landed(i)) continue;
      const d = Math.hypot(v.sx(f.x(i)) - px, v.sy(f.y(i)) - py);
      if (d <= bestD) {
        bestD = d;
        best = i;
      }
    }
    return best;
  }

  /** A world point (m), in client (page viewport) pixels. */
  toClient(x: number, y: number): { x: number; y: number } {
    const r = this.canvas.getBoundingClientRect();
    return { x: r.left + this.camera.sx(x), y: r.top + this.camera.sy(y) };
  }
}
