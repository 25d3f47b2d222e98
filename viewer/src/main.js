// The meshbench viewer: every `.mb-scene` element of the page becomes a grid of 3D views (one per
// mesh) drawn by one WebGL renderer, with shared or separate cameras, colour modes, wireframe,
// the input points as an overlay and sortable tables. The data is inline (base64 of a gzip
// stream, see decode.js), so the page works from file:// without fetch or module imports.
import { initTables } from './tables.js';
import { SceneView } from './scene.js';

const state = { frames: 0, firstDrawMs: null, scenes: [], errors: [] };
window.__meshbench = state;

function start() {
  initTables(document);
  for (const el of document.querySelectorAll('.mb-scene')) {
    const view = new SceneView(el, state);
    state.scenes.push(view);
    view.load().catch((e) => {
      state.errors.push(String(e));
      el.querySelector('.mb-status').textContent = 'could not load the meshes: ' + e;
      console.error(e);
    });
  }
  // Orbit the first scene's camera for `seconds` and count the frames drawn (the tests' frame rate).
  state.benchOrbit = (seconds, index = 0) => state.scenes[index].benchOrbit(seconds);
}

if (document.readyState === 'loading') {
  document.addEventListener('DOMContentLoaded', start);
} else {
  start();
}
