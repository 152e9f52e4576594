// A lesson step's facts: numbers read from what the page holds after its Do it (the core's
// own JSON: the finished result, the kept result A, the sweep, the shortest tour, the
// inspected run) and the claims a question relies on. The page uses them to reveal the result
// beside a prediction; tests/browser/lesson.test.mjs checks every claim against the CLI's
// numbers at the lesson's settings. Pure functions, no DOM.
//
// A quantity is a path into the sources, e.g. `result.table.max_success_rate`,
// `sweep.results[scale=0.2].table.total_distance`, `inspect.next|max`: dots and [index] (or
// [key=value], the first element whose key has that value) walk the JSON; `|name` reduces a
// list (REDUCERS).

/** The sources a path may start from. */
export const SOURCES = ['result', 'pinned', 'sweep', 'optimum', 'inspect', 'picked'];

/** What is missing when a source is not there. */
const MISSING = {
  result: 'there is no finished training yet',
  pinned: 'no result is kept yet',
  sweep: 'there is no sweep yet',
  optimum: 'the shortest tour is not known yet',
  inspect: 'no run is being inspected yet',
  picked: 'no state is picked yet',
};

/** Reducers of a list of numbers (or of cells: `distinct`, `count`). */
const REDUCERS = {
  max: (xs) => Math.max(...xs),
  min: (xs) => Math.min(...xs),
  sum: (xs) => xs.reduce((a, b) => a + b, 0),
  mean: (xs) => xs.reduce((a, b) => a + b, 0) / xs.length,
  first: (xs) => xs[0],
  last: (xs) => xs[xs.length - 1],
  count: (xs) => xs.length,
  distinct: (xs) => new Set(xs).size,
  nonzero: (xs) => xs.filter((x) => x !== 0).length,
  positive: (xs) => xs.filter((x) => x > 0).length,
  argmax: (xs) => xs.indexOf(Math.max(...xs)),
};

/** The comparisons a claim may make. */
export const OPS = ['<', '>', '=', 'between'];

const PATH = /^([a-z]+)((?:\.[a-z_]+|\[(?:\d+|[a-z_]+=[\w.-]+)\])*)((?:\|[a-z]+)*)$/;

/**
 * Why a quantity's path cannot be read, or null.
 * @param {string} path
 */
export function pathProblem(path) {
  if (typeof path !== 'string') return 'a quantity must be a path such as "result.table.max_success_rate"';
  const m = PATH.exec(path);
  if (!m) return `"${path}" is not a path such as "result.table.max_success_rate"`;
  if (!SOURCES.includes(m[1])) return `"${path}" starts with ${m[1]}; allowed: ${SOURCES.join(', ')}`;
  for (const r of m[3].split('|').slice(1)) if (!REDUCERS[r]) return `"${path}" uses |${r}; allowed: ${Object.keys(REDUCERS).join(', ')}`;
  return null;
}

/**
 * The value of `path` in `sources`.
 * @param {Record<string, any>} sources
 * @param {string} path
 * @returns {{ value: any } | { error: string }}
 */
export function read(sources, path) {
  const problem = pathProblem(path);
  if (problem) return { error: problem };
  const [, source, walk, reduce] = PATH.exec(path);
  let v = sources[source];
  if (v === null || v === undefined) return { error: MISSING[source] };
  for (const [, key, index, pick, want] of walk.matchAll(/\.([a-z_]+)|\[(\d+)\]|\[([a-z_]+)=([\w.-]+)\]/g)) {
    if (key !== undefined) v = v?.[key];
    else if (index !== undefined) v = Array.isArray(v) ? v[Number(index)] : undefined;
    else v = Array.isArray(v) ? v.find((e) => String(e?.[pick]) === want || Number(e?.[pick]) === Number(want)) : undefined;
    if (v === undefined) return { error: `${path} is not in ${source}` };
  }
  for (const r of reduce.split('|').slice(1)) {
    if (!Array.isArray(v) || v.length === 0) return { error: `${path}: |${r} needs a non-empty list` };
    v = REDUCERS[r](v);
  }
  return { value: v };
}

/** A claim's right-hand side: a number, or a path. */
const other = (sources, than) => (typeof than === 'number' ? { value: than } : read(sources, than));

/**
 * Whether a claim holds: `{ value, op, than, by }` (value < than − by; value > than + by;
 * |value − than| ≤ by) or `{ value, op: 'between', range: [lo, hi] }`.
 * @returns {{ ok: boolean, text: string }} text says the numbers compared
 */
export function holds(sources, claim) {
  const a = read(sources, claim.value);
  if ('error' in a) return { ok: false, text: a.error };
  if (claim.op === 'between') {
    const [lo, hi] = claim.range;
    return { ok: a.value >= lo && a.value <= hi, text: `${claim.value} = ${a.value} in [${lo}, ${hi}]` };
  }
  const b = other(sources, claim.than);
  if ('error' in b) return { ok: false, text: b.error };
  const by = claim.by ?? 0;
  const ok = claim.op === '<' ? a.value < b.value - by : claim.op === '>' ? a.value > b.value + by : Math.abs(a.value - b.value) <= (claim.by ?? 1e-9);
  return { ok, text: `${claim.value} = ${a.value} ${claim.op} ${claim.than} = ${b.value}${by ? ` (by ${by})` : ''}` };
}

/**
 * Why a step's claim is malformed, or null.
 * @param {any} claim
 */
export function claimProblem(claim) {
  if (!claim || typeof claim !== 'object' || Array.isArray(claim)) return 'a check is an object { value, op, than | range, by }';
  for (const key of Object.keys(claim)) if (!['value', 'op', 'than', 'range', 'by', 'why'].includes(key)) return `unknown check key "${key}"`;
  if (!OPS.includes(claim.op)) return `check op must be one of ${OPS.join(', ')}`;
  const p = pathProblem(claim.value);
  if (p) return p;
  if (claim.op === 'between') {
    if (!Array.isArray(claim.range) || claim.range.length !== 2 || !claim.range.every(Number.isFinite)) return 'a between check needs "range": [low, high]';
    return null;
  }
  if (typeof claim.than !== 'number') {
    const q = pathProblem(claim.than);
    if (q) return q;
  }
  if (claim.by !== undefined && !(Number.isFinite(claim.by) && claim.by >= 0)) return '"by" must be a number ≥ 0';
  return null;
}

/**
 * A number as the page shows it: `percent` (a fraction, shown ×100 with one decimal and %),
 * else `decimals` places (2 by default), then the unit; `cells` a list of 0-based cells as
 * G1 → G2 …, `cell` one cell as G1.
 * @param {number} v
 * @param {{ percent?: boolean, decimals?: number, unit?: string, cells?: boolean, cell?: boolean }} format
 */
export function formatValue(v, format = {}) {
  if (format.cells && Array.isArray(v)) return v.map((g) => `G${g + 1}`).join(' → ');
  if (format.cell && Number.isInteger(v)) return `G${v + 1}`;
  if (typeof v !== 'number' || !Number.isFinite(v)) return String(v);
  if (format.percent) return `${(100 * v).toFixed(format.decimals ?? 1)}%`;
  const text = v.toFixed(format.decimals ?? 2);
  return format.unit ? `${text} ${format.unit}` : text;
}

/**
 * The reveal's sentence: its text with each {name} replaced by its value, as shown.
 * @param {Record<string, any>} sources
 * @param {{ text: string, values: Record<string, { of: string, percent?: boolean, decimals?: number, unit?: string }> }} reveal
 * @returns {{ text: string } | { error: string }}
 */
export function revealText(sources, reveal) {
  let error = null;
  const text = reveal.text.replace(/\{([a-z0-9_]+)\}/g, (whole, name) => {
    const spec = reveal.values[name];
    if (!spec) return whole;
    const r = read(sources, spec.of);
    if ('error' in r) {
      error ??= r.error;
      return '…';
    }
    return formatValue(r.value, spec);
  });
  return error ? { error } : { text };
}
