// Classroom slider experiments: moving s retrains by itself, the run before
// stays as a faint "before" ghost with its label, and with the toggle off the
// last run's sentences say they are the last run's. The latency from the last
// slider input to the finished 1000-run curves is printed (the target lives
// in the README's speed section, not in a timed assertion).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** Set s in the exact box and measure, in the page, until the new run's first curve and its end. */
async function moveS(page, value) {
  await page.getByLabel('Scale factor s (exact)').fill(String(value));
  const t0 = await page.evaluate(() => performance.now());
  const partial = await page.waitForFunction((s) => {
    const r = window.qsdLab.run;
    return r.config?.scale === s && r.curves?.success_rate?.length > 0 ? performance.now() : false;
  }, value, { timeout: 30_000 });
  const done = await page.waitForFunction((s) => {
    const r = window.qsdLab.run;
    return r.config?.scale === s && r.status === 'finished' ? performance.now() : false;
  }, value, { timeout: 30_000 });
  return { partial: (await partial.jsonValue()) - t0, finished: (await done.jsonValue()) - t0 };
}

for (const preset of ['paper-3x3', 'paper-4x4']) {
  test(`${preset}: moving s retrains by itself and keeps the run before as a ghost`, async () => {
    const { page, errors } = await openLab(env, `preset=${preset}`);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
    const times = [];
    // Three moves of s in a row are one edit: the ghost is the result it started from (s = 0),
    // not the previous tick. (In a row however slowly this machine trains them: the pause that
    // would end the edit is set long, and the edit is ended below by the page's own hook.)
    await page.evaluate(() => window.qsdLab.setEditPause(1e9));
    for (const s of [0.1, 0.2, 0.05]) times.push(await moveS(page, s));
    assert.match(await page.locator('#legend').textContent(), /before: Q-SD, s = 0\.00/, 'the result the edit started from is the ghost, with its label');
    assert.match(await page.locator('#current-label').textContent(), /s = 0\.05/);
    // Once the edit has ended (the user paused), the next move starts from s = 0.05.
    await page.evaluate(() => window.qsdLab.endEdit());
    times.push(await moveS(page, 0.15));
    assert.match(await page.locator('#legend').textContent(), /before: Q-SD, s = 0\.05/, 'a new edit starts from the result shown');
    assert.equal((await page.locator('#legend').textContent()).match(/before:/g).length, 1, 'one ghost, listed once');
    const ms = (k) => times.map((t) => Math.round(t[k])).join(', ');
    console.log(`# ${preset}, 1000 runs: first partial curve after ${ms('partial')} ms; finished after ${ms('finished')} ms (the 80 ms retrain delay included)`);
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test('with retraining off, a changed s leaves the last run labelled as the last run', async () => {
  const { page } = await openLab(env, 'runs=50&auto=0');
  assert.equal(await page.getByLabel('Retrain when a setting changes').isChecked(), false);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByLabel('Scale factor s (exact)').fill('0.2');
  await page.waitForFunction(() => /last run: Q-SD, s = 0\.00.*not the settings shown now/.test(document.getElementById('current-label').textContent));
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => window.qsdLab.run.config.scale), 0, 'nothing retrained');
  const gap = page.locator('#gap-text');
  if (await gap.isVisible()) assert.match(await gap.textContent(), /^For the last run \(Q-SD, s = 0\.00/);
  await page.close();
});

test('a chart reads out the episode and every curve, by pointer and by keyboard', async () => {
  const { page, errors } = await openLab(env, 'runs=50&episodes=40');
  // An empty chart claims no range: no tick labels yet, only its message.
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByLabel('Scale factor s (exact)').fill('0.2');
  await page.waitForFunction(() => window.qsdLab.run.config?.scale === 0.2 && window.qsdLab.run.status === 'finished');
  const chart = page.locator('#chart-success');
  await chart.focus();
  const readout = page.locator('#chart-success ~ .readout');
  await page.waitForFunction(() => /^Episode 40 — /.test(document.querySelector('#chart-success ~ .readout').textContent));
  await page.keyboard.press('Home');
  await page.keyboard.press('ArrowRight');
  const text = await readout.textContent();
  assert.match(text, /^Episode 2 — before: Q-SD, s = 0\.00: [\d.]+%; Q-SD, s = 0\.20 \(current\): [\d.]+%$/);
  // The values are the curves' own.
  const want = await page.evaluate(() => (window.qsdLab.run.curves.success_rate[1] * 100).toFixed(1));
  assert.ok(text.endsWith(`${want}%`), `${text} ends with ${want}%`);
  const box = await chart.boundingBox();
  await page.mouse.move(box.x + box.width - 16, box.y + box.height / 2);
  assert.match(await readout.textContent(), /^Episode (39|40) — /);
  assert.deepEqual(errors, []);
  await page.close();
});

test('every curve carries its 95% band, ±1.96 of the core’s standard errors, and the toggle hides them', async () => {
  const { page } = await openLab(env, 'runs=20&episodes=30');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const check = await page.evaluate(() => {
    const stderr = JSON.parse(window.qsdLab.lastResultJson).curves_stderr;
    const { curves, bands } = window.qsdLab.charts.current;
    const i = 20;
    return {
      upper: bands.mean_reward.upper[i], want: curves.mean_reward[i] + 1.96 * stderr.mean_reward[i],
      lower: bands.success_rate.lower[i], floor: Math.max(0, curves.success_rate[i] - 1.96 * stderr.success_rate[i]),
      drawn: window.qsdLab.charts.series({ curve: 'mean_reward' }).at(-1).band !== undefined,
    };
  });
  assert.ok(Math.abs(check.upper - check.want) < 1e-12, `${check.upper} vs ${check.want}`);
  assert.ok(Math.abs(check.lower - check.floor) < 1e-12);
  assert.equal(check.drawn, true);
  await page.getByText('Show 95% bands').click();
  assert.equal(await page.evaluate(() => window.qsdLab.charts.series({ curve: 'mean_reward' }).at(-1).band), undefined);
  assert.match(new URL(page.url()).hash, /bands=0/);
  await page.close();
});

test('lines are named at their ends in plain words', async () => {
  const { page } = await openLab(env, 'runs=30&episodes=30');
  // Record the text drawn on the charts (the canvas keeps no text of its own).
  await page.evaluate(() => {
    window.__drawn = [];
    const fill = CanvasRenderingContext2D.prototype.fillText;
    CanvasRenderingContext2D.prototype.fillText = function (text, ...rest) {
      window.__drawn.push(String(text));
      return fill.call(this, text, ...rest);
    };
  });
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByLabel('Scale factor s (exact)').fill('0.2');
  await page.waitForFunction(() => window.qsdLab.run.config?.scale === 0.2 && window.qsdLab.run.status === 'finished');
  await page.waitForFunction(() => window.__drawn.includes('s = 0.20') && window.__drawn.includes('before: s = 0.00'));
  await page.close();
});
