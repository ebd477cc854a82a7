// Shared by the end-to-end tests: opening the page, and the command line to compare with.
import type { Page } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';

export const root = resolve(import.meta.dirname, '../..');
const cliPath = resolve(process.env.CARGO_TARGET_DIR ?? resolve(root, 'target'), 'release/dffp');

/** The command line's JSON for the same arguments (`npm test` builds it first). */
export function cli(args: string[]): unknown {
  if (!existsSync(cliPath)) throw new Error(`build the CLI first (cargo build --release): ${cliPath}`);
  return JSON.parse(execFileSync(cliPath, args, { encoding: 'utf8' }));
}

/** Opens the page, collecting console errors and warnings and page errors. */
export async function open(page: Page, query = ''): Promise<string[]> {
  const problems: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(query);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  return problems;
}

