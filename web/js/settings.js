// What a changed setting does: the controls show the state, and a new value
// goes to the hash, the pictures, the page settings, the core's check and a
// training in progress.

import { applyPreset, FIELDS } from './state.js';
import { showRunError } from './notices.js';
import { applyPageSettings } from './page-settings.js';
import { showGrid } from './grid-sync.js';

/** @param {object} app the page (main.js) */
export function createSettings(app) {
  const { session, views } = app;

  /** Show the state in every control, the layout editor included. */
  function showControls() {
    views.controls.show();
    views.gridEditor.show();
  }

  /** A control (or the layout editor, or Use optimum) put a new valid value in the state. */
  function onFieldChange(name) {
    const { state } = session;
    if (name === 'preset') {
      applyPreset(state, state.preset);
      showControls();
      showGrid(app);
    }
    if (name === 'grid' || name === 'objects') showGrid(app);
    app.hash.writeHash();
    if (name === 'pace') app.engine.post({ type: 'pace', pace: state.pace });
    if (['speed', 'classroom', 'presenter', 'bands', 'distance_view', 'distance', 'success', 'preset'].includes(name)) applyPageSettings(app);
    if (FIELDS[name]?.config) {
      showRunError(null);
      app.validation.requestValidation();
      app.training.settingsChanged();
    }
    app.buttons.update();
  }

  return { showControls, onFieldChange };
}
