//! Plots and rendered images of an evaluation.

use anyhow::Result;
use mb_eval::plots::{self, BarChartSpec, BarSeries, ChartSpec, Series};
use mb_eval::render::{self, Camera, ColorMode, Colormap, PointScalar};
use nalgebra::{Point3, Vector3};

use super::csv::Row;
use super::measure::{RenderMesh, Renders};
use super::EvalContext;

/// Render size of each panel.
const W: u32 = 960;
const H: u32 = 640;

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
    let title = |t: &str| format!("{} — {t}", ctx.name);
    let s_ref = ctx.reference_size;
    let at_ref = |r: &&Row| (r.voxel_size - s_ref).abs() < 1e-12;

    // Per-method bars at the reference voxel size.
    let main_ref: Vec<&Row> = ok(rows, "main").filter(at_ref).collect();
    let single: Vec<&Row> = ok(rows, "single-thread").collect();
    if !main_ref.is_empty() {
        let cats: Vec<String> = main_ref.iter().map(|r| r.method.clone()).collect();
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
                cats.iter()
                    .map(|m| {
                        single
                            .iter()
                            .find(|r| &r.method == m)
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
    let ablation: Vec<&Row> = ok(rows, "ablation").collect();
    if !ablation.is_empty() {
        let window = |r: &Row| {
            serde_json::from_str::<serde_json::Value>(&r.params)
                .ok()
                .and_then(|v| v.get("window").and_then(|w| w.as_str().map(String::from)))
                .unwrap_or_else(|| "?".into())
        };
        plots::bar_chart(
            &dir.join("window_ablation"),
            &BarChartSpec {
                title: title(&format!("voxel-planes window modes at s = {s_ref} m")),
                y_label: "distance (mm)".into(),
                log_y: false,
                categories: ablation.iter().map(|r| window(r)).collect(),
                series: vec![
                    bar(
                        "point-to-surface mean",
                        ablation.iter().map(|r| mm(r.p2s_mean)).collect(),
                    ),
                    bar(
                        "mesh-to-points mean",
                        ablation.iter().map(|r| mm(r.s2p_mean)).collect(),
                    ),
                ],
                ..BarChartSpec::default()
            },
        )?;
    }
    Ok(())
}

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

/// Render each kept mesh and the input points from one camera, and the side-by-side pictures.
pub fn renders(
    ctx: &EvalContext,
    points: &[Point3<f64>],
    meshes: &[RenderMesh],
) -> Result<Renders> {
    let dir = ctx.out.join("renders");
    std::fs::create_dir_all(&dir)?;
    let mut out = Renders::default();
    let Some(bounds) = robust_bounds(points) else {
        return Ok(out);
    };
    let camera = Camera::fit(&bounds, Vector3::new(-0.55, -0.75, -0.45));
    let columns = (normal_columns(meshes.len() + 1)).max(1);
    let temps: Option<Vec<f32>> = {
        let c = ctx.data.ensemble.merged_cloud();
        c.temperature
    };
    let step = (points.len() / 2_000_000).max(1);
    let shown: Vec<Point3<f64>> = points.iter().step_by(step).copied().collect();
    let mut normal_panels = vec![(
        "input points".to_string(),
        render::render_points(&shown, None, &camera, W, H, 1)?,
    )];
    for m in meshes {
        normal_panels.push((
            m.method.clone(),
            render::render_mesh(&m.mesh, &camera, W, H, &ColorMode::Normal)?,
        ));
    }
    for (label, img) in &normal_panels {
        let rel = format!("renders/{}.png", label.replace(' ', "_"));
        render::save_png(&ctx.out.join(&rel), img)?;
        let how = if label == "input points" {
            "shaded by depth"
        } else {
            "coloured by normal"
        };
        out.images.push((format!("{label} ({how})"), rel));
    }
    let side = render::compose_grid(&normal_panels, columns)?;
    render::save_png(&dir.join("side_by_side.png"), &side)?;
    out.images.insert(
        0,
        (
            "side by side, coloured by normal".into(),
            "renders/side_by_side.png".into(),
        ),
    );
    if let Some(t) = temps {
        let t_shown: Vec<f32> = t.iter().step_by(step).copied().collect();
        let (lo, hi) = render::robust_range(&t_shown, 2.0, 98.0).unwrap_or((0.0, 1.0));
        let scalar = PointScalar {
            values: &t_shown,
            min: lo,
            max: hi,
            colormap: Colormap::Inferno,
        };
        let mut panels = vec![(
            "input points".to_string(),
            render::render_points(&shown, Some(&scalar), &camera, W, H, 1)?,
        )];
        for m in meshes {
            if m.mesh.face_scalar("temperature").is_some() {
                panels.push((
                    m.method.clone(),
                    render::render_mesh(
                        &m.mesh,
                        &camera,
                        W,
                        H,
                        &ColorMode::Scalar {
                            name: "temperature".into(),
                            min: lo,
                            max: hi,
                            colormap: Colormap::Inferno,
                        },
                    )?,
                ));
            }
        }
        let columns = normal_columns(panels.len());
        let side = render::compose_grid(&panels, columns)?;
        let side = render::add_color_bar(&side, Colormap::Inferno, lo, hi, "temperature (°C)")?;
        render::save_png(&dir.join("side_by_side_temperature.png"), &side)?;
        out.images.insert(
            1,
            (
                format!("side by side, coloured by temperature ({lo:.1} to {hi:.1} °C)"),
                "renders/side_by_side_temperature.png".into(),
            ),
        );
    }
    Ok(out)
}

/// Panels per row: a roughly square grid (3 columns for 5 panels).
fn normal_columns(panels: usize) -> usize {
    (panels as f64).sqrt().ceil().max(1.0) as usize
}

/// The box holding the central 98 % of the points on each axis, so a few far stray returns do
/// not shrink the scene to a dot in the picture.
fn robust_bounds(points: &[Point3<f64>]) -> Option<mb_core::Aabb> {
    if points.is_empty() {
        return None;
    }
    let step = (points.len() / 200_000).max(1);
    let mut axes: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for p in points.iter().step_by(step) {
        for (k, axis) in axes.iter_mut().enumerate() {
            axis.push(p[k]);
        }
    }
    let mut lo = [0.0; 3];
    let mut hi = [0.0; 3];
    for (k, axis) in axes.iter_mut().enumerate() {
        axis.sort_by(f64::total_cmp);
        let n = axis.len();
        lo[k] = axis[n / 100];
        hi[k] = axis[(n * 99 / 100).min(n - 1)];
    }
    Some(mb_core::Aabb {
        min: Point3::new(lo[0], lo[1], lo[2]),
        max: Point3::new(hi[0], hi[1], hi[2]),
    })
}
