"""A 100k-point sweep inserted into a 3 M-point map, its delta fetched as numpy arrays,
against the same steps in Rust (the steps of mb-voxel-planes' `incremental` example, same
scene, same points).

    python crates/mb-python/benches/bench_incremental.py [rounds] [threads]

Interleaves rounds of the Rust example `incremental_overhead` (built with `cargo build
--release -p mb-python --examples`; each round inserts the sector 5 times into a fresh 3 M-point
map) with
the same in Python (insert with keep=False as the example does, and with keep=True; update;
the delta's changed keys, vertices, offsets, normals and deleted keys as arrays), and prints
the medians of insert + update (+ fetch) and their ratio.
"""

import os
import pathlib
import statistics
import subprocess
import sys
import time

import meshbench

ROOT = pathlib.Path(__file__).resolve().parents[3]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
EXAMPLE = TARGET / "release" / "examples" / "incremental_overhead"
REPS = 5


def python_round(sweeps, sector, keep):
    vmap = meshbench.VoxelMap(0.1)
    for points, origin in sweeps:
        vmap.insert(points, origin, keep=False)
    vmap.update()
    times, changed = [], []
    for _ in range(REPS):
        t0 = time.perf_counter()
        vmap.insert(sector, (5.0, -6.0, 1.4), keep=keep)
        d = vmap.update()
        c = d.changed
        _ = c.keys, c.vertices, c.offsets, c.normals, d.deleted
        times.append((time.perf_counter() - t0) * 1e3)
        changed.append(len(c))
        # Freed outside the timed steps, as the Rust example drops its delta after timing.
        del c, d
    return times, changed, vmap.point_count


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    threads = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    meshbench.set_threads(threads)
    sweep = meshbench._native._scene_sweep
    sweeps = [
        (sweep((x, y, 1.6), 1_000_000, seed=i), (x, y, 1.6))
        for i, (x, y) in enumerate([(-12.0, -5.0), (0.0, 4.0), (12.0, -3.0)])
    ]
    sector = sweep((5.0, -6.0, 1.4), 4_000_000, seed=9, sector_points=100_000)
    rust, lean, kept = [], [], []
    rust_changed, py_changed = [], []
    for round_index in range(rounds):
        out = subprocess.run(
            [str(EXAMPLE), str(REPS), str(threads)], check=True, capture_output=True, text=True
        ).stdout
        for line in out.split("\n"):
            if line:
                ms, changed, _deleted = line.split()
                rust.append(float(ms))
                rust_changed.append(int(changed))
        # Alternate which variant runs first, so neither always follows the Rust process.
        for keep in (False, True) if round_index % 2 == 0 else (True, False):
            t, c, n = python_round(sweeps, sector, keep=keep)
            if keep:
                kept += t
            else:
                lean += t
                py_changed += c
    assert rust_changed == py_changed, f"deltas differ: rust {rust_changed} python {py_changed}"
    r = statistics.median(rust)
    print(f"map {n - REPS * len(sector)} points + {len(sector)}-point sector x {REPS}, "
          f"{threads} thread(s), {rounds} rounds")
    print(f"rust insert+update          median {r:7.2f} ms")
    for name, v in (("python keep=False +fetch", lean), ("python keep=True  +fetch", kept)):
        m = statistics.median(v)
        print(f"{name:27s} median {m:7.2f} ms  ratio {m / r:.3f}")
    print(f"load average {os.getloadavg()}")


if __name__ == "__main__":
    main()
