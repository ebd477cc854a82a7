// Bootstrap: load the WASM core, build the page (the lab, then its teaching parts: inspector,
// plots, guide, help, live announcements, keyboard), follow the address, expose window.dffp,
// start the clock.

import './style.css';
import { App } from './app';
import { makeApi, type Api, type Teaching } from './api';
import { Announcer } from './announce';
import { GuidePanel } from './guide';
import { Help } from './help';
import { Inspector } from './inspector';
import { Keyboard } from './keyboard';
import { LawPlots } from './lawplots';
import { wireProjector } from './projector';
import { wireScrub } from './scrub';
import { wireViews } from './views';
import { wirePerf } from './perf';
import { setupData, type DataSetup } from './experiments/setup';
import { Clock } from './clock';
import { loadCore } from './core';
import { wireDrag, wireSideDrag } from './drag';
import { crash, errorText, showError, wireCrashScreen } from './errors';
import { Fuzzer } from './fuzz';
import { wirePickers } from './picker';
import { wireTransport } from './transport';
import { applyUrl, fuzzSeed } from './url';

declare global {
  interface Window {
    dffp: Api & DataSetup['api'] & { lab: Api['lab'] & DataSetup['lab'] };
  }
}

async function main(): Promise<void> {
  wireCrashScreen();
  // An error out of the WASM (a trap) leaves its memory suspect: stop with the reset screen.
  window.addEventListener('error', (e) => (e.error instanceof WebAssembly.RuntimeError ? crash(e.error) : showError(e.message)));
  window.addEventListener('unhandledrejection', (e) => showError(errorText(e.reason)));
  await loadCore();
  wireViews();
  const app = new App();
  const clock = new Clock(app);
  wireTransport(app, clock);
  wirePickers(app);
  wireScrub(app, clock);
  wireProjector(app);
  for (const [k, c] of app.canvases.entries()) wireDrag(app, c, k);
  for (const [k, c] of app.sideCanvases.entries()) wireSideDrag(app, c, k);
  const teach: Teaching = {
    inspector: new Inspector(app),
    plots: new LawPlots(app),
    guide: new GuidePanel(app, clock),
    help: new Help(app),
    announcer: new Announcer(app),
  };
  const perf = wirePerf(app);
  new Keyboard(app, clock, teach.inspector, () => teach.help.open(), () => perf.toggle());
  const data = setupData(app, clock);
  if (!(await data.start(location.search))) applyUrl(app, clock, location.search);
  let fuzzer: Fuzzer | null = null;
  const api = makeApi(app, clock, teach, () => fuzzer);
  window.dffp = { ...api, ...data.api, lab: { ...api.lab, ...data.lab } };
  requestAnimationFrame(clock.frame);
  const seed = fuzzSeed(location.search);
  if (seed !== null) fuzzer = new Fuzzer(seed, () => teach.help.closeAll());
  document.documentElement.dataset.ready = 'true';
}

main().catch(crash);
