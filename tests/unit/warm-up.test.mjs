// The worker's idle warm-up (web/js/engine/warm-up.js), against a fake core that counts what is asked
// of it: it trains one lab per fast rule to the end and frees each, reads what the worker reads
// after a slice, stops (and frees its lab) as soon as real work starts, and reports a failure
// instead of throwing it.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { warmUp } from '../../web/js/engine/warm-up.js';

/** A core whose labs finish after `slices` advance() calls; `log` records every call. */
function fakeCore({ slices = 3, failOn = null } = {}) {
  const log = [];
  class Lab {
    constructor(config) {
      this.config = config;
      this.calls = 0;
      log.push(`new ${config.algorithm}`);
    }
    advance(budget) {
      if (failOn === this.config.algorithm) throw new Error('core refused');
      log.push(`advance ${budget}`);
      this.calls += 1;
      return this.calls >= slices;
    }
    curves() { log.push('curves'); }
    curves_stderr() { log.push('curves_stderr'); }
    live_episode() { log.push('live_episode'); }
    progress() { log.push('progress'); }
    result_json() { log.push('result_json'); return '{}'; }
    free() { log.push(`free ${this.config.algorithm}`); }
  }
  const resolve_config = (pairs) => ({ config: Object.fromEntries(pairs) });
  return { qsd: { Lab, resolve_config }, log };
}

const ended = (qsd, busy) => new Promise((resolve) => warmUp(qsd, busy, resolve));

test('an idle worker trains one small lab per fast rule to its end, then says it finished', async () => {
  const { qsd, log } = fakeCore();
  const end = await ended(qsd, () => false);
  assert.equal(end.finished, true);
  assert.equal(end.error, null);
  assert.ok(end.ms >= 0);
  assert.deepEqual(log.filter((l) => l.startsWith('new') || l.startsWith('free')), ['new qsd', 'free qsd', 'new q', 'free q']);
  assert.equal(log.filter((l) => l.startsWith('advance')).length, 6);
  assert.equal(log.filter((l) => l === 'result_json').length, 2);
  // After every slice, what postProgress reads.
  for (const read of ['curves', 'curves_stderr', 'live_episode', 'progress']) {
    assert.equal(log.filter((l) => l === read).length, 6, read);
  }
});

test('real work stops the warm-up at the next slice and frees its lab', async () => {
  const { qsd, log } = fakeCore({ slices: 100 });
  let slices = 0;
  const end = await ended(qsd, () => {
    slices += 1;
    return slices > 2; // the page starts a training after two slices
  });
  assert.equal(end.finished, false);
  assert.equal(end.error, null);
  assert.deepEqual(log.filter((l) => l.startsWith('new') || l.startsWith('free')), ['new qsd', 'free qsd']);
  assert.equal(log.filter((l) => l.startsWith('advance')).length, 2);
});

test('a failure in the core ends the warm-up with the error, not an exception', async () => {
  const { qsd, log } = fakeCore({ failOn: 'q' });
  const end = await ended(qsd, () => false);
  assert.equal(end.finished, false);
  assert.equal(end.error, 'core refused');
  assert.deepEqual(log.filter((l) => l.startsWith('new') || l.startsWith('free')), ['new qsd', 'free qsd', 'new q', 'free q']);
});
