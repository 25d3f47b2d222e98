"""Maps that move: bytes, pickling, merge, tiles, and reading any input chunk by chunk."""

import pickle

import numpy as np
import pytest

import meshbench

from test_voxel_map import meshes_equal, sweeps


def built(parts, **params):
    m = meshbench.VoxelMap(0.1, **params)
    for points, origin in parts:
        m.insert(points, origin, keep=False)
    return m


def test_bytes_and_pickle_round_trip_with_parameters():
    m = built(sweeps()[:2], window="octant", fill="lod")
    b = m.to_bytes()
    assert isinstance(b, bytes) and b[:8] == b"MBVOXMAP"
    again = meshbench.VoxelMap.from_bytes(b, window="octant", fill="lod")
    assert again.to_bytes() == b
    meshes_equal(again.mesh(), m.mesh())
    p = pickle.loads(pickle.dumps(m))
    assert p.to_bytes() == b and p.params == m.params and len(p) == len(m)
    meshes_equal(p.mesh(), m.mesh())
    with pytest.raises(ValueError, match="not a voxel-planes map"):
        meshbench.VoxelMap.from_bytes(b"garbage")


def test_merge_of_two_halves_equals_the_whole_map():
    parts = sweeps()
    whole = built(parts)
    a, b = built(parts[:1]), built(parts[1:])
    # Points without a sensor origin too: their sums (a global quantity) add as well.
    extra = meshbench._native._scene_sweep((1.0, 1.0, 1.5), 20_000, seed=9)
    whole.insert(extra, None, keep=False)
    b.insert(extra, None, keep=False)
    a.merge(b)
    assert a.to_bytes() == whole.to_bytes()
    meshes_equal(a.mesh(), whole.mesh())
    with pytest.raises(ValueError, match="voxel size"):
        a.merge(meshbench.VoxelMap(0.2))
    with pytest.raises(ValueError, match="parameters differ"):
        a.merge(meshbench.VoxelMap(0.1, window="octant"))


def test_tiles_pieces_and_owners_give_the_whole_mesh():
    parts = sweeps()
    whole = built(parts)
    full = whole.mesh()
    tb = 4
    tiles = whole.tiles(tb)
    assert len(tiles) > 4 and sum(t["voxels"] for t in tiles) == len(whole)
    # Owners merged from per-part pieces plus every part's global part.
    owners = {}
    globals_ = []
    for part in parts:
        m = built([part])
        globals_.append(m.global_part())
        for tile, piece in m.split_tiles(tb).items():
            if tile in owners:
                owners[tile].merge(piece)
            else:
                owners[tile] = meshbench.VoxelMap.from_bytes(piece.to_bytes())
    triangles = 0
    records = []
    for t in tiles:
        tile = t["tile"]
        owner = owners[tile]
        for g in globals_:
            owner.merge(g)
        assert owner.to_bytes() == whole.restrict(tile, tb).to_bytes()
        got = owner.mesh_tile(tile, tb)
        meshes_equal(got, whole.mesh_tile(tile, tb))
        triangles += len(got.triangles)
        records.append(got.vertices[got.triangles].reshape(len(got.triangles), -1))
    assert triangles == len(full.triangles)
    union = np.concatenate(records)
    want = full.vertices[full.triangles].reshape(len(full.triangles), -1)
    order = lambda a: a[np.lexsort(a.T[::-1])]
    np.testing.assert_array_equal(order(union), order(want))


def test_chunks_concatenated_equal_read(sample):
    cloud = meshbench.read(sample)
    chunks = list(meshbench.read_chunks(sample, chunk_points=50_000))
    assert len(chunks) > len(cloud.scans)
    assert all(len(c.positions) <= 50_000 for c in chunks)
    np.testing.assert_array_equal(np.concatenate([c.positions for c in chunks]), cloud.points)
    for i, scan in enumerate(cloud.scans):
        mine = [c for c in chunks if c.scan_index == i]
        assert mine and all(c.scan == scan.name for c in mine)
        np.testing.assert_array_equal(mine[0].sensor_origin, scan.sensor_origin)
    # Streamed into a map, the chunks mesh as the whole cloud does.
    m = meshbench.VoxelMap(0.2)
    for c in chunks:
        m.insert(c.positions, c.sensor_origin, intensity=c.intensity, keep=False)
    meshes_equal(m.mesh(), meshbench.mesh(cloud, voxel_size=0.2))


def test_chunks_of_a_georeferenced_laz_equal_read():
    path = meshbench_real("lone-star.laz")
    cloud = meshbench.read(path)
    chunks = list(meshbench.read_chunks(path, chunk_points=100_000))
    np.testing.assert_array_equal(np.concatenate([c.positions for c in chunks]), cloud.points)
    np.testing.assert_array_equal(chunks[0].georef_offset, cloud.georef_offset)
    if cloud.intensity is not None:
        np.testing.assert_array_equal(np.concatenate([c.intensity for c in chunks]), cloud.intensity)
    with pytest.raises(FileNotFoundError, match="nope.laz"):
        list(meshbench.read_chunks(path.parent / "nope.laz"))


def test_insert_file_builds_the_map_of_its_chunks(sample):
    chunks = list(meshbench.read_chunks(sample, chunk_points=50_000))
    want = meshbench.VoxelMap(0.2)
    for c in chunks:
        want.insert(c.positions, c.sensor_origin, intensity=c.intensity, keep=False)
    for chunk_points in (50_000, 7_777):
        m = meshbench.VoxelMap(0.2)
        assert m.insert_file(sample, chunk_points) == sum(len(c.positions) for c in chunks)
        assert m.to_bytes() == want.to_bytes()
    with pytest.raises(FileNotFoundError, match="nope.ply"):
        m.insert_file(sample / "nope.ply")
    with pytest.raises(ValueError, match="chunk_points"):
        m.insert_file(sample, 0)


def test_insert_file_carries_colour():
    path = meshbench_real("4_6_crop.las")
    cloud = meshbench.read(path)
    assert cloud.colors is not None
    want = meshbench.VoxelMap(0.05)
    want.insert(cloud.points, None, intensity=cloud.intensity, colors=cloud.colors, keep=False)
    m = meshbench.VoxelMap(0.05)
    # The shift `read` decided (the first point's local origin), given explicitly.
    m.insert_file(path, 100_000, shift=cloud.georef_offset)
    assert m.to_bytes() == want.to_bytes()
    assert m.mesh().face_colors is not None


def test_merged_is_a_new_map_of_both():
    parts = sweeps()
    whole = built(parts)
    a, b = built(parts[:1]), built(parts[1:])
    a_bytes, b_bytes = a.to_bytes(), b.to_bytes()
    both = a.merged(b)
    assert both.to_bytes() == whole.to_bytes()
    assert a.to_bytes() == a_bytes and b.to_bytes() == b_bytes
    with pytest.raises(ValueError, match="voxel size"):
        a.merged(meshbench.VoxelMap(0.2))
    # What Dask's memory accounting sees (sys.getsizeof calls __sizeof__).
    import sys

    assert sys.getsizeof(whole) >= whole.map_bytes > 0


def meshbench_real(name):
    from conftest import ROOT

    p = ROOT.parent / "shared" / "data" / "real-dev" / name
    if not p.exists():
        pytest.skip(f"{p} is absent: skipping the real-data check")
    return p


def triangle_rows(mesh):
    """The triangles as rows of their 9 vertex coordinates, sorted."""
    a = mesh.vertices[mesh.triangles].reshape(len(mesh.triangles), -1)
    return a[np.lexsort(a.T[::-1])]


def test_compact_tiles_decode_to_the_whole_maps_planes(tmp_path):
    whole = built(sweeps())

    def decoded(tile_blocks):
        rows = []
        for t in whole.tiles(tile_blocks):
            f = tmp_path / "tile_{}_{}_{}.vpz".format(*t["tile"])
            f.write_bytes(whole.compact_tile(t["tile"], tile_blocks, (10.0, 0.0, 0.0)))
            m = meshbench.read_mesh(f)
            rows.append(triangle_rows(m))
        union = np.concatenate(rows)
        return union[np.lexsort(union.T[::-1])]

    # Tiles so large that the map lies in the tiles around the origin, against small ones: the
    # planes of a voxel are quantised alone, so both decode to the same triangles.
    small, large = decoded(4), decoded(1 << 20)
    assert len(small) > 0
    np.testing.assert_array_equal(small, large)
    with pytest.raises(ValueError, match="broken.vpz"):
        bad = tmp_path / "broken.vpz"
        bad.write_bytes(whole.compact_tile((0, 0, 0), 2)[:40])
        meshbench.read_mesh(bad)
