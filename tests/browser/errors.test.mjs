// Typed errors end to end (issue 21): every kind of refusal the core makes reaches the page
// through its worker as its parts, {kind, field, allowed, got, reason, message}, and the page's
// words come from those parts: the control a problem names, its range, the value refused.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** The page's engine answers a request (qsdLab.ask: the worker's protocol, web/js/engine/worker.js). */
const ask = (page, msg) => page.evaluate((m) => window.qsdLab.ask(m), msg);

test('every error kind reaches the page as its parts, one per kind', async () => {
  const { page, errors } = await openLab(env, 'runs=20');
  const problem = async (pairs) => (await ask(page, { type: 'resolve', pairs })).problems[0];
  const config = (await ask(page, { type: 'resolve', pairs: [['runs', '20']] })).config;
  const invalid = async (edit) => (await ask(page, { type: 'validate', config: { ...config, ...edit } })).error;
  const cases = [
    [await problem([['epsilon', '7']]), 'out-of-range', 'epsilon', '7'],
    [await problem([['objects', '4,x']]), 'malformed', 'objects', null],
    [await problem([['distance', 'manhattan']]), 'unknown-name', 'distance', '"manhattan"'],
    [await problem([['speed-of-light', '1']]), 'unknown-key', 'key', '"speed-of-light"'],
    [await problem([['runs', '5'], ['runs', '6']]), 'repeated', 'runs', '"6"'],
    [await invalid({ grid: '5x5', objects: [] }), 'too-large', 'grid', null],
    [await invalid({ objects: [0, 1, 2, 3, 4, 5, 6, 7, 8] }), 'invalid', 'objects', null],
  ];
  for (const [e, kind, field, got] of cases) {
    assert.equal(e.kind, kind, JSON.stringify(e));
    assert.equal(e.field, field, kind);
    assert.equal(e.got, got, kind);
    assert.equal(e.message, `${field}: ${e.reason}`, kind);
    assert.equal(e.bytes !== null && e.limit !== null && e.bytes > e.limit, kind === 'too-large', kind);
  }
  // A refusal answered by a request the worker rejects keeps its parts on the Error.
  const rejected = await page.evaluate(() => window.qsdLab.ask({ type: 'export' }).then(
    () => null,
    (e) => ({ kind: e.kind, message: e.message }),
  ));
  assert.deepEqual(rejected, { kind: 'not-ready', message: 'Nothing to export yet: train to the end first.' });
  // A sweep plan's refusal is typed too.
  const planned = await ask(page, { type: 'plan-sweep', config, scales: '0,5000' });
  assert.equal(planned.error.kind, 'out-of-range');
  assert.equal(planned.error.field, 'scales');
  assert.deepEqual(errors, []);
});

test('the page’s words for a refused link value come from the parts: a repeat, a range, a name', async () => {
  const { page } = await openLab(env, 'runs=20&seed=1&seed=2&alpha=2&algorithm=greedy');
  const notices = await page.evaluate(() => document.getElementById('url-warnings')?.textContent ?? document.body.textContent);
  assert.match(notices, /URL key seed is given more than once; the last value, 2, is used/);
  assert.match(notices, /URL value alpha=2: must be in \(0, 1\], got 2; using 0\.3/);
  assert.match(notices, /URL value algorithm=greedy: unknown "greedy"; allowed: q, qsd, sarsa, expected-sarsa, shaped, aware; using qsd/);
});
