// report.html of a small eval run and a `meshbench view` page in headless Chromium: no console
// errors and no request off the file system; every 3D view drawn (pixel variance) and changed
// by a camera move; linked cameras; colour modes change the pixels; the page's triangle counts
// are the CSV's; time to first 3D view and orbit frame rate measured; screenshots kept.
//
// Inputs (set by scripts/browser-tests.sh): MESHBENCH_BIN (the meshbench binary) and either
// MESHBENCH_REPORT_DIR (an eval's output folder) or nothing (the test runs a quick eval).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {
  missing, launch, open, cellStats, thumbDiff, thumbMaxDiff, dragFirstView, cameras, artefactDir, readCsv,
} from './browser.mjs';

const why = missing() || (process.env.MESHBENCH_BIN ? null : 'MESHBENCH_BIN is not set (run scripts/browser-tests.sh)');
if (why) console.log(`SKIP browser tests: ${why}`);

const out = artefactDir();
let browser;
const metrics = {};

before(async () => {
  if (why) return;
  browser = await launch();
});
after(async () => {
  if (browser) await browser.close();
  if (Object.keys(metrics).length) {
    fs.writeFileSync(path.join(out, 'metrics.json'), JSON.stringify(metrics, null, 2));
    console.log('browser metrics:', JSON.stringify(metrics));
  }
});

let evalOut = null;
function evalDir() {
  if (process.env.MESHBENCH_REPORT_DIR) return process.env.MESHBENCH_REPORT_DIR;
  if (evalOut) return evalOut;
  const dir = path.join(out, 'eval');
  fs.rmSync(dir, { recursive: true, force: true });
  execFileSync(process.env.MESHBENCH_BIN, [
    'eval', process.env.MESHBENCH_EVAL_DATASET || 'thermogauss', '--quick', '--out', dir,
    '--skip', 'single-thread,ablation,scaling,incremental',
  ], { stdio: ['ignore', 'inherit', 'inherit'] });
  evalOut = dir;
  return dir;
}

// Bytes of a page and of what it loads or links beside it: the local files of its src and
// href attributes and the views' links to full-mesh pages, each counted once.
function pageBytes(file) {
  const html = fs.readFileSync(file, 'utf8');
  const seen = new Set();
  let total = fs.statSync(file).size;
  for (const m of html.matchAll(/(?:\s(?:src|href)=|"full_href":)"([^"#?:]+)"/g)) {
    const target = path.resolve(path.dirname(file), decodeURIComponent(m[1]));
    if (seen.has(target) || !fs.existsSync(target) || !fs.statSync(target).isFile()) continue;
    seen.add(target);
    total += fs.statSync(target).size;
  }
  return total;
}

// The quick eval's report with everything it loads and links (the full-mesh pages) stays
// within this; the full evals' reports within the issue's 25 MB.
const QUICK_REPORT_BYTES = 25_000_000;

test('report.html of an eval run stays within its size budget', { skip: process.env.MESHBENCH_BIN ? false : 'MESHBENCH_BIN is not set' }, () => {
  const report = path.join(evalDir(), 'report.html');
  const bytes = pageBytes(report);
  metrics.report_with_assets_bytes = bytes;
  console.log(`report.html with what it loads and links: ${(bytes / 1e6).toFixed(1)} MB (budget ${QUICK_REPORT_BYTES / 1e6} MB)`);
  assert.ok(bytes <= QUICK_REPORT_BYTES, `report.html and its assets take ${bytes} bytes, over the ${QUICK_REPORT_BYTES}-byte budget`);
});

// Every view must be drawn: a flat image has a luminance variance near 0.
const MIN_VARIANCE = 25;
// A camera move or a colour change moves the 16 × 16 thumbnail by more than this on average
// (0–2805 scale) ...
const MIN_CHANGE = 3;
// ... or of its most changed thumbnail cell (the cells weigh r + 3 g + 7 b, 0 to 2805).
const MIN_CELL_CHANGE = 30;

async function checkViews(page, label) {
  const count = await page.evaluate(() => window.__meshbench.scenes.length);
  for (let s = 0; s < count; s++) {
    const before = await cellStats(page, s);
    assert.ok(before.length > 0, `${label}: scene ${s} shows no view`);
    for (const c of before) {
      assert.ok(c.variance > MIN_VARIANCE, `${label}: view ${c.method} of scene ${s} looks blank (variance ${c.variance.toFixed(1)})`);
    }
    await dragFirstView(page, s);
    const cams = await cameras(page, s);
    for (const [i, c] of cams.entries()) {
      for (let k = 0; k < 3; k++) {
        assert.ok(Math.abs(c[k] - cams[0][k]) < 1e-6 * (1 + Math.abs(cams[0][k])), `${label}: camera ${i} of scene ${s} did not follow the first`);
      }
    }
    const moved = await cellStats(page, s);
    for (const [i, c] of moved.entries()) {
      const d = thumbDiff(before[i].thumb, c.thumb);
      assert.ok(d > MIN_CHANGE, `${label}: view ${c.method} of scene ${s} did not change after the orbit (${d.toFixed(2)})`);
    }
    // every other colour mode changes the pixels of some view
    const modes = await page.evaluate((si) => window.__meshbench.scenes[si].meta.modes.map((m) => m.id), s);
    let last = moved;
    for (const mode of modes.slice(1)) {
      await page.evaluate(([si, m]) => {
        const sel = window.__meshbench.scenes[si].root.querySelector('.mb-mode');
        sel.value = m;
        sel.dispatchEvent(new Event('change'));
      }, [s, mode]);
      const now = await cellStats(page, s);
      // A mode that recolours a sparse mesh (voxel planes on a LiDAR sweep) changes few
      // thumbnail cells, strongly: the mean over the view dilutes it, the largest cell does not.
      const best = Math.max(...now.map((c, i) => thumbDiff(last[i].thumb, c.thumb)));
      const cell = Math.max(...now.map((c, i) => thumbMaxDiff(last[i].thumb, c.thumb)));
      assert.ok(best > MIN_CHANGE || cell > MIN_CELL_CHANGE, `${label}: colour mode ${mode} of scene ${s} changed no view (mean ${best.toFixed(2)}, largest cell ${cell.toFixed(1)})`);
      last = now;
    }
  }
}

// Method name → triangle count the page reports (the full mesh's, whatever the preview).
async function pageTriangles(page) {
  return page.evaluate(() => Array.from(document.querySelectorAll('.mb-scene')).map((scene) => ({
    title: scene.querySelector('.mb-scene-meta') ? JSON.parse(scene.querySelector('.mb-scene-meta').textContent).title : '',
    views: Object.fromEntries(Array.from(scene.querySelectorAll('.mb-view')).map((v) => [v.dataset.method, {
      full: Number(v.dataset.fullTriangles), drawn: Number(v.dataset.triangles),
    }])),
  })));
}

test('report.html of an eval run', { skip: why || false, timeout: 900_000 }, async () => {
  const dir = evalDir();
  const report = path.join(dir, 'report.html');
  assert.ok(fs.existsSync(report), `${report} was not written`);
  const { context, page, errors, outside, loadMs } = await open(browser, report, undefined, '#views');
  try {
    const state = await page.evaluate(() => ({
      first: window.__meshbench.firstDrawMs, ready: window.__meshbench.meshReadyMs, errors: window.__meshbench.errors,
      meshopt: window.__meshbench.meshoptMeshes,
      coded: Array.from(document.querySelectorAll('.mb-scene-meta'))
        .flatMap((m) => JSON.parse(m.textContent).meshes.filter((x) => x.coding === 'meshopt')).length,
    }));
    assert.deepEqual(state.errors, [], 'the viewer reported errors');
    // the meshes that travel meshopt-coded (those smaller so once gzip'd) were decoded by
    // three.js, and checkViews below finds every view drawn
    assert.equal(state.meshopt, state.coded, 'meshopt-coded meshes decoded by three.js');
    metrics.report_meshopt_meshes = state.coded;
    assert.deepEqual(errors, [], 'console errors');
    assert.deepEqual(outside, [], 'requests off the file system');
    metrics.report_first_view_ms = Math.round(state.first);
    metrics.report_first_mesh_ready_ms = Math.min(...state.ready);
    metrics.report_all_meshes_ready_ms = Math.max(...state.ready);
    metrics.report_load_ms = loadMs;
    metrics.report_bytes = fs.statSync(report).size;
    await page.screenshot({ path: path.join(out, 'report-top.png') });
    const sceneEl = page.locator('.mb-scene').first();
    await sceneEl.scrollIntoViewIfNeeded();
    await page.evaluate(() => window.__meshbench.page.draw());
    await sceneEl.screenshot({ path: path.join(out, 'report.png') });

    // the page's triangle counts are the CSV's, for every method of the main sweep at the
    // reference voxel size
    const csv = readCsv(path.join(dir, 'results.csv'));
    const scenes = await pageTriangles(page);
    for (const scene of scenes) {
      const at = scene.title.match(/^(.*) at ([0-9.]+) m$/);
      assert.ok(at, `scene title '${scene.title}' names no voxel size`);
      const rows = csv.filter((r) => r.experiment === 'main' && r.status === 'ok'
        && Number(r.voxel_size) === Number(at[2]) && (scenes.length === 1 || r.dataset === at[1]));
      assert.ok(rows.length > 0, `no CSV row for scene '${scene.title}'`);
      for (const r of rows) {
        const name = r.implementation === 'meshbench' ? r.method : `${r.method} (${r.implementation})`;
        const view = scene.views[name];
        assert.ok(view, `scene '${scene.title}' has no view of ${name}`);
        assert.equal(view.full, Number(r.triangles), `${name}: page triangles vs results.csv`);
        assert.ok(view.drawn > 0 && view.drawn <= view.full);
      }
    }

    await checkViews(page, 'report.html');
    await page.evaluate(() => document.querySelector('.mb-scene .mb-reset').click());

    // the method toggle hides a view
    const shown = await page.evaluate(() => {
      const box = document.querySelector('.mb-scene .mb-toggle');
      box.click();
      return window.__meshbench.scenes[0].views.filter((v) => v.visible).length;
    });
    const total = await page.evaluate(() => window.__meshbench.scenes[0].views.length);
    assert.equal(shown, total - 1);
    await page.evaluate(() => document.querySelector('.mb-scene .mb-toggle').click());

    // orbit frame rate with the preview level: the median of three 2-second orbits, the scene
    // on screen as a reader scrolls to it
    await page.evaluate(() => window.__meshbench.scenes[0].stage.scrollIntoView({ block: 'center' }));
    const rates = [];
    for (let i = 0; i < 3; i++) rates.push((await page.evaluate(() => window.__meshbench.benchOrbit(2))).fps);
    rates.sort((a, b) => a - b);
    metrics.report_orbit_fps = Math.round(rates[1] * 10) / 10;
    metrics.report_orbit_fps_runs = rates.map((r) => Math.round(r * 10) / 10);
    metrics.report_views = total;
    // a sortable table: a click on a header orders its rows
    const sorted = await page.evaluate(() => {
      const th = document.querySelector('table thead th');
      if (!th) return true;
      th.click();
      return th.dataset.sort === 'asc';
    });
    assert.ok(sorted, 'table header click did not sort');
    assert.deepEqual(errors, [], 'console errors after interaction');
  } finally {
    await context.close();
  }
});

test('meshbench view of PLY and OBJ files', { skip: why || false, timeout: 300_000 }, async () => {
  const dir = path.join(out, 'view');
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  // a unit cube as OBJ (quads: 12 triangles) and a tetrahedron as ASCII PLY (4 triangles)
  const obj = path.join(dir, 'cube.obj');
  fs.writeFileSync(obj, [
    'v 0 0 0', 'v 1 0 0', 'v 1 1 0', 'v 0 1 0', 'v 0 0 1', 'v 1 0 1', 'v 1 1 1', 'v 0 1 1',
    'f 1 4 3 2', 'f 5 6 7 8', 'f 1 2 6 5', 'f 2 3 7 6', 'f 3 4 8 7', 'f 4 1 5 8', '',
  ].join('\n'));
  const ply = path.join(dir, 'tetra.ply');
  fs.writeFileSync(ply, [
    'ply', 'format ascii 1.0', 'element vertex 4', 'property float x', 'property float y', 'property float z',
    'element face 4', 'property list uchar int vertex_indices', 'end_header',
    '0 0 0', '1.5 0 0', '0 1.5 0', '0 0 1.5', '3 0 2 1', '3 0 1 3', '3 1 2 3', '3 0 3 2', '',
  ].join('\n'));
  const html = path.join(dir, 'view.html');
  const printed = execFileSync(process.env.MESHBENCH_BIN, ['view', obj, ply, '-o', html], { encoding: 'utf8' }).trim();
  assert.equal(printed, html, 'meshbench view prints the path of its page');
  const { context, page, errors, outside } = await open(browser, html, { width: 1200, height: 800 });
  try {
    assert.deepEqual(errors, []);
    assert.deepEqual(outside, []);
    const [scene] = await pageTriangles(page);
    assert.deepEqual(scene.views, { 'cube.obj': { full: 12, drawn: 12 }, 'tetra.ply': { full: 4, drawn: 4 } });
    await checkViews(page, 'view.html');
    await page.screenshot({ path: path.join(out, 'view.png') });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test('a page whose meshes travel meshopt-coded is drawn', { skip: why || false, timeout: 300_000 }, async () => {
  // the eval's full-mesh pages (views/) carry each mesh coded whichever way is smaller
  // gzip'd; at least one of the quick eval's is meshopt-coded (the ground truth's)
  const views = path.join(evalDir(), 'views');
  const pages = fs.readdirSync(views).filter((f) => f.endsWith('.html'))
    .filter((f) => fs.readFileSync(path.join(views, f), 'utf8').includes('"coding":"meshopt"'));
  assert.ok(pages.length > 0, `no page in ${views} carries a meshopt-coded mesh`);
  for (const file of pages) {
    const { context, page, errors, outside } = await open(browser, path.join(views, file), { width: 1000, height: 700 });
    try {
      assert.deepEqual(errors, [], `${file}: console errors`);
      assert.deepEqual(outside, []);
      const state = await page.evaluate(() => ({ meshopt: window.__meshbench.meshoptMeshes, errors: window.__meshbench.errors }));
      assert.deepEqual(state.errors, [], `${file}: the viewer reported errors`);
      assert.ok(state.meshopt > 0, `${file}: no mesh was decoded from meshopt`);
      await checkViews(page, file);
      metrics[`meshopt_page_${file}`] = state.meshopt;
    } finally {
      await context.close();
    }
  }
});

test('three.js reads a meshopt-coded GLB as its plain twin', { skip: why || false, timeout: 300_000 }, async () => {
  const dir = path.join(out, 'meshopt');
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  const meshes = path.join(evalDir(), 'meshes');
  const sources = fs.readdirSync(meshes).filter((f) => f.endsWith('.ply'));
  assert.ok(sources.length >= 3, `no meshes in ${meshes}`);
  // a page for the viewer script (any scene), then every eval mesh read in it both ways
  const html = path.join(dir, 'view.html');
  execFileSync(process.env.MESHBENCH_BIN, ['view', path.join(meshes, sources[0]), '-o', html]);
  const { context, page, errors } = await open(browser, html, { width: 800, height: 600 });
  try {
    for (const src of sources) {
      const read = {};
      for (const coding of ['none', 'meshopt']) {
        const glb = path.join(dir, `${src}.${coding}.glb`);
        execFileSync(process.env.MESHBENCH_BIN, ['convert', path.join(meshes, src), '-o', glb, '--glb-compression', coding]);
        read[coding] = await page.evaluate((b64) => window.__meshbench.readGlb(b64), fs.readFileSync(glb).toString('base64'));
        read[coding].bytes = fs.statSync(glb).size;
      }
      assert.equal(read.meshopt.meshopt, true, `${src}: the coded GLB uses the extension`);
      assert.equal(read.none.meshopt, false);
      assert.ok(read.meshopt.triangles > 0);
      assert.equal(read.meshopt.triangles, read.none.triangles, `${src}: triangles`);
      assert.equal(read.meshopt.hash, read.none.hash, `${src}: positions and colours as the plain file's`);
      assert.ok(read.meshopt.bytes < read.none.bytes, `${src}: ${read.meshopt.bytes} coded bytes against ${read.none.bytes}`);
      metrics[`meshopt_bytes_${src}`] = [read.none.bytes, read.meshopt.bytes];
    }
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

// The targets on the preview level (first 3D view within 3 s of navigation, orbit
// above 20 frames per second; a pixel read per frame, so a frame counts once the rasteriser
// finished it) are measured by the report test above and reported here, not asserted: a
// timing depends on the machine's load, and speed targets are checked by measurement
// (metrics.json beside the screenshots), not by a test that a busy machine fails.
test('report.html performance figures', { skip: why || false }, () => {
  assert.ok(metrics.report_first_view_ms !== undefined, 'the report test did not measure');
  const first = metrics.report_first_view_ms <= 3000 ? 'meets' : 'misses';
  const fps = metrics.report_orbit_fps > 20 ? 'meets' : 'misses';
  console.log(`first 3D view after ${metrics.report_first_view_ms} ms (${first} the 3 s target); orbit at ${metrics.report_orbit_fps} frames per second, the median of ${metrics.report_orbit_fps_runs.join(' / ')} (${fps} the 20 fps target)`);
});
