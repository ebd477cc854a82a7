// Bootstrap: load the WASM core, then build the page around its model — the services, the views
// (they follow the model), the controllers (they change it), the teaching parts — follow the
// address, expose window.dffp, start the frame loop. Listeners run in the order they are added:
// the panes fit a new scenario before the keyboard places its drone buttons over them.

import './style.css';
// By layer, the core first: in the single file its inlined WASM then leads the bundle and the
// code after it compresses as one piece, and uPlot's stylesheet (the chart's) comes before the
// experiments' in the cascade.
import { loadCore } from './core';
import { Clock } from './model/clock';
import { errorText } from './model/errors';
import { LabModel } from './model/lab';
import { Baselines } from './services/baseline';
import { Pool } from './services/pool';
import { linkChart } from './view/chart';
import { crash, showError, wireCrashScreen } from './view/errors';
import { startFrames } from './view/frames';
import { LawPlots } from './view/law-plots';
import { linkMetrics } from './view/metrics';
import { Panes } from './view/panes';
import { wirePerf } from './view/perf';
import { wireTerms } from './view/terms';
import { Strip } from './view/strip';
import { KEY_MOMENT_MAX_DRONES } from './model/keymoments';
import { wireAdvanced } from './controllers/advanced';
import { wireControls } from './controllers/controls';
import { wireDrag, wireSideDrag } from './controllers/drag';
import { Fuzzer } from './controllers/fuzz';
import { Keyboard } from './controllers/keyboard';
import { wirePickers } from './controllers/picker';
import { wireProjector } from './controllers/projector';
import { wireScrub } from './controllers/scrub';
import { wireTransport } from './controllers/transport';
import { wireViews } from './controllers/views';
import { num, t } from './i18n';
import { wireLanguage } from './i18n/dom';
import { Announcer } from './teaching/announcer';
import { GuidePanel } from './teaching/guide';
import { Help } from './teaching/help';
import { Inspector } from './teaching/inspector';
import { Lessons } from './teaching/lessons';
import { applyUrl, fuzzSeed } from './io/url';
import { setupData, type DataSetup } from './experiments/setup';
import { makeApi, type Api, type Teaching } from './api';

declare global {
  interface Window {
    dffp: Api & DataSetup['api'] & { lab: Api['lab'] & DataSetup['lab'] };
  }
}

let model: LabModel | null = null;
/** An error inside the core: the model stops (and with it the frame loop and the jumps). */
const fail = (e: unknown) => (model ? model.crash(e) : crash(e));

async function main(): Promise<void> {
  wireCrashScreen();
  // The page's words before anything else draws: a message shown early is in the reader's language.
  wireLanguage(() => window.dffp.lab.shareUrl());
  wireTerms();
  // An error out of the WASM (a trap) leaves its memory suspect: stop with the reset screen.
  // The banner shows the lab's own errors only: an error event without an Error object comes
  // from the browser itself (a ResizeObserver loop deferring a notification to the next frame,
  // which is harmless), not from the lab's code, and is not the reader's concern.
  window.addEventListener('error', (e) => {
    if (e.error instanceof WebAssembly.RuntimeError) fail(e.error);
    else if (e.error instanceof Error) showError(e.message);
    else console.debug('browser notice:', e.message);
  });
  window.addEventListener('unhandledrejection', (e) => showError(errorText(e.reason)));
  await loadCore();
  wireViews();
  wireAdvanced();
  const lab = new LabModel();
  model = lab;
  lab.on('error', showError);
  lab.on('crash', crash);
  const baselines = new Baselines(lab, showError);
  const pool = new Pool();
  const panes = new Panes(lab);
  const chart = linkChart(lab);
  const strip = new Strip(lab, panes);
  linkMetrics(lab, panes);
  wireControls(lab);
  const clock = new Clock(lab);
  wireTransport(lab, clock, panes);
  wirePickers(lab);
  wireScrub(lab, clock, panes);
  wireProjector(panes);
  for (const [k, v] of panes.plans.entries()) wireDrag(lab, panes, v.canvas, k);
  for (const [k, v] of panes.sides.entries()) wireSideDrag(lab, panes, v.canvas, k);
  const teach: Teaching = {
    inspector: new Inspector(lab, panes),
    plots: new LawPlots(lab, panes),
    guide: new GuidePanel(lab, clock, panes, pool),
    help: new Help(lab),
    announcer: new Announcer(lab, panes),
    lessons: new Lessons(lab, clock, panes, pool),
  };
  // D-FFP's first lobe catch, of the unattended run (a drag or a setting changes the run).
  strip.setExtra(() => {
    const l = lab.lab;
    if (l.touched || l.n > KEY_MOMENT_MAX_DRONES || l.n < 2 || !l.panes.some((p) => p.protocol === 'dffp')) return [];
    const c = teach.guide.momentsNow().lobe;
    return c ? [{ id: 'lobe', tick: c.tick, pane: c.pane, drones: [c.drone, c.obstacle], label: t('strip.mark.lobe', { t: num(c.tick * l.dt, 1), d: num(c.distance, 1) }) }] : [];
  });
  teach.lessons.onVeil = (on) => strip.setVeil(on);
  strip.onMark = (m) => {
    clock.setRunning(false);
    void lab.seek(m.tick).then(() => {
      lab.select(m.drones[0] ?? null, m.pane);
      panes.reveal(m.pane, m.drones);
    });
  };
  const perf = wirePerf(lab);
  new Keyboard(lab, panes, clock, teach.inspector, () => teach.help.open(), () => perf.toggle());
  const data = setupData(lab, panes, pool, clock);
  if (!(await data.start(location.search))) applyUrl(lab, clock, location.search, teach.lessons);
  let fuzzer: Fuzzer | null = null;
  const api = makeApi({ model: lab, clock, panes, chart, strip, baselines, pool }, teach, () => fuzzer);
  window.dffp = { ...api, ...data.api, lab: { ...api.lab, ...data.lab } };
  // The footer names the build in the same words as `dffp.version` and `dffp --version`.
  const stamp = document.getElementById('build-version');
  if (stamp) stamp.textContent = api.version;
  startFrames(lab, clock, panes);
  // One worker started with the page, so that the first dffp.run does not wait for its start.
  pool.warm(1);
  const seed = fuzzSeed(location.search);
  if (seed !== null) fuzzer = new Fuzzer(seed, () => teach.help.closeAll());
  document.documentElement.dataset.ready = 'true';
}

main().catch(fail);
