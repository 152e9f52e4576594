// The stage: the classroom experiment (the s control, the table and the arm, the three
// curves) inside the window at 1280×720 and at 1920×1080 with presenter=1 (where every text,
// canvas text included, is at least 18 px), the s control docked on a phone while the curves
// are scrolled into view, and no two chart labels overlapping (from the layout's own boxes).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** Train, keep the result as A, move s and train B: the stage with the most on it. */
async function trainAB(page, s = '0.2') {
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByRole('button', { name: 'Keep', exact: true }).click();
  await page.getByLabel('Scale factor s (exact)').fill(s);
  await page.waitForFunction((v) => window.qsdLab.run.config?.scale === Number(v) && window.qsdLab.run.status === 'finished', s);
  await page.waitForFunction(() => !document.getElementById('compare-text').hidden);
  await page.evaluate(() => window.qsdLab.settled());
}

/** Rectangles of the s controls and the three charts, and the window's size. */
function stageBoxes() {
  const box = (id) => {
    const r = document.getElementById(id).getBoundingClientRect();
    return { id, left: r.left, top: r.top, right: r.right, bottom: r.bottom };
  };
  return {
    width: window.innerWidth,
    height: window.innerHeight,
    boxes: ['f-scale', 'f-scale-exact', 'train', 'keep', 'table-canvas', 'arm-canvas', 'chart-reward', 'chart-success', 'chart-distance'].map(box),
  };
}

function assertInWindow({ width, height, boxes }, what) {
  for (const b of boxes) {
    assert.ok(b.left >= 0 && b.top >= 0 && b.right <= width + 0.5 && b.bottom <= height + 0.5,
      `${what}: #${b.id} inside the ${width}×${height} window (${[b.left, b.top, b.right, b.bottom].map(Math.round).join(', ')})`);
    if (/canvas|chart/.test(b.id)) assert.ok(b.bottom - b.top >= 100, `${what}: #${b.id} is drawn large enough to read (${Math.round(b.bottom - b.top)} px high)`);
  }
}

/** Every pair of drawn label boxes, per chart, that overlaps. */
function overlaps(labelBoxes) {
  const hit = (a, b) => a.x - a.w < b.x && b.x - b.w < a.x && a.top < b.top + b.h && b.top < a.top + a.h;
  const out = [];
  for (const [chart, boxes] of Object.entries(labelBoxes)) {
    for (let i = 0; i < boxes.length; i++) {
      for (let j = i + 1; j < boxes.length; j++) if (hit(boxes[i], boxes[j])) out.push(`${chart}: "${boxes[i].text}" on "${boxes[j].text}"`);
    }
  }
  return out;
}

test('at 1280×720 the s control, the table, the arm and the three curves are all in the window, before and after a comparison', async () => {
  const { page, errors } = await openLab(env);
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.evaluate(() => window.qsdLab.settled());
  assertInWindow(await page.evaluate(stageBoxes), 'loaded');
  await trainAB(page);
  assertInWindow(await page.evaluate(stageBoxes), 'A kept, B trained');
  assert.equal(await page.evaluate(() => window.scrollY), 0, 'nothing scrolled');
  // The labels of A, B and the shortest tour: placed, none on another.
  const labels = await page.evaluate(() => window.qsdLab.labelBoxes);
  assert.ok(labels.reward.length >= 2, `the reward chart names A and B (${labels.reward.map((b) => b.text)})`);
  assert.deepEqual(overlaps(labels), []);
  assert.deepEqual(errors, []);
  await page.close();
});

test('at 1920×1080 with presenter=1 everything on the stage fits and every text, canvas text included, is at least 18 px', async () => {
  const context = env.context;
  // Record the size of every text drawn on the stage's canvases (before the page's scripts run).
  await context.addInitScript(() => {
    window.__canvasText = [];
    const fill = CanvasRenderingContext2D.prototype.fillText;
    CanvasRenderingContext2D.prototype.fillText = function (text, ...rest) {
      if (this.canvas.isConnected && this.canvas.closest('.stage')) window.__canvasText.push({ text: String(text), px: parseFloat(/(\d+(\.\d+)?)px/.exec(this.font)[1]), canvas: this.canvas.id });
      return fill.call(this, text, ...rest);
    };
  });
  const { page, errors } = await openLab(env, 'presenter=1');
  await page.setViewportSize({ width: 1920, height: 1080 });
  // What was drawn before the link was read (presenter=1 with it) does not count.
  await page.evaluate(() => { window.__canvasText = []; });
  await trainAB(page);
  assertInWindow(await page.evaluate(stageBoxes), 'presenter');
  const small = await page.evaluate(() => {
    const out = [];
    for (const el of document.querySelectorAll('body *')) {
      const own = [...el.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && n.textContent.trim());
      const r = el.getBoundingClientRect();
      if (!own || r.width === 0 || el.closest('.visually-hidden, [hidden]')) continue;
      const px = parseFloat(getComputedStyle(el).fontSize);
      if (px < 18) out.push(`${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''} "${el.textContent.trim().slice(0, 30)}" ${px}px`);
    }
    return out;
  });
  assert.deepEqual(small, [], 'HTML text under 18 px');
  const drawn = await page.evaluate(() => window.__canvasText);
  assert.ok(drawn.some((t) => t.canvas === 'chart-reward') && drawn.some((t) => t.canvas === 'arm-canvas') && drawn.some((t) => t.canvas === 'table-canvas'), 'the canvases drew text');
  const tiny = [...new Set(drawn.filter((t) => t.px < 18).map((t) => `#${t.canvas} "${t.text}" ${t.px}px`))];
  assert.deepEqual(tiny, [], 'canvas text under 18 px');
  assert.deepEqual(overlaps(await page.evaluate(() => window.qsdLab.labelBoxes)), []);
  assert.deepEqual(errors, []);
  await page.close();
});

test('on a phone (390×844) the s control stays docked on screen while the curves are scrolled into view', async () => {
  const { page, errors } = await openLab(env);
  await page.setViewportSize({ width: 390, height: 844 });
  await trainAB(page, '0.1');
  for (const id of ['chart-reward', 'chart-success', 'chart-distance']) {
    await page.locator(`#${id}`).evaluate((e) => e.scrollIntoView({ block: 'end' }));
    const m = await page.evaluate((chart) => {
      const r = (el) => el.getBoundingClientRect();
      return { slider: r(document.getElementById('f-scale')), bar: r(document.getElementById('stage-bar')), chart: r(document.getElementById(chart)), height: window.innerHeight, scrolled: window.scrollY };
    }, id);
    assert.ok(m.scrolled > 0, `the page scrolled to #${id}`);
    assert.ok(m.slider.top >= 0 && m.slider.bottom <= m.height, `the s slider is on screen with #${id} (${Math.round(m.slider.top)}–${Math.round(m.slider.bottom)})`);
    assert.ok(m.chart.top >= m.bar.bottom - 0.5 && m.chart.bottom <= m.height + 0.5, `#${id} is in view below the docked bar`);
  }
  assert.deepEqual(overlaps(await page.evaluate(() => window.qsdLab.labelBoxes)), []);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the trade-off chart’s point labels never overlap, for a sweep of close scale factors', async () => {
  const { page, errors } = await openLab(env, 'runs=30&episodes=30&scales=0,0.01,0.02,0.03,0.05,0.1,0.2,0.3');
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'Sweep finished', 120_000);
  await page.evaluate(() => window.qsdLab.settled());
  const { tradeoff } = await page.evaluate(() => window.qsdLab.labelBoxes);
  assert.ok(tradeoff.length >= 2, `some points are labelled (${tradeoff.map((b) => b.text)})`);
  assert.deepEqual(overlaps({ tradeoff }), []);
  assert.deepEqual(errors, []);
  await page.close();
});

/** The effect of B against A over the last half of the episodes, computed here from the two exported JSONs. */
function effectOf(a, b) {
  const n = a.config.episodes;
  const first = Math.floor(n / 2) + 1;
  const mean = (xs) => xs.slice(first - 1, n).reduce((s, x) => s + x, 0) / (n - first + 1);
  const side = (r, curve, rescale) => ({ m: mean(r.curves[curve]), se: mean(r.curves_stderr[curve]) * rescale });
  const succ = (r) => side(r, 'success_rate', Math.sqrt(r.config.runs / (r.config.runs - 1)));
  const [da, db] = [side(a, 'mean_step_distance', 1), side(b, 'mean_step_distance', 1)];
  const rel = (100 * (db.m - da.m)) / da.m;
  const relSe = (100 * Math.sqrt(db.se ** 2 + (db.m / da.m) ** 2 * da.se ** 2)) / Math.abs(da.m);
  const [sa, sb] = [succ(a), succ(b)];
  const pts = 100 * (sb.m - sa.m);
  const ptsSe = 100 * Math.sqrt(sa.se ** 2 + sb.se ** 2);
  return { first, last: n, rel, relLow: rel - 1.96 * relSe, relHigh: rel + 1.96 * relSe, pts, ptsLow: pts - 1.96 * ptsSe, ptsHigh: pts + 1.96 * ptsSe };
}

test('the comparison sentence states B against the pinned A with the numbers computed here from the two exported JSONs', async () => {
  const { page, errors } = await openLab(env, 'runs=200&episodes=60');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const a = JSON.parse(await page.evaluate(() => window.qsdLab.lastResultJson));
  await trainAB(page, '0.25');
  const b = JSON.parse(await page.evaluate(() => window.qsdLab.lastResultJson));
  assert.equal(b.config.scale, 0.25);
  const sentence = await page.locator('#compare-text').textContent();
  const e = effectOf(a, b);
  const f = (v) => v.toFixed(1).replace('-', '−');
  const sign = (v) => (v > 0 ? `+${f(v)}` : f(v));
  assert.equal(sentence, `s = 0.25 vs s = 0.00, episodes ${e.first}–${e.last}: distance per step ${sign(e.rel)}% (95% CI ${f(e.relLow)} to ${f(e.relHigh)}%), success ${sign(e.pts)} points (95% CI ${f(e.ptsLow)} to ${f(e.ptsHigh)})`);
  assert.ok(e.relHigh < 0, `a larger s moves less per step, beyond the noise (${e.rel.toFixed(1)}%)`);
  // Both results are drawn with their bands: A as the kept curve, B as the current one.
  assert.deepEqual(await page.evaluate(() => window.qsdLab.views.keptKeys.length), 1);
  assert.deepEqual(errors, []);
  await page.close();
});

test('Paper 4×4, Train, then Paper 3×3: no error, it retrains, and the arm, the status, the curves and the link all describe 3×3', async () => {
  const { page, errors } = await openLab(env, 'preset=paper-4x4');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  assert.match(await page.getByRole('status').textContent(), /shortest tour \(11\.00\)/);
  await page.getByLabel('Preset', { exact: true }).selectOption('paper-3x3');
  await page.evaluate(() => window.qsdLab.settled());
  const v = await page.evaluate(() => window.qsdLab.views);
  assert.equal(v.tableGrid, '3x3');
  assert.equal(v.armCells, 9, 'the arm’s top view is 3×3');
  assert.equal(v.runKey, JSON.stringify(await page.evaluate(() => window.qsdLab.config)), 'it retrained for 3×3');
  assert.match(await page.getByRole('status').textContent(), /^Finished: .*shortest tour \(7\.00\)/);
  assert.match(await page.locator('#current-label').textContent(), /^current run: /);
  assert.match(page.url(), /#preset=paper-3x3&grid=3x3&/, 'Copy link hands out the 3×3 lab');
  assert.deepEqual(errors, []);
  await page.close();
});

test('Rows 3→4 then Columns 3→4 (G5 the only object, the 3×3 step limit): the core’s warning on the stage and beside Max steps', async () => {
  const { page, errors } = await openLab(env, 'runs=20&episodes=20');
  await page.getByLabel('Rows', { exact: true }).selectOption('4');
  await page.getByLabel('Columns', { exact: true }).selectOption('4');
  await page.evaluate(() => window.qsdLab.settled());
  const warning = 'max-steps 10 is below the 15 free cells: no episode can clean the table (raise it to at least 15)';
  assert.deepEqual(await page.locator('#stage-warnings li').allTextContents(), [warning]);
  assert.equal(await page.locator('#stage-warnings').isVisible(), true);
  assert.equal(await page.locator('#f-max-steps').locator('xpath=..').locator('.field-warning').textContent(), `Warning: ${warning}`);
  // It still trains (a warning, not a refusal), and the JSON carries the same warning.
  assert.equal(await page.evaluate(() => window.qsdLab.run.status), 'finished');
  assert.deepEqual(JSON.parse(await page.evaluate(() => window.qsdLab.lastResultJson)).warnings, [{ field: 'max-steps', message: warning }]);
  await page.getByLabel('Max steps').fill('15');
  await page.evaluate(() => window.qsdLab.settled());
  assert.equal(await page.locator('#stage-warnings').isVisible(), false, 'gone once the limit allows a clean table');
  assert.deepEqual(errors, []);
  await page.close();
});

test('Inside the learner: another run to inspect after many moves shows that run, with no update or distance of the run before', async () => {
  const { page, errors } = await openLab(env, 'runs=20&episodes=30');
  await page.getByRole('checkbox', { name: 'Show Q-values' }).check();
  for (let m = 1; m <= 25; m++) await page.getByRole('button', { name: 'Step move', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.inspect?.position.moves === 25);
  assert.equal(await page.locator('#update-panel').isVisible(), true);
  await page.getByLabel('Run to inspect').fill('3');
  await page.getByLabel('Run to inspect').press('Enter');
  await page.evaluate(() => window.qsdLab.settled());
  assert.equal(await page.evaluate(() => window.qsdLab.inspectRun), 2);
  assert.match(await page.locator('#anim-caption').textContent(), /^Inspector, run 3, before episode 1/);
  assert.equal(await page.locator('#update-panel').isVisible(), false, 'run 1’s update is not shown under run 3');
  assert.deepEqual(errors, []);
  await page.close();
});
