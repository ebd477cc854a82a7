// The controls: scenario buttons (the one loaded pressed), the live parameter sliders (showing
// the parameters in use), and the button back to the defaults.

import type { LabModel } from '../model/lab';
import { getParam, withParam } from '../model/params';
import { DEFAULT_PARAMS, SCENARIOS, SLIDERS, type ParamInfo, type Params, type ScenarioInfo } from '../types';
import { coreText, num, t } from '../i18n';
import { scenarioText } from '../view/names';
import { byId, el } from '../view/dom';

export function wireControls(model: LabModel): void {
  const buttons = scenarioButtons(SCENARIOS, (n) => model.loadNamed(n));
  model.on('loaded', () => {
    for (const [n, b] of buttons) b.setAttribute('aria-pressed', String(n === model.lab.scenario.name));
  });
  const sliders = new Sliders(SLIDERS, (path, v) => model.applyParams(withParam(model.params, path, v)));
  sliders.show(model.params);
  model.on('changed', () => sliders.show(model.params));
  byId('defaults').addEventListener('click', () => {
    const next = structuredClone(DEFAULT_PARAMS);
    // Switching the airframe model belongs to the whole run (see `wireArduSim`).
    if (model.params.ardusim.enabled) model.restartWith(next);
    else model.applyParams(next);
  });
  wireArduSim(model);
}

/** The ArduSim-like model's switch (`ardusim.enabled`, as `dffp run --ardusim`): it changes the
 * airframe and the beacons from t = 0, so a toggle restarts the run and the panes end on what
 * the command line gives. */
function wireArduSim(model: LabModel): void {
  const box = el('input', { type: 'checkbox', id: 'ardusim' });
  const label = el('label', { class: 'ardusim', title: t('ardusim.title') }, box, ` ${t('ardusim')}`);
  byId('defaults').after(label);
  box.addEventListener('change', () => {
    const next = structuredClone(model.params);
    next.ardusim.enabled = box.checked;
    if (model.restartWith(next) !== null) box.checked = model.params.ardusim.enabled;
  });
  const show = () => {
    box.checked = model.params.ardusim.enabled;
  };
  show();
  model.on('changed', show);
}

function scenarioButtons(list: ScenarioInfo[], onPick: (name: string) => void): Map<string, HTMLButtonElement> {
  const nav = byId('scenarios');
  const buttons = new Map<string, HTMLButtonElement>();
  for (const s of list) {
    const b = el('button', { type: 'button', title: scenarioText(s.name, s.description), 'data-scenario': s.name, 'aria-pressed': 'false' }, s.name);
    b.addEventListener('click', () => onPick(s.name));
    nav.appendChild(b);
    buttons.set(s.name, b);
  }
  return buttons;
}

function decimals(step: number): number {
  const s = String(step);
  return s.includes('.') ? s.split('.')[1]!.length : 0;
}

/** The sliders that shape what the law's plots draw sit under the plot they change (the polar
 * pattern's lobe factor and floor, the gamma curve's radii); the others in the parameters panel. */
const BESIDE_PLOT: Record<string, string> = {
  'dffp.dir_factor': 'polar-sliders',
  'dffp.dir_ratio': 'polar-sliders',
  'ffp.fr_dist': 'gamma-sliders',
  'ffp.alpha': 'gamma-sliders',
  'dffp.fr_dist': 'gamma-sliders',
  'dffp.alpha': 'gamma-sliders',
};

/** One slider per parameter, each with its numeric read-out; calls `onChange` live. */
class Sliders {
  #inputs = new Map<string, { input: HTMLInputElement; out: HTMLOutputElement; info: ParamInfo }>();

  constructor(list: ParamInfo[], onChange: (path: string, value: number) => void) {
    for (const info of list) {
      const box = byId(BESIDE_PLOT[info.path] ?? 'sliders');
      const id = `p-${info.path.replace('.', '-')}`;
      const label = el('label', { for: id, 'data-path': info.path }, paramLabel(info) + (info.unit ? ` (${info.unit})` : ''));
      const input = el('input', { type: 'range', id, min: String(info.min), max: String(info.max), step: String(info.step), 'data-path': info.path });
      const out = el('output', { for: id, 'data-path': info.path });
      input.addEventListener('input', () => {
        const v = Number(input.value);
        out.textContent = num(v, decimals(info.step));
        onChange(info.path, v);
      });
      box.append(label, input, out);
      this.#inputs.set(info.path, { input, out, info });
    }
  }

  show(p: Params): void {
    for (const [path, { input, out, info }] of this.#inputs) {
      const v = getParam(p, path);
      input.value = String(v);
      out.textContent = num(v, decimals(info.step));
    }
  }
}

/** A parameter's label in the page's language (the core's for one the catalogue lacks). */
export function paramLabel(info: ParamInfo): string {
  return coreText(`param.${info.path}`, info.label);
}
