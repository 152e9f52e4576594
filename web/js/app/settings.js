// What a changed setting does to the page itself: the controls show the state,
// a preset fills in its fields, the page settings apply, an edit is noted for the
// "before" ghost. (The run, the core's check and the link follow through the
// action and the derived views: actions.js, derived-views.js.)

import { FIELDS } from './state.js';
import { applyPageSettings } from './page-settings.js';


/** @param {object} app the page (main.js) */
export function createSettings(app) {
  const { session, views } = app;

  /** Show the state in every control, the layout editor included. */
  function showControls() {
    views.controls.show();
    views.gridEditor.show();
  }

  /**
   * The "before" ghost is the result an edit started from: a change of another field, or one
   * after a pause of `session.editPauseMs` (a drag, or ArrowRight held or pressed in a row, is one
   * edit), takes the result finished by then as the new base.
   */
  function noteEdit(name) {
    const now = performance.now();
    const continues = name === session.lastEdit.field && (session.dragging || now - session.lastEdit.at <= session.editPauseMs);
    if (!continues) session.ghostBase = session.result;
    session.lastEdit = { field: name, at: now };
  }

  // A drag of the s slider is one edit however long it lasts: it starts at the press.
  document.getElementById('f-scale').addEventListener('pointerdown', () => {
    session.ghostBase = session.result;
    session.lastEdit = { field: 'scale', at: performance.now() };
    session.dragging = true;
  });
  // The slider released: the full run replaces the drag's preview (training.js).
  for (const type of ['pointerup', 'pointercancel']) {
    window.addEventListener(type, () => {
      const was = session.dragging;
      session.dragging = false;
      if (was && session.run.preview) app.actions.dragEnded();
    });
  }

  /**
   * A control (or the layout editor, or a sweep's pick) put a new valid value in the state:
   * what that field does to the page itself. What it does to the run is the action's
   * (actions.js setField → configChanged); the link, the pictures' grid and the buttons are
   * derived views.
   */
  function fieldChanged(name) {
    const { state } = session;
    if (FIELDS[name]?.config) noteEdit(name);
    // The preset's values arrived with it (the core's switch, core-fields.js check).
    if (name === 'preset') showControls();
    if (name === 'pace') app.engine.pool.pace(state.pace);
    // More or fewer workers warm for the next Train (a training under way keeps its split).
    if (name === 'workers' && !app.engine.pool.busy) app.engine.pool.resize(state.workers);
    if (['speed', 'classroom', 'presenter', 'bands', 'distance_view', 'distance', 'success', 'preset'].includes(name)) applyPageSettings(app);
  }

  return { showControls, fieldChanged };
}
