// The scene's two replays: the greedy policy of the last finished run and the
// core's shortest tour of the shown layout, played by the animator.

import { say } from '../app/notices.js';
import { runLabel } from '../app/labels.js';

const $ = (id) => document.getElementById(id);

/** @param {object} app the page (main.js) */
export function createTours(app) {
  const { session, views } = app;

  $('show-optimum').addEventListener('click', () => {
    const { optimum } = session;
    if (!optimum) return say('The shortest tour is not known for these settings (fix them first).', true);
    const { tour, optimal_tour_length: length } = optimum;
    views.animator.play(tour, { kind: 'optimum', label: `Shortest tour: ${tour.length} moves, distance ${length.toFixed(2)}` });
    say(`Showing the shortest tour: ${tour.map((c) => `G${c + 1}`).join(' → ')}.`, true);
  });

  $('show-greedy').addEventListener('click', () => {
    const { result } = session;
    if (!result) return say('Train to the end first: the greedy policy comes from a finished run.', true);
    if (result.config.grid !== session.state.grid) return say(`The last result is for the ${result.config.grid} grid; train this grid first.`, true);
    const g = result.parsed.greedy;
    views.animator.play(g.sequence, { kind: 'greedy', label: `Greedy policy (${runLabel(result.config, true)}): ${g.sequence.length} moves, distance ${Number(g.sequence_distance).toFixed(2)}` });
  });

  return {};
}
