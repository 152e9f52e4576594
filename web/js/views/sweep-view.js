// The sweep's results: the paper's tables (success; distance) with the
// published values beside ours for the paper presets, the two picks of s
// said honestly (the paper's Fig. 8 rule, which ignores success, and the
// balanced rule), the normalised metrics of Fig. 8 and a success-against-
// distance scatter with the Pareto front.

import { COLORS, fitCanvas, paletteColor, seriesColor } from './canvas-util.js';
import { CanvasPainter, drawChartFrame, drawChartLines, drawLineChart, layoutChart, placePointLabels, scales } from './plot.js';
import { DISTANCE_MODELS, SUCCESS_DEFINITIONS } from '../app/state.js';

/** Fig. 8's three curves, in the colours the CLI's Fig. 8 gives them (the paper's black, blue and red). */
const NORMALISED = [
  { key: 'total_distance', label: 'Total distance (normalised)', colour: 'black' },
  { key: 'min_distance', label: 'Minimum distance (normalised)', colour: 'blue' },
  { key: 'episode_count', label: 'Distance low from (normalised)', colour: 'vermillion' },
];

const fmt = (v, digits = 2) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(digits));
const fmtCount = (v) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : String(Math.round(v)));
const signed = (v, digits) => (Number.isFinite(v) ? `${v >= 0 ? '+' : '−'}${Math.abs(v).toFixed(digits)}` : '—');

/**
 * A table column: its header, how to read a row's value (ours or the paper's) and its digits.
 * @typedef {{ head: string, title: string, value: (table: object) => number, digits: number }} Column
 */

/** @param {string} unit the distance model's unit */
function columns(unit) {
  return {
    success: [
      { head: 'Max success (%)', title: 'The highest success rate over the episodes (Tables III/IV)', value: (t) => t.max_success_rate * 100, digits: 1 },
      { head: 'Success reached (episode)', title: 'First episode from which success stays within its band of the maximum', value: (t) => t.success_episode_count, digits: 0 },
    ],
    distance: [
      { head: `Total distance (${unit})`, title: 'Mean over the episodes of the mean episode distance (Tables V/VI)', value: (t) => t.total_distance, digits: 2 },
      { head: `Min distance (${unit})`, title: 'Smallest mean episode distance over the episodes', value: (t) => t.min_distance, digits: 2 },
      { head: 'Distance low from (episode)', title: 'First episode from which the mean episode distance stays below the total distance', value: (t) => t.distance_episode_count, digits: 0 },
    ],
  };
}

/** One table's head: s, then each column (with paper and diff beside it when the paper has values). */
function head(cols, withPaper) {
  const tr = document.createElement('tr');
  const th = (text, title) => {
    const cell = document.createElement('th');
    cell.scope = 'col';
    cell.textContent = text;
    if (title) cell.title = title;
    return cell;
  };
  tr.append(th('s', 'The scale factor of the distance penalty (Eq. 3)'));
  for (const c of cols) {
    tr.append(th(withPaper ? `${c.head}, ours` : c.head, c.title));
    if (withPaper) tr.append(th('paper', `${c.head} as the paper published it`), th('diff', 'ours − paper'));
  }
  return tr;
}

/** Which picks an s is, as a short note for its row. */
function picks(result, s) {
  const notes = [];
  if (s === result.optimum_scale) notes.push('Fig. 8 pick');
  if (s === result.balanced_scale) notes.push('balanced pick');
  return notes.length ? ` (${notes.join(', ')})` : '';
}

export class SweepView {
  /**
   * @param {{ successBody: HTMLElement, distanceBody: HTMLElement, successHead: HTMLElement, distanceHead: HTMLElement, canvas: HTMLCanvasElement, tradeoff: HTMLCanvasElement, legend: HTMLElement, summary: HTMLElement }} els
   */
  constructor(els) {
    this.els = els;
    this.result = null;
    new ResizeObserver(() => this.drawCharts()).observe(els.canvas.parentElement);
  }

  /** @param {object|null} result parsed sweep result_json */
  show(result) {
    this.result = result;
    this.showPick(null);
    const { successBody, distanceBody, successHead, distanceHead, legend, summary } = this.els;
    if (!result) {
      for (const el of [successBody, distanceBody, successHead, distanceHead]) el.replaceChildren();
      summary.textContent = '';
      this.drawCharts();
      return;
    }
    const unit = DISTANCE_MODELS[result.config.distance]?.unit ?? 'units';
    // What this sweep counted as a success (its own config, not today's setting).
    const success = SUCCESS_DEFINITIONS[result.config.success ?? 'terminated'];
    const successWhat = document.getElementById('sweep-success-what');
    if (success && successWhat) successWhat.textContent = success.words;
    const cols = columns(unit);
    const withPaper = result.results.some((r) => r.paper);
    const rows = (list) => result.results.map((r) => {
      const tr = document.createElement('tr');
      if (r.scale === result.optimum_scale || r.scale === result.balanced_scale) tr.className = 'optimum';
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = `${fmt(r.scale)}${picks(result, r.scale)}`;
      tr.append(th);
      for (const c of list) {
        const ours = c.value(r.table);
        const cells = [c.digits ? fmt(ours, c.digits) : fmtCount(ours)];
        if (withPaper) {
          const theirs = r.paper ? c.value(r.paper) : NaN;
          cells.push(c.digits ? fmt(theirs, c.digits) : fmtCount(theirs), signed(ours - theirs, c.digits));
        }
        for (const text of cells) {
          const td = document.createElement('td');
          td.textContent = text;
          tr.append(td);
        }
      }
      return tr;
    });
    successHead.replaceChildren(head(cols.success, withPaper));
    distanceHead.replaceChildren(head(cols.distance, withPaper));
    successBody.replaceChildren(...rows(cols.success));
    distanceBody.replaceChildren(...rows(cols.distance));
    legend.replaceChildren(...NORMALISED.map((m) => {
      const li = document.createElement('li');
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = paletteColor(m.colour);
      li.append(swatch, document.createTextNode(m.label));
      return li;
    }));
    summary.replaceChildren(...this.sentences(result));
    this.drawCharts();
  }

  /**
   * The Fig. 8 pick in context (or nothing, with null): what it saves against the smallest s,
   * with its 95% interval, the paper's own picks, and why a teaching preset's "paper" columns
   * differ. `pick` is the core's (the binding `sweep_pick`: crate/src/study/pick.rs); nothing is
   * computed here.
   */
  showPick(pick) {
    const el = this.els.pick;
    if (!el) return;
    const c = pick?.context;
    el.hidden = !c || !this.result;
    if (el.hidden) return el.replaceChildren();
    const unit = DISTANCE_MODELS[this.result.config.distance]?.unit ?? 'units';
    const p = (text) => {
      const line = document.createElement('p');
      line.textContent = text;
      return line;
    };
    const lines = [];
    const base = c.baseline === 0 ? 's = 0 (plain Q-learning)' : `s = ${fmt(c.baseline)}, the smallest s swept`;
    const d = c.saving;
    if (d && Number.isFinite(d.relative_percent)) {
      const pct = -d.relative_percent;
      const less = (v) => `${Math.abs(v).toFixed(1)}% ${v >= 0 ? 'less' : 'more'}`;
      const saying = `The Fig. 8 pick, s = ${fmt(c.pick)}, moves ${less(pct)} per step than ${base}: ${fmt(d.b, 3)} against ${fmt(d.a, 3)} ${unit} per step, averaged over episodes ${c.window.first}–${c.window.last}.`;
      const ci = d.relative_ci95;
      if (!ci) lines.push(p(`${saying} (One run per s: no interval.)`));
      else {
        const [lo, hi] = [-ci[1], -ci[0]];
        const range = lo > 0 ? `${lo.toFixed(1)}% to ${hi.toFixed(1)}% less.`
          : hi < 0 ? `${(-hi).toFixed(1)}% to ${(-lo).toFixed(1)}% more.`
            : `${less(lo)} to ${less(hi)}: it includes no change, so this sweep cannot tell the saving from noise.`;
        lines.push(p(`${saying} 95% interval: ${range}`));
      }
    } else if (Number.isFinite(c.pick)) {
      lines.push(p(`The Fig. 8 pick is ${base} itself: nothing to save against.`));
    }
    const picks = c.paper_picks.map((q) => `s = ${fmt(q.scale)} on its ${q.grid.replace('x', '×')} table (reporting ${(q.reduction * 100).toFixed(q.reduction * 1000 % 1 ? 2 : 1)}% less distance)`);
    const here = Number.isFinite(c.paper_pick_here) ? ` For this table the paper's pick is s = ${fmt(c.paper_pick_here)}.` : '';
    lines.push(p(`The paper picked ${picks.join(' and ')}.${here}`));
    if (c.teaching) {
      lines.push(p('These settings are a teaching reading of the paper, calibrated to its success rates only: its distances come out lower than Tables V/VI by design, so the “paper” columns are not meant to match (the Replica presets reproduce them).'));
    }
    el.replaceChildren(...lines);
  }

  /** What the two rules pick, and when a pick sits at the edge of the swept list. */
  sentences(result) {
    const at = (s) => result.results.find((r) => r.scale === s);
    const success = (s) => fmt((at(s)?.table.max_success_rate ?? NaN) * 100, 1);
    const edge = (flag, s) => {
      if (!flag) return '';
      const largest = s === Math.max(...result.results.map((r) => r.scale));
      return ` It is the ${largest ? 'largest' : 'smallest'} s tried, so the best s may lie ${largest ? 'beyond' : 'below'} the list.`;
    };
    const line = (text, warn) => {
      const p = document.createElement('p');
      p.textContent = text;
      if (warn) p.className = 'warning-text';
      return p;
    };
    const out = [];
    if (Number.isFinite(result.optimum_scale)) {
      const s = result.optimum_scale;
      out.push(line(`Fig. 8 rule (the paper’s; distances only): s = ${fmt(s)}, max success ${success(s)}%.${edge(result.optimum_at_edge, s)}`, result.optimum_at_edge));
    }
    if (Number.isFinite(result.balanced_scale)) {
      const s = result.balanced_scale;
      out.push(line(`Balanced rule (keeps success within 2 points, or the noise, of the smallest s; then Fig. 8): s = ${fmt(s)}, max success ${success(s)}%.${edge(result.balanced_at_edge, s)}`, result.balanced_at_edge));
    }
    if (Array.isArray(result.pareto_front) && result.pareto_front.length) {
      out.push(line(`Pareto front (no other s has both more success and less distance): s = ${result.pareto_front.map((s) => fmt(s)).join(', ')}.`));
    }
    return out.length ? out : [line('No s could be picked.')];
  }

  spec(width, height) {
    const results = this.result?.results ?? [];
    const r = this.result;
    return {
      width, height, xLabel: 'Scale factor s', yLabel: 'Normalised value',
      series: NORMALISED.map((m) => ({ label: m.label, color: paletteColor(m.colour), dots: true, data: results.map((x) => [x.scale, x.normalised[m.key]]) })),
      marker: Number.isFinite(r?.optimum_scale) ? { x: r.optimum_scale, label: `Fig. 8 pick s = ${fmt(r.optimum_scale)}` } : undefined,
      empty: 'Run a sweep to compare scale factors',
      xRange: [0, 0.3],
    };
  }

  /** The trade-off's chart: success against total distance, one dot per s. */
  tradeoffSpec(width, height) {
    const results = this.result?.results ?? [];
    const unit = DISTANCE_MODELS[this.result?.config.distance]?.unit ?? 'units';
    // Dots only (width 0): the points are in the order of s, not a path along the x axis.
    return {
      width, height, xLabel: `Total distance (${unit})`, yLabel: 'Max success (%)', yScale: 100,
      series: [{ label: 'one point per s', color: seriesColor(3), dots: true, width: 0, data: results.map((r) => [r.table.total_distance, r.table.max_success_rate]) }],
      empty: 'Run a sweep to see the trade-off', xRange: [0, 1], xPad: 0.08,
    };
  }

  /** Success against total distance, one dot per s (labelled), the Pareto front ringed. */
  drawTradeoff(p, width, height) {
    const layout = layoutChart(this.tradeoffSpec(width, height));
    drawChartFrame(p, layout);
    drawChartLines(p, layout);
    this.labelTradeoff(p, layout);
  }

  /** The trade-off's dots named by their s, the Pareto front ringed. */
  labelTradeoff(p, layout) {
    const results = this.result?.results ?? [];
    const fs = layout.spec.font ?? 1;
    const { xs, ys } = scales(layout);
    const front = new Set(this.result?.pareto_front ?? []);
    // Points closer than a label's height share one label ("s = 0.00, 0.04").
    const groups = [];
    for (const r of results) {
      const x = xs(r.table.total_distance);
      const y = ys(r.table.max_success_rate * 100);
      if (front.has(r.scale)) p.circle(x, y, 6 * fs, { stroke: COLORS.current });
      const near = groups.find((g) => Math.abs(g.x - x) < 40 * fs && Math.abs(g.y - y) < 12 * fs);
      if (near) near.scales.push(r.scale);
      else groups.push({ x, y, scales: [r.scale] });
    }
    // Each label takes a free corner of its point inside the plot; none overlaps another.
    const { margin, plotW, plotH } = layout;
    const bounds = { left: margin.left + 2, top: margin.top, right: margin.left + plotW - 2, bottom: margin.top + plotH };
    const labels = placePointLabels(groups.map((g) => ({ text: `s = ${g.scales.map((s) => fmt(s)).join(', ')}`, x: g.x, y: g.y })), bounds, 11 * fs);
    for (const b of labels) p.text(b.text, b.x, b.top + b.h, { size: 11 * fs, color: COLORS.muted, align: 'right', baseline: 'bottom' });
    this.tradeoffLabels = labels;
  }

  drawCharts() {
    const { canvas, tradeoff } = this.els;
    const a = fitCanvas(canvas, 0.55);
    drawLineChart(new CanvasPainter(a.ctx), this.spec(a.width, a.height));
    const b = fitCanvas(tradeoff, 0.55);
    this.drawTradeoff(new CanvasPainter(b.ctx), b.width, b.height);
  }

  /**
   * The sweep's exported figures (figure.js), or [] before a sweep: Fig. 8 with the core's
   * words, curves and marked picks (`words`: the binding `figure_words`; `pick`: `sweep_pick`,
   * what `qsd figures` draws), a marker at every swept s; and the trade-off.
   * @returns {{ name: string, figure: import('./figure.js').FigureSpec }[]}
   */
  figureSpecs(words, pick) {
    const r = this.result;
    if (!r) return [];
    const w = words.figures[3];
    const scalesSwept = r.results.map((x) => x.scale);
    const fig8 = {
      title: w.title, lines: words.lines,
      chart: {
        xLabel: w.x_label, yLabel: w.y_label, yRange: [-0.05, 1.05], xTicksAt: scalesSwept, xPad: 0.04,
        series: pick.metrics.map((m) => ({ label: m.label, color: m.colour, dots: true, width: 2, data: r.results.map((x) => [x.scale, x.normalised[m.key]]) })),
      },
      picks: pick.marks.map((m) => ({ x: m.x, label: m.label, color: m.colour, dashed: m.dashed })),
    };
    const grid = w.title.slice(w.title.lastIndexOf(', ') + 2);
    const tradeoff = {
      title: `Success against distance, one point per s (ringed: the Pareto front), ${grid}`, lines: words.lines,
      chart: { ...this.tradeoffSpec(0, 0), width: undefined, height: undefined, empty: undefined },
      decorate: (p, layout) => this.labelTradeoff(p, layout),
    };
    return [{ name: 'qsd-normalised', figure: fig8 }, { name: 'qsd-tradeoff', figure: tradeoff }];
  }
}
