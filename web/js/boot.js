// The one classic script: if the page's modules cannot be loaded at all (a damaged offline copy
// while offline, a server without them), the page says so in its engine banner instead of
// "Loading…" for ever. A module that fails to load fires `error` on its <script> element,
// however deep in the import graph the failure was.

(() => {
  const main = document.querySelector('script[type="module"][src$="js/main.js"]');
  if (!main) return;
  main.addEventListener('error', () => {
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
