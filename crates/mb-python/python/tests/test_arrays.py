"""Arrays in: zero-copy where possible, one conversion otherwise, clear refusals."""

import warnings

import numpy as np
import pytest

import meshbench
from conftest import tilted_plane


def test_float32_fortran_strided_and_lists_mesh_as_float64():
    points = tilted_plane(5_000)
    expected = meshbench.mesh(points, voxel_size=0.1).triangles
    f32 = points.astype(np.float32)
    variants = [
        f32.astype(np.float64),  # float32 values widened: the reference for the f32 variants
        np.asfortranarray(points),
        np.repeat(points, 2, axis=0)[::2],  # strided view
        points.tolist(),
    ]
    for v in variants[1:]:
        np.testing.assert_array_equal(meshbench.mesh(v, voxel_size=0.1).triangles, expected)
    wide = meshbench.mesh(variants[0], voxel_size=0.1)
    np.testing.assert_array_equal(meshbench.mesh(f32, voxel_size=0.1).triangles, wide.triangles)
    np.testing.assert_array_equal(meshbench.mesh(f32, voxel_size=0.1).vertices, wide.vertices)


def test_input_array_is_not_copied_or_changed():
    points = tilted_plane(5_000)
    before = points.copy()
    points.flags.writeable = False  # read in place: a read-only array is fine
    meshbench.mesh(points, voxel_size=0.1)
    np.testing.assert_array_equal(points, before)


@pytest.mark.parametrize(
    "bad, message",
    [
        (np.zeros((10, 2)), "N x 3"),
        (np.zeros(30), "N x 3"),
        (np.zeros((2, 5, 3)), "N x 3"),
        (np.array([["a", "b", "c"]]), "numbers"),
    ],
)
def test_bad_arrays_are_refused_with_the_shape(bad, message):
    with pytest.raises((ValueError, TypeError), match=message):
        meshbench.mesh(bad, voxel_size=0.1)
    with pytest.raises((ValueError, TypeError), match=message):
        meshbench.VoxelMap(0.1).insert(bad)


def test_nan_points_are_dropped_with_a_warning_or_refused():
    points = tilted_plane(5_000)
    clean = meshbench.mesh(points, voxel_size=0.1)
    dirty = np.vstack([points[:100], [[np.nan, 0, 0]], points[100:], [[0, np.inf, 0]]])
    with pytest.warns(UserWarning, match="dropped 2 points"):
        got = meshbench.mesh(dirty, voxel_size=0.1)
    np.testing.assert_array_equal(got.triangles, clean.triangles)
    np.testing.assert_array_equal(got.vertices, clean.vertices)
    with pytest.raises(ValueError, match="point 100: non-finite"):
        meshbench.mesh(dirty, voxel_size=0.1, strict_nonfinite=True)
    for method in ("marching-cubes", "greedy-projection"):
        with pytest.warns(UserWarning, match="dropped 2 points"):
            meshbench.mesh(dirty, method, voxel_size=0.1)


def test_unknown_parameters_and_bad_values_raise_the_cli_message():
    points = tilted_plane(2_000)
    with pytest.raises(ValueError, match="unknown method `nope`"):
        meshbench.mesh(points, "nope", voxel_size=0.1)
    with pytest.raises(ValueError, match="window"):
        meshbench.mesh(points, voxel_size=0.1, window="diagonal")
    with pytest.raises(ValueError, match="planarity_min"):
        meshbench.mesh(points, voxel_size=0.1, planarity_min=2.0)
    with pytest.raises(ValueError, match="iso"):
        meshbench.mesh(points, voxel_size=0.1, iso=0.1)  # not a voxel-planes parameter
    with pytest.raises(ValueError, match="voxel_size"):
        meshbench.mesh(points, voxel_size=0.0)
    with pytest.raises(TypeError, match="voxel_size"):
        meshbench.mesh(points)
    with pytest.raises(ValueError, match="sensor_origin"):
        meshbench.mesh(points, voxel_size=0.1, sensor_origin=(0, 0))
    with pytest.raises(ValueError, match="one value per point"):
        meshbench.mesh(points, voxel_size=0.1, intensity=np.zeros(3))


def test_mesh_arrays_and_fields():
    mesh = meshbench.mesh(tilted_plane(), voxel_size=0.1, sensor_origin=(1, 1, 3))
    assert mesh.vertices.dtype == np.float64 and mesh.vertices.shape[1] == 3
    assert mesh.triangles.dtype == np.uint32 and mesh.triangles.shape[1] == 3
    assert mesh.face_normals.shape == mesh.triangles.shape
    assert (mesh.face_normals[:, 2] > 0).all()
    assert "planarity" in mesh.face_scalars
    assert len(mesh.face_scalars["planarity"]) == len(mesh.triangles)
    assert {"accumulate", "window", "fit", "cut", "triangulate"} <= set(mesh.timings)
    assert mesh.params["voxel_size"] == 0.1 and mesh.method == "voxel-planes"
    assert mesh.counters["points"] == 20_000


def test_results_do_not_depend_on_the_thread_count():
    points = tilted_plane(50_000)
    meshes = []
    for threads in (1, 2, 8):
        meshbench.set_threads(threads)
        assert meshbench.get_threads() == threads
        meshes.append(meshbench.mesh(points, voxel_size=0.05))
    meshbench.set_threads(None)
    for m in meshes[1:]:
        np.testing.assert_array_equal(m.triangles, meshes[0].triangles)
        np.testing.assert_array_equal(m.vertices, meshes[0].vertices)
    with pytest.raises(ValueError, match="at least 1"):
        meshbench.set_threads(0)


def test_written_mesh_reads_back(tmp_path):
    mesh = meshbench.mesh(tilted_plane(), voxel_size=0.1)
    for name in ("m.ply", "m.obj", "m.glb"):
        assert mesh.write(tmp_path / name) == (tmp_path / name).stat().st_size
    back = meshbench.read_mesh(tmp_path / "m.ply")
    np.testing.assert_array_equal(back.triangles, mesh.triangles)
    glb = meshbench.read_mesh(tmp_path / "m.glb")
    np.testing.assert_array_equal(glb.triangles.shape, mesh.triangles.shape)
    np.testing.assert_allclose(
        glb.vertices[glb.triangles], mesh.vertices[mesh.triangles], atol=1e-5
    )
    np.testing.assert_allclose(glb.face_normals, mesh.face_normals, atol=1e-6)
    (tmp_path / "cut.glb").write_bytes((tmp_path / "m.glb").read_bytes()[:100])
    with pytest.raises(ValueError, match="cut.glb"):
        meshbench.read_mesh(tmp_path / "cut.glb")
    with pytest.raises(ValueError, match=r"\.ply, \.obj or \.glb"):
        mesh.write(tmp_path / "m.stl")
    with pytest.raises(FileNotFoundError):
        mesh.write(tmp_path / "no" / "such" / "dir" / "m.ply")


def test_meshopt_glb_reads_back_as_the_plain_one(tmp_path):
    mesh = meshbench.mesh(tilted_plane(200_000), voxel_size=0.05)
    plain = mesh.write(tmp_path / "plain.glb")
    coded = mesh.write(tmp_path / "coded.glb", compression="meshopt")
    assert coded < plain
    assert b"EXT_meshopt_compression" in (tmp_path / "coded.glb").read_bytes()[:4096]
    a, b = meshbench.read_mesh(tmp_path / "plain.glb"), meshbench.read_mesh(tmp_path / "coded.glb")
    np.testing.assert_array_equal(a.triangles, b.triangles)
    np.testing.assert_array_equal(a.vertices, b.vertices)
    np.testing.assert_array_equal(a.face_normals, b.face_normals)
    with pytest.raises(ValueError, match="for .glb files"):
        mesh.write(tmp_path / "m.ply", compression="meshopt")
    with pytest.raises(ValueError, match="give 'meshopt' or None"):
        mesh.write(tmp_path / "m.glb", compression="draco")


def test_user_built_mesh_is_checked(tmp_path):
    with pytest.raises(ValueError, match="triangles"):
        meshbench.Mesh(np.zeros((3, 3)), [[0, 1, 5]]).write(tmp_path / "bad.ply")


def test_evaluate_gives_the_harness_columns():
    points = tilted_plane()
    mesh = meshbench.mesh(points, voxel_size=0.1)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        m = meshbench.evaluate(mesh, points, voxel_size=0.1, mesh_samples=20_000)
    assert m["triangles"] == len(mesh.triangles)
    assert 0 <= m["p2s_mean"] < 0.01 and m["coverage"] > 0.99
    assert m["s2p_mean"] < 0.05
    truth = meshbench.Mesh([[0, 0, 0], [2, 0, 0.2], [2, 2, 0.2], [0, 2, 0]], [[0, 1, 2], [0, 2, 3]])
    g = meshbench.evaluate(mesh, points, voxel_size=0.1, mesh_samples=20_000, truth=truth)
    assert g["gt_fscore"] > 0.9


def test_optional_viewers():
    mesh = meshbench.mesh(tilted_plane(2_000), voxel_size=0.1)
    for name, convert in (("open3d", mesh.to_open3d), ("trimesh", mesh.to_trimesh)):
        try:
            __import__(name)
        except ImportError:
            with pytest.raises(ImportError, match=f"pip install {name}"):
                convert()
            continue
        converted = convert()
        assert converted is not None
