// The Fig. 8 pick in context, under the sweep's tables: what the pick saves against s = 0 with
// its 95% interval (the core's numbers, crate/src/study/pick.rs, never the page's own), the paper's
// own picks (0.10 on 3×3, 0.08 on 4×4), and, for a teaching preset only, why its "paper"
// columns are not meant to match.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, waitForStatus } from './harness.mjs';
import { loadCore } from './core-node.mjs';

let env;
let qsd;
before(async () => { env = await launch(); ({ qsd } = await loadCore()); });
after(async () => { await env?.close(); });

/** Runs the sweep of `hash` and returns the pick's text and the sweep's JSON. */
async function sweepPick(hash) {
  const { page, errors } = await openLab(env, hash);
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'Sweep finished', 120_000);
  await page.waitForFunction(() => !document.getElementById('sweep-pick').hidden);
  const text = await page.locator('#sweep-pick').innerText();
  const json = await page.evaluate(() => window.qsdLab.sweepJson);
  assert.deepEqual(errors, []);
  await page.close();
  return { text, sweep: JSON.parse(json) };
}

test('a teaching preset: the saving is the core’s, the paper’s picks are named, the paper columns explained', async () => {
  const { text, sweep } = await sweepPick('preset=paper-3x3&runs=40&episodes=60&scales=0,0.1,0.2');
  const c = qsd.sweep_pick(sweep).context;
  assert.equal(c.pick, sweep.optimum_scale);
  if (c.saving) {
    const pct = -c.saving.relative_percent;
    assert.match(text, new RegExp(`The Fig\\. 8 pick, s = ${c.pick.toFixed(2)}, moves ${Math.abs(pct).toFixed(1)}% ${pct >= 0 ? 'less' : 'more'} per step than s = 0 \\(plain Q-learning\\)`));
    assert.match(text, /averaged over episodes 31–60/);
    const [lo, hi] = [-c.saving.relative_ci95[1], -c.saving.relative_ci95[0]];
    assert.match(text, new RegExp(`95% interval: [^\\n]*${Math.abs(lo).toFixed(1)}%[^\\n]*${Math.abs(hi).toFixed(1)}%`));
  } else {
    assert.match(text, /is s = 0 \(plain Q-learning\) itself/);
  }
  assert.match(text, /The paper picked s = 0\.10 on its 3×3 table \(reporting 8\.61% less distance\) and s = 0\.08 on its 4×4 table/);
  assert.match(text, /For this table the paper's pick is s = 0\.10\./);
  assert.match(text, /teaching reading of the paper.*“paper” columns are not meant to match/s);
});

test('a replica preset has no teaching note; its table’s pick is 0.08 on 4×4', async () => {
  const { text } = await sweepPick('preset=replica-4x4&runs=10&episodes=30&scales=0,0.08');
  assert.match(text, /For this table the paper's pick is s = 0\.08\./);
  assert.doesNotMatch(text, /teaching reading/);
});
