// The rival algorithms run in the page too: choosing one in the Algorithm select trains it in
// the worker, and Export JSON equals `qsd train --algorithm …` for the same settings.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { downloaded, launch, openLab, qsd, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const SETTINGS = { grid: '3x3', runs: '20', episodes: '40', scale: '0.1', seed: '3' };

for (const algorithm of ['sarsa', 'aware']) {
  test(`${algorithm}: the page's result equals the CLI's`, async () => {
    const args = ['train', ...Object.entries(SETTINGS).flatMap(([k, v]) => [`--${k}`, v]), '--algorithm', algorithm, '--format', 'json'];
    const cli = qsd(args);

    const { page, errors } = await openLab(env, new URLSearchParams(SETTINGS).toString());
    await page.getByText('More settings').click(); // the select sits in the collapsed details
    await page.getByLabel('Algorithm').selectOption(algorithm);
    assert.match(await page.evaluate(() => location.hash), new RegExp(`algorithm=${algorithm}`));
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
    const { text } = await downloaded(page, 'Export JSON');
    assert.equal(JSON.parse(text).config.algorithm, algorithm);
    assert.equal(text.replace(/\n$/, ''), cli.replace(/\n$/, ''));
    assert.deepEqual(errors, []);
    await page.close();
  });
}
