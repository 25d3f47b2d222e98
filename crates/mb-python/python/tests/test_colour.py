"""Colour read from a file reaches every mesher's faces from Python: voxel planes through its
per-voxel colour sums, the other meshers from the input points."""

import numpy as np
import pytest

import meshbench

RED = (200, 30, 30)
BLUE = (30, 30, 200)


def write_coloured_plane(path, n=20000, seed=3):
    """An ASCII PLY of a noisy 2 x 2 m floor, red where x < 1 and blue elsewhere."""
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0.0, 2.0, n), rng.uniform(0.0, 2.0, n)
    z = rng.normal(0.0, 0.002, n)
    rows = []
    for i in range(n):
        r, g, b = RED if x[i] < 1.0 else BLUE
        rows.append(f"{x[i]:.6f} {y[i]:.6f} {z[i]:.6f} {r} {g} {b}")
    header = [
        "ply",
        "format ascii 1.0",
        f"element vertex {len(rows)}",
        "property float x",
        "property float y",
        "property float z",
        "property uchar red",
        "property uchar green",
        "property uchar blue",
        "end_header",
    ]
    path.write_text("\n".join(header + rows) + "\n")


@pytest.mark.parametrize("method", ["voxel-planes", "marching-cubes", "occupancy-cubes"])
def test_faces_take_the_colour_of_their_points(tmp_path, method):
    path = tmp_path / "floor.ply"
    write_coloured_plane(path)
    cloud = meshbench.read(path, sensor_origin=(1.0, 1.0, 3.0))
    assert cloud.colors is not None
    m = meshbench.mesh(cloud, method=method, voxel_size=0.1)
    assert m.face_colors is not None, method
    assert m.face_colors.shape == (len(m.triangles), 3)
    centroid_x = m.vertices[m.triangles].mean(axis=1)[:, 0]
    # Away from the seam (one cell either side) a face is the colour of its side.
    left, right = centroid_x < 0.85, centroid_x > 1.15
    assert left.sum() > 0 and right.sum() > 0
    assert np.abs(m.face_colors[left].astype(int) - RED).max() <= 1, method
    assert np.abs(m.face_colors[right].astype(int) - BLUE).max() <= 1, method


def coloured_floor_arrays(n=20000, seed=3):
    """The floor of write_coloured_plane as arrays: points and uint8 colours."""
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0.0, 2.0, n), rng.uniform(0.0, 2.0, n)
    points = np.column_stack([x, y, rng.normal(0.0, 0.002, n)])
    colors = np.where((x < 1.0)[:, None], RED, BLUE).astype(np.uint8)
    return points, colors


@pytest.mark.parametrize("as_float", [False, True])
@pytest.mark.parametrize("method", ["voxel-planes", "marching-cubes"])
def test_colours_of_numpy_points(method, as_float):
    points, colors = coloured_floor_arrays()
    given = colors / 255.0 if as_float else colors
    m = meshbench.mesh(points, method=method, voxel_size=0.1, sensor_origin=(1.0, 1.0, 3.0), colors=given)
    assert m.face_colors is not None, method
    centroid_x = m.vertices[m.triangles].mean(axis=1)[:, 0]
    left, right = centroid_x < 0.85, centroid_x > 1.15
    assert np.abs(m.face_colors[left].astype(int) - RED).max() <= 1, method
    assert np.abs(m.face_colors[right].astype(int) - BLUE).max() <= 1, method


def test_colours_inserted_into_a_map_equal_the_batch():
    points, colors = coloured_floor_arrays()
    vmap = meshbench.VoxelMap(0.1)
    for part in np.array_split(np.arange(len(points)), 4):
        vmap.insert(points[part], (1.0, 1.0, 3.0), colors=colors[part])
    batch = meshbench.mesh(points, voxel_size=0.1, sensor_origin=(1.0, 1.0, 3.0), colors=colors)
    np.testing.assert_array_equal(vmap.mesh().face_colors, batch.face_colors)


@pytest.mark.parametrize(
    "colors, message",
    [
        (np.zeros((5, 3), np.uint8), r"one r, g, b row per point \(10, 3\)"),
        (np.full((10, 3), 300, np.int32), r"row 0 \(red\) is 300.*0 to 255"),
        (np.where(np.arange(30).reshape(10, 3) == 22, 1.5, 0.5), r"row 7 \(green\) is 1.5.*0 to 1"),
        (np.where(np.arange(30).reshape(10, 3) == 5, np.nan, 0.5), r"row 1 \(blue\) is NaN"),
    ],
)
def test_bad_colours_say_where(colors, message):
    points = np.random.default_rng(1).uniform(0, 1, (10, 3))
    with pytest.raises(ValueError, match=message):
        meshbench.mesh(points, voxel_size=0.1, colors=colors)
