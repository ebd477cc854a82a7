// The header and transport controls: play (its label follows the clock), step, speed, reset, run
// to end, fit and follow, the drawing options, random missions, opening or dropping a scenario
// file. The keys are in keyboard.ts, the time slider and the step back in scrub.ts.

import type { Clock } from '../model/clock';
import { errorText } from '../model/errors';
import type { LabModel } from '../model/lab';
import { DEFAULT_SEED, MAX_PAGE_DRONES } from '../types';
import { t } from '../i18n';
import { scenarioFromFile } from '../io/files';
import { byId } from '../view/dom';
import { showError } from '../view/errors';
import type { Panes } from '../view/panes';

export function wireTransport(model: LabModel, clock: Clock, panes: Panes): void {
  const play = byId('play');
  play.addEventListener('click', () => clock.setRunning(!clock.running));
  clock.on('running', () => {
    play.textContent = t(clock.running ? 'pause' : 'play');
    play.setAttribute('aria-pressed', String(clock.running));
  });
  byId('step').addEventListener('click', () => clock.stepControl());
  const speed = byId<HTMLSelectElement>('speed');
  speed.addEventListener('change', () => clock.setSpeed(Number(speed.value)));
  clock.on('speed', () => {
    speed.value = String(clock.speed);
  });
  const slow = byId<HTMLInputElement>('slow-danger');
  slow.addEventListener('change', () => clock.setSlowNearDanger(slow.checked));
  clock.on('speed', () => {
    slow.checked = clock.slowNearDanger;
  });
  const slowed = byId('slowed');
  clock.on('slowed', () => {
    slowed.hidden = !clock.slowed;
  });
  byId('reset').addEventListener('click', () => model.reload());
  byId('ffwd').addEventListener('click', () => void clock.runToEnd());
  for (const [id, key] of [['show-vectors', 'vectors'], ['show-fields', 'fields'], ['show-trails', 'trails'], ['show-fieldmap', 'fieldMap']] as const) {
    const box = byId<HTMLInputElement>(id);
    panes.setOption(key, box.checked);
    box.addEventListener('change', () => panes.setOption(key, box.checked));
  }
  // The seed field starts at the core's default seed.
  byId<HTMLInputElement>('random-seed').value = String(DEFAULT_SEED);
  byId('random').addEventListener('click', () => loadRandom(model));
  for (const id of ['random-n', 'random-seed']) {
    byId(id).addEventListener('keydown', (e) => {
      if (e.key === 'Enter') loadRandom(model);
    });
  }
  const file = byId<HTMLInputElement>('file');
  file.addEventListener('change', () => {
    const f = file.files?.[0];
    if (f) void openFile(model, f);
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
    void openFile(model, f);
  });
  byId('fit').addEventListener('click', () => panes.fit());
  const follow = byId('follow');
  follow.addEventListener('click', () => model.setFollow(!model.follow));
  model.on('follow', () => follow.setAttribute('aria-pressed', String(model.follow)));
}

function loadRandom(model: LabModel): void {
  const nIn = byId<HTMLInputElement>('random-n'), seedIn = byId<HTMLInputElement>('random-seed');
  const n = Number(nIn.value), seed = Number(seedIn.value);
  if (nIn.value.trim() === '' || !Number.isInteger(n) || n < 1 || n > MAX_PAGE_DRONES) {
    showError(t('err.randomN', { max: MAX_PAGE_DRONES, got: nIn.value }));
    return;
  }
  if (seedIn.value.trim() === '' || !Number.isInteger(seed) || seed < 0 || seed > Number.MAX_SAFE_INTEGER) {
    showError(t('err.randomSeed', { got: seedIn.value }));
    return;
  }
  model.loadNamed('random', n, seed);
}

async function openFile(model: LabModel, file: File): Promise<void> {
  try {
    model.load(await scenarioFromFile(file));
  } catch (e) {
    showError(errorText(e));
  }
}
