//! Calibration statistics: the properties of a point cloud that decide how meshers behave,
//! and their distance between a simulated and a real cloud.
//!
//! Four statistics, each a histogram, compared by total variation
//! ([`histogram::total_variation`], 0 = same shape, 1 = disjoint):
//!
//! | name | what | bins |
//! |---|---|---|
//! | `spacing_over_range` | nearest-neighbour spacing divided by the range from the sensor (an angle in radians: the sampling density against range, free of the scene's range distribution) | duplicates (spacing 0), ¼-decade bins from 10⁻⁴ to 1, isolated (no neighbour within [`ISOLATED_FACTOR`]·s) |
//! | `points_per_voxel` | points in each occupied voxel of edge s | 1, 2, 3, 4–5, 6–7, 8–11, …, ≥ 256 |
//! | `planarity` | `1 − λ0/λ1` of each voxel with ≥ 4 points | < 0.9, 0.9–0.95, 0.95–0.99, ≥ 0.99 |
//! | `sparse_voxel_share` | voxels with fewer than 4 points (no plane fit) | < 4, ≥ 4 |
//!
//! The nearest-neighbour spacing is exact ([`neighbours::nearest_neighbour_distances`], a
//! hierarchy of uniform hash grids checked against brute force). Statistics are taken over the
//! whole ensemble in its world frame, as the meshers see it.

pub mod histogram;
pub mod neighbours;
pub mod plot;
pub mod voxels;

use mb_core::Ensemble;
use nalgebra::Point3;
use serde::Serialize;

use crate::error::EvalError;
pub use histogram::{total_variation, Histogram};

/// A point counts as isolated when no other point lies within this many voxel sizes.
pub const ISOLATED_FACTOR: f64 = 16.0;

/// Lower edges (metres) of the range bins of [`CalibrationStatistics::spacing_by_range`].
pub const RANGE_BIN_EDGES: [f64; 10] = [0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0];

const PPV_EDGES: [u32; 16] = [1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256];
const PLANARITY_EDGES: [f64; 4] = [0.0, 0.9, 0.95, 0.99];
const SPACING_DECADES: (i32, i32) = (-16, 0); // quarter decades: 10^-4 .. 10^0

/// Median nearest-neighbour spacing of the points in one range bin.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RangeBinSpacing {
    /// Lower edge of the bin (metres).
    pub range_min: f64,
    /// Upper edge (metres, infinite for the last bin).
    pub range_max: f64,
    /// Points in the bin (isolated points included).
    pub points: usize,
    /// Median spacing (metres) of the non-isolated points, NaN when there are none.
    pub median_spacing: f64,
}

/// The calibration statistics of one cloud at one voxel size.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CalibrationStatistics {
    /// Voxel size (metres).
    pub voxel_size: f64,
    /// Finite points measured.
    pub points: usize,
    /// Occupied voxels.
    pub occupied_voxels: usize,
    /// Spacing / range histogram; `None` when no scan has a sensor origin.
    pub spacing_over_range: Option<Histogram>,
    /// Median spacing per range bin ([`RANGE_BIN_EDGES`]); empty without a sensor origin.
    pub spacing_by_range: Vec<RangeBinSpacing>,
    /// Median spacing / range (radians), NaN without a sensor origin.
    pub median_spacing_over_range: f64,
    /// Points per occupied voxel.
    pub points_per_voxel: Histogram,
    /// Median points per occupied voxel.
    pub median_points_per_voxel: f64,
    /// Planarity of the voxels with at least 4 points.
    pub planarity: Histogram,
    /// `[voxels with < 4 points, voxels with ≥ 4]`.
    pub sparse_voxels: Histogram,
}

/// How [`CalibrationStatistics::of_ensemble`] measures.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StatisticsOptions {
    /// Sensor origin for scans that carry none (e.g. a LiDAR sweep in the sensor frame).
    pub fallback_sensor_origin: Option<Point3<f64>>,
}

fn labels_ppv() -> Vec<String> {
    PPV_EDGES
        .iter()
        .enumerate()
        .map(|(i, &lo)| match PPV_EDGES.get(i + 1) {
            Some(&hi) if hi == lo + 1 => lo.to_string(),
            Some(&hi) => format!("{lo}-{}", hi - 1),
            None => format!(">={lo}"),
        })
        .collect()
}

fn labels_spacing() -> Vec<String> {
    let mut v = vec!["duplicate".to_string()];
    let (lo, hi) = SPACING_DECADES;
    for q in lo..hi {
        v.push(format!("1e{:.2}", q as f64 / 4.0));
    }
    v.push("isolated".to_string());
    v
}

fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_unstable_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    }
}

impl CalibrationStatistics {
    /// The statistics of every finite point of `ensemble` (world frame) at `voxel_size`.
    ///
    /// # Errors
    /// [`EvalError::InvalidParameter`] for a voxel size that is not positive and finite;
    /// [`EvalError::EmptyPoints`] when the ensemble has no finite point.
    pub fn of_ensemble(
        ensemble: &Ensemble,
        voxel_size: f64,
        options: &StatisticsOptions,
    ) -> Result<Self, EvalError> {
        if !(voxel_size > 0.0 && voxel_size.is_finite()) {
            return Err(EvalError::InvalidParameter {
                name: "voxel_size",
                value: voxel_size.to_string(),
                reason: "the voxel size must be positive and finite (metres)",
            });
        }
        let finite = |p: &Point3<f64>| p.x.is_finite() && p.y.is_finite() && p.z.is_finite();
        let mut points = Vec::with_capacity(ensemble.point_count());
        let mut origins = Vec::with_capacity(ensemble.point_count());
        for scan in &ensemble.scans {
            let origin = scan
                .sensor_origin_in_world
                .or(options.fallback_sensor_origin);
            for p in scan.cloud.positions.iter().filter(|p| finite(p)) {
                points.push(*p);
                origins.push(origin);
            }
        }
        if points.is_empty() {
            return Err(EvalError::EmptyPoints {
                what: "calibration",
            });
        }
        let voxels = voxels::voxel_summary(&points, voxel_size);
        let mut points_per_voxel = Histogram::new(labels_ppv());
        for &c in &voxels.points_per_voxel {
            points_per_voxel.counts[PPV_EDGES.partition_point(|&e| e <= c).saturating_sub(1)] += 1;
        }
        let mut counts: Vec<f64> = voxels.points_per_voxel.iter().map(|&c| c as f64).collect();
        let median_points_per_voxel = median(&mut counts);
        let mut planarity = Histogram::new(
            ["<0.9", "0.9-0.95", "0.95-0.99", ">=0.99"]
                .map(String::from)
                .to_vec(),
        );
        for &p in &voxels.planarity {
            planarity.counts[histogram::bin_of(p, &PLANARITY_EDGES)] += 1;
        }
        let dense = voxels.planarity.len() as u64;
        let sparse_voxels = Histogram {
            labels: vec!["<4".into(), ">=4".into()],
            counts: vec![voxels.points_per_voxel.len() as u64 - dense, dense],
        };
        let (spacing_over_range, spacing_by_range, median_spacing_over_range) =
            if origins.iter().any(Option::is_some) {
                spacing_statistics(&points, &origins, voxel_size)
            } else {
                (None, Vec::new(), f64::NAN)
            };
        Ok(Self {
            voxel_size,
            points: points.len(),
            occupied_voxels: voxels.points_per_voxel.len(),
            spacing_over_range,
            spacing_by_range,
            median_spacing_over_range,
            points_per_voxel,
            median_points_per_voxel,
            planarity,
            sparse_voxels,
        })
    }

    /// Share of the planar voxels (≥ 4 points) with planarity at least 0.99.
    pub fn planar_share(&self) -> f64 {
        self.planarity.shares().last().copied().unwrap_or(f64::NAN)
    }

    /// Share of the occupied voxels with fewer than 4 points.
    pub fn sparse_share(&self) -> f64 {
        self.sparse_voxels
            .shares()
            .first()
            .copied()
            .unwrap_or(f64::NAN)
    }
}

type SpacingStatistics = (Option<Histogram>, Vec<RangeBinSpacing>, f64);

fn spacing_statistics(
    points: &[Point3<f64>],
    origins: &[Option<Point3<f64>>],
    voxel_size: f64,
) -> SpacingStatistics {
    let spacing = neighbours::nearest_neighbour_distances(
        points,
        voxel_size / 16.0,
        ISOLATED_FACTOR * voxel_size,
    );
    let mut hist = Histogram::new(labels_spacing());
    let last = hist.counts.len() - 1;
    let mut ratios = Vec::with_capacity(points.len());
    let mut by_range: Vec<(usize, Vec<f64>)> = vec![(0, Vec::new()); RANGE_BIN_EDGES.len()];
    let (lo, hi) = SPACING_DECADES;
    for ((p, o), &d) in points.iter().zip(origins).zip(&spacing) {
        let Some(o) = o else { continue };
        let range = (p - o).norm();
        let bin = histogram::bin_of(range, &RANGE_BIN_EDGES);
        by_range[bin].0 += 1;
        if d.is_infinite() {
            hist.counts[last] += 1;
            continue;
        }
        by_range[bin].1.push(d);
        if d == 0.0 {
            hist.counts[0] += 1;
            ratios.push(0.0);
            continue;
        }
        let ratio = d / range.max(f64::MIN_POSITIVE);
        ratios.push(ratio);
        let q = (ratio.log10() * 4.0).floor() as i64;
        let q = q.clamp(lo as i64, hi as i64 - 1);
        hist.counts[1 + (q - lo as i64) as usize] += 1;
    }
    let spacing_by_range = by_range
        .into_iter()
        .enumerate()
        .filter(|(_, (n, _))| *n > 0)
        .map(|(i, (n, mut d))| RangeBinSpacing {
            range_min: RANGE_BIN_EDGES[i],
            range_max: RANGE_BIN_EDGES.get(i + 1).copied().unwrap_or(f64::INFINITY),
            points: n,
            median_spacing: median(&mut d),
        })
        .collect();
    (Some(hist), spacing_by_range, median(&mut ratios))
}

/// One row of a calibration table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StatisticComparison {
    /// `spacing_over_range`, `points_per_voxel`, `planarity` or `sparse_voxel_share`.
    pub statistic: &'static str,
    /// What [`Self::simulated`] and [`Self::real`] summarise (the distance is over the whole
    /// histogram).
    pub summary: &'static str,
    /// Summary of the simulated cloud.
    pub simulated: f64,
    /// Summary of the real cloud.
    pub real: f64,
    /// Total variation between the two histograms (NaN when one is missing).
    pub distance: f64,
    /// The histograms, simulated first (`None` when missing, e.g. no sensor origin).
    pub histograms: (Option<Histogram>, Option<Histogram>),
}

/// The calibration table of a simulated cloud against a real one (same voxel size expected).
pub fn compare(
    simulated: &CalibrationStatistics,
    real: &CalibrationStatistics,
) -> Vec<StatisticComparison> {
    let row =
        |statistic, summary, s: f64, r: f64, hs: Option<&Histogram>, hr: Option<&Histogram>| {
            let distance = match (hs, hr) {
                (Some(a), Some(b)) => total_variation(a, b),
                _ => f64::NAN,
            };
            StatisticComparison {
                statistic,
                summary,
                simulated: s,
                real: r,
                distance,
                histograms: (hs.cloned(), hr.cloned()),
            }
        };
    vec![
        row(
            "spacing_over_range",
            "median nearest-neighbour spacing / range (rad)",
            simulated.median_spacing_over_range,
            real.median_spacing_over_range,
            simulated.spacing_over_range.as_ref(),
            real.spacing_over_range.as_ref(),
        ),
        row(
            "points_per_voxel",
            "median points per occupied voxel",
            simulated.median_points_per_voxel,
            real.median_points_per_voxel,
            Some(&simulated.points_per_voxel),
            Some(&real.points_per_voxel),
        ),
        row(
            "planarity",
            "share of voxels (>= 4 points) with planarity >= 0.99",
            simulated.planar_share(),
            real.planar_share(),
            Some(&simulated.planarity),
            Some(&real.planarity),
        ),
        row(
            "sparse_voxel_share",
            "share of occupied voxels with < 4 points",
            simulated.sparse_share(),
            real.sparse_share(),
            Some(&simulated.sparse_voxels),
            Some(&real.sparse_voxels),
        ),
    ]
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use mb_core::{PointCloud, Scan};
    use nalgebra::Isometry3;

    fn grid_scan(step: f64, origin: Option<Point3<f64>>) -> Scan {
        // A 2 m × 2 m square of points at z = 0, `step` apart, seen from `origin`.
        let n = (2.0 / step).round() as usize;
        let mut positions = Vec::new();
        for i in 0..n {
            for j in 0..n {
                positions.push(Point3::new(
                    0.025 + i as f64 * step,
                    0.025 + j as f64 * step,
                    0.05,
                ));
            }
        }
        Scan {
            name: "grid".into(),
            world_from_scan: Isometry3::identity(),
            sensor_origin_in_world: origin,
            cloud: PointCloud {
                positions,
                ..PointCloud::default()
            },
        }
    }

    #[test]
    fn statistics_of_a_regular_grid() {
        let e = Ensemble::single(grid_scan(0.05, Some(Point3::new(1.0, 1.0, 10.05))));
        let s = CalibrationStatistics::of_ensemble(&e, 0.2, &StatisticsOptions::default()).unwrap();
        // 40 × 40 points; voxels of 0.2 m hold 4 × 4 = 16 points (the grid starts 0.025 m in).
        assert_eq!(s.points, 1600);
        assert_eq!(s.occupied_voxels, 100);
        assert_eq!(s.median_points_per_voxel, 16.0);
        assert_eq!(
            s.points_per_voxel.counts[7], 100,
            "{:?}",
            s.points_per_voxel
        );
        assert_eq!(s.planar_share(), 1.0);
        assert_eq!(s.sparse_share(), 0.0);
        // Spacing 0.05 m at ranges 10–10.1 m: ratio ≈ 0.005, the quarter decade 10^-2.5..10^-2.25.
        let h = s.spacing_over_range.as_ref().unwrap();
        let bin = h.labels.iter().position(|l| l == "1e-2.50").unwrap();
        assert_eq!(h.counts[bin], 1600);
        assert!((s.median_spacing_over_range - 0.05 / 10.05).abs() < 2e-4);
        assert_eq!(s.spacing_by_range.len(), 1);
        assert!((s.spacing_by_range[0].median_spacing - 0.05).abs() < 1e-12);
        // Against itself every distance is 0; against a sparser grid the voxels hold 4 points.
        let table = compare(&s, &s);
        assert!(table.iter().all(|r| r.distance == 0.0));
        let sparse = Ensemble::single(grid_scan(0.1, Some(Point3::new(1.0, 1.0, 10.05))));
        let t = CalibrationStatistics::of_ensemble(&sparse, 0.2, &StatisticsOptions::default())
            .unwrap();
        let table = compare(&t, &s);
        assert_eq!(table[1].statistic, "points_per_voxel");
        assert_eq!(table[1].distance, 1.0);
        assert_eq!(table[1].simulated, 4.0);
        assert_eq!(table[2].distance, 0.0);
    }

    #[test]
    fn missing_origin_and_bad_input() {
        let e = Ensemble::single(grid_scan(0.1, None));
        let s = CalibrationStatistics::of_ensemble(&e, 0.2, &StatisticsOptions::default()).unwrap();
        assert!(s.spacing_over_range.is_none() && s.median_spacing_over_range.is_nan());
        let table = compare(&s, &s);
        assert!(table[0].distance.is_nan() && table[1].distance == 0.0);
        let with = CalibrationStatistics::of_ensemble(
            &e,
            0.2,
            &StatisticsOptions {
                fallback_sensor_origin: Some(Point3::origin()),
            },
        )
        .unwrap();
        assert!(with.spacing_over_range.is_some());
        assert!(matches!(
            CalibrationStatistics::of_ensemble(&e, 0.0, &StatisticsOptions::default()),
            Err(EvalError::InvalidParameter { .. })
        ));
        assert!(matches!(
            CalibrationStatistics::of_ensemble(
                &Ensemble::default(),
                0.2,
                &StatisticsOptions::default()
            ),
            Err(EvalError::EmptyPoints { .. })
        ));
    }
}
