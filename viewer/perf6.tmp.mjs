import { launch, open } from './test/browser.mjs';
const file = process.argv[2];
const b = await launch();
const { page } = await open(b, file, { width: 1400, height: 1000 }, '#views');
const r = await page.evaluate(() => {
  const s = window.__meshbench.scenes[0];
  const p = window.__meshbench.page;
  const time = (fn, n = 8) => { p.finish(); const t0 = performance.now(); for (let i = 0; i < n; i++) fn(); p.finish(); return +((performance.now() - t0) / n).toFixed(1); };
  const out = {};
  s.views.forEach((v, i) => { v.visible = i === 0; });
  const v = s.views[0];
  out.base = time(() => p.draw());
  const a = v.geometry.attributes.faceColor;
  const Ctor = a.constructor;
  const f = new Float32Array(a.array.length); for (let i = 0; i < f.length; i++) f[i] = a.array[i] / 255;
  v.geometry.setAttribute('faceColor', new Ctor(f, 3));
  out.float = time(() => p.draw());
  const q = new Uint8Array(a.array.length / 3 * 4); for (let i = 0; i < a.array.length / 3; i++) { q[i*4]=a.array[i*3]; q[i*4+1]=a.array[i*3+1]; q[i*4+2]=a.array[i*3+2]; q[i*4+3]=255; }
  v.geometry.setAttribute('faceColor', new Ctor(q, 4, true));
  out.rgba8 = time(() => p.draw());
  out.base2 = time(() => p.draw());
  return out;
});
console.log(r);
await b.close();
