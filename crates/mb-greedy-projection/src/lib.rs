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
//!    and deterministic. Its neighbour lists come from a table ([`knn::NeighborTable`], rows in
//!    Z-order, exact grid kNN, see [`knn`]): on one thread it is filled in one pass before the
//!    normals, which read the first `normal_k` entries of its rows; with more threads the
//!    normals query their k = 20 neighbours directly and the table is filled *while the front
//!    runs* (a helper task computes the chunks of newly queued fringe points, newest first,
//!    then any other; the front computes a list that is not ready yet itself), so the second
//!    thread hides most of the neighbour work. Clouds whose table would exceed
//!    [`knn::TABLE_BUDGET_BYTES`] instead compute the lists of upcoming fringe points ahead in
//!    bounded parallel batches. Every path gives the identical mesh.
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
//! **Speed.** Wall time `mesh_s` (neighbour index + table + normals + triangulation, no I/O) and
//! process CPU time (user + system, PLY I/O included), medians of 3 runs interleaved in one
//! session (PCL, ours on 1 thread, ours on 2 threads, the previous version on 1 and 2 threads,
//! per cloud per round); 2-core VM shared with other builds and benchmarks (load average
//! 2–2.5), so only the ratios within the run mean much. PCL's `mesh_s` likewise excludes I/O and
//! is single-threaded. The mesh is bit-for-bit the previous version's (output PLY files compared
//! byte for byte on these clouds and the sphere at 1 and 2 threads, the smaller ones also at 3),
//! so the fidelity table above still holds.
//!
//! | cloud | points | PCL 1.13 | ours, 1 thread | ours, 2 threads | before, 1 / 2 threads |
//! |---|---|---|---|---|---|
//! | jittered plane (0.01) | 100,489 | 1.60 s (cpu 1.68) | 0.70 s (cpu 0.69) | 0.64 s (cpu 0.99) | 1.86 / 1.71 s |
//! | 3DTK scan000 (0.05) | 81,360 | 1.72 s (cpu 1.91) | 0.86 s (cpu 0.83) | 0.70 s (cpu 1.14) | 1.52 / 1.26 s |
//! | jittered plane (0.01), `gp_ply synth bigplane` | 1,002,001 | 18.9 s (cpu 18.3) | 9.49 s (cpu 8.82) | 9.79 s (cpu 10.2) | 19.6 / 20.9 s |
//!
//! A second session on the 10^6 plane alone (PCL / 1 thread / 2 threads): 18.8 / 8.54 / 9.77 s,
//! cpu 17.7 / 8.71 / 9.77 s. In both sessions the other builds mostly held one core, so most
//! 2-thread runs got about one core (cpu ≈ wall); the runs that found the second core free took
//! 5.37 s (cpu 9.42) against 8.5 s on one thread, and `gp_speed` in a quiet moment gave 4.88 s
//! vs 8.63 s. So the target is **met at 10^5 and 10^6 points on one core** (2.0–2.2× faster than
//! PCL at 10^6, 1 thread) and **faster with threads when a second core is free** (1.6–1.8× over
//! one thread at 10^6); on a core already busy the 2-thread mode costs about 1 s more CPU at 10^6
//! (the normals' own k = 20 queries and rows the front computes itself), so it then only ties.
//! Peak memory at 10^6 points: 771 MB (was 829 MB; PCL 499 MB).
//!
//! What changed (the previous version spent half its time in kiddo range queries, 11–14 µs per
//! k = 100 query at 10^6, and a sixth in `atan2`): exact kNN on a uniform grid with chord-trimmed
//! row scans and a counting-sort selection (~3 µs per query; the tree only answers queries in
//! sparse parts); the front computes `atan2` only for candidates still visible after pruning
//! (the others' angles on demand) and sorts only those, skips the normal test where it cannot
//! change anything, and allocates its fan buffers for the visible part only; the guard finds
//! duplicates through its edge map (no triangle set) with the map reserved up front; with more
//! than one thread the table is filled by a helper task while the front runs (see above). At
//! 10^6 points on one thread the phases now take about 3.4 s (index and table), 0.5 s
//! (normals) and 3.9 s (front), against 11.0 / 0.5 / 8.4 s before.
//!
//! Commands: `gp_ply mesh IN.ply OUT.ply --cell H --viewpoint 0 0 0 --threads N` (per-phase
//! times under `phases`) and `/work/peers/build/pcl_peer gp3 IN.ply OUT.ply --cell H --orient
//! viewpoint --viewpoint 0 0 0 --normal-k 20`; 10^6 timings, 1 vs 2 threads interleaved, medians
//! of 3: `cargo run --release -p mb-greedy-projection --example gp_speed [-- bigplane]`;
//! criterion: `cargo bench -p mb-greedy-projection --bench greedy -- --warm-up-time 1
//! --measurement-time 3` (100k plane, 1 vs 2 threads: 711 ms / 554 ms median, against
//! 1.71 s / 1.65 s for the previous version in its own session; `GP_BENCH_1M=1` adds the 10^6
//! plane, about 3 minutes).
//! Neighbour-query micro-benchmark: `cargo run --release -p mb-greedy-projection --example
//! knn_speed [-- CLOUD.ply]`.

//! **Caveats.** `minimum_angle` is a preference, as in PCL (documented there as "will have to be
//! violated from time to time"); `maximum_angle` bounds the fan angle at the fringe point, not
//! every corner of every triangle. Normals are oriented towards each scan's
//! `sensor_origin_in_world`; scans without one are oriented towards the world origin (PCL's
//! default viewpoint). Triangles are wound counter-clockwise around the oriented normal of their
//! first corner. Memory: about 100 bytes per point (index, states, guard) plus the neighbour
//! table, 4 × max(`maximum_nearest_neighbors`, `normal_k`) bytes per point (400 MB for 10^6
//! points at the default 100), capped at 512 MiB; above that, 16 × `maximum_nearest_neighbors`
//! bytes per prefetched fringe point (4096 at a time).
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

pub use front::{FrontConfig, FrontResult, PointState};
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
        // With more than one thread, the table is filled by helper threads while the front
        // runs (and by the front itself where it gets ahead); the normals then query their
        // k = 20 neighbours directly. With one thread it is filled up front and also serves
        // the normals.
        let overlap = rayon::current_num_threads() > 1;
        let (index, table) = out.timings.time("neighbors", || {
            let index = knn::NeighborIndex::new(pts);
            // One table for the normals' and the front's neighbour lists when it fits in
            // memory; otherwise both query the index on demand (bounded look-ahead batches).
            let k_all = normal_k.max(3).max(self.params.maximum_nearest_neighbors);
            let table = if overlap {
                knn::NeighborTable::lazy(&index, k_all, knn::TABLE_BUDGET_BYTES)
            } else {
                knn::NeighborTable::build(&index, k_all, knn::TABLE_BUDGET_BYTES)
            };
            (index, table)
        });
        let viewpoint_of = |i: usize| origins[i].unwrap_or_else(Point3::origin);
        let normals = out.timings.time("normals", || match &table {
            Some(t) if !overlap => {
                normals::estimate_normals_from_table(&index, t, pts, normal_k, &viewpoint_of)
            }
            _ => normals::estimate_normals(&index, pts, normal_k, &viewpoint_of),
        });
        let cfg = self.front_config();
        let res = out.timings.time("triangulate", || match &table {
            Some(t) if overlap => front::triangulate_overlapped(pts, &normals, &index, t, &cfg),
            _ => front::triangulate_with_table(pts, &normals, &index, table.as_ref(), &cfg),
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
        let count =
            |keep: fn(PointState) -> bool| res.states.iter().filter(|&&s| keep(s)).count() as f64;
        let c = &mut out.counters;
        c.insert("triangles".into(), mesh.triangles.len() as f64);
        c.insert("seeds".into(), res.seeds as f64);
        c.insert(
            "boundary_points".into(),
            count(|s| s == PointState::Boundary),
        );
        c.insert(
            "completed_points".into(),
            count(|s| s == PointState::Completed),
        );
        c.insert(
            "unconnected_points".into(),
            count(PointState::is_unconnected),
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
