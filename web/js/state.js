// The one state object of the page: every control's value, its defaults, its
// valid range, and its spelling in the URL hash. Modelled on TensorFlow
// Playground's state.ts: the hash is the shareable, restorable truth, so a
// teacher can hand a class a link that opens with exactly these settings.
//
// Config fields use the Rust config's snake_case names (so `toConfig` is a
// plain copy) and the CLI's flag names in the URL (snake_case with '-').

/** Paper scale lists used as the sweep's default "Scales" per preset. */
export const PAPER_SCALES = {
  'paper-3x3': [0, 0.04, 0.08, 0.10, 0.15, 0.20, 0.24],
  'paper-4x4': [0, 0.04, 0.06, 0.08, 0.10, 0.12],
};

/** Preset name → grid name, and the option labels shown in the Preset select. */
export const PRESETS = {
  'paper-3x3': { grid: '3x3', label: 'Paper 3×3' },
  'paper-4x4': { grid: '4x4', label: 'Paper 4×4' },
};

// Fallback preset configs, used until the worker reports the authoritative
// `default_config(preset)` from the Rust core (see `setPresetDefaults`). The
// values mirror the core's presets so the page is right even before then.
const presetDefaults = {
  'paper-3x3': {
    preset: 'paper-3x3', grid: '3x3', objects: [4], algorithm: 'qsd', distance: 'euclidean', start: null,
    alpha: 0.3, gamma: 0.9, epsilon: 0.14, epsilon_decay: 1.0, epsilon_min: 0.0,
    max_steps: 10, episodes: 100, runs: 1000, scale: 0.0, seed: 1,
    reward_clean: 1.0, reward_object: -1.0, reward_repeat: -0.01,
  },
  'paper-4x4': {
    preset: 'paper-4x4', grid: '4x4', objects: [5, 6, 9, 10], algorithm: 'qsd', distance: 'euclidean', start: null,
    alpha: 0.3, gamma: 0.9, epsilon: 0.1, epsilon_decay: 1.0, epsilon_min: 0.0,
    max_steps: 13, episodes: 100, runs: 1000, scale: 0.0, seed: 1,
    reward_clean: 1.0, reward_object: -1.0, reward_repeat: -0.01,
  },
};

/**
 * @typedef {object} FieldSpec
 * @property {'number'|'integer'|'enum'|'bool'|'scales'|'cell'|'grid'|'cells'} type
 *   ('cell': a cell index or none; 'grid': RxC; 'cells': a list of cell indices or none)
 * @property {string} url        key in the URL hash (the CLI flag name)
 * @property {string} label      accessible name of the control
 * @property {number} [min]
 * @property {number} [max]
 * @property {boolean} [minOpen] true when min itself is not allowed
 * @property {string[]} [values] allowed values of an enum
 * @property {boolean} [config]  true when the field is part of the Rust config
 * @property {boolean} [advanced] hidden in classroom mode
 * @property {boolean} [always]  always written to the hash (the core settings)
 */

/** @type {Record<string, FieldSpec>} */
export const FIELDS = {
  preset: { type: 'enum', url: 'preset', label: 'Preset', values: Object.keys(PRESETS), config: true, always: true },
  // The layout: written by the grid editor (grid-editor.js), not by a data-field control.
  grid: { type: 'grid', url: 'grid', label: 'Grid', config: true },
  objects: { type: 'cells', url: 'objects', label: 'Objects', config: true },
  scale: { type: 'number', url: 'scale', label: 'Scale factor s', min: 0, config: true, always: true },
  alpha: { type: 'number', url: 'alpha', label: 'Learning rate α', min: 0, minOpen: true, max: 1, config: true, advanced: true, always: true },
  gamma: { type: 'number', url: 'gamma', label: 'Discount γ', min: 0, max: 1, config: true, advanced: true, always: true },
  epsilon: { type: 'number', url: 'epsilon', label: 'Exploration ε', min: 0, max: 1, config: true, advanced: true, always: true },
  epsilon_decay: { type: 'number', url: 'epsilon-decay', label: 'ε decay per episode', min: 0, minOpen: true, max: 1, config: true, advanced: true },
  epsilon_min: { type: 'number', url: 'epsilon-min', label: 'Minimum ε', min: 0, max: 1, config: true, advanced: true },
  max_steps: { type: 'integer', url: 'max-steps', label: 'Max steps', min: 1, max: 10000, config: true, advanced: true, always: true },
  episodes: { type: 'integer', url: 'episodes', label: 'Episodes', min: 1, max: 10000, config: true, advanced: true, always: true },
  runs: { type: 'integer', url: 'runs', label: 'Runs', min: 1, max: 100000, config: true, advanced: true, always: true },
  seed: { type: 'integer', url: 'seed', label: 'Seed', min: 0, max: Number.MAX_SAFE_INTEGER, config: true, advanced: true, always: true },
  algorithm: { type: 'enum', url: 'algorithm', label: 'Update rule', values: ['qsd', 'q', 'sarsa', 'expected-sarsa', 'shaped', 'aware'], config: true, advanced: true },
  distance: { type: 'enum', url: 'distance', label: 'Distance model', values: ['euclidean', 'paper-literal', 'metres', 'joint', 'time'], config: true, advanced: true },
  start: { type: 'cell', url: 'start', label: 'Start cell', config: true, advanced: true },
  reward_clean: { type: 'number', url: 'reward-clean', label: 'Reward: unclean cell', config: true, advanced: true },
  reward_object: { type: 'number', url: 'reward-object', label: 'Reward: object cell', config: true, advanced: true },
  reward_repeat: { type: 'number', url: 'reward-repeat', label: 'Reward: already clean', config: true, advanced: true },
  // Page-only settings (not sent to the core).
  pace: { type: 'enum', url: 'pace', label: 'Training pace', values: ['max', '20', '5', '1'] },
  speed: { type: 'number', url: 'speed', label: 'Animation speed', min: 0.5, max: 20 },
  scales: { type: 'scales', url: 'scales', label: 'Scales' },
  distance_view: { type: 'enum', url: 'distance-view', label: 'Distance shown', values: ['step', 'episode'] },
  classroom: { type: 'bool', url: 'classroom', label: 'Classroom mode' },
};

const PAGE_DEFAULTS = { pace: 'max', speed: 4, classroom: false, distance_view: 'step' };

/** Smallest and largest rows/columns the page offers (arm_poses covers 2..6). */
export const GRID_MIN = 2;
export const GRID_MAX = 6;

/**
 * Replace a preset's fallback defaults with the core's own `default_config`
 * (and its paper scales, when given).
 * @param {string} preset
 * @param {object} config plain object as returned by default_config
 * @param {number[]} [scales] paper_scales(preset)
 */
export function setPresetDefaults(preset, config, scales) {
  if (!PRESETS[preset] || !config || typeof config !== 'object') return;
  presetDefaults[preset] = { ...presetDefaults[preset], ...config, preset };
  if (Array.isArray(scales) && scales.length) PAPER_SCALES[preset] = [...scales];
}

/**
 * The full default state for a preset (config fields + page settings).
 * @param {string} [preset]
 * @returns {Record<string, any>}
 */
export function defaultsFor(preset = 'paper-3x3') {
  const base = presetDefaults[preset] ?? presetDefaults['paper-3x3'];
  return { ...structuredClone(base), ...PAGE_DEFAULTS, scales: [...PAPER_SCALES[base.preset]] };
}

/** Rows and columns of an "RxC" grid name. */
function gridDims(grid) {
  const [rows, cols] = String(grid).split('x').map(Number);
  return { rows, cols };
}

/** Human description of a field's range, e.g. "(0, 1]" or "1 to 10000". */
export function describeRange(spec) {
  if (spec.type === 'integer') {
    return spec.max === Number.MAX_SAFE_INTEGER ? `${spec.min} to 2^53−1` : `${spec.min} to ${spec.max}`;
  }
  if (spec.type === 'number') {
    if (spec.min === undefined && spec.max === undefined) return 'any number';
    if (spec.max === undefined) return `≥ ${spec.min}`;
    return `${spec.minOpen ? '(' : '['}${spec.min}, ${spec.max}]`;
  }
  if (spec.type === 'enum') return spec.values.join(', ');
  return '';
}

/**
 * Parse one raw (string) value for a field.
 * @param {string} name field name (key of FIELDS)
 * @param {string} raw
 * @returns {{ value: any } | { error: string, kind: 'nan'|'range'|'int'|'enum' }}
 *   `error` is a short phrase such as "is not a number" that reads after the value.
 */
export function parseField(name, raw) {
  const spec = FIELDS[name];
  const text = String(raw).trim();
  switch (spec.type) {
    case 'enum':
      return spec.values.includes(text) ? { value: text } : { error: `is not one of ${spec.values.join(', ')}`, kind: 'enum' };
    case 'bool':
      if (['1', 'true', 'yes', 'on'].includes(text)) return { value: true };
      if (['0', 'false', 'no', 'off', ''].includes(text)) return { value: false };
      return { error: 'is not 0 or 1', kind: 'enum' };
    case 'scales':
      return parseScales(text);
    case 'grid': {
      const m = /^(\d+)x(\d+)$/.exec(text);
      const ok = (n) => n >= GRID_MIN && n <= GRID_MAX;
      if (!m || !ok(Number(m[1])) || !ok(Number(m[2]))) return { error: `is not RxC with ${GRID_MIN} to ${GRID_MAX} rows and columns`, kind: 'range' };
      return { value: `${Number(m[1])}x${Number(m[2])}` };
    }
    case 'cells': {
      if (text === '' || text === 'none') return { value: [] };
      const values = text.split(',').map((p) => Number(p.trim()));
      if (values.some((v) => !Number.isSafeInteger(v) || v < 0)) return { error: 'is not a comma-separated list of cell numbers (or none)', kind: 'int' };
      return { value: [...new Set(values)].sort((a, b) => a - b) };
    }
    case 'cell': {
      // Empty (or "none") means no start cell: the first move is free.
      if (text === '' || text === 'none') return { value: null };
      const value = Number(text);
      if (!Number.isSafeInteger(value) || value < 0) return { error: 'is not a cell number (0, 1, 2, …) or empty', kind: 'int' };
      return { value };
    }
    case 'number':
    case 'integer': {
      // Number('') is 0, so reject empty text explicitly.
      const value = text === '' ? NaN : Number(text);
      if (!Number.isFinite(value)) return { error: 'is not a number', kind: 'nan' };
      if (spec.type === 'integer' && !Number.isInteger(value)) return { error: 'is not a whole number', kind: 'int' };
      const low = spec.min !== undefined && (spec.minOpen ? value <= spec.min : value < spec.min);
      const high = spec.max !== undefined && value > spec.max;
      if (low || high) return { error: `is out of range (must be ${spec.type === 'integer' ? 'from ' : 'in '}${describeRange(spec)})`, kind: 'range' };
      return { value };
    }
    default:
      return { error: 'is not understood', kind: 'enum' };
  }
}

/** Parse a comma-separated list of scale factors (each ≥ 0, at least one). */
function parseScales(text) {
  const parts = text.split(',').map((p) => p.trim()).filter((p) => p !== '');
  if (parts.length === 0) return { error: 'has no scale factors', kind: 'nan' };
  const values = parts.map(Number);
  if (values.some((v) => !Number.isFinite(v))) return { error: 'is not a comma-separated list of numbers', kind: 'nan' };
  if (values.some((v) => v < 0)) return { error: 'has a negative scale factor (each must be ≥ 0)', kind: 'range' };
  return { value: values };
}

/** Format a value as the text a control (or the URL) shows. */
export function formatField(name, value) {
  const spec = FIELDS[name];
  if (spec.type === 'scales') return value.map((v) => String(v)).join(',');
  if (spec.type === 'bool') return value ? '1' : '0';
  if (spec.type === 'cell') return value === null || value === undefined ? '' : String(value);
  if (spec.type === 'cells') return value && value.length ? value.join(',') : 'none';
  return String(value);
}

/**
 * Build the state from a URL hash. Unknown keys and bad values are reported
 * as warnings (the value falls back to its default) rather than rejected, so
 * a slightly broken link still opens something useful.
 * @param {string} hash location.hash, with or without the leading '#'
 * @returns {{ state: Record<string, any>, warnings: string[] }}
 */
export function parseHash(hash) {
  const params = new URLSearchParams(String(hash).replace(/^#/, ''));
  const warnings = [];
  const byUrl = Object.fromEntries(Object.entries(FIELDS).map(([name, spec]) => [spec.url, name]));

  // The preset decides every other default, so settle it first. `grid` is
  // accepted as a synonym (grid=4x4 means preset=paper-4x4).
  let preset = 'paper-3x3';
  const gridToPreset = Object.fromEntries(Object.entries(PRESETS).map(([p, v]) => [v.grid, p]));
  if (params.has('preset')) {
    const r = parseField('preset', params.get('preset'));
    if ('error' in r) warnings.push(`URL value preset=${params.get('preset')} ${r.error}; using ${preset}`);
    else preset = r.value;
  }
  // `grid` alone names a paper layout when it is one (grid=4x4 means
  // preset=paper-4x4); any other RxC is a custom table on the preset's settings.
  if (params.has('grid') && !params.has('preset') && gridToPreset[params.get('grid')]) preset = gridToPreset[params.get('grid')];

  const state = defaultsFor(preset);
  for (const [key, raw] of params) {
    if (key === 'preset') continue;
    const name = byUrl[key];
    if (!name) {
      warnings.push(`URL key ${key} is not recognised; ignored`);
      continue;
    }
    const r = parseField(name, raw);
    if ('error' in r) warnings.push(`URL value ${key}=${raw} ${r.error}; using ${formatField(name, state[name]) || 'none'}`);
    else state[name] = r.value;
  }
  // A grid other than the preset's starts empty unless the link names objects
  // (as the CLI's --preset P --grid RxC does); objects off the grid are dropped.
  if (state.grid !== defaultsFor(preset).grid && !params.has('objects')) state.objects = [];
  const { rows, cols } = gridDims(state.grid);
  const off = state.objects.filter((g) => g >= rows * cols);
  if (off.length) {
    warnings.push(`URL value objects=${params.get('objects')} has cells outside the ${state.grid} grid; dropped ${off.join(',')}`);
    state.objects = state.objects.filter((g) => g < rows * cols);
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
  parts.push(`preset=${enc(state.preset)}`, `grid=${enc(state.grid)}`);
  // Objects go in whenever the layout is not the preset's own (a custom grid
  // always states them, `none` included, so the link is unambiguous).
  if (state.grid !== defaults.grid || formatField('objects', state.objects) !== formatField('objects', defaults.objects)) {
    parts.push(`objects=${enc(formatField('objects', state.objects))}`);
  }
  for (const [name, spec] of Object.entries(FIELDS)) {
    if (name === 'preset' || name === 'grid' || name === 'objects') continue;
    const text = formatField(name, state[name]);
    if (spec.always || text !== formatField(name, defaults[name])) {
      if (spec.type === 'bool' && !state[name]) continue;
      parts.push(`${spec.url}=${enc(text)}`);
    }
  }
  return parts.join('&');
}

/**
 * The Rust config object for the state (snake_case keys, as default_config).
 * @param {Record<string, any>} state
 */
export function toConfig(state) {
  const base = presetDefaults[state.preset];
  const config = {};
  for (const key of Object.keys(base)) config[key] = key in state ? state[key] : base[key];
  config.preset = state.preset;
  return config;
}

/**
 * Apply a preset: every config field takes the preset's value, except the
 * user's s and seed, which are the things one compares across grids.
 * @param {Record<string, any>} state mutated in place
 * @param {string} preset
 */
export function applyPreset(state, preset) {
  const keep = { scale: state.scale, seed: state.seed, pace: state.pace, speed: state.speed, classroom: state.classroom, distance_view: state.distance_view };
  Object.assign(state, defaultsFor(preset), keep);
}
