// The page-only settings shown at once: classroom mode, the animation speed,
// and the distance chart's view with its caption in the distance model's unit.

const $ = (id) => document.getElementById(id);

/** What one unit of `dmetric` is under each distance model (the core's `DistanceModel`). */
export const DISTANCE_UNITS = {
  euclidean: 'cells moved',
  'paper-literal': 'units of the paper’s Algorithm 2',
  metres: 'metres moved',
  joint: 'radians of joint motion',
  time: 'seconds of arm motion',
};

/**
 * Show the session's page settings in the page.
 * @param {{ session: object, views: object }} app
 */
export function applyPageSettings({ session, views }) {
  const { state } = session;
  document.body.classList.toggle('classroom', Boolean(state.classroom));
  views.animator.setSpeed(state.speed);
  views.charts.setDistanceView(state.distance_view);
  const perEpisode = state.distance_view === 'episode';
  const unit = DISTANCE_UNITS[state.distance] ?? DISTANCE_UNITS.euclidean;
  $('distance-title').textContent = perEpisode ? 'Average distance per episode' : 'Average distance';
  $('distance-what').textContent = perEpisode ? `${unit} in a whole episode; the dashed line is the shortest tour.` : `${unit} per step (the paper’s measure). A larger s should push it down.`;
}
