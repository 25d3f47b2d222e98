//! 3DTK scan folders (`scanNNN.3d` + `scanNNN.pose` / `scanNNN.frames`): the uos ↔ metric
//! conversions, pose files, scan listing and the column layout of a scan; the scans are read in
//! chunks by [`scans`].
//!
//! The uos frame is centimetres, left-handed, y up, z forward. The metric, right-handed, z-up
//! frame is `x = z_uos/100, y = -x_uos/100, z = y_uos/100`, i.e. `p_m = A·p_uos/100` with
//! `A = [[0,0,1],[-1,0,0],[0,1,0]]` (det A = -1: the handedness flip). A uos pose
//! `world_uos = R·p_uos + t` becomes `world_m = (A R Aᵀ)·p_m + A·t/100`; `A R Aᵀ` is a proper
//! rotation, so the metric pose is an [`Isometry3`].

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

use crate::error::IoError;
use crate::num::parse_f64;
use crate::options::ReadOptions;
use crate::table::{self, Target};

pub(crate) mod scans;

/// The uos → metric axis change (without the 1/100).
pub(crate) fn axis_change() -> Matrix3<f64> {
    Matrix3::new(0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0)
}

/// A metric point (same scanner frame) to uos centimetres: the inverse of [`uos_to_metric`].
pub fn metric_to_uos(p_metric: &Point3<f64>) -> [f64; 3] {
    [-p_metric.y * 100.0, p_metric.z * 100.0, p_metric.x * 100.0]
}

/// A uos point (cm) to metric coordinates in the same scanner frame.
pub fn uos_to_metric(p_uos: [f64; 3]) -> Point3<f64> {
    Point3::new(p_uos[2] / 100.0, -p_uos[0] / 100.0, p_uos[1] / 100.0)
}

/// Metric `world_from_scan` from a uos pose `world_uos = R·p_uos + t` (t in cm).
pub fn metric_pose_from_uos(r_uos: &Matrix3<f64>, t_uos_cm: &Vector3<f64>) -> Isometry3<f64> {
    let a = axis_change();
    let r = a * r_uos * a.transpose();
    let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix(&r));
    Isometry3::from_parts(Translation3::from(a * t_uos_cm / 100.0), rot)
}

/// `R = Rx(θx)·Ry(θy)·Rz(θz)`, angles in degrees (the order of 3DTK's `.pose` files).
pub fn uos_rotation_from_degrees(theta: [f64; 3]) -> Matrix3<f64> {
    let [x, y, z] = theta.map(f64::to_radians);
    let (sx, cx) = x.sin_cos();
    let (sy, cy) = y.sin_cos();
    let (sz, cz) = z.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cx, -sx, 0.0, sx, cx);
    let ry = Matrix3::new(cy, 0.0, sy, 0.0, 1.0, 0.0, -sy, 0.0, cy);
    let rz = Matrix3::new(cz, -sz, 0.0, sz, cz, 0.0, 0.0, 0.0, 1.0);
    rx * ry * rz
}

fn read_bytes(path: &Path) -> Result<Vec<u8>, IoError> {
    std::fs::read(path).map_err(|source| IoError::Read {
        path: path.to_path_buf(),
        source,
    })
}

fn numbers_on_line(path: &Path, line_no: usize, line: &[u8]) -> Result<Vec<f64>, IoError> {
    let mut ranges = [(0usize, 0usize); table::MAX_FIELDS];
    let n = table::split_fields(line, false, &mut ranges);
    let mut out = Vec::with_capacity(n);
    for (k, &(a, b)) in ranges.iter().take(n).enumerate() {
        match parse_f64(&line[a..b]) {
            Some(v) if v.is_finite() => out.push(v),
            _ => {
                return Err(IoError::NotANumber {
                    path: path.to_path_buf(),
                    line: line_no,
                    field: k + 1,
                    text: crate::error::snippet(&line[a..b]),
                })
            }
        }
    }
    Ok(out)
}

/// Parse a `.pose` file's contents: line 1 `tx ty tz` (cm), line 2 `θx θy θz` (degrees).
pub(crate) fn parse_pose(path: &Path, bytes: &[u8]) -> Result<Isometry3<f64>, IoError> {
    let mut lines = Vec::new();
    for (i, line) in bytes.split(|&b| b == b'\n').enumerate() {
        if table::is_blank_or_comment(line) {
            continue;
        }
        lines.push((i + 1, numbers_on_line(path, i + 1, line)?));
        if lines.len() == 2 {
            break;
        }
    }
    let what = ["translation tx ty tz (cm)", "rotation θx θy θz (degrees)"];
    for (k, w) in what.iter().enumerate() {
        match lines.get(k) {
            Some((_, v)) if v.len() == 3 => {}
            Some((line, v)) => {
                return Err(IoError::Pose {
                    path: path.to_path_buf(),
                    line: *line,
                    message: format!("expected 3 numbers ({w}) but found {}", v.len()),
                })
            }
            None => {
                return Err(IoError::Pose {
                    path: path.to_path_buf(),
                    line: lines.last().map_or(1, |l| l.0 + 1),
                    message: format!("missing line {} ({w})", k + 1),
                })
            }
        }
    }
    let t = Vector3::new(lines[0].1[0], lines[0].1[1], lines[0].1[2]);
    let r = uos_rotation_from_degrees([lines[1].1[0], lines[1].1[1], lines[1].1[2]]);
    Ok(metric_pose_from_uos(&r, &t))
}

/// Parse a `.frames` file: the last non-empty line's 16 numbers (column-major 4x4, uos, cm).
pub(crate) fn parse_frames(path: &Path, bytes: &[u8]) -> Result<Isometry3<f64>, IoError> {
    let mut last = None;
    for (i, line) in bytes.split(|&b| b == b'\n').enumerate() {
        if !table::is_blank_or_comment(line) {
            last = Some((i + 1, line));
        }
    }
    let Some((line_no, line)) = last else {
        return Err(IoError::Pose {
            path: path.to_path_buf(),
            line: 1,
            message: "empty .frames file (expected lines of 16 matrix entries and a tag)".into(),
        });
    };
    let mut ranges = [(0usize, 0usize); table::MAX_FIELDS];
    let n = table::split_fields(line, false, &mut ranges);
    if n < 16 {
        return Err(IoError::Pose {
            path: path.to_path_buf(),
            line: line_no,
            message: format!("expected 16 matrix entries (and a tag) but found {n} fields"),
        });
    }
    let mut m = [0.0f64; 16];
    for (k, &(a, b)) in ranges.iter().take(16).enumerate() {
        match parse_f64(&line[a..b]) {
            Some(v) if v.is_finite() => m[k] = v,
            _ => {
                return Err(IoError::NotANumber {
                    path: path.to_path_buf(),
                    line: line_no,
                    field: k + 1,
                    text: crate::error::snippet(&line[a..b]),
                })
            }
        }
    }
    // Column-major: entry (row r, column c) is m[c*4 + r].
    let r = Matrix3::from_fn(|row, col| m[col * 4 + row]);
    let t = Vector3::new(m[12], m[13], m[14]);
    let err = (r.transpose() * r - Matrix3::identity()).abs().max();
    if err > 1e-3 || (r.determinant() - 1.0).abs() > 1e-3 {
        return Err(IoError::Pose {
            path: path.to_path_buf(),
            line: line_no,
            message: format!(
                "the last frame is not a rigid transform (|RᵀR − I| = {err:.2e}, det = {:.4})",
                r.determinant()
            ),
        });
    }
    Ok(metric_pose_from_uos(&r, &t))
}

/// Column layout of a `.3d` file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Variant {
    Uos,
    Uosr,
    UosRgb,
    UosRrgbt,
}

impl Variant {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Variant::Uos => "uos",
            Variant::Uosr => "uosr",
            Variant::UosRgb => "uos_rgb",
            Variant::UosRrgbt => "uos_rrgbt",
        }
    }
}

/// `W x H` header line of the old format.
fn is_wxh_line(line: &[u8]) -> bool {
    let s = String::from_utf8_lossy(line);
    let t: Vec<&str> = s.split_whitespace().collect();
    t.len() == 3
        && t[1].eq_ignore_ascii_case("x")
        && t[0].parse::<u64>().is_ok()
        && t[2].parse::<u64>().is_ok()
}

/// The layout of a `.3d` file, found from its first data line(s).
pub(crate) struct Layout {
    /// Byte offset of the first data line.
    pub start: usize,
    /// 1-based line number of the first data line.
    pub line: usize,
    pub variant: Variant,
    pub targets: Vec<Target>,
    pub layout: String,
}

/// The layout of a scan from `bytes`, its start holding the first two data lines whole (or the
/// whole file).
pub(crate) fn scan_layout(
    path: &Path,
    bytes: &[u8],
    options: &ReadOptions,
) -> Result<Layout, IoError> {
    let Some((mut start, mut end, mut line)) = table::first_data_line(bytes, 0, 1) else {
        return Err(IoError::EmptyCloud {
            path: path.to_path_buf(),
            detail: String::new(),
        });
    };
    if is_wxh_line(&bytes[start..end]) {
        match table::first_data_line(bytes, end + 1, line + 1) {
            Some(l) => (start, end, line) = l,
            None => {
                return Err(IoError::EmptyCloud {
                    path: path.to_path_buf(),
                    detail: " (only the W x H header line)".into(),
                })
            }
        }
    }
    let mut r = [(0usize, 0usize); table::MAX_FIELDS];
    let ncols = table::split_fields(&bytes[start..end], false, &mut r);
    use Target::*;
    let refl = if options.reflectance_is_temperature {
        Temperature
    } else {
        Intensity
    };
    let (variant, targets): (Variant, Vec<Target>) = match ncols {
        3 => (Variant::Uos, vec![X, Y, Z]),
        4 => (Variant::Uosr, vec![X, Y, Z, refl]),
        6 => (Variant::UosRgb, vec![X, Y, Z, R, G, B]),
        8 => (
            Variant::UosRrgbt,
            vec![X, Y, Z, Intensity, R, G, B, Temperature],
        ),
        n => {
            return Err(IoError::ColumnCount {
                path: path.to_path_buf(),
                line,
                expected: 3,
                found: n,
                layout: "3dtk: uos has 3 fields (x y z), uosr 4 (+ reflectance), uos_rgb 6 \
                         (+ r g b), uos_rrgbt 8 (+ reflectance r g b temperature)"
                    .into(),
            })
        }
    };
    let layout = format!(
        "3dtk {}: {}",
        variant.name(),
        match variant {
            Variant::Uos => "x y z",
            Variant::Uosr if options.reflectance_is_temperature => "x y z temperature",
            Variant::Uosr => "x y z reflectance",
            Variant::UosRgb => "x y z r g b",
            Variant::UosRrgbt => "x y z reflectance r g b temperature",
        }
    );
    Ok(Layout {
        start,
        line,
        variant,
        targets,
        layout,
    })
}

/// The pose of scan `stem` in `dir`: `.frames` (last line) wins over `.pose`.
pub(crate) fn read_scan_pose(dir: &Path, stem: &str) -> Result<Isometry3<f64>, IoError> {
    let frames = dir.join(format!("{stem}.frames"));
    if frames.is_file() {
        return parse_frames(&frames, &read_bytes(&frames)?);
    }
    let pose = dir.join(format!("{stem}.pose"));
    if !pose.is_file() {
        return Err(IoError::MissingPose {
            path: pose,
            scan: stem.to_string(),
        });
    }
    parse_pose(&pose, &read_bytes(&pose)?)
}

/// `scanNNN.3d` → NNN.
fn scan_index(file_name: &str) -> Option<usize> {
    let digits = file_name.strip_prefix("scan")?.strip_suffix(".3d")?;
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    digits.parse().ok()
}

/// The scans of a folder, sorted by index, filtered to `start..=end`.
pub(crate) fn list_scans(
    dir: &Path,
    options: &ReadOptions,
) -> Result<Vec<(usize, PathBuf)>, IoError> {
    let rd = std::fs::read_dir(dir).map_err(|source| IoError::Read {
        path: dir.to_path_buf(),
        source,
    })?;
    let mut scans = Vec::new();
    for e in rd {
        let e = e.map_err(|source| IoError::Read {
            path: dir.to_path_buf(),
            source,
        })?;
        let name = e.file_name();
        let Some(name) = name.to_str() else { continue };
        if let Some(i) = scan_index(name) {
            let lo = options.start.unwrap_or(0);
            let hi = options.end.unwrap_or(usize::MAX);
            if (lo..=hi).contains(&i) {
                scans.push((i, e.path()));
            }
        }
    }
    scans.sort();
    if scans.is_empty() {
        let range = match (options.start, options.end) {
            (None, None) => String::new(),
            (s, e) => format!(
                " in range {}..={}",
                s.unwrap_or(0),
                e.map_or("end".to_string(), |e| e.to_string())
            ),
        };
        return Err(IoError::NoScans {
            path: dir.to_path_buf(),
            range,
        });
    }
    Ok(scans)
}

/// True when `dir` holds at least one `scanNNN.3d`.
pub(crate) fn is_scan_folder(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|rd| {
        rd.filter_map(Result::ok)
            .any(|e| e.file_name().to_str().and_then(scan_index).is_some())
    })
}

/// `scanNNN.3d` → NNN for a file path (0 for another name).
pub(crate) fn scan_file_index(path: &Path) -> usize {
    path.file_name()
        .and_then(|n| n.to_str())
        .and_then(scan_index)
        .unwrap_or(0)
}
