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

/** Opens the page, collecting console errors and warnings and page errors. The first-visit
 * overlay is marked as seen (it would cover the panes) unless `intro` is true. */
export async function open(page: Page, query = '', intro = false): Promise<string[]> {
  const problems: string[] = [];
  if (!intro) await page.addInitScript(() => localStorage.setItem('dffp-intro-seen', '1'));
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(query);
  await page.waitForFunction(() => document.documentElement.dataset.ready === 'true');
  return problems;
}


/** The plan-view canvas of pane k (0: FFP, 1: D-FFP). */
export const planCanvas = (k: number) => `.pane[data-pane="${k}"] canvas.plan-canvas`;
/** The side-view canvas of pane k. */
export const sideCanvas = (k: number) => `.pane[data-pane="${k}"] canvas.side-canvas`;

/** Runs `dffp step` on JSON lines, returning one parsed object per line. */
export function cliStep(lines: unknown[]): unknown[] {
  if (!existsSync(cliPath)) throw new Error(`build the CLI first (cargo build --release): ${cliPath}`);
  const out = execFileSync(cliPath, ['step'], { input: lines.map((l) => JSON.stringify(l)).join('\n'), encoding: 'utf8' });
  return out.trim().split('\n').map((l) => JSON.parse(l));
}
