// The lab without a network: on the first visit this service worker stores
// every file of the page (their list, each file's SHA-256 and a version come
// from the build, pkg/build.js), then serves them from that copy, so the page,
// its modules, the wasm core and the lessons work offline. A new build has a
// new version: it installs beside the old one, takes over at once, deletes the
// old copy, and the page reloads itself once, so old JavaScript never meets
// new wasm.
//
// The copy heals itself: every file is checked against its hash when it is
// stored and each time it is served. A damaged or missing one is fetched
// again from the network (and stored once it checks out); offline it is
// answered with a 503 whose text names the file and says to connect once,
// never with the damaged bytes.

importScripts('pkg/build.js'); // self.QSD_BUILD; self.QSD_FILES: path → SHA-256 (scripts/lib/build_manifest.py)

const CACHE = `qsd-lab-${self.QSD_BUILD}`;
const FILES = self.QSD_FILES;
const SCOPE = new URL('./', self.location.href);

/** Hex SHA-256 of a response's body (the response itself is left unread). */
async function sha256(response) {
  const digest = await crypto.subtle.digest('SHA-256', await response.clone().arrayBuffer());
  return Array.from(new Uint8Array(digest), (b) => b.toString(16).padStart(2, '0')).join('');
}

/** The manifest's name for a request (e.g. "pkg/qsd_bg.wasm"; "./" for the page, whatever its query), or null. */
function listedPath(request) {
  const url = new URL(request.url);
  if (url.origin !== SCOPE.origin || !url.pathname.startsWith(SCOPE.pathname)) return null;
  const path = url.pathname.slice(SCOPE.pathname.length) || './';
  return Object.hasOwn(FILES, path) ? path : null;
}

/** `path` from the network (past the HTTP cache), and whether it is this build's (its hash matches). */
async function fetchFresh(path) {
  const response = await fetch(new Request(new URL(path, SCOPE), { cache: 'reload' }));
  return { response, good: response.ok && (await sha256(response)) === FILES[path] };
}

self.addEventListener('install', (event) => {
  event.waitUntil((async () => {
    const cache = await caches.open(CACHE);
    // `cache: 'reload'` skips the browser's HTTP cache. A file that does not match the build's
    // hash (a server halfway through an update) fails the install: the old copy stays in use.
    await Promise.all(Object.keys(FILES).map(async (path) => {
      const { response, good } = await fetchFresh(path);
      if (!good) throw new Error(`the server's ${path} is not this build's`);
      await cache.put(new URL(path, SCOPE), response);
    }));
    await self.skipWaiting();
  })());
});

self.addEventListener('activate', (event) => {
  event.waitUntil((async () => {
    for (const name of await caches.keys()) if (name.startsWith('qsd-lab-') && name !== CACHE) await caches.delete(name);
    await self.clients.claim();
  })());
});

/** The stored copy of `path` if it is whole (its hash matches), else null; a cache that cannot be read counts as no copy. */
async function storedCopy(cache, key, path) {
  try {
    const stored = await cache.match(key);
    return stored && (await sha256(stored)) === FILES[path] ? stored : null;
  } catch {
    return null;
  }
}

/**
 * A listed file: the stored copy if it checks out, else the network's (stored again), else a 503
 * that says why. It never rejects: a rejected answer is a network error, and a module that gets
 * one fails the whole page ("The lab could not start."), so an unreadable cache falls back to the
 * network and a failed store is only a copy not repaired this time.
 */
async function serveListed(path) {
  const key = new URL(path, SCOPE);
  const cache = await caches.open(CACHE).catch(() => null);
  const stored = cache && (await storedCopy(cache, key, path));
  if (stored) return stored;
  try {
    const { response, good } = await fetchFresh(path);
    // Other bytes on the server are a newer build (the next update installs it): served, not stored.
    if (good && cache) await cache.put(key, response.clone()).catch(() => {});
    return response;
  } catch {
    return new Response(`The offline copy of the lab: ${path} is damaged or missing, and the network is unavailable. Connect once and reload: the copy repairs itself.`, {
      status: 503,
      headers: { 'Content-Type': 'text/plain; charset=utf-8', 'X-QSD-Offline': 'damaged' },
    });
  }
}

self.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET') return;
  const path = listedPath(request);
  if (path !== null) event.respondWith(serveListed(path));
});
