// The learning-curve charts stay cheap with many long curves (issue 8): each
// line is decimated to a few points per pixel column, kept curves are drawn
// once into a cached layer, and redraws coalesce to one per animation frame.
// Nothing here is timed: the tests count the path points the canvas is given.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const EPISODES = 10_000;
const KEPT = 8;
const SPIKE_AT = 5000; // episode of the spike in the first kept reward curve
const MARGIN = { left: 52, right: 14, top: 12, bottom: 38 }; // plot.js's, for a chart without a title

/** Count moveTo/lineTo per canvas (by id, or data-layer for the charts' off-screen layers). */
function countPathPoints() {
  window.__points = {};
  const proto = CanvasRenderingContext2D.prototype;
  for (const name of ['moveTo', 'lineTo']) {
    const original = proto[name];
    proto[name] = function count(x, y) {
      const key = this.canvas.id || (this.canvas.dataset?.layer ? `layer-${this.canvas.dataset.layer}` : 'other');
      window.__points[key] = (window.__points[key] ?? 0) + 1;
      return original.call(this, x, y);
    };
  }
}

/** Synthetic curves like the page's (seeded noise around a learning curve), in the page. */
function installCurves({ episodes, kept, spikeAt }) {
  const rnd = (seed) => () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  const set = (seed, extra = {}) => {
    const r = rnd(seed);
    const learn = (i) => 1 - Math.exp(-i / 800);
    const curve = (f) => Float64Array.from({ length: episodes }, (_, i) => f(i, r()));
    return {
      mean_reward: curve((i, u) => 4 + 3.5 * learn(i) + 0.2 * u + (i === extra.spike ? 12 : 0)),
      success_rate: curve((i, u) => Math.min(1, 0.85 * learn(i) + 0.1 * u)),
      mean_step_distance: curve((i, u) => 1.5 - 0.3 * learn(i) + 0.05 * u),
      mean_episode_distance: curve((i, u) => 12 - 3 * learn(i) + 0.5 * u),
    };
  };
  const { charts } = window.qsdLab;
  charts.setKept(Array.from({ length: kept }, (_, k) => ({
    label: `kept ${k + 1}`, color: ['#0072b2', '#e69f00', '#009e73', '#cc79a7', '#56b4e9', '#d55e00', '#8c6d1f', '#999999'][k],
    curves: set(k + 1, k === 0 ? { spike: spikeAt - 1 } : {}),
  })));
  charts.setCurrent(set(99), 'current');
  window.__curveSet = set;
}

/** Resolve after the next animation frame (and the one after, so a pending redraw has run). */
const frames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

async function openCharts() {
  await env.context.addInitScript(countPathPoints);
  const lab = await openLab(env);
  await lab.page.locator('#chart-reward').scrollIntoViewIfNeeded();
  await lab.page.evaluate(installCurves, { episodes: EPISODES, kept: KEPT, spikeAt: SPIKE_AT });
  await frames(lab.page);
  return lab;
}

test('one redraw of 8 kept 10 000-episode curves and a current one draws a few points per pixel column', async () => {
  const { page, errors } = await openCharts();
  // A fresh redraw of everything: the kept layers and the current curve.
  const counts = await page.evaluate(async () => {
    const { charts } = window.qsdLab;
    window.__points = {};
    charts.setKept([...charts.kept]);
    const before = charts.layerDraws;
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return { points: window.__points, layers: charts.layerDraws - before, width: document.getElementById('chart-reward').clientWidth };
  });
  const columns = counts.width - MARGIN.left - MARGIN.right;
  const bound = columns * 4 * (KEPT + 1) + 60; // + grid, ticks, axes and the reference line
  for (const id of ['reward', 'success', 'distance']) {
    const drawn = (counts.points[`chart-${id}`] ?? 0) + (counts.points[`layer-${id}`] ?? 0);
    assert.ok(drawn > columns * (KEPT + 1), `${id}: ${drawn} points is too few to draw 9 curves`);
    assert.ok(drawn <= bound, `${id}: ${drawn} path points for ${columns} columns × 9 curves (at most ${bound})`);
  }
  assert.equal(counts.layers, 3, 'each chart redraws its kept layer once');

  // The next progress (a new current curve, same axes) draws only the current curve.
  const next = await page.evaluate(async () => {
    const { charts } = window.qsdLab;
    window.__points = {};
    const before = charts.layerDraws;
    charts.setCurrent(window.__curveSet(100), 'current');
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return { points: window.__points, layers: charts.layerDraws - before };
  });
  assert.equal(next.layers, 0, 'the kept layers are reused');
  for (const id of ['reward', 'success', 'distance']) {
    assert.equal(next.points[`layer-${id}`] ?? 0, 0);
    assert.ok((next.points[`chart-${id}`] ?? 0) <= columns * 4 + 60, `${id}: ${next.points[`chart-${id}`]} points for the current curve`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('the spike of one kept curve is still drawn, and the decimated chart looks like the full one', async () => {
  const { page, errors } = await openCharts();
  const seen = await page.evaluate(({ spikeAt, episodes, margin }) => {
    const canvas = document.getElementById('chart-reward');
    const ctx = canvas.getContext('2d');
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth;
    const plotW = w - margin.left - margin.right;
    const plotH = canvas.clientHeight - margin.top - margin.bottom;
    const xAt = (episode) => margin.left + ((episode - 1) / (episodes - 1)) * plotW;
    // The first kept curve is blue (#0072b2); the spike rises far above every other line.
    const blueAbove = (episode) => {
      const x0 = Math.round((xAt(episode) - 2) * dpr);
      const img = ctx.getImageData(x0, Math.round(margin.top * dpr), Math.round(5 * dpr), Math.round(plotH * 0.3 * dpr)).data;
      for (let i = 0; i < img.length; i += 4) if (img[i + 2] - img[i] > 80) return true;
      return false;
    };
    return { spike: blueAbove(spikeAt), elsewhere: blueAbove(spikeAt - 1500) };
  }, { spikeAt: SPIKE_AT, episodes: EPISODES, margin: MARGIN });
  assert.deepEqual(seen, { spike: true, elsewhere: false });

  // The same chart drawn decimated (≤ 4 points a column) and in full (every sample): pixels agree.
  const diff = await page.evaluate(async () => {
    const { CanvasPainter, drawLineChart } = await import('./js/views/plot.js');
    const { charts } = window.qsdLab;
    const chart = { curve: 'mean_reward', yLabel: 'Reward' };
    const draw = (pixelRatio) => {
      const c = document.createElement('canvas');
      c.width = 400;
      c.height = 288;
      const ctx = c.getContext('2d');
      drawLineChart(new CanvasPainter(ctx), { ...charts.spec(chart, 400, 288), pixelRatio });
      return ctx.getImageData(0, 0, 400, 288).data;
    };
    const [decimated, full] = [draw(1), draw(100)];
    let [differ, inked] = [0, 0];
    for (let i = 0; i < full.length; i += 4) {
      const d = Math.max(...[0, 1, 2].map((k) => Math.abs(decimated[i + k] - full[i + k])));
      if (d > 96) differ += 1;
      if (full[i] < 200 || full[i + 1] < 200 || full[i + 2] < 200) inked += 1;
    }
    return { differ, inked };
  });
  assert.ok(diff.inked > 2000, `the full chart inks ${diff.inked} pixels`);
  assert.ok(diff.differ <= diff.inked * 0.01, `${diff.differ} of ${diff.inked} inked pixels differ clearly`);
  console.log(`# decimated vs full drawing: ${diff.differ} of ${diff.inked} inked pixels differ by more than 96/255`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a burst of progress updates draws the charts once, and training draws at most once a frame', async () => {
  const { page, errors } = await openLab(env, 'runs=2000&episodes=10000');
  const burst = await page.evaluate(async () => {
    const { charts } = window.qsdLab;
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const before = charts.draws;
    for (let k = 0; k < 20; k++) charts.setCurrent({ mean_reward: Float64Array.from({ length: 100 }, (_, i) => i + k) }, 'burst');
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return charts.draws - before;
  });
  assert.equal(burst, 1);

  // While training: count the page's frames, the worker's progress messages and the redraws.
  await page.evaluate(() => {
    const { charts } = window.qsdLab;
    window.__count = { frames: 0, progress: 0, draws: charts.draws };
    const tick = () => { window.__count.frames += 1; requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
    const setCurrent = charts.setCurrent.bind(charts);
    charts.setCurrent = (...args) => { window.__count.progress += 1; setCurrent(...args); };
  });
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.waitForFunction(() => window.__count.progress >= 15, null, { timeout: 120_000 });
  // Pause stays put while training (its box is the same in every frame), so the click need not
  // wait for two equal frames, which a loaded machine may take more than 30 s to paint.
  await page.getByRole('button', { name: 'Pause', exact: true }).click({ force: true });
  const c = await page.evaluate(() => ({ ...window.__count, draws: window.qsdLab.charts.draws - window.__count.draws }));
  assert.ok(c.draws <= c.frames + 1, `${c.draws} redraws in ${c.frames} frames`);
  assert.ok(c.draws <= c.progress + 1, `${c.draws} redraws for ${c.progress} progress messages`);
  assert.deepEqual(errors, []);
  await page.close();
});
