// Bundle src/ and three.js into one self-contained script for the report pages:
// `node build.mjs [OUT]` (default: the committed asset of the mb-report-html crate).
import { build } from 'esbuild';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const here = path.dirname(fileURLToPath(import.meta.url));
const out = process.argv[2] || path.join(here, '..', 'crates', 'mb-report-html', 'assets', 'viewer.js');
await build({
  entryPoints: [path.join(here, 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  legalComments: 'inline',
  banner: { js: '/* meshbench viewer, built from viewer/ by `npm run build`; three.js (c) 2010-2024 three.js authors, MIT licence: see viewer/node_modules/three/LICENSE */' },
  outfile: out,
  logLevel: 'warning',
});
console.log(`built ${out}`);
