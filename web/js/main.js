// The page's entry: builds the session, the views and the training engine,
// and wires the controllers to them. The main thread never trains; it only
// draws what the worker reports, so the page stays responsive.
//
// `app` is what the controllers share: the session (the only mutable state),
// the store that redraws every derived view from it (store.js), the views, the
// engine and the actions (actions.js), the only way the session changes. The
// controllers' own operations are on `app` for the actions to compose; no
// controller calls another (tests/unit/architecture.test.mjs).

import { EpisodeAnimator } from './views/animator.js';
import { ArmView } from './views/arm-view.js';
import { ChartPanel } from './views/charts.js';
import { attachReadouts } from './views/chart-readout.js';
import { Controls } from './views/controls.js';
import { Engine } from './app/engine.js';
import { GridEditor } from './views/grid-editor.js';
import { SweepView } from './views/sweep-view.js';
import { TableView } from './views/table-view.js';
import { createSession } from './app/session.js';
import { createStore } from './app/store.js';
import { registerDerivedViews } from './app/derived-views.js';
import { PAGE_DEFAULTS } from './app/state.js';
import { createButtons } from './app/buttons.js';
import { createCoreFields } from './app/core-fields.js';
import { engineEvents, trainPoolEvents } from './app/engine-events.js';
import { TrainPool } from './app/train-pool.js';
import { createExports } from './panels/exports.js';
import { createHashSync } from './app/hash-sync.js';
import { createKeptCurves } from './app/kept-curves.js';
import { createLessonPanel } from './panels/lesson-panel.js';
import { createReload } from './app/reload.js';
import { installLabHook } from './app/lab-hook.js';
import { startOffline } from './app/offline.js';
import { applyPageSettings } from './app/page-settings.js';
import { createSettings } from './app/settings.js';
import { createSweepController } from './panels/sweep-controller.js';
import { createTours } from './panels/tours.js';
import { createTraining } from './app/training.js';
import { createValidation } from './app/validation.js';
import { createInspector } from './panels/inspector.js';
import { createGreedySummary } from './panels/greedy-summary.js';
import { createQFile } from './panels/q-file.js';
import { createStatePicker } from './panels/state-picker.js';
import { createWarnings } from './app/warnings.js';
import { createCompare } from './app/compare.js';
import { createActions } from './app/actions.js';
import { createBeTheArm } from './panels/be-the-arm.js';
import { createSpread } from './panels/spread.js';

const $ = (id) => document.getElementById(id);
const WORKER_URL = new URL('./engine/worker.js', import.meta.url);

// The settings are read from the link once the core's schema has arrived
// (engine-events.js); until then only the page's own settings exist.
const session = createSession({ ...PAGE_DEFAULTS });
const store = createStore(session);
const app = { session, store, workerUrl: WORKER_URL };

// ---------------------------------------------------------------- views --

const table = new TableView($('table-canvas'));
const arm = new ArmView($('arm-canvas'));
app.views = {
  table,
  arm,
  charts: new ChartPanel(
    { reward: $('chart-reward'), success: $('chart-success'), distance: $('chart-distance') },
    $('legend'),
    (index) => app.actions.removeKept(index),
  ),
  sweep: new SweepView({
    successBody: $('sweep-success'), distanceBody: $('sweep-distance'), successHead: $('sweep-success-head'),
    distanceHead: $('sweep-distance-head'), canvas: $('chart-normalised'), tradeoff: $('chart-tradeoff'),
    legend: $('normalised-legend'), summary: $('sweep-summary'), pick: $('sweep-pick'),
  }),
  animator: new EpisodeAnimator((frame) => {
    // An episode being played takes the picture back from the inspector.
    if (frame.playing && session.inspect.active) app.actions.releaseInspector();
    table.setFrame(frame);
    arm.setFrame(frame);
    $('anim-caption').textContent = frame.label || 'No episode yet.';
  }),
  controls: new Controls(session.state, (name) => app.actions.setField(name), () => store.changed(), (name, text) => app.core.check(name, text)),
  gridEditor: new GridEditor({ rows: $('f-rows'), cols: $('f-cols'), cells: $('cell-editor') }, session.state, (name) => app.actions.setField(name)),
};
app.views.animator.setSpeed(session.state.speed);
attachReadouts(app.views.charts, () => Boolean(session.state.classroom));

// Clicking a cell of the table picture toggles an object there (the layout
// editor's buttons do the same from the keyboard); while a state is being
// picked it marks the cell clean or not (shift+click: the arm goes there).
$('table-canvas').addEventListener('click', (e) => {
  const rect = e.currentTarget.getBoundingClientRect();
  const g = table.cellAt(e.clientX - rect.left, e.clientY - rect.top);
  if (g === null) return;
  if (app.picker.active()) app.picker.cellClicked(g, e.shiftKey);
  else app.views.gridEditor.toggle(g);
});

// ---------------------------------------------------------- controllers --

// First: the controllers' listeners ask for actions (which look the controllers up when asked).
app.actions = createActions(app);
Object.assign(app, {
  core: createCoreFields(app),
  reload: createReload(app),
  hash: createHashSync(app),
  settings: createSettings(app),
  validation: createValidation(app),
  buttons: createButtons(app),
  training: createTraining(app),
  kept: createKeptCurves(app),
  tours: createTours(app),
  sweeps: createSweepController(app),
  exports: createExports(app),
  lessons: createLessonPanel(app),
  inspector: createInspector(app),
  picker: createStatePicker(app),
  greedySummary: createGreedySummary(app),
  qFile: createQFile(app),
  warnings: createWarnings(app),
  compare: createCompare(app),
  play: createBeTheArm(app),
  spread: createSpread(app),
});
app.engine = new Engine(WORKER_URL, engineEvents(app));
// Train's workers (train-pool.js), started now so that they are warm by the first Train; the
// engine answers their plan and merges their sums.
app.engine.pool = new TrainPool(WORKER_URL, app.engine, trainPoolEvents(app));
app.engine.pool.resize(session.state.workers);

// Every view that describes the settings or the run is drawn again from the session after
// anything that can change it: a user's event, an engine message, an answer to a request.
registerDerivedViews(app);
for (const type of ['click', 'input', 'change', 'keydown', 'hashchange', 'pointerup']) window.addEventListener(type, () => store.changed());
const { onMessage } = app.engine.events;
app.engine.events.onMessage = (msg) => {
  onMessage(msg);
  store.changed();
};
const { request } = app.engine;
app.engine.request = (msg) => request.call(app.engine, msg).finally(() => store.changed());

// ------------------------------------------------------------ start up --

applyPageSettings(app);
store.changed();
installLabHook(app);
startOffline();
