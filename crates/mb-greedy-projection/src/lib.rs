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
//! 3. **Guard** ([`builder`]): duplicate, non-manifold, folded and over-long triangles are
//!    refused and zero-area ones flipped away with a neighbour (PCL emits all of these now and
//!    then, and zero-area ones often on depth images), so the mesh is edge-manifold, has no
//!    zero-area triangle and no edge exceeds `search_radius`.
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
//! radius or the angle limits. Where the points carry RGB, each face takes the mean of its
//! three corners' colours (the vertices are input points); temperature and intensity likewise
//! become face scalars.
//!
//! **Fidelity.** With the same k = 20 normals and the parameters the PCL peer derives from one
//! cell size H (search radius 3H, PCL defaults otherwise), the triangle count is within 3 % of
//! PCL 1.13's on every real cloud of the workspace's samples: terrestrial and airborne laser
//! scans, an automotive LiDAR sweep, Kinect frames and an RGB-D frame (table and commands in
//! `benches/README.md`). Quantised depth images put whole rows of points on exact lines; the
//! front decides the resulting exact ties geometrically (see [`front`]) where PCL's `float`
//! arithmetic decides them by rounding, and the guard flips away the zero-area triangles
//! that remain, which PCL outputs as they are.
//!
//! **Throughput.** About 35,000 points per second on one core of a 2-core VM shared with other
//! builds (load average 13): `cargo run --release -p meshbench -- mesh
//! ../shared/data/real-dev/frame_20121214T142255.814212.pcd -o frame.ply --method
//! greedy-projection --voxel-size 0.01 --threads 1` meshes the 271,575-point Kinect frame in
//! 7.6 s (neighbours, normals, triangulation; PCL 1.13's peer needs about 13 s there).
//! Criterion: `cargo bench -p mb-greedy-projection --bench greedy`.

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
        // The vertices are the input points: a face's colour is its three corners' mean.
        if let Some(c) = &cloud.color {
            mesh.face_colors = Some(
                mesh.triangles
                    .iter()
                    .map(|t| {
                        let [a, b, d] = t.map(|i| c[i as usize]);
                        [0, 1, 2].map(|k| {
                            ((u16::from(a[k]) + u16::from(b[k]) + u16::from(d[k]) + 1) / 3) as u8
                        })
                    })
                    .collect(),
            );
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
        c.insert("zero_area_flipped".into(), res.zero_area_flipped as f64);
        c.insert("knn_queries".into(), res.knn_queries as f64);
        c.insert("threads".into(), rayon::current_num_threads() as f64);
        out.mesh = mesh;
        Ok(out)
    }
}
