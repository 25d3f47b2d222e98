//! Plots of a calibration table: each statistic's simulated and real histograms side by side
//! (grouped bars, one group per bin), and the median nearest-neighbour spacing against range as
//! two curves. Drawn with [`crate::plots`], written as PNG and SVG.

use std::path::Path;

use crate::calibration::{CalibrationStatistics, StatisticComparison};
use crate::error::EvalError;
use crate::plots::{self, BarChartSpec, BarSeries, ChartSpec, LegendPosition, PlotFiles, Series};

/// Colours of the two clouds in every calibration plot (simulated blue, real orange).
pub const SIMULATED_COLOR: [u8; 3] = [31, 119, 180];
/// See [`SIMULATED_COLOR`].
pub const REAL_COLOR: [u8; 3] = [255, 127, 14];

/// Names of the two clouds for legends and titles.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ComparedClouds {
    /// Legend entry of the simulated cloud, e.g. `"simulated thermogauss (3dtk-sample profile)"`.
    pub simulated: String,
    /// Legend entry of the real cloud.
    pub real: String,
}

/// Write one grouped-bar chart per statistic of `table` (`<dir>/<statistic>.png/.svg`) and the
/// spacing-against-range curves (`<dir>/spacing_by_range.png/.svg`, when both clouds have a
/// sensor origin). Returns the files written.
///
/// # Errors
/// As [`plots::bar_chart`] and [`plots::line_chart`].
pub fn write_calibration_plots(
    dir: &Path,
    table: &[StatisticComparison],
    simulated: &CalibrationStatistics,
    real: &CalibrationStatistics,
    names: &ComparedClouds,
) -> Result<Vec<PlotFiles>, EvalError> {
    let mut files = Vec::new();
    for row in table {
        let (Some(hs), Some(hr)) = (&row.histograms.0, &row.histograms.1) else {
            continue;
        };
        let spec = BarChartSpec {
            title: format!(
                "{} at s = {} m: total variation {:.3}",
                row.statistic, simulated.voxel_size, row.distance
            ),
            x_label: row.statistic.replace('_', " "),
            y_label: "share".into(),
            categories: hs.labels.clone(),
            series: vec![
                BarSeries {
                    name: names.simulated.clone(),
                    values: hs.shares(),
                    color: Some(SIMULATED_COLOR),
                },
                BarSeries {
                    name: names.real.clone(),
                    values: hr.shares(),
                    color: Some(REAL_COLOR),
                },
            ],
            value_labels: hs.labels.len() <= 6,
            legend: LegendPosition::UpperLeft,
            ..BarChartSpec::default()
        };
        files.push(plots::bar_chart(&dir.join(row.statistic), &spec)?);
    }
    if !simulated.spacing_by_range.is_empty() && !real.spacing_by_range.is_empty() {
        let curve = |s: &CalibrationStatistics| -> Vec<(f64, f64)> {
            s.spacing_by_range
                .iter()
                .map(|b| {
                    let mid = if b.range_max.is_finite() {
                        (b.range_min.max(0.25) * b.range_max).sqrt()
                    } else {
                        b.range_min * 1.4
                    };
                    (mid, b.median_spacing * 1000.0)
                })
                .collect()
        };
        let mut sim = Series::new(names.simulated.clone(), curve(simulated));
        sim.color = Some(SIMULATED_COLOR);
        let mut rl = Series::new(names.real.clone(), curve(real));
        rl.color = Some(REAL_COLOR);
        let spec = ChartSpec {
            title: "median nearest-neighbour spacing against range".into(),
            x_label: "range from the sensor (m)".into(),
            y_label: "median spacing (mm)".into(),
            log_x: true,
            log_y: true,
            series: vec![sim, rl],
            ..ChartSpec::default()
        };
        files.push(plots::line_chart(&dir.join("spacing_by_range"), &spec)?);
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::calibration::{compare, StatisticsOptions};
    use mb_core::{Ensemble, PointCloud, Scan};
    use nalgebra::{Isometry3, Point3};

    fn ensemble(step: f64) -> Ensemble {
        let mut positions = Vec::new();
        let n = (3.0 / step) as usize;
        for i in 0..n {
            for j in 0..n {
                positions.push(Point3::new(
                    i as f64 * step,
                    j as f64 * step,
                    0.01 * (i % 3) as f64,
                ));
            }
        }
        Ensemble::single(Scan {
            name: "s".into(),
            world_from_scan: Isometry3::identity(),
            sensor_origin_in_world: Some(Point3::new(0.0, 0.0, 1.5)),
            cloud: PointCloud {
                positions,
                ..PointCloud::default()
            },
        })
    }

    #[test]
    fn writes_one_chart_per_statistic_and_the_range_curve() {
        let dir = tempfile::tempdir().unwrap();
        let o = StatisticsOptions::default();
        let a = CalibrationStatistics::of_ensemble(&ensemble(0.05), 0.2, &o).unwrap();
        let b = CalibrationStatistics::of_ensemble(&ensemble(0.08), 0.2, &o).unwrap();
        let table = compare(&a, &b);
        let names = ComparedClouds {
            simulated: "simulated grid".into(),
            real: "real grid".into(),
        };
        let files = write_calibration_plots(dir.path(), &table, &a, &b, &names).unwrap();
        assert_eq!(files.len(), 5);
        let svg = std::fs::read_to_string(dir.path().join("planarity.svg")).unwrap();
        assert!(svg.contains("simulated grid") && svg.contains("real grid"));
        assert!(dir.path().join("spacing_by_range.png").is_file());
    }
}
