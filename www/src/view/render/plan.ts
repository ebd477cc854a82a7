// One pane's plan view, in metres with a scale bar, layer by layer: the background (ground, grid,
// routes), the fields and lobes, the trails, the safety circles, the vectors, the selection's
// lines, the drones, their labels and the scale. Drawing only: every position, vector and
// iso-line comes from the core.

import { type ClosestPair, closestPair } from '../../model/closest';
import type { Pane } from '../../model/sim';
import { FIELD_SECTION, type Params, type Scenario } from '../../types';
import type { Camera } from '../camera';
import { Background } from './background';
import { PER_DRONE_MAX, Spots } from './batch';
import { drawDanger, drawPairDistance, drawPairLine } from './danger';
import { drawDrones } from './drones';
import { drawFields, type FieldShapes } from './fields';
import { blockDrones, drawDroneLabels, drawScale, Labels } from './labels';
import { drawSafetyCircles } from './safety';
import { drawSelection, type Selection } from './selection';
import type { DrawOptions } from './style';
import { drawTrails } from './trails';
import { drawVectors } from './vectors';

/** Draws one plan canvas; it keeps that canvas's background picture and the drones' screen
 * places from frame to frame. */
export class PlanPainter {
  readonly #background = new Background();
  readonly #spots = new Spots();
  /** The words and drones of the last frame, as laid out (read by the tests). */
  labels = new Labels();
  /** The closest pair as last drawn (null: fewer than two drones flying). */
  closest: ClosestPair | null = null;

  /** `lobes`: D-FFP's iso-lines, drawn round the drones of a pane that flies D-FFP's field. */
  draw(ctx: CanvasRenderingContext2D, pane: Pane, scenario: Scenario, view: Camera, params: Params, lobes: FieldShapes, opt: DrawOptions, sel: Selection | null): void {
    const f = pane.frame;
    const n = scenario.drones.length;
    const lw = opt.scale;
    this.#background.draw(ctx, scenario, view, opt);
    // Every drone's place on the screen, once.
    const spots = this.#spots;
    spots.size(n);
    for (let i = 0; i < n; i++) {
      spots.xs[i] = view.sx(f.x(i));
      spots.ys[i] = view.sy(f.y(i));
      spots.hs[i] = f.heading(i);
    }
    // The field the pane's protocol flies (SD-FFP flies D-FFP's; ORCA and no avoidance have none).
    const key = FIELD_SECTION[pane.protocol];
    if (opt.fields && key !== null) {
      drawFields(ctx, spots, (i) => !f.landed(i) && f.avoids(i), view.scale, params[key].fr_dist, params[key].alpha, key === 'dffp' ? lobes : null, lw);
    }
    if (opt.trails) drawTrails(ctx, pane, view, spots, lw);
    drawSafetyCircles(ctx, f, spots, params.metrics.collision_distance_m * view.scale, lw);
    if (opt.vectors) drawVectors(ctx, f, spots, view.scale, sel?.drone, lw);
    // The words go where nothing else is: the fixed ones and the drones first, then the labels.
    const labels = new Labels();
    this.labels = labels;
    drawScale(ctx, view, pane.sim.time(), lw, labels);
    this.closest = closestPair(f);
    const cd = params.metrics.collision_distance_m;
    if (this.closest) drawPairLine(ctx, this.closest, spots, cd, lw);
    const small = n > PER_DRONE_MAX;
    if (!small) blockDrones(labels, f, spots, 9 * lw);
    if (sel) drawSelection(ctx, f, view, sel, lw, spots, labels);
    // After the drones' and the letters' places are taken, so that it covers neither.
    if (this.closest) drawPairDistance(ctx, this.closest, spots, cd, lw, labels);
    drawDrones(ctx, f, spots, (small ? 6 : 10) * lw, lw);
    // Over the drones, so that one passing the corner does not hide it; before the labels,
    // which keep clear of it.
    if (this.closest) drawDanger(ctx, this.closest, view.width, view.height, cd, lw, labels);
    if (!small) drawDroneLabels(ctx, f, spots, scenario, view.width, view.height, lw, labels);
  }
}
