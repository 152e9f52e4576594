// Measures (prints, never asserts) how long the main thread is busy while the
// page trains with eight kept 10 000-episode curves on the charts: the
// scenario of issue 8 (runs=200&episodes=10000, Train and Keep eight times,
// then runs=100000&episodes=10000&scale=0.1 and Train). It also screenshots
// the charts at 1280×800 and 390×844.
//
//   node tests/browser/measure-chart-tasks.mjs [--root web/] [--shots /tmp/charts-shots/after] [--seconds 10] [--kept 8]
//
// --root serves another copy of web/ (e.g. an older commit's, for a before/after).
// The longest task comes from Chromium's PerformanceObserver 'longtask'
// (tasks over 50 ms; "none" means every task was shorter).

import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright-core';
import { CHROMIUM } from './harness.mjs';
import { startServer, WEB_ROOT } from './server.mjs';

const { values: opts } = parseArgs({
  options: {
    root: { type: 'string', default: WEB_ROOT },
    shots: { type: 'string' },
    seconds: { type: 'string', default: '10' },
    kept: { type: 'string', default: '8' },
  },
});
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'];
const KEPT_SCALES = [0, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.14];

const server = await startServer({ root: resolve(opts.root) });
const profile = await mkdtemp(join(tmpdir(), 'qsd-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: CHROMIUM, headless: true, args: ARGS, viewport: { width: 1280, height: 800 },
});
try {
  const page = await context.newPage();
  page.on('dialog', (d) => d.accept()); // the long run's "this may take …, start it?"
  page.on('pageerror', (err) => console.log(`pageerror: ${err.message}`));
  await page.goto(`${server.url}#runs=200&episodes=10000`);
  await page.waitForFunction(() => window.qsdLab?.engineReady === true, null, { timeout: 20_000 });
  const status = () => page.getByRole('status').textContent();
  const untilStatus = (text, timeout = 120_000) =>
    page.waitForFunction((t) => document.querySelector('[role="status"]')?.textContent.includes(t), text, { timeout });

  // Eight kept curves, one per scale factor, so they differ on the charts.
  const t0 = Date.now();
  for (const scale of KEPT_SCALES.slice(0, Number(opts.kept))) {
    await page.evaluate((s) => { location.hash = `runs=200&episodes=10000&scale=${s}`; }, scale);
    await page.waitForFunction((s) => window.qsdLab.state.scale === s, scale);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await untilStatus('Finished');
    await page.getByRole('button', { name: 'Keep', exact: true }).click();
  }
  console.log(`# kept ${await page.evaluate(() => window.qsdLab.keptCount)} curves of 10 000 episodes in ${((Date.now() - t0) / 1000).toFixed(1)} s`);

  if (opts.shots) await shoot(page, opts.shots);

  // Train the big run and watch the main thread.
  await page.evaluate(() => { location.hash = 'runs=100000&episodes=10000&scale=0.1'; });
  await page.waitForFunction(() => window.qsdLab.state.runs === 100000);
  await page.evaluate(() => {
    window.__tasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__tasks.push(e.duration);
    }).observe({ type: 'longtask' });
    // How long the Pause click waits for the main thread (input → handler).
    // The charts' own drawing per frame (JavaScript only; rasterising happens later, in the task).
    const charts = window.qsdLab.charts;
    window.__draws = [];
    window.__layers = charts?.layerDraws;
    if (charts?.draw) {
      const draw = charts.draw.bind(charts);
      charts.draw = () => { const t = performance.now(); draw(); window.__draws.push(performance.now() - t); };
    }
    document.getElementById('pause').addEventListener('click', (e) => {
      window.__pauseDelay = performance.now() - e.timeStamp;
    }, { capture: true });
  });
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.waitForTimeout(Number(opts.seconds) * 1000);
  const pauseStart = Date.now();
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  await untilStatus('Paused');
  const pauseMs = Date.now() - pauseStart;
  const { tasks, pauseDelay, draws, layers } = await page.evaluate(() => ({
    tasks: window.__tasks, pauseDelay: window.__pauseDelay, draws: window.__draws.sort((a, b) => a - b),
    layers: window.qsdLab.charts ? window.qsdLab.charts.layerDraws - window.__layers : undefined,
  }));
  const longest = tasks.length ? `${Math.round(Math.max(...tasks))} ms` : 'none over 50 ms';
  const total = Math.round(tasks.reduce((a, b) => a + b, 0));
  console.log(`# root: ${opts.root}`);
  console.log(`# training ${opts.seconds} s with ${opts.kept} kept curves: longest main-thread task ${longest}; ${tasks.length} tasks over 50 ms (${total} ms in all)`);
  console.log(`# Pause: click waited ${Math.round(pauseDelay)} ms for the main thread; ${pauseMs} ms from click to "Paused" in the status`);
  if (draws.length) {
    const at = (q) => draws[Math.min(draws.length - 1, Math.floor(q * draws.length))].toFixed(1);
    console.log(`# chart redraws: ${draws.length} (${layers} kept layers redrawn); JavaScript per redraw: median ${at(0.5)} ms, 90th percentile ${at(0.9)} ms, max ${at(1)} ms`);
  }
  console.log(`# status: ${await status()}`);
  if (opts.shots) await shoot(page, `${opts.shots}-training`);
} finally {
  await context.close();
  await server.close();
  await rm(profile, { recursive: true, force: true });
}

/** PNGs of the charts panel at the two viewports the page is designed for. */
async function shoot(page, prefix) {
  for (const [w, h] of [[1280, 800], [390, 844]]) {
    await page.setViewportSize({ width: w, height: h });
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const panel = page.locator('section[aria-labelledby="charts-heading"]');
    await panel.screenshot({ path: `${prefix}-${w}x${h}.png` });
    console.log(`# screenshot ${prefix}-${w}x${h}.png`);
  }
  await page.setViewportSize({ width: 1280, height: 800 });
}
