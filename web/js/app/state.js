// The one state object of the page and its spelling in the URL hash, modelled
// on TensorFlow Playground's state.ts: the hash is the shareable, restorable
// truth, so a teacher can hand a class a link that opens with exactly these
// settings.
//
// The core owns every fact about a configuration field (its names, range,
// unit, help, the presets and the rule that resolves a preset plus the fields
// given). The worker hands that schema over once (`installSchema`); the page
// keeps only its own presentation (which controls classroom mode hides, which
// fields a link always states) and the deliberate page limits below. Values
// are read by the core too: `parseHash` and the controls send text to the
// core's resolution rule, so a link means exactly what the same flags mean to
// `qsd`.
//
// Config fields use the core's snake_case JSON names as state keys (so
// `toConfig` is a plain copy) and its CLI flag names as URL keys.

/**
 * Where the page deliberately allows less than the core and the CLI: a
 * browser tab should not start hours of work from a link. One table, stated
 * in the README; the message names both limits.
 */
export const PAGE_LIMITS = { max_steps: 10_000, episodes: 10_000, runs: 100_000 };

/** Most workers a Train is split over (the `workers` link key): 1 to this. */
export const MAX_WORKERS = 32;

/** Smallest and largest rows/columns the page's editor offers (the arm's poses cover 2..6). */
export const GRID_MIN = 2;
export const GRID_MAX = 6;

/**
 * Page presentation of the core's fields: `advanced` controls are hidden in
 * classroom mode; `always` fields are written to every link, so it states
 * them plainly.
 */
const PRESENTATION = {
  preset: { always: true, brings: true },
  scale: { always: true },
  alpha: { advanced: true, always: true },
  gamma: { advanced: true, always: true },
  epsilon: { advanced: true, always: true },
  max_steps: { advanced: true, always: true },
  episodes: { advanced: true, always: true },
  runs: { advanced: true, always: true },
  seed: { advanced: true, always: true },
};

/**
 * @typedef {object} FieldSpec
 * @property {string} type   the core's kind ('real', 'integer', 'choice', 'grid', 'cells',
 *                           'start', 'scales') or a page kind ('enum', 'bool', 'number')
 * @property {string} url    key in the URL hash (the CLI flag name)
 * @property {string} label  accessible name of the control
 * @property {string} [help] one line, from the core
 * @property {string} [allowed] what is allowed, as the core's messages say it
 * @property {string} [unit]
 * @property {string[]} [values] allowed values of a choice or page enum
 * @property {boolean} [config]  part of the core's config
 * @property {boolean} [core]    read by the core (config fields and the sweep's scales)
 * @property {boolean} [advanced] hidden in classroom mode
 * @property {boolean} [always]  always written to the hash
 * @property {boolean} [brings]  a value that brings other fields with it (a preset: the core's switch)
 * @property {number} [min]
 * @property {number} [max]
 */

/** Page-only settings, never sent to the core. */
const PAGE_FIELDS = {
  pace: { type: 'enum', url: 'pace', label: 'Training pace', values: ['max', '20', '5', '1'] },
  speed: { type: 'number', url: 'speed', label: 'Animation speed', min: 0.5, max: 20 },
  distance_view: { type: 'enum', url: 'distance-view', label: 'Distance shown', values: ['step', 'episode'] },
  classroom: { type: 'bool', url: 'classroom', label: 'Classroom mode' },
  auto: { type: 'bool', url: 'auto', label: 'Retrain when a setting changes' },
  presenter: { type: 'bool', url: 'presenter', label: 'Presenter: large type' },
  bands: { type: 'bool', url: 'bands', label: 'Show 95% bands' },
  // A lesson from web/lessons/ and its step (lesson-panel.js).
  lesson: { type: 'name', url: 'lesson', label: 'Lesson' },
  step: { type: 'number', url: 'step', label: 'Lesson step', min: 1, max: 50, integer: true },
  // The lesson's teacher notes shown (a teacher's own link; Copy link leaves it out, share-link.js).
  teacher: { type: 'bool', url: 'teacher', label: 'Teacher notes' },
  // How many workers Train splits its runs over (train-pool.js); the result is the same for any.
  workers: { type: 'number', url: 'workers', label: 'Training workers', min: 1, max: MAX_WORKERS, integer: true },
};

/** The training pool's default size: every core but the one the page and its engine share, at least 1. */
export function defaultWorkers(cores = globalThis.navigator?.hardwareConcurrency) {
  const c = Number.isFinite(cores) ? Math.floor(cores) : 2;
  return Math.max(1, Math.min(MAX_WORKERS, c - 1));
}

export const PAGE_DEFAULTS = { pace: 'max', speed: 4, classroom: false, presenter: false, distance_view: 'step', auto: true, bands: true, lesson: '', step: 1, teacher: false, workers: defaultWorkers() };

/**
 * Every field by state key. A null-prototype object, so a link key such as
 * `toString` or `__proto__` is simply not a field.
 * @type {Record<string, FieldSpec>}
 */
export const FIELDS = Object.assign(Object.create(null), PAGE_FIELDS);

/** The core's presets by name: `{ label, about, config, scales }`. */
export const PRESETS = Object.create(null);

/** The core's distance models by name: `{ unit, unit_words }`. */
export const DISTANCE_MODELS = Object.create(null);
/** The core's success definitions by name: `{ label, words, curve }` (the curve it reads). */
export const SUCCESS_DEFINITIONS = Object.create(null);

/**
 * The figures' colour-blind-safe palette (Okabe–Ito, crate/src/study/palette.rs), `[{ name, hex }]`
 * in the order series take it: the CLI's figures and the page's charts draw with the same list.
 */
export const PALETTE = [];

/**
 * The core's update rules in words, by name: `{ label, short, bootstrap, penalty, positioned }`
 * (crate/src/learn/rules/, each rule's own constants; `penalty`: 'none', 'outside' or 'inside').
 */
export const RULES = Object.create(null);

/** The core's choice options by field: `[{ name, label }]`. */
export const CHOICES = Object.create(null);

/** URL key → state key, for every field. */
const BY_URL = new Map();

/**
 * Take the core's schema (the worker's `ready` message): fields, presets,
 * distance models, option lists.
 * @param {{ fields: object[], presets: object[], distance_models: object[], choices: Record<string, object[]> }} schema
 */
export function installSchema(schema) {
  PALETTE.splice(0, PALETTE.length, ...schema.palette);
  for (const r of schema.rules) RULES[r.name] = r;
  for (const f of schema.fields) {
    FIELDS[f.key] = {
      type: f.kind, url: f.flag, label: f.label, help: f.help, allowed: f.allowed, unit: f.unit,
      min: f.range?.min, max: f.range?.max, config: f.config, core: true,
      values: schema.choices[f.key]?.map((o) => o.name), ...PRESENTATION[f.key],
    };
  }
  for (const p of schema.presets) PRESETS[p.name] = { label: p.label, about: p.about, config: p.config, scales: p.scales };
  for (const m of schema.distance_models) DISTANCE_MODELS[m.name] = m;
  for (const s of schema.success_definitions) SUCCESS_DEFINITIONS[s.name] = s;
  Object.assign(CHOICES, schema.choices);
  BY_URL.clear();
  for (const [name, spec] of Object.entries(FIELDS)) BY_URL.set(spec.url, name);
}

/** The state key of a URL key, or undefined (never an `Object.prototype` member). */
export function fieldOfUrl(key) {
  return BY_URL.get(key);
}

/** The preset a state falls back to: its own, else the first the core lists. */
function presetOf(name) {
  return PRESETS[name] ?? Object.values(PRESETS)[0];
}

/**
 * The full default state for a preset (config fields + page settings).
 * @param {string} [preset]
 * @returns {Record<string, any>}
 */
export function defaultsFor(preset) {
  return { ...structuredClone(presetOf(preset).config), ...PAGE_DEFAULTS, scales: presetScales(preset) };
}

/** Human description of a field's range: the core's own words for its fields. */
export function describeRange(spec) {
  if (spec.allowed) return spec.allowed;
  if (spec.type === 'number') return `[${spec.min}, ${spec.max}]`;
  if (spec.type === 'enum') return spec.values.join(', ');
  return '';
}

/**
 * Parse one raw value of a page-only field (the core reads its own fields).
 * @returns {{ value: any } | { error: string }} `error` reads after the value
 */
export function parsePageField(name, raw) {
  const spec = FIELDS[name];
  const text = String(raw).trim();
  switch (spec.type) {
    case 'enum':
      return spec.values.includes(text) ? { value: text } : { error: `is not one of ${spec.values.join(', ')}` };
    case 'bool':
      if (['1', 'true', 'yes', 'on'].includes(text)) return { value: true };
      if (['0', 'false', 'no', 'off', ''].includes(text)) return { value: false };
      return { error: 'is not 0 or 1' };
    case 'name':
      return /^([a-z0-9]+(-[a-z0-9]+)*)?$/.test(text) ? { value: text } : { error: 'is not a name (lowercase words joined by hyphens)' };
    case 'number': {
      const value = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(text) ? Number(text) : NaN;
      if (!Number.isFinite(value)) return { error: 'is not a number' };
      if (value < spec.min || value > spec.max) return { error: `is out of range (must be in [${spec.min}, ${spec.max}])` };
      if (spec.integer && !Number.isInteger(value)) return { error: 'is not a whole number' };
      return { value };
    }
    default:
      return { error: 'is not understood' };
  }
}

/**
 * Where the page allows less than the core (see PAGE_LIMITS): a message, or null.
 * @param {string} name state key
 * @param {any} value
 */
export function pageLimitProblem(name, value) {
  const limit = PAGE_LIMITS[name];
  if (limit === undefined || !(value > limit)) return null;
  return `is more than the page allows (at most ${limit}; the qsd command line allows ${FIELDS[name].allowed})`;
}

/** Format a value as the text a control (or the URL, or the core) reads. */
export function formatField(name, value) {
  const spec = FIELDS[name];
  if (spec.type === 'bool') return value ? '1' : '0';
  if (spec.type === 'start') return value === null || value === undefined ? '' : String(value);
  if (name === 'preset') return value ?? '';
  if (spec.type === 'cells') return value && value.length ? value.join(',') : 'none';
  return String(value);
}

/**
 * The state's config as `[flag, text]` pairs for the core's resolution rule,
 * every config field stated, with `overrides` (state key → text) in place.
 */
export function configPairs(state, overrides = {}) {
  const pairs = [];
  for (const [name, spec] of Object.entries(FIELDS)) {
    if (!spec.config) continue;
    const text = Object.hasOwn(overrides, name) ? overrides[name] : formatField(name, state[name]);
    // No preset is stated by leaving the key out (the rule's third case).
    if (!(name === 'preset' && text === '')) pairs.push([spec.url, text]);
  }
  return pairs;
}

/**
 * Build the state from a URL hash. Page settings are read here; config keys
 * go, as text, to the core's resolution rule (`resolve`, the worker's
 * `resolve_config`). Unknown keys and bad values become warnings (a bad value
 * keeps the preset's), so a slightly broken link still opens something useful.
 * @param {string} hash location.hash, with or without the leading '#'
 * @param {(pairs: string[][]) => Promise<{ config: object, problems: { field: string, message: string }[] }>} resolve
 * @param {string} [what] whose values the warnings name ('URL'; a lesson's own settings: 'Lesson setting')
 * @returns {Promise<{ state: Record<string, any>, warnings: string[] }>}
 */
export async function parseHash(hash, resolve, what = 'URL') {
  const warnings = [];
  const pairs = [];
  const page = {};
  const seen = new Set();
  for (const [key, raw] of new URLSearchParams(String(hash).replace(/^#/, ''))) {
    const name = fieldOfUrl(key);
    if (name === undefined) {
      warnings.push(`${what} key ${key} is not recognised; ignored`);
      continue;
    }
    if (FIELDS[name].config) {
      pairs.push([key, raw]);
      continue;
    }
    if (seen.has(key)) warnings.push(`${what} key ${key} is given more than once; the last value, ${raw}, is used`);
    seen.add(key);
    if (name === 'scales') page.scales = raw;
    else page[name] = raw;
  }
  const { config, problems } = await resolve(pairs);
  // The preset's page defaults, once (a preset of null is the first preset's, as in the core).
  const defaults = defaultsFor(config.preset);
  const state = { ...defaults, ...config };
  const given = new Map(pairs);
  for (const p of problems) {
    const name = fieldOfUrl(p.field);
    const why = p.reason;
    if (p.kind === 'repeated') warnings.push(`${what} key ${p.field} is given more than once; the last value, ${given.get(p.field)}, is used`);
    else if (name) warnings.push(`${what} value ${p.field}=${given.get(p.field)}: ${why}; using ${formatField(name, state[name])}`);
    else warnings.push(`${what}: ${p.message}`);
  }
  const [rows, cols] = state.grid.split('x').map(Number);
  if ([rows, cols].some((n) => n < GRID_MIN || n > GRID_MAX)) {
    warnings.push(`${what} value grid=${state.grid} has rows or columns the page does not show (${GRID_MIN} to ${GRID_MAX} each; the qsd command line allows ${FIELDS.grid.min} to ${FIELDS.grid.max}); using ${defaults.grid}`);
    Object.assign(state, { grid: defaults.grid, objects: defaults.objects });
  }
  for (const [name, value] of Object.entries(PAGE_LIMITS)) {
    const problem = pageLimitProblem(name, state[name]);
    if (!problem) continue;
    warnings.push(`${what} value ${FIELDS[name].url}=${state[name]} ${problem}; using ${Math.min(defaults[name], value)}`);
    state[name] = Math.min(defaults[name], value);
  }
  for (const [name, raw] of Object.entries(page)) {
    if (name === 'scales') {
      state.scales = raw; // the core checks the list when a sweep is planned
      continue;
    }
    const r = parsePageField(name, raw);
    if ('error' in r) warnings.push(`${what} value ${FIELDS[name].url}=${raw} ${r.error}; using ${formatField(name, state[name])}`);
    else state[name] = r.value;
  }
  return { state, warnings };
}

/**
 * Serialise the state to a hash (without '#'). The core settings are always
 * written, so a link states them plainly; the rest only when changed.
 * Commas are left unescaped so `scales=0,0.04` stays readable.
 * @param {Record<string, any>} state
 */
export function serialiseHash(state) {
  const defaults = defaultsFor(state.preset);
  const parts = [];
  const enc = (v) => encodeURIComponent(v).replace(/%2C/gi, ',');
  if (state.preset) parts.push(`preset=${enc(state.preset)}`);
  parts.push(`grid=${enc(state.grid)}`);
  // Objects go in whenever the layout is not the preset's own, so the link
  // never depends on which objects a grid brings.
  if (state.grid !== defaults.grid || formatField('objects', state.objects) !== formatField('objects', defaults.objects)) {
    parts.push(`objects=${enc(formatField('objects', state.objects))}`);
  }
  for (const [name, spec] of Object.entries(FIELDS)) {
    if (name === 'preset' || name === 'grid' || name === 'objects') continue;
    const text = formatField(name, state[name]);
    if (spec.always || text !== formatField(name, defaults[name])) {
      parts.push(`${spec.url}=${enc(text)}`);
    }
  }
  return parts.join('&');
}

/**
 * The core's config object for the state (snake_case keys, as the schema's presets).
 * @param {Record<string, any>} state
 */
export function toConfig(state) {
  const config = {};
  for (const [name, spec] of Object.entries(FIELDS)) if (spec.config) config[name] = state[name];
  return config;
}

/**
 * What a switch to `preset` brings besides the config the core makes of it
 * (`switch_preset`, Preset::switched_from: the preset's values, s and the seed
 * kept): the sweep's scales become the preset's (the core's schema). Page
 * settings are untouched.
 * @param {string} preset
 */
export function presetScales(preset) {
  return presetOf(preset).scales.join(',');
}
