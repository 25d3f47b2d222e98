"""meshbench: surface meshes from point clouds, for numpy.

The meshers of the meshbench tools (voxel planes, its incremental map, Poisson, greedy
projection, ball pivoting, marching cubes, ...), their readers and writers and the
harness's metrics, with the command line's parameter names and error messages.

>>> import numpy as np, meshbench
>>> xy = np.random.default_rng(1).uniform(0, 2, size=(20_000, 2))
>>> points = np.column_stack([xy, 0.1 * xy[:, 0]])
>>> mesh = meshbench.mesh(points, voxel_size=0.1, sensor_origin=(1, 1, 3))
>>> bool((mesh.face_normals[:, 2] > 0).all())
True

Arrays in: an N x 3 C-contiguous float64 (or float32) array is read in place; other layouts
are converted once; wrong shapes and non-numeric dtypes raise ``ValueError``/``TypeError``.
NaN/Inf points are dropped with a ``UserWarning`` as the command line's readers drop them
(``strict_nonfinite=True`` raises instead). The GIL is released while a call computes;
Ctrl-C raises ``KeyboardInterrupt``; ``set_threads(n)`` sizes the worker pool.
"""

from typing import Any, NamedTuple

from . import _native
from ._mesh import Mesh
from ._native import (
    Cloud,
    MapDelta,
    Polygons,
    Scan,
    VoxelMap,
    evaluate,
    get_threads,
    methods,
    read,
    set_threads,
)

__version__: str = _native.__version__

__all__ = [
    "Cloud",
    "MapDelta",
    "Mesh",
    "Polygons",
    "Scan",
    "VoxelMap",
    "evaluate",
    "get_threads",
    "mesh",
    "methods",
    "read",
    "read_chunks",
    "read_mesh",
    "set_threads",
    "Chunk",
]


def mesh(points, method="voxel-planes", voxel_size=None, sensor_origin=None, **params):
    """Mesh a point cloud with a registered method; returns a :class:`Mesh`.

    ``points`` is an N x 3 array of x, y, z (float64 read in place, float32 or anything
    else converted once) or a :class:`Cloud` from :func:`read` (meshed exactly as
    ``meshbench mesh FILE`` meshes it: every scan with its own sensor origin).
    ``voxel_size`` (metres) is the common scale of every method (``--voxel-size``);
    ``sensor_origin`` (x, y, z) orients the normals. Further keyword arguments are the
    method's parameters by their command-line names (``window="octant"``, ``min_points=4``,
    ``fill="lod"``, ...; see :func:`methods`), plus ``intensity=``/``temperature=`` (one
    value per point), ``colors=`` (N x 3: uint8 0-255, or floats in [0, 1] as Open3D keeps
    them) and ``strict_nonfinite=``. Unknown names and bad values raise
    ``ValueError`` with the command line's message.
    """
    return _native.mesh(points, method, voxel_size, sensor_origin, **params)


def read_mesh(path):
    """Read a triangle mesh from a PLY file (meshbench's own, PCL's, VTK's, Open3D's) or a
    glTF binary ``.glb`` (world coordinates, node transforms applied).

    Polygons are fan-triangulated; face normals, colours and scalar face properties are kept.
    """
    return _native.read_mesh(path)


class Chunk(NamedTuple):
    """One chunk of points of an input read by :func:`read_chunks`."""

    positions: Any
    """N x 3 float64 points in the world frame (shifted to the local origin)."""
    scan: str
    """The name of the chunk's scan."""
    scan_index: int
    """The index of the scan in its input."""
    sensor_origin: Any
    """The scan's sensor position, a (3,) float64 array, or None."""
    intensity: Any
    """Per-point intensity (float32) or None."""
    temperature: Any
    """Per-point temperature (float32) or None."""
    georef_offset: Any
    """Offset to add to ``positions`` to get the file's coordinates back."""
    first_point: int
    """Index of the chunk's first point among its scan's points."""


def read_chunks(path, chunk_points=65536, *, shift=None, **options):
    """Read a point-cloud file (any format of :func:`read`) or a 3DTK folder chunk by chunk.

    Yields :class:`Chunk` s of at most ``chunk_points`` points, in file order, with their
    scan's name and sensor origin and their attributes, over the command line's streaming
    readers: the whole cloud is never in memory. The points are shifted to the local origin
    :func:`read` would choose (decided by the first point), unless ``shift`` gives one
    (``(0, 0, 0)``: none) — pass the first file's ``georef_offset`` to read several files in
    one frame. Concatenated, the chunks' positions are ``read(path).points``. ``options`` are
    :func:`read`'s (``format``, ``columns``, ``strict_nonfinite``, ...).
    """
    for t in _native.read_chunks(path, chunk_points, shift=shift, **options):
        yield Chunk(*t)
