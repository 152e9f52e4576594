// Min/max decimation of a learning curve for drawing: a 10 000-episode curve
// is drawn in a few hundred pixel columns, so each column needs at most four
// points (its first, lowest, highest and last sample) for the drawn line to
// look the same as the full one, spikes included. This is the M4 aggregation
// of Jugel et al., "M4: A Visualization-Oriented Time Series Data
// Aggregation" (VLDB 2014). Pure functions, no DOM: Node tests import it.

/**
 * A decimated series: `length` points as (x, y) pairs in `xy`, in x order.
 * A pair with x = NaN is a break (the curve had non-finite values there).
 */
export class Decimated {
  /** @param {number} [capacity] points the buffer holds before it grows */
  constructor(capacity = 256) {
    /** @type {Float64Array} */
    this.xy = new Float64Array(2 * capacity);
    /** points (and breaks) written */
    this.length = 0;
    /** lowest and highest finite y of the whole input (not only of the kept points) */
    this.lo = Infinity;
    this.hi = -Infinity;
    /** finite samples in the input */
    this.finite = 0;
    /** a break is due before the next point */
    this.gap = false;
  }

  /** Forget the points, keep the buffer. */
  clear() {
    this.length = 0;
    this.lo = Infinity;
    this.hi = -Infinity;
    this.finite = 0;
    this.gap = false;
  }

  /** Append a point (after a pending break), growing the buffer when full (rarely: it is reused). */
  push(x, y) {
    if (this.gap) {
      this.gap = false;
      this.write(NaN, NaN);
    }
    this.write(x, y);
  }

  /** Break the line here: breaks go only between stretches of points, never first or last. */
  break() {
    if (this.length) this.gap = true;
  }

  write(x, y) {
    if (2 * this.length + 2 > this.xy.length) {
      const grown = new Float64Array(Math.max(16, 2 * this.xy.length));
      grown.set(this.xy);
      this.xy = grown;
    }
    this.xy[2 * this.length] = x;
    this.xy[2 * this.length + 1] = y;
    this.length += 1;
  }

  /** A right-sized copy (for caching a curve that never changes). */
  copy() {
    const out = new Decimated(0);
    out.xy = this.xy.slice(0, 2 * this.length);
    Object.assign(out, { length: this.length, lo: this.lo, hi: this.hi, finite: this.finite });
    return out;
  }
}

/**
 * Decimate y values at x = 1, 2, …, n into `columns` equal columns spanning
 * [xMin, xMax]. Each column keeps the distinct samples among its first,
 * lowest, highest and last, in the order they occur, so at most four points
 * per column (per unbroken stretch). With no more samples than columns every
 * sample is kept: the result is then exactly the input. Non-finite values
 * (NaN: no run has reached that episode yet) are dropped and break the line.
 * @param {ArrayLike<number>} values
 * @param {number} xMin x at the left edge of the first column
 * @param {number} xMax x at the right edge of the last column
 * @param {number} columns number of pixel columns (≥ 1)
 * @param {Decimated} [out] reused buffer (cleared first)
 * @returns {Decimated}
 */
export function decimate(values, xMin, xMax, columns, out = new Decimated()) {
  out.clear();
  const n = values.length;
  if (n <= columns) {
    for (let i = 0; i < n; i++) {
      const y = values[i];
      if (Number.isFinite(y)) keep(out, i + 1, y);
      else out.break();
    }
    return out;
  }
  const perX = columns / (xMax > xMin ? xMax - xMin : 1);
  const last = columns - 1;
  // The open column: its sample count, the indices of its first, lowest, highest
  // and last samples, and the lowest and highest values.
  let col = -1;
  let count = 0;
  let fi = 0, mini = 0, miny = 0, maxi = 0, maxy = 0, li = 0;
  const flush = () => {
    if (!count) return;
    out.push(fi + 1, values[fi]);
    // min and max in the order they occur, each once, neither repeating first or last.
    const minFirst = mini <= maxi;
    const ai = minFirst ? mini : maxi;
    const bi = minFirst ? maxi : mini;
    if (ai !== fi && ai !== li) out.push(ai + 1, values[ai]);
    if (bi !== fi && bi !== li && bi !== ai) out.push(bi + 1, values[bi]);
    if (li !== fi) out.push(li + 1, values[li]);
    count = 0;
  };
  for (let i = 0; i < n; i++) {
    const y = values[i];
    if (!Number.isFinite(y)) {
      flush();
      out.break();
      continue;
    }
    out.finite += 1;
    if (y < out.lo) out.lo = y;
    if (y > out.hi) out.hi = y;
    const c = Math.min(last, Math.max(0, Math.floor((i + 1 - xMin) * perX)));
    if (c !== col) {
      flush();
      col = c;
    }
    if (count === 0) {
      fi = mini = maxi = i;
      miny = maxy = y;
    } else if (y < miny) {
      mini = i;
      miny = y;
    } else if (y > maxy) {
      maxi = i;
      maxy = y;
    }
    li = i;
    count += 1;
  }
  flush();
  return out;
}

function keep(out, x, y) {
  out.finite += 1;
  if (y < out.lo) out.lo = y;
  if (y > out.hi) out.hi = y;
  out.push(x, y);
}
