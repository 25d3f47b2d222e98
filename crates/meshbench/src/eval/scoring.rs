//! Scoring a mesh against the input: counts and compression, point-to-surface error both
//! ways, coverage and, on simulated data, the ground-truth metrics.

use anyhow::Result;
use mb_core::TriangleMesh;
use mb_eval::metrics::{self, Compression, MeshDistance, PointIndex};
use mb_eval::metrics::{published_protocol, ProtocolParams};
use nalgebra::Point3;

use super::context::EvalContext;
use super::csv::Row;

/// Number of area-uniform mesh samples for the reverse distance and ground-truth accuracy.
pub const MESH_SAMPLES: usize = 200_000;

/// The published protocol as the harness runs it on simulated data: the Newer College settings
/// (an outdoor scan at the scale of these sets) with the run's mesh sample count instead of
/// the papers' 10^7.
pub fn protocol_params(seed: u64) -> ProtocolParams {
    ProtocolParams {
        mesh_samples: MESH_SAMPLES,
        seed,
        ..ProtocolParams::newer_college()
    }
}

/// The input as the metrics see it, prepared once per run.
pub struct Scorer {
    /// Every input point, all scans merged.
    pub points: Vec<Point3<f64>>,
    /// The seeded sample the point-to-surface error is measured over.
    error_sample: Vec<Point3<f64>>,
    /// Nearest-input-point index for the reverse distance.
    index: PointIndex,
}

impl Scorer {
    /// Merge the points and draw the seeded error sample.
    pub fn new(ctx: &EvalContext) -> Result<Self> {
        let points: Vec<Point3<f64>> = ctx
            .data
            .ensemble
            .scans
            .iter()
            .flat_map(|s| s.cloud.positions.iter().copied())
            .collect();
        let error_sample = if points.len() <= ctx.args.max_error_points {
            points.clone()
        } else {
            metrics::subsample_indices(points.len(), ctx.args.max_error_points, ctx.args.seed)
                .into_iter()
                .map(|i| points[i])
                .collect()
        };
        let index = PointIndex::new(&points)?;
        Ok(Self {
            points,
            error_sample,
            index,
        })
    }

    /// The seeded sample the point-to-surface error is measured over.
    pub fn error_sample(&self) -> &[Point3<f64>] {
        &self.error_sample
    }

    /// The point-to-surface mean of `mesh` over the error sample (the `p2s_mean` of
    /// [`Scorer::score`]); `None` for an empty mesh.
    pub fn p2s_mean(&self, mesh: &TriangleMesh) -> Result<Option<f64>> {
        if mesh.is_empty() {
            return Ok(None);
        }
        let d = MeshDistance::new(mesh)?.distances(&self.error_sample);
        Ok(Some(metrics::DistanceStats::from_distances(d).mean))
    }

    /// Fill the count, compression, error and (simulated data) ground-truth columns of `row`
    /// for `mesh` made at voxel size `s`.
    pub fn score(
        &self,
        ctx: &EvalContext,
        row: &mut Row,
        mesh: &TriangleMesh,
        s: f64,
    ) -> Result<()> {
        row.vertices = Some(mesh.vertex_count());
        row.triangles = Some(mesh.triangle_count());
        let c = Compression::of(self.points.len(), mesh);
        row.input_bytes = Some(c.input_bytes);
        row.output_bytes = Some(c.output_bytes);
        row.compression_bytes = Some(c.ratio_bytes);
        row.points_per_vertex = Some(c.points_per_vertex);
        row.points_per_triangle = Some(c.points_per_triangle);
        if mesh.is_empty() {
            return Ok(());
        }
        let md = MeshDistance::new(mesh)?;
        let d = md.distances(&self.error_sample);
        let st = metrics::DistanceStats::from_distances(d.clone());
        row.p2s_mean = Some(st.mean);
        row.p2s_rms = Some(st.rms);
        row.p2s_median = Some(st.median);
        row.p2s_p95 = Some(st.p95);
        row.p2s_max = Some(st.max);
        row.p2s_points = Some(st.count);
        row.coverage = Some(metrics::coverage(&d, s / 2.0));
        let rev = metrics::reverse_distance(mesh, &self.index, MESH_SAMPLES, ctx.args.seed)?;
        row.s2p_mean = Some(rev.mean);
        row.s2p_rms = Some(rev.rms);
        row.s2p_median = Some(rev.median);
        row.s2p_p95 = Some(rev.p95);
        row.s2p_max = Some(rev.max);
        if let Some(gt) = &ctx.data.ground_truth {
            let scene = &gt.scene;
            let dist = |p: &Point3<f64>| scene.distance(p);
            let g = metrics::ground_truth_metrics(
                mesh,
                &md,
                &dist,
                &gt.surface_samples,
                s,
                MESH_SAMPLES,
                ctx.args.seed,
            )?;
            row.gt_tau = Some(s);
            row.gt_accuracy_mean = Some(g.accuracy.mean);
            row.gt_completeness_mean = Some(g.completeness.mean);
            row.gt_chamfer_l1 = Some(g.chamfer_l1);
            row.gt_precision = Some(g.precision);
            row.gt_recall = Some(g.recall);
            row.gt_fscore = Some(g.fscore);
            let params = protocol_params(ctx.args.seed);
            let p = published_protocol(mesh, &gt.surface_samples, &params)?;
            row.proto_name = Some(params.name);
            row.proto_accuracy_mean = Some(p.accuracy_mean);
            row.proto_completeness_mean = Some(p.completeness_mean);
            row.proto_chamfer_l1 = Some(p.chamfer_l1);
            row.proto_chamfer_l2 = Some(p.chamfer_l2);
            row.proto_precision = Some(p.precision);
            row.proto_recall = Some(p.recall);
            row.proto_fscore = Some(p.fscore);
        }
        Ok(())
    }
}
