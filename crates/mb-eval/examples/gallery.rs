//! Writes example charts and renders to a folder for a visual check:
//! `cargo run -p mb-eval --release --example gallery -- /tmp/mb-eval-gallery`
use std::path::PathBuf;

use mb_core::synth::SplitMix64;
use mb_core::{FaceScalar, TriangleMesh};
use mb_eval::plots::*;
use mb_eval::render::*;
use nalgebra::{Point3, Vector3};

/// A wavy height field `z = f(x, y)` as a triangle grid, with a per-face "temperature".
fn terrain(n: usize) -> TriangleMesh {
    let mut m = TriangleMesh::default();
    let f = |x: f64, y: f64| 0.3 * (3.0 * x).sin() * (2.0 * y).cos() + 0.1 * x;
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (
                i as f64 / n as f64 * 4.0 - 2.0,
                j as f64 / n as f64 * 3.0 - 1.5,
            );
            m.vertices.push(Point3::new(x, y, f(x, y)));
        }
    }
    let mut temp = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let a = (j * (n + 1) + i) as u32;
            let (b, c, d) = (a + 1, a + n as u32 + 2, a + n as u32 + 1);
            m.triangles.push([a, b, c]);
            m.triangles.push([a, c, d]);
            let t = 15.0 + 10.0 * m.vertices[a as usize].z;
            temp.extend([t as f32, t as f32]);
        }
    }
    m.face_scalars.push(FaceScalar {
        name: "temperature".into(),
        values: temp,
    });
    m
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out: PathBuf = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "/tmp/mb-eval-gallery".into())
        .into();
    std::fs::create_dir_all(&out)?;
    let mut s = ChartSpec {
        title: "Mean point-to-surface error against voxel size".into(),
        x_label: "voxel size (m)".into(),
        y_label: "mean error (mm)".into(),
        log_x: true,
        log_y: true,
        ..ChartSpec::default()
    };
    let sizes = [0.025, 0.05, 0.1, 0.2, 0.4];
    for (k, name) in [
        "voxel planes",
        "marching cubes (unsigned)",
        "marching cubes (signed)",
        "greedy projection",
        "occupancy cubes",
    ]
    .iter()
    .enumerate()
    {
        let f = [1.0, 9.0, 2.0, 0.2, 30.0][k];
        s.series.push(Series::new(
            *name,
            sizes.iter().map(|&v| (v, f * v * 40.0)).collect(),
        ));
    }
    line_chart(&out.join("line_loglog"), &s)?;
    let mut sc = ChartSpec {
        title: "Error against compression".into(),
        x_label: "compression ratio (input bytes / output bytes)".into(),
        y_label: "mean error (mm)".into(),
        log_x: true,
        legend: LegendPosition::UpperLeft,
        ..ChartSpec::default()
    };
    for (k, name) in ["voxel planes", "marching cubes", "greedy projection"]
        .iter()
        .enumerate()
    {
        let mut ser = Series::new(
            *name,
            sizes
                .iter()
                .map(|&v| ([300.0, 30.0, 1.0][k] / v, [2.0, 15.0, 0.5][k] + 10.0 * v))
                .collect(),
        );
        ser.point_labels = sizes.iter().map(|v| format!("{v} m")).collect();
        sc.series.push(ser);
    }
    scatter(&out.join("scatter"), &sc)?;
    let b = BarChartSpec {
        title: "Meshing time per method".into(),
        x_label: "dataset".into(),
        y_label: "time (ms)".into(),
        log_y: true,
        categories: vec![
            "thermogauss (sim)".into(),
            "3dtk-sample".into(),
            "plane".into(),
        ],
        series: vec![
            BarSeries {
                name: "voxel planes".into(),
                values: vec![120.0, 35.0, 2.0],
                color: None,
            },
            BarSeries {
                name: "marching cubes".into(),
                values: vec![380.0, 90.0, 7.5],
                color: None,
            },
            BarSeries {
                name: "greedy projection".into(),
                values: vec![2500.0, 800.0, 40.0],
                color: None,
            },
        ],
        ..BarChartSpec::default()
    };
    bar_chart(&out.join("bars"), &b)?;

    let mesh = terrain(400);
    let cam = Camera::fit(
        &mesh.bounds().ok_or("empty")?,
        Vector3::new(-1.0, -1.3, -0.9),
    );
    let big = terrain(708);
    let t0 = std::time::Instant::now();
    let full = render_mesh(&big, &cam, 1600, 1000, &ColorMode::Normal)?;
    eprintln!(
        "render {} triangles at 1600x1000: {:?}",
        big.triangle_count(),
        t0.elapsed()
    );
    save_png(&out.join("render_1M.png"), &full)?;
    let normal = render_mesh(&mesh, &cam, 800, 500, &ColorMode::Normal)?;
    let temp = render_mesh(
        &mesh,
        &cam,
        800,
        500,
        &ColorMode::Scalar {
            name: "temperature".into(),
            min: 12.0,
            max: 18.0,
            colormap: Colormap::Inferno,
        },
    )?;
    let temp = add_color_bar(&temp, Colormap::Inferno, 12.0, 18.0, "temperature (°C)")?;
    let mut rng = SplitMix64::new(1);
    let pts: Vec<Point3<f64>> = (0..200_000)
        .map(|_| {
            let t = rng.uniform() * mesh.triangle_count() as f64;
            let [a, b, c] = mesh.triangle(t as usize);
            let (u, v) = (rng.uniform(), rng.uniform());
            let (u, v) = if u + v > 1.0 {
                (1.0 - u, 1.0 - v)
            } else {
                (u, v)
            };
            a + (b - a) * u + (c - a) * v
        })
        .collect();
    let points = render_points(&pts, &PointPaint::Depth, &cam, 800, 500, 2)?;
    let side =
        compose_side_by_side(&[("input points", points), ("mesh (normal)", normal.clone())])?;
    save_png(&out.join("side_by_side.png"), &side)?;
    save_png(&out.join("temperature.png"), &temp)?;
    eprintln!("wrote {}", out.display());
    Ok(())
}
