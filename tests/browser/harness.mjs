// Shared set-up for the browser tests: the static server, a headless
// Debian Chromium driven by playwright-core (never a downloaded browser),
// and a page that records console errors.

import { mkdtemp, readFile, rm } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { startServer, WEB_ROOT } from './server.mjs';

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
];

/**
 * Start the server and a browser with a fresh profile.
 * Fails loudly (never skips) when the browser or the wasm build is missing.
 * @returns {Promise<{ url: string, context: import('playwright-core').BrowserContext, close: () => Promise<void> }>}
 */
export async function launch() {
  if (!existsSync(CHROMIUM)) throw new Error(`Chromium not found at ${CHROMIUM}: apt-get install chromium (or set CHROMIUM_PATH)`);
  if (!existsSync(join(WEB_ROOT, 'pkg', 'qsd.js')) || !existsSync(join(WEB_ROOT, 'pkg', 'qsd_bg.wasm'))) {
    throw new Error('web/pkg/qsd.js or qsd_bg.wasm is missing: build it with `bash scripts/build-wasm.sh`');
  }
  // The offline copy's manifest, current for the files as they are (an edit of web/js since the
  // last wasm build would otherwise fail the service worker's hash checks).
  execFileSync('python3', [join(WEB_ROOT, '..', 'scripts', 'lib', 'build_manifest.py'), WEB_ROOT]);
  const server = await startServer();
  const profile = await mkdtemp(join(tmpdir(), 'qsd-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: ARGS,
    acceptDownloads: true,
    viewport: { width: 1280, height: 800 },
  });
  return {
    url: server.url,
    context,
    async close() {
      await context.close();
      await server.close();
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/**
 * Open the lab at `hash` and wait until the training engine is ready.
 * Console errors and page errors (the page's and its worker's) are collected in `errors`.
 * @param {{ url: string, context: any }} env
 * @param {string} [hash] without '#'
 */
export async function openLab(env, hash = '') {
  const page = await env.context.newPage();
  const errors = [];
  page.on('console', (msg) => { if (msg.type() === 'error') errors.push(`console: ${msg.text()}`); });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
  page.on('worker', (worker) => worker.on('console', (msg) => { if (msg.type() === 'error') errors.push(`worker console: ${msg.text()}`); }));
  // A load the browser cancelled (net::ERR_ABORTED: a reload while loading, or the page's own
  // one retry in web/js/boot.js) is not a failure of the page; any other failed request is.
  page.on('requestfailed', (req) => {
    const why = req.failure()?.errorText;
    if (why !== 'net::ERR_ABORTED') errors.push(`requestfailed: ${req.url()} (${why})`);
  });
  await page.goto(`${env.url}${hash ? `#${hash}` : ''}`);
  await waitEngineReady(page);
  return { page, errors };
}

/**
 * Wait until the engine is ready and the page has read its link and its saved record. A loaded
 * machine may take tens of seconds to compile the wasm (30 s was seen under stress), so the
 * bound is generous; when it is reached the failure says where the page stood.
 */
export async function waitEngineReady(page, timeout = 90_000) {
  // Ready, or the page says its scripts could not start (web/js/boot.js): waiting longer cannot help.
  let failed = null;
  try {
    const outcome = await page.waitForFunction(() => (window.qsdLab?.engineReady === true ? 'ready'
      : document.getElementById('status')?.textContent === 'The lab could not start.' && 'failed'), null, { timeout });
    if (await outcome.jsonValue() === 'ready') return;
  } catch (e) {
    failed = e.message.split('\n')[0];
  }
  const where = await page.evaluate(() => ({
    status: document.getElementById('status')?.textContent,
    banner: document.getElementById('engine-error')?.hidden === false ? document.getElementById('engine-error-text')?.textContent : null,
    hook: Boolean(window.qsdLab),
    controlled: Boolean(navigator.serviceWorker?.controller),
    // The files that did not arrive whole: their status (0: a network error) and who served them.
    files: performance.getEntriesByType('resource')
      .filter((r) => r.responseStatus !== 200)
      .map((r) => `${new URL(r.name).pathname} ${r.responseStatus} ${r.deliveryType ?? ''}${r.workerStart ? ' (service worker)' : ''}`),
  })).catch((err) => ({ unreadable: String(err.message).slice(0, 120) }));
  throw new Error(`the engine was not ready${failed ? ` within ${timeout} ms` : ''}: ${JSON.stringify(where)}${failed ? ` (${failed})` : ''}`);
}

/**
 * Click the button named `buttonName` and wait for the file it downloads.
 * @returns {Promise<{ name: string, text: string }>} its suggested file name and its text
 */
export async function downloaded(page, buttonName) {
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: buttonName, exact: true }).click(),
  ]);
  return { name: download.suggestedFilename(), text: await readFile(await download.path(), 'utf8') };
}

/**
 * The native `qsd` (QSD_BIN, the release binary the page is compared with) run with `args`:
 * its standard output. Never skips: without the CLI there is nothing to compare with.
 * @param {string[]} args
 * @param {{ maxBuffer?: number }} [options]
 */
export function qsd(args, { maxBuffer = 64 << 20 } = {}) {
  const bin = process.env.QSD_BIN;
  if (!bin) throw new Error('QSD_BIN is not set: point it at the release qsd binary (e.g. QSD_BIN=target/release/qsd)');
  if (!existsSync(bin)) throw new Error(`QSD_BIN=${bin} does not exist`);
  return execFileSync(bin, args, { encoding: 'utf8', maxBuffer });
}

/** Wait until the status live region contains `text`. */
export async function waitForStatus(page, text, timeout = 30_000) {
  await page.waitForFunction((t) => document.querySelector('[role="status"]')?.textContent.includes(t), text, { timeout });
}

/** The text of the status live region. */
export async function statusText(page) {
  return page.getByRole('status').textContent();
}

/**
 * A small seeded generator (a linear congruential one) of numbers in [0, 1), so a failing
 * random case can be found again from its seed.
 * @param {number} seed
 */
export function generator(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}
