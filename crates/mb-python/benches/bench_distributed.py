"""Throughput of `meshbench.distributed.mesh_tiles` on a simulated survey, against one process.

    python crates/mb-python/benches/bench_distributed.py [points] [files] [workers...]

Writes a simulated survey to a temporary folder (or to `MESHBENCH_SURVEY_DIR`, kept and
reused when it holds that survey already): `files` binary PLY files (float32 x, y, z) of
`points` points in all — four copies of the simulated hall (`mb_voxel_planes::scene`, 40 x
24 x 8 m) 45 m apart, each scanned from `files / 4` positions (neighbouring files overlap in
their hall). Then, at s = 0.1 m and tiles of 16 blocks (12.8 m):

* `single`: the command line, one process, `meshbench mesh FILES -s 0.1` (file to one mesh),
  and its peak resident memory (`/usr/bin/time`-style, from `wait4`);
* `dask N`: `mesh_tiles` on a `LocalCluster(n_workers=N, threads_per_worker=1,
  processes=True)` (file to one mesh per tile plus the index), each worker's peak resident
  memory (`ru_maxrss`) against its budget (1.5 x the map bytes of the tiles it meshed, halos
  included, plus 300 MiB), and the bytes the workers fetched from each other.

Prints one line per case: seconds end to end, M points/s, peak RSS; with
`MESHBENCH_ROUNDS=R` the cases alternate R times and the last lines give the medians and the
ratio of the medians. `MESHBENCH_CHECK=1` also checks, in the first round, that the tile meshes
together are the single process's mesh triangle for triangle (and exits non-zero if not). Simulated data; on a shared machine the seconds drift, read the ratios within one
run.
"""

import multiprocessing
import os
import pathlib
import resource
import shutil
import statistics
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
        "property float x\nproperty float y\nproperty float z\nend_header\n"
    )
    with open(path, "wb") as f:
        f.write(header.encode())
        f.write(np.ascontiguousarray(points, dtype="<f4").tobytes())


def survey(folder, points, files):
    per_hall = max(files // 4, 1)
    stamp = folder / "survey.txt"
    want = f"{points} {files}\n"
    if stamp.exists() and stamp.read_text() == want:
        rows = (line.split() for line in (folder / "files.txt").read_text().splitlines())
        return [(pathlib.Path(f), int(n)) for f, n in rows]
    out = []
    for k in range(files):
        hall, scan = divmod(k, per_hall)
        offset = np.array([45.0 * (hall % 2), 30.0 * (hall // 2), 0.0])
        origin = (-12.0 + 24.0 * scan / max(per_hall - 1, 1), 2.0 * (scan % 2) - 1.0, 1.6)
        p = meshbench._native._scene_sweep(origin, points // files, seed=k)
        path = folder / f"scan{k:02}.ply"
        write_ply(path, p + offset)
        out.append((path, len(p)))
    (folder / "files.txt").write_text("".join(f"{f} {n}\n" for f, n in out))
    stamp.write_text(want)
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


def triangle_rows(meshes):
    """The triangles of `meshes` as rows of their 9 vertex coordinates, sorted."""
    rows = np.concatenate(
        [m.vertices[m.triangles].reshape(len(m.triangles), -1) for m in meshes]
    )
    return rows[np.lexsort(rows.T[::-1])]


def union_equals_single(out, index, single_mesh):
    """Whether the tile meshes of a run, together, are the single process's mesh: the same
    triangles, coordinate for coordinate (as written, float32)."""
    tiles = [meshbench.read_mesh(out / e["file"]) for e in index["tiles"]]
    whole = meshbench.read_mesh(single_mesh)
    return np.array_equal(triangle_rows(tiles), triangle_rows([whole]))


def fetched_bytes(dask_worker):
    return sum(t.get("total", 0) for t in dask_worker.transfer_incoming_log)


def dask_run(files, out, workers):
    from dask.distributed import Client, LocalCluster, get_task_stream

    with LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0"
    ) as c, Client(c) as client:
        client.run(lambda: meshbench.set_threads(1))
        with get_task_stream(client) as stream:
            t0 = time.perf_counter()
            index = mesh_tiles(files, out, 0.1, client=client, tile_blocks=16)
            seconds = time.perf_counter() - t0
        rss = client.run(peak_rss)
        fetched = sum(client.run(fetched_bytes).values())
    # The map bytes of the tiles each worker meshed (from the task stream's tile tasks).
    tile_bytes = {tuple(e["tile"]): e["map_bytes"] for e in index["tiles"]}
    held = {w: 0 for w in rss}
    for task in stream.data:
        key = task["key"] if isinstance(task["key"], str) else task["key"][0]
        if key.startswith("meshbench-tile-"):
            name = key[len("meshbench-tile-"):].rsplit("-", 1)[0]
            tile = tuple(int(v) for v in name.split("_"))
            held[task["worker"]] += tile_bytes[tile]
    workers_rss = [(rss[w], held[w]) for w in sorted(rss)]
    return seconds, workers_rss, fetched, index


def main():
    points = int(float(sys.argv[1])) if len(sys.argv) > 1 else 10_000_000
    nfiles = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    workers = [int(w) for w in sys.argv[3:]] or [1, 2]
    keep = os.environ.get("MESHBENCH_SURVEY_DIR")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        folder = pathlib.Path(keep) if keep else tmp
        folder.mkdir(parents=True, exist_ok=True)
        made = survey(folder, points, nfiles)
        files = [f for f, _ in made]
        n = sum(k for _, k in made)
        mib = sum(f.stat().st_size for f in files) / 2**20
        print(f"survey: {n} points in {nfiles} files ({mib:.0f} MiB), s = 0.1 m")
        # Rounds alternate the single process and each worker count (the machine's page cache
        # and load drift); the ratio is of the medians.
        rounds = int(os.environ.get("MESHBENCH_ROUNDS", "1"))
        check, failed = os.environ.get("MESHBENCH_CHECK") == "1", False
        singles, runs = [], {w: [] for w in workers}
        for r in range(rounds):
            one, rss = single(files, tmp / "single.ply")
            singles.append(one)
            print(f"round {r + 1}: single process (meshbench mesh): {one:.2f} s, "
                  f"{n / one / 1e6:.2f} M points/s, peak RSS {rss / 2**20:.0f} MiB", flush=True)
            for w in workers:
                out = tmp / f"dask{w}-round{r}"
                s, workers_rss, fetched, index = dask_run(files, out, w)
                if check and r == 0:
                    # In a fresh process: the meshes read for the check would otherwise raise
                    # this process's peak memory, which the next cluster's workers inherit.
                    with multiprocessing.get_context("spawn").Pool(1) as pool:
                        same = pool.apply(union_equals_single, (out, index, tmp / "single.ply"))
                    print(f"dask {w} worker(s): the union of the tiles "
                          f"{'equals' if same else 'DIFFERS FROM'} the single-process mesh",
                          flush=True)
                    failed |= not same
                shutil.rmtree(out)
                runs[w].append(s)
                per_worker = ", ".join(
                    f"{r_ / 2**20:.0f} MiB (tiles' maps {b / 2**20:.0f} MiB, budget "
                    f"{(1.5 * b + 300 * 2**20) / 2**20:.0f} MiB)"
                    for r_, b in workers_rss
                )
                voxels = index["voxels"]
                print(f"round {r + 1}: dask {w} worker(s): {s:.2f} s, {n / s / 1e6:.2f} M points/s; "
                      f"{len(index['tiles'])} tiles, {voxels} voxels, {index['triangles']} "
                      f"triangles; fetched between workers {fetched / 2**20:.0f} MiB "
                      f"({fetched / max(voxels, 1):.1f} bytes a voxel); peak RSS per worker: "
                      f"{per_worker}", flush=True)
        one = statistics.median(singles)
        print(f"median of {rounds}: single process {one:.2f} s ({n / one / 1e6:.2f} M points/s)")
        for w in workers:
            s = statistics.median(runs[w])
            print(f"median of {rounds}: dask {w} worker(s) {s:.2f} s ({n / s / 1e6:.2f} M "
                  f"points/s), {one / s:.2f}x the single process")
        if failed:
            sys.exit("the tiles differ from the single-process mesh")


if __name__ == "__main__":
    main()
