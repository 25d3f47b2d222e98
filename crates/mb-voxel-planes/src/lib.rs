//! # mb-voxel-planes: the incremental voxel-planes map and mesher
//!
//! The method of Ryde, Dhiman & Platt, "Voxel Planes: Rapid Visualization and Meshification of
//! Point Cloud Ensembles" (IROS 2013), built to be exact, fast and incremental.
//!
//! * **The map** ([`VoxelMap`]): sparse voxels of edge `s`, key `floor(p/s)` ([`VoxelKey`]).
//!   Each voxel keeps the sufficient statistics of its points ([`VoxelStats`]: count, Σu, Σuuᵀ
//!   in f64, *relative to the voxel's own corner, in voxel units*, so a 5·10⁶ m offset costs no
//!   precision), a running sum of unit directions towards the sensor (orientation), and
//!   attribute sums ([`AttrSums`]: intensity, temperature) when scans carry them. Voxels are
//!   stored in blocks of 8×8×8: per occupied block a 512-bit occupancy mask and the occupied
//!   voxels' statistics packed in local order, so keys are implicit (92 bytes per voxel on the
//!   hall below, statistics included) and a voxel's 26 neighbours are a mask test and a
//!   popcount away. Scans are
//!   [inserted](VoxelMap::insert_scan) and [removed](VoxelMap::remove_scan) exactly (sums are
//!   additive), [coarsened](VoxelMap::coarsen) to `2s` by merging 2x2x2 blocks, and
//!   [saved](VoxelMap::save)/[loaded](VoxelMap::load) in a compact versioned binary format
//!   (module [`io`]).
//! * **The mesher** ([`VoxelMap::mesh`], [`VoxelMap::update`]): per occupied voxel, merge a 2x2x2
//!   window of statistics ([`WindowMode`]: `single`, `anchored`, `octant`), fit the plane through
//!   the voxel's own centroid with the smallest-eigenvalue normal of the window (closed-form
//!   solver, [`sym3_min_eigen`], tested against nalgebra), orient it towards the sensor, cut the
//!   voxel's cube into a convex 3–6-gon ([`Polygon`]) and fan-triangulate it. Minimum-points
//!   guard, planarity score and class ([`PlanarityClass`]), optional skipping of non-planar voxels.
//! * **Incremental**: inserts and removals mark voxels dirty; [`VoxelMap::update`] re-solves only
//!   the windows that contain a dirty voxel and returns a [`MeshDelta`] (changed and deleted
//!   polygons); the whole current mesh is [`VoxelMap::current_mesh`]. After `update` the cached
//!   polygons equal `mesh()` of the same map *bit for bit* (one window function serves both
//!   paths, merging neighbours in a fixed order), and equal a batch build over the surviving
//!   points within 1e-9 s (tested under random insert/remove sequences).
//! * **Harness entry**: [`VoxelPlanesFactory`] (`voxel-planes`; parameters `window`,
//!   `min_points`, `planarity_min`, `skip_nonplanar`; the voxel size is
//!   `MesherSettings::voxel_size`), whose incremental mesher wraps the map.
//!
//! ## How it differs from its neighbours
//! Marching cubes (mb-marching-cubes) contours a distance field sampled on a grid; greedy
//! projection (mb-greedy-projection) keeps every input point as a vertex. Voxel planes keeps no
//! points at all — about 92 bytes per voxel — and emits one polygon per voxel, so its
//! output size follows the surface area, not the point count, and its state can be updated,
//! corrected (remove a scan, re-insert it with a new pose) and merged at any time.
//!
//! ## Determinism
//! Points are accumulated in fixed chunks of 32,768 points, merged into 32 fixed shards in chunk
//! order, and meshed block by block in key order (block-major, [`VoxelKey`]'s `Ord`: the
//! storage order); no float sum depends on the rayon thread count.
//! The mesh is byte-identical for 1, 2 and 8 threads (tested), and sorted by voxel key.
//!
//! ## Default window
//! `octant`, chosen from measured mean point-to-surface error (s = 0.1 m, error in units of s,
//! points without a polygon nearby count as s; `cargo run --release -p mb-voxel-planes
//! --example window_error`):
//!
//! | data | single | anchored | octant |
//! |---|---|---|---|
//! | 3DTK sample, 3 real scans (244k points) | 0.122 | 0.085 | **0.081** |
//! | simulated hall, 1M points, 2 mm range noise | 0.296 | 0.040 | **0.039** |
//! | simulated hall, 1M points, 1 cm range noise | 0.314 | 0.060 | **0.057** |
//! | sphere r = 1 m, 1 cm noise | **0.067** | 0.070 | 0.070 |
//! | sphere r = 1 m, no noise | **0.005** | 0.016 | 0.014 |
//!
//! `single` wins only on dense, noiseless synthetic shapes (the window blurs curvature); on
//! scanner data most voxels are too sparse for a plane of their own and the window rescues them.
//! Zero-noise sphere and cylinder stay below 2 % of s with every mode (test).
//!
//! ## Performance
//! About 37 M points per second ingested into a fresh map and 3 M voxels per second meshed,
//! on one core of the project's 2-core x86-64 VM (`cargo bench -p mb-voxel-planes --bench
//! voxel_planes -- 'ingest|mesh'`, the simulated hall of [`scene`] at s = 0.1 m, points in scan
//! order). The figures per case, their targets and their history are in `benches/README.md`.
//!
//! * **Storage** (module `block`): voxels live in 8×8×8 blocks — a 512-bit occupancy mask,
//!   per-word ranks and the occupied voxels' statistics packed in local order — held in a
//!   `Vec` per shard with a compact key → position table. The key is implicit, so a voxel costs
//!   its 88 bytes of statistics plus a share of its block; a neighbour is a mask test and a
//!   popcount, across a block face one lookup per block and neighbour, cached.
//! * **Ingest** (module `map`): per 32,768-point chunk, runs of points in one voxel are summed
//!   in place (a direct-mapped cache of recent voxels in front of the chunk's hash table;
//!   validation fused into the same pass; an exact branch-free `floor`). Points in existing
//!   voxels merge in place; new voxels are grouped per block by a counting sort and each touched
//!   block is rebuilt once.
//! * **Full mesh** (module `mesh`): blocks sorted by key, solved block by block on all threads
//!   (window merge with shift terms collected per axis, closed-form eigen-solve, plane–cube cut
//!   by a 256-case table of edge cycles, the general cut only within 1e-9 of a corner); each
//!   polygon is cut straight into the output of its run of blocks and the runs are joined in
//!   parallel. The neighbouring blocks are found by nine cursors that walk the sorted block
//!   list in step, one per row of blocks, rather than by hash lookups.
//! * **Incremental** (module `incremental`): changed voxels become per-block bit masks, dilated
//!   by the window's reach with word shifts; a window is re-solved only if its voxel or one of
//!   its neighbours in the window changed; the cache (owned by the map) keeps per voxel the
//!   64-byte plane record a polygon is cut from, updated in place per block. Nothing iterates
//!   over the map, so the cost follows the scan: about 0.3 µs per re-solved window plus ~30 ns
//!   per inserted point.
//!
//! ## Caveats
//! * Points must be finite and within 2^30 voxels of the origin (shift georeferenced clouds,
//!   `Ensemble::georef_offset`); inserts validate first and leave the map unchanged on error.
//! * Without a sensor origin, normals point away from the inserted batch's centroid (right for
//!   closed objects seen from outside), and towards +z (then +y, +x) where that is ambiguous.
//! * The sensor-direction sum is one unit vector per voxel and 32,768-point chunk (weighted by
//!   its points), so a coarsened map agrees with a direct build at 2s in direction, not bit for
//!   bit; its moments agree to rounding.
//! * Removing a scan must pass the same points and sensor origin that were inserted; removal
//!   leaves rounding-level residues (≈1e-16 relative), so incremental equals batch within 1e-9 s,
//!   not bit for bit, after removals.
//! * Polygons of neighbouring voxels do not share vertices (planes differ); colour (RGB) is not
//!   aggregated, only scalar attributes.
//!
//! ## Example
//! ```
//! use mb_voxel_planes::{MeshParams, PointAttributes, VoxelMap};
//! use nalgebra::Point3;
//!
//! // A noiseless tilted plane z = 0.2 x + 0.05, seen from above.
//! let pts: Vec<Point3<f64>> = (0..10_000)
//!     .map(|i| {
//!         let (x, y) = ((i % 100) as f64 * 0.01, (i / 100) as f64 * 0.01);
//!         Point3::new(x, y, 0.2 * x + 0.05)
//!     })
//!     .collect();
//! let mut map = VoxelMap::new(0.1)?;
//! map.insert(&pts, Some(Point3::new(0.5, 0.5, 3.0)), PointAttributes::default())?;
//! let params = MeshParams::default();
//! let delta = map.update(&params);
//! let polys = map.polygons().polygons;
//! assert_eq!(delta.changed.len(), polys.len());
//! for p in &polys {
//!     assert!(p.normal.z > 0.0); // oriented towards the sensor
//!     for v in p.vertices() {
//!         assert!((v.z - (0.2 * v.x + 0.05)).abs() < 1e-12); // on the plane
//!     }
//! }
//! assert_eq!(polys, map.mesh(&params).polygons); // incremental == batch
//! let mesh = map.current_mesh();
//! assert!(mesh.validate().is_ok() && (mesh.area() - 1.0198).abs() < 0.03);
//! # Ok::<(), mb_voxel_planes::VoxelMapError>(())
//! ```

mod block;
pub mod eigen;
pub mod error;
mod incremental;
pub mod io;
pub mod key;
pub mod map;
pub mod mesh;
pub mod mesher;
pub mod scene;
pub mod stats;

pub use eigen::{sym3_eigen, sym3_min_eigen, SymEigen3};
pub use error::VoxelMapError;
pub use key::VoxelKey;
pub use map::{PointAttributes, VoxelMap};
pub use mesh::{
    polygons_to_mesh, MeshDelta, MeshParams, PlanarityClass, Polygon, VoxelPolygons, WindowMode,
};
pub use mesher::{VoxelPlanesFactory, VoxelPlanesIncremental, VoxelPlanesMesher};
pub use stats::{AttrSums, VoxelStats};
