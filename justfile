# meshbench: voxel planes, marching cubes and greedy projection, measured side by side.
# Install just on a fresh machine with `pip install rust-just` (or `cargo install just --locked`).

# List the recipes
default:
    @just --list

# Run the evaluation on a dataset (name or path) and write results/<name>/ (e.g. `just eval thermogauss --quick`)
eval dataset *args:
    cargo run --release -p meshbench -- eval {{dataset}} {{args}}

# Mesh one input: `just mesh ../shared/data/3dtk-sample out.ply --method voxel-planes --voxel-size 0.1`
mesh input output *args:
    cargo run --release -p meshbench -- mesh {{input}} -o {{output}} {{args}}

# Describe an input (format, scans, points, bounds, attributes, spacing)
info input:
    cargo run --release -p meshbench -- info {{input}}

# List the registered meshers and their parameters
methods:
    cargo run --release -p meshbench -- methods

# List the named datasets and their state
datasets:
    cargo run --release -p meshbench -- datasets

# Download, verify and unpack a real dataset into the cache
fetch name:
    cargo run --release -p meshbench -- datasets fetch {{name}}

# Run every Rust test
test:
    cargo test --workspace --locked

# Run every test: the Rust tests, the Python package's (a fresh venv: maturin, pytest, numpy, Dask from PyPI) and the real-browser tests (Debian chromium, npm ci) — the command CI runs
test-all: test
    MESHBENCH_PY_PROFILE=dev bash crates/mb-python/ci.sh
    MESHBENCH_BIN={{justfile_directory()}}/target/debug/meshbench bash scripts/browser-tests.sh

# The real-browser tests of report.html and `meshbench view` (chromium + npm; skip with a notice without them)
browser-test:
    bash scripts/browser-tests.sh

# Criterion benchmarks (all crates, or e.g. `just bench -p mb-voxel-planes`)
bench *args:
    cargo bench {{args}}

# Formatting and lints, as CI checks them
lint:
    cargo fmt --all --check
    cargo clippy --workspace --all-targets -- -D warnings

# Install the peers `eval --peers` runs (PCL 1.13, VTK 9, Open3D from Debian 12; root, 3-5 min, skipped when installed) and build the PCL runner into target/peers
peers:
    bash scripts/peers/install.sh

# Regenerate the README's pictures from a fresh `just eval thermogauss`
docs: (eval "thermogauss")
    mkdir -p docs
    cp results/thermogauss/renders/side_by_side.png results/thermogauss/renders/side_by_side_temperature.png docs/

# Fuzz every reader (PLY, PCD, XYZ, LAS, 3DTK, voxel maps) for `seconds` each; crashes go to fuzz/artifacts/ (needs `cargo install cargo-fuzz --locked`)
fuzz seconds="60":
    cd fuzz && python3 seeds/make_seeds.py ../../shared/data/3dtk-sample
    cd fuzz && for t in $(cargo fuzz list); do echo "== fuzz $t for {{seconds}} s"; RUSTC_BOOTSTRAP=1 cargo fuzz run -O "$t" -- -max_total_time={{seconds}} -rss_limit_mb=2048 -timeout=10 || { echo "fuzz $t found a crash: see fuzz/artifacts/$t/"; exit 1; }; done

# Fuzz one reader: `just fuzz-target pcd_compressed 600`
fuzz-target target seconds="60":
    cd fuzz && python3 seeds/make_seeds.py ../../shared/data/3dtk-sample
    cd fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run -O {{target}} -- -max_total_time={{seconds}} -rss_limit_mb=2048 -timeout=10
