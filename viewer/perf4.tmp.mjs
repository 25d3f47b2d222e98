import { launch, open } from './test/browser.mjs';
const file = process.argv[2];
const b = await launch();
const { page } = await open(b, file, { width: 1400, height: 1000 }, '#views');
const r = await page.evaluate(() => {
  const s = window.__meshbench.scenes[0];
  const p = window.__meshbench.page;
  const time = (fn, n = 10) => { p.finish(); const t0 = performance.now(); for (let i = 0; i < n; i++) fn(); p.finish(); return (performance.now() - t0) / n; };
  const out = {};
  s.views.forEach((v, i) => { v.visible = i === 0; });
  s.layout();
  const v = s.views[0];
  const g = v.geometry;
  const n = g.attributes.position.count;
  out.base = time(() => p.draw());
  // same triangles drawn as points of the same count: vertex cost only
  const THREE_Mesh = v.object.constructor;
  // indexed with all triangles referencing first 3 vertices... (vertex cache): degenerate
  const idx = new Uint32Array(n); for (let i = 0; i < n; i++) idx[i] = i % 3 === 0 ? 0 : i % 3 === 1 ? 1 : 2;
  // tiny triangles: squash geometry scale to make fill ~0
  v.object.scale.set(0.001, 0.001, 0.001);
  out.tinyFill = time(() => p.draw());
  v.object.scale.set(1, 1, 1);
  v.object.frustumCulled = false;
  v.camera.position.multiplyScalar(-1); // look away: everything clipped
  v.camera.lookAt(v.controls.target.clone().multiplyScalar(-1));
  out.clippedAway = time(() => p.draw());
  return out;
});
console.log(r);
await b.close();
