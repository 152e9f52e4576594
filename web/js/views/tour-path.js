// The greedy tour drawn on the table as a numbered path: an arrow from cell to
// cell for every move and, at each arrow's head, a round badge with the step's
// number (red on an object cell, which the policy should never choose). A cell
// chosen again gets another badge on its rim; when its rim is full, the last
// badge says "+n" (n more steps there; the page's sentence lists every step).
// Badges keep off each cell's Q-value and corner labels, so the numbers stay
// readable from 2×2 to 6×6 and on a phone. tourLayout is pure (tested in Node,
// tests/unit/tour-path.test.mjs); drawTour paints what it placed.

const PAD = 3; // the cells' inset, as in TableView

/** The badge radius for cells of `size` CSS pixels. */
export const badgeRadius = (size) => Math.max(7, Math.min(11, size * 0.12));

/** A circle (x, y, r) overlaps the rectangle [x0, y0, x1, y1]. */
function hits(x, y, r, [x0, y0, x1, y1]) {
  const dx = x - Math.max(x0, Math.min(x, x1));
  const dy = y - Math.max(y0, Math.min(y, y1));
  return dx * dx + dy * dy < r * r;
}

/**
 * How far a badge's centre sits inside its cell: clear of the edge (so it is plainly this
 * cell's) where there is room; in small cells (under 64 px) nearly on it, below the number.
 */
const insetOf = (size, r) => PAD + r + (size >= 64 ? size * 0.06 : -1);

/**
 * The badge places of a cell, cell-relative: on a square inset from its edge, off the value's
 * box and the corner labels, at least a badge apart; the bottom row first (from its centre
 * out), then the sides, then the top row (nearest the cell above, so the last choice).
 * @param {number} size
 * @param {number} r badge radius
 * @param {number[][]} keepOut rectangles [x0, y0, x1, y1] no badge may touch
 * @returns {{x: number, y: number}[]}
 */
export function slotsOf(size, r, keepOut) {
  const m = insetOf(size, r);
  const side = size - 2 * m;
  const mid = size / 2;
  const fallback = [{ x: mid, y: size - m }];
  if (side <= 0) return fallback;
  // As many places along an edge as fit a badge apart, spread from end to end.
  const k = Math.floor(side / (2 * r + 2)) + 1;
  const along = (k === 1 ? [mid] : Array.from({ length: k }, (_, i) => m + (i * side) / (k - 1)))
    .sort((a, b) => Math.abs(a - mid) - Math.abs(b - mid));
  const candidates = [
    ...along.map((a) => ({ x: a, y: size - m })),
    ...along.flatMap((a) => [{ x: m, y: a }, { x: size - m, y: a }]),
    ...along.map((a) => ({ x: a, y: m })),
  ];
  const out = [];
  for (const p of candidates) {
    if (keepOut.some((rect) => hits(p.x, p.y, r + 1, rect))) continue;
    if (out.some((q) => Math.hypot(p.x - q.x, p.y - q.y) < 2 * r + 1)) continue;
    out.push(p);
  }
  return out.length ? out : fallback;
}

/**
 * Where every step's number and arrow go.
 * @param {object} o
 * @param {number[]} o.sequence the cells chosen, in order (0-based)
 * @param {number|null} o.start the cell the arm waits over before its first move (null: none)
 * @param {(cell: number) => {x: number, y: number}} o.corner a cell's top-left corner on the canvas
 * @param {number} o.size a cell's side
 * @param {(cell: number) => number[][]} o.keepOut a cell's rectangles to keep off (cell-relative)
 * @param {Set<number>} o.objects object cells
 * @param {(text: string) => number} o.measure a badge text's width
 * @returns {{ r: number, badges: object[], arrows: object[], steps: {step: number, cell: number, x: number, y: number}[] }}
 *   `steps`: where each step's number is (a folded step: on its cell's "+n" badge)
 */
export function tourLayout({ sequence, start, corner, size, keepOut, objects, measure }) {
  const r = badgeRadius(size);
  const centre = (g) => {
    const c = corner(g);
    return { x: c.x + size / 2, y: c.y + size / 2 };
  };
  const slots = new Map();
  const free = (g) => {
    if (!slots.has(g)) {
      const c = corner(g);
      slots.set(g, slotsOf(size, r, keepOut(g)).map((p) => ({ x: c.x + p.x, y: c.y + p.y })));
    }
    return slots.get(g);
  };
  // How many numbers each cell must hold (the start's badge counts as one).
  const need = new Map();
  const add = (g) => need.set(g, (need.get(g) ?? 0) + 1);
  if (start !== null) add(start);
  sequence.forEach(add);

  const badges = [];
  const steps = [];
  const last = new Map(); // a cell's latest badge, where a repeat there starts looking
  const folded = new Map(); // a cell's "+n" badge once its rim is full
  const take = (g, want) => {
    const list = free(g);
    let best = 0;
    list.forEach((p, i) => {
      if (Math.hypot(p.x - want.x, p.y - want.y) < Math.hypot(list[best].x - want.x, list[best].y - want.y)) best = i;
    });
    return list.splice(best, 1)[0];
  };
  const place = (g, step, want) => {
    const fold = folded.get(g);
    if (fold) {
      fold.steps.push(step);
      fold.text = `+${fold.steps.length}`;
      fold.width = Math.max(2 * r, measure(fold.text) + 6);
      if (step > 0) steps.push({ step, cell: g, x: fold.x, y: fold.y });
      need.set(g, need.get(g) - 1);
      return fold;
    }
    const left = free(g).length;
    // The rim's last place takes every remaining step of the cell when they do not all fit.
    const fold2 = left === 1 && need.get(g) > 1;
    const p = take(g, want);
    const text = step === 0 ? '0' : fold2 ? '+1' : String(step);
    const badge = { cell: g, x: p.x, y: p.y, text, width: Math.max(2 * r, measure(text) + 6), steps: [step], start: step === 0, object: objects.has(g) && step > 0, fold: fold2 };
    if (fold2) folded.set(g, badge);
    need.set(g, need.get(g) - 1);
    badges.push(badge);
    last.set(g, badge);
    if (step > 0) steps.push({ step, cell: g, x: p.x, y: p.y });
    return badge;
  };
  const bottom = (g) => ({ x: corner(g).x + size / 2, y: corner(g).y + size });

  if (start !== null) place(start, 0, bottom(start));
  const arrows = [];
  const drawn = new Map(); // arrows so far per ordered pair of cells, to bend repeats apart
  let prev = start;
  sequence.forEach((g, i) => {
    const step = i + 1;
    if (prev === null || prev === g) {
      const near = last.get(g);
      place(g, step, near ?? bottom(g));
      prev = g;
      return;
    }
    const a = centre(prev);
    const b = centre(g);
    const len = Math.hypot(b.x - a.x, b.y - a.y);
    const ux = (b.x - a.x) / len;
    const uy = (b.y - a.y) / len;
    // Enter the cell where the straight line crosses its badge square.
    const inset = size / 2 - insetOf(size, r);
    const k = inset / Math.max(Math.abs(ux), Math.abs(uy));
    const badge = place(g, step, { x: b.x - ux * k, y: b.y - uy * k });
    const key = `${prev}>${g}`;
    const n = drawn.get(key) ?? 0;
    drawn.set(key, n + 1);
    // Bend to the left of travel (so A→B and B→A are apart), more for each repeat.
    const bend = len * 0.12 * (1 + 0.8 * n);
    const control = { x: (a.x + b.x) / 2 + uy * bend, y: (a.y + b.y) / 2 - ux * bend };
    arrows.push({ step, from: prev, to: g, points: curve(a, control, badge, size, r) });
    prev = g;
  });
  return { r, badges, arrows, steps };
}

/**
 * The quadratic curve a → control → badge, from where it leaves the middle of a's cell (it
 * starts under the cell's number, which is drawn over it) to the badge's rim.
 */
function curve(a, control, badge, size, r) {
  const pts = [];
  for (let i = 0; i <= 32; i++) {
    const t = i / 32;
    const u = 1 - t;
    pts.push({ x: u * u * a.x + 2 * u * t * control.x + t * t * badge.x, y: u * u * a.y + 2 * u * t * control.y + t * t * badge.y });
  }
  let i0 = 0;
  while (i0 < pts.length - 2 && Math.hypot(pts[i0].x - a.x, pts[i0].y - a.y) < size * 0.22) i0++;
  let i1 = pts.length - 1;
  while (i1 > i0 + 1 && Math.hypot(pts[i1].x - badge.x, pts[i1].y - badge.y) < r + 1.5) i1--;
  // The head touches the badge's rim exactly, whatever the sampling.
  const last = pts[i1];
  const d = Math.hypot(last.x - badge.x, last.y - badge.y);
  const tip = d > r + 1.5 ? [{ x: badge.x + ((last.x - badge.x) * (r + 1.5)) / d, y: badge.y + ((last.y - badge.y) * (r + 1.5)) / d }] : [];
  return [...pts.slice(i0, i1 + 1), ...tip];
}

const INK = '#1f2933';
const OBJECT = '#c0392b';

/**
 * Paint a tourLayout's arrows (ink on a white halo); the badges go on top, later.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReturnType<typeof tourLayout>} layout
 */
export function drawTourArrows(ctx, { r, arrows }) {
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  const head = Math.max(6, r * 0.9);
  for (const { points } of arrows) {
    if (points.length < 2) continue;
    const end = points[points.length - 1];
    const before = points[points.length - 2];
    const ang = Math.atan2(end.y - before.y, end.x - before.x);
    const tip = [end.x, end.y];
    const wing = (s) => [end.x - Math.cos(ang + s) * head, end.y - Math.sin(ang + s) * head];
    for (const [colour, width] of [['rgba(255, 255, 255, 0.9)', 5], [INK, 2]]) {
      ctx.strokeStyle = colour;
      ctx.lineWidth = width;
      ctx.beginPath();
      points.forEach((p, i) => (i ? ctx.lineTo(p.x, p.y) : ctx.moveTo(p.x, p.y)));
      ctx.stroke();
      ctx.fillStyle = colour;
      ctx.beginPath();
      ctx.moveTo(...tip);
      ctx.lineTo(...wing(0.45));
      ctx.lineTo(...wing(-0.45));
      ctx.closePath();
      if (width > 2) ctx.stroke();
      ctx.fill();
    }
  }
}

/**
 * Paint a tourLayout's badges: white with the step's number, red on an object cell, dashed
 * for the start (0).
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReturnType<typeof tourLayout>} layout
 */
export function drawTourBadges(ctx, { r, badges }) {
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  for (const b of badges) {
    const w = b.width;
    ctx.beginPath();
    ctx.roundRect(b.x - w / 2, b.y - r, w, 2 * r, r);
    ctx.fillStyle = b.object ? OBJECT : '#fff';
    ctx.fill();
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = b.object ? '#7f1d1d' : INK;
    ctx.setLineDash(b.start ? [3, 2] : []);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = b.object ? '#fff' : INK;
    ctx.font = `700 ${Math.round(r * 1.15)}px system-ui, sans-serif`;
    ctx.fillText(b.text, b.x, b.y + 0.5);
  }
}
