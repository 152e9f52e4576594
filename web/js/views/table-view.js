// The table seen from above: unclean, clean and object cells, and the path
// the sponge takes through the episode being animated; or, for the inspector,
// one state S with the move chosen from it and Q(S,·) on the cells (q-values.js).

import { COLORS, ease, fitCanvas, font } from './canvas-util.js';
import { cellPlaces } from './layout.js';
import { drawQValues, valueBox } from './q-values.js';
import { badgeRadius, drawTourArrows, drawTourBadges, tourLayout } from './tour-path.js';
import { qn } from './update-text.js';

/** The inspector's sponge in a cell of `size`, cell-relative [x0, y0, x1, y1]: low and centred. */
const spongeBox = (size) => {
  const s = size * 0.2;
  const y0 = size - s * 0.75 - 6;
  return [size / 2 - s / 2, y0, size / 2 + s / 2, y0 + s / 2];
};

export class TableView {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.rows = 3;
    this.cols = 3;
    this.objects = new Set([4]);
    this.places = cellPlaces(3, 3, null);
    this.frame = null;
    /** @type {{state: string, arm: number|null, chosen: number|null, values: number[]|null, after: number|null, tour?: {sequence: number[], start: number|null}|null}|null} */
    this.inspect = null;
    /** @type {{step: number, cell: number, x: number, y: number}[]|null} where each step of the drawn tour is numbered */
    this.tourDrawn = null;
    /** @type {{text: string, cell: number, x: number, y: number}[]|null} the drawn tour's badges (the start's is "0") */
    this.tourBadges = null;
    new ResizeObserver(() => this.draw()).observe(canvas.parentElement);
  }

  /**
   * Set the grid (and, once known, the poses that fix its orientation).
   * @param {number} rows
   * @param {number} cols
   * @param {number[]} objects object cells
   * @param {Array|null} poses
   */
  setGrid(rows, cols, objects, poses) {
    this.rows = rows;
    this.cols = cols;
    this.objects = new Set(objects);
    this.places = cellPlaces(rows, cols, poses);
    this.draw();
  }

  /**
   * The cell under a point of the canvas (CSS pixels from its top-left), or null.
   * @param {number} x
   * @param {number} y
   * @returns {number|null}
   */
  cellAt(x, y) {
    if (!this.box) return null;
    const { left, top, size } = this.box;
    const col = Math.floor((x - left) / size);
    const row = Math.floor((y - top) / size);
    const p = this.places.find((q) => q.row === row && q.col === col);
    return p ? p.cell : null;
  }

  /**
   * The centre of cell `g` on the canvas (CSS pixels from its top-left), once drawn.
   * @param {number} g
   * @returns {{x: number, y: number}|null}
   */
  centreOf(g) {
    const p = this.places[g];
    if (!this.box || !p) return null;
    const { left, top, size } = this.box;
    return { x: left + (p.col + 0.5) * size, y: top + (p.row + 0.5) * size };
  }

  /** @param {import('./animator.js').Frame} frame */
  setFrame(frame) {
    this.frame = frame;
    this.draw();
  }

  /**
   * Show one state of the inspector instead of the animated episode (null: back to episodes).
   * `values` (null: hidden) is Q(S,·) before the move; `after` the chosen cell's new value;
   * `tour` (null: hidden) the greedy tour to draw as a numbered path.
   */
  setInspect(view) {
    this.inspect = view;
    this.draw();
  }

  draw() {
    const { ctx, width, height } = fitCanvas(this.canvas, 0.84);
    ctx.clearRect(0, 0, width, height);
    const baseRoom = 30; // space above the table for the robot's base
    const size = Math.min((width - 20) / this.cols, (height - 16 - baseRoom) / this.rows);
    const left = (width - size * this.cols) / 2;
    const top = baseRoom + 8;
    // Remembered for cellAt (clicks toggle objects).
    this.box = { left, top, size };
    const centre = (cell) => {
      const p = this.places[cell];
      return [left + (p.col + 0.5) * size, top + (p.row + 0.5) * size];
    };

    // A frame or inspected state of another grid (the settings changed under it) is not drawn:
    // its cells do not exist on this table.
    const n = this.places.length;
    const fits = (cells) => cells.every((c) => c === null || c === undefined || (c >= 0 && c < n));
    const empty = { sequence: [], reached: 0, from: null, to: null, t: 1 };
    const frame = this.frame && fits([...this.frame.sequence, this.frame.from, this.frame.to]) ? this.frame : empty;
    const visited = frame.sequence.slice(0, frame.reached);
    const ins = this.inspect && this.inspect.state.length === n ? this.inspect : null;
    const cleaned = ins
      ? new Set([...ins.state].flatMap((c, g) => (c === '1' ? [g] : [])))
      : new Set(visited.filter((c) => !this.objects.has(c)));

    // Table top, then each cell.
    ctx.fillStyle = COLORS.table;
    ctx.fillRect(left - 6, top - 6, size * this.cols + 12, size * this.rows + 12);
    for (const p of this.places) {
      const x = left + p.col * size;
      const y = top + p.row * size;
      const pad = 3;
      if (this.objects.has(p.cell)) {
        ctx.fillStyle = COLORS.object;
        ctx.fillRect(x + pad, y + pad, size - 2 * pad, size - 2 * pad);
        // A box on the cell: the arm must not clean here.
        ctx.fillStyle = '#52606d';
        ctx.fillRect(x + size * 0.28, y + size * 0.3, size * 0.44, size * 0.4);
      } else if (cleaned.has(p.cell)) {
        ctx.fillStyle = COLORS.clean;
        ctx.fillRect(x + pad, y + pad, size - 2 * pad, size - 2 * pad);
        ctx.strokeStyle = COLORS.cleanEdge;
        ctx.lineWidth = 1.5;
        ctx.strokeRect(x + pad + 0.75, y + pad + 0.75, size - 2 * pad - 1.5, size - 2 * pad - 1.5);
      } else {
        ctx.fillStyle = COLORS.unclean;
        ctx.fillRect(x + pad, y + pad, size - 2 * pad, size - 2 * pad);
        // A few fixed specks of dirt (fixed per cell so they do not jitter).
        ctx.fillStyle = COLORS.uncleanDark;
        for (let k = 0; k < 7; k++) {
          const h = ((p.cell + 1) * 7919 * (k + 3)) % 997;
          ctx.beginPath();
          ctx.arc(x + pad + 6 + (h % 89) / 89 * (size - 2 * pad - 12), y + pad + 6 + ((h * 31) % 83) / 83 * (size - 2 * pad - 12), 1.6, 0, 2 * Math.PI);
          ctx.fill();
        }
      }
      // Small cells under Q-values carry no name (their numbers need the room; the legend says so).
      if (ins?.values && valueBox(size, false, false).compact) continue;
      ctx.fillStyle = this.objects.has(p.cell) ? '#fff' : COLORS.muted;
      ctx.font = font(Math.max(11, size * 0.13), 600);
      ctx.textAlign = 'left';
      ctx.textBaseline = 'top';
      ctx.fillText(`G${p.cell + 1}`, x + pad + 4, y + pad + 3);
    }

    // The robot's base, beyond the near edge, as in the arm's top view.
    ctx.fillStyle = COLORS.arm;
    ctx.beginPath();
    ctx.arc(width / 2, top - 12, 12, 0, 2 * Math.PI);
    ctx.fill();
    ctx.fillStyle = COLORS.muted;
    ctx.font = font(11);
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.fillText('robot base', width / 2 + 18, top - 12);

    this.tourDrawn = null;
    this.tourBadges = null;
    delete this.canvas.dataset.tourSteps;
    if (ins) this.drawInspect(ctx, ins, centre, size);
    else this.drawPath(ctx, frame, visited, centre, size);
  }

  /**
   * The inspector's state: Q-values, the move from the arm's cell to the chosen one, the
   * sponge where the arm is, and the greedy tour (its arrows under the numbers, its badges on top).
   */
  drawInspect(ctx, ins, centre, size) {
    const tour = ins.tour ? this.layoutTour(ctx, ins, size) : null;
    const arrows = () => tour && drawTourArrows(ctx, tour);
    if (ins.values) {
      const compact = drawQValues(ctx, { places: this.places, box: this.box, values: ins.values, chosen: ins.chosen, after: ins.after, format: qn, lift: Boolean(tour), between: tour ? arrows : null });
      this.canvas.dataset.qDigits = compact ? '2' : '3';
      if (!compact) {
        ctx.fillStyle = COLORS.ink;
        ctx.font = font(Math.max(11, size * 0.13), 600);
        ctx.textAlign = 'left';
        ctx.textBaseline = 'top';
        for (const p of this.places) ctx.fillText(`G${p.cell + 1}`, this.box.left + p.col * size + 9, this.box.top + p.row * size + 8);
      }
    } else arrows();
    this.drawMove(ctx, ins, centre, size);
    if (tour) {
      drawTourBadges(ctx, tour);
      this.tourDrawn = tour.steps;
      this.tourBadges = tour.badges.map(({ text, cell, x, y }) => ({ text, cell, x, y }));
      this.canvas.dataset.tourSteps = String(tour.steps.length);
    }
  }

  /** Where the greedy tour's arrows and numbers go (tour-path.js), clear of the numbers, labels and sponge. */
  layoutTour(ctx, ins, size) {
    const { left, top } = this.box;
    const label = Math.max(10, size * 0.13);
    const star = Math.max(9, size * 0.16);
    // The cell name (top left) and the greedy star (top right) keep their corners.
    const corners = [[0, 0, 6 + label * 2, 4 + label * 1.2], [size - 8 - star, 0, size, 6 + star]];
    const arm = ins.chosen ?? ins.arm;
    const keepOut = (g) => [
      ...corners,
      ...(ins.values ? [valueBox(size, g === ins.chosen && ins.after !== null, true).box] : []),
      ...(g === arm ? [spongeBox(size)] : []),
    ];
    const r = badgeRadius(size);
    ctx.font = `700 ${Math.round(r * 1.15)}px system-ui, sans-serif`;
    return tourLayout({
      sequence: ins.tour.sequence,
      start: ins.tour.start ?? null,
      corner: (g) => ({ x: left + this.places[g].col * size, y: top + this.places[g].row * size }),
      size,
      keepOut,
      objects: new Set([...ins.state].flatMap((c, g) => (c === '-' ? [g] : []))),
      measure: (text) => ctx.measureText(text).width,
    });
  }

  /** The move: an arrow from the arm's cell to the chosen one; the sponge where the arm is now. */
  drawMove(ctx, ins, centre, size) {
    const to = ins.chosen ?? ins.arm;
    if (to === null || to === undefined) return;
    const [tx, ty] = centre(to);
    if (ins.chosen !== null && ins.arm !== null && ins.arm !== ins.chosen) {
      // An arrow from the arm's cell to the chosen one.
      const [fx, fy] = centre(ins.arm);
      const ang = Math.atan2(ty - fy, tx - fx);
      const ex = tx - Math.cos(ang) * size * 0.3;
      const ey = ty - Math.sin(ang) * size * 0.3;
      ctx.strokeStyle = COLORS.path;
      ctx.fillStyle = COLORS.path;
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.moveTo(fx, fy);
      ctx.lineTo(ex, ey);
      ctx.stroke();
      const h = Math.max(8, size * 0.12);
      ctx.beginPath();
      ctx.moveTo(ex + Math.cos(ang) * h * 0.4, ey + Math.sin(ang) * h * 0.4);
      ctx.lineTo(ex - Math.cos(ang - 0.5) * h, ey - Math.sin(ang - 0.5) * h);
      ctx.lineTo(ex - Math.cos(ang + 0.5) * h, ey - Math.sin(ang + 0.5) * h);
      ctx.fill();
    }
    // The sponge, low in the cell so its number stays readable.
    const [x0, y0, x1, y1] = spongeBox(size);
    ctx.fillStyle = COLORS.sponge;
    ctx.strokeStyle = '#8d6708';
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.roundRect(tx - size / 2 + x0, ty - size / 2 + y0, x1 - x0, y1 - y0, 3);
    ctx.fill();
    ctx.stroke();
  }

  drawPath(ctx, frame, visited, centre, size) {
    if (frame.to === null || frame.to === undefined) return;
    const [tx, ty] = centre(frame.to);
    const [fx, fy] = frame.from === null ? [tx, ty] : centre(frame.from);
    const k = ease(frame.t);
    const sponge = [fx + (tx - fx) * k, fy + (ty - fy) * k];

    // The path so far: through the reached cells, then to the sponge.
    const points = visited.map(centre);
    if (frame.reached < frame.sequence.length) points.push(sponge);
    ctx.strokeStyle = COLORS.path;
    ctx.lineWidth = 2;
    ctx.globalAlpha = 0.75;
    ctx.beginPath();
    points.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
    ctx.stroke();
    ctx.globalAlpha = 1;

    // Step numbers, grouped per cell ("2·6" when a cell was chosen twice).
    const steps = new Map();
    visited.forEach((cell, i) => steps.set(cell, [...(steps.get(cell) ?? []), i + 1]));
    ctx.font = font(Math.max(11, size * 0.12), 600);
    ctx.textAlign = 'right';
    ctx.textBaseline = 'bottom';
    for (const [cell, list] of steps) {
      const [x, y] = centre(cell);
      ctx.fillStyle = this.objects.has(cell) ? '#fff' : COLORS.path;
      ctx.fillText(list.join('·'), x + size / 2 - 7, y + size / 2 - 5);
    }

    // The sponge.
    const s = size * 0.22;
    ctx.fillStyle = COLORS.sponge;
    ctx.strokeStyle = '#8d6708';
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.roundRect(sponge[0] - s / 2, sponge[1] - s / 3, s, (2 * s) / 3, 4);
    ctx.fill();
    ctx.stroke();
    if (this.objects.has(frame.to) && frame.t >= 1) {
      // Choosing an object cell is refused (−1): mark it.
      ctx.strokeStyle = COLORS.warn;
      ctx.lineWidth = 3;
      const d = size * 0.18;
      ctx.beginPath();
      ctx.moveTo(tx - d, ty - d);
      ctx.lineTo(tx + d, ty + d);
      ctx.moveTo(tx + d, ty - d);
      ctx.lineTo(tx - d, ty + d);
      ctx.stroke();
    }
  }
}
