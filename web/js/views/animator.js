// Plays an episode (a list of chosen cells) cell to cell in real time, for the
// table and arm views. While training, live episodes arrive ~10 times a
// second; a new one waits until the current one has been shown, so a student
// sees whole episodes instead of a flicker. A greedy-policy replay, or a
// stepped episode, starts at once.

/**
 * @typedef {object} Frame
 * @property {number[]} sequence  the episode's cells in order
 * @property {number} reached     how many cells of `sequence` the sponge has reached
 * @property {number|null} from   cell the arm is leaving (null before the first move)
 * @property {number|null} to     cell the arm is moving to (or resting on)
 * @property {number} t           0..1 along the move from `from` to `to`
 * @property {string} kind        'live' | 'greedy' | 'step' | 'idle'
 * @property {string} label       caption, e.g. "live ε-greedy episode 37"
 * @property {boolean} playing
 */

const MOVE_SHARE = 0.7; // of each step's time; the rest is the sponge wiping
const HOLD_MS = 600;    // pause on the last cell before the next episode

export class EpisodeAnimator {
  /** @param {(frame: Frame) => void} onFrame called on every animation frame and on changes */
  constructor(onFrame) {
    this.onFrame = onFrame;
    this.speed = 4; // cells per second
    this.current = null;
    this.pending = null;
    this.restCell = null; // where the arm is between episodes
    this.lastTo = null;   // the cell the arm was last heading to
    this.raf = 0;
  }

  /** @param {number} cellsPerSecond */
  setSpeed(cellsPerSecond) {
    const now = performance.now();
    if (this.current) {
      // Keep the position: rescale the elapsed time to the new speed.
      const elapsed = now - this.current.startedAt;
      this.current.startedAt = now - (elapsed * this.speed) / cellsPerSecond;
    }
    this.speed = cellsPerSecond;
  }

  /**
   * Start showing an episode now.
   * @param {ArrayLike<number>} sequence
   * @param {{ kind: string, label: string }} meta
   */
  play(sequence, meta) {
    this.pending = null;
    this.begin(sequence, meta);
  }

  /**
   * Show an episode that is being made move by move (Be the arm): every cell but the last is
   * reached at once, and the arm moves to the last one from the one before (from `start`, or
   * no move when it is null, for the first).
   * @param {ArrayLike<number>} sequence
   * @param {{ kind: string, label: string }} meta
   * @param {number|null} start the cell the arm starts the episode over (null: the first move is free)
   */
  extend(sequence, meta, start) {
    const cells = Array.from(sequence);
    if (cells.length === 0) return;
    this.pending = null;
    const offset = start === null ? 1 : 0;
    const shown = Math.max(0, cells.length - 1 - offset);
    this.current = { sequence: cells, ...meta, startedAt: performance.now() - (shown * 1000) / this.speed, start };
    if (!this.raf) this.raf = requestAnimationFrame((t) => this.tick(t));
    this.emit(performance.now());
  }

  /** Offer a live episode: shown after the current one, or now if idle. */
  offer(sequence, meta) {
    if (!sequence || sequence.length === 0) return;
    if (!this.current || this.current.done) this.begin(sequence, meta);
    else this.pending = { sequence: Array.from(sequence), meta };
  }

  /** Stop and forget everything (Reset). */
  clear() {
    this.current = null;
    this.pending = null;
    this.restCell = null;
    this.lastTo = null;
    cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.emit(null);
  }

  begin(sequence, meta) {
    const cells = Array.from(sequence);
    if (cells.length === 0) return;
    // Start from wherever the arm is now, even mid-move (it finishes the move first in the drawing).
    this.current = { sequence: cells, ...meta, startedAt: performance.now(), start: this.lastTo ?? this.restCell };
    if (!this.raf) this.raf = requestAnimationFrame((t) => this.tick(t));
    this.emit(performance.now());
  }

  tick() {
    this.raf = 0;
    const now = performance.now();
    const ended = this.emit(now);
    if (ended) {
      const { sequence } = this.current;
      this.restCell = sequence[sequence.length - 1];
      if (this.pending && now - this.current.endedAt >= HOLD_MS) {
        const next = this.pending;
        this.pending = null;
        this.begin(next.sequence, next.meta);
        return;
      }
      if (!this.pending) {
        this.current.done = true;
        this.emit(now);
        return; // idle: no more frames until something new arrives
      }
    }
    this.raf = requestAnimationFrame((t) => this.tick(t));
  }

  /**
   * Compute and send the frame for time `now`.
   * @returns {boolean} true once the episode has been shown to its end
   */
  emit(now) {
    const cur = this.current;
    if (!cur || now === null) {
      this.onFrame({ sequence: [], reached: 0, from: null, to: null, t: 1, kind: 'idle', label: '', playing: false });
      return false;
    }
    const stepMs = 1000 / this.speed;
    const elapsed = Math.max(0, now - cur.startedAt);
    const n = cur.sequence.length;
    // With no previous cell the arm starts on the first cell: no first move.
    const offset = cur.start === null ? 1 : 0;
    const total = (n - offset) * stepMs;
    let reached;
    let t;
    if (elapsed >= total) {
      reached = n;
      t = 1;
      if (cur.endedAt === undefined) cur.endedAt = now;
    } else {
      const step = Math.floor(elapsed / stepMs);
      const within = (elapsed - step * stepMs) / stepMs;
      t = Math.min(1, within / MOVE_SHARE);
      reached = step + offset + (t >= 1 ? 1 : 0);
      // `to` is the cell being approached (index step + offset).
      cur.toIndex = step + offset;
    }
    const toIndex = reached >= n ? n - 1 : cur.toIndex;
    const from = toIndex === 0 ? cur.start : cur.sequence[toIndex - 1];
    this.lastTo = cur.sequence[toIndex];
    this.onFrame({
      sequence: cur.sequence,
      reached,
      from: from ?? null,
      to: cur.sequence[toIndex],
      t: from === null || from === undefined ? 1 : t,
      kind: cur.kind,
      label: cur.label,
      playing: !cur.done,
    });
    return reached >= n;
  }
}
