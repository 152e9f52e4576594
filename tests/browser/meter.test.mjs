// The throughput meter under the status line: hidden before a run, the engine's steps a
// second while it trains and after it finishes (the worker's own figure, steps counted by the
// core), hidden again by Reset, outside the status live region, and no writes while the page
// is hidden. Screenshots of the status with the meter at 1280×800 and 390×844 go to
// /tmp/speed-shots/.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir } from 'node:fs/promises';
import { launch, openLab, waitForStatus } from './harness.mjs';

const SHOTS = '/tmp/speed-shots';
const METER = /^Engine: \d+(\.\d+)? (million |thousand )?steps a second$/;

let env;
before(async () => {
  env = await launch();
  await mkdir(SHOTS, { recursive: true });
});
after(async () => { await env?.close(); });

/** The meter's visibility and text. */
const meter = (page) => page.evaluate(() => {
  const el = document.getElementById('meter');
  return { hidden: el.hidden, text: el.textContent, live: el.closest('[aria-live]') !== null };
});

test('the meter shows the engine’s steps a second while training and after, and Reset hides it', async () => {
  const { page, errors } = await openLab(env, 'runs=1000&episodes=1500');
  assert.equal((await meter(page)).hidden, true, 'no run yet');
  // Every progress report's figure, as the page received it.
  await page.evaluate(() => {
    window.seen = [];
    new MutationObserver(() => window.seen.push(document.getElementById('meter').textContent))
      .observe(document.getElementById('meter'), { childList: true, characterData: true, subtree: true });
  });
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.waitForFunction(() => !document.getElementById('meter').hidden, null, { timeout: 20_000 });
  const during = await meter(page);
  assert.match(during.text, METER);
  assert.equal(during.live, false, 'a changing figure stays out of the live region');
  if ((await page.getByRole('status').textContent()).startsWith('Training')) {
    await page.locator('.stage').screenshot({ path: `${SHOTS}/meter-training-1280.png` });
    await page.screenshot({ path: `${SHOTS}/meter-page-1280.png` });
  }
  await waitForStatus(page, 'Finished', 60_000);
  const after = await meter(page);
  assert.match(after.text, METER, 'the run’s figure stays after it finishes');
  // The figure is the worker's: total steps over its time inside advance(), in millions here.
  const steps = await page.evaluate(() => JSON.parse(window.qsdLab.lastResultJson).total_steps);
  assert.ok(steps > 1e7, `${steps} steps`);
  assert.match(after.text, /million/);
  const rate = await page.evaluate(() => window.qsdLab.stepsPerSecond);
  assert.ok(rate > 1e6 && rate < 1e9, `${rate} steps a second`);
  await page.locator('.stage').screenshot({ path: `${SHOTS}/meter-finished-1280.png` });
  await page.setViewportSize({ width: 390, height: 844 });
  await page.locator('.stage').scrollIntoViewIfNeeded();
  await page.locator('.stage').screenshot({ path: `${SHOTS}/meter-finished-390.png` });
  await page.screenshot({ path: `${SHOTS}/meter-page-390.png` });
  await page.getByRole('button', { name: 'Reset', exact: true }).click();
  await waitForStatus(page, 'Reset');
  assert.equal((await meter(page)).hidden, true);
  assert.ok((await page.evaluate(() => window.seen.length)) >= 1);
  assert.deepEqual(errors, []);
  await page.close();
});

test('while the page is hidden the meter is not written', async () => {
  // A slow pace: progress reports keep coming, five rounds a second.
  const { page, errors } = await openLab(env, 'runs=200&pace=5');
  await page.evaluate(() => {
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => window.fakeHidden === true });
    window.fakeHidden = true;
    window.writes = 0;
    new MutationObserver((m) => { window.writes += m.length; })
      .observe(document.getElementById('meter'), { childList: true, characterData: true, subtree: true, attributes: true });
  });
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.run.progress?.episode >= 4, null, { timeout: 20_000 });
  assert.equal(await page.evaluate(() => window.writes), 0, 'hidden: no writes');
  await page.evaluate(() => { window.fakeHidden = false; });
  await page.waitForFunction(() => !document.getElementById('meter').hidden, null, { timeout: 10_000 });
  assert.match((await meter(page)).text, METER);
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  assert.deepEqual(errors, []);
  await page.close();
});
