// One owner per fact (issue 21): each update rule's words — its menu label and what its target
// bootstraps from — are constants of its Rust file (crate/src/learn/rules/*.rs), and the page reads
// them through the core's schema (`RULES`, state.js). This holds the page to that: no page
// module repeats a rule's words, and none branches on a rule's name.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const RULES = join(ROOT, 'crate/src/learn/rules');
const JS = join(ROOT, 'web/js');

/** Every `const LABEL` / `const BOOTSTRAP_WORDS` string of the rules, with its file. */
function ruleWords() {
  const words = [];
  for (const file of readdirSync(RULES).filter((f) => f.endsWith('.rs'))) {
    const text = readFileSync(join(RULES, file), 'utf8');
    for (const m of text.matchAll(/const (LABEL|BOOTSTRAP_WORDS): &'static str = "((?:[^"\\]|\\.)*)";/g)) {
      words.push({ file, name: m[1], text: m[2].replace(/\\(.)/g, '$1') });
    }
  }
  return words;
}

function pageModules(dir = JS) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return pageModules(p);
    return e.name.endsWith('.js') ? [p] : [];
  });
}

/** The code without its comments (a comment may quote a rule). */
const code = (text) => text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`\\])\/\/.*$/gm, '$1');

test('the rules own their words: every rule file declares a label, and the defaults are in mod.rs', () => {
  const words = ruleWords();
  const labels = words.filter((w) => w.name === 'LABEL');
  assert.equal(labels.length, 6, `six rules with a label: ${labels.map((w) => w.file)}`);
  assert.ok(words.some((w) => w.file === 'mod.rs' && w.name === 'BOOTSTRAP_WORDS'), 'the default bootstrap words');
  assert.ok(words.filter((w) => w.name === 'BOOTSTRAP_WORDS').length >= 3, 'SARSA and Expected SARSA say their own');
});

test('no page module holds a copy of a rule’s words or branches on a rule’s name', () => {
  const words = ruleWords();
  const breaches = [];
  for (const path of pageModules()) {
    const text = code(readFileSync(path, 'utf8'));
    const where = path.slice(ROOT.length + 1);
    for (const w of words) if (text.includes(w.text)) breaches.push(`${where}: ${w.name} of ${w.file} (${w.text})`);
    for (const m of text.matchAll(/algorithm\s*[!=]==?\s*'([a-z-]+)'/g)) breaches.push(`${where}: compares the algorithm with '${m[1]}'`);
  }
  assert.deepEqual(breaches, []);
});

test('the check can fail: it finds a pasted bootstrap term', () => {
  const [w] = ruleWords().filter((x) => x.name === 'BOOTSTRAP_WORDS');
  assert.ok(code(`const BOOT = { sarsa: '${w.text}' };`).includes(w.text));
  assert.ok(!code(`// the rule's ${w.text}`).includes(w.text), 'comments are left out');
});
