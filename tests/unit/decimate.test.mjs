// The charts' decimation (web/js/views/decimate.js), in Node: exact for short
// series, every column's extremes kept, at most four points a column, NaN as
// breaks, and the buffer reused.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Decimated, decimate } from '../../web/js/views/decimate.js';

/** The decimated points as [x, y] pairs (breaks as [NaN, NaN]). */
const points = (d) => Array.from({ length: d.length }, (_, i) => [d.xy[2 * i], d.xy[2 * i + 1]]);
/** A seeded wiggly curve with one spike up and one down. */
function curve(n, seed = 1) {
  let s = seed;
  const rnd = () => ((s = (s * 1103515245 + 12345) % 2147483648) / 2147483648);
  const v = Float64Array.from({ length: n }, (_, i) => 1 + Math.exp(-i / (n / 5)) + 0.1 * rnd());
  v[Math.floor(n / 2)] = 9;
  v[Math.floor(n / 3)] = -4;
  return v;
}
const columnOf = (x, n, columns) => Math.min(columns - 1, Math.floor(((x - 1) * columns) / (n - 1)));

test('a series no longer than the columns comes back exactly', () => {
  const v = [3, 1, 4, 1, 5, 9, 2, 6];
  assert.deepEqual(points(decimate(v, 1, 8, 8)), v.map((y, i) => [i + 1, y]));
  assert.deepEqual(points(decimate(v, 1, 8, 300)), v.map((y, i) => [i + 1, y]));
  const d = decimate(v, 1, 8, 8);
  assert.deepEqual([d.lo, d.hi, d.finite], [1, 9, 8]);
});

test('a long series keeps each column’s first, lowest, highest and last sample, in order', () => {
  const n = 10_000;
  const columns = 300;
  const v = curve(n);
  const d = decimate(v, 1, n, columns);
  const got = points(d);
  assert.ok(got.length <= 4 * columns, `${got.length} points for ${columns} columns`);
  // x strictly increases and every point is a sample of the input.
  for (let i = 0; i < got.length; i++) {
    assert.equal(got[i][1], v[got[i][0] - 1]);
    if (i) assert.ok(got[i][0] > got[i - 1][0]);
  }
  // Per column: the same extremes as the full data, and its first and last sample.
  const full = new Map();
  v.forEach((y, i) => {
    const c = columnOf(i + 1, n, columns);
    const e = full.get(c) ?? { first: i + 1, last: i + 1, lo: y, hi: y };
    full.set(c, { ...e, last: i + 1, lo: Math.min(e.lo, y), hi: Math.max(e.hi, y) });
  });
  const kept = new Map();
  for (const [x, y] of got) {
    const c = columnOf(x, n, columns);
    const e = kept.get(c) ?? { first: x, last: x, lo: y, hi: y };
    kept.set(c, { ...e, last: x, lo: Math.min(e.lo, y), hi: Math.max(e.hi, y) });
  }
  assert.deepEqual(kept, full);
  // The spikes survive, and the bounds are those of the whole series.
  assert.ok(got.some(([x, y]) => x === n / 2 + 1 && y === 9));
  assert.ok(got.some(([x, y]) => x === Math.floor(n / 3) + 1 && y === -4));
  assert.deepEqual([d.lo, d.hi, d.finite], [-4, 9, n]);
});

test('a column whose samples are all equal keeps only its first and last', () => {
  const v = new Float64Array(1000).fill(2);
  const got = points(decimate(v, 1, 1000, 10));
  assert.ok(got.length <= 20);
  assert.ok(got.every(([, y]) => y === 2));
  assert.deepEqual(got[0], [1, 2]);
  assert.deepEqual(got.at(-1), [1000, 2]);
});

test('NaN breaks the line where it is, never first or last, and counts for nothing', () => {
  // Short: exact, with one break per gap.
  const short = [NaN, 1, 2, NaN, NaN, 3, NaN];
  const d = decimate(short, 1, 7, 100);
  assert.deepEqual(points(d), [[2, 1], [3, 2], [NaN, NaN], [6, 3]]);
  assert.deepEqual([d.lo, d.hi, d.finite], [1, 3, 3]);
  // Long: a gap in the middle of a column splits it in two, and a NaN tail (episodes no run
  // has reached yet) adds nothing.
  const n = 10_000;
  const v = curve(n);
  for (let i = 4000; i < 4003; i++) v[i] = NaN;
  v.fill(NaN, 8000);
  const got = points(decimate(v, 1, n, 200));
  const breaks = got.filter(([x]) => Number.isNaN(x));
  assert.equal(breaks.length, 1);
  const at = got.findIndex(([x]) => Number.isNaN(x));
  assert.equal(got[at - 1][0], 4000);
  assert.equal(got[at + 1][0], 4004);
  assert.ok(got.at(-1)[0] === 8000);
  // All NaN: nothing at all.
  const none = decimate(new Float64Array(5000).fill(NaN), 1, 5000, 100);
  assert.deepEqual([none.length, none.finite, none.lo, none.hi], [0, 0, Infinity, -Infinity]);
});

test('infinite values are treated like NaN (a gap), not as extremes', () => {
  const d = decimate([1, Infinity, 2, -Infinity, 3], 1, 5, 10);
  assert.deepEqual(points(d), [[1, 1], [NaN, NaN], [3, 2], [NaN, NaN], [5, 3]]);
  assert.deepEqual([d.lo, d.hi], [1, 3]);
});

test('a curve shorter than the axis (the current run) bins by its x, not its length', () => {
  // 2000 episodes on a 10 000-episode axis of 300 columns use only the first 60 columns.
  const v = curve(2000);
  const got = points(decimate(v, 1, 10_000, 300));
  const used = new Set(got.map(([x]) => columnOf(x, 10_000, 300)));
  assert.ok(Math.max(...used) <= 60);
  assert.ok(got.length <= 4 * 61);
});

test('the buffer is reused: no new array once it is big enough', () => {
  const out = new Decimated(16);
  const v = curve(10_000);
  decimate(v, 1, 10_000, 300, out);
  const { xy } = out;
  decimate(curve(10_000, 7), 1, 10_000, 300, out);
  assert.equal(out.xy, xy);
  // A copy is right-sized and independent.
  const copy = out.copy();
  assert.equal(copy.xy.length, 2 * out.length);
  assert.deepEqual(points(copy), points(out));
  decimate([1, 2, 3], 1, 3, 300, out);
  assert.notDeepEqual(points(copy), points(out));
});
