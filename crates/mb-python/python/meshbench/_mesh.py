"""The :class:`Mesh` every mesher returns."""

import numpy as np

from . import _native


class Mesh:
    """A triangle mesh as numpy arrays.

    Attributes
    ----------
    vertices : (V, 3) float64
        Vertex positions (metres, the input's frame).
    triangles : (T, 3) uint32
        Vertex indices of each triangle, counter-clockwise seen from its normal's side.
    face_normals : (T, 3) float32 or None
        Unit normal of each triangle, oriented towards the sensor where one was given.
    face_colors : (T, 3) uint8 or None
        RGB of each triangle.
    face_scalars : dict of str to (T,) float32
        Named per-triangle values (``planarity``, ``intensity``, ``temperature``, ...).
    timings : dict of str to float
        Seconds per phase of the mesher (``accumulate``, ``window``, ``fit``, ...).
    counters : dict of str to float
        The mesher's counters (``occupied_voxels``, ``polygons``, ...).
    params : dict
        The mesher's parameters, defaults filled in.
    method : str or None
        The mesher's registered name.
    georef_offset : (3,) float64
        Offset to add to ``vertices`` to get georeferenced coordinates back (zero unless the
        reader shifted large coordinates to a local origin).
    """

    __slots__ = (
        "vertices",
        "triangles",
        "face_normals",
        "face_colors",
        "face_scalars",
        "timings",
        "counters",
        "params",
        "method",
        "georef_offset",
    )

    def __init__(
        self,
        vertices,
        triangles,
        face_normals=None,
        face_colors=None,
        face_scalars=None,
        *,
        timings=None,
        counters=None,
        params=None,
        method=None,
        georef_offset=None,
    ):
        """A mesh from arrays (converted to float64 vertices and uint32 triangles)."""
        self.vertices = np.ascontiguousarray(vertices, dtype=np.float64).reshape(-1, 3)
        self.triangles = np.ascontiguousarray(triangles, dtype=np.uint32).reshape(-1, 3)
        self.face_normals = (
            None if face_normals is None else np.ascontiguousarray(face_normals, dtype=np.float32)
        )
        self.face_colors = (
            None if face_colors is None else np.ascontiguousarray(face_colors, dtype=np.uint8)
        )
        self.face_scalars = {
            k: np.ascontiguousarray(v, dtype=np.float32) for k, v in (face_scalars or {}).items()
        }
        self.timings = dict(timings or {})
        self.counters = dict(counters or {})
        self.params = dict(params or {})
        self.method = method
        self.georef_offset = (
            np.zeros(3) if georef_offset is None else np.asarray(georef_offset, dtype=np.float64)
        )

    @classmethod
    def _from_native(cls, d):
        """A mesh from the native module's dict of arrays (no copy)."""
        m = cls.__new__(cls)
        m.vertices = d["vertices"]
        m.triangles = d["triangles"]
        m.face_normals = d.get("face_normals")
        m.face_colors = d.get("face_colors")
        m.face_scalars = d.get("face_scalars", {})
        m.timings = dict(d.get("timings", []))
        m.counters = d.get("counters", {})
        m.params = d.get("params", {})
        m.method = d.get("method")
        offset = d.get("georef_offset")
        m.georef_offset = np.zeros(3) if offset is None else offset
        return m

    def __len__(self):
        """Number of triangles."""
        return len(self.triangles)

    def __repr__(self):
        name = f"{self.method}: " if self.method else ""
        return f"Mesh({name}{len(self.vertices)} vertices, {len(self.triangles)} triangles)"

    def write(self, path, ascii=False, compression=None):
        """Write the mesh to ``path`` (``.ply`` binary, or ASCII with ``ascii=True``; ``.obj``;
        ``.glb``, glTF binary with exact face colours; ``compression="meshopt"`` codes a GLB
        with EXT_meshopt_compression, lossless, in 35-60 % of the bytes) with the command
        line's writers, atomically (a complete file or none). Returns the number of bytes written."""
        return _native.write_mesh(self, str(path), ascii, compression)

    def to_open3d(self):
        """The mesh as an ``open3d.geometry.TriangleMesh`` (needs Open3D installed)."""
        try:
            import open3d as o3d
        except ImportError as e:
            raise ImportError("Mesh.to_open3d() needs Open3D: pip install open3d") from e
        m = o3d.geometry.TriangleMesh(
            o3d.utility.Vector3dVector(self.vertices),
            o3d.utility.Vector3iVector(self.triangles.astype(np.int32)),
        )
        if self.face_normals is not None:
            m.triangle_normals = o3d.utility.Vector3dVector(self.face_normals.astype(np.float64))
        return m

    def to_trimesh(self):
        """The mesh as a ``trimesh.Trimesh`` (needs trimesh installed; vertices not merged)."""
        try:
            import trimesh
        except ImportError as e:
            raise ImportError("Mesh.to_trimesh() needs trimesh: pip install trimesh") from e
        return trimesh.Trimesh(
            vertices=self.vertices,
            faces=self.triangles,
            face_normals=self.face_normals,
            process=False,
        )
