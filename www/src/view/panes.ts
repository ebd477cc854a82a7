// The panes: one plan view and one side view per pane, their canvases sized to their boxes, the
// cameras zooming and panning together, the drawing options, and one draw of them all. They
// follow the model: a load fits them to the scenario, any other change it shows (a selection, a
// jump, a move by hand) draws them, new parameters give the lobes' new shapes. The frame loop
// draws them every frame, and each drawn frame is a 'frame' event for the parts that follow the
// run on the screen.

import { t } from '../i18n';
import { Emitter } from '../model/events';
import type { LabModel } from '../model/lab';
import { getParam } from '../model/params';
import { byId } from './dom';
import { scenarioText, title } from './names';
import { type Overlay, PlanView } from './plan-view';
import { type FieldShapes, lobeShapes } from './render/fields';
import type { DrawOptions } from './render/style';
import { SideView } from './side-view';
import { MAX_PAGE_DRONES } from '../types';

export class Panes extends Emitter<{ frame: [] }> {
  readonly plans: PlanView[];
  readonly sides: SideView[];
  readonly #opt: DrawOptions = { vectors: false, fields: true, trails: true, routes: true, fieldMap: false, scale: 1, lod: new URLSearchParams(location.search).get('lod') !== 'off' };
  /** The user zoomed or panned: a resize keeps their view instead of fitting again. */
  #userView = false;
  #lobes: FieldShapes;
  readonly #overlays: Overlay[] = [];
  #drawn = 0;
  #firstAt: number | null = null;
  readonly #model: LabModel;

  constructor(model: LabModel) {
    super();
    this.#model = model;
    this.plans = Array.from(document.querySelectorAll<HTMLCanvasElement>('.pane canvas.plan-canvas'), (c) => new PlanView(c));
    this.sides = Array.from(document.querySelectorAll<HTMLCanvasElement>('.pane canvas.side-canvas'), (c) => new SideView(c));
    this.#lobes = lobeShapes(model.params);
    // Opaque canvases (every frame paints the whole ground): the compositor need not blend them
    // with the page, which in software rendering is a good part of a frame.
    for (const c of this.#canvases()) c.getContext('2d', { alpha: false });
    for (const c of this.#canvases()) new ResizeObserver(() => this.resize(false)).observe(c);
    // Where the panes start (the header and the clock wrap differently by width and language):
    // the plans' height follows it, so the metrics stay in view (style.css, --panes-top).
    const top = byId('panes');
    const place = () => document.documentElement.style.setProperty('--panes-top', `${Math.round(top.getBoundingClientRect().top + window.scrollY)}px`);
    new ResizeObserver(place).observe(byId('top'));
    new ResizeObserver(place).observe(byId('transport'));
    model.on('loaded', () => {
      const lab = model.lab;
      byId('description').textContent = scenarioText(lab.scenario.name, lab.scenario.description);
      // Past the page's cap the crowd still flies, drawn at the lowest detail: the page says so.
      const warn = byId('crowd-warning');
      warn.hidden = lab.n <= MAX_PAGE_DRONES;
      warn.textContent = warn.hidden ? '' : t('crowd.over', { n: lab.n, max: MAX_PAGE_DRONES });
      lab.panes.forEach((p, k) => {
        const h = document.getElementById(`pane-title-${k}`);
        if (h) h.textContent = title(p.protocol);
      });
      this.resize(true);
    });
    model.on('changed', () => {
      this.#lobes = lobeShapes(model.params);
    });
    model.on('update', () => this.draw());
  }

  #canvases(): HTMLCanvasElement[] {
    return [...this.plans, ...this.sides].map((v) => v.canvas);
  }

  /** Frames drawn so far, and when the first was. */
  get frames(): number {
    return this.#drawn;
  }
  get firstFrameAt(): number | null {
    return this.#firstAt;
  }

  /** Shows or hides the vectors, the fields, the trails or the field map. */
  setOption(key: 'vectors' | 'fields' | 'trails' | 'fieldMap', on: boolean): void {
    this.#opt[key] = on;
    this.draw();
  }

  /** Draws lines and type `scale` times larger (projector mode). */
  setScale(scale: number): void {
    this.#opt.scale = scale;
  }

  /** Draws `o` over each pane after it. */
  addOverlay(o: Overlay): void {
    this.#overlays.push(o);
  }

  /** Sizes the canvases to their boxes; `refit` also fits the views to the scenario (a load,
   * the Fit button), otherwise the zoom and pan are kept. */
  resize(refit: boolean): void {
    const model = this.#model;
    if (!model.loaded) return;
    const dpr = window.devicePixelRatio || 1;
    for (const c of this.#canvases()) {
      c.width = Math.max(1, Math.round(c.clientWidth * dpr));
      c.height = Math.max(1, Math.round(c.clientHeight * dpr));
    }
    if (refit) this.#userView = false;
    for (const v of this.plans) {
      const c = v.canvas;
      if (!this.#userView) {
        const margin = Math.max(40, getParam(model.params, 'ffp.fr_dist') * 0.5);
        v.camera.fit(model.lab.scenario, c.clientWidth, c.clientHeight, margin);
      } else v.camera.resize(c.clientWidth, c.clientHeight);
    }
    this.draw();
  }

  /** Fits every view to the scenario again (and stops following). */
  fit(): void {
    this.#model.setFollow(false);
    this.resize(true);
  }

  /** Zooms pane `k` by `factor` round canvas point (px, py); the others follow. */
  zoomAt(k: number, factor: number, px: number, py: number): void {
    this.plans[k]?.camera.zoomAt(factor, px, py);
    this.#moved(k);
  }

  /** Pans pane `k` by (dx, dy) px; the others follow. */
  panBy(k: number, dx: number, dy: number): void {
    this.plans[k]?.camera.panBy(dx, dy);
    this.#moved(k);
  }

  /** After pane `k`'s view was zoomed or panned by the user: the other panes take the same view. */
  #moved(k: number): void {
    this.#userView = true;
    const v = this.plans[k]?.camera;
    if (!v) return;
    this.plans.forEach((w, j) => {
      if (j !== k) w.camera.follow(v);
    });
    this.draw();
  }

  /** Frames drones `drones` (a key moment of pane `pane`) in every view: each pane centred on
   * the same drones where it has them, one zoom for all (zoomed in, never out, until their
   * fields, the larger reach, fill most of a pane), so that a pane whose drones are elsewhere
   * (FFP's uav1 far behind in 3D) still shows them. */
  reveal(pane: number, drones: number[]): void {
    const lab = this.#model.lab;
    const v = this.plans[pane]?.camera;
    if (!lab.panes[pane] || !v || !drones.length) return;
    const { ffp, dffp } = this.#model.params;
    const reach = Math.max(ffp.fr_dist + ffp.alpha, dffp.fr_dist + dffp.alpha);
    const boxes = lab.panes.map((p) => {
      const xs = drones.map((i) => p.frame.x(i)), ys = drones.map((i) => p.frame.y(i));
      return { x0: Math.min(...xs), x1: Math.max(...xs), y0: Math.min(...ys), y1: Math.max(...ys) };
    });
    const span = Math.max(...boxes.map((b) => Math.max(b.x1 - b.x0, b.y1 - b.y0))) + 2 * reach;
    v.zoomAt(Math.max(1, (0.9 * Math.min(v.width, v.height)) / span / v.scale), v.width / 2, v.height / 2);
    this.plans.forEach((w, k) => {
      const b = boxes[k];
      if (!b) return;
      if (k !== pane) w.camera.follow(v);
      w.camera.centreOn((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2);
    });
    this.#userView = true;
    this.draw();
  }

  /** What the panes showed when last painted: the frame loop paints them again only when it
   * differs (a still picture, paused, costs no raster at all and leaves the cores to the
   * workers). */
  #painted = '';

  /** Everything the panes' pictures depend on, as one string. */
  #signature(): string {
    const model = this.#model;
    const lab = model.lab;
    const o = this.#opt;
    const cams = this.plans.map((v) => `${v.camera.cx} ${v.camera.cy} ${v.camera.scale} ${v.canvas.width}x${v.canvas.height}`).join(' ');
    const sides = this.sides.map((v) => `${v.canvas.width}x${v.canvas.height}`).join(' ');
    const ticks = lab.panes.map((p) => p.tick).join(' ');
    return `${model.generation} ${model.paramsVersion} ${ticks} ${model.selected} ${model.inspectPane} ${model.follow} ${model.reference()} ${o.vectors}${o.fields}${o.trails}${o.routes}${o.fieldMap} ${o.scale} ${o.lod} ${cams} ${sides} ${document.documentElement.lang} ${this.#overlays.length}`;
  }

  /** The frame loop's draw: the panes are painted again when what they show changed since
   * (the run moved, a view, an option, the selection, the language), and the frame is counted
   * and announced either way. */
  frame(): void {
    if (!this.#model.loaded) return;
    if (this.#signature() !== this.#painted) this.draw();
    else this.#counted();
  }

  /** Draws every pane's plan and side view as the model is now. */
  draw(): void {
    const model = this.#model;
    if (!model.loaded) return;
    this.#painted = this.#signature();
    const lab = model.lab;
    const i = model.selected;
    if (model.follow && i !== null) {
      lab.panes.forEach((p, k) => {
        this.plans[k]?.camera.centreOn(p.frame.x(i), p.frame.y(i));
      });
    }
    const ins = model.inspections();
    lab.panes.forEach((p, k) => {
      const sel = i === null ? null : { drone: i, inspection: ins[k] ?? null };
      this.plans[k]?.draw(k, p, lab.scenario, model.params, this.#lobes, this.#opt, sel, this.#overlays, this.#opt.lod);
      this.sides[k]?.paint(p, lab.scenario, model.reference(), model.params, this.#opt);
    });
    this.#counted();
  }

  #counted(): void {
    this.#drawn++;
    if (this.#firstAt === null) this.#firstAt = performance.now();
    this.emit('frame');
  }

  /** Index of the airborne drone nearest to a canvas point of pane `pane` within `radius` px, or -1. */
  nearestDrone(pane: number, px: number, py: number, radius: number): number {
    const p = this.#model.lab.panes[pane];
    return p ? (this.plans[pane]?.nearest(p, px, py, radius) ?? -1) : -1;
  }

  /** A world point (m) in pane k, in client (page viewport) pixels. */
  worldToClient(pane: number, x: number, y: number): { x: number; y: number } {
    return this.plans[pane]!.toClient(x, y);
  }

  /** Where drone i is drawn in pane k, in client (page viewport) pixels. */
  screenPosition(pane: number, i: number): { x: number; y: number } {
    const f = this.#model.lab.panes[pane]!.frame;
    return this.worldToClient(pane, f.x(i), f.y(i));
  }

  /** Where drone i is drawn in pane k's side view, in client pixels. */
  sideScreenPosition(pane: number, i: number): { x: number; y: number } {
    const f = this.#model.lab.panes[pane]!.frame;
    return this.sides[pane]!.toClient(f.x(i), f.y(i), f.z(i));
  }
}
