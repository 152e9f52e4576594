// The training engine's messages to the page, dispatched by one switch to the
// controllers, and what a crash or restart of its worker does to the page.

import { say, showEngineError } from './notices.js';
import { installSchema } from './state.js';
import { showGrid, onGeometry } from './grid-sync.js';

const $ = (id) => document.getElementById(id);

/**
 * The worker's `ready`: the core's schema is known.
 * @param {object} app the page (main.js)
 * @param {{ schema: object }} msg
 */
function onReady(app, msg) {
  const { session } = app;
  session.engine.qFileMaxBytes = msg.qFileMaxBytes;
  if (!session.engine.schemaLoaded) {
    // Read the link now that the core's schema is known. (Not after a
    // restart: that would wipe what the user is typing.)
    session.engine.schemaLoaded = true;
    installSchema(msg.schema);
    app.views.controls.describe();
    app.actions.engineLoaded();
  } else {
    app.actions.engineBack();
  }
  say(session.engine.restarts > 0 ? 'Training engine restarted. Press Train to train again.' : 'Ready. Press Train to start.', true);
}

/**
 * The Engine's events (engine.js) for the page.
 * @param {object} app the page (main.js)
 * @returns {import('./engine.js').EngineEvents}
 */
export function engineEvents(app) {
  $('dismiss-engine-error').addEventListener('click', () => { $('engine-error').hidden = true; });
  $('retry-engine').addEventListener('click', () => app.engine.retry());

  function onMessage(msg) {
    switch (msg.type) {
      case 'ready':
        onReady(app, msg);
        break;
      case 'geometry':
        onGeometry(app, msg);
        break;
      case 'progress':
        app.actions.progress(msg);
        break;
      case 'finished':
        app.actions.finished(msg);
        break;
      case 'config-error':
        app.actions.configError(msg);
        break;
      case 'reset-done':
        break;
      case 'warm-up':
        app.session.engine.warmUp = { ms: msg.ms, finished: msg.finished, error: msg.error };
        break;
      case 'error':
        showEngineError(`The training engine reported an error: ${msg.message}`);
        break;
      default:
        break;
    }
  }

  function onCrash({ message, loaded, willRestart }) {
    // Whatever was training is gone with the worker; everything the page
    // holds (settings, kept curves, the last result, the shown curves) stays.
    app.actions.engineLost();
    // The inspected run went with the worker: the next inspector action starts it afresh.
    app.session.inspect.key = '';
    if (loaded) app.session.engine.restarts += 1;
    // A sweep runs in its own workers and carries on.
    if (loaded) {
      showEngineError(`The training engine crashed (${message}) and was restarted. Your settings, kept curves and last results are safe; the run in progress was lost, so press Train to start it again.`);
    } else if (willRestart) {
      showEngineError(`The training engine failed to load (${message}); retrying…`);
    } else {
      const hint = navigator.onLine
        ? 'The page must be served over http from the web/ folder, with web/pkg built by scripts/build-wasm.sh.'
        : 'You are offline, and this device’s copy of the lab is damaged or incomplete: connect to the network once and reload, and the copy repairs itself.';
      showEngineError(`The training engine could not be loaded (${message}). ${hint}`, true);
    }
    say(willRestart ? 'Restarting the training engine…' : 'The training engine is not available.', true);
    app.store.changed();
  }

  function onRestart() {
    app.session.geometry.clear();
    app.session.geometryAsked.clear();
    app.session.drawnLayout = '';
    showGrid(app);
    app.store.changed();
  }

  return { onMessage, onCrash, onRestart };
}

/**
 * The TrainPool's events (train-pool.js): its merged messages go where one worker's went.
 * @param {object} app the page (main.js)
 * @returns {import('./train-pool.js').TrainPoolEvents}
 */
export function trainPoolEvents(app) {
  return {
    onProgress: (msg) => app.actions.progress(msg),
    onFinished: (msg) => app.actions.finished(msg),
    onConfigError: (msg) => app.actions.configError(msg),
    onFailed(message) {
      showEngineError(`The training stopped: ${message}. Your settings, kept curves and last results are safe; press Train to start it again.`);
      app.actions.engineLost();
    },
  };
}
