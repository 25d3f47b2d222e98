import { launch, open } from './test/browser.mjs';
const file = process.argv[2];
const b = await launch();
const { page, loadMs } = await open(b, file, { width: 1400, height: 1000 }, '#views');
console.log('load', loadMs, 'first', await page.evaluate(() => window.__meshbench.firstDrawMs));
for (const only of [null, 0, 4]) {
  await page.evaluate((only) => {
    const s = window.__meshbench.scenes[0];
    s.views.forEach((v, i) => { v.visible = only === null || i === only; });
    s.layout();
  }, only);
  const r = await page.evaluate(() => window.__meshbench.benchOrbit(3));
  console.log('views', only, 'fps', r.fps.toFixed(1));
}
// single draw cost, no readback vs readback
const t = await page.evaluate(() => {
  const s = window.__meshbench.scenes[0];
  s.views.forEach((v) => { v.visible = true; }); s.layout();
  const p = window.__meshbench.page;
  const t0 = performance.now();
  for (let i = 0; i < 10; i++) { p.draw(); p.finish(); }
  const t1 = performance.now();
  return (t1 - t0) / 10;
});
console.log('ms per frame (all)', t.toFixed(1));
await b.close();
