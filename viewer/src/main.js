// The meshbench viewer: every `.mb-scene` element of the page becomes a grid of 3D views (one per
// mesh), all drawn by the page's one WebGL renderer on demand, with shared or separate cameras,
// colour modes, wireframe, the input points as an overlay and sortable tables. The data is inline
// (glTF binaries, base64 of gzip, see decode.js), so the page works from file:// without fetch.
import { initTables } from './tables.js';
import { SceneView } from './scene.js';
import { PageRenderer } from './renderer.js';

// firstDrawMs: the first frame with a view drawn; meshReadyMs: when each mesh was decoded (ms
// after navigation).
const state = { frames: 0, firstDrawMs: null, meshReadyMs: [], scenes: [], errors: [] };
window.__meshbench = state;

function start() {
  initTables(document);
  const roots = document.querySelectorAll('.mb-scene');
  if (roots.length === 0) return;
  const page = new PageRenderer(state);
  state.page = page;
  for (const el of roots) {
    const view = new SceneView(el, page);
    state.scenes.push(view);
    page.add(view);
    view.load().catch((e) => {
      state.errors.push(String(e));
      el.querySelector('.mb-status').textContent = 'could not load the meshes: ' + e;
      console.error(e);
    });
  }
  // Orbit a scene's first view for `seconds` and count the frames drawn (the tests' frame rate).
  state.benchOrbit = (seconds, index = 0) => state.scenes[index].benchOrbit(seconds);
}

if (document.readyState === 'loading') {
  document.addEventListener('DOMContentLoaded', start);
} else {
  start();
}
