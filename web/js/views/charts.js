// The three learning-curve charts (the paper's Fig. 5–7): average reward,
// success rate and average distance per episode, drawn live while training,
// with kept curves from earlier runs drawn underneath for comparison.

import { COLORS, TEXT, fitCanvas, seriesColor } from './canvas-util.js';
import { CanvasPainter, drawChartFrame, drawChartLines, layoutChart, placeLabels } from './plot.js';

/** The distance chart's two views: per step (the paper's Fig. 7) or per episode. */
const DISTANCE_VIEWS = {
  step: { curve: 'mean_step_distance', yLabel: 'Distance / step', yShort: 'Dist.', exportLabel: 'Average distance per step', title: 'Average distance per step', reference: 'perStep' },
  episode: { curve: 'mean_episode_distance', yLabel: 'Distance / episode', yShort: 'Dist.', exportLabel: 'Average distance per episode', title: 'Average distance per episode', reference: 'perEpisode' },
};

/** The charts: which curve each shows and how. */
export const CHARTS = [
  { id: 'reward', curve: 'mean_reward', yLabel: 'Reward', exportLabel: 'Average reward', title: 'Average reward per episode' },
  { id: 'success', curve: 'success_rate', yLabel: 'Success (%)', yShort: '%', exportLabel: 'Success rate (%)', title: 'Success rate per episode', yScale: 100, yRange: [0, 100] },
  { id: 'distance', ...DISTANCE_VIEWS.step },
];

const ASPECT = 0.72;
const REFERENCE_COLOR = '#7b5ea7';
/**
 * The 95% bands of a run's curves: each curve ± 1.96 standard errors over runs (the core's
 * `curves_stderr`; NaN, or null in JSON, where fewer than two runs reached an episode).
 * Computed once per set of curves, so a frame only draws them.
 * @param {Record<string, ArrayLike<number>>} curves
 * @param {Record<string, ArrayLike<number|null>>|null|undefined} stderr
 */
export function bandsOf(curves, stderr) {
  if (!stderr) return null;
  const out = {};
  for (const [key, values] of Object.entries(curves)) {
    const se = stderr[key];
    if (!se) continue;
    const upper = new Float64Array(values.length);
    const lower = new Float64Array(values.length);
    const clip = key.endsWith('success_rate') ? (v) => Math.min(1, Math.max(0, v)) : (v) => v;
    for (let i = 0; i < values.length; i++) {
      const e = se[i] === null || se[i] === undefined ? NaN : 1.96 * se[i];
      upper[i] = clip(values[i] + e);
      lower[i] = clip(values[i] - e);
    }
    out[key] = { upper, lower };
  }
  return out;
}

/** The run before the current one: faint, dotted, behind everything. */
const GHOST_COLOR = '#a3adb8';

/**
 * @typedef {object} CurveSet
 * @property {string} label
 * @property {string} color
 * @property {Record<string, Float64Array|number[]>} curves
 */

export class ChartPanel {
  /**
   * @param {Record<string, HTMLCanvasElement>} canvases chart id → canvas
   * @param {HTMLElement} legend element that lists the curves
   * @param {(index: number) => void} onRemove called when a kept curve's Remove button is pressed
   */
  constructor(canvases, legend, onRemove) {
    this.canvases = canvases;
    this.legend = legend;
    this.onRemove = onRemove;
    /** @type {CurveSet|null} */
    this.current = null;
    /** @type {CurveSet[]} */
    this.kept = [];
    /** @type {CurveSet|null} the run before the current one (setGhost) */
    this.ghost = null;
    /** Legend labels in plain words (setPlainLabels). */
    this.plain = false;
    /** Draw the 95% bands (setBands). */
    this.showBands = true;
    /** Per chart: the last drawn layout (the readout maps the pointer through it). */
    this.layouts = {};
    /** Per chart: the episode the readout points at (a dashed guide is drawn there). */
    this.cursor = {};
    this.frame = 0;
    /** Redraws done so far (the tests check that progress bursts coalesce into one per frame). */
    this.draws = 0;
    /** Per chart: its frame and kept curves as a bitmap, and what they were drawn for. */
    this.layers = {};
    /** Bumped whenever the kept curves change (part of a layer's key). */
    this.keptVersion = 0;
    /** Layers drawn so far (the tests check a growing current curve leaves them alone). */
    this.layerDraws = 0;
    /** @type {{ perStep: number, label: string }|null} the optimum, drawn as a dashed line */
    this.reference = null;
    new ResizeObserver(() => this.redraw()).observe(Object.values(canvases)[0].parentElement);
  }

  /**
   * Show (or clear, with null) the run before the current one as a faint ghost,
   * so a change of settings reads as before / after.
   */
  setGhost(curves, label, plain = label, stderr = null, key = '') {
    this.ghost = curves ? { label: `before: ${label}`, plain: `before: ${plain}`, color: GHOST_COLOR, curves, ghost: true, key, bands: bandsOf(curves, stderr) } : null;
    this.keptVersion += 1;
    this.renderLegend();
    this.redraw();
  }

  /** The curves that never change while the current one grows: the ghost, then the kept ones. */
  frozen() {
    return this.ghost ? [this.ghost, ...this.kept] : this.kept;
  }

  /** Show the current run's curves (label e.g. "s = 0.10 (training)"). */
  setCurrent(curves, label, plain = label, stderr = null) {
    this.current = curves ? { label, plain, color: COLORS.current, curves, bands: bandsOf(curves, stderr) } : null;
    this.redraw();
  }

  /**
   * The episodes of the run being trained: the x axis spans them from the start, so it
   * stays still (and the cached layer with it) while the curve grows.
   */
  setEpisodes(n) {
    this.episodes = n;
    this.redraw();
  }

  /** Draw (or hide) every curve's 95% band. */
  setBands(on) {
    if (this.showBands === on) return;
    this.showBands = on;
    this.keptVersion += 1;
    this.redraw();
  }

  /** Name the curves in the legend in plain words (classroom mode), the full label on hover. */
  setPlainLabels(plain) {
    if (this.plain === plain) return;
    this.plain = plain;
    this.renderLegend();
  }

  /**
   * Set (or clear, with null) the shortest tour's distance per step, drawn as a
   * dashed line on the distance chart. The value is also put on the canvas as
   * `data-reference` so tests (and curious readers) can check what is drawn.
   * @param {number|null} perStep optimal_tour_length / optimal_steps
   * @param {number|null} [perEpisode] optimal_tour_length (the episode view's line)
   */
  setReference(perStep, perEpisode = null) {
    this.reference = Number.isFinite(perStep) ? { perStep, perEpisode, label: 'shortest tour' } : null;
    this.markReference();
    this.redraw();
  }

  /**
   * Show the distance chart per step (Fig. 7) or per episode, its axis in `unit` (e.g. cells).
   * @param {'step'|'episode'} view
   * @param {string} [unit]
   */
  setDistanceView(view, unit) {
    const chart = CHARTS.find((c) => c.id === 'distance');
    const shown = DISTANCE_VIEWS[view] ?? DISTANCE_VIEWS.step;
    // The axis names its unit ("Distance / step (cells)"), as the exported figure's does.
    Object.assign(chart, shown, unit ? { yLabel: `${shown.yLabel} (${unit})`, yShort: `${shown.yShort} (${unit})` } : {});
    this.markReference();
    this.redraw();
  }

  /**
   * Draw the success chart from the curve of a success definition (`success_rate`, or
   * `clean_success_rate` when an episode that touched an object does not count).
   * @param {string} curve
   */
  setSuccessCurve(curve) {
    const chart = CHARTS.find((c) => c.id === 'success');
    if (chart.curve === curve) return;
    chart.curve = curve;
    this.redraw();
  }

  /** Put the drawn reference value on its canvas (data-reference; '' for none). */
  markReference() {
    for (const chart of CHARTS) {
      if (!chart.reference) continue;
      const value = this.reference?.[chart.reference];
      this.canvases[chart.id].dataset.reference = Number.isFinite(value) ? String(value) : '';
    }
  }

  /** Replace the kept curves (the page owns the list; this only draws it). */
  setKept(kept) {
    this.kept = kept;
    for (const set of kept) set.bands ??= bandsOf(set.curves, set.stderr);
    this.keptVersion += 1;
    this.renderLegend();
    this.redraw();
  }

  /** All series of one chart: the ghost and kept ones first so the current line is on top. */
  series(chart) {
    const sets = [...this.frozen(), ...(this.current ? [this.current] : [])];
    const keptIndex = (set) => this.kept.indexOf(set);
    return sets.map((set) => ({
      label: set.label,
      plain: set.plain,
      color: set.color,
      data: set.curves[chart.curve] ?? [],
      width: set === this.current ? 2.2 : set.ghost ? 2 : 1.6,
      dash: set.ghost ? [2, 3] : set === this.current || keptIndex(set) % 2 === 0 ? [] : [6, 3],
      // Kept curves are copies that never change: their decimation is cached.
      frozen: set !== this.current,
      band: this.showBands ? set.bands?.[chart.curve] : undefined,
    }));
  }

  spec(chart, width, height, forExport = false, pixelRatio = 1) {
    return {
      // The three charts share their x axis: on the page only the last one names it.
      width, height, pixelRatio, snapY: true, xLabel: forExport || chart === CHARTS[CHARTS.length - 1] ? 'Episode' : '', episodes: this.episodes, yLabel: forExport ? chart.exportLabel : chart.yLabel, yShort: chart.yShort, series: this.series(chart),
      yScale: chart.yScale, yRange: chart.yRange, empty: 'Press Train to draw the learning curve',
      title: forExport ? chart.title : undefined,
      font: forExport ? 1 : TEXT.scale,
      reference: chart.reference && Number.isFinite(this.reference?.[chart.reference])
        ? { y: this.reference[chart.reference], label: this.reference.label, color: REFERENCE_COLOR }
        : undefined,
    };
  }

  /** Redraw on the next animation frame (progress can arrive faster than frames). */
  redraw() {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.draw();
    });
  }

  /**
   * Draw the charts now. Each is its cached layer (frame and kept curves),
   * then the current curve on top: a frame costs one decimated line per chart
   * however many curves are kept and however long they are.
   */
  draw() {
    this.draws += 1;
    const dpr = window.devicePixelRatio || 1;
    for (const chart of CHARTS) {
      const canvas = this.canvases[chart.id];
      const { ctx, width, height } = fitCanvas(canvas, ASPECT);
      const layout = layoutChart(this.spec(chart, width, height, false, dpr));
      ctx.save();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(this.keptLayer(chart, layout, canvas, dpr), 0, 0);
      ctx.restore();
      const p = new CanvasPainter(ctx);
      drawChartLines(p, layout, this.frozen().length);
      // The current line is named only beside others (alone, the legend names it): its label
      // moves every frame, and text is the dearest thing a frame draws.
      if (this.frozen().length) this.endLabels(p, layout, this.frozen().length, layout.lines.length);
      this.layouts[chart.id] = layout;
      const at = this.cursor[chart.id];
      if (Number.isFinite(at) && layout.count) {
        const x = layout.margin.left + ((at - layout.xMin) / (layout.xMax - layout.xMin)) * layout.plotW;
        p.line([[x, layout.margin.top], [x, layout.margin.top + layout.plotH]], { color: COLORS.axis, width: 1, dash: [3, 3] });
      }
      canvas.setAttribute('aria-label', `${chart.title}. ${this.describe(chart)}`);
    }
  }

  /**
   * A chart's frame and kept curves, drawn off screen once and reused while
   * nothing they depend on changes (kept curves never change; the axes move
   * only when the current curve leaves their snapped range).
   */
  keptLayer(chart, layout, canvas, dpr) {
    const { spec } = layout;
    const key = [canvas.width, canvas.height, dpr, layout.xMin, layout.xMax, layout.yMin, layout.yMax,
      layout.count > 0, this.keptVersion, chart.curve, spec.yLabel, layout.ref?.y, layout.ref?.label, spec.font].join(' ');
    if (!this.layers[chart.id]) {
      const off = document.createElement('canvas');
      off.dataset.layer = chart.id; // never in the page; named for the tests that count what is drawn
      this.layers[chart.id] = { canvas: off, key: null };
    }
    const layer = this.layers[chart.id];
    if (layer.key === key) {
      layout.labels = [...layer.labels];
      return layer.canvas;
    }
    layer.key = key;
    this.layerDraws += 1;
    layer.canvas.width = canvas.width;
    layer.canvas.height = canvas.height;
    const ctx = layer.canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const p = new CanvasPainter(ctx);
    drawChartFrame(p, layout);
    drawChartLines(p, layout, 0, this.frozen().length);
    this.endLabels(p, layout, 0, this.frozen().length);
    layer.labels = [...layout.labels];
    return layer.canvas;
  }

  /**
   * Name lines `from`..`to` at their right ends, in plain words ("s = 0.20"), just above
   * their last point, placed so that no label overlaps another (plot.js placeLabels): the
   * shortest tour's label first, then these. A label that cannot fit is left out (the legend
   * and the readout name every line). The boxes are kept in `layout.labels` for the tests.
   */
  endLabels(p, layout, from, to) {
    const { margin, plotW, plotH, xMin, xMax, yMin, yMax, spec } = layout;
    const yScale = spec.yScale ?? 1;
    const size = 11 * (spec.font ?? 1);
    const wanted = [];
    for (let i = from; i < to; i++) {
      const line = layout.lines[i];
      const s = spec.series[i];
      let k = line.length - 1;
      while (k >= 0 && (Number.isNaN(line.xy[2 * k]) || !Number.isFinite(line.xy[2 * k + 1]))) k -= 1;
      if (k < 0) continue;
      const x = margin.left + ((line.xy[2 * k] - xMin) / (xMax - xMin)) * plotW;
      const v = Math.min(yMax, Math.max(yMin, line.xy[2 * k + 1] * yScale));
      const y = margin.top + (1 - (v - yMin) / (yMax - yMin)) * plotH;
      const text = (s.plain ?? s.label).replace(/ \((current|partial)\)/g, '');
      wanted.push({ text, x: x - 2, want: y - 4 - Math.ceil(size * 1.25), size, color: s.color });
    }
    const fixed = layout.labels ?? [];
    const placed = placeLabels(wanted, margin.top, margin.top + plotH, fixed);
    layout.labels = [...fixed, ...placed];
    for (const b of placed) p.text(b.text, b.x, b.top + b.h, { align: 'right', baseline: 'bottom', size, color: b.color, weight: 'bold' });
  }

  /** A sentence for screen readers: the last value of each line. */
  describe(chart) {
    const parts = this.series(chart).map((s) => {
      let last = NaN;
      for (let i = s.data.length - 1; i >= 0 && !Number.isFinite(last); i--) last = s.data[i];
      const shown = Number.isFinite(last) ? (chart.yScale ? `${(last * chart.yScale).toFixed(1)}%` : last.toFixed(3)) : 'no data yet';
      return `${s.label}: ${shown} at the last episode`;
    });
    if (chart.reference && Number.isFinite(this.reference?.[chart.reference])) {
      parts.push(`shortest tour: ${this.reference[chart.reference].toFixed(3)} per ${chart.reference === 'perStep' ? 'step' : 'episode'}`);
    }
    return parts.length ? parts.join('; ') : 'No data yet.';
  }

  renderLegend() {
    const items = [];
    this.kept.forEach((set, i) => items.push({ set, index: i }));
    const ghost = this.ghost ? [this.legendItem(this.ghost, 'ghost')] : [];
    this.legend.replaceChildren(
      ...ghost,
      ...items.map(({ set, index }) => {
        const li = this.legendItem(set, index % 2 === 1 ? 'dashed' : '');
        const remove = document.createElement('button');
        remove.type = 'button';
        remove.className = 'link-button';
        remove.textContent = 'Remove';
        remove.setAttribute('aria-label', `Remove ${set.label}`);
        remove.addEventListener('click', () => this.onRemove(index));
        li.append(remove);
        return li;
      }),
    );
  }

  /** A legend line: a swatch (`style`: '', 'dashed' or 'ghost') and the curve's label. */
  legendItem(set, style) {
    const li = document.createElement('li');
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = set.color;
    if (style) swatch.classList.add(style);
    const label = document.createElement('span');
    label.textContent = this.plain && set.plain ? set.plain : set.label;
    label.title = set.label;
    li.append(swatch, label);
    return li;
  }

  /** `true` when some curve has a point to draw (an export of empty charts is refused). */
  hasData() {
    const sets = [...this.frozen(), ...(this.current ? [this.current] : [])];
    return sets.some((set) => Object.values(set.curves ?? {}).some((v) => v.length > 0));
  }

  /**
   * The charts as exported figures (figure.js), under the core's words for the run shown
   * (`words`: the binding `figure_words`, what `qsd figures` prints), or [] with no curve.
   * The legend names every curve in plain words. The distance chart seen per episode keeps
   * the core's title with "per episode" for "per step".
   * @param {{ lines: string[], band_note: string, figures: { title: string, x_label: string, y_label: string }[] }} words
   * @returns {{ name: string, figure: import('./figure.js').FigureSpec }[]}
   */
  figureSpecs(words) {
    if (!this.hasData()) return [];
    const lines = [words.lines[0], `${words.lines[1]}${this.showBands ? words.band_note : ''}`];
    return CHARTS.map((chart, i) => {
      const w = words.figures[i];
      const perEpisode = chart.curve === 'mean_episode_distance';
      const swap = (t) => (perEpisode ? t.replace('per step', 'per episode') : t);
      const series = this.series(chart).map((s) => ({ ...s, label: s.label.replace(/ \(current\)$/, '') }));
      return {
        name: `qsd-${chart.id}`,
        figure: {
          title: swap(w.title), lines,
          chart: { ...this.spec(chart, 0, 0, true, 2), title: undefined, xLabel: w.x_label, yLabel: swap(w.y_label), yShort: undefined, series },
        },
      };
    });
  }
}

/** Colour for the n-th kept curve. */
export function keptColor(n) {
  return seriesColor(n);
}
