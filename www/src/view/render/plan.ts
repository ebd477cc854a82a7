// One pane's plan view, in metres with a scale bar, layer by layer (PLAN_LAYERS, in drawing
// order): the background (ground, grid, routes), the fields and lobes, the trails, the safety
// circles, the vectors, the words' fixed boxes, the selection's lines, the drones, the danger
// read-out and the labels. Each is drawn at the detail its size on the screen allows (lod.ts).
// Drawing only: every position, vector and iso-line comes from the core.

import { type ClosestPair, closestPair } from '../../model/closest';
import type { Pane } from '../../model/sim';
import { FIELD_SECTION, MAX_PAGE_DRONES, type Params, type Scenario } from '../../types';
import type { Camera } from '../camera';
import { Background } from './background';
import { PER_DRONE_MAX, Spots } from './batch';
import { drawDanger, drawPairDistance, drawPairLine } from './danger';
import { drawDots, drawDrones } from './drones';
import { drawField, drawFields, type FieldShapes } from './fields';
import { FieldMapLayer } from './fieldmap';
import { blockDrones, drawDroneLabels, drawScale, Labels } from './labels';
import { type Detail, detailFor, FULL, spacingOf } from './lod';
import { drawSafetyCircles } from './safety';
import { drawSelection, type Selection } from './selection';
import type { DrawOptions } from './style';
import { drawTrails } from './trails';
import { drawVectors } from './vectors';

/** What one layer draws with: the frame, the view and what the level of detail allows. */
export interface PlanFrame {
  ctx: CanvasRenderingContext2D;
  pane: Pane;
  scenario: Scenario;
  view: Camera;
  params: Params;
  lobes: FieldShapes;
  opt: DrawOptions;
  sel: Selection | null;
  /** Every drone's place on the screen this frame. */
  spots: Spots;
  detail: Detail;
  /** The words laid out so far (fixed boxes and drones first, then labels). */
  labels: Labels;
  closest: ClosestPair | null;
  /** Line widths and type scale (projector mode). */
  lw: number;
  /** The field view's map, computed for this frame (shot null when off). */
  fieldMap: FieldMapLayer;
}

/** One layer of the plan: its name (the debug read-out lists the layers drawn) and its drawing. */
export interface PlanLayer {
  name: string;
  draw(f: PlanFrame): void;
}

/** The field the pane's protocol flies (SD-FFP flies D-FFP's; ORCA and no avoidance have none). */
function drawPaneFields(p: PlanFrame): void {
  const f = p.pane.frame;
  const key = FIELD_SECTION[p.pane.protocol];
  if (!p.opt.fields || key === null) return;
  const { fr_dist, alpha } = p.params[key];
  const lobes = key === 'dffp' ? p.lobes : null;
  const d = p.detail;
  // Drawn at less than full detail, the selected drone's field is drawn in full after the rest.
  const s = d.lobes !== 'all' || !d.rings || !d.ringDash || !d.discs ? p.sel?.drone : undefined;
  // A field wholly off the screen is left out (zoomed in on a crowd, most are).
  const { xs, ys } = p.spots;
  const m = (fr_dist + alpha) * p.view.scale, W = p.view.width, H = p.view.height;
  const use = (i: number) => !f.landed(i) && f.avoids(i) && i !== s && xs[i]! > -m && xs[i]! < W + m && ys[i]! > -m && ys[i]! < H + m;
  drawFields(p.ctx, p.spots, use, p.view.scale, fr_dist, alpha, lobes, p.lw, d);
  if (s !== undefined && s < f.n && !f.landed(s) && f.avoids(s)) drawField(p.ctx, p.spots.xs[s]!, p.spots.ys[s]!, p.spots.hs[s]!, p.view.scale, fr_dist, alpha, lobes, p.lw);
}

function drawPaneDrones(p: PlanFrame): void {
  const f = p.pane.frame;
  if (p.detail.drone === 'dot') {
    drawDots(p.ctx, f, p.spots, p.lw, p.sel?.drone);
    // The selected drone as an arrowhead, over the crowd.
    const s = p.sel?.drone;
    if (s !== undefined && s < f.n && !f.landed(s)) drawDrones(p.ctx, f, p.spots, 10 * p.lw, p.lw, s);
  } else drawDrones(p.ctx, f, p.spots, (p.pane.n > PER_DRONE_MAX ? 6 : 10) * p.lw, p.lw);
}

/** The plan's layers in drawing order: a new layer is one more entry, where it belongs. */
export const PLAN_LAYERS: readonly PlanLayer[] = [
  // The background (ground, grid, routes and waypoints) is its own cached picture: drawn by
  // PlanPainter before these.
  { name: 'fieldmap', draw: (p) => p.fieldMap.draw(p.ctx, p.lw) },
  { name: 'fields', draw: drawPaneFields },
  { name: 'trails', draw: (p) => p.opt.trails && drawTrails(p.ctx, p.pane, p.view, p.spots, p.lw, p.detail.drone === 'dot') },
  { name: 'safety', draw: (p) => drawSafetyCircles(p.ctx, p.pane.frame, p.spots, p.params.metrics.collision_distance_m * p.view.scale, p.lw, p.detail.safety) },
  { name: 'vectors', draw: (p) => p.opt.vectors && p.detail.vectors && drawVectors(p.ctx, p.pane.frame, p.spots, p.view.scale, p.sel?.drone, p.lw) },
  {
    // The words go where nothing else is: the fixed ones and the drones first, then the labels.
    name: 'scale',
    draw: (p) => {
      drawScale(p.ctx, p.view, p.pane.sim.time(), p.lw, p.labels);
      if (p.closest) drawPairLine(p.ctx, p.closest, p.spots, p.params.metrics.collision_distance_m, p.lw);
      if (p.detail.labels) blockDrones(p.labels, p.pane.frame, p.spots, 9 * p.lw);
    },
  },
  { name: 'selection', draw: (p) => p.sel && drawSelection(p.ctx, p.pane.frame, p.view, p.sel, p.lw, p.spots, p.labels) },
  { name: 'fieldmap-legend', draw: (p) => p.fieldMap.shot && p.fieldMap.drawLegend(p.ctx, p.view, p.scenario, p.lw, p.labels) },
  // The closest pair's distance once the drones, the selection's vector letters and the legend
  // have their places, so that it covers none of them.
  { name: 'pair-distance', draw: (p) => p.closest && drawPairDistance(p.ctx, p.closest, p.spots, p.params.metrics.collision_distance_m, p.lw, p.labels) },
  { name: 'drones', draw: drawPaneDrones },
  // Over the drones, so that one passing the corner does not hide it; before the labels,
  // which keep clear of it.
  { name: 'danger', draw: (p) => p.closest && drawDanger(p.ctx, p.closest, p.view.width, p.view.height, p.params.metrics.collision_distance_m, p.lw, p.labels) },
  { name: 'labels', draw: (p) => p.detail.labels && drawDroneLabels(p.ctx, p.pane.frame, p.spots, p.scenario, p.view.width, p.view.height, p.lw, p.labels) },
];

/** What the last frame drew (read by the tests and the bench through `dffp.lab.drawn()`). */
export interface Drawn extends Detail {
  /** The typical spacing of the drones in view, CSS px. */
  spacingPx: number;
  inView: number;
  /** The layers' drawing order. */
  order: string[];
}

/** The renderer before the level of detail (`?lod=off`): every layer at full detail but for the
 * crowd measures it had (past PER_DRONE_MAX drones: small icons, no labels, solid rings, one
 * lobe level). */
export function fullDetail(n: number): Detail {
  const crowd = n > PER_DRONE_MAX;
  return { ...FULL, labels: !crowd, ringDash: !crowd, lobes: crowd ? 'one' : 'all' };
}

/** Draws one plan canvas; it keeps that canvas's background picture and the drones' screen
 * places from frame to frame. */
export class PlanPainter {
  readonly #background = new Background();
  readonly #spots = new Spots();
  /** The field view's layer, and the last map it drew (read by the tests). */
  readonly fieldMap = new FieldMapLayer();
  /** The words and drones of the last frame, as laid out (read by the tests). */
  labels = new Labels();
  /** The closest pair as last drawn (null: fewer than two drones flying). */
  closest: ClosestPair | null = null;
  drawn: Drawn | null = null;

  /** `lobes`: D-FFP's iso-lines, drawn round the drones of a pane that flies D-FFP's field;
   * `lod`: at the level of detail (false: every drone at full detail). */
  draw(ctx: CanvasRenderingContext2D, pane: Pane, scenario: Scenario, view: Camera, params: Params, lobes: FieldShapes, opt: DrawOptions, sel: Selection | null, lod = true): void {
    // The field map first: the core's call may move the memory the frame is read from.
    const key = FIELD_SECTION[pane.protocol];
    if (opt.fieldMap && key !== null) this.fieldMap.compute(pane, view, sel?.drone ?? null);
    else this.fieldMap.shot = null;
    const f = pane.frame;
    const n = scenario.drones.length;
    const lw = opt.scale;
    // Every drone's place on the screen, once, and how many are in view.
    const spots = this.#spots;
    spots.size(n);
    let inView = 0;
    for (let i = 0; i < n; i++) {
      const x = view.sx(f.x(i)), y = view.sy(f.y(i));
      spots.xs[i] = x;
      spots.ys[i] = y;
      spots.hs[i] = f.heading(i);
      if (x >= 0 && y >= 0 && x <= view.width && y <= view.height && !f.landed(i)) inView++;
    }
    const field = params[key ?? 'ffp'];
    const spacingPx = spacingOf(view.width, view.height, inView);
    const detail = lod
      ? detailFor({
          spacingPx,
          safetyPx: params.metrics.collision_distance_m * view.scale,
          fieldPx: field.fr_dist * view.scale,
          ringPx: (field.fr_dist + field.alpha) * view.scale,
          drones: n,
          cap: MAX_PAGE_DRONES,
        })
      : fullDetail(n);
    this.#background.draw(ctx, scenario, view, opt, detail);
    const labels = new Labels();
    this.labels = labels;
    this.closest = closestPair(f);
    const frame: PlanFrame = { ctx, pane, scenario, view, params, lobes, opt, sel, spots, detail, labels, closest: this.closest, lw, fieldMap: this.fieldMap };
    for (const layer of PLAN_LAYERS) layer.draw(frame);
    this.drawn = { ...detail, spacingPx, inView, order: ['background', ...PLAN_LAYERS.map((l) => l.name)] };
  }
}
