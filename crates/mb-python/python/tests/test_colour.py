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
