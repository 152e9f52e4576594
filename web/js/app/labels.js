// The words the page puts on a run: its label in the legend and captions, its
// progress line, and the greedy policy's gap to the shortest tour. Pure
// functions of a config, a progress report or a result.

import { CHOICES, PRESETS, RULES, defaultsFor } from './state.js';

/** The layout in a label: nothing for the paper's 3×3, else "4x4" or "3x3 objects G3, G8" (the paper's cell names). */
export function layoutLabel(config) {
  const objects = (config.objects ?? []).join(',') || 'none';
  const paper = Object.values(PRESETS).map((p) => p.config).find((p) => p.grid === config.grid);
  const first = defaultsFor();
  if (config.grid === first.grid && objects === first.objects.join(',')) return '';
  if (paper && objects === paper.objects.join(',')) return `, ${config.grid}`;
  const named = (config.objects ?? []).map((g) => `G${g + 1}`).join(', ') || 'none';
  return `, ${config.grid} objects ${named}`;
}

/** A rule's name in a legend or a sentence ("Q-SD", "Shaped reward"): the rule's own (the core's schema). */
const ruleName = (algorithm) => RULES[algorithm]?.short ?? algorithm;

/** A choice's menu label from the core's schema (its name when the schema has none). */
const choiceLabel = (field, value) => CHOICES[field]?.find((o) => o.name === value)?.label ?? value;

/** The distance model in words when it is not the default (Euclidean cells): ", distance in metres (table)". */
function distanceWords(config) {
  if (config.distance === defaultsFor().distance) return '';
  return `, distance: ${choiceLabel('distance', config.distance).toLowerCase()}`;
}

/**
 * A run's label in plain words, e.g. "Q-SD, s = 0.10" or "Q-learning, s = 0.00, distance: joint
 * angles" (the rule by its name, the distance model only when it is not the default): what the
 * legends, captions and messages say.
 */
export function runLabel(config, finished) {
  return `${ruleName(config.algorithm)}, s = ${config.scale.toFixed(2)}${distanceWords(config)}${layoutLabel(config)}${finished ? '' : ' (partial)'}`;
}

/**
 * A run's label in fewer words for a class: "s = 0.20", plus only what differs from the
 * paper's Q-SD in cells on its own table ("s = 0.20, Q-learning, 4x4").
 */
export function plainLabel(config, finished) {
  const parts = [`s = ${config.scale.toFixed(2)}`];
  if (config.algorithm !== defaultsFor().algorithm) parts.push(ruleName(config.algorithm));
  if (config.distance !== defaultsFor().distance) parts.push(choiceLabel('distance', config.distance).toLowerCase());
  const layout = layoutLabel(config).replace(/^, /, '');
  if (layout) parts.push(layout);
  return `${parts.join(', ')}${finished ? '' : ' (partial)'}`;
}

/** Both names of a run: `label` (full, as the legend's tooltip and exports say it) and `plain`. */
export function runNames(config, finished) {
  return { label: runLabel(config, finished), plain: plainLabel(config, finished) };
}

/** "Training: episode 12 of 100 (runs 1–250 of 1000)" from the core's progress. */
export function progressText(p, verb) {
  const blocked = p.block_end - p.block_start < p.runs ? ` (runs ${p.block_start + 1}–${p.block_end} of ${p.runs})` : '';
  return `${verb}: episode ${p.episode} of ${p.episodes}${blocked}`;
}

/**
 * What run 1's greedy policy (the report's `greedy.sequence`: run 0 of the CLI) does, against the
 * shortest tour, as a sentence ('' without a greedy result). It names the run: the summary over
 * all runs (greedy-summary.js, allRunsText) gives other numbers. `moves` adds the tour's moves
 * and distance (the status says them; the curves' heading does not).
 */
export function gapText(g, { moves = false } = {}) {
  if (!g) return '';
  const who = 'Run\u00a01’s greedy policy';
  const tour = moves ? ` in ${g.sequence.length} moves (distance ${Number(g.sequence_distance).toFixed(2)})` : '';
  const hasBest = Number.isFinite(g.optimal_tour_length);
  const best = hasBest ? g.optimal_tour_length.toFixed(2) : '';
  if (!g.terminated) {
    if (!hasBest) return moves ? `${who} does not clean the table${tour}.` : '';
    return `${who} does not clean the table${tour}, so it cannot be compared with the shortest tour (${best}).`;
  }
  if (!hasBest || !Number.isFinite(g.gap)) return moves ? `${who} cleans the table${tour}.` : '';
  const pct = Math.round(g.gap * 100);
  const cleans = moves ? `cleans the table${tour} and ` : '';
  if (pct <= 0) return `${who} ${cleans}moves as little as the shortest tour (${best}).`;
  return `${who} ${cleans}moves ${pct}% further than the shortest tour (${best}).`;
}

/** What every run's greedy policy does, in a sentence ('' without the spread): "Over all 1000 runs, 80.5% of greedy policies clean the table." */
export function allRunsText(g, runs) {
  if (!g || !Number.isFinite(g.success_rate)) return '';
  return `Over all ${runs} runs, ${(g.success_rate * 100).toFixed(1)}% of greedy policies clean the table.`;
}
