// The lab offline: registers the service worker (web/sw.js) that keeps a copy
// of the page on this device after the first visit, reloads once when a new
// build has taken over (so the page never runs old JavaScript with new wasm),
// and says in the masthead when the network is gone.

const $ = (id) => document.getElementById(id);

/** Show or hide the "offline" note. */
function showNetwork() {
  $('offline-note').hidden = navigator.onLine;
}

/** Start the offline copy and the network note (a page opened from file:// has neither). */
export function startOffline() {
  window.addEventListener('online', showNetwork);
  window.addEventListener('offline', showNetwork);
  showNetwork();
  if (!('serviceWorker' in navigator) || !window.isSecureContext) return;
  const hadController = Boolean(navigator.serviceWorker.controller);
  let reloaded = false;
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    // A new build took over a page the old one served: reload once onto the new files.
    if (hadController && !reloaded) {
      reloaded = true;
      location.reload();
    }
  });
  // A server without the built core (web/pkg) cannot be copied: the page then simply stays online-only.
  navigator.serviceWorker.register(new URL('../../sw.js', import.meta.url)).catch(() => {});
}
