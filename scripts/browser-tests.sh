#!/usr/bin/env bash
# The real-browser tests of report.html and `meshbench view` (viewer/test/): Debian's chromium,
# headless with software WebGL, driven by playwright-core. Installs what they need when it can
# (chromium by apt-get as root or with sudo; the npm packages from viewer/package-lock.json)
# and skips with a notice when it cannot. Artefacts (screenshots, metrics.json) go to
# target/browser-tests/.
#   scripts/browser-tests.sh                 # quick thermogauss eval + meshbench view
#   MESHBENCH_REPORT_DIR=results/thermogauss scripts/browser-tests.sh   # a committed report
#   MESHBENCH_UPDATE_DOCS=1 ...              # also copy the report screenshot to docs/report.png
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "SKIP browser tests: node/npm are not installed (apt-get install nodejs npm)"
    exit 0
fi
chromium_bin="${MESHBENCH_CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$chromium_bin" ]; then
    if [ "$(id -u)" = 0 ]; then
        apt-get install -y chromium >/dev/null 2>&1 || { apt-get update >/dev/null 2>&1 && apt-get install -y chromium >/dev/null 2>&1; } || true
    elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
        sudo apt-get install -y chromium >/dev/null 2>&1 || true
    fi
fi
if [ ! -x "$chromium_bin" ]; then
    echo "SKIP browser tests: no chromium at $chromium_bin and it could not be installed (apt-get install chromium needs root)"
    exit 0
fi
(cd viewer && npm ci --no-audit --no-fund --loglevel=error)
echo "== viewer bundle up to date"
(cd viewer && node --test test/bundle.test.mjs)
if [ -z "${MESHBENCH_BIN:-}" ]; then
    cargo build --release --locked -p meshbench
    MESHBENCH_BIN="$PWD/target/release/meshbench"
fi
export MESHBENCH_BIN MESHBENCH_CHROMIUM="$chromium_bin"
export MESHBENCH_BROWSER_OUT="${MESHBENCH_BROWSER_OUT:-$PWD/target/browser-tests}"
echo "== browser tests (chromium $("$chromium_bin" --version 2>/dev/null | awk '{print $2}'))"
(cd viewer && node --test --test-concurrency=1 test/report.test.mjs)
if [ "${MESHBENCH_UPDATE_DOCS:-0}" = 1 ]; then
    cp "$MESHBENCH_BROWSER_OUT/report.png" docs/report.png
fi
echo "browser tests: $(( $(date +%s) - start )) s (screenshots and metrics in $MESHBENCH_BROWSER_OUT)"
