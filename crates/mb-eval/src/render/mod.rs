//! A small deterministic CPU rasteriser for meshes and point clouds (no GPU, no display).
//!
//! Perspective camera ([`Camera`]), z-buffer on `1/depth` (perspective-correct), two-sided
//! Lambert + ambient shading with a head-light placed above-left of the eye, flat per-face
//! colour ([`ColorMode`]). The image is split into bands of 16 rows rasterised in parallel;
//! within a band triangles are drawn in index order and a pixel only changes for a strictly
//! nearer fragment, so the output is bit-identical for any thread count. Triangles with a
//! corner behind the near plane are skipped (no clipping): place the camera outside the scene
//! ([`Camera::fit`] does).
//!
//! [`compose_side_by_side`] / [`compose_grid`] lay renders out with labels, [`add_color_bar`]
//! adds a labelled colour bar, [`save_png`] writes atomically.

mod colormap;
mod compose;

pub use colormap::{robust_range, Colormap, NAN_COLOR};
pub use compose::{add_color_bar, compose_grid, compose_side_by_side, downscale, draw_text};

use std::path::Path;

pub use image::RgbImage;
use mb_core::{Aabb, TriangleMesh};
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use crate::error::EvalError;

/// Background colour of renders.
pub const BACKGROUND: [u8; 3] = [255, 255, 255];

const BAND: usize = 16;

/// A perspective pin-hole camera in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Eye position (world).
    pub eye: Point3<f64>,
    /// The point looked at (world).
    pub target: Point3<f64>,
    /// Approximate up direction (world); made orthogonal to the view direction.
    pub up: Vector3<f64>,
    /// Vertical field of view in degrees.
    pub fov_y_deg: f64,
}

impl Camera {
    /// A camera at `eye` looking at `target`.
    pub fn look_at(
        eye: Point3<f64>,
        target: Point3<f64>,
        up: Vector3<f64>,
        fov_y_deg: f64,
    ) -> Self {
        Self {
            eye,
            target,
            up,
            fov_y_deg,
        }
    }

    /// Frame `bounds` looking along `view_direction` (e.g. `(-1, -1, -0.7)`: from +x+y, above),
    /// 40° vertical field of view, for a 16:10 image. World z is up (y if looking along z).
    pub fn fit(bounds: &Aabb, view_direction: Vector3<f64>) -> Self {
        Self::fit_with(bounds, view_direction, 40.0, 1.6)
    }

    /// [`Camera::fit`] with an explicit vertical field of view and image aspect (width/height).
    /// The eye is placed at the smallest distance at which all 8 corners of `bounds` are inside
    /// the view, plus a 4 % margin.
    pub fn fit_with(
        bounds: &Aabb,
        view_direction: Vector3<f64>,
        fov_y_deg: f64,
        aspect: f64,
    ) -> Self {
        let f = view_direction
            .try_normalize(1e-12)
            .unwrap_or_else(|| Vector3::new(-1.0, -1.0, -0.7).normalize());
        let up0 = if f.z.abs() > 0.99 {
            Vector3::y()
        } else {
            Vector3::z()
        };
        let r = f.cross(&up0).normalize();
        let u = r.cross(&f);
        let center = nalgebra::center(&bounds.min, &bounds.max);
        let ty = (fov_y_deg.to_radians() * 0.5).tan().max(1e-6);
        let tx = ty * aspect.max(1e-6);
        let mut dist: f64 = 1e-6;
        for i in 0..8 {
            let c = Point3::new(
                if i & 1 == 0 {
                    bounds.min.x
                } else {
                    bounds.max.x
                },
                if i & 2 == 0 {
                    bounds.min.y
                } else {
                    bounds.max.y
                },
                if i & 4 == 0 {
                    bounds.min.z
                } else {
                    bounds.max.z
                },
            ) - center;
            let along = c.dot(&f);
            dist = dist
                .max(c.dot(&r).abs() / tx - along)
                .max(c.dot(&u).abs() / ty - along)
                .max(-along + 1e-3 * bounds.diagonal());
        }
        let dist = dist * 1.04 + 1e-9;
        Self {
            eye: center - f * dist,
            target: center,
            up: u,
            fov_y_deg,
        }
    }

    /// Orthonormal (right, up, forward) of the view.
    fn basis(&self) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let f = (self.target - self.eye)
            .try_normalize(1e-300)
            .unwrap_or_else(|| -Vector3::z());
        let mut r = f.cross(&self.up);
        if r.norm() < 1e-12 {
            r = f.cross(&if f.z.abs() > 0.9 {
                Vector3::y()
            } else {
                Vector3::z()
            });
        }
        let r = r.normalize();
        (r, r.cross(&f), f)
    }
}

/// Maps world points to pixels.
struct Projector {
    eye: Vector3<f64>,
    r: Vector3<f64>,
    u: Vector3<f64>,
    f: Vector3<f64>,
    focal: f64,
    cx: f64,
    cy: f64,
}

/// A projected point: pixel x, pixel y (down), 1/depth; `inv_depth <= 0` means invalid.
#[derive(Clone, Copy)]
struct Screen {
    x: f64,
    y: f64,
    inv_depth: f64,
}

const NEAR: f64 = 1e-9;

impl Projector {
    fn new(camera: &Camera, width: usize, height: usize) -> Self {
        let (r, u, f) = camera.basis();
        let ty = (camera.fov_y_deg.clamp(1e-3, 179.0).to_radians() * 0.5).tan();
        Self {
            eye: camera.eye.coords,
            r,
            u,
            f,
            focal: height as f64 * 0.5 / ty,
            cx: width as f64 * 0.5,
            cy: height as f64 * 0.5,
        }
    }

    fn project(&self, p: &Point3<f64>) -> Screen {
        let v = p.coords - self.eye;
        let d = v.dot(&self.f);
        if d.is_nan() || d <= NEAR || !d.is_finite() {
            return Screen {
                x: 0.0,
                y: 0.0,
                inv_depth: -1.0,
            };
        }
        Screen {
            x: self.cx + self.focal * v.dot(&self.r) / d,
            y: self.cy - self.focal * v.dot(&self.u) / d,
            inv_depth: 1.0 / d,
        }
    }

    /// Unit vector from the surface towards the light (above-left of the eye).
    fn light(&self) -> Vector3<f64> {
        (-self.f + self.u * 0.55 - self.r * 0.35).normalize()
    }
}

/// How faces are coloured.
#[derive(Debug, Clone, PartialEq)]
pub enum ColorMode {
    /// By the absolute unit normal `(|nx|, |ny|, |nz|)`: the same colour whichever way a
    /// mesher orients its faces (fair between methods); light shading on top for depth cues.
    Normal,
    /// By `0.5 + 0.5 n`: shows orientation (flipped faces change colour).
    NormalSigned,
    /// By a named per-face scalar of the mesh (`temperature`, `planarity`, ...) mapped from
    /// `[min, max]` through `colormap`, shaded.
    Scalar {
        /// Face scalar name ([`TriangleMesh::face_scalar`]).
        name: String,
        /// Value mapped to the colormap's start.
        min: f64,
        /// Value mapped to the colormap's end.
        max: f64,
        /// The colour map.
        colormap: Colormap,
    },
    /// One colour, shaded.
    Uniform([u8; 3]),
    /// The mesh's own face colours ([`TriangleMesh::face_colors`], sRGB), shaded.
    FaceColors,
}

/// How [`render_points`] colours the points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PointPaint<'a> {
    /// Shaded by depth from the camera.
    Depth,
    /// By a per-point scalar through a colour map.
    Scalar(PointScalar<'a>),
    /// By each point's own colour (sRGB), one per point.
    Rgb(&'a [[u8; 3]]),
}

/// Per-point scalar colouring for [`PointPaint::Scalar`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointScalar<'a> {
    /// One value per point.
    pub values: &'a [f32],
    /// Value mapped to the colormap's start.
    pub min: f64,
    /// Value mapped to the colormap's end.
    pub max: f64,
    /// The colour map.
    pub colormap: Colormap,
}

fn check_dims(width: u32, height: u32) -> Result<(), EvalError> {
    if width == 0 || height == 0 || width > 16384 || height > 16384 {
        return Err(EvalError::InvalidParameter {
            name: "image size",
            value: format!("{width}x{height}"),
            reason: "width and height must be 1..=16384 pixels",
        });
    }
    Ok(())
}

/// Per-band z-buffer result: `(inv_depth, id)` per pixel; id `u32::MAX` = empty.
fn rasterise_bands<F>(width: usize, height: usize, bins: &[Vec<u32>], raster: F) -> Vec<u32>
where
    F: Fn(u32, usize, &mut [f64], &mut [u32]) + Sync,
{
    let mut ids = vec![u32::MAX; width * height];
    ids.par_chunks_mut(width * BAND)
        .enumerate()
        .for_each(|(band, id_rows)| {
            let mut depth = vec![0.0f64; id_rows.len()];
            for &t in &bins[band] {
                raster(t, band * BAND, &mut depth, id_rows);
            }
        });
    ids
}

/// Render `mesh` seen from `camera` into a `width × height` image.
///
/// # Errors
/// [`EvalError::InvalidMesh`], [`EvalError::MissingScalar`] for an unknown scalar name,
/// [`EvalError::InvalidParameter`] for a zero or huge size. An empty mesh gives a blank image.
pub fn render_mesh(
    mesh: &TriangleMesh,
    camera: &Camera,
    width: u32,
    height: u32,
    mode: &ColorMode,
) -> Result<RgbImage, EvalError> {
    check_dims(width, height)?;
    mesh.validate()?;
    let (w, h) = (width as usize, height as usize);
    let proj = Projector::new(camera, w, h);
    let normals: Vec<Vector3<f32>> = match &mesh.face_normals {
        Some(n) => n.clone(),
        None => mesh.computed_face_normals(),
    };
    let albedo: Vec<[u8; 3]> = match mode {
        ColorMode::Normal => normals
            .iter()
            .map(|n| [n.x.abs(), n.y.abs(), n.z.abs()].map(|c| (c * 255.0).round() as u8))
            .collect(),
        ColorMode::NormalSigned => normals
            .iter()
            .map(|n| [n.x, n.y, n.z].map(|c| ((0.5 + 0.5 * c) * 255.0).round() as u8))
            .collect(),
        ColorMode::Scalar {
            name,
            min,
            max,
            colormap,
        } => {
            let values = mesh
                .face_scalar(name)
                .ok_or_else(|| EvalError::MissingScalar {
                    name: name.clone(),
                    available: mesh.face_scalars.iter().map(|s| s.name.clone()).collect(),
                })?;
            values
                .iter()
                .map(|&v| colormap.map_range(v as f64, *min, *max))
                .collect()
        }
        ColorMode::Uniform(c) => vec![*c; mesh.triangles.len()],
        ColorMode::FaceColors => mesh.face_colors.clone().ok_or(EvalError::MissingColors)?,
    };
    let (ambient, diffuse) = match mode {
        ColorMode::Normal | ColorMode::NormalSigned => (0.6, 0.4),
        _ => (0.3, 0.7),
    };
    let screen: Vec<Screen> = mesh
        .vertices
        .par_iter()
        .with_min_len(4096)
        .map(|p| proj.project(p))
        .collect();
    let n_bands = h.div_ceil(BAND);
    // Bin triangles into bands (sequential: deterministic order = index order).
    let mut bins: Vec<Vec<u32>> = vec![Vec::new(); n_bands];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let [a, b, c] = tri.map(|i| screen[i as usize]);
        if a.inv_depth <= 0.0 || b.inv_depth <= 0.0 || c.inv_depth <= 0.0 {
            continue;
        }
        let (x0, x1) = (a.x.min(b.x).min(c.x), a.x.max(b.x).max(c.x));
        let (y0, y1) = (a.y.min(b.y).min(c.y), a.y.max(b.y).max(c.y));
        if x1 < 0.0 || y1 < 0.0 || x0 >= w as f64 || y0 >= h as f64 {
            continue;
        }
        // Rows whose centre (r + 0.5) lies in [y0, y1].
        let r0 = (y0 - 0.5).ceil().max(0.0) as usize;
        let r1 = ((y1 - 0.5).floor().min(h as f64 - 1.0)) as isize;
        if (r1 as f64) < r0 as f64 {
            continue;
        }
        for bin in &mut bins[r0 / BAND..=(r1 as usize) / BAND] {
            bin.push(t as u32);
        }
    }
    let ids = rasterise_bands(w, h, &bins, |t, row0, depth, id_rows| {
        let [a, b, c] = mesh.triangles[t as usize].map(|i| screen[i as usize]);
        raster_triangle(a, b, c, t, w, row0, depth, id_rows);
    });
    let light = proj.light().cast::<f32>();
    let mut buf = vec![0u8; w * h * 3];
    buf.par_chunks_mut(w * 3)
        .zip(ids.par_chunks(w))
        .for_each(|(row, id_row)| {
            for (px, &id) in row.chunks_exact_mut(3).zip(id_row) {
                if id == u32::MAX {
                    px.copy_from_slice(&BACKGROUND);
                    continue;
                }
                let n = normals[id as usize];
                let shade = ambient + diffuse * n.dot(&light).abs();
                let c = albedo[id as usize];
                for k in 0..3 {
                    px[k] = (c[k] as f32 * shade).round().clamp(0.0, 255.0) as u8;
                }
            }
        });
    RgbImage::from_raw(width, height, buf).ok_or_else(|| EvalError::Draw {
        what: "render".into(),
        message: "image buffer size mismatch".into(),
    })
}

/// Rasterise one triangle into the band starting at `row0` (z-test on 1/depth, strict).
#[allow(clippy::too_many_arguments)]
fn raster_triangle(
    a: Screen,
    b: Screen,
    c: Screen,
    id: u32,
    w: usize,
    row0: usize,
    depth: &mut [f64],
    ids: &mut [u32],
) {
    let rows = ids.len() / w;
    let area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if area == 0.0 || !area.is_finite() {
        return;
    }
    let inv_area = 1.0 / area;
    let x0 = (a.x.min(b.x).min(c.x) - 0.5).ceil().max(0.0) as usize;
    let x1f = (a.x.max(b.x).max(c.x) - 0.5).floor().min(w as f64 - 1.0);
    let y0 = ((a.y.min(b.y).min(c.y) - 0.5).ceil().max(row0 as f64)) as usize;
    let y1f = (a.y.max(b.y).max(c.y) - 0.5)
        .floor()
        .min((row0 + rows) as f64 - 1.0);
    if x1f < x0 as f64 || y1f < y0 as f64 {
        return;
    }
    let (x1, y1) = (x1f as usize, y1f as usize);
    // Barycentric weights as affine functions of the pixel centre.
    let edge =
        |p: Screen, q: Screen, x: f64, y: f64| (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x);
    for y in y0..=y1 {
        let py = y as f64 + 0.5;
        let row = (y - row0) * w;
        for x in x0..=x1 {
            let px = x as f64 + 0.5;
            let w0 = edge(b, c, px, py) * inv_area;
            let w1 = edge(c, a, px, py) * inv_area;
            let w2 = edge(a, b, px, py) * inv_area;
            if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                continue;
            }
            let iz = w0 * a.inv_depth + w1 * b.inv_depth + w2 * c.inv_depth;
            let k = row + x;
            if iz > depth[k] {
                depth[k] = iz;
                ids[k] = id;
            }
        }
    }
}

/// Render points as square splats of `point_size` pixels with a z-buffer.
///
/// [`PointPaint::Scalar`] gives each point the colour map's colour of its value,
/// [`PointPaint::Rgb`] its own colour, [`PointPaint::Depth`] a dark blue whose brightness
/// follows depth (near = dark), so the shape reads without normals.
///
/// # Errors
/// [`EvalError::LengthMismatch`] when the scalar or the colours have not one value per point,
/// [`EvalError::InvalidParameter`] for a bad size or `point_size` outside 1..=64.
pub fn render_points(
    points_in_world: &[Point3<f64>],
    paint: &PointPaint<'_>,
    camera: &Camera,
    width: u32,
    height: u32,
    point_size: u32,
) -> Result<RgbImage, EvalError> {
    check_dims(width, height)?;
    if !(1..=64).contains(&point_size) {
        return Err(EvalError::InvalidParameter {
            name: "point_size",
            value: point_size.to_string(),
            reason: "splat size must be 1..=64 pixels",
        });
    }
    let values = match paint {
        PointPaint::Depth => None,
        PointPaint::Scalar(s) => Some(("point scalar", s.values.len())),
        PointPaint::Rgb(c) => Some(("point colours", c.len())),
    };
    if let Some((what, found)) = values {
        if found != points_in_world.len() {
            return Err(EvalError::LengthMismatch {
                what,
                expected: points_in_world.len(),
                found,
            });
        }
    }
    let (w, h) = (width as usize, height as usize);
    let proj = Projector::new(camera, w, h);
    let screen: Vec<Screen> = points_in_world
        .par_iter()
        .with_min_len(4096)
        .map(|p| proj.project(p))
        .collect();
    let half = (point_size as f64 - 1.0) * 0.5;
    let n_bands = h.div_ceil(BAND);
    let mut bins: Vec<Vec<u32>> = vec![Vec::new(); n_bands];
    let (mut dmin, mut dmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for (i, s) in screen.iter().enumerate() {
        if s.inv_depth <= 0.0 {
            continue;
        }
        let (cx, cy) = (s.x.floor(), s.y.floor());
        let (r0, r1) = (cy - half.floor(), cy + half.ceil());
        let (c0, c1) = (cx - half.floor(), cx + half.ceil());
        if r1 < 0.0 || c1 < 0.0 || r0 >= h as f64 || c0 >= w as f64 {
            continue;
        }
        let d = 1.0 / s.inv_depth;
        dmin = dmin.min(d);
        dmax = dmax.max(d);
        let (r0, r1) = (r0.max(0.0) as usize, (r1 as usize).min(h - 1));
        for bin in &mut bins[r0 / BAND..=r1 / BAND] {
            bin.push(i as u32);
        }
    }
    let ids = rasterise_bands(w, h, &bins, |i, row0, depth, id_rows| {
        let s = screen[i as usize];
        let rows = id_rows.len() / w;
        let (cx, cy) = (s.x.floor(), s.y.floor());
        let r0 = (cy - half.floor()).max(row0 as f64) as usize;
        let r1 = (cy + half.ceil()).min((row0 + rows) as f64 - 1.0);
        let c0 = (cx - half.floor()).max(0.0) as usize;
        let c1 = (cx + half.ceil()).min(w as f64 - 1.0);
        if r1 < r0 as f64 || c1 < c0 as f64 {
            return;
        }
        for y in r0..=r1 as usize {
            for x in c0..=c1 as usize {
                let k = (y - row0) * w + x;
                if s.inv_depth > depth[k] {
                    depth[k] = s.inv_depth;
                    id_rows[k] = i;
                }
            }
        }
    });
    let span = if dmax > dmin { dmax - dmin } else { 1.0 };
    let mut buf = vec![0u8; w * h * 3];
    buf.par_chunks_mut(w * 3)
        .zip(ids.par_chunks(w))
        .for_each(|(row, id_row)| {
            for (px, &id) in row.chunks_exact_mut(3).zip(id_row) {
                if id == u32::MAX {
                    px.copy_from_slice(&BACKGROUND);
                    continue;
                }
                let c = match paint {
                    PointPaint::Scalar(s) => {
                        s.colormap
                            .map_range(s.values[id as usize] as f64, s.min, s.max)
                    }
                    PointPaint::Rgb(c) => c[id as usize],
                    PointPaint::Depth => {
                        let t = ((1.0 / screen[id as usize].inv_depth - dmin) / span) as f32;
                        let base = [30.0f32, 70.0, 140.0];
                        base.map(|v| (v + (230.0 - v) * 0.75 * t).round() as u8)
                    }
                };
                px.copy_from_slice(&c);
            }
        });
    RgbImage::from_raw(width, height, buf).ok_or_else(|| EvalError::Draw {
        what: "render".into(),
        message: "image buffer size mismatch".into(),
    })
}

/// Write `image` as PNG to `path` atomically (temporary file in the same directory, rename).
///
/// # Errors
/// [`EvalError::Io`] when the directory is missing or not writable, [`EvalError::Encode`].
pub fn save_png(path: &Path, image: &RgbImage) -> Result<(), EvalError> {
    use image::ImageEncoder;
    let mut encoded = Vec::new();
    image::codecs::png::PngEncoder::new(&mut encoded)
        .write_image(
            image.as_raw(),
            image.width(),
            image.height(),
            image::ExtendedColorType::Rgb8,
        )
        .map_err(|e| EvalError::Encode {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
    crate::atomic::write_atomic(path, &encoded)
}

#[cfg(test)]
mod tests;
