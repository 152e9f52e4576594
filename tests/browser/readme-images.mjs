// The README's pictures, made by the project itself (scripts/docs-images.sh runs this file;
// tests/browser/docs-images.test.mjs makes them again and compares them with docs/):
// - docs/page.png: the stage at 1280×800 after Train at s = 0, Keep, and s = 0.2 (the A/B
//   comparison, the "before" curve and the arm), 1000 runs, seed 1;
// - docs/reproduction.svg: `qsd figures`' reproduction figure of replica-3x3 (ours beside
//   Tables III and V).
//
//   node tests/browser/readme-images.mjs [--out DIR]   (QSD_BIN: the native qsd, default target/release/qsd)

import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';
import { launch, openLab } from './harness.mjs';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
export const DOCS = join(ROOT, 'docs');
export const PAGE_HASH = 'preset=paper-3x3&scale=0&seed=1';

/** The stage after Train at s = 0, Keep, then s = 0.2: written to `out`/page.png. */
export async function shootPage(env, out) {
  const { page, errors } = await openLab(env, PAGE_HASH);
  await page.setViewportSize({ width: 1280, height: 800 });
  const settled = () => page.evaluate(() => window.qsdLab.settled());
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await settled();
  await page.getByRole('button', { name: 'Keep', exact: true }).click();
  await page.getByLabel('Scale factor s (exact)').fill('0.2');
  await page.getByLabel('Scale factor s (exact)').press('Enter');
  await settled();
  // The comparison sentence is the core's answer to a request: drawn once it is in.
  await page.waitForFunction(() => !document.getElementById('compare-text').hidden);
  // The picture shows the shortest tour played to its end, the arm resting over its last cell
  // (a live training episode would be whichever one the worker's last message carried).
  await page.getByRole('button', { name: 'Show shortest tour' }).click();
  await page.waitForFunction(() => window.qsdLab.animating);
  await page.waitForFunction(() => !window.qsdLab.animating, null, { timeout: 60_000 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.locator('#stage').screenshot({ path: join(out, 'page.png'), animations: 'disabled' });
  await page.close();
  if (errors.length) throw new Error(`the page reported errors: ${errors.join('; ')}`);
}

/** `qsd figures`' reproduction figure of replica-3x3, copied to `out`/reproduction.svg. */
export function drawReproduction(out, qsd = process.env.QSD_BIN ?? join(ROOT, 'target/release/qsd')) {
  const dir = mkdtempSync(join(tmpdir(), 'qsd-figures-'));
  try {
    execFileSync(qsd, ['figures', '--preset', 'replica-3x3', '--out', dir], { stdio: ['ignore', 'ignore', 'inherit'] });
    const name = readdirSync(dir).find((f) => /^reproduction.*\.svg$/.test(f));
    if (!name) throw new Error(`qsd figures wrote no reproduction figure (${readdirSync(dir).join(', ')})`);
    // Without the figure set's id (a new one each run): in docs/ the figure stands alone.
    const svg = readFileSync(join(dir, name), 'utf8').replace(/^<!-- qsd figures set [^>]*-->\n/m, '');
    writeFileSync(join(out, 'reproduction.svg'), svg);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const { values } = parseArgs({ options: { out: { type: 'string', default: DOCS } } });
  if (!existsSync(values.out)) mkdirSync(values.out, { recursive: true });
  const env = await launch();
  try {
    await shootPage(env, values.out);
  } finally {
    await env.close();
  }
  drawReproduction(values.out);
  console.log(`wrote ${values.out}/page.png and ${values.out}/reproduction.svg`);
}
