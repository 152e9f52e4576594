// The greedy tour's numbered path (tour-path.js, pure layout): every step's number in its own
// cell, badges apart from each other and off the values, one arrow per move ending at its
// badge, a crowded cell folded into "+n"; the tour in words; and the state picker's flip of one clean bit.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { badgeRadius, slotsOf, tourLayout } from '../../web/js/views/tour-path.js';
import { valueBox } from '../../web/js/views/q-values.js';
import { flipClean } from '../../web/js/panels/state-picker.js';
import { listed, tourText } from '../../web/js/views/inspector-view.js';

/** A grid of `cols` columns with cells of `size` at (10, 40), as TableView lays it out. */
function grid(rows, cols, size, { values = true, objects = [] } = {}) {
  return {
    corner: (g) => ({ x: 10 + (g % cols) * size, y: 40 + Math.floor(g / cols) * size }),
    size,
    keepOut: () => (values ? [valueBox(size, false, true).box] : []),
    objects: new Set(objects),
    measure: (text) => text.length * 6,
    cells: rows * cols,
  };
}

const cellOf = (g, { x, y }) => {
  const c = g.corner(0);
  const col = Math.floor((x - c.x) / g.size);
  const row = Math.floor((y - c.y) / g.size);
  return row * Math.round(Math.sqrt(g.cells)) + col;
};

/** A seeded walk of `n` cells (repeats and objects included). */
function walk(cells, n, seed) {
  let s = seed;
  return Array.from({ length: n }, () => {
    s = (s * 1103515245 + 12345) % 2147483648;
    return s % cells;
  });
}

test('every step is numbered inside its own cell, 2×2 to 6×6, phone to desktop sizes', () => {
  for (const n of [2, 3, 4, 5, 6]) {
    for (const size of [41, 58, 75, 130]) {
      const g = grid(n, n, size);
      const sequence = walk(n * n, 3 * n * n, n * size);
      const t = tourLayout({ ...g, sequence, start: null });
      assert.equal(t.steps.length, sequence.length, `${n}×${n} at ${size} px: one place per step`);
      t.steps.forEach((p, i) => {
        assert.equal(p.step, i + 1);
        assert.equal(cellOf(g, p), sequence[i], `${n}×${n} at ${size} px: step ${i + 1} in G${sequence[i] + 1}`);
      });
    }
  }
});

test('badges in one cell do not overlap, and keep off the value and the corners', () => {
  const size = 75;
  const corners = [[0, 0, 24, 16], [58, 0, size, 20]];
  const g = { ...grid(3, 3, size), keepOut: () => [valueBox(size, false, true).box, ...corners] };
  const t = tourLayout({ ...g, sequence: [0, 1, 0, 1, 0, 1, 0, 1, 2, 2], start: null });
  const r = badgeRadius(size);
  for (const a of t.badges) {
    const c = g.corner(a.cell);
    for (const [x0, y0, x1, y1] of g.keepOut(a.cell)) {
      const inside = a.x > c.x + x0 - r && a.x < c.x + x1 + r && a.y > c.y + y0 - r && a.y < c.y + y1 + r;
      const dx = Math.max(c.x + x0 - a.x, 0, a.x - c.x - x1);
      const dy = Math.max(c.y + y0 - a.y, 0, a.y - c.y - y1);
      assert.ok(!inside || Math.hypot(dx, dy) >= r, `badge ${a.text} in G${a.cell + 1} clear of [${x0}, ${y0}, ${x1}, ${y1}]`);
    }
    for (const b of t.badges) {
      if (a !== b && a.cell === b.cell) assert.ok(Math.hypot(a.x - b.x, a.y - b.y) >= 2 * r, `badges ${a.text} and ${b.text} apart`);
    }
  }
  // Three places fit under the value of a 75 px cell: G1's fourth visit folds into the third.
  assert.equal(slotsOf(size, r, g.keepOut(0)).length, 3);
  assert.deepEqual(t.badges.filter((b) => b.cell === 0).map((b) => b.text), ['1', '3', '+2']);
});

test('one arrow per move between two cells, ending at its badge; a repeat bends further out', () => {
  const g = grid(3, 3, 90);
  const t = tourLayout({ ...g, sequence: [0, 1, 0, 1, 1, 4], start: null });
  // Moves 2, 3, 4 and 6 change cell; 1 (the first) and 5 (G2 again) do not.
  assert.deepEqual(t.arrows.map((a) => a.step), [2, 3, 4, 6]);
  const r = badgeRadius(90);
  for (const a of t.arrows) {
    const badge = t.steps[a.step - 1];
    const end = a.points[a.points.length - 1];
    assert.ok(Math.hypot(end.x - badge.x, end.y - badge.y) < r + 4, `arrow ${a.step} ends at its badge`);
    assert.ok(a.points.length >= 2);
  }
  // G1 → G2 twice (moves 2 and 4): the second bends further from the straight line.
  const off = (a) => Math.max(...a.points.map((p) => Math.abs(p.y - (40 + 45))));
  assert.ok(off(t.arrows[2]) > off(t.arrows[0]), 'the repeated arrow is not drawn over the first');
});

test('a crowded cell folds its last numbers into "+n", every step still placed', () => {
  const size = 41; // a 6×6 table on a phone: two badges fit below the value
  const g = grid(6, 6, size);
  const slots = slotsOf(size, badgeRadius(size), g.keepOut(0)).length;
  const sequence = [7, 7, 7, 7, 7, 7, 8];
  const t = tourLayout({ ...g, sequence, start: null });
  const mine = t.badges.filter((b) => b.cell === 7);
  assert.equal(mine.length, slots, 'as many badges as places');
  assert.equal(mine[mine.length - 1].text, `+${6 - (slots - 1)}`);
  assert.deepEqual(mine.flatMap((b) => b.steps), [1, 2, 3, 4, 5, 6]);
  assert.equal(t.steps.length, 7);
});

test('the start cell gets badge 0 and the first move an arrow; objects are marked', () => {
  const g = grid(3, 3, 90, { objects: [4] });
  const t = tourLayout({ ...g, sequence: [4, 0], start: 8 });
  assert.deepEqual(t.badges.map((b) => [b.text, b.cell, b.start, b.object]), [['0', 8, true, false], ['1', 4, false, true], ['2', 0, false, false]]);
  assert.deepEqual(t.arrows.map((a) => [a.from, a.to]), [[8, 4], [4, 0]]);
  assert.equal(t.steps.length, 2, 'the start is not a step');
});

test('the picker flips one clean bit and leaves objects alone', () => {
  assert.equal(flipClean('0000-0000', 0), '1000-0000');
  assert.equal(flipClean('1000-0000', 0), '0000-0000');
  assert.equal(flipClean('0000-0000', 4), '0000-0000');
  assert.equal(flipClean('0000-0001', 8), '0000-0000');
});

test('the tour in words: cells in order, length, ties and object steps as ranges', () => {
  const tour = { sequence: [2, 6, 4, 4, 4, 1], ties: [1, 3, 9, 9, 9, 1], distance: 7.256, steps: 6, terminated: false };
  assert.equal(tourText(tour, { whose: 'run 1 as trained so far (12 moves)', start: null, objects: new Set([4]) }),
    'Greedy tour of run 1 as trained so far (12 moves): G3 → G7 → G5 → G5 → G5 → G2; 6 moves, distance 7.26; it does not clean the table before the step limit.'
    + ' Tied highest values at steps 2–5 were broken at random (another draw could give another tour).'
    + ' Steps 3–5 choose an object cell (red badge): refused, reward −1.');
  const clean = { sequence: [0, 1], ties: [1, 1], distance: 1, steps: 2, terminated: true };
  assert.equal(tourText(clean, { whose: 'the loaded table q.json', start: 3, objects: new Set() }),
    'Greedy tour of the loaded table q.json from the arm\'s start over G4 (badge 0): G1 → G2; 2 moves, distance 1.00; it cleans the table.');
  assert.equal(listed([1, 2, 3, 6, 8, 9]), '1–3, 6, 8 and 9');
});
