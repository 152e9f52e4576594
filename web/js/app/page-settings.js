// The page-only settings shown at once: classroom mode, the animation speed,
// and the distance chart's view with its caption in the distance model's unit.

import { DISTANCE_MODELS, PRESETS, SUCCESS_DEFINITIONS } from './state.js';
import { TEXT } from '../views/canvas-util.js';

/** Canvas text in presenter mode: 11 px labels become 18 px (css/lab.css does the same for HTML). */
const PRESENTER_TEXT = 1.65;

const $ = (id) => document.getElementById(id);


/**
 * Show the session's page settings in the page.
 * @param {{ session: object, views: object }} app
 */
export function applyPageSettings({ session, views }) {
  const { state } = session;
  document.body.classList.toggle('classroom', Boolean(state.classroom));
  document.body.classList.toggle('presenter', Boolean(state.presenter));
  const scale = state.presenter ? PRESENTER_TEXT : 1;
  if (TEXT.scale !== scale) {
    TEXT.scale = scale;
    views.table.draw();
    views.arm.draw();
    views.charts.redraw();
  }
  views.charts.setPlainLabels(Boolean(state.classroom));
  views.charts.setBands(state.bands !== false);
  views.animator.setSpeed(state.speed);
  views.charts.setDistanceView(state.distance_view, DISTANCE_MODELS[state.distance]?.unit);
  const perEpisode = state.distance_view === 'episode';
  // The core's words for its distance model's unit (`distance_models` in its schema).
  const unit = DISTANCE_MODELS[state.distance]?.unit_words ?? 'distance units';
  $('distance-title').textContent = perEpisode ? 'Average distance per episode' : 'Average distance';
  // What the chosen preset is, in the core's words.
  const preset = PRESETS[state.preset];
  $('preset-about').textContent = preset ? preset.about : '';
  // The success chart counts what the Success setting says (the core's words and curve).
  const success = SUCCESS_DEFINITIONS[state.success] ?? Object.values(SUCCESS_DEFINITIONS)[0];
  if (success) {
    views.charts.setSuccessCurve(success.curve);
    $('success-what').textContent = `share of runs: ${success.words}`;
  }
  $('distance-what').textContent = perEpisode ? `${unit} in a whole episode; dashed: the shortest tour` : `${unit} per step (Fig. 7); dashed: the shortest tour`;
}
