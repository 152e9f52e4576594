// A page that heals itself (issue 20, defects 4 and 5): a corrupted saved record is dropped
// with a note in the status, cleared so it is never retried, and Train still works (also
// under random JSON in every field of the record); a tab opened by window.open (which copies
// sessionStorage) gets an id of its own, so two tabs never share a record.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { generator, launch, openLab, statusText, waitEngineReady, waitForStatus } from './harness.mjs';

const SMALL = 'runs=5&episodes=20&max-steps=20&scale=0.05&scales=0,0.1';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

/** This tab's saved record (IndexedDB qsd-lab/tabs under its id), or null. */
const readRecord = (page) => page.evaluate(async () => {
  const id = await window.qsdLab.tabId();
  const db = await new Promise((ok, ko) => { const r = indexedDB.open('qsd-lab', 1); r.onsuccess = () => ok(r.result); r.onerror = () => ko(r.error); });
  const value = await new Promise((ok, ko) => { const r = db.transaction('tabs').objectStore('tabs').get(id); r.onsuccess = () => ok(r.result ?? null); r.onerror = () => ko(r.error); });
  db.close();
  return value;
});

/** Replace this tab's saved record. */
const writeRecord = (page, record) => page.evaluate(async (rec) => {
  const id = await window.qsdLab.tabId();
  const db = await new Promise((ok, ko) => { const r = indexedDB.open('qsd-lab', 1); r.onsuccess = () => ok(r.result); r.onerror = () => ko(r.error); });
  await new Promise((ok, ko) => { const tx = db.transaction('tabs', 'readwrite'); tx.objectStore('tabs').put(rec, id); tx.oncomplete = ok; tx.onerror = () => ko(tx.error); });
  db.close();
}, record);

/** Reload and wait until the page has read the link and its record. */
async function reload(page) {
  await page.reload();
  await waitEngineReady(page);
  await page.evaluate(() => window.qsdLab.settled());
}

async function trainWorks(page, what) {
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished').catch(async () => assert.fail(`${what}: Train did not finish; status: ${await statusText(page)}`));
}

/** A page with a real record: a finished result, one kept curve and a sweep. */
async function pageWithRecord() {
  const lab = await openLab(env, SMALL);
  await lab.page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(lab.page, 'Finished');
  await lab.page.getByRole('button', { name: 'Keep', exact: true }).click();
  await lab.page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(lab.page, 'Sweep finished');
  await lab.page.waitForFunction(async () => {
    const id = await window.qsdLab.tabId();
    const db = await new Promise((ok) => { const r = indexedDB.open('qsd-lab', 1); r.onsuccess = () => ok(r.result); });
    const v = await new Promise((ok) => { const r = db.transaction('tabs').objectStore('tabs').get(id); r.onsuccess = () => ok(r.result); });
    db.close();
    return Boolean(v?.sweep && v.result && v.kept?.length === 1);
  });
  return { ...lab, good: await readRecord(lab.page) };
}

test('a corrupted saved record (bad result.json, bad sweep.json, a result without config, kept not an array) is dropped with a note, cleared, and Train works', async () => {
  const { page, errors, good } = await pageWithRecord();
  const cases = [
    { what: 'a bad result.json', record: { ...good, result: { ...good.result, json: '{"curves": [1, 2' } }, part: /the result: its result\.json is not valid JSON/, kept: /the last sweep/ },
    { what: 'a bad sweep.json', record: { ...good, sweep: { json: 'not json' } }, part: /the sweep: its sweep\.json is not valid JSON/, kept: /the result of Q-SD, s = 0\.05/ },
    { what: 'a result without config', record: { ...good, result: { json: good.result.json } }, part: /the result: it has no config/, kept: /1 kept curve/ },
    { what: 'a result whose config the core refuses', record: { ...good, result: { ...good.result, config: { ...good.result.config, alpha: 7 } } }, part: /the result: its config: .*alpha/, kept: /the last sweep/ },
    { what: 'kept not an array', record: { ...good, kept: { 0: good.kept[0] } }, part: /the kept curves: they are not a list/, kept: /the result of Q-SD/ },
  ];
  for (const c of cases) {
    await writeRecord(page, c.record);
    await reload(page);
    const status = await statusText(page);
    assert.match(status, /A saved result could not be restored \(.*\) and was cleared\./, `${c.what}: ${status}`);
    assert.match(status, c.part, c.what);
    assert.match(status, c.kept, `${c.what}: the good parts are restored`);
    // Cleared: the next reload restores what held and says nothing of the bad part.
    await reload(page);
    assert.doesNotMatch(await statusText(page), /could not be restored/, `${c.what}: never retried`);
    await trainWorks(page, c.what);
    assert.deepEqual(errors, [], c.what);
  }
  await page.close();
});

/** A random JSON value (depth-limited), sometimes the JSON text of one. */
function randomJson(random, depth = 0) {
  const pick = (list) => list[Math.floor(random() * list.length)];
  const kind = depth > 2 ? pick(['null', 'bool', 'number', 'string']) : pick(['null', 'bool', 'number', 'string', 'text', 'array', 'object']);
  switch (kind) {
    case 'null': return null;
    case 'bool': return random() < 0.5;
    case 'number': return pick([0, -1, 2.5, 1e300, -0, 4294967295, 7]);
    case 'string': return pick(['', 'x', '{', '[]', '{}', 'null', '<b>x</b>', '\u001b[2J']);
    case 'text': return JSON.stringify(randomJson(random, depth + 1)) ?? 'null';
    case 'array': return Array.from({ length: Math.floor(random() * 4) }, () => randomJson(random, depth + 1));
    default: {
      const keys = ['curves', 'json', 'config', 'reward', 'results', 'scale', 'table', 'label', 'key', 'color', 'length', '__proto__'];
      return Object.fromEntries(Array.from({ length: Math.floor(random() * 4) }, () => [pick(keys), randomJson(random, depth + 1)]));
    }
  }
}

/** `record` with the value at `path` ('' is the whole record) replaced. */
function withValue(record, path, value) {
  if (path === '') return value;
  const copy = structuredClone(record);
  const keys = path.split('.');
  let at = copy;
  for (const k of keys.slice(0, -1)) {
    if (typeof at[k] !== 'object' || at[k] === null) at[k] = {};
    at = at[k];
  }
  at[keys.at(-1)] = value;
  return copy;
}

test('fuzz: random JSON in each field of the saved record, then a reload: no page error, Train works', async () => {
  const random = generator(20261218);
  const { page, errors, good } = await pageWithRecord();
  page.on('dialog', (d) => d.dismiss());
  const paths = ['', 'result', 'result.json', 'result.config', 'result.config.scale', 'kept', 'kept.0', 'kept.0.curves',
    'kept.0.curves.reward', 'kept.0.stderr', 'kept.0.json', 'keptTotal', 'sweep', 'sweep.json', 'savedAt'];
  for (let i = 0; i < 24; i++) {
    const path = paths[i % paths.length];
    const value = randomJson(random);
    const what = `${path || 'the record'} = ${JSON.stringify(value)?.slice(0, 120)}`;
    await writeRecord(page, withValue(good, path, value));
    await reload(page);
    assert.deepEqual(errors, [], what);
    assert.equal(await page.evaluate(() => window.qsdLab.run.status === 'running'), false, what);
    await trainWorks(page, what);
    assert.deepEqual(errors, [], what);
  }
  await page.close();
});

test('two tabs share one record no more: a tab opened by window.open (sessionStorage copied) takes an id of its own', async () => {
  const a = await openLab(env, SMALL);
  await a.page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(a.page, 'Finished');
  await a.page.waitForFunction(async () => Boolean(await (async () => {
    const id = await window.qsdLab.tabId();
    const db = await new Promise((ok) => { const r = indexedDB.open('qsd-lab', 1); r.onsuccess = () => ok(r.result); });
    const v = await new Promise((ok) => { const r = db.transaction('tabs').objectStore('tabs').get(id); r.onsuccess = () => ok(r.result); });
    db.close();
    return v?.result;
  })()));
  const idA = await a.page.evaluate(() => window.qsdLab.tabId());
  const [b] = await Promise.all([
    env.context.waitForEvent('page'),
    a.page.evaluate((hash) => { window.open(`${location.pathname}#${hash}`); }, 'runs=5&episodes=20&max-steps=20&scale=0.3'),
  ]);
  const bErrors = [];
  b.on('pageerror', (e) => bErrors.push(e.message));
  await waitEngineReady(b);
  await b.evaluate(() => window.qsdLab.settled());
  const idB = await b.evaluate(() => window.qsdLab.tabId());
  assert.notEqual(idB, idA, 'the opened tab has its own id');
  assert.equal(await b.evaluate(() => sessionStorage.getItem('qsd-lab-tab')), idB, 'and keeps it for its reloads');
  assert.equal(await b.evaluate(() => window.qsdLab.lastResultJson), null, 'it does not show tab A’s result');
  assert.doesNotMatch(await statusText(b), /Restored/);

  // B trains s = 0.30 and reloads: each tab keeps its own record.
  await b.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(b, 'Finished');
  await reload(b);
  assert.equal(await b.evaluate(() => window.qsdLab.tabId()), idB, 'a reload keeps the id');
  assert.match(await statusText(b), /Restored from before the reload: the result of Q-SD, s = 0\.30/);
  await reload(a.page);
  assert.equal(await a.page.evaluate(() => window.qsdLab.tabId()), idA);
  assert.match(await statusText(a.page), /Restored from before the reload: the result of Q-SD, s = 0\.05/);
  assert.deepEqual([...a.errors, ...bErrors], []);
  await b.close();
  await a.page.close();
});

test('a module that fails to load once (online) is loaded by one reload the page makes itself; one that always fails shows the banner after that one reload, no loop', async () => {
  for (const failures of [1, Infinity]) {
    // A browser of its own: its first visit is not yet served by the offline copy, so the
    // test's route sees the page's module requests.
    const own = await launch();
    try {
      const page = await own.context.newPage();
      let asked = 0;
      await page.route('**/js/app/offline.js', (route) => (++asked <= failures ? route.abort('connectionreset') : route.continue()));
      await page.goto(`${own.url}#${SMALL}`);
      if (failures === 1) {
        await waitEngineReady(page);
        assert.equal(asked, 2, 'the module was asked for twice: the failure and the reload');
        assert.equal(await page.evaluate(() => sessionStorage.getItem('qsd-boot-retried')), null, 'the retry mark is cleared once the modules load');
        await trainWorks(page, 'after the one reload');
      } else {
        await page.waitForFunction(() => document.getElementById('status')?.textContent === 'The lab could not start.');
        assert.match(await page.locator('#engine-error-text').textContent(), /could not be loaded from this server/);
        assert.equal(asked, 2, 'one reload, then the banner');
        assert.notEqual(await page.evaluate(() => sessionStorage.getItem('qsd-boot-retried')), null, 'the mark stays: a reload by hand shows the banner at once');
      }
    } finally {
      await own.close();
    }
  }
});
