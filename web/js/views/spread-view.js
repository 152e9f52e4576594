// Learning spreads, drawn: the core's `learning_spread` answer (crate/src/inspect/spread.rs)
// as a grid of Q(start state, ·) with the greedy tour's step numbers, and a heat map of how
// often each state was visited, the states in columns by how many cells are clean. Pure view:
// it draws what it is given and keeps nothing.

import { divergingRgb, greedyCells, scaleOf } from './q-values.js';
import { COLORS, fitCanvas, font } from './canvas-util.js';
import { cellName, q3 } from './update-text.js';

/** The heat map's colour for `v` visits of at most `max` (log scale; white: never). */
export function visitRgb(v, max) {
  if (v === 0) return [255, 255, 255];
  const t = 0.25 + (0.75 * Math.log1p(v)) / Math.log1p(Math.max(1, max));
  // From a pale teal to a dark one (#c7eae4 → #01665e).
  return [[199, 1], [234, 102], [228, 94]].map(([a, b]) => Math.round(a + (b - a) * t));
}

const css = ([r, g, b]) => `rgb(${r}, ${g}, ${b})`;

/**
 * Fill `body` (a <tbody>) with Q(start state, ·): one table cell per grid cell, its value,
 * ★ on the highest (several: a tie) and the greedy tour's step number there.
 * @param {HTMLElement} body
 * @param {{ row: number[], greedy: {sequence: number[]}, start: string }} spread
 * @param {number} cols the grid's columns
 */
export function fillStartRow(body, spread, cols) {
  const { row, start } = spread;
  const best = new Set(greedyCells(row));
  const max = scaleOf(row);
  const steps = new Map();
  spread.greedy.sequence.forEach((g, i) => steps.set(g, [...(steps.get(g) ?? []), i + 1]));
  const trs = [];
  for (let r = 0; r * cols < row.length; r++) {
    const tr = document.createElement('tr');
    for (let c = 0; c < cols; c++) {
      const g = r * cols + c;
      const td = document.createElement('td');
      if (start[g] === '-') {
        td.className = 'object';
        td.textContent = `${cellName(g)}: object`;
      } else {
        // Pale tints only, so the ink stays readable on every value.
        const [cr, cg, cb] = divergingRgb(row[g], max);
        td.style.background = css([cr, cg, cb].map((x) => Math.round(255 - (255 - x) * 0.6)));
        const mark = best.has(g) ? ' ★' : '';
        const at = steps.get(g);
        td.textContent = `${cellName(g)}: ${q3(row[g])}${mark}`;
        if (at) {
          const badge = document.createElement('span');
          badge.className = 'spread-step';
          badge.textContent = `tour step ${at.join(', ')}`;
          td.append(document.createElement('br'), badge);
        }
      }
      tr.append(td);
    }
    trs.push(tr);
  }
  body.replaceChildren(...trs);
}

/**
 * A column's "seen/states" above it: on one line where it fits, else on two ("129" over
 * "/924") in type small enough for the column, so neighbours never overlap.
 */
function label(ctx, level, cx, top, room) {
  const one = `${level.seen}/${level.states}`;
  ctx.font = font(11);
  if (ctx.measureText(one).width <= room - 3) return ctx.fillText(one, cx, top - 8);
  const lines = [String(level.seen), `/${level.states}`];
  let px = 11;
  ctx.font = font(px);
  while (px > 7 && Math.max(...lines.map((t) => ctx.measureText(t).width)) > room - 2) {
    px -= 0.5;
    ctx.font = font(px);
  }
  ctx.fillText(lines[0], cx, top - 6 - px * 1.15);
  ctx.fillText(lines[1], cx, top - 6);
}

/**
 * Paint the visits: one column per number of clean cells (0 to free), each column all the
 * states with that many clean cells as equal stripes, the most visited at the top, coloured
 * by visits (white: never visited). Above each column: how many of its states were seen.
 * @param {HTMLCanvasElement} canvas
 * @param {{clean: number, states: number, seen: number, visits: number[]}[]} levels
 */
export function paintVisits(canvas, levels) {
  const { ctx, width, height } = fitCanvas(canvas, 0.42);
  ctx.clearRect(0, 0, width, height);
  const top = 36;
  const bottom = 34;
  const left = 8;
  const n = levels.length;
  const gap = Math.min(6, width / n / 6);
  const colWidth = (width - left * 2 - gap * (n - 1)) / n;
  const h = height - top - bottom;
  const max = Math.max(1, ...levels.flatMap((l) => l.visits.slice(0, 1)));
  ctx.textAlign = 'center';
  ctx.textBaseline = 'alphabetic';
  levels.forEach((level, i) => {
    const x = left + i * (colWidth + gap);
    const stripe = h / level.states;
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(x, top, colWidth, h);
    level.visits.forEach((v, j) => {
      if (v === 0) return;
      ctx.fillStyle = css(visitRgb(v, max));
      // At least a pixel, so a single visited state among 924 still shows.
      ctx.fillRect(x, top + j * stripe, colWidth, Math.max(1, stripe));
    });
    ctx.strokeStyle = COLORS.axis;
    ctx.lineWidth = 1;
    ctx.strokeRect(x + 0.5, top + 0.5, colWidth - 1, h - 1);
    ctx.fillStyle = COLORS.ink;
    label(ctx, level, x + colWidth / 2, top, colWidth + gap);
    ctx.font = font(12, 'bold');
    ctx.fillText(String(level.clean), x + colWidth / 2, top + h + 15);
  });
  ctx.font = font(11);
  ctx.fillStyle = COLORS.muted;
  ctx.fillText('clean cells in the state (seen/states above each column)', width / 2, height - 4);
}
