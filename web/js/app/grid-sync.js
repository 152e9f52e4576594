// The table and arm pictures follow the state's grid: the arm's poses for a
// grid come from the core once (session.geometry) and are redrawn from there.

import { gridSize } from '../views/layout.js';

/**
 * Show the state's grid (asking the worker for its arm poses the first time). Idempotent: the
 * store calls it after every change, and it redraws only when the layout or its poses changed.
 */
export function showGrid({ session, views, engine }) {
  const { state } = session;
  if (!state.grid) return; // the link is read once the core's schema has arrived
  const { rows, cols } = gridSize(state.grid);
  const g = session.geometry.get(state.grid);
  const drawn = `${state.grid}|${(state.objects ?? []).join(',')}|${g ? 'poses' : ''}`;
  if (session.drawnLayout === drawn) return;
  session.drawnLayout = drawn;
  // An episode of another grid means nothing on this one: gone before the new grid is drawn.
  if (session.shownGrid !== state.grid) views.animator.clear();
  session.shownGrid = state.grid;
  views.table.setGrid(rows, cols, state.objects, g?.poses ?? null);
  views.arm.setGeometry(g?.table ?? null, g?.poses ?? null, state.objects);
  if (!g && !session.geometryAsked.has(state.grid)) {
    session.geometryAsked.add(state.grid);
    engine.post({ type: 'geometry', rows, cols });
  }
}

/** The worker's `{ type: 'geometry', rows, cols, table, poses }`: keep it, and draw it if it is the shown grid. */
export function onGeometry({ session, views }, msg) {
  const grid = `${msg.rows}x${msg.cols}`;
  session.geometry.set(grid, msg);
  session.geometryAsked.delete(grid);
  if (session.state.grid === grid) {
    session.drawnLayout = '';
    showGrid({ session, views, engine: null });
  }
}
