// The greedy policies of all runs of the last finished result (the core's
// `greedy.tours`): how many clean the table, their mean tour, the inspected
// run's own tour, and a histogram of the tours' gaps to the shortest tour.

import { COLORS, fitCanvas, font } from '../views/canvas-util.js';

const $ = (id) => document.getElementById(id);

/**
 * The summary sentence.
 * @param {object} greedy the result's `greedy` (with `tours`)
 * @param {number} runs the result's runs
 * @param {{run: number, tour: object}|null} mine the inspected run's greedy tour, once trained
 */
export function summaryText(greedy, runs, mine) {
  const t = greedy.tours;
  const share = (100 * t.runs) / runs;
  const mean = t.mean_length === null || t.mean_length === undefined ? '' : `, mean tour ${t.mean_length.toFixed(2)}`;
  let own = '; train the inspected run to its end (Finish this run) to compare it';
  if (mine) {
    own = mine.tour.terminated
      ? `; run ${mine.run + 1}: ${mine.tour.distance.toFixed(2)}`
      : `; run ${mine.run + 1} does not clean the table greedily`;
  }
  return `Greedy: ${share.toFixed(1)}% of ${runs} runs clean the table${mean} (shortest tour ${greedy.optimal_tour_length.toFixed(2)})${own}.`;
}

/** The histogram's bin of a tour of length `d` (as the core's gap_bin). */
function binOf(d, optimal, width, bins) {
  if (!(optimal > 0)) return d > 0 ? bins - 1 : 0;
  return Math.min(bins - 1, Math.max(0, Math.floor((d / optimal - 1) / width)));
}

/** Draw `greedy.tours.gap_histogram`, the inspected run's bin in blue. */
function drawHistogram(canvas, greedy, mine) {
  const { ctx, width, height } = fitCanvas(canvas, 0.38);
  ctx.clearRect(0, 0, width, height);
  const t = greedy.tours;
  const counts = t.gap_histogram;
  // Up to the last non-empty bin (at least 5), so a tight spread is not a thin sliver.
  const last = Math.max(4, counts.reduce((m, c, i) => (c > 0 ? i : m), 0));
  const shown = counts.slice(0, last + 1);
  const max = Math.max(1, ...shown);
  const m = { l: 34, r: 8, t: 8, b: 28 };
  const w = (width - m.l - m.r) / shown.length;
  const h = height - m.t - m.b;
  const own = mine?.tour.terminated ? binOf(mine.tour.distance, greedy.optimal_tour_length, t.gap_bin_width, counts.length) : -1;
  shown.forEach((c, i) => {
    const bh = (c / max) * h;
    ctx.fillStyle = i === own ? '#0072b2' : '#e69f00';
    ctx.fillRect(m.l + i * w + 1, m.t + h - bh, Math.max(1, w - 2), bh);
  });
  ctx.strokeStyle = COLORS.axis;
  ctx.beginPath();
  ctx.moveTo(m.l, m.t + h);
  ctx.lineTo(width - m.r, m.t + h);
  ctx.stroke();
  // The shortest tour: gap 0, the left edge of the first bin.
  ctx.strokeStyle = '#7b5ea7';
  ctx.setLineDash([4, 3]);
  ctx.beginPath();
  ctx.moveTo(m.l, m.t);
  ctx.lineTo(m.l, m.t + h);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = COLORS.muted;
  ctx.font = font(11);
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  ctx.fillText(String(max), m.l - 4, m.t + 4);
  ctx.fillText('0', m.l - 4, m.t + h);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  const step = Math.ceil(shown.length / 6);
  for (let i = 0; i <= shown.length; i += step) {
    const label = i === counts.length - 1 ? `≥${Math.round(i * t.gap_bin_width * 100)}%` : `+${Math.round(i * t.gap_bin_width * 100)}%`;
    const text = i === 0 ? '0%' : label;
    // A label that would run off the right edge is left out.
    if (m.l + i * w + ctx.measureText(text).width / 2 <= width) ctx.fillText(text, m.l + i * w, m.t + h + 4);
  }
  ctx.fillText('runs by greedy tour length over the shortest', m.l + (width - m.l - m.r) / 2, m.t + h + 15);
  const words = shown.map((c, i) => `${c} from +${Math.round(i * t.gap_bin_width * 100)}%`).join(', ');
  canvas.setAttribute('aria-label', `Greedy tours that clean the table, by gap to the shortest tour in bins of 10%: ${words}.`);
}

/** @param {object} app the page (main.js) */
export function createGreedySummary(app) {
  const { session } = app;

  /** The inspected run's greedy tour, when it is trained to the end under the result's config. */
  function mine() {
    const { inspect: ins, result } = session;
    const a = ins.answer;
    if (!a || !result || !a.position.finished || JSON.stringify(ins.config) !== JSON.stringify(result.config)) return null;
    return { run: ins.run, tour: a.greedy };
  }

  /** What the summary was last drawn from: it is drawn again only when one of them changed. */
  let drawn = [];

  /** A view of the store (derived-views.js): the summary of the last result and the inspected run. */
  function update() {
    const { result, inspect: ins } = session;
    const from = [result, ins.answer, ins.config, ins.run];
    if (from.every((v, i) => v === drawn[i])) return;
    drawn = from;
    const g = result?.parsed.greedy;
    const has = Boolean(g?.tours);
    $('greedy-summary').hidden = !has;
    $('gap-figure').hidden = !has || g.tours.runs === 0;
    if (!has) return;
    const own = mine();
    $('greedy-summary').textContent = summaryText(g, result.config.runs, own);
    if (g.tours.runs > 0) drawHistogram($('gap-histogram'), g, own);
  }

  return { update };
}
