// Exports while a run trains say what they are: Export JSON gives the last
// finished result under a name and message naming its settings (or refuses,
// saying how far training is), and Export CSV of unfinished curves is marked
// partial in its name, its first line and the message.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { downloaded, launch, openLab, statusText, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('Export JSON during a new run downloads the finished result under its own name; Export CSV mid-run is marked partial', async () => {
  const { page, errors } = await openLab(env, 'runs=20&scale=0.1');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  const finished = await page.evaluate(() => window.qsdLab.lastResultJson);

  // A second run with s = 0.2, slow enough to export from while it trains.
  await page.evaluate(() => { location.hash = 'runs=20&scale=0.2&pace=1'; });
  await page.waitForFunction(() => window.qsdLab.state.scale === 0.2 && window.qsdLab.state.pace === '1');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Training: episode');

  const json = await downloaded(page, 'Export JSON');
  assert.equal(json.name, 'qsd-train-3x3-qsd-s0.10-seed1.json');
  assert.ok(json.text === finished, 'the download is the finished s = 0.10 result');
  assert.match(await statusText(page), /^Downloaded qsd-train-3x3-qsd-s0\.10-seed1\.json: the finished result of Q-SD, s = 0\.10 \(not the run in progress\)/);

  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  await waitForStatus(page, 'Paused: episode');
  const { episode, runs_done: done } = await page.evaluate(() => window.qsdLab.run.progress);
  const csv = await downloaded(page, 'Export CSV');
  assert.equal(csv.name, 'qsd-train-3x3-qsd-s0.20-seed1-partial.csv');
  const lines = csv.text.trimEnd().split('\n');
  assert.equal(lines[0], `# partial: runs done ${done} of 20, episode ${episode} of 100`);
  assert.equal(lines[1], 'episode,success_rate,clean_success_rate,mean_reward,mean_steps,mean_episode_distance,mean_step_distance,success_rate_stderr,clean_success_rate_stderr,mean_reward_stderr,mean_steps_stderr,mean_episode_distance_stderr,mean_step_distance_stderr');
  assert.equal(lines.length, 102, 'the comment, the header and one row per episode');
  // The curves the page shows, as the core writes them: an episode no run has reached is empty.
  const shown = await page.evaluate(() => {
    const { curves, stderr } = window.qsdLab.run;
    return { distance: Array.from(curves.mean_episode_distance), error: Array.from(stderr.mean_episode_distance) };
  });
  const cellOf = (v) => (Number.isNaN(v) ? '' : v);
  lines.slice(2).forEach((line, e) => {
    const cells = line.split(',');
    assert.equal(cells[5] === '' ? '' : Number(cells[5]), cellOf(shown.distance[e]), `episode ${e + 1}'s distance`);
    assert.equal(cells[11] === '' ? '' : Number(cells[11]), cellOf(shown.error[e]), `episode ${e + 1}'s standard error`);
  });
  assert.equal(lines.at(-1).split(',')[5], '', 'episode 100: no run has reached it yet');
  assert.match(await statusText(page), new RegExp(`^Downloaded qsd-train-3x3-qsd-s0\\.20-seed1-partial\\.csv: partial curves of Q-SD, s = 0\\.20: runs done ${done} of 20, episode ${episode} of 100`));
  assert.deepEqual(errors, []);
  await page.close();
});

test('Export JSON with no finished result while training refuses and says how far training is', async () => {
  const { page } = await openLab(env, 'runs=20&pace=1');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Training: episode');
  let downloads = 0;
  page.on('download', () => { downloads += 1; });
  // The button is marked unavailable (aria-disabled) but, like every button here, still takes a press.
  assert.equal(await page.locator('#export-json').getAttribute('aria-disabled'), 'true');
  await page.getByRole('button', { name: 'Export JSON', exact: true }).click({ force: true });
  await waitForStatus(page, 'Training is not finished');
  assert.match(await statusText(page), /^Training is not finished: runs done 0 of 20\. Export JSON gives a finished result; pause and Export CSV for the partial curves\.$/);
  await page.waitForTimeout(300);
  assert.equal(downloads, 0);
  await page.close();
});
