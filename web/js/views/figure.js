// An exported figure: one chart (plot.js) under the core's words — its title naming the
// configuration and the two lines under it (crate/src/study/captions.rs, the very words `qsd figures`
// prints) — with marked picks of s and a legend in the first corner of the plot that covers no
// data (upper right, upper left, lower right, lower left), else beside the plot, as the CLI's
// crate/src/study/figures/legend.rs places it. Drawn by either painter: the SVG export, and the PNG
// at 2× on a canvas. It knows nothing of the page.

import { COLORS } from './canvas-util.js';
import { drawChartFrame, drawChartLines, labelWidth, layoutChart, scales } from './plot.js';
import { CanvasPainter, SvgPainter } from './painters.js';

/** An exported figure's size in drawing units (a PNG is twice this in pixels: 1920×1200). */
export const FIGURE_SIZE = { width: 960, height: 600 };

/** Text scale of an exported figure. */
const FONT = 1.25;
/** A legend row's height, its swatch's width, the gap between the plot's edge and the legend. */
const ROW = 20;
const SWATCH = 26;
const INSET = 10;

/**
 * @typedef {object} Pick  a vertical line across the plot at `x`, named in the legend
 * @property {number} x
 * @property {string} label
 * @property {string} color
 * @property {boolean} [dashed]
 */

/**
 * @typedef {object} FigureSpec
 * @property {string} title           the core's title (captions.rs)
 * @property {string[]} lines         the lines under it naming the configuration
 * @property {object} chart           a ChartSpec without width, height and title (plot.js)
 * @property {Pick[]} [picks]
 * @property {(p: object, layout: object) => void} [decorate]  drawn over the lines (a scatter's labels)
 * @property {number} [width]
 * @property {number} [height]
 */

/** `true` when the segment a–b meets the box r (Liang–Barsky). */
export function meetsSegment(r, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  let [t0, t1] = [0, 1];
  for (const [p, q] of [[-dx, a[0] - r.x0], [dx, r.x1 - a[0]], [-dy, a[1] - r.y0], [dy, r.y1 - a[1]]]) {
    if (p === 0) {
      if (q < 0) return false;
      continue;
    }
    const t = q / p;
    if (p < 0) t0 = Math.max(t0, t);
    else t1 = Math.min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

/** Everything drawn in the plot, in drawing units: line pieces and markers' boxes. */
function obstacles(layout, picks) {
  const { spec, lines, bands, yMin, yMax, margin, plotH } = layout;
  const yScale = spec.yScale ?? 1;
  const { xs, ys } = scales(layout);
  const segments = [];
  const boxes = [];
  const polyline = (line, dots) => {
    let prev = null;
    for (let k = 0; k < line.length; k++) {
      const x = line.xy[2 * k];
      const y = line.xy[2 * k + 1];
      if (Number.isNaN(x) || !Number.isFinite(y)) {
        prev = null;
        continue;
      }
      const pt = [xs(x), ys(Math.min(yMax, Math.max(yMin, y * yScale)))];
      segments.push([prev ?? pt, pt]);
      if (dots) boxes.push({ x0: pt[0] - 5, y0: pt[1] - 5, x1: pt[0] + 5, y1: pt[1] + 5 });
      prev = pt;
    }
  };
  lines.forEach((line, i) => {
    polyline(line, spec.series[i].dots);
    for (const side of bands?.[i] ?? []) polyline(side, false);
  });
  for (const pk of picks) segments.push([[xs(pk.x), margin.top], [xs(pk.x), margin.top + plotH]]);
  if (layout.ref) segments.push([[margin.left, ys(layout.ref.y * yScale)], [margin.left + layout.plotW, ys(layout.ref.y * yScale)]]);
  for (const b of layout.labels ?? []) boxes.push({ x0: b.x - b.w, y0: b.top, x1: b.x, y1: b.top + b.h });
  return { segments, boxes };
}

/** `true` when box r touches anything in `o`. */
function hits(r, o) {
  return o.segments.some(([a, b]) => meetsSegment(r, a, b)) || o.boxes.some((b) => r.x0 <= b.x1 && b.x0 <= r.x1 && r.y0 <= b.y1 && b.y0 <= r.y1);
}

/** The legend's rows: each series, then each pick. */
function rows(fig) {
  const series = fig.chart.series.map((s) => ({ label: s.label, color: s.color, dash: s.dash ?? [], dots: s.dots, band: Boolean(s.band) }));
  const picks = (fig.picks ?? []).map((pk) => ({ label: pk.label, color: pk.color, vertical: true, dash: pk.dashed ? [7, 5] : [] }));
  return [...series, ...picks];
}

/** The first free corner of the layout's plot for a legend of `size`, or null. */
function corner(layout, [w, h], o) {
  const { margin, plotW, plotH } = layout;
  const [left, right] = [margin.left + INSET, margin.left + plotW - INSET - w];
  const [top, bottom] = [margin.top + INSET, margin.top + plotH - INSET - h];
  if (right < left || bottom < top) return null;
  return [[right, top], [left, top], [right, bottom], [left, bottom]]
    .map(([x, y]) => ({ x0: x, y0: y, x1: x + w, y1: y + h }))
    .find((r) => !hits(r, o)) ?? null;
}

/** The title and the configuration's lines, centred above the plot. */
function header(p, fig, width) {
  p.text(fig.title, width / 2, 28, { align: 'center', size: 20, weight: 'bold' });
  fig.lines.forEach((line, i) => p.text(line, width / 2, 52 + 19 * i, { align: 'center', size: 13.5, color: COLORS.muted }));
}

/** The room the header takes above the plot. */
const headerHeight = (fig) => 44 + 19 * fig.lines.length;

function drawLegend(p, r, list) {
  p.rect(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, { fill: 'rgba(255,255,255,0.92)', stroke: COLORS.axis });
  list.forEach((row, i) => {
    const cy = r.y0 + 5 + ROW / 2 + i * ROW;
    const [sx0, sx1] = [r.x0 + 8, r.x0 + 8 + SWATCH];
    const mid = (sx0 + sx1) / 2;
    if (row.vertical) {
      p.line([[mid, cy - 8], [mid, cy + 8]], { color: row.color, width: 2, dash: row.dash.length ? [4, 3] : [] });
    } else {
      if (row.band) p.band([sx0, cy - 6, sx1, cy - 6], 2, [sx0, cy + 6, sx1, cy + 6], 2, { fill: row.color, opacity: 0.16 });
      p.line([[sx0, cy], [sx1, cy]], { color: row.color, width: 2.2, dash: row.dash });
      if (row.dots) p.circle(mid, cy, 4, { fill: row.color, stroke: COLORS.paper });
    }
    p.text(row.label, sx1 + 8, cy, { baseline: 'middle', size: 13 });
  });
}

/**
 * Draw an exported figure and say where its plot and legend went (the tests read them).
 * @param {import('./painters.js').CanvasPainter|import('./painters.js').SvgPainter} p
 * @param {FigureSpec} fig
 * @returns {{ plot: object, legend: object, inside: boolean }}
 */
export function drawFigure(p, fig) {
  const { width, height } = { ...FIGURE_SIZE, ...fig };
  const list = rows(fig);
  const size = [SWATCH + 24 + Math.max(0, ...list.map((r) => labelWidth(r.label, 13))), list.length * ROW + 10];
  const base = { ...fig.chart, width, height, font: FONT, xGrid: true };
  const top = headerHeight(fig);
  let layout = layoutChart({ ...base, inset: { top, right: 0 } });
  // Placed before drawing: the frame draws the reference label, an obstacle too.
  drawChartFrame({ line() {}, rect() {}, text() {}, circle() {}, polyline() {}, band() {} }, layout);
  let box = corner(layout, size, obstacles(layout, fig.picks ?? []));
  const inside = Boolean(box);
  if (!box) layout = layoutChart({ ...base, inset: { top, right: size[0] + INSET } });
  drawChartFrame(p, layout);
  header(p, fig, width);
  const { xs } = scales(layout);
  for (const pk of fig.picks ?? []) {
    p.line([[xs(pk.x), layout.margin.top], [xs(pk.x), layout.margin.top + layout.plotH]], { color: pk.color, width: 2, dash: pk.dashed ? [7, 5] : [] });
  }
  drawChartLines(p, layout);
  fig.decorate?.(p, layout);
  const plot = { x0: layout.margin.left, y0: layout.margin.top, x1: layout.margin.left + layout.plotW, y1: layout.margin.top + layout.plotH };
  box ??= { x0: plot.x1 + INSET, y0: plot.y0, x1: plot.x1 + INSET + size[0], y1: plot.y0 + size[1] };
  drawLegend(p, box, list);
  return { plot, legend: box, inside };
}

/**
 * One exported figure as a file: SVG text, or a PNG drawn at 2× (1920×1200 pixels, for
 * slides) on a canvas off screen, so the page is untouched.
 * @param {string} name the file name without its extension
 * @param {FigureSpec} fig
 * @param {'png'|'svg'} format
 * @returns {Promise<{ name: string, blob: Blob }>}
 */
export async function figureFile(name, fig, format) {
  const { width, height } = FIGURE_SIZE;
  if (format === 'svg') {
    const p = new SvgPainter(width, height);
    drawFigure(p, fig);
    return { name: `${name}.svg`, blob: new Blob([p.toString()], { type: 'image/svg+xml' }) };
  }
  const canvas = document.createElement('canvas');
  canvas.width = 2 * width;
  canvas.height = 2 * height;
  const ctx = canvas.getContext('2d');
  ctx.scale(2, 2);
  drawFigure(new CanvasPainter(ctx), fig);
  const blob = await new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
  return { name: `${name}.png`, blob };
}
