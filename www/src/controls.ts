// The controls: scenario buttons, the live parameter sliders.

import { byId } from './dom';
import { getParam } from './params';
import type { ParamInfo, Params, ScenarioInfo } from './types';

export function scenarioButtons(list: ScenarioInfo[], onPick: (name: string) => void): Map<string, HTMLButtonElement> {
  const nav = byId('scenarios');
  const buttons = new Map<string, HTMLButtonElement>();
  for (const s of list) {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = s.name;
    b.title = s.description;
    b.dataset.scenario = s.name;
    b.setAttribute('aria-pressed', 'false');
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

/** One slider per parameter, each with its numeric read-out; calls `onChange` live. */
export class Sliders {
  private inputs = new Map<string, { input: HTMLInputElement; out: HTMLOutputElement; info: ParamInfo }>();

  constructor(list: ParamInfo[], onChange: (path: string, value: number) => void) {
    const box = byId('sliders');
    for (const info of list) {
      const id = `p-${info.path.replace('.', '-')}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = info.label + (info.unit ? ` (${info.unit})` : '');
      const input = document.createElement('input');
      input.type = 'range';
      input.id = id;
      input.min = String(info.min);
      input.max = String(info.max);
      input.step = String(info.step);
      input.dataset.path = info.path;
      const out = document.createElement('output');
      out.htmlFor = id;
      input.addEventListener('input', () => {
        const v = Number(input.value);
        out.textContent = v.toFixed(decimals(info.step));
        onChange(info.path, v);
      });
      box.append(label, input, out);
      this.inputs.set(info.path, { input, out, info });
    }
  }

  show(p: Params): void {
    for (const [path, { input, out, info }] of this.inputs) {
      const v = getParam(p, path);
      input.value = String(v);
      out.textContent = v.toFixed(decimals(info.step));
    }
  }
}
