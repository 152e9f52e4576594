// A hand-drawn line chart that paints through a tiny "painter" interface, so
// the same code draws on a canvas (the page, PNG export) and writes SVG (a
// vector figure for a report or paper).

import { COLORS } from './canvas-util.js';
import { Decimated, decimate } from './decimate.js';

/**
 * @typedef {object} Series
 * @property {string} label
 * @property {string} color
 * @property {number[][] | ArrayLike<number>} data  [x, y] pairs, or y values at x = 1, 2, …
 * @property {number[]} [dash]
 * @property {number} [width]
 * @property {boolean} [dots]  mark each point
 * @property {boolean} [frozen] the data never changes, so its decimation is cached
 */

/**
 * @typedef {object} ChartSpec
 * @property {number} width
 * @property {number} height
 * @property {string} xLabel
 * @property {string} yLabel
 * @property {Series[]} series
 * @property {[number, number]} [yRange]  fixed y range; otherwise fitted to the data
 * @property {number} [yScale]            multiply y values for display (e.g. 100 for %)
 * @property {{ x: number, label: string }} [marker]  a highlighted vertical line
 * @property {string} [empty]             text shown when there is no data
 * @property {string} [title]             drawn above the plot (exported figures)
 * @property {[number, number]} [xRange]  x range used while there is no data
 * @property {number} [pixelRatio]        device pixels per unit: lines keep ≤ 4 points per device pixel column
 * @property {string} [yShort]           the y label where the plot is too low for `yLabel`
 * @property {number} [font]             text scale (1: the page's own sizes; presenter mode more)
 * @property {boolean} [snapY]            round a fitted y range out a little, so a curve that moves a
 *                                        little leaves the axes (and what is cached under them) alone
 */

export { CanvasPainter, SvgPainter } from './painters.js';

/** About `count` round tick values covering [min, max]. */
export function niceTicks(min, max, count = 5, whole = false) {
  if (!(max > min)) return [min];
  const raw = (max - min) / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  // Whole steps only on an axis of episodes: 1, 2, 5, 10, 20, 50…, never 2.5 or 0.5.
  const steps = [1, 2, 2.5, 5, 10].map((m) => m * mag).filter((s) => !whole || (s >= 1 && Number.isInteger(s)));
  const step = steps.find((s) => s >= raw) ?? (whole ? Math.max(1, 10 * mag) : 10 * mag);
  const ticks = [];
  for (let v = Math.ceil(min / step - 1e-9) * step; v <= max + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return ticks;
}

function formatTick(v) {
  const a = Math.abs(v);
  if (a === 0) return '0';
  if (a >= 1000) return v.toFixed(0);
  if (a >= 10) return String(Math.round(v * 10) / 10);
  return String(Math.round(v * 1000) / 1000);
}

// Buffers reused from frame to frame (drawing is synchronous, one chart at a time).
const scratch = [];
const bandScratch = [];
let screen = new Float64Array(2 * 4096);
let screenLow = new Float64Array(2 * 4096);
/** Decimations of frozen series: data array → { xMin, xMax, columns, line }. */
const frozenCache = new WeakMap();

/**
 * A series' points as a Decimated line in data units (y not yet scaled).
 * y-value series are decimated to ≤ 4 points per pixel column; [x, y] pairs
 * (a few sweep points) are kept as they are.
 */
function seriesLine(series, index, xMin, xMax, columns, pool = scratch, slot = index) {
  const { data } = series;
  const out = (pool[slot] ??= new Decimated());
  if (data.length && Array.isArray(data[0])) {
    out.clear();
    for (const [x, y] of data) {
      if (!Number.isFinite(x) || !Number.isFinite(y)) { out.break(); continue; }
      out.finite += 1;
      out.lo = Math.min(out.lo, y);
      out.hi = Math.max(out.hi, y);
      out.push(x, y);
    }
    return out;
  }
  if (!series.frozen) return decimate(data, xMin, xMax, columns, out);
  const hit = frozenCache.get(data);
  if (hit && hit.xMin === xMin && hit.xMax === xMax && hit.columns === columns) return hit.line;
  const line = decimate(data, xMin, xMax, columns, out).copy();
  frozenCache.set(data, { xMin, xMax, columns, line });
  return line;
}

/** x extent of the finite points of [x, y] pair series ([Infinity, -Infinity] if none). */
function pairExtent(seriesList) {
  let [lo, hi] = [Infinity, -Infinity];
  for (const { data } of seriesList) {
    if (!data.length || !Array.isArray(data[0])) continue;
    for (const [x, y] of data) {
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      lo = Math.min(lo, x);
      hi = Math.max(hi, x);
    }
  }
  return [lo, hi];
}

/**
 * @typedef {object} ChartLayout  where everything goes, worked out once per drawing
 * @property {ChartSpec} spec
 * @property {{ left: number, right: number, top: number, bottom: number }} margin
 * @property {number} plotW
 * @property {number} plotH
 * @property {number} xMin
 * @property {number} xMax
 * @property {number} yMin
 * @property {number} yMax
 * @property {number} count  finite points over all series
 * @property {{ y: number, label: string, color?: string }|null} ref
 * @property {import('./decimate.js').Decimated[]} lines  each series' points in data units
 *   (reused buffers: valid until the next layout)
 */

/**
 * Fit the axes to the data and decimate every series to the pixel columns.
 * @param {ChartSpec} spec
 * @returns {ChartLayout}
 */
export function layoutChart(spec) {
  const { width, height, yScale = 1 } = spec;
  // Margins grow with the text (presenter mode draws every label larger).
  const fs = spec.font ?? 1;
  // `inset` keeps room above the plot (an exported figure's title) and to its right (its legend).
  const inset = spec.inset ?? { top: 0, right: 0 };
  const margin = { left: Math.round(52 * fs), right: Math.round(16 * fs) + inset.right, top: Math.round((spec.title ? 30 : 12) * fs) + inset.top, bottom: Math.round((spec.xLabel ? 38 : 24) * fs) };
  const plotW = width - margin.left - margin.right;
  const plotH = height - margin.top - margin.bottom;

  // The x axis comes first: the decimation bins samples into its pixel columns.
  const episodes = spec.series.length > 0 && !Array.isArray(spec.series[0].data[0]);
  let [xMin, xMax] = [1, 2];
  if (episodes) {
    // Episode axes start at 1 and run to the longest series, even before data arrives.
    // A known length (the run's episodes) fixes the axis while the curve grows along it.
    xMax = Math.max(xMax, spec.episodes ?? 0);
    for (const s of spec.series) xMax = Math.max(xMax, s.data.length);
  } else {
    [xMin, xMax] = pairExtent(spec.series);
    if (!(xMax >= xMin)) [xMin, xMax] = spec.xRange ?? [1, 10];
    else if (spec.xPad) {
      // Room around the outermost points (a scatter's dots and labels).
      const pad = (xMax - xMin) * spec.xPad || Math.abs(xMax) * spec.xPad || 1;
      xMin -= pad;
      xMax += pad;
    }
  }
  if (xMax === xMin) xMax = xMin + 1;
  const columns = Math.max(1, Math.ceil(plotW * (spec.pixelRatio ?? 1)));
  const lines = spec.series.map((s, i) => seriesLine(s, i, xMin, xMax, columns));
  // A band (e.g. ±1.96 standard errors) is its upper and lower curve, each decimated in the
  // same columns. The axes fit the lines, not the bands (clipped to the plot), so a band that
  // narrows as runs finish never moves them.
  const bands = spec.series.map((s, i) => {
    if (!s.band) return null;
    const slot = (bandScratch[i] ??= [null, null]);
    const side = (data, k) => seriesLine({ data, frozen: s.frozen }, `band${k}`, xMin, xMax, columns, slot, k);
    return [side(s.band.upper, 0), side(s.band.lower, 1)];
  });

  // y bounds from each line's extremes (cached for frozen series): no pass over every sample.
  let [yLo, yHi, count] = [Infinity, -Infinity, 0];
  for (const line of lines) {
    if (!line.finite) continue;
    count += line.finite;
    yLo = Math.min(yLo, line.lo * yScale, line.hi * yScale);
    yHi = Math.max(yHi, line.lo * yScale, line.hi * yScale);
  }
  // A reference line (e.g. the shortest tour) is always in view.
  const ref = spec.reference && Number.isFinite(spec.reference.y) ? spec.reference : null;
  if (ref && count) {
    yLo = Math.min(yLo, ref.y * yScale);
    yHi = Math.max(yHi, ref.y * yScale);
  }
  let [yMin, yMax] = spec.yRange ?? (count ? [yLo, yHi] : [0, 1]);
  if (!spec.yRange) {
    const pad = (yMax - yMin) * 0.08 || Math.abs(yMax) * 0.1 || 1;
    yMin -= pad;
    yMax += pad;
    if (spec.snapY && count) [yMin, yMax] = snapOut(yMin, yMax);
  }
  return { spec, margin, plotW, plotH, xMin, xMax, yMin, yMax, count, ref, lines, bands, episodes };
}

/** Round [lo, hi] out to multiples of a fifth of its tick step (2–4 % of the span). */
function snapOut(lo, hi) {
  const ticks = niceTicks(lo, hi, 5);
  const grain = ticks.length > 1 ? (ticks[1] - ticks[0]) / 5 : 0;
  if (!(grain > 0)) return [lo, hi];
  return [Math.floor(lo / grain + 1e-9) * grain, Math.ceil(hi / grain - 1e-9) * grain];
}

/** Data → drawing coordinates of a layout. */
export function scales({ margin, plotW, plotH, xMin, xMax, yMin, yMax }) {
  return {
    xs: (x) => margin.left + ((x - xMin) / (xMax - xMin)) * plotW,
    ys: (y) => margin.top + (1 - (y - yMin) / (yMax - yMin)) * plotH,
  };
}

/**
 * Draw everything but the lines: paper, title, grid, axes, marker, reference line, empty text.
 * @param {CanvasPainter|SvgPainter} p
 * @param {ChartLayout} layout
 */
export function drawChartFrame(p, layout) {
  const { spec, margin, plotW, plotH, xMin, xMax, yMin, yMax, count, ref } = layout;
  const { width, height, yScale = 1 } = spec;
  const fs = spec.font ?? 1;
  const { xs, ys } = scales(layout);
  layout.labels = [];
  p.rect(0, 0, width, height, { fill: COLORS.paper });
  if (spec.title) p.text(spec.title, margin.left, 18, { size: 14 * fs, weight: 'bold' });

  // Grid and axes; an empty chart shows no ticks, so it claims no range it has not seen.
  // As many ticks as fit: a tick label every ~2.2 line heights up the axis, ~70 px along it.
  const yTicks = Math.max(2, Math.min(5, Math.floor(plotH / (26 * fs))));
  const xTicks = Math.max(2, Math.min(6, Math.floor(plotW / (70 * fs))));
  for (const t of count ? niceTicks(yMin, yMax, yTicks) : []) {
    if (t < yMin || t > yMax) continue;
    p.line([[margin.left, ys(t)], [margin.left + plotW, ys(t)]], { color: COLORS.grid });
    p.text(formatTick(t), margin.left - 6, ys(t), { align: 'right', baseline: 'middle', size: 11 * fs, color: COLORS.muted });
  }
  // Episodes are whole numbers; an axis of swept s may be ticked at every s (`xTicksAt`).
  const xAt = spec.xTicksAt?.length ? spec.xTicksAt : niceTicks(xMin, xMax, xTicks, layout.episodes);
  const xText = spec.xTicksAt?.length ? (t) => t.toFixed(2) : formatTick;
  let lastRight = -Infinity;
  for (const t of count ? xAt : []) {
    if (t < xMin || t > xMax) continue;
    if (spec.xGrid) p.line([[xs(t), margin.top], [xs(t), margin.top + plotH]], { color: COLORS.grid });
    p.line([[xs(t), margin.top + plotH], [xs(t), margin.top + plotH + 4]], { color: COLORS.axis });
    // A label too close to the last one is left out (the tick stays).
    const w = labelWidth(xText(t), 11 * fs);
    if (xs(t) - w / 2 < lastRight + 4) continue;
    lastRight = xs(t) + w / 2;
    p.text(xText(t), xs(t), margin.top + plotH + 7, { align: 'center', baseline: 'top', size: 11 * fs, color: COLORS.muted });
  }
  p.line([[margin.left, margin.top], [margin.left, margin.top + plotH], [margin.left + plotW, margin.top + plotH]], { color: COLORS.axis });
  if (spec.xLabel) p.text(spec.xLabel, margin.left + plotW / 2, height - 6, { align: 'center', size: 12 * fs, color: COLORS.muted });
  // The y label runs along the axis: a short form where the plot is too low for the long one.
  const yLabel = labelWidth(spec.yLabel, 12 * fs) <= plotH || !spec.yShort ? spec.yLabel : spec.yShort;
  p.text(yLabel, 13 * fs, margin.top + plotH / 2, { align: 'center', baseline: 'middle', size: 12 * fs, color: COLORS.muted, rotate: -Math.PI / 2 });

  if (spec.marker && Number.isFinite(spec.marker.x)) {
    const x = xs(spec.marker.x);
    p.line([[x, margin.top], [x, margin.top + plotH]], { color: COLORS.warn, width: 1.5, dash: [4, 3] });
    p.text(spec.marker.label, Math.min(x + 4, margin.left + plotW - 4), margin.top + 4, { align: x + 4 > margin.left + plotW - 90 ? 'right' : 'left', baseline: 'top', size: 11 * fs, color: COLORS.warn, weight: 'bold' });
  }

  if (ref && count) {
    const y = ys(ref.y * yScale);
    p.line([[margin.left, y], [margin.left + plotW, y]], { color: ref.color ?? COLORS.warn, width: 1.5, dash: [6, 4] });
    // The reference's label is the first box every other label must avoid.
    const size = 11 * fs;
    const h = Math.ceil(size * 1.25);
    const top = y - 3 - h < margin.top ? y + 3 : y - 3 - h;
    const box = { text: ref.label, x: margin.left + plotW - 4, top, w: labelWidth(ref.label, size), h, size };
    layout.labels = [box];
    p.text(ref.label, box.x, box.top + box.h, { align: 'right', baseline: 'bottom', size, color: ref.color ?? COLORS.warn, weight: 'bold' });
  }

  if (!count && spec.empty) {
    p.text(spec.empty, margin.left + plotW / 2, margin.top + plotH / 2, { align: 'center', baseline: 'middle', size: 12 * fs, color: COLORS.muted });
  }
}

/**
 * Draw series `from` to `to` (exclusive) of a layout, in order, so later ones lie on top.
 * Lines break wherever a value is NaN (no run has reached that episode yet).
 * @param {CanvasPainter|SvgPainter} p
 * @param {ChartLayout} layout
 * @param {number} [from]
 * @param {number} [to]
 */
export function drawChartLines(p, layout, from = 0, to = layout.lines.length) {
  const { spec, lines, yMin, yMax } = layout;
  const { yScale = 1 } = spec;
  const { xs, ys } = scales(layout);
  for (let i = from; i < to; i++) {
    const s = spec.series[i];
    const line = lines[i];
    if (layout.bands?.[i]) drawBand(p, layout, layout.bands[i], s.color);
    if (screen.length < 2 * line.length) screen = new Float64Array(2 * line.length);
    const { xy } = line;
    for (let k = 0; k < line.length; k++) {
      const x = xy[2 * k];
      screen[2 * k] = Number.isNaN(x) ? NaN : xs(x);
      screen[2 * k + 1] = ys(Math.min(yMax, Math.max(yMin, xy[2 * k + 1] * yScale)));
    }
    const style = { color: s.color, width: s.width ?? 1.8, dash: s.dash ?? [] };
    let start = 0;
    for (let k = 0; k <= line.length; k++) {
      if (k < line.length && !Number.isNaN(screen[2 * k])) continue;
      if (k - start > 1 && style.width > 0) p.polyline(screen, start, k, style); // width 0: dots only
      else if (k - start === 1) p.circle(screen[2 * start], screen[2 * start + 1], 1.5, { fill: s.color });
      start = k + 1;
    }
    if (s.dots) {
      for (let k = 0; k < line.length; k++) {
        if (!Number.isNaN(screen[2 * k])) p.circle(screen[2 * k], screen[2 * k + 1], 3, { fill: s.color, stroke: COLORS.paper });
      }
    }
  }
}

/**
 * Fill a series' band: its decimated upper curve forwards, then its lower curve backwards
 * (each keeps its own points; non-finite ones, episodes no run has reached, are skipped).
 */
function drawBand(p, layout, [upper, lower], color) {
  const { yMin, yMax, spec } = layout;
  const { yScale = 1 } = spec;
  const { xs, ys } = scales(layout);
  const project = (line, out) => {
    let n = 0;
    for (let k = 0; k < line.length; k++) {
      const x = line.xy[2 * k];
      const y = line.xy[2 * k + 1];
      if (Number.isNaN(x) || !Number.isFinite(y)) continue;
      out[2 * n] = xs(x);
      out[2 * n + 1] = ys(Math.min(yMax, Math.max(yMin, y * yScale)));
      n += 1;
    }
    return n;
  };
  if (screen.length < 2 * upper.length) screen = new Float64Array(2 * upper.length);
  if (screenLow.length < 2 * lower.length) screenLow = new Float64Array(2 * lower.length);
  const nu = project(upper, screen);
  const nl = project(lower, screenLow);
  if (nu > 1 && nl > 1) p.band(screen, nu, screenLow, nl, { fill: color, opacity: 0.16 });
}

/**
 * Draw a line chart.
 * @param {CanvasPainter|SvgPainter} p
 * @param {ChartSpec} spec
 */
export function drawLineChart(p, spec) {
  const layout = layoutChart(spec);
  drawChartFrame(p, layout);
  drawChartLines(p, layout);
}

/**
 * @typedef {object} LabelBox  a label's text and where it is drawn (right-aligned at `x`, its
 *   box `left`..`x` × `top`..`top + h`), in drawing units
 * @property {string} text
 * @property {number} x
 * @property {number} top
 * @property {number} w
 * @property {number} h
 * @property {string} [color]
 */

/** A label's width as the layout reckons it (system-ui averages about 0.58 em a character). */
export function labelWidth(text, size) {
  return Math.ceil(text.length * size * 0.58) + 2;
}

/** Whether two label boxes overlap. */
export function labelsOverlap(a, b) {
  return a.x - a.w < b.x && b.x - b.w < a.x && a.top < b.top + b.h && b.top < a.top + a.h;
}

/**
 * Place labels that want to sit at `want` (their box's top), right-aligned at `x`, inside
 * [minTop, maxBottom]: place each, then push apart (downwards in order of `want`, then back up
 * from the bottom), so no two overlap. A label that cannot fit is left out (the legend and the
 * readout name every line). Pure: the returned boxes are what is drawn and what tests check.
 * @param {{ text: string, x: number, want: number, size: number, color?: string }[]} wanted
 * @param {number} minTop
 * @param {number} maxBottom
 * @param {LabelBox[]} [fixed] boxes already drawn, which the new ones must avoid
 * @returns {LabelBox[]}
 */
export function placeLabels(wanted, minTop, maxBottom, fixed = []) {
  const boxes = wanted
    .map((l) => ({ text: l.text, x: l.x, top: l.want, w: labelWidth(l.text, l.size), h: Math.ceil(l.size * 1.25), size: l.size, color: l.color }))
    .sort((a, b) => a.top - b.top);
  const gap = 1;
  for (let i = 0; i < boxes.length; i++) {
    const b = boxes[i];
    b.top = Math.max(minTop, b.top);
    for (let moved = true, n = 0; moved && n < 50; n++) {
      moved = false;
      for (const o of [...fixed, ...boxes.slice(0, i)]) {
        if (labelsOverlap(b, o)) {
          b.top = o.top + o.h + gap;
          moved = true;
        }
      }
    }
  }
  for (let i = boxes.length - 1; i >= 0; i--) {
    const b = boxes[i];
    const below = boxes.slice(i + 1).filter((o) => o.x - o.w < b.x && b.x - b.w < o.x);
    const limit = Math.min(maxBottom, ...below.map((o) => o.top - gap));
    if (b.top + b.h > limit) b.top = limit - b.h;
  }
  const kept = [];
  for (const b of boxes) {
    if (b.top < minTop || b.top + b.h > maxBottom) continue;
    if ([...fixed, ...kept].some((o) => labelsOverlap(b, o))) continue;
    kept.push(b);
  }
  return kept;
}

/**
 * Label points (a scatter's dots): each label tries the four corners around its point (right
 * above, left above, right below, left below) and takes the first inside `bounds` that overlaps
 * no label placed before it and no other point; a label with no free corner is left out.
 * Boxes are returned as LabelBox (right edge `x`), what is drawn and what tests check.
 * @param {{ text: string, x: number, y: number }[]} points
 * @param {{ left: number, top: number, right: number, bottom: number }} bounds
 * @param {number} size font size
 * @returns {LabelBox[]}
 */
export function placePointLabels(points, bounds, size) {
  const h = Math.ceil(size * 1.25);
  const dot = (pt) => ({ x: pt.x + 4, top: pt.y - 4, w: 8, h: 8 });
  const placed = [];
  for (const pt of points) {
    const w = labelWidth(pt.text, size);
    const corners = [[pt.x + 6 + w, pt.y - 6 - h], [pt.x - 6, pt.y - 6 - h], [pt.x + 6 + w, pt.y + 6], [pt.x - 6, pt.y + 6]];
    for (const [x, top] of corners) {
      const box = { text: pt.text, x, top, w, h, size };
      const inside = x - w >= bounds.left && x <= bounds.right && top >= bounds.top && top + h <= bounds.bottom;
      if (!inside || placed.some((o) => labelsOverlap(box, o)) || points.some((o) => labelsOverlap(box, dot(o)))) continue;
      placed.push(box);
      break;
    }
  }
  return placed;
}
