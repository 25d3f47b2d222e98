//! The suite's plots across clouds: one bar per method and cloud (at the cloud's cell) for
//! time, error both ways, coverage and compression; voxel planes' compact-file
//! rate-distortion curve of every cloud; every method's file size against its error.

use anyhow::Result;
use std::path::Path;

use mb_eval::plots::{self, BarChartSpec, BarSeries, ChartSpec, Series};

use super::outcome::SuiteRun;
use super::report::PLOTS;
use crate::eval::csv::Row;
use crate::eval::experiments::Experiment;
use crate::eval::plots::{rate_distortion_methods, rate_distortion_series, RATE_DISTORTION_PLOT};

/// What each plot of [`PLOTS`] shows: y label, log axis, the value of a row.
type Measure = (&'static str, bool, fn(&Row) -> Option<f64>);

const MEASURES: [Measure; 5] = [
    ("time per mesh (s, log)", true, |r| r.time_s),
    ("mean point-to-surface distance (mm, log)", true, |r| {
        r.p2s_mean.map(|m| m * 1000.0)
    }),
    ("mean mesh-to-points distance (mm, log)", true, |r| {
        r.s2p_mean.map(|m| m * 1000.0)
    }),
    ("share of points within s/2 of the mesh", false, |r| {
        r.coverage
    }),
    ("input bytes / output bytes (log)", true, |r| {
        r.compression_bytes
    }),
];

/// Write the plots into `<out>/plots/`.
pub fn plots(suite: &SuiteRun, rows: &[Row]) -> Result<()> {
    let clouds: Vec<(&str, f64)> = suite
        .clouds
        .iter()
        .filter_map(|c| c.outcome.as_ref().ok())
        .map(|(ctx, _)| (ctx.name.as_str(), ctx.reference_size))
        .collect();
    if clouds.is_empty() {
        return Ok(());
    }
    let main = |cloud: &str, s: f64, method: &str| {
        rows.iter().find(|r| {
            r.experiment == Experiment::Main.name()
                && r.dataset == cloud
                && r.method == method
                && r.status == "ok"
                && (r.voxel_size - s).abs() < 1e-12
        })
    };
    let mut methods: Vec<&str> = Vec::new();
    for r in rows
        .iter()
        .filter(|r| r.experiment == Experiment::Main.name())
    {
        if !methods.contains(&r.method.as_str()) {
            methods.push(&r.method);
        }
    }
    let dir = suite.out.join("plots");
    std::fs::create_dir_all(&dir)?;
    for ((name, caption), (y_label, log_y, value)) in PLOTS.iter().zip(MEASURES) {
        let series: Vec<BarSeries> = methods
            .iter()
            .map(|m| BarSeries {
                name: (*m).to_string(),
                values: clouds
                    .iter()
                    .map(|(c, s)| main(c, *s, m).and_then(value).unwrap_or(f64::NAN))
                    .collect(),
                color: None,
            })
            .collect();
        plots::bar_chart(
            &dir.join(name),
            &BarChartSpec {
                title: format!("real clouds — {}", caption.to_lowercase()),
                y_label: y_label.into(),
                log_y,
                categories: clouds
                    .iter()
                    .map(|(c, s)| format!("{c}\n({s} m)"))
                    .collect(),
                series,
                ..BarChartSpec::default()
            },
        )?;
    }
    rate_distortion(&dir, &clouds, rows)?;
    rate_distortion_methods(
        &dir,
        "real clouds — file size against error, every method and peer (one point per cloud)".into(),
        rows,
    )
}

/// Voxel planes' compact file per cloud: bytes per voxel against the decoded error relative
/// to the full mesh's, over fixed normal and offset bits (each cloud's first curve of
/// [`rate_distortion_series`]).
fn rate_distortion(dir: &Path, clouds: &[(&str, f64)], rows: &[Row]) -> Result<()> {
    let series: Vec<Series> = clouds
        .iter()
        .filter_map(|(c, s)| {
            let of: Vec<Row> = rows.iter().filter(|r| r.dataset == *c).cloned().collect();
            let [plane, _] = rate_distortion_series(&of);
            (!plane.points.is_empty()).then(|| Series {
                name: format!("{c} ({s} m)"),
                ..plane
            })
        })
        .collect();
    if series.is_empty() {
        return Ok(());
    }
    plots::line_chart(
        &dir.join(RATE_DISTORTION_PLOT),
        &ChartSpec {
            title:
                "real clouds — compact map file: size against decoded error (fixed normal & offset bits)"
                    .into(),
            x_label: "compact file bytes per voxel".into(),
            y_label: "decoded p2s mean / full mesh's".into(),
            series,
            ..ChartSpec::default()
        },
    )?;
    Ok(())
}
