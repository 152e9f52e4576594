// The throughput meter's words (web/js/views/meter.js), in Node: three significant figures in
// thousands or millions, and no write to the page while it is hidden or the figure is the same.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createMeter, rateText } from '../../web/js/views/meter.js';

test('rates are worded with three significant figures', () => {
  assert.equal(rateText(46_234_567), '46.2 million steps a second');
  assert.equal(rateText(123_456_789), '123 million steps a second');
  assert.equal(rateText(1_000_000), '1.00 million steps a second');
  assert.equal(rateText(8_765), '8.77 thousand steps a second');
  assert.equal(rateText(950), '950 steps a second');
});

/** An element that counts its text writes. */
function fakeElement() {
  const el = { hidden: true, writes: 0, text: '' };
  Object.defineProperty(el, 'textContent', {
    get: () => el.text,
    set: (t) => { el.writes += 1; el.text = t; },
  });
  return el;
}

test('the meter shows the first figure, rewrites only a changed one and hides again', () => {
  const el = fakeElement();
  const meter = createMeter(el, { hidden: false });
  meter.show(0);
  assert.equal(el.hidden, true, 'nothing measured yet: still hidden');
  meter.show(45_000_000);
  assert.deepEqual([el.hidden, el.text, el.writes], [false, 'Engine: 45.0 million steps a second', 1]);
  meter.show(45_010_000); // the same words
  assert.equal(el.writes, 1);
  meter.show(52_000_000);
  assert.equal(el.writes, 2);
  meter.hide();
  assert.equal(el.hidden, true);
});

test('a hidden page costs the meter nothing', () => {
  const el = fakeElement();
  const doc = { hidden: true };
  const meter = createMeter(el, doc);
  for (let i = 1; i <= 100; i++) meter.show(i * 1e6);
  assert.deepEqual([el.writes, el.hidden], [0, true]);
  doc.hidden = false;
  meter.show(3e7);
  assert.deepEqual([el.writes, el.hidden], [1, false]);
});
