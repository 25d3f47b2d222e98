"""Type stubs of the meshbench package (see the module docstrings for the full text)."""

from os import PathLike
from typing import Any, Dict, Iterable, Iterator, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, PathLike]
_Points = Union[npt.ArrayLike, "Cloud"]
_Origin = Optional[Union[Sequence[float], npt.NDArray[np.floating]]]

class Mesh:
    """A triangle mesh as numpy arrays."""

    vertices: npt.NDArray[np.float64]
    """Vertex positions, V x 3 float64."""
    triangles: npt.NDArray[np.uint32]
    """Vertex indices, T x 3 uint32."""
    face_normals: Optional[npt.NDArray[np.float32]]
    """Unit normal per triangle, T x 3 float32, or None."""
    face_colors: Optional[npt.NDArray[np.uint8]]
    """RGB per triangle, T x 3 uint8, or None."""
    face_scalars: Dict[str, npt.NDArray[np.float32]]
    """Named per-triangle values, each (T,) float32."""
    timings: Dict[str, float]
    """Seconds per phase of the mesher."""
    counters: Dict[str, float]
    """The mesher's counters."""
    params: Dict[str, Any]
    """The mesher's parameters, defaults filled in."""
    method: Optional[str]
    """The mesher's registered name."""
    georef_offset: npt.NDArray[np.float64]
    """Offset to add to the vertices for georeferenced coordinates, (3,) float64."""
    def __init__(
        self,
        vertices: npt.ArrayLike,
        triangles: npt.ArrayLike,
        face_normals: Optional[npt.ArrayLike] = ...,
        face_colors: Optional[npt.ArrayLike] = ...,
        face_scalars: Optional[Dict[str, npt.ArrayLike]] = ...,
        *,
        timings: Optional[Dict[str, float]] = ...,
        counters: Optional[Dict[str, float]] = ...,
        params: Optional[Dict[str, Any]] = ...,
        method: Optional[str] = ...,
        georef_offset: Optional[npt.ArrayLike] = ...,
    ) -> None:
        """A mesh from arrays."""
    def __len__(self) -> int:
        """Number of triangles."""
    def write(self, path: _Path, ascii: bool = ..., compression: Optional[str] = ...) -> int:
        """Write .ply (binary or ASCII), .obj or .glb (compression="meshopt": EXT_meshopt_compression)
        atomically; returns the bytes written."""
    def to_open3d(self) -> Any:
        """As an open3d.geometry.TriangleMesh (needs Open3D)."""
    def to_trimesh(self) -> Any:
        """As a trimesh.Trimesh (needs trimesh)."""

class Scan:
    """One scan of a Cloud: points in the world frame, pose, sensor origin."""

    @property
    def name(self) -> str:
        """The scan's name (file stem)."""
    @property
    def points(self) -> npt.NDArray[np.float64]:
        """Points in the world frame, N x 3 float64 (read-only)."""
    @property
    def intensity(self) -> Optional[npt.NDArray[np.float32]]:
        """Intensity per point or None."""
    @property
    def temperature(self) -> Optional[npt.NDArray[np.float32]]:
        """Temperature (deg C) per point or None."""
    @property
    def colors(self) -> Optional[npt.NDArray[np.uint8]]:
        """RGB per point (N x 3 uint8) or None."""
    @property
    def normals(self) -> Optional[npt.NDArray[np.float32]]:
        """Unit normal per point (N x 3 float32) or None."""
    @property
    def sensor_origin(self) -> Optional[npt.NDArray[np.float64]]:
        """The sensor's position in the world frame, (3,), or None."""
    @property
    def world_from_scan(self) -> npt.NDArray[np.float64]:
        """The scan's pose, a 4 x 4 homogeneous matrix."""
    def __len__(self) -> int:
        """Number of points."""

class Cloud:
    """What read() returns: every scan with its pose and sensor origin."""

    @property
    def points(self) -> npt.NDArray[np.float64]:
        """All points of all scans, N x 3 float64 (read-only)."""
    @property
    def intensity(self) -> Optional[npt.NDArray[np.float32]]:
        """Intensity per point, or None unless every scan has it."""
    @property
    def temperature(self) -> Optional[npt.NDArray[np.float32]]:
        """Temperature per point, or None unless every scan has it."""
    @property
    def colors(self) -> Optional[npt.NDArray[np.uint8]]:
        """RGB per point, or None unless every scan has it."""
    @property
    def normals(self) -> Optional[npt.NDArray[np.float32]]:
        """Unit normal per point, or None unless every scan has it."""
    @property
    def scans(self) -> List[Scan]:
        """The scans, in acquisition order."""
    @property
    def georef_offset(self) -> npt.NDArray[np.float64]:
        """Offset to add to the points for the file's coordinates."""
    @property
    def format(self) -> str:
        """The format the reader detected."""
    @property
    def dropped_nonfinite(self) -> int:
        """Points dropped for a NaN/Inf coordinate."""
    @property
    def warnings(self) -> List[str]:
        """The reader's warnings."""
    def __len__(self) -> int:
        """Number of points."""

class Polygons:
    """Voxel-planes polygons, one per voxel, sorted by voxel key, stored ragged."""

    @property
    def keys(self) -> npt.NDArray[np.int32]:
        """Voxel key (i, j, k) per polygon, P x 3 int32."""
    @property
    def offsets(self) -> npt.NDArray[np.int64]:
        """Start of each polygon's vertices in `vertices`, (P+1,) int64."""
    @property
    def vertices(self) -> npt.NDArray[np.float64]:
        """Every polygon's vertices, V x 3 float64."""
    @property
    def normals(self) -> npt.NDArray[np.float64]:
        """Unit normal per polygon, P x 3 float64."""
    @property
    def planarity(self) -> npt.NDArray[np.float32]:
        """Planarity per polygon, (P,) float32."""
    @property
    def classes(self) -> npt.NDArray[np.uint8]:
        """0 planar, 1 linear, 2 scattered, (P,) uint8."""
    @property
    def window_points(self) -> npt.NDArray[np.uint32]:
        """Points in each polygon's window, (P,) uint32."""
    @property
    def plane_source(self) -> Optional[npt.NDArray[np.float32]]:
        """Where each plane came from (0 window, 1-4 fill levels, -1 splat) or None."""
    @property
    def intensity(self) -> Optional[npt.NDArray[np.float32]]:
        """Mean intensity per polygon or None."""
    @property
    def temperature(self) -> Optional[npt.NDArray[np.float32]]:
        """Mean temperature per polygon or None."""
    def to_mesh(self) -> Mesh:
        """The polygons fan-triangulated, as the map's mesh() triangulates."""
    def apply(self, delta: "MapDelta") -> "Polygons":
        """These polygons with a delta applied."""
    def __len__(self) -> int:
        """Number of polygons."""

class MapDelta:
    """The change one VoxelMap.update() made to the map's polygons."""

    @property
    def changed(self) -> Polygons:
        """Polygons new or different, sorted by key."""
    @property
    def deleted(self) -> npt.NDArray[np.int32]:
        """Keys of the voxels that lost their polygon, D x 3 int32."""
    @property
    def recomputed(self) -> int:
        """Windows re-solved by the update."""
    @property
    def full(self) -> bool:
        """Whether the update re-meshed the whole map."""

class VoxelMap:
    """The incremental voxel-planes map (Ryde, Dhiman & Platt 2013)."""

    def __init__(self, voxel_size: float, **params: Any) -> None:
        """An empty map; params by the command line's names (window, fill, ...)."""
    def insert(
        self,
        points: npt.ArrayLike,
        sensor_origin: _Origin = ...,
        *,
        intensity: Optional[npt.ArrayLike] = ...,
        temperature: Optional[npt.ArrayLike] = ...,
        colors: Optional[npt.ArrayLike] = ...,
        keep: bool = ...,
        strict_nonfinite: bool = ...,
    ) -> int:
        """Insert a sweep; returns its scan id for remove()."""
    def remove(self, scan_id: int) -> None:
        """Remove a scan inserted with keep=True, exactly."""
    def update(self) -> MapDelta:
        """Re-mesh what changed since the last update; returns the change."""
    def polygons(self) -> Polygons:
        """The polygons as of the last update."""
    def mesh(self) -> Mesh:
        """The whole map meshed now (batch)."""
    def coarsen(self) -> "VoxelMap":
        """A new map of voxels twice as large."""
    def save(self, path: _Path) -> None:
        """Save the statistics (atomic, versioned binary)."""
    @staticmethod
    def load(path: _Path, **params: Any) -> "VoxelMap":
        """Load a map saved by save()."""
    def to_bytes(self) -> bytes:
        """The map's bytes (the format of save())."""
    @staticmethod
    def from_bytes(data: bytes, **params: Any) -> "VoxelMap":
        """A map from to_bytes() bytes, with meshing parameters."""
    def merge(self, other: "VoxelMap") -> None:
        """Add another map's statistics (same voxel size and parameters)."""
    def merged(self, other: "VoxelMap") -> "VoxelMap":
        """A new map of both maps' statistics; neither is changed."""
    def insert_file(
        self,
        path: Union[str, PathLike],
        chunk_points: int = ...,
        *,
        shift: Optional[npt.ArrayLike] = ...,
        format: Optional[str] = ...,
        columns: Optional[str] = ...,
        strict_nonfinite: bool = ...,
        reflectance_is_temperature: bool = ...,
        sensor_origin: Optional[npt.ArrayLike] = ...,
    ) -> int:
        """Stream a file into the map as read_chunks reads it; returns the points inserted."""
    @property
    def halo_blocks(self) -> int:
        """Blocks of halo that meshing a tile reads (0 or 1)."""
    def restrict(
        self, tile: Tuple[int, int, int], tile_blocks: int, halo: Optional[int] = ...
    ) -> "VoxelMap":
        """The tile and its halo, with the map's global sums."""
    def split_tiles(
        self, tile_blocks: int, halo: Optional[int] = ...
    ) -> Dict[Tuple[int, int, int], "VoxelMap"]:
        """Per-tile pieces (each voxel in its tile and the halos holding it)."""
    def global_part(self) -> "VoxelMap":
        """No voxels; the map's global sums (unseen points, attribute flags)."""
    def mesh_tile(self, tile: Tuple[int, int, int], tile_blocks: int) -> Mesh:
        """The whole mesh's triangles in one tile."""
    def compact_tile(
        self,
        tile: Tuple[int, int, int],
        tile_blocks: int,
        georef_offset: Tuple[float, float, float] = ...,
    ) -> bytes:
        """The .vpz bytes of one tile's planes (fixed quantisation bits, the same for every tile)."""
    def tiles(self, tile_blocks: int) -> List[Dict[str, Any]]:
        """The occupied tiles with counts and bounds."""
    def __len__(self) -> int:
        """Number of occupied voxels."""
    @property
    def voxel_size(self) -> float:
        """Voxel edge in metres."""
    @property
    def point_count(self) -> int:
        """Points in the map."""
    @property
    def map_bytes(self) -> int:
        """Bytes of the voxel statistics."""
    @property
    def cache_bytes(self) -> int:
        """Bytes of the incremental mesh cache."""
    @property
    def kept_bytes(self) -> int:
        """Bytes kept for remove()."""
    @property
    def memory_bytes(self) -> int:
        """map_bytes + cache_bytes + kept_bytes."""
    @property
    def scan_ids(self) -> List[int]:
        """Ids of the scans that can be removed."""
    @property
    def params(self) -> Dict[str, Any]:
        """The meshing parameters, resolved."""

def mesh(
    points: _Points,
    method: str = ...,
    voxel_size: Optional[float] = ...,
    sensor_origin: _Origin = ...,
    **params: Any,
) -> Mesh:
    """Mesh a point cloud with a registered method."""

def methods() -> List[Dict[str, Any]]:
    """Every registered mesher with its parameters."""

def read(
    path: _Path,
    *,
    format: Optional[str] = ...,
    columns: Optional[str] = ...,
    start: Optional[int] = ...,
    end: Optional[int] = ...,
    strict_nonfinite: bool = ...,
    reflectance_is_temperature: bool = ...,
    sensor_origin: _Origin = ...,
) -> Cloud:
    """Read a point-cloud file or a 3DTK scan folder."""

def read_mesh(path: _Path) -> Mesh:
    """Read a triangle mesh from a PLY or GLB file."""

def evaluate(
    mesh: Any,
    points: _Points,
    voxel_size: Optional[float] = ...,
    *,
    max_error_points: int = ...,
    mesh_samples: int = ...,
    seed: int = ...,
    truth: Optional[Any] = ...,
) -> Dict[str, float]:
    """The harness's metrics of a mesh against its input points."""

def set_threads(threads: Optional[int] = ...) -> None:
    """Set the number of worker threads (None: one per core)."""

def get_threads() -> int:
    """The number of worker threads."""


class Chunk(NamedTuple):
    """One chunk of points of read_chunks()."""

    positions: npt.NDArray[np.float64]
    scan: str
    scan_index: int
    sensor_origin: Optional[npt.NDArray[np.float64]]
    intensity: Optional[npt.NDArray[np.float32]]
    temperature: Optional[npt.NDArray[np.float32]]
    georef_offset: npt.NDArray[np.float64]
    first_point: int

def read_chunks(
    path: _Path, chunk_points: int = ..., *, shift: _Origin = ..., **options: Any
) -> Iterator[Chunk]:
    """Read any input chunk by chunk over the streaming readers."""
