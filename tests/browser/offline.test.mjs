// The lab without a network: after the first visit the page, its modules, the wasm core and
// the lessons come from the copy the service worker keeps; it trains offline and exports
// exactly what `qsd train` prints; a new build is picked up after one reload once back online.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cp, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { downloaded, launch, qsd, waitEngineReady, waitForStatus } from './harness.mjs';
import { startServer, WEB_ROOT } from './server.mjs';

const MANIFEST = join(WEB_ROOT, '..', 'scripts', 'lib', 'build_manifest.py');

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** Open `url` and wait until the service worker controls the page and the engine is ready. */
async function openControlled(page, url) {
  await page.goto(url);
  await page.waitForFunction(() => navigator.serviceWorker?.controller !== null && window.qsdLab?.engineReady === true, null, { timeout: 30_000 });
}

test('offline after the first visit: it loads, trains, opens a lesson and exports the CLI’s JSON', async () => {
  const page = await env.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await openControlled(page, `${env.url}#runs=30&scale=0.1`);
  await env.context.setOffline(true);
  try {
    await page.reload();
    await waitEngineReady(page, 30_000);
    assert.equal(await page.locator('#offline-note').isVisible(), true, 'the page says it is offline');
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
    const { text } = await downloaded(page, 'Export JSON');
    const cli = qsd(['train', '--runs', '30', '--scale', '0.1', '--format', 'json']);
    assert.equal(text.trimEnd(), cli.trimEnd());
    // A sweep's pool workers load the core from the copy too.
    await page.getByLabel('Scales', { exact: true }).fill('0,0.2');
    await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
    await waitForStatus(page, 'Sweep finished');
    // A lesson file comes from the copy too.
    await page.evaluate(() => { location.hash = 'lesson=what-does-s-do'; });
    await page.getByRole('region', { name: /What does s do\?/ }).waitFor();
  } finally {
    await env.context.setOffline(false);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('a new build is picked up after one reload once back online', async () => {
  const root = await mkdtemp(join(tmpdir(), 'qsd-build-'));
  await cp(WEB_ROOT, root, { recursive: true });
  const server = await startServer({ root });
  const page = await env.context.newPage();
  try {
    await openControlled(page, `${server.url}#runs=10`);
    const before = await page.evaluate(() => document.title);
    // A "new build": another page title and another version in pkg/build.js.
    const index = join(root, 'index.html');
    await writeFile(index, (await readFile(index, 'utf8')).replace('<title>', '<title>New build: '));
    const oldBuild = await page.evaluate(async () => (await window.caches.keys()).find((k) => k.startsWith('qsd-lab-')));
    // The build's manifest, written again as a build writes it: a new version, the new file's hash.
    execFileSync('python3', [MANIFEST, root]);
    const version = /QSD_BUILD = "([^"]*)"/.exec(await readFile(join(root, 'pkg', 'build.js'), 'utf8'))[1];
    assert.notEqual(`qsd-lab-${version}`, oldBuild);
    await page.reload();
    await page.waitForFunction(() => document.title.startsWith('New build: '), null, { timeout: 30_000 });
    assert.notEqual(before, await page.evaluate(() => document.title));
    await page.waitForFunction((name) => window.caches.keys().then((keys) => keys.filter((k) => k.startsWith('qsd-lab-')).join() === name), `qsd-lab-${version}`)
      .catch(() => {});
    const caches = await page.evaluate(async () => (await window.caches.keys()).filter((k) => k.startsWith('qsd-lab-')));
    assert.deepEqual(caches, [`qsd-lab-${version}`], 'the old copy is gone');
  } finally {
    await page.close();
    await server.close();
    await rm(root, { recursive: true, force: true });
  }
});

/** The copy's name, and a file of it replaced by other bytes (`bad`) or removed (`bad` null). */
async function damage(page, path, bad) {
  return page.evaluate(async ([file, bytes]) => {
    const name = (await caches.keys()).find((k) => k.startsWith('qsd-lab-'));
    const cache = await caches.open(name);
    const url = new URL(file, location.href);
    if (bytes === null) await cache.delete(url);
    else await cache.put(url, new Response(bytes, { headers: { 'Content-Type': 'application/wasm' } }));
    return name;
  }, [path, bad]);
}

/** SHA-256 (hex) of the copy's `path`, or null when it has none. */
const storedHash = (page, name, path) => page.evaluate(async ([cacheName, file]) => {
  const hit = await (await caches.open(cacheName)).match(new URL(file, location.href));
  if (!hit) return null;
  const digest = await crypto.subtle.digest('SHA-256', await hit.arrayBuffer());
  return Array.from(new Uint8Array(digest), (b) => b.toString(16).padStart(2, '0')).join('');
}, [name, path]);

test('the offline copy repairs itself online: a damaged wasm and a deleted module are fetched again and stored', async () => {
  const page = await env.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await openControlled(page, `${env.url}#runs=10`);
  const want = JSON.parse(/QSD_FILES = (\{[\s\S]*\});/.exec(await readFile(join(WEB_ROOT, 'pkg', 'build.js'), 'utf8'))[1]);
  const name = await damage(page, 'pkg/qsd_bg.wasm', 'not a wasm module');
  await damage(page, 'js/app/labels.js', null);
  await page.reload();
  await waitEngineReady(page, 30_000);
  assert.equal(await storedHash(page, name, 'pkg/qsd_bg.wasm'), want['pkg/qsd_bg.wasm'], 'the wasm is stored again, whole');
  assert.equal(await storedHash(page, name, 'js/app/labels.js'), want['js/app/labels.js'], 'the deleted module is stored again');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  assert.deepEqual(errors, []);
  await page.close();
});

test('offline, a damaged copy says what to do: a damaged wasm in the engine banner, a damaged module instead of Loading for ever', async () => {
  const page = await env.context.newPage();
  await openControlled(page, `${env.url}#runs=10`);
  await damage(page, 'pkg/qsd_bg.wasm', 'not a wasm module');
  await env.context.setOffline(true);
  try {
    await page.reload();
    await page.locator('#engine-error-text').filter({ hasText: /offline.*damaged or incomplete.*repairs itself/ }).waitFor({ timeout: 60_000 });
    assert.match(await page.locator('#engine-error-text').textContent(), /could not be loaded/);
    // A module of the page damaged too: its banner, not "Loading the training engine…" for ever.
    await damage(page, 'js/app/labels.js', 'export const = ;');
    await page.reload();
    await page.locator('#engine-error-text').filter({ hasText: /offline.*damaged or incomplete/ }).waitFor({ timeout: 30_000 });
    assert.equal(await page.locator('#status').textContent(), 'The lab could not start.');
  } finally {
    await env.context.setOffline(false);
  }
  // Online again: the next reload repairs both.
  await page.reload();
  await waitEngineReady(page, 30_000);
  await page.close();
});

test('scripts/serve.sh --bundle writes a copy that runs from any static server', async () => {
  const dir = join(await mkdtemp(join(tmpdir(), 'qsd-bundle-')), 'lab');
  execFileSync('bash', [join(WEB_ROOT, '..', 'scripts', 'serve.sh'), '--bundle', dir], { stdio: ['ignore', 'ignore', 'pipe'] });
  const server = await startServer({ root: dir });
  const page = await env.context.newPage();
  try {
    await openControlled(page, `${server.url}#runs=10`);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
  } finally {
    await page.close();
    await server.close();
    await rm(dir, { recursive: true, force: true });
  }
});
