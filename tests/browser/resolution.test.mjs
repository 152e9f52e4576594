// One resolution rule: the same preset / grid / objects / start keys, given as
// a link to the page and as flags to `qsd train`, give identical configs.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, qsd, waitEngineReady } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** Each case is a list of [key, value]: a URL key, and the flag of the same name. */
const CASES = [
  [],
  [['preset', 'paper-3x3']],
  [['preset', 'paper-4x4']],
  [['grid', '3x3']],
  [['grid', '4x4']],
  [['grid', '4X4']],
  [['grid', '04x4']],
  [['grid', '4x04']],
  [['preset', 'paper-3x3'], ['grid', '4x4']],
  [['preset', 'paper-4x4'], ['grid', '3x3']],
  [['preset', 'paper-3x3'], ['grid', '2x4']],
  [['grid', '2x4']],
  [['grid', '2x4'], ['objects', '1,3']],
  [['preset', 'paper-4x4'], ['grid', '2x4'], ['objects', 'none']],
  [['grid', '5x2'], ['objects', '0']],
  [['preset', 'paper-4x4'], ['objects', '0,15']],
  [['objects', 'none']],
  [['start', '0']],
  [['preset', 'paper-4x4'], ['start', '15']],
  [['grid', '3x2'], ['start', '5'], ['objects', '2']],
  [['preset', 'paper-3x3'], ['grid', '4x4'], ['objects', '5'], ['start', '3']],
  [['start', '']],
  [['grid', '6x6'], ['objects', '0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18']],
];

test('a link and the same qsd flags resolve to identical configs', async () => {
  const { page, errors } = await openLab(env);
  for (const keys of CASES) {
    const common = [['runs', '1'], ['episodes', '1']];
    const all = [...keys, ...common];
    const hash = all.map(([k, v]) => `${k}=${encodeURIComponent(v)}`).join('&');
    await page.goto('about:blank');
    await page.goto(`${env.url}#${hash}`);
    await waitEngineReady(page, 30_000);
    const shown = await page.evaluate(() => window.qsdLab.config);
    const flags = all.flatMap(([k, v]) => [`--${k}`, v]);
    const cli = JSON.parse(qsd(['train', ...flags, '--format', 'json']));
    assert.deepEqual(shown, cli.config, `#${hash} vs qsd train ${flags.join(' ')}`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});
