//! Error, ground-truth, compression and topology metrics (docs/design.md, *Measuring*).
//!
//! - [`MeshDistance`]: exact point-to-triangle distance through parry3d-f64's BVH.
//! - [`point_to_surface`]: input points → mesh, [`DistanceStats`] and [`coverage`].
//! - [`reverse_distance`]: area-uniform mesh samples ([`sample_mesh_area_uniform`]) → nearest
//!   input point ([`PointIndex`], kiddo).
//! - [`ground_truth_metrics`]: accuracy, completeness, Chamfer-L1, precision/recall/F-score.
//! - [`published_protocol`]: SHINE-Mapping / PIN-SLAM's `eval_mesh` against reference points.
//! - [`Compression`], [`topology_summary`].

mod compression;
mod distance;
mod gt;
mod protocol;
mod sampling;
mod stats;
mod topology;

pub use compression::Compression;
pub use distance::{
    brute_force_distance, closest_point_on_segment, closest_point_on_triangle, morton_order,
    point_segment_distance, point_triangle_distance, ClosestPoint, MeshDistance,
};
pub use gt::{ground_truth_metrics, GtMetrics};
pub use protocol::{
    crop_to_box, protocol_scores, published_protocol, voxel_downsample, ProtocolMetrics,
    ProtocolParams,
};
pub use sampling::{
    reverse_distance, reverse_distance_points, sample_mesh_area_uniform, PointIndex,
};
pub use stats::{coverage, subsample_indices, DistanceStats};
pub use topology::{topology_summary, TopologySummary};

use nalgebra::Point3;

/// Point-to-surface error of `points_in_world` against the mesh behind `mesh_distance`.
///
/// When there are more than `max_samples` points, a seeded uniform subsample of `max_samples`
/// ([`subsample_indices`]) is measured instead; `DistanceStats::count` says how many were.
/// `max_samples == 0` means "all points".
pub fn point_to_surface(
    points_in_world: &[Point3<f64>],
    mesh_distance: &MeshDistance,
    max_samples: usize,
    seed: u64,
) -> DistanceStats {
    DistanceStats::from_distances(point_to_surface_distances(
        points_in_world,
        mesh_distance,
        max_samples,
        seed,
    ))
}

/// The distances behind [`point_to_surface`] (same subsample), e.g. for [`coverage`] or a
/// histogram.
pub fn point_to_surface_distances(
    points_in_world: &[Point3<f64>],
    mesh_distance: &MeshDistance,
    max_samples: usize,
    seed: u64,
) -> Vec<f64> {
    if max_samples == 0 || points_in_world.len() <= max_samples {
        return mesh_distance.distances(points_in_world);
    }
    let picked: Vec<Point3<f64>> = subsample_indices(points_in_world.len(), max_samples, seed)
        .into_iter()
        .map(|i| points_in_world[i])
        .collect();
    mesh_distance.distances(&picked)
}

#[cfg(test)]
mod tests {
    use super::*;
    use mb_core::TriangleMesh;

    #[test]
    fn subsampled_point_to_surface() {
        let m = TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
            ],
            triangles: vec![[0, 1, 2]],
            ..TriangleMesh::default()
        };
        let md = MeshDistance::new(&m).unwrap();
        let pts: Vec<_> = (0..1000)
            .map(|i| Point3::new(0.1, 0.1, i as f64 / 1000.0))
            .collect();
        let all = point_to_surface(&pts, &md, 0, 1);
        assert_eq!(all.count, 1000);
        assert!((all.mean - 0.4995).abs() < 1e-12);
        let sub = point_to_surface(&pts, &md, 100, 1);
        assert_eq!(sub.count, 100);
        assert_eq!(sub, point_to_surface(&pts, &md, 100, 1));
        assert!((sub.mean - 0.5).abs() < 0.1);
        let d = point_to_surface_distances(&pts, &md, 0, 1);
        assert_eq!(coverage(&d, 0.25), 0.251);
    }
}
