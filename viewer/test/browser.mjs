// Shared helpers of the real-browser tests: Debian's chromium driven by playwright-core,
// headless, software WebGL (SwiftShader), a fresh profile, no network, and none of the flags
// that relax file access: a page is opened by its file:// URL as a user's double-click would.
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

export const CHROMIUM = process.env.MESHBENCH_CHROMIUM || '/usr/bin/chromium';

// Why the browser tests cannot run here, or null when they can.
export function missing() {
  if (!fs.existsSync(CHROMIUM)) return `no chromium at ${CHROMIUM} (apt-get install chromium)`;
  return null;
}

export async function launch() {
  // Software WebGL (SwiftShader) and nothing else, as on a user's machine without a GPU: there
  // Chromium composites the page on the CPU. Forcing GPU compositing onto SwiftShader as well
  // (`--use-angle=swiftshader --ignore-gpu-blocklist`) made a frame about 1.5 times as long.
  const args = ['--enable-unsafe-swiftshader'];
  // Chromium refuses to start its sandbox as root (CI containers run as root).
  if (process.getuid && process.getuid() === 0) args.push('--no-sandbox');
  // launch() gives every browser a fresh temporary profile
  return chromium.launch({ executablePath: CHROMIUM, headless: true, args });
}

// Open `file` by file:// URL with the network cut; returns the page and the lists of console
// errors and of requests that tried to leave the file system.
// `hash` ('#views') opens the page at that anchor: views are drawn when on screen.
export async function open(browser, file, viewport = { width: 1400, height: 1000 }, hash = '') {
  const context = await browser.newContext({ viewport, offline: true });
  const page = await context.newPage();
  const errors = [];
  const outside = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('blob:')) return route.continue();
    outside.push(url);
    return route.abort();
  });
  const t0 = Date.now();
  await page.goto(pathToFileURL(path.resolve(file)).href + hash, { waitUntil: 'load' });
  await page.waitForFunction(
    () => {
      const s = window.__meshbench;
      if (!s) return false;
      if (s.errors.length) return true;
      const scenes = document.querySelectorAll('.mb-scene');
      return scenes.length > 0 && Array.from(scenes).every((e) => e.dataset.ready === 'true') && s.firstDrawMs !== null;
    },
    null,
    { timeout: 60_000, polling: 50 },
  );
  const loadMs = Date.now() - t0;
  return { context, page, errors, outside, loadMs };
}

// Per visible view of scene `s` (scrolled into the window and drawn): the mean and variance of
// its cell's luminance and a coarse 16 × 16 thumbnail, read from the page's WebGL canvas right
// after the draw (the canvas is fixed over the views on screen, at `page.rect`; each view is
// drawn in its cell's rectangle).
export async function cellStats(page, s = 0) {
  return page.evaluate(async (si) => {
    const state = window.__meshbench;
    const scene = state.scenes[si];
    scene.stage.scrollIntoView({ block: 'center' });
    state.page.pending = false;
    state.page.draw();
    const src = state.page.canvas;
    const box = state.page.rect;
    const ratio = src.width / box.width;
    const out = [];
    for (const v of scene.views) {
      if (!v.visible) continue;
      const b = v.cell.getBoundingClientRect();
      const top = Math.max(b.top, 0);
      const bottom = Math.min(b.bottom, state.page.height);
      const w = Math.max(1, Math.floor(b.width * ratio));
      const h = Math.max(1, Math.floor((bottom - top) * ratio));
      const tmp = document.createElement('canvas');
      tmp.width = w;
      tmp.height = h;
      const g = tmp.getContext('2d', { willReadFrequently: true });
      g.drawImage(src, (b.left - box.left) * ratio, (top - box.top) * ratio, w, h, 0, 0, w, h);
      const px = g.getImageData(0, 0, w, h).data;
      let sum = 0;
      let sq = 0;
      const thumb = new Array(256).fill(0);
      const cnt = new Array(256).fill(0);
      for (let y = 0; y < h; y++) {
        for (let x = 0; x < w; x++) {
          const k = (y * w + x) * 4;
          const l = 0.299 * px[k] + 0.587 * px[k + 1] + 0.114 * px[k + 2];
          sum += l;
          sq += l * l;
          const t = Math.floor((y * 16) / h) * 16 + Math.floor((x * 16) / w);
          thumb[t] += px[k] + 3 * px[k + 1] + 7 * px[k + 2];
          cnt[t] += 1;
        }
      }
      const n = w * h;
      const mean = sum / n;
      out.push({
        method: v.meta.name,
        mean,
        variance: sq / n - mean * mean,
        thumb: thumb.map((t, i) => t / Math.max(cnt[i], 1)),
      });
    }
    return out;
  }, s);
}

// Mean absolute difference of two thumbnails.
export function thumbDiff(a, b) {
  let d = 0;
  for (let i = 0; i < a.length; i++) d += Math.abs(a[i] - b[i]);
  return d / a.length;
}

// Largest absolute difference of two thumbnails' cells.
export function thumbMaxDiff(a, b) {
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]));
  return d;
}

// Drag the mouse over the middle of the first visible view of scene `s` (an orbit).
export async function dragFirstView(page, s = 0, dx = 180, dy = 60) {
  const box = await page.evaluate((si) => {
    const scene = window.__meshbench.scenes[si];
    scene.stage.scrollIntoView({ block: 'center' });
    const r = scene.views.find((v) => v.visible).cell.getBoundingClientRect();
    return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
  }, s);
  await page.mouse.move(box.x, box.y);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + (dx * k) / 10, box.y + (dy * k) / 10);
  await page.mouse.up();
}

// The camera position of every view of scene `s`.
export async function cameras(page, s = 0) {
  return page.evaluate((si) => window.__meshbench.scenes[si].views.map((v) => v.camera.position.toArray()), s);
}

export function artefactDir() {
  const dir = process.env.MESHBENCH_BROWSER_OUT || path.resolve('..', 'target', 'browser-tests');
  fs.mkdirSync(dir, { recursive: true });
  return dir;
}

// The rows of a CSV file as objects (quoted fields with doubled quotes, as the harness writes).
export function readCsv(file) {
  const text = fs.readFileSync(file, 'utf8');
  const rows = [];
  let field = '';
  let row = [];
  let quoted = false;
  for (let i = 0; i < text.length; i++) {
    const ch = text[i];
    if (quoted) {
      if (ch === '"' && text[i + 1] === '"') { field += '"'; i++; }
      else if (ch === '"') quoted = false;
      else field += ch;
    } else if (ch === '"') quoted = true;
    else if (ch === ',') { row.push(field); field = ''; }
    else if (ch === '\n') { row.push(field); rows.push(row); row = []; field = ''; }
    else if (ch !== '\r') field += ch;
  }
  if (field !== '' || row.length) { row.push(field); rows.push(row); }
  const [head, ...body] = rows;
  return body.map((r) => Object.fromEntries(head.map((h, i) => [h, r[i] ?? ''])));
}
