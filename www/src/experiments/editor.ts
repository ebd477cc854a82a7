// The scenario editor: add and remove drones, drag their waypoints in either pane (double-click
// adds one to the selected drone), set altitudes, `avoids`, `depart_s` and `land` in the panel,
// undo, save as a dffp-scenario/1 file, or start from a preset. Every edit is checked by the
// core and restarts both panes with it at once (a bad edit is refused with the core's message).
// The waypoints are drawn over the panes after they are drawn (an overlay of the panes), not by
// the panes' painter.

import { COLOURS } from '../view/render/style';
import { core } from '../core';
import { t } from '../i18n';
import type { LabModel } from '../model/lab';
import { el } from '../view/dom';
import { errorText } from '../model/errors';
import { showError } from '../view/errors';
import { SCENARIOS, type DroneSpec, type Scenario } from '../types';
import type { Camera } from '../view/camera';
import type { Panes } from '../view/panes';
import { download, fileStem } from './download';
import { scenarioText } from './exports';
import { crossing, overtake, ring } from './presets';

/** How close (px) a pointer must be to grab a waypoint. */
const GRAB_PX = 10;
/** Undo steps kept. */
const UNDO_DEPTH = 200;

type Point = [number, number, number];

const copy = (s: Scenario): Scenario => structuredClone(s);

export class Editor {
  private draft: Scenario | null = null;
  private undoStack: Scenario[] = [];
  private selected = 0;
  private drag: { pointer: number; pane: number; drone: number; point: number; moved: boolean } | null = null;
  readonly panel: HTMLElement;
  private readonly body = el('div', { class: 'ed-body' });

  constructor(
    private readonly model: LabModel,
    private readonly panes: Panes,
    private readonly button: HTMLButtonElement,
  ) {
    this.panel = el('section', { id: 'editor', 'aria-label': t('ed.title'), hidden: '' }, this.body);
    document.getElementById('panes')?.after(this.panel);
    button.addEventListener('click', () => (this.active ? this.close() : this.open()));
    panes.addOverlay((ctx, k, view) => this.drawOverlay(ctx, k, view));
    model.on('loaded', () => {
      // Another scenario loaded (a button, a file): edit that one from now on.
      if (this.draft && JSON.stringify(this.model.lab.scenario) !== JSON.stringify(this.draft)) {
        this.draft = copy(this.model.lab.scenario);
        this.undoStack = [];
        this.selected = Math.min(this.selected, this.draft.drones.length - 1);
        this.render();
      }
    });
    for (const [k, v] of panes.plans.entries()) this.wireCanvas(v.canvas, k);
    document.addEventListener('keydown', (e) => {
      const t = e.target;
      if (!this.active || t instanceof HTMLInputElement || t instanceof HTMLTextAreaElement) return;
      if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'z') {
        e.preventDefault();
        this.undo();
      }
    });
  }

  get active(): boolean {
    return this.draft !== null;
  }

  /** The scenario being edited (a copy). */
  scenario(): Scenario | null {
    return this.draft ? copy(this.draft) : null;
  }

  open(): void {
    this.draft = copy(this.model.lab.scenario);
    this.undoStack = [];
    this.selected = 0;
    this.panel.hidden = false;
    this.button.setAttribute('aria-pressed', 'true');
    this.render();
    this.panes.draw();
  }

  close(): void {
    this.draft = null;
    this.drag = null;
    this.panel.hidden = true;
    this.button.setAttribute('aria-pressed', 'false');
    this.panes.draw();
  }

  /** Checks `next` with the core and, if it is good, makes it the scenario of both panes.
   * Returns the error shown, or null. */
  commit(next: Scenario): string | null {
    if (!this.draft) this.open();
    const before = this.draft!;
    // An edited built-in is no longer the built-in: say so in its name (and in every report).
    if (SCENARIOS.some((b) => b.name === next.name) && JSON.stringify(next) !== JSON.stringify(before)) next.name = `${next.name}-edited`;
    let checked: Scenario;
    try {
      checked = core.checkScenario(next) as Scenario;
    } catch (e) {
      showError(t('err.editor', { e: errorText(e) }));
      this.render();
      this.panes.draw();
      return errorText(e);
    }
    this.undoStack.push(before);
    if (this.undoStack.length > UNDO_DEPTH) this.undoStack.shift();
    this.draft = checked;
    this.selected = Math.max(0, Math.min(this.selected, checked.drones.length - 1));
    const failed = this.model.load(copy(checked));
    this.render();
    return failed;
  }

  /** Edits a copy of the draft with `fn` and commits it. */
  edit(fn: (s: Scenario) => void): string | null {
    if (!this.draft) this.open();
    const next = copy(this.draft!);
    fn(next);
    return this.commit(next);
  }

  undo(): void {
    const prev = this.undoStack.pop();
    if (!prev || !this.draft) return;
    this.draft = prev;
    this.selected = Math.min(this.selected, prev.drones.length - 1);
    showError(null);
    this.model.load(copy(prev));
    this.render();
  }

  /** Starts from a preset: `ring` (N drones), `crossing`, `overtake` (a stream of N). */
  preset(name: 'ring' | 'crossing' | 'overtake', n = name === 'ring' ? 8 : 3): string | null {
    let s: Scenario;
    try {
      s = name === 'ring' ? ring(n) : name === 'crossing' ? crossing() : overtake(n);
    } catch (e) {
      showError(t('err.editor', { e: errorText(e) }));
      return errorText(e);
    }
    if (!this.draft) this.open();
    this.selected = 0;
    return this.commit(s);
  }

  addDrone(): string | null {
    return this.edit((s) => {
      const ids = new Set(s.drones.map((d) => d.id));
      let k = s.drones.length + 1;
      while (ids.has(`uav${k}`)) k++;
      // A new east-bound leg through the middle of the others, offset so that it is visible.
      const xs = s.drones.flatMap((d) => d.route.map((p) => p[0]));
      const ys = s.drones.flatMap((d) => d.route.map((p) => p[1]));
      const cx = xs.length ? (Math.min(...xs) + Math.max(...xs)) / 2 : 0;
      const cy = ys.length ? (Math.min(...ys) + Math.max(...ys)) / 2 + 30 * (s.drones.length % 5) : 0;
      s.drones.push({ id: `uav${k}`, route: [[cx - 150, cy, 40], [cx + 150, cy, 40]], avoids: true, depart_s: 0, land: true });
      this.selected = s.drones.length - 1;
    });
  }

  removeDrone(i: number): string | null {
    return this.edit((s) => {
      s.drones.splice(i, 1);
    });
  }

  /** Sets one field of drone `i` (`id`, `avoids`, `depart_s`, `land`). */
  setDrone<K extends keyof DroneSpec>(i: number, key: K, value: DroneSpec[K]): string | null {
    return this.edit((s) => {
      const d = s.drones[i];
      if (d) d[key] = value;
    });
  }

  /** Moves waypoint `k` of drone `i` (route[0] is the start) to (x, y) and, if given, z. */
  moveWaypoint(i: number, k: number, x: number, y: number, z?: number): string | null {
    return this.edit((s) => {
      const p = s.drones[i]?.route[k];
      if (p) {
        p[0] = x;
        p[1] = y;
        if (z !== undefined) p[2] = z;
      }
    });
  }

  /** Adds a waypoint to drone `i` at (x, y) (the last point's altitude), or 50 m on. */
  addWaypoint(i: number, x?: number, y?: number): string | null {
    return this.edit((s) => {
      const r = s.drones[i]?.route;
      const last = r?.[r.length - 1];
      if (!r || !last) return;
      r.push([x ?? last[0] + 50, y ?? last[1], last[2]]);
    });
  }

  removeWaypoint(i: number, k: number): string | null {
    return this.edit((s) => {
      s.drones[i]?.route.splice(k, 1);
    });
  }

  setName(name: string): string | null {
    return this.edit((s) => {
      s.name = name;
    });
  }

  save(): void {
    if (!this.draft) return;
    try {
      download(`${fileStem(this.draft.name)}.json`, scenarioText(this.draft), 'application/json');
    } catch (e) {
      showError(t('err.editor', { e: errorText(e) }));
    }
  }

  /** The waypoint of any drone within GRAB_PX of a canvas point, the selected drone first. */
  private hit(view: Camera, px: number, py: number): { drone: number; point: number } | null {
    if (!this.draft) return null;
    let best: { drone: number; point: number } | null = null;
    let bestD = GRAB_PX;
    const order = [this.selected, ...this.draft.drones.keys()];
    for (const i of order) {
      this.draft.drones[i]?.route.forEach((p, k) => {
        const d = Math.hypot(view.sx(p[0]) - px, view.sy(p[1]) - py);
        if (d < bestD) {
          bestD = d;
          best = { drone: i, point: k };
        }
      });
    }
    return best;
  }

  private wireCanvas(canvas: HTMLCanvasElement, pane: number): void {
    const at = (e: PointerEvent | MouseEvent) => {
      const r = canvas.getBoundingClientRect();
      return { px: e.clientX - r.left, py: e.clientY - r.top };
    };
    // Capture phase: a waypoint under the pointer is the editor's, not the drone-drag's.
    canvas.addEventListener(
      'pointerdown',
      (e) => {
        if (!this.draft) return;
        const { px, py } = at(e);
        const h = this.hit(this.panes.plans[pane]!.camera, px, py);
        if (!h) return;
        e.stopImmediatePropagation();
        e.preventDefault();
        try {
          canvas.setPointerCapture(e.pointerId);
        } catch {
          /* a synthetic pointer may not be capturable */
        }
        this.selected = h.drone;
        this.drag = { pointer: e.pointerId, pane, drone: h.drone, point: h.point, moved: false };
        this.render();
        this.panes.draw();
      },
      { capture: true },
    );
    canvas.addEventListener(
      'pointermove',
      (e) => {
        const d = this.drag;
        if (!d || d.pointer !== e.pointerId || !this.draft) return;
        e.stopImmediatePropagation();
        const v = this.panes.plans[d.pane]!.camera;
        const { px, py } = at(e);
        const p = this.draft.drones[d.drone]?.route[d.point];
        if (!p) return;
        // Moves the draft only; the panes restart with it when the pointer lets go.
        p[0] = Math.round(v.wx(px) * 10) / 10;
        p[1] = Math.round(v.wy(py) * 10) / 10;
        d.moved = true;
        this.panes.draw();
      },
      { capture: true },
    );
    const up = (e: PointerEvent) => {
      const d = this.drag;
      if (!d || d.pointer !== e.pointerId || !this.draft) return;
      this.drag = null;
      if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
      if (!d.moved) return;
      // The undo step is the scenario before the drag: the lab's, which the drag did not touch.
      const moved = this.draft;
      this.draft = copy(this.model.lab.scenario);
      this.commit(moved);
    };
    canvas.addEventListener('pointerup', up, { capture: true });
    canvas.addEventListener('pointercancel', up, { capture: true });
    canvas.addEventListener('dblclick', (e) => {
      if (!this.draft) return;
      const { px, py } = at(e);
      const v = this.panes.plans[pane]!.camera;
      if (this.hit(v, px, py)) return;
      this.addWaypoint(this.selected, Math.round(v.wx(px) * 10) / 10, Math.round(v.wy(py) * 10) / 10);
    });
  }

  private drawOverlay(ctx: CanvasRenderingContext2D, _pane: number, view: Camera): void {
    if (!this.draft) return;
    ctx.save();
    this.draft.drones.forEach((d, i) => {
      const colour = COLOURS[i % COLOURS.length]!;
      const sel = i === this.selected;
      ctx.strokeStyle = colour;
      ctx.lineWidth = sel ? 3 : 1.5;
      ctx.setLineDash(sel ? [] : [3, 3]);
      ctx.beginPath();
      for (const [k, p] of d.route.entries()) {
        if (k === 0) ctx.moveTo(view.sx(p[0]), view.sy(p[1]));
        else ctx.lineTo(view.sx(p[0]), view.sy(p[1]));
      }
      ctx.stroke();
      ctx.setLineDash([]);
      d.route.forEach((p, k) => {
        const x = view.sx(p[0]), y = view.sy(p[1]);
        ctx.fillStyle = '#fff';
        ctx.strokeStyle = colour;
        ctx.lineWidth = sel ? 2.5 : 1.5;
        ctx.beginPath();
        if (k === 0) ctx.rect(x - 6, y - 6, 12, 12);
        else ctx.arc(x, y, sel ? 7 : 5, 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
        if (sel) {
          ctx.fillStyle = '#222';
          ctx.font = '10px system-ui, sans-serif';
          ctx.fillText(`${k}`, x + 8, y + 12);
        }
      });
    });
    ctx.restore();
  }

  private field(label: string, input: HTMLInputElement, onChange: (v: string) => void): HTMLLabelElement {
    input.addEventListener('change', () => onChange(input.value));
    return el('label', {}, `${label} `, input);
  }

  private numberField(label: string, value: number, onChange: (v: number) => void, size = 6): HTMLLabelElement {
    const input = el('input', { type: 'text', inputmode: 'decimal', size: String(size), value: String(value) });
    return this.field(label, input, (v) => {
      const n = Number(v);
      if (v.trim() === '' || !Number.isFinite(n)) {
        showError(t('ed.notNumber', { what: label, got: v }));
        input.value = String(value);
        return;
      }
      onChange(n);
    });
  }

  /** The panel: presets, the drones, the selected drone's waypoints, undo and save. */
  render(): void {
    const s = this.draft;
    if (!s) return;
    const ringN = el('input', { id: 'ed-ring-n', type: 'text', inputmode: 'numeric', size: '3', value: '8', 'aria-label': t('ed.ringN') });
    const streamN = el('input', { id: 'ed-stream-n', type: 'text', inputmode: 'numeric', size: '3', value: '3', 'aria-label': t('ed.streamN') });
    const button = (id: string, label: string, go: () => void, title = '') => {
      const b = el('button', { id, type: 'button', title }, label);
      b.addEventListener('click', go);
      return b;
    };
    const presets = el(
      'div',
      { class: 'ed-row' },
      el('b', {}, `${t('ed.presets')} `),
      button('ed-ring', t('ed.ring'), () => this.preset('ring', Number(ringN.value)), t('ed.ring.title')),
      ringN,
      button('ed-crossing', t('ed.crossing'), () => this.preset('crossing')),
      button('ed-overtake', t('ed.overtake'), () => this.preset('overtake', Number(streamN.value)), t('ed.overtake.title')),
      streamN,
    );
    const nameIn = el('input', { id: 'ed-name', type: 'text', size: '16', value: s.name });
    const head = el('div', { class: 'ed-row' }, this.field(t('ed.name'), nameIn, (v) => this.setName(v)), this.numberField(t('ed.limit'), s.time_limit_s, (v) => this.edit((x) => { x.time_limit_s = v; })));
    const drones = el('table', { class: 'ed-drones' }, el('tr', {}, ...['', 'id', t('ed.avoids'), t('ed.depart'), t('ed.lands'), t('ed.points'), ''].map((h) => el('th', {}, h))));
    s.drones.forEach((d, i) => {
      const pick = el('input', { type: 'radio', name: 'ed-selected', 'aria-label': t('ed.select', { id: d.id }) });
      pick.checked = i === this.selected;
      pick.addEventListener('change', () => {
        this.selected = i;
        this.render();
        this.panes.draw();
      });
      const id = el('input', { type: 'text', size: '8', value: d.id, 'aria-label': 'id' });
      id.addEventListener('change', () => this.setDrone(i, 'id', id.value));
      const avoids = el('input', { type: 'checkbox', 'aria-label': t('ed.droneAvoids', { id: d.id }) });
      avoids.checked = d.avoids;
      avoids.addEventListener('change', () => this.setDrone(i, 'avoids', avoids.checked));
      const land = el('input', { type: 'checkbox', 'aria-label': t('ed.droneLands', { id: d.id }) });
      land.checked = d.land;
      land.addEventListener('change', () => this.setDrone(i, 'land', land.checked));
      const depart = el('input', { type: 'text', inputmode: 'decimal', size: '5', value: String(d.depart_s), 'aria-label': `${d.id} depart_s` });
      depart.addEventListener('change', () => {
        const v = Number(depart.value);
        if (depart.value.trim() === '' || !Number.isFinite(v)) {
          showError(t('ed.notNumber', { what: `${d.id} depart_s`, got: depart.value }));
          return;
        }
        this.setDrone(i, 'depart_s', v);
      });
      drones.append(el('tr', { 'data-drone': String(i), class: i === this.selected ? 'selected' : '' }, el('td', {}, pick), el('td', {}, id), el('td', {}, avoids), el('td', {}, depart), el('td', {}, land), el('td', { class: 'num' }, String(d.route.length)), el('td', {}, button(`ed-remove-${i}`, '✕', () => this.removeDrone(i), t('ed.remove', { id: d.id })))));
    });
    const sel = s.drones[this.selected];
    const points = el('table', { class: 'ed-points' }, el('tr', {}, ...['#', 'x (m)', 'y (m)', 'z (m)', ''].map((h) => el('th', {}, h))));
    sel?.route.forEach((p: Point, k) => {
      const cell = (c: 0 | 1 | 2) => {
        const input = el('input', { type: 'text', inputmode: 'decimal', size: '7', value: String(p[c]), 'aria-label': t('ed.point', { k, c: 'xyz'[c]! }) });
        input.addEventListener('change', () => {
          const v = Number(input.value);
          if (input.value.trim() === '' || !Number.isFinite(v)) {
            showError(t('ed.notNumber', { what: t('ed.point', { k, c: 'xyz'[c]! }), got: input.value }));
            input.value = String(p[c]);
            return;
          }
          const q: Point = [...p];
          q[c] = v;
          this.moveWaypoint(this.selected, k, q[0], q[1], q[2]);
        });
        return el('td', {}, input);
      };
      points.append(el('tr', {}, el('td', {}, k === 0 ? t('ed.start') : String(k)), cell(0), cell(1), cell(2), el('td', {}, button(`ed-remove-point-${k}`, '✕', () => this.removeWaypoint(this.selected, k), t('ed.removePoint')))));
    });
    const actions = el(
      'div',
      { class: 'ed-row' },
      button('ed-add-drone', t('ed.addDrone'), () => this.addDrone()),
      button('ed-add-point', t('ed.addPoint'), () => this.addWaypoint(this.selected), t('ed.addPoint.title')),
      button('ed-undo', t('ed.undo'), () => this.undo(), 'Ctrl+Z'),
      button('ed-save', t('ed.save'), () => this.save(), t('ed.save.title')),
      button('ed-done', t('ed.done'), () => this.close()),
    );
    (actions.querySelector('#ed-undo') as HTMLButtonElement).disabled = this.undoStack.length === 0;
    actions.querySelector('#ed-save')?.setAttribute('data-nofuzz', '');
    this.body.replaceChildren(
      el('h2', {}, t('ed.title')),
      el('p', { class: 'ed-help' }, t('ed.help')),
      presets,
      head,
      drones,
      el('h3', {}, sel ? t('ed.route', { id: sel.id }) : t('ed.noDrone')),
      points,
      actions,
    );
  }
}
