// Small helpers shared by the canvas views: crisp drawing on high-DPI
// screens, and the page's colours (kept here so charts, legend and exported
// figures agree).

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

/** Distinct, colour-blind-friendly colours for kept curves (Okabe–Ito). */
export const SERIES_COLORS = ['#0072b2', '#e69f00', '#009e73', '#cc79a7', '#56b4e9', '#d55e00', '#8c6d1f', '#999999'];

/** Each drawn canvas's CSS width, kept by one observer (made on first use: Node has none). */
const widths = new WeakMap();
let resizes = null;
function observe(canvas) {
  resizes ??= new ResizeObserver((entries) => {
    for (const e of entries) if (e.contentRect.width > 0) widths.set(e.target, e.contentRect.width);
  });
  resizes.observe(canvas);
}

/**
 * Size a canvas's backing store to its CSS box times devicePixelRatio and
 * return a context whose units are CSS pixels.
 * @param {HTMLCanvasElement} canvas
 * @param {number} aspect height / width, used when the canvas has no CSS height
 * @returns {{ ctx: CanvasRenderingContext2D, width: number, height: number }}
 */
export function fitCanvas(canvas, aspect) {
  const dpr = window.devicePixelRatio || 1;
  // The box's width comes from a ResizeObserver after the first frame: reading clientWidth
  // in every animation frame would force a layout of the whole page each time.
  if (!widths.has(canvas)) {
    widths.set(canvas, canvas.clientWidth || canvas.parentElement.clientWidth || 400);
    observe(canvas);
  }
  const width = Math.max(100, Math.round(widths.get(canvas)));
  const height = Math.round(width * aspect);
  if (canvas.width !== Math.round(width * dpr) || canvas.height !== Math.round(height * dpr)) {
    canvas.width = Math.round(width * dpr);
    canvas.height = Math.round(height * dpr);
    canvas.style.height = `${height}px`;
  }
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return { ctx, width, height };
}

/** Ease in and out, so the arm and sponge accelerate and brake like a robot. */
export function ease(t) {
  return t < 0.5 ? 2 * t * t : 1 - 2 * (1 - t) * (1 - t);
}
