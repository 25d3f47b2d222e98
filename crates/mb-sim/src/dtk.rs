//! Writing simulated scans in the 3DTK layout (`scanNNN.3d` + `scanNNN.pose`).
//!
//! Lines are `uos_rrgbt`: `x y z reflectance r g b temperature` in the *uos* frame (centimetres,
//! left-handed, y up, z forward), points in the scan frame. The conversion from our metric,
//! right-handed, z-up frame is the inverse of the conversion in docs/design.md (*Formats read*):
//! `x_uos = −100·y`, `y_uos = 100·z`, `z_uos = 100·x`.
//! The `.pose` holds the translation in cm (uos) on line 1 and rotation angles θx θy θz in degrees
//! on line 2, with `R = Rx(θx)·Ry(θy)·Rz(θz)` and `point_in_world_uos = R·p + t`.

use std::io::Write;
use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};
use rayon::prelude::*;

use crate::simulate::SimScan;
use crate::SimError;

/// The column layout written, as 3DTK names it.
pub const COLUMNS: &str = "uos_rrgbt";

/// `M`: uos direction from metric direction (a reflection, det = −1): `v_uos = M·v_metric`.
pub fn uos_from_metric_matrix() -> Matrix3<f64> {
    Matrix3::new(0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0)
}

/// A metric (m, right-handed, z up) point in uos coordinates (cm, left-handed, y up).
pub fn uos_from_metric(p: &Point3<f64>) -> Point3<f64> {
    Point3::new(-p.y * 100.0, p.z * 100.0, p.x * 100.0)
}

/// A uos point (cm) in metric coordinates (m), per docs/design.md (*Formats read*).
pub fn metric_from_uos(p: &Point3<f64>) -> Point3<f64> {
    Point3::new(p.z / 100.0, -p.x / 100.0, p.y / 100.0)
}

/// `Rx(θx)·Ry(θy)·Rz(θz)`, angles in radians.
pub fn rotation_xyz(ax: f64, ay: f64, az: f64) -> Matrix3<f64> {
    let (sx, cx) = ax.sin_cos();
    let (sy, cy) = ay.sin_cos();
    let (sz, cz) = az.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cx, -sx, 0.0, sx, cx);
    let ry = Matrix3::new(cy, 0.0, sy, 0.0, 1.0, 0.0, -sy, 0.0, cy);
    let rz = Matrix3::new(cz, -sz, 0.0, sz, cz, 0.0, 0.0, 0.0, 1.0);
    rx * ry * rz
}

/// Angles `(θx, θy, θz)` in radians with `R = Rx·Ry·Rz` (θy in `[−π/2, π/2]`).
pub fn angles_xyz(r: &Matrix3<f64>) -> (f64, f64, f64) {
    // A pure rotation about y (a levelled scanner's yaw in uos) gets (0, θy, 0) for any angle,
    // also beyond ±90°, where the general decomposition would flip θx and θz by 180°.
    let off_y = [r[(0, 1)], r[(1, 0)], r[(1, 2)], r[(2, 1)]];
    if off_y.iter().all(|v| v.abs() < 1e-12) && (r[(1, 1)] - 1.0).abs() < 1e-12 {
        return (0.0, r[(0, 2)].atan2(r[(0, 0)]), 0.0);
    }
    let ay = r[(0, 2)].clamp(-1.0, 1.0).asin();
    if r[(0, 2)].abs() < 1.0 - 1e-12 {
        (
            (-r[(1, 2)]).atan2(r[(2, 2)]),
            ay,
            (-r[(0, 1)]).atan2(r[(0, 0)]),
        )
    } else {
        // Gimbal lock: put everything into θx.
        (r[(2, 1)].atan2(r[(1, 1)]), ay, 0.0)
    }
}

/// A 3DTK pose: translation (cm, uos) and angles (degrees).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UosPose {
    /// Translation in centimetres, uos frame.
    pub translation_cm: Vector3<f64>,
    /// θx, θy, θz in degrees.
    pub angles_deg: Vector3<f64>,
}

impl UosPose {
    /// The uos pose equivalent to a metric `world_from_scan`.
    pub fn from_world_from_scan(world_from_scan: &Isometry3<f64>) -> Self {
        let m = uos_from_metric_matrix();
        let r = m * world_from_scan.rotation.to_rotation_matrix().matrix() * m.transpose();
        let (ax, ay, az) = angles_xyz(&r);
        Self {
            translation_cm: m * world_from_scan.translation.vector * 100.0,
            angles_deg: Vector3::new(ax.to_degrees(), ay.to_degrees(), az.to_degrees()),
        }
    }

    /// The two lines of a `.pose` file.
    pub fn to_text(&self) -> String {
        let t = self.translation_cm;
        let a = self.angles_deg;
        format!(
            "{:.6} {:.6} {:.6}\n{:.10} {:.10} {:.10}\n",
            t.x, t.y, t.z, a.x, a.y, a.z
        )
    }
}

/// Append `v` with `decimals` fixed decimals (round half away from zero), like `{:.N}` but fast.
pub fn push_fixed(buf: &mut Vec<u8>, v: f64, decimals: u32) {
    if !v.is_finite() {
        buf.extend_from_slice(b"nan");
        return;
    }
    let scale = 10u64.pow(decimals) as f64;
    let scaled = (v.abs() * scale).round();
    if scaled >= 9.0e18 {
        let _ = write!(buf, "{v:.prec$}", prec = decimals as usize);
        return;
    }
    let n = scaled as u64;
    if v < 0.0 && n != 0 {
        buf.push(b'-');
    }
    let p = 10u64.pow(decimals);
    push_u64(buf, n / p);
    if decimals > 0 {
        buf.push(b'.');
        let frac = n % p;
        let mut digits = [b'0'; 20];
        let mut f = frac;
        for i in (0..decimals as usize).rev() {
            digits[i] = b'0' + (f % 10) as u8;
            f /= 10;
        }
        buf.extend_from_slice(&digits[..decimals as usize]);
    }
}

fn push_u64(buf: &mut Vec<u8>, mut n: u64) {
    let mut tmp = [0u8; 20];
    let mut i = tmp.len();
    loop {
        i -= 1;
        tmp[i] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    buf.extend_from_slice(&tmp[i..]);
}

/// The text of a scan's `.3d` file (`uos_rrgbt`, scan frame): coordinates with 3 decimals of a
/// centimetre (10 µm), reflectance 4 decimals, temperature 2 decimals. Formatted in parallel.
pub fn format_points(scan: &SimScan) -> Vec<u8> {
    const CHUNK: usize = 16_384;
    let n = scan.len();
    let chunks: Vec<Vec<u8>> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let lo = c * CHUNK;
            let hi = (lo + CHUNK).min(n);
            let mut buf = Vec::with_capacity((hi - lo) * 64);
            for i in lo..hi {
                let u = uos_from_metric(&scan.points_in_scan[i]);
                push_fixed(&mut buf, u.x, 3);
                buf.push(b' ');
                push_fixed(&mut buf, u.y, 3);
                buf.push(b' ');
                push_fixed(&mut buf, u.z, 3);
                buf.push(b' ');
                push_fixed(&mut buf, scan.reflectance[i] as f64, 4);
                for ch in scan.color[i] {
                    buf.push(b' ');
                    push_u64(&mut buf, ch as u64);
                }
                buf.push(b' ');
                push_fixed(&mut buf, scan.temperature[i] as f64, 2);
                buf.push(b'\n');
            }
            buf
        })
        .collect();
    let mut out = Vec::with_capacity(chunks.iter().map(Vec::len).sum());
    for c in chunks {
        out.extend_from_slice(&c);
    }
    out
}

/// File stem of scan `index`: `scan000`, `scan001`, ...
pub fn scan_stem(index: usize) -> String {
    format!("scan{index:03}")
}

fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), SimError> {
    mb_atomic::write_bytes(path, bytes)
        .map(drop)
        .map_err(|source| SimError::Io {
            path: path.to_path_buf(),
            source,
        })
}

/// Write `scanNNN.3d` and `scanNNN.pose` for `scan` into `dir` (created if missing); returns the
/// paths and bytes written. Each file is written atomically ([`mb_atomic::write`]).
pub fn write_scan(dir: &Path, scan: &SimScan) -> Result<(PathBuf, u64), SimError> {
    std::fs::create_dir_all(dir).map_err(|e| SimError::Io {
        path: dir.to_path_buf(),
        source: e,
    })?;
    let stem = scan_stem(scan.index);
    let points = format_points(scan);
    let p3d = dir.join(format!("{stem}.3d"));
    write_atomic(&p3d, &points)?;
    let pose = UosPose::from_world_from_scan(&scan.world_from_scan).to_text();
    write_atomic(&dir.join(format!("{stem}.pose")), pose.as_bytes())?;
    Ok((p3d, (points.len() + pose.len()) as u64))
}
