"""Overhead of `meshbench.mesh` (voxel planes, 1 M points) against the same Rust call.

    python crates/mb-python/benches/bench_overhead.py [rounds] [threads]

Interleaves rounds of the Rust example `mesh_overhead` (built with `cargo build --release -p
mb-python --example mesh_overhead`) and of the Python call on the same simulated sweep, three
calls each per round, and prints the medians and their ratio.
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
EXAMPLE = TARGET / "release" / "examples" / "mesh_overhead"
PER_ROUND = 3


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    threads = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    meshbench.set_threads(threads)
    points = meshbench._native._scene_sweep((0.0, 0.0, 1.5), 1_000_000, seed=3)
    origin = (0.0, 0.0, 1.5)
    rust, python, triangles = [], [], set()
    for _ in range(rounds):
        out = subprocess.run(
            [str(EXAMPLE), str(PER_ROUND), str(threads)], check=True, capture_output=True, text=True
        ).stdout
        for line in out.split("\n"):
            if line:
                ms, tris = line.split()
                rust.append(float(ms))
                triangles.add(int(tris))
        for _ in range(PER_ROUND):
            t0 = time.perf_counter()
            mesh = meshbench.mesh(points, voxel_size=0.1, sensor_origin=origin)
            python.append((time.perf_counter() - t0) * 1e3)
            triangles.add(len(mesh.triangles))
    assert len(triangles) == 1, f"Rust and Python meshes differ: {triangles}"
    r, p = statistics.median(rust), statistics.median(python)
    print(f"{len(points)} points, {threads} thread(s), {rounds} x {PER_ROUND} calls each")
    print(f"rust   median {r:8.1f} ms  (min {min(rust):.1f})")
    print(f"python median {p:8.1f} ms  (min {min(python):.1f})")
    print(f"python / rust = {p / r:.3f}  (min/min {min(python) / min(rust):.3f})")
    print(f"load average {os.getloadavg()}")


if __name__ == "__main__":
    main()
