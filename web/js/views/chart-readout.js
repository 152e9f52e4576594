// Reading a chart: hover it, or focus it and use the arrow keys, to read the
// episode and the value of every curve shown (the current run, the "before"
// ghost, the kept ones) in a line under the chart, with a dashed guide on it.

import { CHARTS } from './charts.js';

const KEYS = { ArrowLeft: -1, ArrowRight: 1, PageDown: -10, PageUp: 10 };

/** A value as the chart's axis shows it. */
function shown(value, chart) {
  if (!Number.isFinite(value)) return 'no data';
  return chart.yScale ? `${(value * chart.yScale).toFixed(1)}%` : value.toFixed(3);
}

/**
 * Attach readouts to the panel's charts.
 * @param {import('./charts.js').ChartPanel} panel
 * @param {() => boolean} plain name curves in plain words (classroom mode)
 */
export function attachReadouts(panel, plain) {
  for (const chart of CHARTS) {
    const canvas = panel.canvases[chart.id];
    const line = document.createElement('p');
    line.className = 'readout';
    line.setAttribute('aria-live', 'polite');
    canvas.after(line);
    canvas.tabIndex = 0;
    canvas.setAttribute('aria-describedby', `${canvas.id}-help`);
    const help = document.createElement('span');
    help.id = `${canvas.id}-help`;
    help.className = 'visually-hidden';
    help.textContent = 'Arrow keys move along the episodes and read every curve.';
    canvas.after(help);

    const episodes = () => Math.max(0, ...panel.series(chart).map((s) => s.data.length));
    const show = (episode) => {
      const n = episodes();
      if (!n) {
        line.textContent = '';
        return;
      }
      const e = Math.min(n, Math.max(1, Math.round(episode)));
      panel.cursor[chart.id] = e;
      panel.redraw();
      const values = panel.series(chart).map((s) => `${plain() && s.plain ? s.plain : s.label}: ${shown(s.data[e - 1], chart)}`);
      line.textContent = `Episode ${e} — ${values.join('; ')}`;
    };
    const hide = () => {
      delete panel.cursor[chart.id];
      panel.redraw();
      line.textContent = '';
    };

    canvas.addEventListener('pointermove', (ev) => {
      const layout = panel.layouts[chart.id];
      if (!layout || !layout.count) return;
      const rect = canvas.getBoundingClientRect();
      const x = ev.clientX - rect.left;
      show(layout.xMin + ((x - layout.margin.left) / layout.plotW) * (layout.xMax - layout.xMin));
    });
    canvas.addEventListener('pointerleave', () => { if (document.activeElement !== canvas) hide(); });
    canvas.addEventListener('focus', () => show(panel.cursor[chart.id] ?? episodes()));
    canvas.addEventListener('blur', hide);
    canvas.addEventListener('keydown', (ev) => {
      const n = episodes();
      if (!n) return;
      const at = panel.cursor[chart.id] ?? n;
      let next = null;
      if (ev.key in KEYS) next = at + KEYS[ev.key];
      else if (ev.key === 'Home') next = 1;
      else if (ev.key === 'End') next = n;
      if (next === null) return;
      ev.preventDefault();
      show(next);
    });
  }
}
