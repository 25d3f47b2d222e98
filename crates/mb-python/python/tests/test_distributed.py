"""meshbench.distributed on a LocalCluster of processes: the union of the tile meshes is the
single-process mesh, a killed worker changes nothing, a bad file stops the run with its name
and no complete index, a rerun redoes only the missing tiles."""

import json
import os
import signal

import numpy as np
import pytest

import meshbench

distributed = pytest.importorskip("dask.distributed")
from meshbench.distributed import InputError, mesh_tiles  # noqa: E402

from conftest import ROOT  # noqa: E402

LONE_STAR = ROOT.parent / "shared" / "data" / "real-dev" / "lone-star.laz"

# No distributed test may hang: each fails after this many seconds (pytest-timeout).
pytestmark = pytest.mark.timeout(150)


def cluster(n):
    return distributed.LocalCluster(
        n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0"
    )


@pytest.fixture(scope="module", params=[1, 2, 4])
def client(request):
    with cluster(request.param) as c, distributed.Client(c) as cl:
        yield cl


def single_process(files, voxel_size, **params):
    """The map one process builds of all inputs, in the first input's frame."""
    m = meshbench.VoxelMap(voxel_size, **params)
    shift = None
    for f in files:
        for c in meshbench.read_chunks(f, 100_000, shift=shift):
            if shift is None:
                # The first chunk decided the frame; every later input is read in it.
                shift = tuple(c.georef_offset)
            m.insert(c.positions, c.sensor_origin, intensity=c.intensity, keep=False)
    return m


def triangle_records(mesh):
    """The triangles as rows of their 9 vertex coordinates, sorted."""
    a = mesh.vertices[mesh.triangles].reshape(len(mesh.triangles), -1)
    return a[np.lexsort(a.T[::-1])]


def check_against_single_process(index, out, files, voxel_size, tmp_path):
    assert index["complete"] is True
    whole = single_process(files, voxel_size)
    tb = index["tile_blocks"]
    assert [e["tile"] for e in index["tiles"]] == [list(t["tile"]) for t in whole.tiles(tb)]
    assert index["points"] == whole.point_count and index["voxels"] == len(whole)
    assert sum(e["points"] for e in index["tiles"]) == whole.point_count
    parts = []
    for e in index["tiles"]:
        got = (out / e["file"]).read_bytes()
        want = whole.mesh_tile(tuple(e["tile"]), tb)
        want.georef_offset = index["georef_offset"]
        ref = tmp_path / ("ref." + index["format"])
        want.write(ref)
        assert got == ref.read_bytes(), e["tile"]
        parts.append(meshbench.read_mesh(out / e["file"]))
    if index["format"] != "ply":
        # A GLB stores float32 vertices relative to its own mesh's centre: no exact union.
        return
    # The whole mesh through the same writer and reader (PLY stores float32 vertices).
    full_path = tmp_path / "full.ply"
    whole.mesh().write(full_path)
    full = meshbench.read_mesh(full_path)
    union = np.concatenate([triangle_records(p) for p in parts])
    np.testing.assert_array_equal(union[np.lexsort(union.T[::-1])], triangle_records(full))
    assert index["triangles"] == len(full.triangles)


def test_3dtk_sample_tiles_equal_the_single_process_mesh(client, sample, tmp_path):
    out = tmp_path / "out"
    index = mesh_tiles([sample], out, 0.2, client=client, tile_blocks=4)
    assert len(index["tiles"]) > 4
    on_disk = json.loads((out / "index.json").read_text())
    assert on_disk["complete"] and on_disk["tiles"] == index["tiles"]
    check_against_single_process(index, out, [sample], 0.2, tmp_path)


def write_ply(path, points, intensity):
    """A binary little-endian PLY of float64 x, y, z and float32 intensity."""
    rec = np.zeros(len(points), dtype=[("x", "<f8"), ("y", "<f8"), ("z", "<f8"), ("i", "<f4")])
    rec["x"], rec["y"], rec["z"] = points.T
    rec["i"] = intensity
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {len(points)}\n"
        "property double x\nproperty double y\nproperty double z\n"
        "property float intensity\nend_header\n"
    )
    path.write_bytes(header.encode() + rec.tobytes())


@pytest.fixture(scope="module")
def lone_star_quarters(tmp_path_factory):
    """lone-star.laz split into four PLY files by quadrant around its median (x, y)."""
    if not LONE_STAR.exists():
        pytest.skip(f"{LONE_STAR} is absent: skipping the real-data comparison")
    cloud = meshbench.read(LONE_STAR)
    p = np.asarray(cloud.points)
    i = np.asarray(cloud.intensity) if cloud.intensity is not None else np.zeros(len(p), "f4")
    mx, my = np.median(p[:, 0]), np.median(p[:, 1])
    d = tmp_path_factory.mktemp("lone-star")
    files = []
    for q, sel in enumerate(
        [
            (p[:, 0] < mx) & (p[:, 1] < my),
            (p[:, 0] >= mx) & (p[:, 1] < my),
            (p[:, 0] < mx) & (p[:, 1] >= my),
            (p[:, 0] >= mx) & (p[:, 1] >= my),
        ]
    ):
        f = d / f"quarter{q}.ply"
        write_ply(f, p[sel], i[sel])
        files.append(f)
    return files


def test_lone_star_in_four_files_equals_the_single_process_mesh(
    client, lone_star_quarters, tmp_path
):
    out = tmp_path / "out"
    index = mesh_tiles(lone_star_quarters, out, 0.2, client=client, tile_blocks=8)
    assert len(index["inputs"]) == 4 and len(index["tiles"]) > 4
    check_against_single_process(index, out, lone_star_quarters, 0.2, tmp_path)


def test_a_killed_worker_gives_the_identical_result(sample, tmp_path):
    marker = tmp_path / "killed-once"

    class KillAtFirstTile(distributed.WorkerPlugin):
        """Kills its worker process (SIGKILL) when the run's first tile task starts on it: the
        ingest results that worker held are lost with it and must be recomputed."""

        def __init__(self, marker):
            self.marker = str(marker)

        def transition(self, key, start, finish, **kwargs):
            name = key if isinstance(key, str) else str(key)
            if finish == "executing" and "meshbench-tile" in name:
                try:
                    # O_EXCL: only the first worker to get here dies.
                    os.close(os.open(self.marker, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
                except FileExistsError:
                    return
                os.kill(os.getpid(), signal.SIGKILL)

    with cluster(2) as c, distributed.Client(c) as cl:
        clean = mesh_tiles([sample], tmp_path / "clean", 0.2, client=cl, tile_blocks=4, format="glb")
        cl.register_plugin(KillAtFirstTile(marker))
        faulty = mesh_tiles([sample], tmp_path / "faulty", 0.2, client=cl, tile_blocks=4, format="glb")
    assert marker.exists(), "the plugin did not kill a worker"
    assert faulty["tiles"] == clean["tiles"]
    for e in clean["tiles"]:
        a = (tmp_path / "clean" / e["file"]).read_bytes()
        assert a == (tmp_path / "faulty" / e["file"]).read_bytes()
    check_against_single_process(faulty, tmp_path / "faulty", [sample], 0.2, tmp_path)


def test_a_bad_file_stops_the_run_naming_it(sample, tmp_path):
    bad = tmp_path / "broken.ply"
    # A valid header promising more points than the file holds: it fails while being read.
    bad.write_bytes(
        b"ply\nformat binary_little_endian 1.0\nelement vertex 100000\n"
        b"property float x\nproperty float y\nproperty float z\nend_header\n" + b"\0" * 1000
    )
    out = tmp_path / "out"
    with cluster(2) as c, distributed.Client(c) as cl:
        with pytest.raises(InputError, match="broken.ply"):
            mesh_tiles([sample, bad], out, 0.2, client=cl, tile_blocks=4)
        with pytest.raises(InputError, match="missing.laz"):
            mesh_tiles([sample, tmp_path / "missing.laz"], out, 0.2, client=cl, tile_blocks=4)
    index = json.loads((out / "index.json").read_text())
    assert index["complete"] is False


def test_a_rerun_redoes_only_the_missing_tiles(sample, tmp_path):
    out = tmp_path / "out"
    with cluster(2) as c, distributed.Client(c) as cl:
        first = mesh_tiles([sample], out, 0.2, client=cl, tile_blocks=4)
        assert len(first["this_run"]["meshed_tiles"]) == len(first["tiles"])
        stamps = {e["file"]: (out / e["file"]).stat().st_mtime_ns for e in first["tiles"]}
        # An interruption: one tile's mesh never written, the index left incomplete.
        lost = first["tiles"][len(first["tiles"]) // 2]
        (out / lost["file"]).unlink()
        index = json.loads((out / "index.json").read_text())
        index["complete"] = False
        (out / "index.json").write_text(json.dumps(index))
        again = mesh_tiles([sample], out, 0.2, client=cl, tile_blocks=4)
        assert again["complete"] and again["this_run"]["meshed_tiles"] == [lost["tile"]]
        assert again["tiles"] == first["tiles"]
        for e in first["tiles"]:
            if e["file"] != lost["file"]:
                assert (out / e["file"]).stat().st_mtime_ns == stamps[e["file"]]
        # Nothing missing: nothing read, nothing meshed.
        idle = mesh_tiles([sample], out, 0.2, client=cl, tile_blocks=4)
        assert idle["this_run"] == {"read": [], "meshed_tiles": []}
        assert idle["tiles"] == first["tiles"]
