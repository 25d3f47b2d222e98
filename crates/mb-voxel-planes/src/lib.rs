//! # mb-voxel-planes: the incremental voxel-planes map and mesher
//!
//! The method of Ryde, Dhiman & Platt, "Voxel Planes: Rapid Visualization and Meshification of
//! Point Cloud Ensembles" (IROS 2013), built to be exact, fast and incremental (DESIGN §2).
//!
//! * **The map** ([`VoxelMap`]): sparse voxels of edge `s`, key `floor(p/s)` ([`VoxelKey`]).
//!   Each voxel keeps the sufficient statistics of its points ([`VoxelStats`]: count, Σu, Σuuᵀ
//!   in f64, *relative to the voxel's own corner, in voxel units*, so a 5·10⁶ m offset costs no
//!   precision), a running sum of unit directions towards the sensor (orientation), and
//!   attribute sums ([`AttrSums`]: intensity, temperature) when scans carry them. Scans are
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
//! points at all — 88 bytes of statistics per voxel — and emits one polygon per voxel, so its
//! output size follows the surface area, not the point count, and its state can be updated,
//! corrected (remove a scan, re-insert it with a new pose) and merged at any time.
//!
//! ## Determinism
//! Points are accumulated in fixed chunks of 32,768 points, merged into 32 fixed shards in chunk
//! order, and meshed over voxels sorted by key; no float sum depends on the rayon thread count.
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
//! ## Performance (2-core shared VM, heavily loaded by other jobs; criterion medians)
//! `cargo bench -p mb-voxel-planes --bench voxel_planes -- --warm-up-time 1 --measurement-time 3`
//! on the simulated hall ([`scene`]: 40 × 24 × 8 m, pillars, crates; rotating line scanner,
//! points in scan order), s = 0.1 m:
//!
//! * **Ingest**, one thread: 18.5 M points/s on a 10M-point sweep, 10.6 M points/s on a
//!   2M-point sweep (1.5 points per voxel run, so nearly every point is a hash lookup); CPU-time
//!   figures from `--example profile` are 18–22 M points/s on the 2M sweep. Two threads gave no
//!   gain in this run (the machine's second core was busy); the work is split over fixed shards
//!   and chunks, so it scales where cores are free.
//! * **Full mesh**, one thread: 0.78–1.1 M voxels/s wall in criterion (two runs), 1.4–1.8 M
//!   voxels/s in CPU time (`--example profile`; 371k voxels: window 40 %, fit 20 %, cut 40 %).
//! * **Incremental**: inserting a 100k-point, 36° sector from a new pose into a 3M-point map
//!   (505k voxels) and updating: 123 ms wall (bench `incremental/…`; 5–10 ms of it the insert,
//!   `--example incremental`); the sector is sparse (31k voxels touched, 52k windows re-solved, ≈ 1.8 µs each
//!   under load). The cost follows the touched voxels only — nothing iterates over the map.
//! * **Memory**: 88 bytes of statistics per voxel; the map measures 148 bytes per occupied voxel
//!   ([`VoxelMap::map_bytes`]: 104-byte hash entries plus control bytes at the table's load
//!   factor); 100 bytes per voxel on disk (124 with attributes).
//!
//! Targets of the issue not met on this machine: ingest ≥ 20 M points/s (met only in CPU time at
//! low density), full mesh ≥ 2 M voxels/s (1.4–1.8 in CPU time), incremental ≤ 10 ms (≈100 ms for
//! this sparse sector), ≤ 96 bytes per voxel (148).
//!
//! * **Scaling** (whole `Mesher::mesh`, one thread, one sweep of the same hall): 1e5 points
//!   76 ms (760 ns/point), 1e6 415 ms (415 ns/point), 1e7 1.14 s (114 ns/point). Time per point
//!   *falls* with size rather than staying flat, because the scene is fixed: more points fill the
//!   same voxels (22k → 371k voxels saturating), and the cost is linear in points plus voxels.
//!   Nothing in the pipeline is superlinear except the radix sort's passes (fixed per map).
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

pub mod eigen;
pub mod error;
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
