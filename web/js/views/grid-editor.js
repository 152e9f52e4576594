// The table-layout editor: Rows and Columns selects and one toggle button
// per cell (so objects can be placed from the keyboard as well as by
// clicking the table picture). It writes `state.grid` and `state.objects`
// and tells the page through `onChange`; the core validates the layout.

import { GRID_MAX, GRID_MIN } from '../app/state.js';
import { gridSize } from './layout.js';

export class GridEditor {
  /**
   * @param {{ rows: HTMLSelectElement, cols: HTMLSelectElement, cells: HTMLElement }} els
   * @param {Record<string, any>} state the page's state (mutated)
   * @param {(name: 'grid'|'objects') => void} onChange a layout field changed
   */
  constructor(els, state, onChange) {
    this.els = els;
    this.state = state;
    this.onChange = onChange;
    for (const select of [els.rows, els.cols]) {
      for (let n = GRID_MIN; n <= GRID_MAX; n++) select.append(new Option(String(n), String(n)));
      select.addEventListener('change', () => this.resize());
    }
  }

  /** Rows/cols changed: objects that fall off the new grid go with it. */
  resize() {
    const rows = Number(this.els.rows.value);
    const cols = Number(this.els.cols.value);
    this.state.grid = `${rows}x${cols}`;
    this.state.objects = this.state.objects.filter((g) => g < rows * cols);
    this.show();
    this.onChange('grid');
  }

  /**
   * Put an object on cell `g`, or take it away.
   * @param {number} g 0-based cell
   */
  toggle(g) {
    const set = new Set(this.state.objects);
    if (set.has(g)) set.delete(g);
    else set.add(g);
    this.state.objects = [...set].sort((a, b) => a - b);
    this.show(g);
    this.onChange('objects');
  }

  /**
   * Show the state's layout. Cell buttons are rebuilt (the grid may have
   * changed); `focusCell` keeps the keyboard focus on the toggled cell.
   * @param {number} [focusCell]
   */
  show(focusCell) {
    const { rows, cols } = gridSize(this.state.grid);
    this.els.rows.value = String(rows);
    this.els.cols.value = String(cols);
    const objects = new Set(this.state.objects);
    this.els.cells.style.gridTemplateColumns = `repeat(${cols}, var(--cell, 2.4rem))`;
    const buttons = [];
    for (let g = 0; g < rows * cols; g++) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'cell-toggle';
      b.textContent = `G${g + 1}`;
      b.setAttribute('aria-label', `Toggle object on G${g + 1}`);
      b.setAttribute('aria-pressed', objects.has(g) ? 'true' : 'false');
      b.addEventListener('click', () => this.toggle(g));
      buttons.push(b);
    }
    this.els.cells.replaceChildren(...buttons);
    if (focusCell !== undefined) buttons[focusCell]?.focus();
  }
}
