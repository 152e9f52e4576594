// The main thread never trains: the page's modules, followed from web/js/main.js through
// every static and dynamic import, never reach the wasm core (web/pkg/qsd.js); only the
// worker (web/js/engine/worker.js, started by URL) loads it. Deterministic, so it does not depend
// on how loaded the machine is (the long-task measurement is tests/browser/measure-responsive.mjs).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const WEB = resolve(dirname(fileURLToPath(import.meta.url)), '../../web');
const IMPORT = /\bimport\s*(?:[^'"]*?\bfrom\s*)?\(?\s*['"]([^'"]+)['"]/g;

/** Every module file main.js reaches, with what it imports. */
function graph(entry) {
  const seen = new Map();
  const visit = (file) => {
    if (seen.has(file)) return;
    const text = readFileSync(file, 'utf8');
    const deps = [...text.matchAll(IMPORT)].map((m) => m[1]).filter((s) => s.startsWith('.')).map((s) => join(dirname(file), s));
    seen.set(file, deps);
    deps.filter((d) => d.endsWith('.js') && !d.includes('/pkg/')).forEach(visit);
  };
  visit(entry);
  return seen;
}

test('no module of the page thread imports the wasm core; the worker does', () => {
  const modules = graph(join(WEB, 'js/main.js'));
  assert.ok(modules.size > 20, `main.js reaches ${modules.size} modules: the import scan found the page`);
  const core = join(WEB, 'pkg/qsd.js');
  for (const [file, deps] of modules) {
    assert.ok(!deps.includes(core), `${file} imports the wasm core on the main thread`);
    assert.ok(!file.endsWith('/worker.js'), `${file}: the worker's module is imported by the page`);
    // web/js/engine/ runs in workers only: the page starts it by URL, never imports it.
    assert.ok(!file.includes('/js/engine/'), `${file}: a worker's module is imported by the page`);
  }
  const worker = readFileSync(join(WEB, 'js/engine/worker.js'), 'utf8');
  assert.match(worker, /from '\.\.\/\.\.\/pkg\/qsd\.js'/, 'the worker imports the core');
  const engine = readFileSync(join(WEB, 'js/app/engine.js'), 'utf8');
  assert.match(engine, /new Worker\(/, 'the page starts the worker');
});
