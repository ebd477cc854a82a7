// Bootstrap: load the WASM core, build the page, follow the address, expose window.dffp, start
// the clock.

import './style.css';
import { App } from './app';
import { makeApi, type Api } from './api';
import { setupData, type DataSetup } from './experiments/setup';
import { Clock } from './clock';
import { loadCore } from './core';
import { wireDrag } from './drag';
import { crash, errorText, showError, wireCrashScreen } from './errors';
import { Fuzzer } from './fuzz';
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
  const app = new App();
  const clock = new Clock(app);
  wireTransport(app, clock);
  for (const [k, c] of app.canvases.entries()) wireDrag(app, c, k);
  const data = setupData(app, clock);
  if (!(await data.start(location.search))) applyUrl(app, clock, location.search);
  let fuzzer: Fuzzer | null = null;
  const api = makeApi(app, clock, () => fuzzer);
  window.dffp = { ...api, ...data.api, lab: { ...api.lab, ...data.lab } };
  requestAnimationFrame(clock.frame);
  const seed = fuzzSeed(location.search);
  if (seed !== null) fuzzer = new Fuzzer(seed);
  document.documentElement.dataset.ready = 'true';
}

main().catch(crash);
