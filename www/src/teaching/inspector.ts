// The step inspector: the selected drone's last control step in numbers, in the pane the user
// picked (a switch shows the other pane's step of the same drone). Every number comes from the
// core's breakdown (model/inspect.ts); the rows follow the run and stand still when it is paused.
// A protocol this page has no breakdown for shows its command only.

import { type Key, num, t } from '../i18n';
import type { LabModel } from '../model/lab';
import { STATUS, type Inspection } from '../types';
import { byId } from '../view/dom';
import { fixed } from '../view/format';
import { shortName } from '../view/names';
import type { Panes } from '../view/panes';
import { termHtml } from '../view/terms';
import { CATCH_STYLE } from '../view/render/style';

const DEG = 180 / Math.PI;
/** The panel is rewritten at most this often while the run plays, ms. */
const REFRESH_MS = 200;

const f = (v: number, d = 2) => fixed(v, d);
const deg = (r: number) => `${f(r * DEG, 1)}°`;
const vec = (v: readonly number[], d = 2) => `(${v.map((x) => f(x, d)).join(', ')})`;
const len = (v: readonly number[]) => Math.hypot(...v);
const optional = (v: number | null) => fixed(v, 3);
/** A glossary term as a row's heading: the rows start in lower case. */
const lower = (s: string) => s.charAt(0).toLocaleLowerCase() + s.slice(1);

/** A table row: its heading, its value (HTML). */
const tr = (h: string, d: string) => `<tr><th scope="row">${h}</th><td>${d}</td></tr>`;

function esc(s: string): string {
  return s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]!);
}


/** Why there is no step to show, in words. */
export function noStepText(model: LabModel, pane: number, drone: number): string {
  const lab = model.lab;
  const p = lab.panes[pane];
  const id = lab.ids[drone] ?? String(drone);
  if (!p) return '';
  if (lab.held?.index === drone) return t('ins.held', { id });
  const code = drone < p.n ? p.frame.status(drone) : undefined;
  const name = Object.entries(STATUS).find(([, v]) => v === code)?.[0].toLowerCase() ?? 'flying';
  const known = ['waiting', 'landing', 'landed', 'hovering'].includes(name) ? name : 'flying';
  return t(`ins.status.${known}` as Key, { id });
}

function rows(ins: Inspection): string {
  const e = ins.explanation;
  const dffp = e.protocol === 'dffp';
  const head =
    `<table class="steps"><caption class="sr-only">${esc(t('ins.own', { id: ins.id }))}</caption><tbody>` +
    tr(t('ins.position'), `${vec(e.pos)} m`) +
    tr(termHtml(lower(t('term.heading')), 'heading'), deg(e.heading)) +
    tr(t('ins.target'), `${vec(e.target)} m, ${t('ins.away', { v: f(e.to_target_m) })}`) +
    tr(termHtml('β', 'beta'), `${num(e.beta, Number.isInteger(e.beta) ? 0 : 1)} <span class="why">(${t(e.beta === 1 ? 'ins.beyond' : 'ins.inside')} ${termHtml('t_dist', 't_dist')}: ${t(e.beta === 1 ? 'ins.full' : 'ins.half')})</span>`) +
    tr(t('ins.attraction'), `${vec(e.attraction)} m/s, ${f(len(e.attraction))} m/s`) +
    `</tbody></table>`;
  let obstacles = '';
  if (e.obstacles.length > 0) {
    const cols = e.obstacles.map((_, k) => ins.beacons[k]!);
    const th = cols.map((b) => `<th scope="col">${esc(b.id)}</th>`).join('');
    const row = (label: string, cells: string[], unit = '') =>
      `<tr><th scope="row">${label}${unit ? ` <span class="unit">${unit}</span>` : ''}</th>${cells.map((c) => `<td>${c}</td>`).join('')}</tr>`;
    const o = e.obstacles;
    obstacles =
      `<div class="scroll"><table class="obstacles"><caption>${t('ins.heard')}</caption>` +
      `<thead><tr><th scope="col">${t('ins.obstacle')}</th>${th}</tr></thead><tbody>` +
      row(t(cols.some((b) => b.track) ? 'ins.posTracked' : 'ins.heardPos'), o.map((x) => vec(x.pos, 1)), 'm') +
      row(t('ins.heardHeading'), o.map((x) => deg(x.heading))) +
      row(t('ins.beaconAge'), cols.map((b) => f(b.age_s)), 's') +
      row(t('ins.beaconNoise'), cols.map((b) => vec(b.noise)), 'm') +
      (cols.some((b) => b.track)
        ? row(t('ins.beaconPos'), cols.map((b) => (b.track ? vec(b.track.heard_pos, 1) : '')), 'm') +
          row(t('ins.trackedVel'), cols.map((b) => (b.track ? vec(b.track.vel) : '')), 'm/s') +
          row(t('ins.trackedSigma'), cols.map((b) => (b.track ? `${f(b.track.pos_sigma_m)} m, ${f(b.track.vel_sigma_m_s)} m/s` : '')))
        : '') +
      row(t('ins.distance'), o.map((x) => f(x.distance)), 'm') +
      row('γ(d)', o.map((x) => f(x.gamma, 3))) +
      row(t('ins.thetaSelf'), o.map((x) => deg(x.theta_self))) +
      row(t('ins.thetaOther'), o.map((x) => deg(x.theta_other))) +
      (dffp
        ? row(t('ins.f1'), o.map((x) => optional(x.f1))) +
          row(t('ins.f2'), o.map((x) => optional(x.f2))) +
          row('max(F1, F2)', o.map((x) => optional(x.f_max))) +
          row(t('ins.zReduction'), o.map((x) => optional(x.z_factor)))
        : '') +
      row(termHtml(lower(t('term.strength')), 'strength'), o.map((x) => f(x.strength, 3))) +
      row(t('ins.caught'), o.map((x) => `<span class="catch catch-${x.catch}">${CATCH_STYLE[x.catch].label}</span>`)) +
      row(t('ins.push'), o.map((x) => `${vec(x.push)}<br>${f(len(x.push))}`), 'm/s') +
      `</tbody></table></div>`;
  } else {
    obstacles = `<p class="why">${ins.heard_beyond ? t('ins.noneBeyond', { n: ins.heard_beyond }) : t('ins.none')}</p>`;
  }
  const beyond = e.obstacles.length > 0 && ins.heard_beyond > 0 ? `<p class="why">${t('ins.more', { n: ins.heard_beyond })}</p>` : '';
  const max = ins.input.params.max_speed ?? 10;
  const tail =
    `<table class="steps"><caption class="sr-only">${t('ins.sum')}</caption><tbody>` +
    tr(t('ins.repulsion'), `${vec(e.repulsion)} m/s, ${f(len(e.repulsion))} m/s <span class="why">(${t('ins.scale', { v: f(e.push_scale, 1) })})</span>`) +
    tr(t('ins.attRep'), `${vec(e.sum)} m/s, ${f(e.sum_speed)} m/s`) +
    tr(t('ins.clamp'), t(e.clamped ? 'ins.clamped' : 'ins.kept', { v: f(max, 1) })) +
    tr(t('ins.command'), `<b>${vec(e.command)} m/s</b>, ${f(len(e.command))} m/s`) +
    tr(termHtml(lower(t('term.yaw')), 'yaw'), deg(e.yaw)) +
    (dffp
      ? tr(t('ins.limits'), t('ins.limitsValue', { f0: f(e.limits_before.floor, 1), c0: f(e.limits_before.ceiling, 1), f1: f(e.limits_after.floor, 1), c1: f(e.limits_after.ceiling, 1) })) +
        tr(t('ins.zReduction'), e.z_reduction === null ? t('ins.zNone') : t('ins.zFactor', { v: f(e.z_reduction, 3) })) +
        tr(t('ins.halfWidth'), e.lobe_half_width === null ? '—' : deg(e.lobe_half_width))
      : '') +
    `</tbody></table>`;
  return head + obstacles + beyond + tail;
}

export class Inspector {
  readonly #model: LabModel;
  readonly #body: HTMLElement;
  readonly #panel: HTMLDetailsElement;
  #lastKey = '';
  #lastAt = 0;

  constructor(model: LabModel, panes: Panes) {
    this.#model = model;
    this.#body = byId('inspector-body');
    this.#panel = byId<HTMLDetailsElement>('inspector');
    panes.on('frame', () => this.update(false));
    model.on('selected', () => this.update(true));
    model.on('loaded', () => this.update(true));
    this.#body.addEventListener('click', (e) => {
      const t = e.target as HTMLElement;
      const pane = t.closest<HTMLElement>('[data-inspect-pane]')?.dataset.inspectPane;
      if (pane !== undefined) {
        model.select(model.selected, Number(pane));
        return;
      }
      if (t.closest('[data-copy-step]')) void this.#copy();
      if (t.closest('[data-deselect]')) model.select(null);
    });
  }

  /** Opens or closes the panel; with nothing selected, opening picks the first drone that avoids. */
  toggle(): void {
    this.#panel.open = !this.#panel.open;
    if (this.#panel.open && this.#model.selected === null) this.#model.select(this.#model.reference());
    this.update(true);
  }

  async #copy(): Promise<void> {
    const ins = this.#model.inspections()[this.#model.inspectPane];
    if (!ins) return;
    const line = JSON.stringify(ins.input);
    const out = this.#body.querySelector<HTMLElement>('[data-copied]');
    try {
      await navigator.clipboard.writeText(line);
      if (out) out.textContent = t('ins.copied');
    } catch {
      if (out) out.textContent = line;
    }
  }

  update(force: boolean): void {
    const m = this.#model;
    if (!this.#panel.open) return;
    const now = performance.now();
    const i = m.selected;
    const k = m.inspectPane;
    const key = `${m.generation}:${m.lab.tick}:${i}:${k}:${m.paramsVersion}:${m.lab.held?.index ?? -1}`;
    if (!force && (key === this.#lastKey || now - this.#lastAt < REFRESH_MS)) return;
    this.#lastKey = key;
    this.#lastAt = now;
    if (i === null) {
      this.#body.innerHTML = `<p class="why">${t('ins.pick')}</p>`;
      return;
    }
    const panes = m.lab.panes;
    const ins = m.inspections()[k] ?? null;
    const protocol = panes[k]?.protocol ?? '';
    const switcher = panes
      .map((p, j) => `<button type="button" data-inspect-pane="${j}" aria-pressed="${j === k}">${esc(shortName(p.protocol))}</button>`)
      .join('');
    const id = m.lab.ids[i] ?? String(i);
    let html =
      `<div class="inspector-head"><b>${esc(id)}</b> ${t('ins.in')} <span role="group" aria-label="${t('ins.paneGroup')}">${switcher}</span>` +
      ` <button type="button" data-deselect aria-label="${t('ins.stop')}">✕</button></div>`;
    if (!ins) {
      html += `<p class="why">${esc(noStepText(m, k, i))}</p>`;
    } else if (ins.explanation.protocol !== 'ffp' && ins.explanation.protocol !== 'dffp' && ins.explanation.protocol !== 'none') {
      html += `<p class="why">${t('ins.noBreakdown', { p: esc(protocol), v: vec(ins.output.command) })}</p>`;
    } else {
      const held = ins.held ? t('ins.heldNow') : '';
      // The step shown is the last one taken (every control period), so its time is said beside
      // the panes' clock, which reads the same time as the metrics and the time slider.
      const none = ins.explanation.protocol === 'none' ? t('ins.noneAvoid') : '';
      html += `<p class="when">${t('ins.when', { t: f(ins.time_s), now: f(m.lab.time), held, p: esc(shortName(ins.explanation.protocol)), none })}</p>`;
      html += rows(ins);
      html += `<p><button type="button" data-copy-step>${t('ins.copy', { cmd: '<code>dffp step</code>' })}</button> <span data-copied role="status"></span></p>`;
    }
    this.#body.innerHTML = html;
  }
}
