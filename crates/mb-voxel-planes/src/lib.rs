//! # mb-voxel-planes: the incremental voxel-planes map and mesher
//!
//! The method of Ryde, Dhiman & Platt, "Voxel Planes: Rapid Visualization and Meshification of
//! Point Cloud Ensembles" (IROS 2013): a sparse map of voxels of edge `s`, each holding the
//! exact sufficient statistics of its points (count, Σu, Σuuᵀ relative to its corner, sensor
//! directions, attribute sums), meshed as one plane polygon per occupied voxel — the plane of a
//! 2x2x2 window of statistics through the voxel's centroid, cut from its cube — and re-meshed
//! incrementally where scans are inserted or removed. Sums are exact, so the map and its mesh do
//! not depend on point order, chunking, merges or thread count; voxels whose window has no
//! plane take one from the coarser levels `2s`, `4s`, `8s` ([`FillStrategy`]).
//!
//! The modules form layers, lowest first; a module imports only from its own layer or those
//! below (`layers.txt`, checked by `tests/layers.rs`):
//! `stats` (exact sums) | `eigen` (closed-form 3×3 solver) | `scene` (a simulated hall);
//! `key`; `error`; `block` (8×8×8 voxels: occupancy mask and packed statistics);
//! `map` (the store [`VoxelMap`]: insert, remove, merge, coarsen); `io` (its file format) |
//! `mesh` (window, fit, fill, plane–cube cut bounded by the voxel's points, triangulation,
//! the batch [`VoxelMap::mesh`]);
//! `incremental` ([`IncrementalMap`]: a map and the cache of its plane records, re-meshed where
//! it changed); `partition` (tiles of blocks and the halo meshing a tile reads:
//! [`partition::halo_blocks`]); `compact` (the `.vpz` file: quantised planes and deltas) |
//! `mesher` (the harness's meshers, one batch path on borrowed scans: [`VoxelPlanesBatch`]).
//!
//! Throughput: on the project's 2-core VM about 19 M points/s ingested on one thread (37 M on
//! two) and 0.85 M voxels/s meshed on one thread, polygons bounded by their points (the
//! simulated hall of [`scene`], s = 0.1 m;
//! `cargo bench -p mb-voxel-planes --bench voxel_planes -- 'ingest|mesh'`; figures and their
//! history in `benches/README.md`).
//!
//! ## Example
//! ```
//! use mb_voxel_planes::{IncrementalMap, MeshParams, PointAttributes};
//! use nalgebra::Point3;
//!
//! // A noiseless tilted plane z = 0.2 x + 0.05, seen from above.
//! let pts: Vec<Point3<f64>> = (0..10_000)
//!     .map(|i| {
//!         let (x, y) = ((i % 100) as f64 * 0.01, (i / 100) as f64 * 0.01);
//!         Point3::new(x, y, 0.2 * x + 0.05)
//!     })
//!     .collect();
//! let mut map = IncrementalMap::with_voxel_size(0.1)?;
//! map.insert(&pts, Some(Point3::new(0.5, 0.5, 3.0)), PointAttributes::default())?;
//! let params = MeshParams::default();
//! let delta = map.update(&params);
//! let polys = map.polygons().polygons;
//! assert_eq!(delta.changed.len(), polys.len());
//! for p in &polys {
//!     assert!(p.normal.z > 0.0); // oriented towards the sensor
//!     for v in p.vertices() {
//!         // On the plane, to the rounding of coordinates (s/65536).
//!         assert!((v.z - (0.2 * v.x + 0.05)).abs() < 1e-5);
//!     }
//! }
//! assert_eq!(polys, map.map().mesh(&params).polygons); // incremental == batch
//! let mesh = map.current_mesh();
//! // Each polygon is bounded by its points (±√3σ in the plane): ten points 1 cm apart per
//! // voxel edge span 0.095 of the 0.1 m cube, so the mesh is about 0.95² of the plane's
//! // 1.02 m² over the whole cubes.
//! assert!(mesh.validate().is_ok() && (mesh.area() - 0.904).abs() < 0.01);
//! # Ok::<(), mb_voxel_planes::VoxelMapError>(())
//! ```

mod block;
pub mod compact;
pub mod eigen;
pub mod error;
pub mod incremental;
pub mod io;
pub mod key;
pub mod map;
pub mod mesh;
pub mod mesher;
pub mod partition;
pub mod scene;
pub mod stats;

pub use eigen::{sym3_eigen, sym3_min_eigen, SymEigen3};
pub use error::VoxelMapError;
pub use incremental::{IncrementalMap, MeshDelta};
pub use key::VoxelKey;
pub use map::{Contribution, PointAttributes, VoxelMap};
pub use mesh::{
    polygons_to_mesh, Extent, FaceScalars, FillStrategy, MeshParams, PlanarityClass, PlaneSource,
    Polygon, VoxelPolygons, WindowMode, DEFAULT_EXTENT_FLOOR, DEFAULT_EXTENT_SIGMA,
    DEFAULT_FILL_EXTENT_SIGMA, MAX_FILL_LEVELS, MAX_POLYGON_VERTICES,
};
pub use mesher::{
    ScanSlices, VoxelPlanesBatch, VoxelPlanesFactory, VoxelPlanesIncremental, VoxelPlanesMesher,
    VoxelPlanesStreaming,
};
pub use partition::{halo_blocks, TileId, TileSummary, Tiling};
pub use stats::{AttrSums, VoxelStats};
