// A protocol picker in each pane's figure (none, FFP, D-FFP, SD-FFP, ORCA): a choice restarts
// the scenario in both panes, so the two still share one clock from t = 0.

import type { App } from './app';
import { PROTOCOLS, SHORT } from './protocols';
import type { ProtocolName } from './types';

export function wirePickers(app: App): void {
  const panes = document.querySelectorAll<HTMLElement>('.pane');
  panes.forEach((pane, k) => {
    const label = document.createElement('label');
    label.className = 'picker';
    label.textContent = 'Protocol ';
    const select = document.createElement('select');
    select.dataset.pane = String(k);
    select.setAttribute('aria-label', `Protocol of the ${k === 0 ? 'left' : 'right'} pane`);
    for (const p of PROTOCOLS) {
      const o = document.createElement('option');
      o.value = p;
      o.textContent = SHORT[p];
      select.appendChild(o);
    }
    const show = () => {
      select.value = app.protocols[k] ?? 'none';
    };
    show();
    app.on('loaded', show);
    select.addEventListener('change', () => {
      const next = [...app.protocols];
      next[k] = select.value as ProtocolName;
      app.setProtocols(next);
    });
    label.appendChild(select);
    pane.prepend(label);
  });
}
