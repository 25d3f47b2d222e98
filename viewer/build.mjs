// Bundle src/ and three.js into one self-contained script for the report pages:
// `node build.mjs [OUT]` (default: the committed asset of the mb-report-html crate).
import { build } from 'esbuild';
import { fileURLToPath } from 'node:url';
import path from 'node:path';
import fs from 'node:fs';

const here = path.dirname(fileURLToPath(import.meta.url));
const out = process.argv[2] || path.join(here, '..', 'crates', 'mb-report-html', 'assets', 'viewer.js');
const licence = fs.readFileSync(path.join(here, 'node_modules', 'three', 'LICENSE'), 'utf8').trim();
await build({
  entryPoints: [path.join(here, 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  legalComments: 'inline',
  // three.js's MIT notice travels in every page that carries the bundle
  banner: { js: `/* meshbench viewer, built from viewer/ by \`npm run build\`. It bundles three.js:\n${licence.replace(/\*\//g, '* /')} */` },
  outfile: out,
  logLevel: 'warning',
});
console.log(`built ${out}`);
