// The page's shape, held as a test (STYLE.md: "panels never call each other"): a module
// reaches another controller only through an action (web/js/app/actions.js). Outside the
// wiring (main.js, actions.js, derived-views.js, lab-hook.js), what a module may use of `app`
// is the session, the store, the views, the engine, the actions, and the questions the
// validation and the core answer. The painters in web/js/views/ know nothing of `app`.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const JS = resolve(dirname(fileURLToPath(import.meta.url)), '../../web/js');
const WIRING = new Set(['main.js', 'app/actions.js', 'app/derived-views.js', 'app/lab-hook.js']);
/** What of `app` a controller, a panel or a view may touch, and of these only the methods listed. */
const ALLOWED = {
  session: null, store: null, views: null, engine: null, actions: null, workerUrl: null,
  core: ['resolve', 'planSweep', 'check'],
  validation: ['configProblem', 'canStart', 'confirmLongRun', 'refuse'],
};

/** Every page module (the worker's folder, engine/, never sees `app`), by its path under web/js. */
function pageModules() {
  const out = [];
  const walk = (dir) => {
    for (const e of readdirSync(dir, { withFileTypes: true })) {
      const p = join(dir, e.name);
      if (e.isDirectory()) walk(p);
      else if (e.name.endsWith('.js')) out.push(relative(JS, p));
    }
  };
  walk(JS);
  return out.filter((f) => !f.startsWith('engine/'));
}

/** The code without its comments (a comment may name a controller). */
const code = (text) => text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`])\/\/.*$/gm, '$1');

test('controllers never call each other: only actions, the engine, the store and the views', () => {
  const modules = pageModules();
  assert.ok(modules.length > 40, `found ${modules.length} page modules`);
  const breaches = [];
  let actionCalls = 0;
  for (const file of modules) {
    if (WIRING.has(file)) continue;
    const text = code(readFileSync(join(JS, file), 'utf8'));
    for (const m of text.matchAll(/\bapp\.([A-Za-z_$]+)(?:\.([A-Za-z_$]+))?/g)) {
      const [, name, method] = m;
      if (name === 'actions') actionCalls += 1;
      if (!(name in ALLOWED)) breaches.push(`${file}: app.${name}${method ? `.${method}` : ''}`);
      else if (ALLOWED[name] && method && !ALLOWED[name].includes(method)) breaches.push(`${file}: app.${name}.${method}`);
    }
    // A controller taken out of `app` by name would slip past the check above.
    for (const m of text.matchAll(/const\s*\{([^}]*)\}\s*=\s*app\b/g)) {
      for (const name of m[1].split(',').map((s) => s.split(':')[0].trim()).filter(Boolean)) {
        if (!(name in ALLOWED)) breaches.push(`${file}: const { ${name} } = app`);
      }
    }
  }
  assert.deepEqual(breaches, [], 'a module reaches another controller without an action');
  assert.ok(actionCalls > 20, `the panels ask for actions (${actionCalls} uses of app.actions)`);
});

test('the painters know nothing of the page: views/ never touches app or a panel', () => {
  const views = pageModules().filter((f) => f.startsWith('views/'));
  assert.ok(views.length > 10, `found ${views.length} views`);
  for (const file of views) {
    const text = code(readFileSync(join(JS, file), 'utf8'));
    assert.doesNotMatch(text, /\bapp\./, `${file} reaches into app`);
    assert.doesNotMatch(text, /from '\.\.\/panels\//, `${file} imports a panel`);
  }
});

test('every action the panels ask for exists in actions.js', () => {
  const actions = code(readFileSync(join(JS, 'app/actions.js'), 'utf8'));
  const defined = new Set([...actions.matchAll(/^ {4}(?:async\s+)?([a-zA-Z]+)(?:\(|:)/gm)].map((m) => m[1]));
  assert.ok(defined.size > 15, `actions.js defines ${defined.size} actions`);
  for (const file of pageModules()) {
    const text = code(readFileSync(join(JS, file), 'utf8'));
    // `app.actions.x(`, and `actions.x(` where a module took `actions` out of `app`.
    const asked = /const\s*\{[^}]*\bactions\b[^}]*\}\s*=\s*app\b/.test(text) ? /\b(?:app\.)?actions\.([A-Za-z]+)\(/g : /\bapp\.actions\.([A-Za-z]+)\(/g;
    for (const m of text.matchAll(asked)) {
      assert.ok(defined.has(m[1]), `${file}: actions.${m[1]} is not an action`);
    }
  }
});
