// Colour maps (piecewise linear through a few stops of matplotlib's maps) and the colour of a
// face in each colour mode.

const MAPS = {
  viridis: [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]],
  inferno: [[0, 0, 4], [87, 16, 110], [188, 55, 84], [249, 142, 9], [252, 255, 164]],
  grey: [[20, 20, 20], [235, 235, 235]],
  heat: [[49, 54, 149], [116, 173, 209], [255, 255, 191], [244, 109, 67], [165, 0, 38]],
};

// Colour of `t` in [0, 1] on map `name`, into `out` at `k` (bytes).
export function mapColor(name, t, out, k) {
  const stops = MAPS[name] || MAPS.viridis;
  const x = Math.min(Math.max(Number.isFinite(t) ? t : 0, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2);
  const f = x - i;
  for (let c = 0; c < 3; c++) out[k + c] = stops[i][c] + (stops[i + 1][c] - stops[i][c]) * f;
}

// A well-spread colour for category `id` (plane source, class): golden-ratio hues.
export function categoryColor(id, out, k) {
  const h = ((id * 0.618033988749895) % 1 + 1) % 1;
  const s = 0.65;
  const v = 0.9;
  const i = Math.floor(h * 6);
  const f = h * 6 - i;
  const p = v * (1 - s);
  const q = v * (1 - f * s);
  const t = v * (1 - (1 - f) * s);
  const rgb = [[v, t, p], [q, v, p], [p, v, t], [p, q, v], [t, p, v], [v, p, q]][i % 6];
  for (let c = 0; c < 3; c++) out[k + c] = rgb[c] * 255;
}

export function gradientCss(name) {
  const stops = MAPS[name] || MAPS.viridis;
  return `linear-gradient(to right, ${stops.map((s) => `rgb(${s.join(',')})`).join(', ')})`;
}
