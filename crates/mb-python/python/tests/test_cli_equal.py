"""The package's results equal the command line's: same triangles, same bytes of the PLY."""

import subprocess

import numpy as np
import pytest

import meshbench

METHODS = [m["name"] for m in meshbench.methods()]

# The 3DTK sample is 244k points in three scans; the slower meshers get its first scan only,
# so the whole comparison runs in a minute or two on two cores.
WHOLE = {"voxel-planes", "occupancy-cubes", "marching-cubes"}
VOXEL_SIZE = "0.1"


def cli_mesh(cli, sample, method, out, *extra):
    args = [str(cli), "mesh", str(sample), "-o", str(out), "-m", method, "-s", VOXEL_SIZE]
    subprocess.run(args + list(extra), check=True, capture_output=True)
    return out.read_bytes()


@pytest.mark.parametrize("method", METHODS)
def test_every_mesher_writes_the_cli_bytes(method, sample, cli, tmp_path):
    extra = [] if method in WHOLE else ["--end", "0"]
    expected = cli_mesh(cli, sample, method, tmp_path / "cli.ply", *extra)
    cloud = meshbench.read(sample, end=None if method in WHOLE else 0)
    mesh = meshbench.mesh(cloud, method, voxel_size=float(VOXEL_SIZE))
    mesh.write(tmp_path / "py.ply")
    got = (tmp_path / "py.ply").read_bytes()
    assert len(mesh.triangles) > 100, f"{method}: {len(mesh.triangles)} triangles"
    # Same triangles (read back through the CLI's reader), then the same bytes.
    back = meshbench.read_mesh(tmp_path / "cli.ply")
    np.testing.assert_array_equal(back.triangles, mesh.triangles)
    # The PLY stores float32 coordinates.
    np.testing.assert_array_equal(back.vertices, mesh.vertices.astype(np.float32))
    assert got == expected, f"{method}: the written PLY differs from the command line's"


def test_parameters_by_cli_names_give_cli_bytes(sample, cli, tmp_path):
    expected = cli_mesh(
        cli, sample, "voxel-planes", tmp_path / "cli.ply", "--window", "octant", "--fill", "lod",
        "--min-points", "5",
    )
    mesh = meshbench.mesh(
        meshbench.read(sample), voxel_size=0.1, window="octant", fill="lod", min_points=5
    )
    assert mesh.params["window"] == "octant" and mesh.params["fill"] == "lod"
    mesh.write(tmp_path / "py.ply")
    assert (tmp_path / "py.ply").read_bytes() == expected


def test_array_input_equals_cloud_input(sample):
    """One scan as a numpy array with its sensor origin meshes as the file does."""
    cloud = meshbench.read(sample, end=0)
    scan = cloud.scans[0]
    from_file = meshbench.mesh(cloud, voxel_size=0.1)
    for points in (scan.points, np.array(scan.points, dtype=np.float64)):
        from_array = meshbench.mesh(
            points, voxel_size=0.1, sensor_origin=scan.sensor_origin, intensity=scan.intensity
        )
        np.testing.assert_array_equal(from_array.triangles, from_file.triangles)
        np.testing.assert_array_equal(from_array.vertices, from_file.vertices)
        np.testing.assert_array_equal(from_array.face_normals, from_file.face_normals)


def test_read_gives_scans_with_poses(sample):
    cloud = meshbench.read(sample)
    assert len(cloud.scans) == 3 and len(cloud) == sum(len(s) for s in cloud.scans)
    for s in cloud.scans:
        assert s.world_from_scan.shape == (4, 4)
        assert s.sensor_origin is not None
        np.testing.assert_allclose(s.sensor_origin, s.world_from_scan[:3, 3])
    assert cloud.points.shape == (len(cloud), 3) and cloud.points.dtype == np.float64


def test_obj_written_as_the_cli_writes_it(sample, cli, tmp_path):
    expected = cli_mesh(cli, sample, "voxel-planes", tmp_path / "cli.obj")
    meshbench.mesh(meshbench.read(sample), voxel_size=0.1).write(tmp_path / "py.obj")
    assert (tmp_path / "py.obj").read_bytes() == expected
