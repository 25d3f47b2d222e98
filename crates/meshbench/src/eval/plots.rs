//! The plots of an evaluation (PNG and SVG).

use std::path::Path;

use anyhow::Result;
use mb_eval::plots::{self, BarChartSpec, BarSeries, ChartSpec, Series};

use super::context::EvalContext;
use super::csv::Row;
use super::experiments::{ablation, Experiment};
use crate::peers::label;
use mb_voxel_planes::compact::CompactParams;

/// The characters of a method's name per line under its bars (at most nine groups across).
const CATEGORY_WIDTH: usize = 13;

fn ok<'a>(rows: &'a [Row], experiment: &'a str) -> impl Iterator<Item = &'a Row> + 'a {
    rows.iter()
        .filter(move |r| r.experiment == experiment && r.status == "ok")
}

fn methods(rows: &[Row]) -> Vec<String> {
    let mut m: Vec<String> = Vec::new();
    for r in rows {
        if !m.contains(&r.method) {
            m.push(r.method.clone());
        }
    }
    m
}

/// One series per method of `(x, y)` over the rows of an experiment.
fn series_by_method(
    rows: &[Row],
    experiment: &str,
    x: impl Fn(&Row) -> Option<f64>,
    y: impl Fn(&Row) -> Option<f64>,
) -> Vec<Series> {
    methods(rows)
        .into_iter()
        .filter_map(|m| {
            let mut pts: Vec<(f64, f64)> = ok(rows, experiment)
                .filter(|r| r.method == m)
                .filter_map(|r| Some((x(r)?, y(r)?)))
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            (!pts.is_empty()).then(|| Series::new(m, pts))
        })
        .collect()
}

/// Write every plot into `<out>/plots/` (PNG and SVG).
pub fn plots(ctx: &EvalContext, rows: &[Row]) -> Result<()> {
    let dir = ctx.out.join("plots");
    std::fs::create_dir_all(&dir)?;
    method_bars(ctx, &dir, rows)?;
    curves(ctx, &dir, rows)?;
    ablation_bars(ctx, &dir, rows)?;
    precision_vs_coverage(ctx, &dir, rows)?;
    compact_rate_distortion(ctx, &dir, rows)?;
    rate_distortion_methods(
        &dir,
        format!(
            "{} — file size against error, every method (one point per voxel size)",
            ctx.name
        ),
        rows,
    )
}

/// Time, error and compression per method at the reference voxel size.
fn method_bars(ctx: &EvalContext, dir: &Path, rows: &[Row]) -> Result<()> {
    let title = |t: &str| format!("{} — {t}", ctx.name);
    let s_ref = ctx.reference_size;
    let at_ref = |r: &&Row| (r.voxel_size - s_ref).abs() < 1e-12;
    let main_ref: Vec<&Row> = ok(rows, "main").filter(at_ref).collect();
    let single: Vec<&Row> = ok(rows, "single-thread").collect();
    if !main_ref.is_empty() {
        let cats: Vec<String> = main_ref
            .iter()
            .map(|r| label::stacked(&r.method, &r.params, CATEGORY_WIDTH))
            .collect();
        let mut time_series = vec![bar(
            format!("{} threads", ctx.threads),
            main_ref
                .iter()
                .map(|r| r.time_s.unwrap_or(f64::NAN))
                .collect(),
        )];
        if !single.is_empty() {
            time_series.push(bar(
                "1 thread",
                main_ref
                    .iter()
                    .map(|m| {
                        single
                            .iter()
                            .find(|r| r.method == m.method)
                            .and_then(|r| r.time_s)
                            .unwrap_or(f64::NAN)
                    })
                    .collect(),
            ));
        }
        plots::bar_chart(
            &dir.join("time_per_method"),
            &BarChartSpec {
                title: title(&format!("meshing time at s = {s_ref} m")),
                y_label: "time per mesh (s, log)".into(),
                log_y: true,
                categories: cats.clone(),
                series: time_series,
                ..BarChartSpec::default()
            },
        )?;
        plots::bar_chart(
            &dir.join("error_per_method"),
            &BarChartSpec {
                title: title(&format!("point-to-surface error at s = {s_ref} m")),
                y_label: "distance (mm, log)".into(),
                log_y: true,
                categories: cats.clone(),
                series: vec![
                    bar("mean", main_ref.iter().map(|r| mm(r.p2s_mean)).collect()),
                    bar(
                        "95th percentile",
                        main_ref.iter().map(|r| mm(r.p2s_p95)).collect(),
                    ),
                    bar(
                        "reverse mean (mesh to points)",
                        main_ref.iter().map(|r| mm(r.s2p_mean)).collect(),
                    ),
                ],
                ..BarChartSpec::default()
            },
        )?;
        plots::bar_chart(
            &dir.join("compression_per_method"),
            &BarChartSpec {
                title: title(&format!("compression at s = {s_ref} m")),
                y_label: "input bytes / output bytes (log)".into(),
                log_y: true,
                categories: cats,
                series: vec![bar(
                    "points x 12 / (V x 12 + T x 12)",
                    main_ref
                        .iter()
                        .map(|r| r.compression_bytes.unwrap_or(f64::NAN))
                        .collect(),
                )],
                ..BarChartSpec::default()
            },
        )?;
    }
    Ok(())
}

/// Error, compression and time against voxel size, error against compression, scaling and
/// incremental latency: one curve per method.
fn curves(ctx: &EvalContext, dir: &Path, rows: &[Row]) -> Result<()> {
    let title = |t: &str| format!("{} — {t}", ctx.name);
    let s_ref = ctx.reference_size;
    let line = |name: &str, spec: ChartSpec| -> Result<()> {
        if spec.series.is_empty() {
            return Ok(());
        }
        plots::line_chart(&dir.join(name), &spec)?;
        Ok(())
    };
    let vs = |r: &Row| Some(r.voxel_size);
    line(
        "error_vs_voxel_size",
        ChartSpec {
            title: title("point-to-surface error against voxel size"),
            x_label: "voxel size s (m, log)".into(),
            y_label: "mean point-to-surface distance (mm, log)".into(),
            log_x: true,
            log_y: true,
            series: series_by_method(rows, "main", vs, |r| r.p2s_mean.map(|e| e * 1000.0)),
            ..ChartSpec::default()
        },
    )?;
    line(
        "compression_vs_voxel_size",
        ChartSpec {
            title: title("compression against voxel size"),
            x_label: "voxel size s (m, log)".into(),
            y_label: "compression, bytes (log)".into(),
            log_x: true,
            log_y: true,
            series: series_by_method(rows, "main", vs, |r| r.compression_bytes),
            ..ChartSpec::default()
        },
    )?;
    line(
        "time_vs_voxel_size",
        ChartSpec {
            title: title("meshing time against voxel size"),
            x_label: "voxel size s (m, log)".into(),
            y_label: "time per mesh (s, log)".into(),
            log_x: true,
            log_y: true,
            series: series_by_method(rows, "main", vs, |r| r.time_s),
            ..ChartSpec::default()
        },
    )?;
    line(
        "error_vs_compression",
        ChartSpec {
            title: title("error against compression (one point per voxel size)"),
            x_label: "compression, bytes (log)".into(),
            y_label: "mean point-to-surface distance (mm, log)".into(),
            log_x: true,
            log_y: true,
            series: series_by_method(
                rows,
                "main",
                |r| r.compression_bytes,
                |r| r.p2s_mean.map(|e| e * 1000.0),
            ),
            ..ChartSpec::default()
        },
    )?;
    line(
        "time_vs_points",
        ChartSpec {
            title: title(&format!("scaling: time against points (s = {s_ref} m)")),
            x_label: "input points (log)".into(),
            y_label: "time per mesh (s, log)".into(),
            log_x: true,
            log_y: true,
            series: series_by_method(
                rows,
                "scaling",
                |r| Some(r.input_points as f64),
                |r| r.time_s,
            ),
            ..ChartSpec::default()
        },
    )?;
    line(
        "incremental_latency",
        ChartSpec {
            title: title("incremental update latency per scan"),
            x_label: "scan index".into(),
            y_label: "insert + update (ms, log)".into(),
            log_x: false,
            log_y: true,
            series: series_by_method(
                rows,
                "incremental",
                |r| r.scan_index.map(|i| i as f64),
                |r| r.update_s.map(|t| t * 1000.0),
            ),
            ..ChartSpec::default()
        },
    )?;
    Ok(())
}

/// Error of each value of every declared ablation.
fn ablation_bars(ctx: &EvalContext, dir: &Path, rows: &[Row]) -> Result<()> {
    let title = |t: &str| format!("{} — {t}", ctx.name);
    let s_ref = ctx.reference_size;
    for group in ablation::groups(rows) {
        let measured: Vec<&Row> = group
            .rows
            .iter()
            .copied()
            .filter(|r| r.status == "ok")
            .collect();
        if measured.is_empty() {
            continue;
        }
        plots::bar_chart(
            &dir.join(&group.plot_name),
            &BarChartSpec {
                title: title(&format!(
                    "{} {} modes at s = {s_ref} m",
                    group.method,
                    group.title()
                )),
                y_label: "distance (mm)".into(),
                log_y: false,
                categories: measured
                    .iter()
                    .map(|r| {
                        r.variant
                            .map_or_else(|| "?".into(), |v| group.label(v.value))
                    })
                    .collect(),
                series: vec![
                    bar(
                        "point-to-surface mean",
                        measured.iter().map(|r| mm(r.p2s_mean)).collect(),
                    ),
                    bar(
                        "mesh-to-points mean",
                        measured.iter().map(|r| mm(r.s2p_mean)).collect(),
                    ),
                ],
                ..BarChartSpec::default()
            },
        )?;
    }
    Ok(())
}

/// Each ablation variant as a point: the share of the points the mesh covers (within s)
/// against the share of the mesh near the true surface (precision at τ), one series per
/// ablation; only on sets with a ground truth.
fn precision_vs_coverage(ctx: &EvalContext, dir: &Path, rows: &[Row]) -> Result<()> {
    let mut series = Vec::new();
    for group in ablation::groups(rows) {
        let (points, labels): (Vec<(f64, f64)>, Vec<String>) = group
            .rows
            .iter()
            .filter(|r| r.status == "ok")
            .filter_map(|r| {
                let label = r.variant.map(|v| group.label(v.value))?;
                Some(((r.coverage?, r.gt_precision?), label))
            })
            .unzip();
        if points.is_empty() {
            continue;
        }
        series.push(Series {
            line: false,
            point_labels: labels,
            ..Series::new(format!("{} {}", group.method, group.title()), points)
        });
    }
    if series.is_empty() {
        return Ok(());
    }
    plots::scatter(
        &dir.join("ablation_precision_vs_coverage"),
        &ChartSpec {
            title: format!(
                "{} — precision against coverage per variant at s = {} m",
                ctx.name, ctx.reference_size
            ),
            x_label: "coverage: points within s of the mesh".into(),
            y_label: "precision: mesh within τ of the truth".into(),
            series,
            ..ChartSpec::default()
        },
    )?;
    Ok(())
}

/// The compact file's curves over the rate-distortion rows: bytes per voxel (x) against the
/// decoded mesh's point-to-surface mean over the full mesh's (y), one series at fixed normal
/// and offset bits (rectangle bits at their default), one with rate-controlled normal and
/// offset bits varying the rectangle bits (its default point is the default setting); each
/// point labelled with its bits. The settings are read from each row's `compact_params`. A
/// series may have no points.
pub fn rate_distortion_series(rows: &[Row]) -> [Series; 2] {
    let d = CompactParams::default();
    let param = |r: &Row, key: &str| -> Option<f64> {
        serde_json::from_str::<serde_json::Value>(&r.compact_params)
            .ok()?
            .get(key)?
            .as_f64()
    };
    let mut plane = (Vec::new(), Vec::new());
    let mut rect = (Vec::new(), Vec::new());
    for r in ok(rows, Experiment::RateDistortion.name()) {
        let (Some(x), Some(y)) = (r.compact_bytes_per_voxel, r.compact_p2s_ratio) else {
            continue;
        };
        let (Some(tolerance), Some(n), Some(o), Some(b)) = (
            param(r, "rate_tolerance"),
            param(r, "normal_bits"),
            param(r, "offset_bits"),
            param(r, "rect_bits"),
        ) else {
            continue;
        };
        let default_rect = b == f64::from(d.rect_bits);
        if tolerance > 0.0 {
            rect.0.push((x, y));
            rect.1.push(if default_rect {
                format!("rate control {n}+{o} bits, rect {b} (default)")
            } else {
                format!("rect {b}")
            });
        } else if default_rect && n == o {
            plane.0.push((x, y));
            plane.1.push(format!("{n} bits"));
        }
    }
    // Where rate control chose fixed bits of the sweep, the default's file is a point of both
    // curves: labelled once, on the fixed-bit curve (which the suite's plot also draws).
    for (p, label) in rect.0.iter().zip(rect.1.iter_mut()) {
        if let Some(i) = plane.0.iter().position(|q| q == p) {
            if label.ends_with("(default)") {
                plane.1[i] = format!("{} = default (rate control)", plane.1[i]);
            }
            label.clear();
        }
    }
    let series = |name: String, (points, labels): (Vec<(f64, f64)>, Vec<String>)| {
        let mut by_x: Vec<((f64, f64), String)> = points.into_iter().zip(labels).collect();
        by_x.sort_by(|a, b| a.0 .0.total_cmp(&b.0 .0));
        let (points, point_labels) = by_x.into_iter().unzip();
        Series {
            point_labels,
            ..Series::new(name, points)
        }
    };
    [
        series(
            format!(
                "fixed normal & offset bits (rectangles {} bits)",
                d.rect_bits
            ),
            plane,
        ),
        series(
            "rectangle bits (rate-controlled normal & offset bits)".into(),
            rect,
        ),
    ]
}

/// Every method's and peer's mesh file, and voxel planes' compact file, over the main
/// sweep's rows: the file's bytes per input point (x) against the point-to-surface mean in
/// cells (y, the decoded mesh's for the compact file); one point per row, i.e. per voxel
/// size of one dataset, or per cloud across a suite.
pub fn rate_distortion_methods_series(rows: &[Row]) -> Vec<Series> {
    let per_point =
        |bytes: Option<u64>, r: &Row| Some(bytes? as f64 / r.input_points.max(1) as f64);
    let mut series = series_by_method(
        rows,
        Experiment::Main.name(),
        |r| per_point(r.output_bytes, r),
        |r| Some(r.p2s_mean? / r.voxel_size),
    );
    let mut compact: Vec<(f64, f64)> = ok(rows, Experiment::Main.name())
        .filter_map(|r| {
            Some((
                per_point(r.compact_bytes, r)?,
                r.compact_p2s_mean? / r.voxel_size,
            ))
        })
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .collect();
    compact.sort_by(|a, b| a.0.total_cmp(&b.0));
    if !compact.is_empty() {
        series.push(Series::new(
            format!("{} compact file (.vpz)", crate::eval::compact::METHOD),
            compact,
        ));
    }
    series
}

/// Write the plot of [`rate_distortion_methods_series`] under `title` into `dir`.
pub fn rate_distortion_methods(dir: &Path, title: String, rows: &[Row]) -> Result<()> {
    let series = rate_distortion_methods_series(rows);
    if series.is_empty() {
        return Ok(());
    }
    plots::line_chart(
        &dir.join(RATE_DISTORTION_METHODS_PLOT),
        &ChartSpec {
            title,
            x_label: "file bytes per input point (log)".into(),
            y_label: "mean point-to-surface distance / cell s (log)".into(),
            log_x: true,
            log_y: true,
            series,
            ..ChartSpec::default()
        },
    )?;
    Ok(())
}

/// The file stem of the plot of every method's bytes against its error.
pub const RATE_DISTORTION_METHODS_PLOT: &str = "rate_distortion_methods";

/// The compact file's rate-distortion curves at the reference size ([`rate_distortion_series`]).
fn compact_rate_distortion(ctx: &EvalContext, dir: &Path, rows: &[Row]) -> Result<()> {
    let series: Vec<Series> = rate_distortion_series(rows)
        .into_iter()
        .filter(|s| !s.points.is_empty())
        .collect();
    if series.is_empty() {
        return Ok(());
    }
    plots::line_chart(
        &dir.join(RATE_DISTORTION_PLOT),
        &ChartSpec {
            title: format!(
                "{} — compact map file: size against decoded error at s = {} m",
                ctx.name, ctx.reference_size
            ),
            x_label: "compact file bytes per voxel".into(),
            y_label: "decoded p2s mean / full mesh's".into(),
            series,
            ..ChartSpec::default()
        },
    )?;
    Ok(())
}

/// The rate-distortion plot's file stem.
pub const RATE_DISTORTION_PLOT: &str = "compact_rate_distortion";

fn bar(name: impl Into<String>, values: Vec<f64>) -> BarSeries {
    BarSeries {
        name: name.into(),
        values,
        color: None,
    }
}

fn mm(v: Option<f64>) -> f64 {
    v.map(|x| x * 1000.0).unwrap_or(f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rd_row(tolerance: f64, normal: u8, offset: u8, rect: u8, bytes: f64, ratio: f64) -> Row {
        Row {
            experiment: Experiment::RateDistortion.name().into(),
            method: "voxel-planes".into(),
            status: "ok".into(),
            compact_params: format!(
                "{{\"rate_tolerance\":{tolerance},\"normal_bits\":{normal},\"offset_bits\":{offset},\"rect_bits\":{rect},\"zstd_level\":3}}"
            ),
            compact_bytes_per_voxel: Some(bytes),
            compact_p2s_ratio: Some(ratio),
            ..Row::default()
        }
    }

    #[test]
    fn rate_distortion_series_split_by_the_bits_varied() {
        let r = CompactParams::default().rect_bits;
        let mut failed = rd_row(0.0, 6, 6, r, 1.0, 1.0);
        failed.status = "failed".into();
        let mut main = rd_row(0.002, 8, 8, r, 7.8, 1.004);
        main.experiment = "main".into();
        let rows = vec![
            rd_row(0.0, 12, 12, r, 9.5, 1.0001),
            rd_row(0.0, 6, 6, r, 5.0, 1.3),
            rd_row(0.0, 10, 10, r, 8.0, 1.001),
            // Rate control chose 8+8 bits: the default's file is the fixed 8-bit file.
            rd_row(0.0, 8, 8, r, 7.8, 1.004),
            rd_row(0.002, 8, 8, r, 7.8, 1.004),
            rd_row(0.002, 8, 8, 5, 6.0, 1.02),
            rd_row(0.002, 8, 8, 7, 7.0, 1.005),
            // Neither sweep: fixed bits, normal and offset differ.
            rd_row(0.0, 8, 12, r, 3.0, 2.0),
            failed,
            main,
        ];
        let [plane, rect] = rate_distortion_series(&rows);
        assert!(
            plane.name.starts_with("fixed normal & offset"),
            "{}",
            plane.name
        );
        assert_eq!(
            plane.points,
            [(5.0, 1.3), (7.8, 1.004), (8.0, 1.001), (9.5, 1.0001)]
        );
        // The default's point is labelled once, on the fixed-bit curve.
        assert_eq!(
            plane.point_labels,
            [
                "6 bits",
                "8 bits = default (rate control)",
                "10 bits",
                "12 bits"
            ]
        );
        assert!(rect.name.starts_with("rectangle bits"), "{}", rect.name);
        assert_eq!(rect.points, [(6.0, 1.02), (7.0, 1.005), (7.8, 1.004)]);
        assert_eq!(rect.point_labels, ["rect 5", "rect 7", ""]);
        // Without the fixed 8-bit row the default is labelled on its own curve.
        let mut apart = rows.clone();
        apart.remove(3);
        let [_, rect] = rate_distortion_series(&apart);
        assert_eq!(
            rect.point_labels[2],
            format!("rate control 8+8 bits, rect {r} (default)")
        );
        assert!(rate_distortion_series(&rows[7..])
            .iter()
            .all(|s| s.points.is_empty()));
    }

    #[test]
    fn rate_distortion_methods_put_the_compact_file_beside_every_mesh_file() {
        let row = |method: &str, bytes: u64, p2s: f64| Row {
            experiment: "main".into(),
            method: method.into(),
            status: "ok".into(),
            input_points: 1000,
            voxel_size: 0.5,
            output_bytes: Some(bytes),
            p2s_mean: Some(p2s),
            ..Row::default()
        };
        let mut vp = row("voxel-planes", 20_000, 0.01);
        vp.compact_bytes = Some(400);
        vp.compact_p2s_mean = Some(0.0101);
        let mut failed = row("pcl-greedy-projection", 1, 1.0);
        failed.status = "failed".into();
        let rows = vec![vp, row("pcl-greedy-projection", 90_000, 0.02), failed];
        let series = rate_distortion_methods_series(&rows);
        let names: Vec<&str> = series.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "voxel-planes",
                "pcl-greedy-projection",
                "voxel-planes compact file (.vpz)"
            ]
        );
        assert_eq!(series[0].points, [(20.0, 0.02)]);
        assert_eq!(series[1].points, [(90.0, 0.04)]);
        assert_eq!(series[2].points, [(0.4, 0.0202)]);
    }
}
