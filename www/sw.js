// Service worker: the site works offline after one visit. Network first, so that an online
// visit always gets the current build (the server's validators make that a 304 when nothing
// changed); the cache answers only when the network does not. The page posts the list of
// what it loaded (offline.js), which is cached at once, since the first visit's requests
// happen before this worker controls the page.
const CACHE = 'geophase-v1';

const sameOrigin = (url) => new URL(url, self.location.href).origin === self.location.origin;
const keyOf = (url) => {
  const u = new URL(url, self.location.href);
  u.hash = '';
  u.search = '';
  return u.href;
};

self.addEventListener('install', () => self.skipWaiting());

self.addEventListener('message', (e) => {
  const urls = (e.data?.cache ?? []).filter((u) => typeof u === 'string' && sameOrigin(u)).map(keyOf);
  if (!urls.length) return;
  e.waitUntil(caches.open(CACHE).then(async (cache) => {
    await Promise.all([...new Set(urls)].map(async (u) => {
      if (await cache.match(u)) return;
      const res = await fetch(u).catch(() => null);
      if (res?.ok) await cache.put(u, res);
    }));
    e.source?.postMessage({ cached: urls.length });
  }));
});

self.addEventListener('fetch', (e) => {
  const req = e.request;
  if (req.method !== 'GET' || !sameOrigin(req.url)) return;
  e.respondWith((async () => {
    try {
      const res = await fetch(req);
      if (res.ok) {
        const copy = res.clone();
        e.waitUntil(caches.open(CACHE).then((c) => c.put(keyOf(req.url), copy)));
      }
      return res;
    } catch (err) {
      const hit = await caches.match(keyOf(req.url));
      if (hit) return hit;
      throw err;
    }
  })());
});
