"""Throughput of `meshbench.distributed.mesh_tiles` on a simulated survey, against one process.

    python crates/mb-python/benches/bench_distributed.py [points] [files] [workers...]

Writes a simulated survey to a temporary folder: `files` binary PLY files (float64 x, y, z)
of `points` points in all — four copies of the simulated hall (`mb_voxel_planes::scene`, 40 x
24 x 8 m) 45 m apart, each scanned from `files / 4` positions (neighbouring files overlap in
their hall). Then, at s = 0.1 m and tiles of 16 blocks (12.8 m):

* `single`: the command line, one process, `meshbench mesh FILES -s 0.1` (file to one mesh),
  and its peak resident memory (`/usr/bin/time`-style, from `wait4`);
* `dask N`: `mesh_tiles` on a `LocalCluster(n_workers=N, threads_per_worker=1,
  processes=True)` (file to one mesh per tile plus the index) and each worker's peak resident
  memory (`ru_maxrss`).

Prints one line per case: seconds end to end, M points/s, peak RSS. Simulated data; on a
shared machine the seconds drift, read the ratios within one run.
"""

import os
import pathlib
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

import meshbench
from meshbench.distributed import mesh_tiles

ROOT = pathlib.Path(__file__).resolve().parents[3]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
CLI = pathlib.Path(os.environ.get("MESHBENCH_CLI", TARGET / "release" / "meshbench"))


def write_ply(path, points):
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {len(points)}\n"
        "property double x\nproperty double y\nproperty double z\nend_header\n"
    )
    with open(path, "wb") as f:
        f.write(header.encode())
        f.write(np.ascontiguousarray(points, dtype="<f8").tobytes())


def survey(folder, points, files):
    per_hall = max(files // 4, 1)
    out = []
    for k in range(files):
        hall, scan = divmod(k, per_hall)
        offset = np.array([45.0 * (hall % 2), 30.0 * (hall // 2), 0.0])
        origin = (-12.0 + 24.0 * scan / max(per_hall - 1, 1), 2.0 * (scan % 2) - 1.0, 1.6)
        p = meshbench._native._scene_sweep(origin, points // files, seed=k)
        path = folder / f"scan{k:02}.ply"
        write_ply(path, p + offset)
        out.append((path, len(p)))
    return out


def single(files, out):
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [str(CLI), "mesh", "-s", "0.1", "-o", str(out), *map(str, files)],
        stderr=subprocess.PIPE,
    )
    _, status, usage = os.wait4(proc.pid, 0)
    seconds = time.perf_counter() - t0
    if status != 0:
        sys.exit(f"meshbench mesh failed: {proc.stderr.read().decode()}")
    return seconds, usage.ru_maxrss * 1024


def peak_rss():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def dask_run(files, out, workers):
    from dask.distributed import Client, LocalCluster

    with LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0"
    ) as c, Client(c) as client:
        client.run(lambda: meshbench.set_threads(1))
        t0 = time.perf_counter()
        index = mesh_tiles(files, out, 0.1, client=client, tile_blocks=16)
        seconds = time.perf_counter() - t0
        rss = sorted(client.run(peak_rss).values())
    return seconds, rss, index


def main():
    points = int(float(sys.argv[1])) if len(sys.argv) > 1 else 10_000_000
    nfiles = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    workers = [int(w) for w in sys.argv[3:]] or [1, 2]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        made = survey(tmp, points, nfiles)
        files = [f for f, _ in made]
        n = sum(k for _, k in made)
        mib = sum(f.stat().st_size for f in files) / 2**20
        print(f"survey: {n} points in {nfiles} files ({mib:.0f} MiB), s = 0.1 m")
        s, rss = single(files, tmp / "single.ply")
        print(f"single process (meshbench mesh): {s:.2f} s, {n / s / 1e6:.2f} M points/s, "
              f"peak RSS {rss / 2**20:.0f} MiB")
        for w in workers:
            s, rss, index = dask_run(files, tmp / f"dask{w}", w)
            print(f"dask {w} worker(s): {s:.2f} s, {n / s / 1e6:.2f} M points/s, "
                  f"{len(index['tiles'])} tiles, {index['triangles']} triangles, peak RSS per "
                  f"worker {', '.join(f'{r / 2**20:.0f}' for r in rss)} MiB")


if __name__ == "__main__":
    main()
