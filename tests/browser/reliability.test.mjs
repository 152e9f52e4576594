// The page under attack: a reload keeps the work, an engine crash while a
// sweep is assembled costs a retry (not the sweep), long work asks first, and
// random hostile links never break the page or Train.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { generator, launch, openLab, statusText, waitEngineReady, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('a reload of the tab keeps the finished result, the kept curves and the sweep', async () => {
  const { page, errors } = await openLab(env, 'runs=20&episodes=30&scale=0.05&scales=0,0.1');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByRole('button', { name: 'Keep', exact: true }).click();
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'Sweep finished');
  const before = await page.evaluate(() => ({ result: window.qsdLab.lastResultJson, sweep: window.qsdLab.sweepJson }));

  await page.reload();
  await waitEngineReady(page, 30_000);
  await waitForStatus(page, 'Restored');
  assert.match(await statusText(page), /Restored from before the reload: the result of Q-SD, s = 0\.05; 1 kept curve; the last sweep\./);
  const after = await page.evaluate(() => ({ result: window.qsdLab.lastResultJson, sweep: window.qsdLab.sweepJson, kept: window.qsdLab.keptCount }));
  assert.equal(after.result, before.result);
  assert.equal(after.sweep, before.sweep);
  assert.equal(after.kept, 1);
  assert.match(await page.locator('#legend').textContent(), /s = 0\.05/);
  // Export JSON gives the restored result, named as the shown run's.
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Export JSON', exact: true }).click(),
  ]);
  assert.equal(download.suggestedFilename(), 'qsd-train-3x3-qsd-s0.05-seed1.json');

  // Another tab starts afresh.
  const other = await openLab(env, 'runs=20');
  assert.equal(await other.page.evaluate(() => window.qsdLab.keptCount), 0);
  assert.deepEqual(errors, []);
  await other.page.close();
  await page.close();
});

test('a reload the moment the status says Finished keeps that result (it is saved before the word)', async () => {
  const { page, errors } = await openLab(env, 'runs=20&episodes=30&scale=0.15');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const before = await page.evaluate(() => window.qsdLab.lastResultJson);
  await page.reload();
  await waitEngineReady(page, 30_000);
  await waitForStatus(page, 'Restored');
  assert.equal(await page.evaluate(() => window.qsdLab.lastResultJson), before);
  assert.deepEqual(errors, []);
  await page.close();
});

test('an engine crash while the sweep is assembled keeps the finished scale factors and assembles again', async () => {
  const page = await env.context.newPage();
  // The first `assemble` the page posts is preceded by a deliberate panic of the same worker.
  await page.addInitScript(() => {
    const post = Worker.prototype.postMessage;
    let crashed = false;
    Worker.prototype.postMessage = function (msg, ...rest) {
      if (!crashed && msg?.type === 'assemble') {
        crashed = true;
        post.call(this, { type: 'crash' });
      }
      return post.call(this, msg, ...rest);
    };
  });
  await page.goto(`${env.url}#runs=10&episodes=20&scales=0,0.1,0.2`);
  await waitEngineReady(page, 30_000);
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.sweepJson !== null, null, { timeout: 30_000 });
  const sweep = JSON.parse(await page.evaluate(() => window.qsdLab.sweepJson));
  assert.deepEqual(sweep.results.map((r) => r.scale), [0, 0.1, 0.2]);
  assert.equal(await page.locator('#engine-error').isVisible(), true, 'the crash was reported');
  await page.close();
});

test('work estimated over 30 s says how long and asks first; No starts nothing', async () => {
  const { page } = await openLab(env, 'runs=100000&episodes=10000&max-steps=100');
  const asked = new Promise((resolve) => page.once('dialog', async (d) => { resolve(d.message()); await d.dismiss(); }));
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  assert.match(await asked, /This may take up to about [\d.]+ (minutes|hours) \(100000 runs × 10000 episodes × up to 100 steps\)/);
  await waitForStatus(page, 'Not started');
  assert.equal(await page.evaluate(() => window.qsdLab.run.status), 'idle');
  await page.close();
});

const KEYS = ['preset', 'grid', 'objects', 'algorithm', 'distance', 'start', 'alpha', 'gamma', 'epsilon', 'epsilon-decay',
  'epsilon-min', 'max-steps', 'scale', 'seed', 'reward-clean', 'reward-object', 'reward-repeat', 'scales', 'pace', 'speed',
  'classroom', 'distance-view', 'toString', '__proto__', 'constructor', 'valueOf', 'hasOwnProperty', '', 'x', 'runs', 'episodes'];
const VALUES = ['', '0', '1', '-1', '0.5', '1e308', '-0', 'NaN', 'Infinity', '0x10', 'abc', '3x3', '4x4', '7x7', '2x2', 'none',
  '0,1', '4', '99', 'paper-4x4', 'qsd', 'aware', 'joint', 'max', 'true', '%E2%9C%93', '<b>x</b>', '1,2,3,4,5,6,7,8,9,10'];

test('random hostile links never throw, and Train always answers', async () => {
  const random = generator(20261216);
  const pick = (list) => list[Math.floor(random() * list.length)];
  const { page, errors } = await openLab(env);
  page.on('dialog', (d) => d.dismiss());
  for (let i = 0; i < 40; i++) {
    const pairs = Array.from({ length: 1 + Math.floor(random() * 6) }, () => `${pick(KEYS)}=${pick(VALUES)}`);
    // Small work whatever else the link says (a repeated key warns and the last value wins).
    const hash = [...pairs, 'runs=3', 'episodes=3', 'max-steps=5'].join('&');
    await page.goto('about:blank');
    await page.goto(`${env.url}#${hash}`);
    await waitEngineReady(page);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    // Train either finishes or says why it cannot start.
    await page.waitForFunction(() => /Finished|Fix |refuses|refused/.test(document.getElementById('status').textContent), null, { timeout: 20_000 })
      .catch(async () => assert.fail(`#${hash}: Train did not answer; status: ${await statusText(page)}`));
    assert.deepEqual(errors, [], `#${hash}`);
  }
  await page.close();
});
