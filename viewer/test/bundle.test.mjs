// The committed bundle (crates/mb-report-html/assets/viewer.js, embedded by the Rust crate with
// include_str!) must be what `npm run build` makes from src/ and the locked three.js.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const committed = path.join(here, '..', '..', 'crates', 'mb-report-html', 'assets', 'viewer.js');

test('the committed viewer bundle is up to date', () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'mb-viewer-'));
  const fresh = path.join(tmp, 'viewer.js');
  try {
    execFileSync(process.execPath, [path.join(here, '..', 'build.mjs'), fresh], { stdio: 'ignore' });
    const same = fs.readFileSync(fresh).equals(fs.readFileSync(committed));
    assert.ok(same, 'crates/mb-report-html/assets/viewer.js is stale: run `npm run build` in viewer/ and commit it');
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});
