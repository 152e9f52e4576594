// The lab without a network: on the first visit this service worker stores
// every file of the page (its list and a version come from the build,
// pkg/build.js), then serves them from that copy, so the page, its modules,
// the wasm core and the lessons work offline. A new build has a new version:
// it installs beside the old one, takes over at once, deletes the old copy,
// and the page reloads itself once, so old JavaScript never meets new wasm.

importScripts('pkg/build.js'); // self.QSD_BUILD, self.QSD_FILES (written by scripts/lib/tools.sh)

const CACHE = `qsd-lab-${self.QSD_BUILD}`;

self.addEventListener('install', (event) => {
  event.waitUntil((async () => {
    const cache = await caches.open(CACHE);
    // `cache: 'reload'` skips the browser's HTTP cache: the copy is this build's files.
    await cache.addAll(self.QSD_FILES.map((f) => new Request(f, { cache: 'reload' })));
    await self.skipWaiting();
  })());
});

self.addEventListener('activate', (event) => {
  event.waitUntil((async () => {
    for (const name of await caches.keys()) if (name.startsWith('qsd-lab-') && name !== CACHE) await caches.delete(name);
    await self.clients.claim();
  })());
});

self.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith((async () => {
    const cache = await caches.open(CACHE);
    // The page itself whatever its query; everything else by its URL.
    const hit = await cache.match(request, { ignoreSearch: request.mode === 'navigate' });
    return hit ?? fetch(request);
  })());
});
