// Bad input in a control: a message next to it (aria-invalid and
// aria-describedby), Train refused, nothing lost; and the core's own
// validation (cross-field rules) is surfaced too.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, statusText, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('a bad value is flagged next to its control and Train is refused', async () => {
  const { page } = await openLab(env, 'runs=20');
  const alpha = page.getByLabel('Learning rate α');
  await alpha.fill('1.5');
  // The core reads the value (through the worker), so the verdict takes a round trip.
  await page.waitForFunction(() => document.getElementById('f-alpha').getAttribute('aria-invalid') === 'true');
  const describedBy = (await alpha.getAttribute('aria-describedby')).split(' ');
  const message = page.locator('#e-alpha');
  assert.ok(describedBy.includes('e-alpha'), 'the message describes the control');
  assert.equal(await message.isVisible(), true);
  assert.match(await message.textContent(), /out of range/);
  // The URL keeps the last good value.
  assert.equal(new URLSearchParams(new URL(page.url()).hash.slice(1)).get('alpha'), '0.3');

  await page.getByRole('button', { name: 'Train', exact: true }).click();
  assert.match(await statusText(page), /Fix Learning rate α first/);
  assert.equal(await page.evaluate(() => window.qsdLab.run.status), 'idle');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'f-alpha', 'focus goes to the bad control');

  await alpha.fill('0.4');
  await page.waitForFunction(() => document.getElementById('f-alpha').getAttribute('aria-invalid') === null);
  assert.equal(await message.isVisible(), false);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.close();
});

test('the core’s validate_config message is shown and blocks Train', async () => {
  // ε min may not exceed ε: a rule only the core checks.
  const { page } = await openLab(env, 'runs=20&epsilon=0.1&epsilon-min=0.5');
  const coreError = page.locator('#core-error');
  await coreError.waitFor({ state: 'visible' });
  assert.match(await coreError.textContent(), /epsilon/i);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  assert.match(await statusText(page), /refuses these settings/);
  // Train's refusal sends the keyboard to the field the core named (it opens "More settings").
  assert.equal(await page.evaluate(() => document.activeElement.id), 'f-epsilon-min');
  await page.getByLabel('Minimum ε').fill('0');
  await coreError.waitFor({ state: 'hidden' });
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.close();
});
