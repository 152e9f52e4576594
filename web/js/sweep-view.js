// The sweep's results: the paper's tables (success; distance) as HTML
// tables, and the normalised metrics over s with the chosen optimum marked.

import { SERIES_COLORS, fitCanvas } from './canvas-util.js';
import { CanvasPainter, SvgPainter, drawLineChart } from './plot.js';

const NORMALISED = [
  { key: 'total_distance', label: 'Total distance (normalised)', color: SERIES_COLORS[0] },
  { key: 'min_distance', label: 'Minimum distance (normalised)', color: SERIES_COLORS[1] },
  { key: 'episode_count', label: 'Episode count (normalised)', color: SERIES_COLORS[2] },
];

const fmt = (v, digits = 2) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : v.toFixed(digits));
const fmtCount = (v) => (v === null || v === undefined || !Number.isFinite(v) ? '—' : String(Math.round(v)));
// The core may report the success rate as a fraction (0..1) or in percent.
const percent = (v) => (Number.isFinite(v) ? (v <= 1 ? v * 100 : v) : NaN);

export class SweepView {
  /**
   * @param {{ successBody: HTMLElement, distanceBody: HTMLElement, canvas: HTMLCanvasElement, legend: HTMLElement, summary: HTMLElement }} els
   */
  constructor(els) {
    this.els = els;
    this.result = null;
    new ResizeObserver(() => this.drawChart()).observe(els.canvas.parentElement);
  }

  /** @param {object|null} result parsed sweep result_json */
  show(result) {
    this.result = result;
    const { successBody, distanceBody, legend, summary } = this.els;
    if (!result) {
      successBody.replaceChildren();
      distanceBody.replaceChildren();
      summary.textContent = '';
      this.drawChart();
      return;
    }
    const optimum = result.optimum_scale;
    const row = (cells, isOptimum) => {
      const tr = document.createElement('tr');
      if (isOptimum) tr.className = 'optimum';
      cells.forEach((text, i) => {
        const td = document.createElement(i === 0 ? 'th' : 'td');
        if (i === 0) td.scope = 'row';
        td.textContent = text;
        tr.append(td);
      });
      return tr;
    };
    successBody.replaceChildren(...result.results.map((r) => row([
      `${fmt(r.scale)}${r.scale === optimum ? ' (optimum)' : ''}`,
      fmt(percent(r.table.max_success_rate), 1),
      fmtCount(r.table.success_episode_count),
    ], r.scale === optimum)));
    distanceBody.replaceChildren(...result.results.map((r) => row([
      `${fmt(r.scale)}${r.scale === optimum ? ' (optimum)' : ''}`,
      fmt(r.table.total_distance, 2),
      fmt(r.table.min_distance, 2),
      fmtCount(r.table.distance_episode_count),
    ], r.scale === optimum)));
    legend.replaceChildren(...NORMALISED.map((m) => {
      const li = document.createElement('li');
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = m.color;
      li.append(swatch, document.createTextNode(m.label));
      return li;
    }));
    summary.textContent = Number.isFinite(optimum) ? `Chosen optimum: s = ${fmt(optimum)}` : 'No optimum could be chosen.';
    this.drawChart();
  }

  spec(width, height) {
    const results = this.result?.results ?? [];
    return {
      width, height, xLabel: 'Scale factor s', yLabel: 'Normalised value',
      series: NORMALISED.map((m) => ({ label: m.label, color: m.color, dots: true, data: results.map((r) => [r.scale, r.normalised[m.key]]) })),
      marker: Number.isFinite(this.result?.optimum_scale) ? { x: this.result.optimum_scale, label: `optimum s = ${fmt(this.result.optimum_scale)}` } : undefined,
      empty: 'Run a sweep to compare scale factors',
      xRange: [0, 0.3],
    };
  }

  drawChart() {
    const { canvas } = this.els;
    const { ctx, width, height } = fitCanvas(canvas, 0.42);
    drawLineChart(new CanvasPainter(ctx), this.spec(width, height));
  }

  /** The normalised chart as a figure file, or null before a sweep. */
  async figure(format) {
    if (!this.result) return null;
    if (format === 'svg') {
      const p = new SvgPainter(720, 320);
      drawLineChart(p, this.spec(720, 320));
      return { name: 'qsd-normalised.svg', blob: new Blob([p.toString()], { type: 'image/svg+xml' }) };
    }
    const canvas = document.createElement('canvas');
    canvas.width = 1440;
    canvas.height = 640;
    const ctx = canvas.getContext('2d');
    ctx.scale(2, 2);
    drawLineChart(new CanvasPainter(ctx), this.spec(720, 320));
    const blob = await new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
    return { name: 'qsd-normalised.png', blob };
  }
}

