// Lesson links: lesson=NAME opens a guided sequence; "Do it" sets the step's settings and
// runs it; Next / Back move through the steps, each a link of its own; a lesson that cannot
// be opened says why.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('a lesson walks a class through its steps', async () => {
  const { page, errors } = await openLab(env, 'lesson=what-does-s-do');
  const panel = page.getByRole('region', { name: /What does s do\? — step 1 of 4/ });
  await panel.waitFor();
  assert.match(await panel.textContent(), /Ask the class:.*Why not 100%/);
  await page.getByRole('button', { name: 'Do it', exact: true }).click();
  await waitForStatus(page, 'Ask the class');
  assert.equal(await page.evaluate(() => window.qsdLab.run.status), 'finished');
  assert.equal(await page.evaluate(() => window.qsdLab.run.config.scale), 0);

  await page.getByRole('button', { name: 'Next', exact: true }).click();
  await page.getByRole('region', { name: /step 2 of 4/ }).waitFor();
  assert.match(new URL(page.url()).hash, /lesson=what-does-s-do/);
  assert.match(new URL(page.url()).hash, /step=2/);
  await page.getByRole('button', { name: 'Do it', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.run.config?.scale === 0.1 && window.qsdLab.run.status === 'finished');
  assert.equal(await page.evaluate(() => window.qsdLab.keptCount), 1, 'the s = 0 curve was kept');

  // The step's link opens the same step in a new tab.
  const link = page.url();
  const other = await openLab(env, new URL(link).hash.slice(1));
  await other.page.getByRole('region', { name: /step 2 of 4/ }).waitFor();
  await other.page.close();

  await page.getByRole('button', { name: 'Back', exact: true }).click();
  await page.getByRole('region', { name: /step 1 of 4/ }).waitFor();
  assert.deepEqual(errors, []);
  await page.close();
});

test('a lesson that cannot be opened says why, and the lab works', async () => {
  for (const [name, why] of [['no-such-lesson', /no-such-lesson\.json was not found/], ['Bad_Name', /not a name|lowercase words/]]) {
    const { page } = await openLab(env, `lesson=${name}&runs=10`);
    await page.waitForFunction(() => !document.getElementById('lesson').hidden || document.getElementById('url-warnings').hidden === false);
    const text = `${await page.locator('#lesson').textContent()} ${await page.locator('#url-warnings').textContent()}`;
    assert.match(text, why);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
    await page.close();
  }
});
