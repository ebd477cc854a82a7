// Shared by the end-to-end tests: opening the page, and the command line to compare with.
import type { Page } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { resolve } from 'node:path';

export const root = resolve(import.meta.dirname, '../..');
const cliPath = resolve(process.env.CARGO_TARGET_DIR ?? resolve(root, 'target'), 'release/dffp');

/** The command line's JSON for the same arguments (`npm test` builds it first). */
export function cli(args: string[]): unknown {
  if (!existsSync(cliPath)) throw new Error(`build the CLI first (cargo build --release): ${cliPath}`);
  return JSON.parse(execFileSync(cliPath, args, { encoding: 'utf8' }));
}

/** Opens the page, collecting console errors and warnings and page errors. The first-visit
 * overlay is marked as seen (it would cover the panes) unless `intro` is true; "Advanced" is
 * open (as after a click on it, remembered), where the tests of every control work, unless
 * `simple` is true (the first view). */
export async function open(page: Page, query = '', intro = false, simple = false): Promise<string[]> {
  const problems: string[] = [];
  if (!intro) await page.addInitScript(() => localStorage.setItem('dffp-intro-seen', '1'));
  if (!simple) await page.addInitScript(() => localStorage.setItem('dffp-advanced', '1'));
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

/** The command line's stdout for the same arguments, as text. */
export function cliText(args: string[]): string {
  if (!existsSync(cliPath)) throw new Error(`build the CLI first (cargo build --release): ${cliPath}`);
  return execFileSync(cliPath, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

/** A fresh path in a temporary folder of this test run. */
export function tmpPath(name: string): string {
  const dir = resolve(tmpdir(), `dffp-e2e-${process.pid}`);
  mkdirSync(dir, { recursive: true });
  return resolve(dir, name);
}

/** A file's text. */
export function readText(path: string): string {
  return readFileSync(path, 'utf8');
}

/** CSV text to rows of fields (RFC 4180: quoted fields, doubled quotes), for checking files. */
export function parseCsv(text: string): string[][] {
  const rows: string[][] = [];
  let row: string[] = [], field = '', quoted = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i]!;
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { field += '"'; i++; }
      else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(field); field = ''; }
    else if (c === '\n') { row.push(field); rows.push(row); row = []; field = ''; }
    else field += c;
  }
  if (field !== '' || row.length) { row.push(field); rows.push(row); }
  return rows;
}

/** Clicks `selector` and returns the text of the file it downloads. */
export async function downloadText(page: Page, click: () => Promise<void>): Promise<{ name: string; text: string }> {
  const [dl] = await Promise.all([page.waitForEvent('download'), click()]);
  const path = await dl.path();
  return { name: dl.suggestedFilename(), text: readFileSync(path, 'utf8') };
}

/** A word or mark the renderer placed, in canvas px, as `dffp.lab.labelBoxes` reports it. */
export interface Box {
  x: number;
  y: number;
  w: number;
  h: number;
  kind: string;
}

/** Whether two placed boxes overlap by more than half a pixel each way. */
export const hit = (a: Box, b: Box) => a.x < b.x + b.w - 0.5 && b.x < a.x + a.w - 0.5 && a.y < b.y + b.h - 0.5 && b.y < a.y + a.h - 0.5;
