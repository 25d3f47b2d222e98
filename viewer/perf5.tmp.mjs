import { launch, open } from './test/browser.mjs';
const file = process.argv[2];
const b = await launch();
const { page } = await open(b, file, { width: 1400, height: 1000 }, '#views');
const r = await page.evaluate(() => {
  const s = window.__meshbench.scenes[0];
  const p = window.__meshbench.page;
  const time = (fn, n = 8) => { p.finish(); const t0 = performance.now(); for (let i = 0; i < n; i++) fn(); p.finish(); return +((performance.now() - t0) / n).toFixed(1); };
  const out = {};
  for (let k = 0; k < s.views.length; k++) {
    s.views.forEach((v, i) => { v.visible = i === k; });
    out[s.views[k].meta.name + ' ' + s.views[k].triangles] = time(() => p.draw());
  }
  s.views.forEach((v, i) => { v.visible = i === 0; });
  const v = s.views[0];
  v.material.side = 0; v.material.needsUpdate = true;
  out.vpFrontSide = time(() => p.draw());
  v.material.side = 2; v.material.needsUpdate = true;
  v.object.visible = false;
  out.vpHidden = time(() => p.draw());
  v.object.visible = true;
  return out;
});
console.log(r);
await b.close();
