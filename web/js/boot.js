// The one classic script: if the page's modules cannot be loaded at all (a damaged offline copy
// while offline, a server without them), the page says so in its engine banner instead of
// "Loading…" for ever. A module that fails to load fires `error` on its <script> element,
// however deep in the import graph the failure was.
//
// Online, a failure may be passing (a busy machine, a file fetched while the server was being
// updated): the page then reloads itself once, and shows the banner only if that load fails too.
// The mark of that one retry lives in this tab's sessionStorage until the modules load.

(() => {
  const main = document.querySelector('script[type="module"][src$="js/main.js"]');
  if (!main) return;
  const RETRIED = 'qsd-boot-retried';
  // Without storage the page never retries: a reload loop is worse than the banner.
  const retried = () => {
    try { return sessionStorage.getItem(RETRIED) !== null; } catch { return true; }
  };
  /** Marks the one retry; false when it cannot be marked. */
  const markRetry = () => {
    try { sessionStorage.setItem(RETRIED, '1'); return true; } catch { return false; }
  };
  main.addEventListener('load', () => {
    try { sessionStorage.removeItem(RETRIED); } catch { /* nothing was marked */ }
  });
  main.addEventListener('error', () => {
    if (navigator.onLine && !retried() && markRetry()) {
      console.warn('Q-SD Lab: the page’s scripts did not all load; reloading once.');
      location.reload();
      return;
    }
    const show = () => {
      const banner = document.getElementById('engine-error');
      const text = document.getElementById('engine-error-text');
      const status = document.getElementById('status');
      const why = navigator.onLine
        ? 'The page’s scripts could not be loaded from this server. Reload; if it happens again, build and serve the page with scripts/serve.sh.'
        : 'You are offline, and this device’s copy of the lab is damaged or incomplete. Connect to the network once and reload: the copy repairs itself.';
      if (text) text.textContent = why;
      if (banner) banner.hidden = false;
      if (status) status.textContent = 'The lab could not start.';
    };
    if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', show);
    else show();
  });
})();
