//! Rendered images of an evaluation: the input points and every kept mesh from one camera,
//! each alone and side by side (by normal; by temperature and in the scan's own colours when
//! the input has them).

use anyhow::Result;
use mb_core::TriangleMesh;
use mb_eval::render::{self, Camera, ColorMode, Colormap, PointPaint, PointScalar};
use nalgebra::{Point3, Vector3};

use super::context::EvalContext;

/// Render size of each panel.
const W: u32 = 960;
const H: u32 = 640;

/// Render size of each panel in a suite of clouds (`eval real`), whose report links every
/// cloud's pictures and stays within its size budget.
const SUITE_W: u32 = 720;
const SUITE_H: u32 = 480;

/// The normal side-by-side composite shrinks its panels by this (each is also written alone
/// at full size), so a report of many methods stays light to open and to link.
const SIDE_BY_SIDE_SCALE: u32 = 2;

/// The panels of `panels` at [`SIDE_BY_SIDE_SCALE`], on a grid of `columns`.
fn side_by_side(panels: &[(String, render::RgbImage)], columns: usize) -> Result<render::RgbImage> {
    let small: Vec<(&str, render::RgbImage)> = panels
        .iter()
        .map(|(label, img)| (label.as_str(), render::downscale(img, SIDE_BY_SIDE_SCALE)))
        .collect();
    Ok(render::compose_grid(&small, columns)?)
}

/// A mesh kept for the renders.
pub struct RenderMesh {
    /// Method name.
    pub method: String,
    /// The mesh.
    pub mesh: TriangleMesh,
}

/// What the renders produced (paths relative to the results folder).
#[derive(Default)]
pub struct Renders {
    /// `(caption, relative path)` pairs.
    pub images: Vec<(String, String)>,
    /// The interactive 3D views of `report.html` (a page fragment, see `views.rs`).
    pub scene: Option<String>,
}

/// Render each kept mesh and the input points from one camera, and the side-by-side pictures.
pub fn renders(
    ctx: &EvalContext,
    points: &[Point3<f64>],
    meshes: &[RenderMesh],
) -> Result<Renders> {
    std::fs::create_dir_all(ctx.out.join(ctx.file("renders", "")))?;
    let mut out = Renders::default();
    let Some(bounds) = robust_bounds(points) else {
        return Ok(out);
    };
    let camera = Camera::fit(&bounds, Vector3::new(-0.55, -0.75, -0.45));
    let size = if ctx.subfolder.is_some() {
        (SUITE_W, SUITE_H)
    } else {
        (W, H)
    };
    let columns = (normal_columns(meshes.len() + 1)).max(1);
    let cloud = ctx.data.ensemble.merged_cloud();
    let step = (points.len() / 2_000_000).max(1);
    let shown: Vec<Point3<f64>> = points.iter().step_by(step).copied().collect();
    let mut normal_panels = vec![(
        "input points".to_string(),
        render::render_points(&shown, &PointPaint::Depth, &camera, size.0, size.1, 1)?,
    )];
    for m in meshes {
        normal_panels.push((
            m.method.clone(),
            render::render_mesh(&m.mesh, &camera, size.0, size.1, &ColorMode::Normal)?,
        ));
    }
    for (label, img) in &normal_panels {
        let rel = ctx.file("renders", &format!("{}.png", label.replace(' ', "_")));
        render::save_png(&ctx.out.join(&rel), img)?;
        let how = if label == "input points" {
            "shaded by depth"
        } else {
            "coloured by normal"
        };
        out.images.push((format!("{label} ({how})"), rel));
    }
    let side = side_by_side(&normal_panels, columns)?;
    let rel = ctx.file("renders", "side_by_side.png");
    render::save_png(&ctx.out.join(&rel), &side)?;
    out.images
        .insert(0, ("side by side, coloured by normal".into(), rel));
    // The attribute pictures go right after the normal one, in this order.
    let mut at = 1;
    if let Some(t) = &cloud.temperature {
        let t_shown: Vec<f32> = t.iter().step_by(step).copied().collect();
        let (lo, hi) = render::robust_range(&t_shown, 2.0, 98.0).unwrap_or((0.0, 1.0));
        let scalar = PointScalar {
            values: &t_shown,
            min: lo,
            max: hi,
            colormap: Colormap::Inferno,
        };
        let mode = ColorMode::Scalar {
            name: "temperature".into(),
            min: lo,
            max: hi,
            colormap: Colormap::Inferno,
        };
        let side = attribute_side_by_side(
            &shown,
            &PointPaint::Scalar(scalar),
            meshes
                .iter()
                .filter(|m| m.mesh.face_scalar("temperature").is_some()),
            &mode,
            &camera,
            size,
        )?;
        let side = render::add_color_bar(&side, Colormap::Inferno, lo, hi, "temperature (°C)")?;
        let rel = ctx.file("renders", "side_by_side_temperature.png");
        render::save_png(&ctx.out.join(&rel), &side)?;
        let caption = format!("side by side, coloured by temperature ({lo:.1} to {hi:.1} °C)");
        out.images.insert(at, (caption, rel));
        at += 1;
    }
    if let Some(c) = &cloud.color {
        let c_shown: Vec<[u8; 3]> = c.iter().step_by(step).copied().collect();
        let side = attribute_side_by_side(
            &shown,
            &PointPaint::Rgb(&c_shown),
            meshes.iter().filter(|m| m.mesh.face_colors.is_some()),
            &ColorMode::FaceColors,
            &camera,
            size,
        )?;
        let rel = ctx.file("renders", "side_by_side_colour.png");
        render::save_png(&ctx.out.join(&rel), &side)?;
        out.images
            .insert(at, ("side by side, in the scan's own colours".into(), rel));
    }
    Ok(out)
}

/// The input points painted by `paint` beside each of `meshes` drawn in `mode` (panels of
/// `(width, height)`), on one grid.
fn attribute_side_by_side<'a>(
    points: &[Point3<f64>],
    paint: &PointPaint<'_>,
    meshes: impl Iterator<Item = &'a RenderMesh>,
    mode: &ColorMode,
    camera: &Camera,
    (w, h): (u32, u32),
) -> Result<render::RgbImage> {
    let mut panels = vec![(
        "input points".to_string(),
        render::render_points(points, paint, camera, w, h, 1)?,
    )];
    for m in meshes {
        panels.push((
            m.method.clone(),
            render::render_mesh(&m.mesh, camera, w, h, mode)?,
        ));
    }
    // These panels are not written alone: the composite keeps them at full size.
    Ok(render::compose_grid(&panels, normal_columns(panels.len()))?)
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
