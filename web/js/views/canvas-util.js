// Small helpers shared by the canvas views: crisp drawing on high-DPI
// screens, and the page's colours (kept here so charts, legend and exported
// figures agree).

import { PALETTE } from '../app/state.js';

/** Colours of the page, matching css/lab.css. */
export const COLORS = {
  ink: '#1f2933',
  muted: '#616e7c',
  grid: '#e4e7eb',
  axis: '#9aa5b1',
  paper: '#ffffff',
  current: '#1f2933',
  unclean: '#c8a96a',
  uncleanDark: '#a8884a',
  clean: '#eaf6ee',
  cleanEdge: '#8cc79f',
  object: '#7b8794',
  sponge: '#f0b429',
  path: '#2563eb',
  arm: '#334e68',
  joint: '#f0b429',
  table: '#d9cbb0',
  warn: '#c0392b',
};

/**
 * The core's palette colour called `name` (e.g. "blue"), grey until the schema has arrived.
 * @param {string} name
 */
export function paletteColor(name) {
  return PALETTE.find((c) => c.name === name)?.hex ?? '#777777';
}

/**
 * The n-th series colour after black, which is the current curve's: kept curves and the sweep's
 * points take the core's palette in its series order, as the CLI's figures do.
 * @param {number} n
 */
export function seriesColor(n) {
  const colours = PALETTE.filter((c) => c.name !== 'black');
  return colours.length ? colours[n % colours.length].hex : '#777777';
}

/** Each drawn canvas's CSS box, kept by one observer (made on first use: Node has none). */
const boxes = new WeakMap();
let resizes = null;
function observe(canvas) {
  resizes ??= new ResizeObserver((entries) => {
    for (const e of entries) if (e.contentRect.width > 0) boxes.set(e.target, { width: e.contentRect.width, height: e.contentRect.height });
  });
  resizes.observe(canvas);
}

/**
 * Where the stage fills the window (css/lab.css: wide and tall enough), its canvases take
 * their height from their box; elsewhere from their width and an aspect ratio.
 */
const FILL_QUERY = '(min-width: 1100px) and (min-height: 640px)';
let fillMedia = null;
function stageFills(canvas) {
  if (!canvas.closest?.('.stage')) return false;
  fillMedia ??= window.matchMedia(FILL_QUERY);
  return fillMedia.matches;
}

/**
 * The page's text scale for canvas text (presenter mode: every label at least 18 px).
 * Views multiply their font sizes by `TEXT.scale`; exported figures do not.
 */
export const TEXT = { scale: 1 };

/** A canvas font string at `px` CSS pixels times the page's text scale. */
export function font(px, weight = 'normal') {
  return `${weight} ${Math.round(px * TEXT.scale * 10) / 10}px system-ui, sans-serif`;
}

/**
 * Size a canvas's backing store to its CSS box times devicePixelRatio and
 * return a context whose units are CSS pixels.
 * @param {HTMLCanvasElement} canvas
 * @param {number} aspect height / width, used when the canvas's height is not set by the stage
 * @returns {{ ctx: CanvasRenderingContext2D, width: number, height: number }}
 */
export function fitCanvas(canvas, aspect) {
  const dpr = window.devicePixelRatio || 1;
  // The box comes from a ResizeObserver after the first frame: reading clientWidth
  // in every animation frame would force a layout of the whole page each time.
  if (!boxes.has(canvas)) {
    boxes.set(canvas, { width: canvas.clientWidth || canvas.parentElement.clientWidth || 400, height: canvas.clientHeight });
    observe(canvas);
  }
  const box = boxes.get(canvas);
  const width = Math.max(100, Math.round(box.width));
  const fill = stageFills(canvas) && box.height > 40;
  const height = fill ? Math.round(box.height) : Math.round(width * aspect);
  if (fill && canvas.style.height) canvas.style.height = '';
  if (canvas.width !== Math.round(width * dpr) || canvas.height !== Math.round(height * dpr)) {
    canvas.width = Math.round(width * dpr);
    canvas.height = Math.round(height * dpr);
    if (!fill) canvas.style.height = `${height}px`;
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return { ctx, width, height };
}

/** Ease in and out, so the arm and sponge accelerate and brake like a robot. */
export function ease(t) {
  return t < 0.5 ? 2 * t * t : 1 - 2 * (1 - t) * (1 - t);
}
