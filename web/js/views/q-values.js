// Q(S,·) drawn on the table's cells: a colour-blind-safe diverging scale
// (blue below 0, white at 0, orange above; Okabe–Ito's blue and orange ends),
// the number in each cell, the greedy cells (every tied maximum) starred and
// outlined, and the chosen cell's new value after an arrow. Pure drawing:
// TableView calls drawQValues with its geometry.

const NEGATIVE = [33, 102, 172];  // #2166ac
const ZERO = [247, 247, 247];     // #f7f7f7
const POSITIVE = [230, 97, 1];    // #e66101

/** The scale's half-width: the largest |value| of the row (1 for an all-zero row). */
export function scaleOf(values) {
  const m = Math.max(0, ...values.map((v) => Math.abs(v)));
  return m > 0 ? m : 1;
}

/** The colour of `v` on the scale ±`max`, as [r, g, b]. */
export function divergingRgb(v, max) {
  const k = Math.max(-1, Math.min(1, v / max));
  const end = k < 0 ? NEGATIVE : POSITIVE;
  const t = Math.abs(k);
  return ZERO.map((z, i) => Math.round(z + (end[i] - z) * t));
}

const css = ([r, g, b]) => `rgb(${r}, ${g}, ${b})`;

/** The legend's CSS gradient, −max to +max. */
export const LEGEND_GRADIENT = `linear-gradient(to right, ${css(NEGATIVE)}, ${css(ZERO)}, ${css(POSITIVE)})`;

/** The cells at the row's maximum (the greedy choices; more than one is a tie). */
export function greedyCells(values) {
  const max = Math.max(...values);
  return values.flatMap((v, g) => (v === max ? [g] : []));
}

/**
 * Where a cell's number goes, cell-relative: its type size, the centre line and the box it
 * takes (what the greedy tour's badges keep off). Small cells (a 6×6 table on a phone) get
 * 2 decimals and larger type, and no cell name.
 * @param {number} size the cell's side
 * @param {boolean} two the chosen cell, with its value after the update on a second line
 * @param {boolean} lift raised a little (room for the tour's badges below)
 */
export function valueBox(size, two, lift) {
  const compact = size < 64;
  const digits = compact ? 2 : 3;
  const font = compact ? Math.max(9, size * 0.25) : Math.min(22, size * 0.21);
  const cy = size / 2 + (compact ? font * 0.25 : 0) - (lift ? size * (compact ? 0.1 : 0.08) : 0);
  // About 0.6 em a character ("−0.412"), and a little more than the digits' height.
  const half = (font * 0.62 * (digits + 3)) / 2;
  const y0 = cy - (two ? font * 0.55 : 0) - font * 0.45;
  const y1 = cy + (two ? font * 0.6 : 0) + font * 0.45;
  return { compact, digits, font, cy, box: [size / 2 - half, y0, size / 2 + half, y1] };
}

/**
 * Draw the values on the cells: first each cell's colour and frames, then `between` (what
 * goes under the numbers: the greedy tour's arrows), then the numbers and stars on top.
 * @param {CanvasRenderingContext2D} ctx
 * @param {object} o
 * @param {{cell: number, row: number, col: number}[]} o.places
 * @param {{left: number, top: number, size: number}} o.box
 * @param {number[]} o.values Q(S,·), one per cell (the row the choice was made from)
 * @param {number|null} o.chosen the cell chosen (null: none yet)
 * @param {number|null} o.after the chosen cell's value after the update
 * @param {(x: number, digits: number) => string} o.format a value as text
 * @param {boolean} [o.lift] raise the numbers a little (the greedy tour's badges go below them)
 * @param {() => void} [o.between] drawn over the colours, under the numbers (their halo in
 *   the cell's colour keeps them readable across a line)
 * @returns {boolean} the cells were small: 2 decimals and no cell names (the caller says so)
 */
export function drawQValues(ctx, { places, box, values, chosen, after, format, lift = false, between = null }) {
  const { left, top, size } = box;
  const max = scaleOf(values);
  const { compact, digits } = valueBox(size, false, lift);
  const greedy = new Set(greedyCells(values));
  const pad = 3;
  const corner = (p) => [left + p.col * size, top + p.row * size];
  for (const p of places) {
    const [x, y] = corner(p);
    ctx.globalAlpha = 0.88;
    ctx.fillStyle = css(divergingRgb(values[p.cell], max));
    ctx.fillRect(x + pad + 4, y + pad + 4, size - 2 * pad - 8, size - 2 * pad - 8);
    ctx.globalAlpha = 1;
    if (greedy.has(p.cell) && !compact) {
      // The greedy choice: (room permitting) a dashed outline; every tied cell gets one.
      ctx.strokeStyle = '#1f2933';
      ctx.lineWidth = 2;
      ctx.setLineDash([5, 3]);
      ctx.strokeRect(x + pad + 5, y + pad + 5, size - 2 * pad - 10, size - 2 * pad - 10);
      ctx.setLineDash([]);
    }
    if (p.cell === chosen) {
      ctx.strokeStyle = '#2563eb';
      ctx.lineWidth = 4;
      ctx.strokeRect(x + pad + 1, y + pad + 1, size - 2 * pad - 2, size - 2 * pad - 2);
    }
  }
  if (between) between();
  for (const p of places) {
    const v = values[p.cell];
    const [x, y] = corner(p);
    const rgb = divergingRgb(v, max);
    // Dark text on light cells, white on strong ones (contrast either way).
    const strong = Math.abs(v) / max > 0.62;
    const two = p.cell === chosen && after !== null;
    const { font, cy } = valueBox(size, two, lift);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.lineJoin = 'round';
    const text = (t, tx, ty) => {
      if (between) {
        ctx.strokeStyle = css(rgb);
        ctx.lineWidth = 4;
        ctx.strokeText(t, tx, ty);
      }
      ctx.fillStyle = strong ? '#fff' : '#1f2933';
      ctx.fillText(t, tx, ty);
    };
    ctx.font = `700 ${font}px system-ui, sans-serif`;
    text(format(v, digits), x + size / 2, y + cy - (two ? font * 0.55 : 0));
    if (two) {
      ctx.font = `600 ${compact ? font : font * 0.8}px system-ui, sans-serif`;
      text(`→${format(after, digits)}`, x + size / 2, y + cy + font * 0.6);
    }
    if (greedy.has(p.cell)) {
      // The greedy choice's star (every tied cell gets one).
      ctx.fillStyle = '#1f2933';
      ctx.font = `700 ${Math.max(9, size * 0.16)}px system-ui, sans-serif`;
      ctx.textAlign = 'right';
      ctx.textBaseline = 'top';
      ctx.fillText('★', x + size - pad - (compact ? 3 : 5), y + pad + (compact ? 2 : 4));
    }
  }
  return compact;
}
