import { readFileSync } from 'node:fs';
import { defineConfig } from '@playwright/test';

// Debian's Chromium (no browser download is possible here), headless, as root, with the flags
// kept in one place: webdriver.json, which wasm-pack test reads too.
const chrome = JSON.parse(readFileSync(new URL('../webdriver.json', import.meta.url), 'utf8'))['goog:chromeOptions'] as {
  binary: string;
  args: string[];
};

// One port per checkout when several run their tests at once: DFFP_TEST_PORT=4180 npm test.
const port = Number(process.env.DFFP_TEST_PORT ?? 4173);

export default defineConfig({
  testDir: './e2e',
  timeout: 60_000,
  fullyParallel: false,
  workers: 1,
  reporter: [['list']],
  outputDir: '../test-results',
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    browserName: 'chromium',
    viewport: { width: 1400, height: 1000 },
    launchOptions: { executablePath: process.env.CHROMIUM_PATH ?? chrome.binary, args: chrome.args },
  },
  webServer: {
    command: `npx vite preview --config www/vite.config.ts --host 127.0.0.1 --port ${port} --strictPort`,
    cwd: '..',
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: false,
    timeout: 60_000,
  },
});
