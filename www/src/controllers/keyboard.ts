// The keyboard: the shortcuts (one list, which the help dialog prints too), and PhET's keyboard
// drag. Each pane has one focusable button per drone, laid over the drone (a "parallel DOM":
// the canvas itself is a picture to assistive technology); Tab or a number key selects one,
// the arrow keys move it in both panes as a pointer would (held while the key is down, released
// with it), Page Up and Page Down lift and lower it.

import { num, t } from '../i18n';
import type { Clock } from '../model/clock';
import type { LabModel } from '../model/lab';
import type { Inspector } from '../teaching/inspector';
import type { Params } from '../types';
import { byId, el } from '../view/dom';
import type { Panes } from '../view/panes';

/** Drones get their own focusable button up to this many per pane; beyond it the pane canvas
 * takes the focus and the number keys 1 to 9 pick drones. */
export const MAX_DRONE_KEYS = 24;
/** One arrow press moves a drone this far, m (Shift: a fifth of it). */
const KEY_STEP_M = 5;
/** One Page Up / Page Down moves it this far, m. */
const KEY_STEP_Z_M = 2;
/** One [ or ] zooms by this factor; Shift+arrow pans this many px. */
const KEY_ZOOM = 1.25;
const KEY_PAN_PX = 40;

/** What the keys do, [keys, what they do], for the help dialog (the handler below is the one
 * place that does it), with the control period in force and the scenario keys' names. */
function shortcuts(p: Params): [string, string][] {
  const names = Array.from(document.querySelectorAll<HTMLButtonElement>('#scenarios button'))
    .slice(0, 6)
    .map((b) => b.dataset.scenario ?? b.textContent ?? '');
  return [
    [t('key.space'), t('keys.play')],
    ['→', t('keys.forward', { dt: num(p.control.period_s, 1) })],
    ['←', t('keys.back')],
    ['r', t('keys.reset')],
    ['1 – 6', t('keys.scenarios', { names: names.join(', ') })],
    ['+ / −', t('keys.speed')],
    ['i', t('keys.inspector')],
    ['f', t('keys.fit')],
    ['[ / ]', t('keys.zoom')],
    [t('key.shiftArrows'), t('keys.pan')],
    ['p', t('keys.perf')],
    ['?', t('keys.help')],
    ['Tab', t('keys.tab')],
    [t('key.arrows'), t('keys.move', { fine: KEY_STEP_M / 5 })],
    [t('key.page'), t('keys.lift')],
    [t('key.escape'), t('keys.escape')],
  ];
}

function typing(t: EventTarget | null): boolean {
  return t instanceof HTMLInputElement || t instanceof HTMLSelectElement || t instanceof HTMLTextAreaElement || (t instanceof HTMLElement && t.isContentEditable);
}

export class Keyboard {
  readonly #model: LabModel;
  readonly #panes: Panes;
  readonly #clock: Clock;
  readonly #inspector: Inspector;
  readonly #help: () => void;
  readonly #perf: () => void;
  readonly #groups: HTMLElement[];
  #keys: HTMLButtonElement[][] = [];
  /** The arrow keys down now, while a drone is held by the keyboard. */
  #down = new Set<string>();

  constructor(model: LabModel, panes: Panes, clock: Clock, inspector: Inspector, help: () => void, perf: () => void) {
    this.#model = model;
    this.#panes = panes;
    this.#clock = clock;
    this.#inspector = inspector;
    this.#help = help;
    this.#perf = perf;
    this.#groups = Array.from(document.querySelectorAll<HTMLElement>('.pane .drone-keys'));
    document.addEventListener('keydown', (e) => this.#keydown(e));
    document.addEventListener('keyup', (e) => this.#keyup(e));
    window.addEventListener('blur', () => this.#release());
    model.on('loaded', () => this.#build());
    panes.on('frame', () => this.#place());
  }

  /** One button per drone per pane (or the canvas as the one tab stop beyond MAX_DRONE_KEYS). */
  #build(): void {
    this.#release();
    const lab = this.#model.lab;
    const many = lab.n > MAX_DRONE_KEYS;
    this.#keys = this.#groups.map((g, k) => {
      g.textContent = '';
      const canvas = this.#panes.plans[k]?.canvas;
      if (canvas) canvas.tabIndex = many ? 0 : -1;
      if (many) return [];
      return lab.ids.map((id, i) => {
        const b = el('button', {
          type: 'button',
          class: 'drone-key',
          'data-drone': String(i),
          'data-nofuzz': '',
          'aria-label': t('keys.drone', { id }),
        });
        b.addEventListener('focus', () => this.#model.select(i, k));
        b.addEventListener('blur', () => this.#release());
        g.append(b);
        return b;
      });
    });
    this.#place();
  }

  /** Keeps each drone's button over the drone (it shows the focus ring there). */
  #place(): void {
    this.#keys.forEach((list, k) => {
      const p = this.#model.lab.panes[k];
      const v = this.#panes.plans[k]?.camera;
      if (!p || !v) return;
      const f = p.frame;
      list.forEach((b, i) => {
        b.hidden = f.landed(i);
        b.style.transform = `translate(${v.sx(f.x(i)) - 16}px, ${v.sy(f.y(i)) - 16}px)`;
      });
    });
  }

  /** The pane the focus is in, or -1. */
  #focusPane(): number {
    const a = document.activeElement;
    if (!(a instanceof HTMLElement)) return -1;
    const fig = a.closest<HTMLElement>('.pane');
    return fig ? Number(fig.dataset.pane) : -1;
  }

  /** The drone the keyboard moves: the focused drone's button, or the selection when a pane
   * canvas has the focus (many drones). */
  #focusDrone(): number | null {
    const a = document.activeElement;
    if (a instanceof HTMLElement && a.dataset.drone !== undefined) return Number(a.dataset.drone);
    if (a instanceof HTMLCanvasElement && this.#focusPane() >= 0) return this.#model.selected;
    return null;
  }

  #release(): void {
    this.#down.clear();
    this.#model.drop();
  }

  #keydown(e: KeyboardEvent): void {
    if (e.ctrlKey || e.metaKey || e.altKey || typing(e.target)) return;
    // An open dialog has the keys (Escape closes it).
    if (document.querySelector('dialog[open]')) return;
    const model = this.#model;
    const drone = this.#focusDrone();
    const key = e.key;
    const arrows: Record<string, [number, number]> = { ArrowUp: [0, 1], ArrowDown: [0, -1], ArrowLeft: [-1, 0], ArrowRight: [1, 0] };
    if (drone !== null && (key in arrows || key === 'PageUp' || key === 'PageDown')) {
      e.preventDefault();
      const step = e.shiftKey ? KEY_STEP_M / 5 : KEY_STEP_M;
      const [ax, ay] = arrows[key] ?? [0, 0];
      const dz = key === 'PageUp' ? KEY_STEP_Z_M : key === 'PageDown' ? -KEY_STEP_Z_M : 0;
      this.#down.add(key);
      model.nudge(drone, ax * step, ay * step, dz);
      return;
    }
    const pane = this.#focusPane();
    if (/^[1-9]$/.test(key) && pane >= 0) {
      // In a pane the number keys pick drones.
      const i = Number(key) - 1;
      if (i < model.lab.n) {
        e.preventDefault();
        const b = this.#keys[pane]?.[i];
        if (b) b.focus();
        else model.select(i, pane);
      }
      return;
    }
    // A button or link takes its own Space and Enter, except a drone's (it has no action).
    const onControl = e.target instanceof HTMLButtonElement && e.target.dataset.drone === undefined;
    const k = Math.max(0, pane);
    const v = this.#panes.plans[k]!.camera;
    let done = true;
    switch (key) {
      case ' ':
        if (onControl) return;
        this.#clock.setRunning(!this.#clock.running);
        break;
      case 'ArrowRight':
      case 'ArrowLeft':
      case 'ArrowUp':
      case 'ArrowDown':
        if (e.shiftKey) {
          const [ax, ay] = arrows[key]!;
          this.#panes.panBy(k, -ax * KEY_PAN_PX, ay * KEY_PAN_PX);
        } else if (key === 'ArrowRight') {
          this.#clock.setRunning(false);
          this.#clock.stepControl();
        } else if (key === 'ArrowLeft') this.#clock.stepBack();
        else done = false;
        break;
      case 'r':
        model.reload();
        break;
      case '+':
      case '=':
        this.#clock.changeSpeed(1);
        break;
      case '-':
      case '−':
        this.#clock.changeSpeed(-1);
        break;
      case 'i':
        this.#inspector.toggle();
        break;
      case 'f':
        this.#panes.fit();
        break;
      case '[':
      case ']':
        this.#panes.zoomAt(k, key === ']' ? KEY_ZOOM : 1 / KEY_ZOOM, v.width / 2, v.height / 2);
        break;
      case 'p':
        this.#perf();
        break;
      case '?':
        this.#help();
        break;
      case 'Escape':
        if (model.selected !== null) model.select(null);
        else done = false;
        break;
      default:
        if (/^[1-6]$/.test(key)) {
          const b = document.querySelectorAll<HTMLButtonElement>('#scenarios button')[Number(key) - 1];
          if (b) b.click();
        } else done = false;
    }
    if (done) e.preventDefault();
  }

  #keyup(e: KeyboardEvent): void {
    if (!this.#down.has(e.key)) return;
    this.#down.delete(e.key);
    // The drone is let go when the last movement key is released, as a pointer is lifted.
    if (this.#down.size === 0) this.#release();
  }
}

/** The help dialog's shortcut table. */
export function fillShortcuts(p: Params): void {
  const body = byId('shortcuts').querySelector('tbody');
  if (!body) return;
  body.textContent = '';
  for (const [keys, does] of shortcuts(p)) body.append(el('tr', {}, el('th', { scope: 'row' }, keys), el('td', {}, does)));
}
