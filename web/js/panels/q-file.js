// A learned agent to keep: "Save this run's Q-table" downloads the inspected
// run's file (the core's text, byte for byte what `qsd train --save-q FILE
// --run R` writes for a finished run), and "Load a Q-table" reads one back
// (the core judges it: a file not ours, or not fitting its own layout, is
// refused with the core's message), shows its values and plays its greedy tour.

import { say } from '../app/notices.js';
import { GRID_MAX, GRID_MIN, toConfig } from '../app/state.js';
import { cellName } from '../views/update-text.js';
import { startState } from '../views/layout.js';

const $ = (id) => document.getElementById(id);

/** @param {object} app the page (main.js) */
export function createQFile(app) {
  const { session, views } = app;

  const mib = (bytes) => `${(bytes / 2 ** 20).toFixed(bytes < 2 ** 20 ? 3 : 1)} MiB`;

  function fail(message) {
    $('q-file-error').textContent = message;
    $('q-file-error').hidden = false;
  }

  $('save-q').addEventListener('click', () => app.actions.saveQ());

  $('load-q').addEventListener('change', async () => {
    const file = $('load-q').files?.[0];
    if (!file) return;
    $('q-file-error').hidden = true;
    // The core's size limit, checked before a byte is read (a huge file is never read).
    const limit = session.engine.qFileMaxBytes;
    const answer = !limit ? { error: { message: 'the training engine has not loaded yet; choose the file again in a moment' } }
      : file.size > limit ? { error: { message: `the file is ${mib(file.size)}, larger than ${mib(limit)}, more than the Q-table file of the largest table the lab allows can be` } }
      : await file.arrayBuffer()
        // As bytes: the core refuses a byte-order mark or UTF-16 itself, as the CLI does.
        .then((buffer) => app.engine.request({ type: 'load-q', bytes: new Uint8Array(buffer) }))
        .catch((e) => ({ error: { message: e.message } }));
    if (answer.error) {
      session.inspect.loaded = null;
      $('play-loaded').hidden = true;
      $('q-file-text').hidden = true;
      fail(`${file.name} was refused: ${answer.error.message}`);
      say(`Could not load ${file.name}: ${answer.error.message}`, true);
      return;
    }
    // The status's news is this file now (not an earlier file's refusal).
    say(`Loaded ${file.name}.`, true);
    session.inspect.loaded = { ...answer, name: file.name };
    const { config, play } = answer;
    const tour = play.tour;
    const words = `${file.name}: run ${play.run + 1} (--run ${play.run}) of ${config.preset ?? 'a custom table'}, ${config.grid}, ${config.algorithm}, s = ${config.scale}, trained ${play.episodes_trained} episodes. `
      + `Its greedy tour ${tour.terminated ? 'cleans the table' : 'does not clean the table'}: ${tour.sequence.map(cellName).join(' → ')}, distance ${tour.distance.toFixed(2)}`
      + `${play.gap === null || play.gap === undefined ? '' : ` (${(100 * play.gap).toFixed(1)}% over the shortest, ${play.optimal_tour_length.toFixed(2)})`}.`;
    $('q-file-text').textContent = words;
    $('q-file-text').hidden = false;
    $('play-loaded').hidden = false;
    if (answer.start === startState(toConfig(session.state))) {
      // Its values at the start state (or at the picked one), on the picture.
      session.inspect.source = 'loaded';
      $('show-q').checked = true;
      app.actions.inspectRedraw();
    } else {
      session.inspect.source = 'run';
      const objects = config.objects.length ? `, objects on ${config.objects.map(cellName).join(', ')}` : ', no objects';
      // The page's editor offers GRID_MIN..GRID_MAX rows and columns; a file of another size can
      // only be played (its tour below), not shown on the picture.
      const [rows, cols] = config.grid.split('x').map(Number);
      const shown = [rows, cols].every((n) => n >= GRID_MIN && n <= GRID_MAX);
      say(shown
        ? `Loaded ${file.name}; it is for the ${config.grid} table${objects}, so choose that layout to see its values on the picture.`
        : `Loaded ${file.name}; it is for the ${config.grid} table${objects}, which the page does not draw (${GRID_MIN} to ${GRID_MAX} rows and columns): its tour is in the words below, and qsd play --q shows it in full.`, true);
    }
  });

  $('play-loaded').addEventListener('click', () => {
    const loaded = session.inspect.loaded;
    if (!loaded) return say('Load a Q-table first.', true);
    if (loaded.start !== startState(toConfig(session.state))) return say(`The loaded table is for another table layout (${loaded.config.grid}); choose that layout first.`, true);
    const { tour } = loaded.play;
    views.animator.play(tour.sequence, { kind: 'greedy', label: `Loaded Q-table’s greedy tour: ${tour.sequence.length} moves, distance ${tour.distance.toFixed(2)}` });
  });

  return {};
}
