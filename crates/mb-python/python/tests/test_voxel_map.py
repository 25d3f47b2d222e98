"""The incremental map: deltas applied to the previous polygons equal the map's mesh."""

import numpy as np
import pytest

import meshbench


def sweeps():
    """Three seeded sweeps of the simulated building from three positions."""
    origins = [(0.0, 0.0, 1.5), (4.0, 1.0, 1.5), (-3.0, 2.0, 1.5)]
    return [
        (meshbench._native._scene_sweep(o, 60_000, seed=i), o) for i, o in enumerate(origins)
    ]


def meshes_equal(a, b):
    np.testing.assert_array_equal(a.triangles, b.triangles)
    np.testing.assert_array_equal(a.vertices, b.vertices)
    np.testing.assert_array_equal(a.face_normals, b.face_normals)


def test_deltas_applied_equal_the_batch_mesh():
    vmap = meshbench.VoxelMap(0.1)
    shown = vmap.update().changed  # empty map: no polygons
    assert len(shown) == 0
    ids = []
    for points, origin in sweeps():
        ids.append(vmap.insert(points, origin))
        delta = vmap.update()
        shown = shown.apply(delta)
        meshes_equal(shown.to_mesh(), vmap.mesh())
        np.testing.assert_array_equal(shown.keys, vmap.polygons().keys)
    # A small patch in and out again: partial deltas (not a full re-mesh), back to the same.
    before = vmap.mesh()
    patch = meshbench._native._scene_sweep((1.0, -1.0, 1.5), 1_000_000, seed=7, sector_points=5_000)
    pid = vmap.insert(patch, (1.0, -1.0, 1.5))
    for step in ("insert", "remove"):
        delta = vmap.update()
        assert not delta.full and len(delta.changed) > 0, step
        shown = shown.apply(delta)
        meshes_equal(shown.to_mesh(), vmap.mesh())
        if step == "insert":
            vmap.remove(pid)
    meshes_equal(vmap.mesh(), before)
    # Removing a whole sweep: the result is the batch mesh of the two remaining sweeps.
    vmap.remove(ids[1])
    delta = vmap.update()
    assert len(delta.deleted) > 0
    shown = shown.apply(delta)
    meshes_equal(shown.to_mesh(), vmap.mesh())
    rest = [s for i, s in enumerate(sweeps()) if i != 1]
    batch = meshbench.VoxelMap(0.1)
    for points, origin in rest:
        batch.insert(points, origin)
    meshes_equal(vmap.mesh(), batch.mesh())


def test_map_mesh_equals_mesh_of_all_points():
    vmap = meshbench.VoxelMap(0.1, window="octant")
    all_points = []
    for points, origin in sweeps()[:1]:
        vmap.insert(points, origin)
        all_points.append(points)
    direct = meshbench.mesh(all_points[0], voxel_size=0.1, sensor_origin=sweeps()[0][1], window="octant")
    meshes_equal(vmap.mesh(), direct)


def test_save_load_coarsen_len_memory(tmp_path):
    vmap = meshbench.VoxelMap(0.1)
    (points, origin), *_ = sweeps()
    vmap.insert(points, origin)
    assert len(vmap) > 1000 and vmap.point_count == len(points)
    assert vmap.memory_bytes >= vmap.map_bytes > 0 and vmap.kept_bytes > 0
    vmap.save(tmp_path / "m.vpm")
    loaded = meshbench.VoxelMap.load(tmp_path / "m.vpm")
    assert len(loaded) == len(vmap) and loaded.voxel_size == vmap.voxel_size
    meshes_equal(loaded.mesh(), vmap.mesh())
    coarse = vmap.coarsen()
    assert coarse.voxel_size == pytest.approx(0.2) and 0 < len(coarse) < len(vmap)
    assert coarse.scan_ids == []
    with pytest.raises(FileNotFoundError):
        meshbench.VoxelMap.load(tmp_path / "missing.vpm")
    (tmp_path / "junk.vpm").write_bytes(b"not a map")
    with pytest.raises(ValueError):
        meshbench.VoxelMap.load(tmp_path / "junk.vpm")


def test_remove_errors_and_keep_false():
    vmap = meshbench.VoxelMap(0.1)
    (points, origin), *_ = sweeps()
    sid = vmap.insert(points, origin, keep=False)
    assert vmap.kept_bytes == 0
    with pytest.raises(KeyError, match="keep=False"):
        vmap.remove(sid)
    with pytest.raises(ValueError, match="window"):
        meshbench.VoxelMap(0.1, window="diagonal")
    with pytest.raises(ValueError, match="voxel_size"):
        meshbench.VoxelMap(-1.0)


def test_polygon_arrays_are_one_consistent_read_only_layout():
    vmap = meshbench.VoxelMap(0.1)
    for points, origin in sweeps():
        vmap.insert(points, origin)
    delta = vmap.update()
    for polys in (delta.changed, vmap.polygons()):
        n = len(polys)
        offsets, vertices = polys.offsets, polys.vertices
        assert n > 1000
        assert polys.keys.shape == (n, 3) and polys.normals.shape == (n, 3)
        assert offsets.shape == (n + 1,) and offsets[0] == 0 and offsets[-1] == len(vertices)
        counts = np.diff(offsets)
        # Convex 3–6-gons cut from the cube, up to 10 vertices once bounded by the points.
        assert counts.min() >= 3 and counts.max() <= 10
        np.testing.assert_allclose(np.linalg.norm(polys.normals, axis=1), 1.0, atol=1e-9)
        # Each polygon's vertices lie in its voxel (a little slack for the cut's rounding).
        lower = np.repeat(polys.keys * 0.1, counts, axis=0)
        assert np.all(vertices >= lower - 1e-9) and np.all(vertices <= lower + 0.1 + 1e-9)
        # Cached and read-only: every access is the same array, and writing to it fails.
        for name in ("keys", "offsets", "vertices", "normals"):
            a = getattr(polys, name)
            assert getattr(polys, name) is a
            with pytest.raises(ValueError):
                a[0] = 0
    np.testing.assert_array_equal(delta.changed.vertices, vmap.polygons().vertices)
