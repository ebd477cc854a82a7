// The header and transport controls: play, step, speed, reset, run to end, fit and follow, the
// drawing options, random missions, opening or dropping a scenario file. The keys are in
// keyboard.ts, the time slider and the step back in scrub.ts.

import { MAX_PAGE_DRONES, type App } from './app';
import type { Clock } from './clock';
import { byId } from './dom';
import { errorText, showError } from './errors';
import { scenarioFromFile } from './files';

export function wireTransport(app: App, clock: Clock): void {
  byId('play').addEventListener('click', () => clock.setRunning(!clock.running));
  byId('step').addEventListener('click', () => clock.stepControl());
  const speed = byId<HTMLSelectElement>('speed');
  speed.addEventListener('change', () => clock.setSpeed(Number(speed.value)));
  byId('reset').addEventListener('click', () => app.reload());
  byId('ffwd').addEventListener('click', () => void clock.runToEnd());
  for (const [id, key] of [['show-vectors', 'vectors'], ['show-fields', 'fields'], ['show-trails', 'trails']] as const) {
    const box = byId<HTMLInputElement>(id);
    app.opt[key] = box.checked;
    box.addEventListener('change', () => {
      app.opt[key] = box.checked;
      app.draw();
    });
  }
  byId('random').addEventListener('click', () => loadRandom(app));
  for (const id of ['random-n', 'random-seed']) {
    byId(id).addEventListener('keydown', (e) => {
      if (e.key === 'Enter') loadRandom(app);
    });
  }
  const file = byId<HTMLInputElement>('file');
  file.addEventListener('change', () => {
    const f = file.files?.[0];
    if (f) void openFile(app, f);
    file.value = '';
  });
  // A .json or .kml file dropped anywhere on the page opens it.
  document.addEventListener('dragover', (e) => {
    if (e.dataTransfer?.types.includes('Files')) e.preventDefault();
  });
  document.addEventListener('drop', (e) => {
    const f = e.dataTransfer?.files[0];
    if (!f) return;
    e.preventDefault();
    void openFile(app, f);
  });
  byId('fit').addEventListener('click', () => app.fit());
  const follow = byId('follow');
  follow.addEventListener('click', () => {
    app.follow = !app.follow;
    if (app.follow && app.selected === null) app.select(app.reference());
    follow.setAttribute('aria-pressed', String(app.follow));
    app.draw();
  });
}

export function loadRandom(app: App): void {
  const nIn = byId<HTMLInputElement>('random-n'), seedIn = byId<HTMLInputElement>('random-seed');
  const n = Number(nIn.value), seed = Number(seedIn.value);
  if (nIn.value.trim() === '' || !Number.isInteger(n) || n < 1 || n > MAX_PAGE_DRONES) {
    showError(`random N: must be a whole number from 1 to ${MAX_PAGE_DRONES} (got "${nIn.value}")`);
    return;
  }
  if (seedIn.value.trim() === '' || !Number.isInteger(seed) || seed < 0 || seed > Number.MAX_SAFE_INTEGER) {
    showError(`random seed: must be a whole number from 0 to 2^53 - 1 (got "${seedIn.value}")`);
    return;
  }
  app.loadNamed('random', n, seed);
}

export async function openFile(app: App, file: File): Promise<void> {
  try {
    app.load(await scenarioFromFile(file));
  } catch (e) {
    showError(errorText(e));
  }
}
