// One inspected move written out as its rule's update with the numbers in it
// (Eq. 1, Eq. 3 or a rival's), and how the cell was chosen. Pure: a record of
// the core's inspector (crate/src/inspect/mod.rs, MoveRecord), the config and
// the rule's own words (crate/src/learn/rules/, through the schema: what its target
// bootstraps from, where its penalty stands) in, text out, so it is unit-tested
// in Node (tests/unit/update-text.test.mjs). It knows no rule by name.

const MINUS = '−';

/** `x` to `digits` decimals, with a true minus sign (−0.000 is written 0.000). */
export function qn(x, digits) {
  const t = Number(x).toFixed(digits);
  return Number(t) === 0 ? (0).toFixed(digits) : t.replace('-', MINUS);
}

/** `x` to 3 decimals (the inspector's numbers). */
export const q3 = (x) => qn(x, 3);

/** A parameter or reward as a person writes it: up to 3 decimals, no trailing zeros. */
export function short(x) {
  const t = String(Number(Number(x).toFixed(3)));
  return t.replace('-', MINUS);
}

/** A cell's name: G1 is cell 0. */
export const cellName = (g) => `G${g + 1}`;

/**
 * How the move's cell was chosen.
 * @param {{explored: boolean, ties: number}} record
 */
export function choiceText(record) {
  if (record.explored) return 'random move (ε)';
  if (record.ties > 1) return `greedy (${record.ties} tied, one picked at random)`;
  return 'greedy (the one highest value)';
}

/**
 * The update of one move, written out.
 * @param {object} r a MoveRecord (q_before, reward, bootstrap, target, learning_step, penalty,
 *   distance, scaled_distance, q_after, terminated, truncated, explored, ties, action, arm, …)
 * @param {{alpha: number, gamma: number, scale: number}} config
 * @param {{short?: string, bootstrap: string, penalty: 'none'|'outside'|'inside'}} rule the rule's words (the core's schema)
 * @returns {{ equation: string, learning: string, penalty: string, bootstrap: string,
 *   choice: string, move: string, outcome: string }}
 */
export function updateText(r, config, rule) {
  const { alpha, gamma, scale } = config;
  const qb = q3(r.q_before);
  const boot = r.terminated ? '0' : q3(r.bootstrap);
  const a = short(alpha);
  const g = short(gamma);
  const s = short(scale);
  const d = q3(r.distance);
  const reward = short(r.reward);
  // Where the rule puts s × d: inside the target (shaped), after the bracket (Eq. 3), or nowhere (Eq. 1).
  const inside = rule.penalty === 'inside' ? ` ${MINUS} ${s} × ${d}` : '';
  const outside = rule.penalty === 'outside' ? ` ${MINUS} ${s} × ${d}` : '';
  const equation = `Q(S,a) ← ${qb} + ${a} × [${reward}${inside} + ${g} × ${boot} ${MINUS} ${qb}]${outside} = ${q3(r.q_after)}`;
  const learning = `learning step α × [target ${MINUS} Q(S,a)] = ${a} × [${q3(r.target)} ${MINUS} ${qb}] = ${q3(r.learning_step)}`;
  let penalty;
  if (rule.penalty === 'none') penalty = `distance penalty: none (${rule.short ?? 'this rule'} ignores s)`;
  else if (rule.penalty === 'inside') penalty = `distance penalty s × d = ${s} × ${d} = ${q3(r.scaled_distance)}, inside the target`;
  else penalty = `distance penalty s × d = ${s} × ${d} = ${q3(r.penalty)}`;
  const bootstrap = r.terminated
    ? 'S′ is the clean table S_T: nothing to bootstrap (0)'
    : `${rule.bootstrap} = ${boot}`;
  const from = r.arm === null || r.arm === undefined ? 'the start (not moved yet)' : cellName(r.arm);
  const move = `Episode ${r.episode}, move ${r.step}: from ${from} to ${cellName(r.action)}, d = ${d}, reward r = ${reward}`;
  let outcome = '';
  if (r.terminated) outcome = 'The table is clean: the episode ends.';
  else if (r.truncated) outcome = 'The step limit ends the episode.';
  return { equation, learning, penalty, bootstrap, choice: choiceText(r), move, outcome };
}
