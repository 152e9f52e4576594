// The lab without a network: after the first visit the page, its modules, the wasm core and
// the lessons come from the copy the service worker keeps; it trains offline and exports
// exactly what `qsd train` prints; a new build is picked up after one reload once back online.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cp, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launch, waitForStatus } from './harness.mjs';
import { startServer, WEB_ROOT } from './server.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** Open `url` and wait until the service worker controls the page and the engine is ready. */
async function openControlled(page, url) {
  await page.goto(url);
  await page.waitForFunction(() => navigator.serviceWorker?.controller !== null && window.qsdLab?.engineReady === true, null, { timeout: 30_000 });
}

test('offline after the first visit: it loads, trains, opens a lesson and exports the CLI’s JSON', async () => {
  const bin = process.env.QSD_BIN;
  assert.ok(bin, 'QSD_BIN is not set: point it at the release qsd binary');
  const page = await env.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await openControlled(page, `${env.url}#runs=30&scale=0.1`);
  await env.context.setOffline(true);
  try {
    await page.reload();
    await page.waitForFunction(() => window.qsdLab?.engineReady === true, null, { timeout: 30_000 });
    assert.equal(await page.locator('#offline-note').isVisible(), true, 'the page says it is offline');
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await waitForStatus(page, 'Finished');
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Export JSON', exact: true }).click(),
    ]);
    const text = await readFile(await download.path(), 'utf8');
    const cli = execFileSync(bin, ['train', '--runs', '30', '--scale', '0.1', '--format', 'json'], { encoding: 'utf8' });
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
    const build = join(root, 'pkg', 'build.js');
    await writeFile(build, (await readFile(build, 'utf8')).replace(/QSD_BUILD = "[^"]*"/, 'QSD_BUILD = "new-build"'));
    await page.reload();
    await page.waitForFunction(() => document.title.startsWith('New build: '), null, { timeout: 30_000 });
    assert.notEqual(before, await page.evaluate(() => document.title));
    const caches = await page.evaluate(async () => (await window.caches.keys()).filter((k) => k.startsWith('qsd-lab-')));
    assert.deepEqual(caches, ['qsd-lab-new-build'], 'the old copy is gone');
  } finally {
    await page.close();
    await server.close();
    await rm(root, { recursive: true, force: true });
  }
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
