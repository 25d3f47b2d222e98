#!/usr/bin/env bash
# The Python package's CI: a fresh venv, maturin + pytest + pytest-timeout (no distributed
# test may hang) + numpy + dask[distributed] (the `meshbench[distributed]` extra, for the
# distributed tests) from PyPI, the package built and installed from this folder, the
# command-line binary the tests compare against, pytest.
# Needs python3 (>= 3.9, with venv) and the Rust toolchain. Reuses the workspace's target/
# (CARGO_TARGET_DIR): the first run compiles the workspace in release once, later runs only
# relink. The command line is built together with mb-python (`-p meshbench -p mb-python`) so
# both share one feature resolution and one set of compiled dependencies.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$root/target}"
export CARGO_TERM_COLOR=never
venv="${MESHBENCH_VENV:-$CARGO_TARGET_DIR/python-ci-venv}"

echo "== python venv $venv ($(python3 --version))"
python3 -m venv "$venv"
# shellcheck disable=SC1091
. "$venv/bin/activate"
python -m pip install --quiet --upgrade pip
python -m pip install --quiet "maturin>=1.5,<2" pytest "pytest-timeout>=2.1" numpy "dask[distributed]>=2024.1"

# The Cargo profile of the wheel and of the command line: release for users; the workspace CI
# passes MESHBENCH_PY_PROFILE=dev to reuse the test build (the results are the same bytes).
profile="${MESHBENCH_PY_PROFILE:-release}"
case "$profile" in
    release) out_dir=release ;;
    dev) out_dir=debug ;;
    *) echo "MESHBENCH_PY_PROFILE must be release or dev, not $profile" >&2; exit 2 ;;
esac

echo "== build + install the meshbench wheel (abi3, $profile)"
rm -rf "$CARGO_TARGET_DIR/wheels-ci"
maturin build --profile "$profile" --locked --manifest-path "$here/Cargo.toml" --out "$CARGO_TARGET_DIR/wheels-ci"
python -m pip install --quiet --force-reinstall --no-deps "$CARGO_TARGET_DIR"/wheels-ci/meshbench-*.whl

echo "== the command line the tests compare against ($profile)"
(cd "$root" && cargo build --profile "$profile" --locked -p meshbench -p mb-python)
export MESHBENCH_CLI="$CARGO_TARGET_DIR/$out_dir/meshbench"

echo "== pytest"
# Run from the tests folder so `import meshbench` is the installed wheel, not the source tree.
cd "$here/python/tests"
python -m pytest -q "$@"
