// The exported figure (web/js/views/figure.js): the core's title and lines on top, whole
// episode ticks, a tick at every swept s, and a legend box that touches no drawn data.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SvgPainter } from '../../web/js/views/painters.js';
import { FIGURE_SIZE, drawFigure, meetsSegment } from '../../web/js/views/figure.js';

/** The SVG of `fig`, and where drawFigure says it put the plot and the legend. */
function draw(fig) {
  const p = new SvgPainter(FIGURE_SIZE.width, FIGURE_SIZE.height);
  const at = drawFigure(p, fig);
  return { svg: p.toString(), ...at };
}

/** Every data mark before the legend: path vertices (lines, bands, picks) and circles. */
function data(svg) {
  const before = svg.slice(0, svg.indexOf('fill="rgba(255,255,255,0.92)"'));
  const segments = [];
  for (const m of before.matchAll(/<path d="([^"]+)"[^>]*>/g)) {
    const pts = [...m[1].matchAll(/[ML]([\d.-]+) ([\d.-]+)/g)].map((q) => [Number(q[1]), Number(q[2])]);
    // Not the grid (light grey) or the axes and ticks (grey, on the plot's edges or outside).
    if (/stroke="#e4e7eb"|stroke="#9aa5b1"/.test(m[0])) continue;
    for (let i = 1; i < pts.length; i++) segments.push([pts[i - 1], pts[i]]);
  }
  const circles = [...before.matchAll(/<circle cx="([\d.-]+)" cy="([\d.-]+)" r="([\d.]+)"/g)].map((m) => m.slice(1).map(Number));
  return { segments, circles };
}

function assertLegendFree({ svg, legend }) {
  const { segments, circles } = data(svg);
  assert.ok(segments.length > 10, `found ${segments.length} data segments`);
  for (const [a, b] of segments) assert.ok(!meetsSegment(legend, a, b), `the legend ${JSON.stringify(legend)} covers ${a}–${b}`);
  for (const [x, y, r] of circles) {
    const box = { x0: x - r, y0: y - r, x1: x + r, y1: y + r };
    assert.ok(box.x1 < legend.x0 || box.x0 > legend.x1 || box.y1 < legend.y0 || box.y0 > legend.y1, `the legend covers a marker at ${x},${y}`);
  }
}

const rising = (n, f) => Float64Array.from({ length: n }, (_, i) => f(i / (n - 1)));

test('a learning curve figure: the core’s title and lines, whole episode ticks, a legend off the curves', () => {
  // Curves rising to the upper right: the upper left corner is free of them.
  const series = [0, 1, 2].map((k) => ({ label: `Q-SD, s = 0.${k}0`, color: ['#000000', '#e69f00', '#56b4e9'][k], data: rising(37, (t) => 5 + 3 * t ** 0.3 - k * 0.2), band: { upper: rising(37, (t) => 5.3 + 3 * t ** 0.3 - k * 0.2), lower: rising(37, (t) => 4.7 + 3 * t ** 0.3 - k * 0.2) } }));
  const fig = { title: 'Fig. 5 — Average reward per episode, 3×3', lines: ['3×3 (objects G5) · rule qsd', 'α 0.3 · shaded: 95% interval of the mean over runs'], chart: { xLabel: 'episode', yLabel: 'average reward', series } };
  const out = draw(fig);
  assert.match(out.svg, />Fig\. 5 — Average reward per episode, 3×3</);
  assert.match(out.svg, /shaded: 95% interval/);
  const xTicks = [...out.svg.matchAll(/dy="0\.8em"[^>]*text-anchor="middle"[^>]*>([^<]+)</g)].map((m) => m[1]);
  assert.ok(xTicks.length >= 3, `ticks ${xTicks}`);
  assert.ok(xTicks.every((t) => /^\d+$/.test(t)), `whole episode ticks: ${xTicks}`);
  for (const s of series) assert.match(out.svg, new RegExp(`>${s.label}<`));
  assert.equal(out.inside, true);
  assertLegendFree(out);
});

test('Fig. 8: a tick at every swept s, the picks in the legend, which covers no marker or pick', () => {
  const scales = [0, 0.04, 0.08, 0.1, 0.15, 0.2, 0.24];
  const falling = (k) => scales.map((s, i) => [s, Math.max(0, 1 - i / 6 - k * 0.05)]);
  const fig = {
    title: 'Fig. 8 — Normalised distance metrics against s, 3×3', lines: ['a', 'b'],
    chart: { xLabel: 'scale factor s (Eq. 3)', yLabel: 'normalised value', yRange: [-0.05, 1.05], xTicksAt: scales, xPad: 0.04, series: ['total distance', 'minimum distance', 'distance episode count'].map((label, k) => ({ label, color: '#000000', dots: true, width: 2, data: falling(k) })) },
    picks: [{ x: 0.24, label: 'Fig. 8 rule (ours): s = 0.24', color: '#cc79a7' }, { x: 0.1, label: "paper's pick: s = 0.10", color: '#e69f00', dashed: true }],
  };
  const out = draw(fig);
  for (const s of scales) assert.match(out.svg, new RegExp(`>${s.toFixed(2)}</text>`), `a tick at ${s}`);
  assert.match(out.svg, />paper's pick: s = 0\.10</);
  assert.equal((out.svg.match(/<circle /g) ?? []).length, 3 * 7 + 3, 'a marker at every s of each curve, and one per curve in the legend');
  assertLegendFree(out);
});

test('with every corner taken, the legend goes beside the plot', () => {
  // Lines across the whole plot at the top, the middle and the bottom.
  const flat = (y) => ({ label: `y = ${y}`, color: '#000000', data: rising(50, () => y) });
  const out = draw({ title: 't', lines: [], chart: { xLabel: 'episode', yLabel: 'y', yRange: [0, 1], series: [flat(0.1), flat(0.5), flat(0.9)] } });
  assert.equal(out.inside, false);
  assert.ok(out.legend.x0 > out.plot.x1, `${JSON.stringify(out.legend)} right of ${JSON.stringify(out.plot)}`);
  assert.ok(out.legend.x1 <= FIGURE_SIZE.width, 'and inside the figure');
});
