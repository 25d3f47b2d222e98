//! # mb-voxel-planes: the incremental voxel-planes map and mesher
//!
//! The method of Ryde, Dhiman & Platt, "Voxel Planes: Rapid Visualization and Meshification of
//! Point Cloud Ensembles" (IROS 2013), built to be exact, fast and incremental, and to
//! represent every occupied voxel of a real scan.
//!
//! * **The map** ([`VoxelMap`]): sparse voxels of edge `s`, key `floor(p/s)` ([`VoxelKey`]).
//!   Each voxel keeps the sufficient statistics of its points ([`VoxelStats`]: count, Σu, Σuuᵀ
//!   *relative to the voxel's own corner, in voxel units*, so a 5·10⁶ m offset costs no
//!   precision), a sum of directions towards the sensors (orientation), and attribute sums
//!   ([`AttrSums`]: intensity, temperature) when scans carry them. Coordinates are rounded to
//!   `s/65536` inside their voxel and attributes to 1/1024, which makes every sum **exact**:
//!   the statistics of a set of points do not depend on the order, grouping or thread count
//!   in which they were added or removed (up to 2^21 points per voxel). Voxels are stored in
//!   blocks of 8×8×8: per occupied block a 512-bit occupancy mask and the occupied voxels'
//!   statistics packed in local order, so keys are implicit (about 92 bytes per voxel,
//!   statistics included) and a voxel's 26 neighbours are a mask test and a popcount away.
//!   Scans are [inserted](VoxelMap::insert_scan) and [removed](VoxelMap::remove_scan) exactly
//!   (also without keeping the points: [`VoxelMap::insert_kept`] returns a [`Contribution`] for
//!   [`VoxelMap::remove_contribution`]), maps built apart are [merged](VoxelMap::merge) into
//!   exactly the map one ingest would have built, [coarsened](VoxelMap::coarsen) to `2s` by
//!   merging 2x2x2 blocks, and [saved](VoxelMap::save)/[loaded](VoxelMap::load) in a compact
//!   versioned binary format (module [`io`]).
//! * **The mesher** ([`VoxelMap::mesh`], [`VoxelMap::update`]): per occupied voxel, merge a 2x2x2
//!   window of statistics ([`WindowMode`]: `single`, `anchored`, `octant`), fit the plane through
//!   the voxel's own centroid with the smallest-eigenvalue normal of the window (closed-form
//!   solver, [`sym3_min_eigen`], tested against nalgebra), orient it towards the sensors, cut the
//!   voxel's cube into a convex 3–6-gon ([`Polygon`]) and fan-triangulate it. Minimum-points
//!   guard, planarity score and class ([`PlanarityClass`]), optional skipping of non-planar voxels.
//! * **The fill** ([`FillStrategy`], module `mesh::fill`): a voxel whose own window has no plane
//!   (too few points, points on a line as in a LiDAR ring, one or two returns) takes the plane
//!   of the octant window, then of the coarser levels `2s`, `4s`, `8s` of the same map (the
//!   statistics of 2x2x2 voxels merged exactly, read from the blocks: no new data), cut within
//!   the fine voxel through its own centroid; where no level has a plane, a splat through its
//!   centroid facing the sensors that saw it. So every occupied voxel is represented by exactly
//!   one polygon; `fill = none` is the paper's method (no polygon). Each face records its
//!   planarity and where its plane came from ([`PlaneSource`], face scalar `plane_source`).
//! * **Incremental**: inserts and removals mark voxels dirty; [`VoxelMap::update`] re-solves
//!   (a) the windows that contain a changed voxel, and (b) with a fill, the voxels with a fill
//!   plane or no polygon in the 27 blocks around each changed voxel's block (every coarse
//!   window a voxel's fill can read lies there), and returns a [`MeshDelta`]; the whole current
//!   mesh is [`VoxelMap::current_mesh`]. Inserting or removing points without a sensor origin
//!   moves the fallback orientation of every voxel no sensor saw, so the update after it
//!   re-solves everything. After `update` the polygons are *byte for byte* those of `mesh()` of
//!   the same map, and — the statistics being exact — of a batch build over the surviving points,
//!   after any sequence of inserts and removals, on any thread count (tested).
//! * **Partitioned maps** (module [`partition`]): the key space cut into [`Tiling`]s of whole
//!   blocks; [`VoxelMap::restrict`] keeps a tile plus the halo meshing it reads (one block, or
//!   none for the single window without the fill: [`halo_blocks`]; the table per parameter is
//!   in the module doc), and [`VoxelMap::mesh_tile`] gives exactly the whole mesh's polygons
//!   in the tile, so tiles meshed apart join seamlessly.
//! * **Harness entry**: [`VoxelPlanesFactory`] (`voxel-planes`; parameters `window`,
//!   `min_points`, `planarity_min`, `skip_nonplanar`, `fill`, `fill_levels`, `splat_scale`; the
//!   voxel size is `MesherSettings::voxel_size`), whose incremental mesher wraps the map.
//!
//! ## How it differs from its neighbours
//! Marching cubes (mb-marching-cubes) contours a distance field sampled on a grid; greedy
//! projection (mb-greedy-projection) keeps every input point as a vertex. Voxel planes keeps no
//! points at all — about 92 bytes per voxel — and emits one polygon per voxel, so its
//! output size follows the surface area, not the point count, and its state can be updated,
//! corrected (remove a scan, re-insert it with a new pose) and merged at any time.
//!
//! ## Determinism
//! Points are accumulated in fixed chunks of 32,768 points into exact sums, merged into 32
//! fixed shards, and meshed block by block in key order (block-major, [`VoxelKey`]'s `Ord`: the
//! storage order); nothing depends on the rayon thread count. The mesh is byte-identical for
//! 1, 2 and 8 threads (tested), and sorted by voxel key. Every sum is exact (a voxel's sensor
//! direction is the rounded direction from its centre, per point), so inserts, streams of
//! chunks of any size, points in any order and merged parts give the same map byte for byte.
//!
//! ## Defaults: the single window with the fill
//! Chosen from the point-to-surface error on real clouds of every sensor class, measured by an
//! independent evaluator (mean distance of every input point to the mesh, in units of the
//! cell `s`; `cargo run --release -p mb-voxel-planes --example real_clouds -- CLOUD S OUT
//! [name=value ...]` writes the mesh and points; `meshbench eval real` runs the harness on the
//! same clouds). The window smooths normals across voxels, which costs error wherever a voxel
//! has enough points of its own; the fill gives the sparse voxels a plane anyway.
//!
//! | real cloud (cell s) | octant, no fill (the paper) | octant + fill | **single + fill** |
//! |---|---|---|---|
//! | 3DTK sample, 3 terrestrial scans (0.2 m) | 0.157 | 0.049 | **0.034** |
//! | KITTI 64-beam LiDAR sweep (0.5 m) | 0.088 | 0.062 | **0.037** |
//! | SUN RGB-D frame (0.1 m) | 0.057 | 0.053 | **0.040** |
//! | Kinect frame of five people (0.05 m) | 0.072 | 0.069 | **0.046** |
//! | three Kinect table-top frames (0.01 m) | 0.064 | 0.064 | **0.043–0.044** |
//! | terrestrial scan `lone-star.laz` (0.2 m) | 0.076 | 0.073 | **0.051** |
//! | airborne LiDAR tile `4_6_crop.las` (2 m) | 0.706 | 0.008 | **0.002** |
//!
//! With the fill every point lies within `s` of the mesh (without it, 0.71 of the airborne
//! tile's points and 0.987–0.999 elsewhere). Unsigned-distance marching cubes at iso `s/2`
//! (VTK) gives 0.32–0.42 on the same clouds.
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
//!   validation fused into the same pass; an exact branch-free `floor`). A 2^20-point run whose
//!   consecutive points lie far apart (a cloud in random order) is first grouped by block with a
//!   counting sort. Points in existing voxels merge in place; new voxels are grouped per block
//!   by a counting sort and each touched block is rebuilt once. Streamed from a binary PLY by
//!   `meshbench mesh`, file to mesh on disk: about 33 M points per second in scan order and 14 M
//!   in random order on the 2-core VM (the crate's `scene_ply` example writes the file).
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
//!   A voxel holds fewer than 2^21 points ([`stats::MAX_VOXEL_POINTS`], the bound of exact
//!   sums); more is an error naming the voxel.
//! * Coordinates are rounded to `s/65536` in their voxel (1.5 µm at 0.1 m): a plane fitted to
//!   a few nearly collinear points can tilt by a milliradian on noiseless synthetic data.
//! * Voxels no sensor saw (points inserted without a sensor origin) get normals pointing away
//!   from the centroid of all such points (right for closed objects seen from outside), and
//!   towards +z (then +y, +x) where that is ambiguous.
//! * The sensor-direction sum is a rounded direction from the voxel's centre, so a coarsened
//!   map agrees with a direct build at 2s in direction, not bit for bit; its moments agree to
//!   the rounding of coordinates.
//! * Removing a scan must pass the same points and sensor origin that were inserted (or the
//!   [`Contribution`] its insert returned).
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
//!         // On the plane, to the rounding of coordinates (s/65536).
//!         assert!((v.z - (0.2 * v.x + 0.05)).abs() < 1e-5);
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
pub mod partition;
pub mod scene;
pub mod stats;

pub use eigen::{sym3_eigen, sym3_min_eigen, SymEigen3};
pub use error::VoxelMapError;
pub use key::VoxelKey;
pub use map::{Contribution, PointAttributes, VoxelMap};
pub use mesh::{
    polygons_to_mesh, FaceScalars, FillStrategy, MeshDelta, MeshParams, PlanarityClass,
    PlaneSource, Polygon, VoxelPolygons, WindowMode, MAX_FILL_LEVELS,
};
pub use mesher::{
    VoxelPlanesFactory, VoxelPlanesIncremental, VoxelPlanesMesher, VoxelPlanesStreaming,
};
pub use partition::{halo_blocks, TileId, TileSummary, Tiling};
pub use stats::{AttrSums, VoxelStats};
