// The meshbench viewer: every `.mb-scene` element of the page becomes a grid of 3D views (one per
// mesh), all drawn by the page's one WebGL renderer on demand, with shared or separate cameras,
// colour modes, wireframe, the input points as an overlay and sortable tables. The data is inline
// (glTF binaries, base64 of gzip, see decode.js), so the page works from file:// without fetch.
import { initTables } from './tables.js';
import { SceneView } from './scene.js';
import { PageRenderer } from './renderer.js';
import { meshFromGlb } from './mesh.js';

// firstDrawMs: the first frame with a view drawn; meshReadyMs: when each mesh was decoded (ms
// after navigation); meshoptMeshes: how many of them were coded with EXT_meshopt_compression.
const state = { frames: 0, firstDrawMs: null, meshReadyMs: [], meshoptMeshes: 0, scenes: [], errors: [] };
window.__meshbench = state;

// Read a GLB (its bytes as base64) as the views do: its triangle count, whether it was
// meshopt-coded and an FNV-1a hash of the laid-out positions and face colours (the tests
// compare a coded file with its plain twin).
state.readGlb = async (base64) => {
  const bin = atob(base64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  const mesh = await meshFromGlb(bytes.buffer, 'test');
  let h = 0x811c9dc5;
  const mix = (arr) => {
    const b = new Uint8Array(arr.buffer, arr.byteOffset, arr.byteLength);
    for (let i = 0; i < b.length; i++) h = Math.imul(h ^ b[i], 0x01000193) >>> 0;
  };
  mix(mesh.geometry.attributes.position.array);
  if (mesh.attrs.color) mix(mesh.attrs.color);
  return { triangles: mesh.triangles, meshopt: mesh.meshopt, hash: h };
};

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
