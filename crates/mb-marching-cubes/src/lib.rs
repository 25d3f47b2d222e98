//! # mb-marching-cubes: marching cubes over a sparse narrow-band distance field
//!
//! The marching-cubes baseline of the voxel-planes paper (Ryde, Dhiman & Platt, IROS 2013), done
//! properly, plus the stronger signed variant, behind the workspace's [`Mesher`] trait
//! (`meshbench mesh --method marching-cubes --voxel-size H --field unsigned|signed --iso D`).
//!
//! - **Unsigned field** (`field = unsigned`, the default and the paper's baseline): at every grid
//!   vertex the distance to the nearest input point, contoured at `iso > 0`. The result is the
//!   closed shell of the points' `iso`-neighbourhood: *two* sheets, one either side of a surface,
//!   each offset by `iso` — the reason this baseline's point-to-surface error is high.
//! - **Signed field** (`field = signed`): Hoppe et al., "Surface reconstruction from unorganized
//!   points", SIGGRAPH 1992. Each point gets a PCA normal from its `normal_k` nearest neighbours
//!   within `normal_radius`, oriented towards its scan's `sensor_origin_in_world` (fallback when
//!   a scan has none: the world origin, PCL's default viewpoint); a vertex's value is its signed
//!   distance to the tangent plane of its nearest point, contoured at 0: one surface. Vertices
//!   farther than `max_distance` from every point are undefined and cells touching them are left
//!   empty, so no surface is invented away from the data. Cells whose values span more than 2 h
//!   (a true distance field spans at most √3 h) are skipped: there the nearest point switches
//!   between surfaces and the tangent-plane field jumps.
//!
//! Neighbours: `mb-voxel-planes` fits one plane per voxel from additive statistics (no field, no
//! offset); `mb-greedy-projection` keeps every point as a vertex. This crate samples a field and
//! so trades error (unsigned: ≈ `iso`) and memory for watertight output.
//!
//! ## Algorithm
//! 1. **Estimate** (one pass over the points, before allocating): the blocks of 8³ grid
//!    vertices within reach of a point (`iso + √3 h` unsigned, `max_distance` signed) are the
//!    narrow band; blocks × (2 kB of f32 samples + ≈3 kB of mesh) plus per-point state over
//!    `max_memory_mb` is refused with [`MeshError::ResourceLimit`], whose suggestion names a grid
//!    spacing that was re-estimated to fit.
//! 2. **Field** (rayon, per block): exact nearest-point distances. When the reach is at most one
//!    block (all defaults), points are splatted onto the vertices within reach, each vertex
//!    keeping the smallest squared distance (unsigned: every point is listed under the blocks it
//!    reaches, and a block updates a row of x at a time; signed: points bucketed by block, read
//!    from the 27 around, ties to the lower point index), so the result is independent of any
//!    tree or order; beyond that, one kiddo k-d tree query per vertex (kiddo 6's immutable
//!    tree, which takes any number of coincident points), skipping runs of vertices that the
//!    1-Lipschitz bound proves out of reach; the signed field takes the lowest-indexed of
//!    equidistant nearest points on both paths. Both paths are tested bit-equal to brute force. The signed field's normals
//!    use kiddo k-nearest queries with a canonical (distance, index) tie-break.
//! 3. **Contour** (rayon, per block): a 256-case table *derived* at start-up (not typed in) from
//!    one rule per cube face, with the face ambiguity resolved by the asymptotic decider (Nielson
//!    & Hamann 1991), so neighbouring cells always agree; 632 of the 256 × 64 (case, face
//!    decision) configurations need an extra vertex at a loop's centroid to avoid an edge shared
//!    by four triangles. Tests check every configuration exhaustively (closed pieces, matching
//!    segments across faces, consistent winding). Vertices lie on grid edges at the linear
//!    crossing (clamped to 1e-7 of an edge's ends), welded across blocks into one indexed mesh,
//!    triangles counter-clockwise seen from larger field values, unit face normals set.
//! 4. **Order**: blocks in key order, cells in z, y, x order, vertices in order of first use: the
//!    output (and its PLY) is identical for any thread count, and incremental equals batch.
//! 5. **Colour** (when every input point carries RGB): each face takes the colour of the
//!    input point nearest to its centroid (one k-d tree query a face, ties to the lowest point
//!    index), phase `color`.
//!
//! **Incremental** ([`MarchingCubesIncremental`]): inserting a scan re-samples only the blocks
//! within reach of its points (signed: also of old points whose normals changed, i.e. within
//! `normal_radius` of a new point) and re-contours those blocks and their −1 neighbours; after
//! `update` the mesh equals the batch mesh of the same scans in the same order, bit for bit.
//!
//! ## Default iso, measured
//! The grid must resolve the shell: between two points closer than `h`, the trilinear
//! interpolation of the sampled field at their midpoint must stay below `iso`, or the shell has
//! a hole there. On the real 3DTK sample (3 scans, 244,080 points; test
//! `default_iso_leaves_no_grid_holes_on_real_scans`) the share of such pinched midpoints was:
//!
//! | h      | iso 0.5 h | 0.6 h | 0.75 h | 0.8 h | **0.85 h** | 1.0 h |
//! |--------|-----------|-------|--------|-------|------------|-------|
//! | 0.05 m | 8.1 %     | 1.4 % | 0.028 %| 0     | **0**      | 0     |
//! | 0.10 m | 5.8 %     | 0.7 % | 0      | 0     | **0**      | 0     |
//! | 0.20 m | 2.1 %     | 0.7 % | 0      | 0     | **0**      | 0     |
//!
//! hence the default `iso = 0.85 h` (VTK's peer uses 0.5 h, which pinches holes).
//!
//! ## Performance (2-core shared VM, load ≈ 6–7 from other jobs; medians)
//! `cargo bench -p mb-marching-cubes --bench field_contour -- --warm-up-time 1 --measurement-time 3`
//! on the 3DTK sample at h = 0.1 m, 2 threads: unsigned field 4.4 M grid vertices/s, contour
//! 17 M/s, whole mesh 0.64 s (1.7 M grid vertices, 218 k triangles); signed field 4.5 M/s,
//! contour 22 M/s, whole mesh 1.5 s (mostly PCA normals).
//!
//! Against VTK 9.1 (`vtkUnsignedDistance` radius 2 h + `vtkMarchingCubes`, the peer
//! `mesh_vtk.py vtk_udist`, TBB on 2 threads) on the same points, cell and iso 0.5 h, the mesh
//! step on nine real clouds (3DTK, KITTI, SUN RGB-D, four Kinect frames, two airborne/terrestrial
//! LAS/LAZ; 17 k–519 k points) takes 0.07–0.43 of VTK's time at 2 threads, medians of 5
//! interleaved rounds on the 2-core VM at load ≈ 14 (`python3
//! crates/mb-marching-cubes/benches/vtk_real.py --reps 5`; table in `benches/README.md`), with
//! triangle counts within 10 % of VTK's. VTK samples a dense grid over the bounds.
//!
//! ## Caveats
//! - Unsigned output is two-sided by design (area ≈ twice the surface's) and offset by `iso`;
//!   along a grid edge that spans the points the field's V-shaped kink biases the linear
//!   crossing towards the points by up to ≈ 0.1 h.
//! - The grid is anchored at the world origin; coordinates beyond 2⁵⁰ h are refused (shift to a
//!   local origin). Samples are f32.
//! - Centre vertices (rare, ambiguous connected configurations) lie at a loop's centroid, not
//!   on the interpolated surface.
//! - Incremental updates rebuild the k-d tree (signed field: for normals) over all points, an
//!   O(N log N) step; the field and contour work follows the touched blocks.
//!
//! ## Example
//! ```
//! use mb_core::{synth, MesherFactory, MesherSettings};
//! use mb_marching_cubes::MarchingCubesFactory;
//! use nalgebra::Point3;
//!
//! let mut rng = synth::SplitMix64::new(7);
//! let pts = synth::sphere(Point3::new(0.0, 0.0, 0.0), 0.5, 3000, 0.0, &mut rng);
//! let input = synth::ensemble(pts, Some(Point3::new(0.0, 0.0, 0.0)));
//! let mesher = MarchingCubesFactory
//!     .create(&MesherSettings::new(0.05).with("field", "signed"))
//!     .unwrap();
//! let out = mesher.mesh(&input).unwrap();
//! assert!(out.mesh.validate().is_ok() && out.mesh.triangle_count() > 1000);
//! // One sheet on the sphere: every vertex within a few mm of radius 0.5.
//! assert!(out.mesh.vertices.iter().all(|v| (v.coords.norm() - 0.5).abs() < 0.01));
//! assert!(out.counters["grid_vertices"] > 0.0 && out.timings.get("field").is_some());
//! ```

mod color;
mod config;
mod contour;
mod engine;
mod field;
mod grid;
mod table;
mod unsigned_splat;

use std::time::Instant;

use mb_core::{
    check_input, Ensemble, IncrementalMesher, MeshError, MeshOutput, Mesher, MesherFactory,
    MesherSettings, ParamSpec, Scan, TriangleMesh, UpdateStats,
};
use nalgebra::Point3;
use rayon::prelude::*;

pub use config::{
    FieldKind, MarchingCubesConfig, DEFAULT_ISO_FACTOR, DEFAULT_MAX_DISTANCE_FACTOR,
    DEFAULT_MAX_MEMORY_MB, DEFAULT_NORMAL_K, DEFAULT_NORMAL_RADIUS_FACTOR, PARAMS,
};
pub use grid::{WorkEstimate, BLOCK};

use engine::Engine;

const NAME: &str = "marching-cubes";

/// The factory the harness registers: `meshbench mesh --method marching-cubes`.
#[derive(Debug, Clone, Copy, Default)]
pub struct MarchingCubesFactory;

impl MesherFactory for MarchingCubesFactory {
    fn name(&self) -> &'static str {
        NAME
    }

    fn summary(&self) -> &'static str {
        "marching cubes over a sparse narrow-band distance field: unsigned (the paper's two-sided baseline) or Hoppe signed"
    }

    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }

    fn create(&self, settings: &MesherSettings) -> Result<Box<dyn Mesher>, MeshError> {
        Ok(Box::new(MarchingCubes::new(
            MarchingCubesConfig::from_settings(settings)?,
        )))
    }

    fn create_incremental(
        &self,
        settings: &MesherSettings,
    ) -> Option<Result<Box<dyn IncrementalMesher>, MeshError>> {
        Some(
            MarchingCubesConfig::from_settings(settings)
                .map(|c| Box::new(MarchingCubesIncremental::new(c)) as Box<dyn IncrementalMesher>),
        )
    }
}

/// The batch mesher.
#[derive(Debug, Clone, PartialEq)]
pub struct MarchingCubes {
    config: MarchingCubesConfig,
}

impl MarchingCubes {
    /// A mesher with the given (already validated) configuration.
    pub fn new(config: MarchingCubesConfig) -> Self {
        Self { config }
    }

    /// The configuration.
    pub fn config(&self) -> &MarchingCubesConfig {
        &self.config
    }

    /// Estimate blocks, grid vertices and memory for an ensemble without meshing it.
    pub fn estimate(&self, input: &Ensemble) -> WorkEstimate {
        let pts: Vec<[f64; 3]> = input
            .scans
            .iter()
            .flat_map(|s| s.cloud.positions.iter().map(|p| [p.x, p.y, p.z]))
            .collect();
        self.config.estimate(&pts)
    }
}

impl Mesher for MarchingCubes {
    fn name(&self) -> &'static str {
        NAME
    }

    fn params(&self) -> serde_json::Value {
        self.config.to_json()
    }

    fn mesh(&self, input: &Ensemble) -> Result<MeshOutput, MeshError> {
        check_input(input)?;
        self.config.validate()?;
        let mut engine = Engine::new(self.config.clone());
        let t0 = Instant::now();
        for scan in &input.scans {
            engine.insert(
                &scan.cloud.positions,
                scan.cloud.color.as_deref(),
                scan.sensor_origin_in_world,
            )?;
        }
        let estimate_time = t0.elapsed();
        let rep = engine.update()?;
        if self.config.field == FieldKind::Signed && engine.normal_count() == 0 {
            return Err(MeshError::Failed {
                mesher: NAME.into(),
                message: format!(
                    "the signed field found no point with a normal: every point has fewer than 3 non-collinear neighbours within normal_radius = {} m; use --field unsigned, a larger normal_radius, or more points",
                    self.config.normal_radius
                ),
            });
        }
        let mut out = MeshOutput {
            timings: rep.timings,
            ..MeshOutput::default()
        };
        // The estimate pass belongs to the field phase.
        out.timings.push("field", estimate_time);
        let t0 = Instant::now();
        out.mesh = engine.mesh();
        out.timings.push("contour", t0.elapsed());
        if let Some(colors) = &engine.colors {
            let t0 = Instant::now();
            out.mesh.face_colors = color::nearest_point_colors(&out.mesh, &engine.points, colors)?;
            out.timings.push("color", t0.elapsed());
        }
        let blocks = engine.fields.len();
        let c = &mut out.counters;
        c.insert("blocks".into(), blocks as f64);
        c.insert(
            "grid_vertices".into(),
            (rep.sampled_blocks * grid::BLOCK_VERTICES) as f64,
        );
        c.insert(
            "field_bytes".into(),
            (blocks * grid::FIELD_BYTES_PER_BLOCK) as f64,
        );
        c.insert("contoured_blocks".into(), rep.contoured_blocks as f64);
        c.insert("points".into(), engine.points.len() as f64);
        if self.config.field == FieldKind::Signed {
            c.insert("points_with_normal".into(), engine.normal_count() as f64);
        }
        c.insert("threads".into(), rayon::current_num_threads() as f64);
        Ok(out)
    }
}

/// The incremental mesher: scans are inserted one at a time; `update` re-samples only the blocks
/// within reach of the new points (and, for the signed field, of points whose normals changed)
/// and re-contours only those blocks and their −1 neighbours. After `update`, `current_mesh`
/// equals the batch mesh of all inserted scans, in the same order, bit for bit.
pub struct MarchingCubesIncremental {
    engine: Engine,
}

impl MarchingCubesIncremental {
    /// An empty incremental mesher.
    pub fn new(config: MarchingCubesConfig) -> Self {
        Self {
            engine: Engine::new(config),
        }
    }

    /// Number of sampled (non-empty) blocks.
    pub fn block_count(&self) -> usize {
        self.engine.fields.len()
    }
}

impl IncrementalMesher for MarchingCubesIncremental {
    fn insert(&mut self, scan: &Scan) -> Result<(), MeshError> {
        if let Some(index) = scan
            .cloud
            .positions
            .iter()
            .position(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
        {
            return Err(MeshError::NonFiniteInput {
                scan: scan.name.clone(),
                index,
            });
        }
        self.engine.insert(
            &scan.cloud.positions,
            scan.cloud.color.as_deref(),
            scan.sensor_origin_in_world,
        )
    }

    fn update(&mut self) -> Result<UpdateStats, MeshError> {
        let t0 = Instant::now();
        let before = self.engine.meshes.len();
        let rep = self.engine.update()?;
        let after = self.engine.meshes.len();
        Ok(UpdateStats {
            recomputed: rep.contoured_blocks,
            removed: before.saturating_sub(after),
            elapsed: t0.elapsed(),
        })
    }

    fn current_mesh(&self) -> TriangleMesh {
        // The tree over the inserted points cannot fail here: `update` built one over the
        // same points (or splats fewer than u32::MAX of them); the plain mesh otherwise.
        self.engine
            .colored_mesh()
            .unwrap_or_else(|_| self.engine.mesh())
    }
}

/// Contour an arbitrary function sampled on the grid `{(i h, j h, k h) : lo ≤ (i, j, k) ≤ hi}`
/// at `iso`, with the same table, welding and ordering as the mesher. Vertices outside the range,
/// and NaN samples, are undefined (cells touching them are skipped). Useful for analytic fields
/// and tests: a closed surface inside the range gives a watertight mesh.
pub fn contour_function(
    grid_spacing: f64,
    lo: [i64; 3],
    hi: [i64; 3],
    iso: f64,
    f: impl Fn(Point3<f64>) -> f64 + Sync,
) -> Result<TriangleMesh, MeshError> {
    let h = grid_spacing;
    if !(h.is_finite() && h > 0.0) {
        return Err(MeshError::invalid("grid_spacing", h, "must be > 0"));
    }
    let tab = table::table().map_err(|message| MeshError::Failed {
        mesher: NAME.into(),
        message,
    })?;
    let b = BLOCK;
    let mut keys = Vec::new();
    for z in lo[2].div_euclid(b)..=hi[2].div_euclid(b) {
        for y in lo[1].div_euclid(b)..=hi[1].div_euclid(b) {
            for x in lo[0].div_euclid(b)..=hi[0].div_euclid(b) {
                keys.push([x, y, z]);
            }
        }
    }
    let fields: rustc_hash::FxHashMap<[i64; 3], Vec<f32>> = keys
        .par_iter()
        .map(|&k| {
            let mut v = vec![f32::NAN; grid::BLOCK_VERTICES];
            for z in 0..b {
                for y in 0..b {
                    for x in 0..b {
                        let g = [k[0] * b + x, k[1] * b + y, k[2] * b + z];
                        if (0..3).all(|a| g[a] >= lo[a] && g[a] <= hi[a]) {
                            let p = Point3::new(g[0] as f64 * h, g[1] as f64 * h, g[2] as f64 * h);
                            v[grid::local_index(x as usize, y as usize, z as usize)] = f(p) as f32;
                        }
                    }
                }
            }
            (k, v)
        })
        .collect();
    let params = contour::ContourParams {
        h,
        iso,
        missing: f32::NAN,
        max_span: None,
    };
    let meshes: Vec<contour::BlockMesh> = keys
        .par_iter()
        .map(|&k| {
            let nb: [Option<&[f32]>; 8] = std::array::from_fn(|n| {
                let n = n as i64;
                fields
                    .get(&[k[0] + (n & 1), k[1] + ((n >> 1) & 1), k[2] + (n >> 2)])
                    .map(|v| &v[..])
            });
            contour::contour_block(tab, k, &nb, &params)
        })
        .collect();
    let (vertices, triangles) = contour::weld(meshes.iter());
    let mut m = TriangleMesh {
        vertices,
        triangles,
        ..TriangleMesh::default()
    };
    m.face_normals = Some(m.computed_face_normals());
    Ok(m)
}

#[doc(hidden)]
/// Internals exposed for the crate's own tests and benches (not a stable API).
pub mod internals {
    pub use crate::field::{
        build_tree, canonical_knn, dist2, nearest_lowest_item, nearest_sqr_dist, pca_normal, Tree,
    };
    /// Distance from grid vertex `g` to the nearest point (no band clamp).
    pub fn nearest_distance(tree: &Tree, g: [i64; 3], h: f64) -> f64 {
        nearest_sqr_dist(tree, &crate::field::vertex_position(g, h)).sqrt()
    }
    /// The unsigned field of block `key` by the splat path (`splat`) or the k-d tree path.
    pub fn unsigned_block(
        points: &[[f64; 3]],
        key: [i64; 3],
        h: f64,
        band: f64,
        splat: bool,
    ) -> Vec<f32> {
        if splat {
            let mut b = crate::unsigned_splat::ReachBuckets::default();
            b.add(points, 0..points.len() as u32, band, h);
            crate::unsigned_splat::sample_unsigned_splat(points, &b, key, h, band)
        } else {
            match build_tree(points) {
                Ok(Some(t)) => crate::field::sample_unsigned(&t, key, h, band),
                _ => vec![f32::INFINITY; 512],
            }
        }
    }
    /// The unsigned field value the mesher stores at grid vertex `g` (`+inf` beyond the band).
    pub fn unsigned_value(tree: &Tree, g: [i64; 3], h: f64, band: f64) -> f32 {
        let key = [g[0].div_euclid(8), g[1].div_euclid(8), g[2].div_euclid(8)];
        let block = crate::field::sample_unsigned(tree, key, h, band);
        let l = |a: usize| g[a].rem_euclid(8) as usize;
        block[crate::grid::local_index(l(0), l(1), l(2))]
    }
}
