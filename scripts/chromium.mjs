// Headless Chromium and the built site for the scripts (screenshots, page speed). Chromium's
// flags live in one place, webdriver.json (wasm-pack test reads them there); the site is served
// by Vite's own preview server, the one Playwright's tests use.
import { chromium } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { preview } from 'vite';

const opts = JSON.parse(readFileSync(new URL('../webdriver.json', import.meta.url), 'utf8'))['goog:chromeOptions'];

/** Debian's Chromium, headless, with the flags it needs as root on this machine. */
export function launch() {
  return chromium.launch({ executablePath: process.env.CHROMIUM_PATH ?? opts.binary, args: opts.args });
}

/** Serves www/dist (build it first); resolves to { url, close }. */
export async function serveDist() {
  const server = await preview({
    configFile: new URL('../www/vite.config.ts', import.meta.url).pathname,
    preview: { host: '127.0.0.1', port: 4300, strictPort: false },
    logLevel: 'warn',
  });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite preview gave no address');
  return { url, close: () => server.close() };
}
