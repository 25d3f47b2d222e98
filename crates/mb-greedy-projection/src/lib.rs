//! # mb-greedy-projection: greedy projection triangulation, as PCL runs it
//!
//! The third mesher of the voxel-planes paper's comparison: the greedy projection triangulation
//! of Marton, Rusu & Beetz, "On Fast Surface Reconstruction Methods for Large and Noisy Point
//! Clouds" (ICRA 2009), which users know as PCL's `pcl::GreedyProjectionTriangulation`. Every
//! input point is a vertex; a mesh grows greedily along a front from seeds:
//!
//! 1. **Normals** ([`normals`]): PCA of each point's `normal_k` (20) nearest neighbours, flipped
//!    towards the sensor origin of the point's scan (PCL `NormalEstimation` with `setKSearch`
//!    and `setViewPoint`); in parallel.
//! 2. **Front** ([`front`]): point states free → fringe → boundary / completed; each fringe
//!    point projects its `maximum_nearest_neighbors` nearest neighbours within
//!    `min(search_radius, mu · d_nn)` onto its tangent plane, drops those across the surface
//!    (normals more than `maximum_surface_angle` apart) or hidden behind front edges, sorts the
//!    rest by angle and fans triangles on its free side, obeying `minimum_angle` (where a point
//!    can be skipped) and `maximum_angle` (wider openings stay holes). The front is sequential
//!    and deterministic. Its neighbour lists come from one parallel pass over all points
//!    ([`knn::NeighborTable`], points in Z-order; the normals read the first `normal_k` entries
//!    of the same rows), which is where threads help; clouds whose table would exceed
//!    [`knn::TABLE_BUDGET_BYTES`] instead compute the lists of upcoming fringe points ahead in
//!    bounded parallel batches. Both paths give the identical mesh.
//! 3. **Guard** ([`builder`]): duplicate, non-manifold, folded, zero-area and over-long
//!    triangles are refused (PCL emits them now and then), so the mesh is edge-manifold and no
//!    edge exceeds `search_radius`.
//!
//! Parameters carry PCL's names and meanings ([`GreedyProjectionParams`], [`params::PARAM_SPECS`];
//! angles in degrees), so settings transfer: `meshbench mesh --method greedy-projection
//! --search-radius 0.3 --mu 2.5 ...`. Given only a voxel size, `search_radius` = 3 × voxel
//! size (the PCL peer's choice) and everything else takes PCL's recommended values.
//!
//! **How it differs from its neighbours.** Voxel planes and marching cubes replace the points by
//! a surface on a grid (compact, smoothing); greedy projection keeps every point, so it has
//! near-zero point-to-surface error and no compression (about 2 triangles per point, i.e. the
//! output is larger than the input), and leaves holes where sampling is too sparse for the
//! radius or the angle limits.
//!
//! **Fidelity and speed**, measured against PCL 1.13 (`/work/peers/build/pcl_peer gp3 IN.ply
//! OUT.ply --cell H --orient viewpoint --viewpoint X Y Z --normal-k 20`, i.e. the same k = 20
//! normals, search radius 3H, PCL defaults otherwise) on a 2-core shared VM (load average 3–6,
//! so timings are rough; errors by `./py evaluate.py MESH.ply POINTS.ply --cell H`). Ours:
//! `cargo run --release -p mb-greedy-projection --example gp_ply -- mesh IN.ply OUT.ply --cell H
//! --viewpoint X Y Z --threads N` (clouds from `gp_ply synth plane|sphere` and
//! `gp_ply uos scan000.3d`).
//!
//! | cloud (H) | points | PCL triangles | ours | p2s mean PCL / ours | s2p mean PCL / ours | non-manifold edges PCL / ours |
//! |---|---|---|---|---|---|---|
//! | jittered plane (0.01) | 10,201 | 20,084 | 20,083 | 0 / 0 | 3.808 / 3.810 mm | 0 / 0 |
//! | noisy sphere (0.02) | 40,000 | 68,802 | 68,674 | 45.6 / 45.8 µm | 7.000 / 7.002 mm | 25 / 0 |
//! | 3DTK scan000 (0.05) | 81,360 | 125,291 | 124,162 | 0.2496 / 0.2496 m | 17.915 / 17.909 mm | 31 / 0 |
//! | jittered plane (0.01) | 100,489 | 199,962 | 199,949 | 0 / 0 | 2.664 / 2.665 mm | 0 / 0 |
//!
//! Triangle counts agree within 1 %, errors within 0.5 % (p95s likewise: scan p2s p95 2.887 /
//! 2.894 mm). The small deficit is what the guard refuses: PCL's output on the scan has 55
//! duplicate triangles, 31 non-manifold edges and 23 edges longer than the search radius.
//!
//! **Speed.** Wall time `mesh_s` (neighbour table + normals + triangulation, no I/O), medians
//! of 3 runs interleaved in one session, 2-core shared VM under load average 6–9 (so only the
//! ratios within the run mean much); PCL's `mesh_s` likewise excludes I/O and is single-threaded:
//!
//! | cloud | points | PCL 1.13 | ours, 1 thread | ours, 2 threads |
//! |---|---|---|---|---|
//! | jittered plane (0.01) | 100,489 | 2.35 s | 2.29 s | 2.58 s |
//! | 3DTK scan000 (0.05) | 81,360 | 2.78 s | 2.09 s | 1.85 s |
//! | jittered plane (0.01), `gp_ply synth bigplane` | 1,002,001 | 17.9 s | 28.2 s | 24.0 s |
//!
//! (Before the shared neighbour table, the same session measured 3.23 / 3.36 s on the plane
//! and 3.61 / 4.56 s on the scan; the 10^6 row is a single run.) So the target "at least as
//! fast as PCL on one core, faster with threads" is met on the 10^5-point clouds (on the plane
//! only at parity, 2.29 vs 2.35 s) and **missed at 10^6 points** (1.6× slower on one core, 1.3×
//! with two). About half of our time is the neighbour pass (kiddo range queries, 14 µs per point
//! at 10^6), the rest the sequential front; a second thread only shortens the neighbour pass,
//! and on this saturated VM a second core is rarely free.
//! Per-phase times are in `gp_ply`'s output (`phases`). Commands: `gp_ply mesh IN.ply OUT.ply
//! --cell H --viewpoint 0 0 0 --threads N` and `/work/peers/build/pcl_peer gp3 IN.ply OUT.ply
//! --cell H --orient viewpoint --viewpoint 0 0 0 --normal-k 20`; criterion: `cargo bench -p
//! mb-greedy-projection --bench greedy -- --warm-up-time 1 --measurement-time 3` (100k plane,
//! 1 vs 2 threads: 1.71 s / 1.65 s median in this session). Neighbour-query micro-benchmark:
//! `cargo run --release -p mb-greedy-projection --example knn_speed [-- CLOUD.ply]`.

//! **Caveats.** `minimum_angle` is a preference, as in PCL (documented there as "will have to be
//! violated from time to time"); `maximum_angle` bounds the fan angle at the fringe point, not
//! every corner of every triangle. Normals are oriented towards each scan's
//! `sensor_origin_in_world`; scans without one are oriented towards the world origin (PCL's
//! default viewpoint). Triangles are wound counter-clockwise around the oriented normal of their
//! first corner. Memory: about 100 bytes per point plus the neighbour table, 4 ×
//! max(`maximum_nearest_neighbors`, `normal_k`) bytes per point (400 MB for 10^6 points at the
//! default 100), capped at 512 MiB; above that, 16 × `maximum_nearest_neighbors` bytes per
//! prefetched fringe point (4096 at a time).
//!
//! ```
//! use mb_core::{synth, Mesher, MesherFactory, MesherSettings};
//! use mb_greedy_projection::GreedyProjectionFactory;
//!
//! let mut rng = synth::SplitMix64::new(7);
//! let patch = synth::PlanePatch {
//!     center: nalgebra::Point3::new(0.0, 0.0, 0.0),
//!     normal: nalgebra::Vector3::z_axis(),
//!     size: 1.0,
//!     spacing: 0.05,
//!     jitter: 0.3,
//!     noise: 0.0,
//! };
//! let points = patch.sample(&mut rng);
//! let n = points.len();
//! let input = synth::ensemble(points, Some(nalgebra::Point3::new(0.0, 0.0, 2.0)));
//! let mesher = GreedyProjectionFactory
//!     .create(&MesherSettings::new(0.05).with("mu", 2.5))
//!     .unwrap();
//! let out = mesher.mesh(&input).unwrap();
//! assert_eq!(out.mesh.vertex_count(), n); // every point is a vertex
//! let per_point = out.mesh.triangle_count() as f64 / n as f64;
//! assert!(per_point > 1.7 && per_point < 2.0, "{per_point}");
//! assert!(out.mesh.validate().is_ok());
//! ```

pub mod builder;
pub mod front;
pub mod knn;
pub mod normals;
pub mod params;

use mb_core::{
    check_input, Ensemble, FaceScalar, MeshError, MeshOutput, Mesher, MesherFactory,
    MesherSettings, ParamSpec, TriangleMesh,
};
use nalgebra::Point3;

pub use front::{FrontConfig, FrontResult};
pub use params::GreedyProjectionParams;

/// The registered name.
pub const NAME: &str = "greedy-projection";

/// Factory for the harness registry.
#[derive(Debug, Clone, Copy, Default)]
pub struct GreedyProjectionFactory;

impl MesherFactory for GreedyProjectionFactory {
    fn name(&self) -> &'static str {
        NAME
    }

    fn summary(&self) -> &'static str {
        "greedy projection triangulation (Marton et al. 2009, as PCL's GreedyProjectionTriangulation): every point a vertex"
    }

    fn params(&self) -> &'static [ParamSpec] {
        params::PARAM_SPECS
    }

    fn create(&self, settings: &MesherSettings) -> Result<Box<dyn Mesher>, MeshError> {
        Ok(Box::new(GreedyProjection::new(
            GreedyProjectionParams::from_settings(settings)?,
        )?))
    }
}

/// A configured greedy projection mesher.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GreedyProjection {
    params: GreedyProjectionParams,
}

impl GreedyProjection {
    /// A mesher with checked parameters.
    pub fn new(params: GreedyProjectionParams) -> Result<Self, MeshError> {
        params.validate()?;
        Ok(Self { params })
    }

    /// The parameters.
    pub fn params(&self) -> &GreedyProjectionParams {
        &self.params
    }

    fn front_config(&self) -> FrontConfig {
        let p = &self.params;
        FrontConfig {
            search_radius: p.search_radius,
            mu: p.mu,
            max_nearest_neighbors: p.maximum_nearest_neighbors,
            max_surface_angle: p.maximum_surface_angle.to_radians(),
            min_angle: p.minimum_angle.to_radians(),
            max_angle: p.maximum_angle.to_radians(),
            normal_consistency: p.normal_consistency,
            prefetch: p.prefetch,
        }
    }
}

impl Mesher for GreedyProjection {
    fn name(&self) -> &'static str {
        NAME
    }

    fn params(&self) -> serde_json::Value {
        self.params.to_json()
    }

    fn mesh(&self, input: &Ensemble) -> Result<MeshOutput, MeshError> {
        check_input(input)?;
        let cloud = input.merged_cloud();
        if cloud.len() >= u32::MAX as usize {
            return Err(MeshError::ResourceLimit {
                what: "point count".into(),
                estimate: format!("{} points", cloud.len()),
                limit: format!("{} points (32-bit vertex indices)", u32::MAX - 1),
                suggestion: "split the input into tiles or subsample it".into(),
            });
        }
        let origins = input.sensor_origins_per_point();
        let mut out = MeshOutput::default();
        let pts = &cloud.positions;

        let normal_k = self.params.normal_k;
        let (index, table) = out.timings.time("neighbors", || {
            let index = knn::NeighborIndex::new(pts);
            // One parallel pass for the normals' and the front's neighbour lists when they fit
            // in memory; otherwise both query the tree on demand (bounded look-ahead batches).
            let k_all = normal_k.max(3).max(self.params.maximum_nearest_neighbors);
            let table = knn::NeighborTable::build(&index, k_all, knn::TABLE_BUDGET_BYTES);
            (index, table)
        });
        let viewpoint_of = |i: usize| origins[i].unwrap_or_else(Point3::origin);
        let normals = out.timings.time("normals", || match &table {
            Some(t) => {
                normals::estimate_normals_from_table(&index, t, pts, normal_k, &viewpoint_of)
            }
            None => normals::estimate_normals(&index, pts, normal_k, &viewpoint_of),
        });
        let cfg = self.front_config();
        let res = out.timings.time("triangulate", || {
            front::triangulate_with_table(pts, &normals, &index, table.as_ref(), &cfg)
        });
        drop(table);

        let mut mesh = TriangleMesh {
            vertices: cloud.positions.clone(),
            triangles: res.triangles,
            ..TriangleMesh::default()
        };
        mesh.face_normals = Some(mesh.computed_face_normals());
        for (name, values) in [
            ("temperature", &cloud.temperature),
            ("intensity", &cloud.intensity),
        ] {
            if let Some(v) = values {
                mesh.face_scalars.push(FaceScalar {
                    name: name.into(),
                    values: mesh
                        .triangles
                        .iter()
                        .map(|t| t.iter().map(|&i| v[i as usize]).sum::<f32>() / 3.0)
                        .collect(),
                });
            }
        }
        let count = |s: u8| res.states.iter().filter(|&&x| x == s).count() as f64;
        let c = &mut out.counters;
        c.insert("triangles".into(), mesh.triangles.len() as f64);
        c.insert("seeds".into(), res.seeds as f64);
        c.insert("boundary_points".into(), count(front::state::BOUNDARY));
        c.insert("completed_points".into(), count(front::state::COMPLETED));
        c.insert(
            "unconnected_points".into(),
            count(front::state::NONE) + count(front::state::FREE),
        );
        c.insert(
            "points_without_normal".into(),
            normals.iter().filter(|n| n.is_none()).count() as f64,
        );
        c.insert("touched_points".into(), res.touched as f64);
        c.insert("fringe_out_of_range".into(), res.fringe_out_of_range as f64);
        c.insert("rejected_triangles".into(), res.rejected.total() as f64);
        c.insert("rejected_duplicate".into(), res.rejected.duplicate as f64);
        c.insert(
            "rejected_non_manifold".into(),
            res.rejected.non_manifold as f64,
        );
        c.insert("rejected_folded".into(), res.rejected.folded as f64);
        c.insert("rejected_too_long".into(), res.rejected.too_long as f64);
        c.insert("rejected_degenerate".into(), res.rejected.degenerate as f64);
        c.insert("knn_queries".into(), res.knn_queries as f64);
        c.insert("threads".into(), rayon::current_num_threads() as f64);
        out.mesh = mesh;
        Ok(out)
    }
}
