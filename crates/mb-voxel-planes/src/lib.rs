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
//! ## Performance (2-core shared VM; no other job of mine ran during these measurements)
//! Scene: the simulated hall ([`scene`]: 40 × 24 × 8 m, pillars, crates; rotating line scanner,
//! points in scan order), s = 0.1 m. Wall-time figures on this VM swing by up to 1.5× between
//! runs of the same binary, so each row gives criterion's median and interval, and changes
//! are quoted as ratios measured in one session against the previous implementation (built from
//! the parent commit into its own target directory, runs interleaved), with instruction counts
//! (callgrind) where the clock is too noisy. The workspace builds for x86-64-v2
//! (`.cargo/config.toml`): the block store's ranks are popcounts, which baseline x86-64 emulates
//! (7.6 % more instructions per incremental update, 4 % per ingested point).
//!
//! Commands: `cargo bench -p mb-voxel-planes --bench voxel_planes -- --warm-up-time 1
//! --measurement-time 4 'ingest|mesh|incremental'` (and `scaling`, 10 samples per size);
//! `cargo run --release -p mb-voxel-planes --example incremental -- 21 4000000 [threads]` (medians
//! of 21, insert and update timed apart; `1000000` for the sparse sector); `--example profile -- 2000000 5`; `--example harness_like -- 2`.
//!
//! | measure (one thread unless said) | target | measured (criterion median, interval in brackets) | met? |
//! |---|---|---|---|
//! | ingest, 10M-point sweep into a fresh map | ≥ 20 M points/s | 37.0 M points/s (270 ms [253–293]); 2 threads 66–71 M/s (1.8–1.9×) | yes |
//! | ingest, 2M-point sweep into a fresh map (1.5 points per voxel run, every voxel new) | ≥ 20 M points/s | 20.2 M points/s (98.9 ms [93.0–107.9]) and 20.5 M points/s (97.5 ms [93.4–102.1]) in two runs; the previous commit in six interleaved runs the same day 87.6–124.6 ms; the session before 19.2 M points/s (104 ms [96–114]); 2 threads 27–37 M/s | on the line: new voxels cost more than points, and a fifth of the time is the kernel faulting in the fresh map |
//! | full mesh, 371k voxels | ≥ 2 M voxels/s | 3.10 M voxels/s (119.8 ms [112.5–132.2]); with hash lookups for the neighbouring blocks, interleaved with the row cursors, 120.2 / 119.6 / 124.3 ms against 113.6 / 119.7 / 119.6; the session before 2.77 M voxels/s (134 ms), and the implementation before that 189 ms [170–212] | yes |
//! | incremental: dense 100k-point sector (9° of a 4M-point sweep; 14.7k voxels touched, 17.7k windows re-solved) into a 3M-point, 505k-voxel map, insert + update | ≤ 10 ms | 8.4 ms [8.3–8.7] and 8.5 ms [8.1–9.3] in two runs; the session before 8.6 and 8.7 ms, and 11.9 ms [10.2–13.6] in a slow spell of the VM | yes, but a slow spell of the VM takes it over |
//! | incremental: sparse 100k-point sector (36° of a 1M-point sweep; 31k voxels touched, 50k windows) | ≤ 10 ms | 20.3 ms [19.4–21.8] and 21.7 ms [19.9–24.7] in two runs (the session before 20.6 ms; the implementation before that 27.1 ms); `--example incremental -- 11 1000000 T`, 3 interleaved runs each, median of 33: 20.8 ms on 1 thread, 14.9 ms on 2 | no: 5 ms insert, 15 ms for 50k windows at ~2,300 instructions each |
//! | memory per occupied voxel | ≤ 96 bytes | 92 bytes ([`VoxelMap::map_bytes`]; was 148) | yes |
//! | time per point, 10⁵ → 10⁷ points at constant density (`Mesher::mesh`, 10⁷ points: 6.6M voxels, 735 MB map) | flat within 1.3× | three runs: 251 → 299 → 309 ns/point (1.23×), 216 → 267 → 291 (1.35×), 258 → 305 → 285 (1.10×). The 10⁷ case now 285–309 ns: with polygons triangulated as they are cut 304–315 (before, 4 interleaved runs of 2: median 404 → 369, minimum 367 → 314), and with the row cursors the `window` phase 110 → 88 ns (median of 6 interleaved runs); the session before 272 → 327 → 433 (1.59×) | two runs of three: the 10⁵ case moves by 20 % with the VM; at 10⁷ a run faults in 1.1 GB of fresh memory (map and mesh; `perf record -e page-faults`), ~10 % of its time in the kernel |
//!
//! * **Storage** ([`VoxelKey`] order, module `block`): voxels live in 8×8×8 blocks — a 512-bit
//!   occupancy mask, per-word ranks and the occupied voxels' statistics packed in local order
//!   — held in a `Vec` per shard with a compact key → position table (16-byte slots). The key
//!   is implicit, so a voxel costs its 88 bytes of statistics plus a share of its block (92 in
//!   all on the hall); a neighbour is a mask test and a popcount, across a block face one
//!   lookup per block and neighbour, cached.
//! * **Ingest**: per 32,768-point chunk, runs of points in one voxel are summed in place (a
//!   direct-mapped cache of recent voxels in front of the chunk's hash table; validation fused
//!   into the same pass; an exact branch-free `floor`). Points in existing voxels merge in
//!   place; new voxels are grouped per block by a counting sort and each touched block is
//!   rebuilt once. A fresh map pays for every voxel once, hence the 2M-point row.
//! * **Full mesh**: blocks sorted by key, solved block by block on all threads (window merge
//!   with shift terms collected per axis, closed-form eigen-solve, plane–cube cut by a
//!   256-case table of edge cycles, fallback to the general cut only within 1e-9 of a corner),
//!   each polygon cut straight into the output of its run of blocks (one run on one thread,
//!   eight per thread otherwise), the runs joined in parallel (appending per-thread vectors on
//!   one thread was 2× slower at 2 threads on 1.8M polygons). [`VoxelMap::mesh`] cuts into
//!   polygon vectors; `Mesher::mesh` makes no polygon array at all: each polygon is cut on the
//!   stack and fan-triangulated onto the end of its run's mesh, 224 bytes per voxel less
//!   written and read back. A window's neighbours are found by an
//!   inlined mask test; the neighbouring blocks by nine cursors that walk the sorted block
//!   list in step, one per row of blocks, rather than by hash lookups (same instruction
//!   count, but the list is read in order: at 10⁷ points the `window` phase fell from 110 to
//!   88 ns/point, median of 6 interleaved runs; the incremental path, which visits scattered
//!   blocks, looks them up out of line and caches them per block). Instructions
//!   (callgrind, 2M-point hall): 853 M for the previous implementation, 660 M now (−23 %);
//!   criterion, same session: 1.3–1.4×. The earlier step (sorted gather + row cursors → block
//!   by block) was 1.4–1.6× in CPU time.
//! * **Incremental**: changed voxels become per-block bit masks, dilated by the window's reach
//!   with word shifts (no per-voxel set operations); a window is re-solved only if its voxel or
//!   one of its neighbours in the window changed; the cache keeps per voxel the 64-byte plane
//!   record a polygon is cut from (equal records, identical polygons), updated in place per
//!   block (rebuilt only when voxels gain or lose a polygon), and [`VoxelMap::polygons`] cuts
//!   the polygons from it. Changed polygons are cut straight into the delta, one growing
//!   delta per thread, joined in block order. Nothing iterates over the map, so the cost
//!   follows the scan: per re-solved window about 2,300 instructions (callgrind: 40 M per
//!   update of the dense sector, was 53 M) and 0.3 µs, plus ~30 ns per inserted point. The
//!   clock gained less than the instruction count (1.2× against 1.33×): what remains is
//!   waiting on memory (the 505k-voxel map is 46 MB; each window reads 8 voxels' statistics and
//!   writes a 224-byte polygon). The sparse sector has 2.8× the windows and stays at 20 ms.
//! * **Harness path** (`Mesher::mesh`, 3 sweeps, 3.6M points, 521k voxels, 2 threads): medians
//!   of 3 in five interleaved pairs 236–345 ms (minima 210–215) against 241–249 ms (minima
//!   232–242) with the polygon array; peak resident memory 373 → 339 MB, page faults −15 %
//!   (an earlier session: 0.39–0.47 s, and 0.63 s before that).
//! * **Scaling**: the constant-density series tiles copies of the hall 50 m apart, one 10⁵-point
//!   sweep each, so voxels grow with points; the older fixed-scene series (one ever denser
//!   sweep of one hall: 309 → 244 → 83 ns/point) saturates its voxels and flatters large inputs.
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
