//! # mb-voxel-planes: the incremental voxel-planes map and mesher
//!
//! The method of Ryde, Dhiman & Platt, "Voxel Planes: Rapid Visualization and Meshification of
//! Point Cloud Ensembles" (IROS 2013), built to be exact, fast and incremental (DESIGN §2).
//!
//! * **The map** ([`VoxelMap`]): sparse voxels of edge `s`, key `floor(p/s)` ([`VoxelKey`]).
//!   Each voxel keeps the sufficient statistics of its points ([`VoxelStats`]: count, Σu, Σuuᵀ
//!   in f64, *relative to the voxel's own corner, in voxel units*, so a 5·10⁶ m offset costs no
//!   precision), a running sum of unit directions towards the sensor (orientation), and
//!   attribute sums ([`AttrSums`]: intensity, temperature) when scans carry them. Voxels are
//!   stored in blocks of 8×8×8: per occupied block a 512-bit occupancy mask and the occupied
//!   voxels' statistics packed in local order, so keys are implicit (94 bytes per voxel on the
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
//! points at all — about 94 bytes per voxel — and emits one polygon per voxel, so its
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
//! ## Performance (2-core shared VM, load average 8–10 from other jobs during the runs)
//! On this machine wall time is mostly waiting for a core, so figures are given as criterion
//! medians (wall) *and* as CPU time of our process (examples, `/proc/self/task/*/schedstat`),
//! which is what "one core" means here. Scene: the simulated hall ([`scene`]: 40 × 24 × 8 m,
//! pillars, crates; rotating line scanner, points in scan order), s = 0.1 m.
//!
//! Commands: `cargo bench -p mb-voxel-planes --bench voxel_planes -- --warm-up-time 1
//! --measurement-time 3 'ingest|mesh|incremental'`; `cargo run --release -p mb-voxel-planes
//! --example profile -- 2000000 5`; `--example incremental -- 7 4000000` (dense sector) and
//! `-- 7 1000000` (sparse sector); `--example harness_like -- 2`.
//!
//! | measure (one thread) | target | wall, criterion medians of two runs | CPU time, median (range) of 5–7 | met? |
//! |---|---|---|---|---|
//! | ingest, 2M-point sweep (1.5 points per voxel run) | ≥ 20 M points/s | 8.9 / 6.6 M points/s | 19.8 M points/s (13.6–20.6) | no (CPU: borderline) |
//! | ingest, 10M-point sweep | ≥ 20 M points/s | 30 / 13.4 M points/s (first author: 19.1) | — | once, of two runs |
//! | full mesh, 371k voxels | ≥ 2 M voxels/s | 1.29 / 0.87 M voxels/s (first author: 1.15) | 1.55 M voxels/s (1.28–1.76) | no |
//! | incremental, dense 100k-point sector (9° of a 4M-point sweep; 14.7k voxels touched, 19k windows re-solved) into a 3M-point, 505k-voxel map | ≤ 10 ms | 29.8 / 26.2 ms | 4 ms insert + 20 ms update | no |
//! | incremental, sparse 100k-point sector (36° of a 1M-point sweep; 31k voxels touched, 52k windows) — the first author's bench | ≤ 10 ms | 66 / 81 ms (first author: 116–123) | 8 ms insert + 51 ms update | no |
//! | memory per occupied voxel | ≤ 96 bytes | 148 bytes ([`VoxelMap::map_bytes`]) | | no |
//!
//! * **Ingest** code is unchanged by the performance pass; the spread between the two runs (30
//!   vs 13.4 M points/s, same code) is the machine's load. CPU-time figures straddle the target.
//! * **Full mesh** (phases of [`VoxelMap::mesh_timed`]): sort and gather ≈ 16–25 %, window
//!   merge ≈ 30 %, fit ≈ 16 %, cut and output writes ≈ 30 %. The batch path gathers the voxels
//!   into one key-sorted array (one pass over the tables, 2-pass 12-bit radix sort), merges
//!   windows with row cursors, fits into a per-voxel slot array and writes every polygon
//!   straight into the output array (no per-chunk vectors, no concatenation). Measured against the previous implementation in
//!   the same process (9 alternating pairs, before the sort changes): 1.08× faster (median;
//!   range 0.97–1.15×); the sort changes add a few percent (not A/B-tested).
//! * **Incremental**: 1.4–1.8× faster than the first author's figure on the same sector (116 →
//!   66–81 ms; separate runs, so only indicative here). `update` no longer does 8 hash lookups
//!   per window: it dilates the changed keys (packed `u128` keys, linear
//!   merges), looks every nearby voxel up once into a small sorted array, and solves the windows
//!   with the batch path's cursors (0.35–0.55 µs per window). Dense sector, CPU: take changes
//!   1 ms, dilate 3 ms, gather 11 ms (73k probes of a 505k-voxel table, ~150 ns each: cache
//!   misses), solve 10 ms, merge into the polygon cache 6 ms. Nothing iterates over the map, so
//!   the cost follows the scan, not the map; meeting 10 ms needs a spatially ordered store.
//! * **Memory** is unchanged: a voxel needs its key (12 bytes) and statistics (88) = 100 bytes in
//!   any per-voxel table, before hash slack; ≤ 96 needs a format change (packed 64-bit keys
//!   relative to a map origin, or a compressed sensor-direction sum). 100 bytes per voxel on disk
//!   (124 with attributes).
//! * **Harness path** (`Mesher::mesh`, 3 sweeps, 3.6M points, 521k voxels, 2 threads; six runs
//!   at different load): 0.71–1.65 s wall, 0.69–0.91 s CPU (wall is up to 2× CPU when the cores
//!   are shared); accumulate 33–40 %, window + fit 30–39 %, cut 13–24 %, triangulate (now
//!   parallel over fixed blocks) 7–13 % of wall.
//! * **Scaling** (whole `Mesher::mesh`, one thread, one sweep of the same hall; first author's
//!   run, not repeated): 1e5 points 76 ms (760 ns/point), 1e6 415 ms (415 ns/point), 1e7 1.14 s (114 ns/point). Time per point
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

mod block;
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
