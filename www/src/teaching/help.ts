// What is drawn, and how to drive the lab: a first-visit overlay naming everything in the
// panes (dismissed once, remembered), and the help dialog ("?"), which holds the same legend and
// the keyboard shortcuts. The legend's picture is drawn with the panes' own drawing functions,
// so it cannot drift from what the panes show.

import { fillShortcuts } from '../controllers/keyboard';
import { num, t } from '../i18n';
import type { Params } from '../types';
import type { LabModel } from '../model/lab';
import { byId, canvas2d, el } from '../view/dom';
import { drawIcon } from '../view/render/drones';
import { drawField, lobeShapes } from '../view/render/fields';
import { drawSafety } from '../view/render/safety';
import { CATCH_STYLE, COLOURS, GROUND, ISO_LEVELS, VECTOR_M_PER_MPS, VECTOR_STYLE } from '../view/render/style';
import { arrow } from '../view/render/vectors';
import { fillGlossary } from '../view/terms';

/** localStorage key remembering that the overlay was dismissed. */
export const INTRO_KEY = 'dffp-intro-seen';

/** The legend's lines: a swatch class and its words, with the numbers in force (the collision
 * distance, the iso-lines drawn, the vectors' scale). */
function items(p: Params): [string, string][] {
  const [a, b, c, d] = ISO_LEVELS.map((v) => num(v, 1));
  return [
    ['swatch-disc', t('legend.disc')],
    ['swatch-ring', t('legend.ring')],
    ['swatch-lobe', t('legend.lobe', { a: a!, b: b!, c: c!, d: d! })],
    ['swatch-safety', t('legend.safety', { cd: p.metrics.collision_distance_m })],
    ['swatch-a', t('legend.vectors', { k: VECTOR_M_PER_MPS })],
    ['swatch-trail', t('legend.trail')],
    ['swatch-own', t('legend.own')],
    ['swatch-white', t('legend.white')],
    ['swatch-band', t('legend.band')],
  ];
}

/** Draws the legend's picture with the panes' own functions: a D-FFP drone with its field, its
 * trail and its vectors, hearing a non-avoiding drone in its lobe; and, enlarged, two drones
 * inside each other's 10 m circle. */
function drawSpecimen(canvas: HTMLCanvasElement, model: LabModel): void {
  const c2 = canvas2d(canvas, GROUND);
  if (!c2) return;
  const { ctx, w, h } = c2;
  const p = model.params;
  const reach = p.dffp.fr_dist + p.dffp.alpha;
  const scale = (h * 0.44) / reach;
  const x = h * 0.5 + 10, y = h * 0.5, heading = Math.PI / 2;
  const field = lobeShapes(p, 180);
  drawField(ctx, x, y, heading, scale, p.dffp.fr_dist, p.dffp.alpha, field, 1);
  ctx.strokeStyle = COLOURS[0]!;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(x - h * 0.48, y + 22);
  ctx.quadraticCurveTo(x - h * 0.2, y + 2, x, y);
  ctx.stroke();
  // A drone that does not avoid, 80 m ahead, in the lobe: the line of what caught it.
  const ox = x + 80 * scale, oy = y;
  ctx.strokeStyle = CATCH_STYLE.own.colour;
  ctx.lineWidth = 2.5;
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(ox, oy);
  ctx.stroke();
  const k = 3; // px per m/s, larger than the panes' so the picture reads
  arrow(ctx, x, y, 10 * k, -4 * k, VECTOR_STYLE.attraction, 2);
  arrow(ctx, x, y, -18 * k, 0, VECTOR_STYLE.repulsion, 2);
  arrow(ctx, x, y, -8 * k, -4 * k, VECTOR_STYLE.command, 2);
  drawIcon(ctx, x, y, heading, 10, COLOURS[0]!, true, false, 1);
  drawIcon(ctx, ox, oy, -Math.PI / 2, 10, COLOURS[1]!, false, false, 1);
  // The enlarged inset: two drones 8 m apart, each inside the other's 10 m circle.
  const ix = w - 70, iy = h - 52, is = 2.6;
  ctx.strokeStyle = '#bbb';
  ctx.lineWidth = 1;
  ctx.strokeRect(ix - 58, iy - 44, 116, 88);
  drawSafety(ctx, ix - 4 * is, iy, 10 * is, true, 1);
  drawSafety(ctx, ix + 4 * is, iy, 10 * is, true, 1);
  drawIcon(ctx, ix - 4 * is, iy, Math.PI / 2, 7, COLOURS[0]!, true, false, 1);
  drawIcon(ctx, ix + 4 * is, iy, -Math.PI / 2, 7, COLOURS[2]!, true, false, 1);
  // Labels with leader lines.
  ctx.font = '11px system-ui, sans-serif';
  const label = (tx: number, ty: number, ax: number, ay: number, text: string) => {
    ctx.strokeStyle = '#777';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(ax, ay);
    ctx.lineTo(tx - 3, ty - 4);
    ctx.stroke();
    ctx.fillStyle = '#222';
    ctx.fillText(text, tx, ty);
  };
  const tx = x + reach * scale + 40;
  const [a, b, c, d] = ISO_LEVELS.map((v) => num(v, 1));
  label(tx, 16, x + 88 * scale, y - 6, t('specimen.lobe', { a: a!, b: b!, c: c!, d: d! }));
  label(tx, 32, x - p.dffp.fr_dist * scale * 0.6, y - p.dffp.fr_dist * scale * 0.7, t('specimen.disc'));
  label(tx, 48, x - reach * scale * 0.72, y - reach * scale * 0.7, t('specimen.ring'));
  label(tx, 64, x + 40 * scale, y, t('specimen.own'));
  label(tx, 80, ox + 6, oy - 6, t('specimen.white'));
  label(tx, 96, x - 10 * k, y - 3 * k, t('specimen.vectors'));
  label(tx, 112, x - h * 0.35, y + 14, t('specimen.trail'));
  ctx.fillStyle = '#222';
  const cd = p.metrics.collision_distance_m;
  ctx.fillText(t('specimen.inset1', { cd }), ix - 54, iy - 30);
  ctx.fillText(t('specimen.inset2'), ix - 54, iy + 40);
}

function fillLegends(p: Params): void {
  for (const box of document.querySelectorAll<HTMLElement>('[data-legend]')) {
    box.replaceChildren(
      el('canvas', { class: 'specimen', 'aria-hidden': 'true' }),
      el('ul', {}, ...items(p).map(([cls, text]) => el('li', {}, el('span', { class: `swatch ${cls}`, 'aria-hidden': 'true' }), text))),
    );
  }
}

function redrawSpecimens(model: LabModel): void {
  for (const c of document.querySelectorAll<HTMLCanvasElement>('canvas.specimen')) drawSpecimen(c, model);
}

export class Help {
  readonly #model: LabModel;
  readonly #dialog: HTMLDialogElement;
  readonly #intro: HTMLElement;

  constructor(model: LabModel) {
    this.#model = model;
    this.#dialog = byId<HTMLDialogElement>('help');
    this.#intro = byId('intro');
    fillLegends(model.params);
    fillShortcuts(model.params);
    fillGlossary(byId('glossary'));
    byId('help-open').addEventListener('click', () => this.open());
    byId('intro-close').addEventListener('click', () => this.dismissIntro());
    byId('intro-help').addEventListener('click', () => {
      this.dismissIntro();
      this.open();
    });
    // Escape dismisses the overlay wherever the focus is (it is not modal).
    document.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && !this.#intro.hidden) this.dismissIntro();
    });
    this.#dialog.addEventListener('close', () => byId('help-open').focus());
    model.on('changed', () => {
      fillLegends(model.params);
      fillShortcuts(model.params);
      redrawSpecimens(model);
    });
    let seen = false;
    try {
      seen = localStorage.getItem(INTRO_KEY) === '1';
    } catch {
      /* storage may be off (a file:// page in some browsers): show it each visit then */
    }
    if (!seen) this.showIntro();
  }

  showIntro(): void {
    this.#intro.hidden = false;
    redrawSpecimens(this.#model);
    byId('intro-close').focus();
  }

  dismissIntro(): void {
    if (this.#intro.hidden) return;
    this.#intro.hidden = true;
    try {
      localStorage.setItem(INTRO_KEY, '1');
    } catch {
      /* not remembered: it shows again next visit */
    }
  }

  open(): void {
    if (this.#dialog.open) return;
    this.#dialog.showModal();
    redrawSpecimens(this.#model);
  }

  /** Closes whatever is open (the fuzzer's clean-up). */
  closeAll(): void {
    if (this.#dialog.open) this.#dialog.close();
    this.dismissIntro();
  }
}
