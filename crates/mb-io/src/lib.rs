//! # mb-io: point-cloud readers and mesh writers
//!
//! Reads point clouds and scan ensembles from the formats robotics and survey people have —
//! PLY, PCD, XYZ/TXT/CSV, LAS/LAZ and 3DTK scan folders — into an [`mb_core::Ensemble`] in one
//! metric, right-handed, z-up world frame, and writes meshes (binary/ascii PLY, OBJ) and clouds
//! (PLY) atomically. Every error names the file and the line, byte offset, point or field.
//!
//! | call | what |
//! | --- | --- |
//! | [`read_input`] | a file or 3DTK folder → [`Loaded`] (ensemble, format name, warnings) |
//! | [`detect_format`] | extension, folder layout, then magic bytes → [`InputFormat`] |
//! | [`write_mesh`], [`write_mesh_with`] | [`TriangleMesh`] → PLY (binary default) / OBJ |
//! | [`write_cloud_ply`], [`write_cloud_ply_with`] | [`PointCloud`] → PLY with attributes |
//! | [`read_mesh_ply`] | peer meshes (PCL, VTK, Open3D PLYs) → [`TriangleMesh`] |
//! | [`atomic_write`] | temp file + fsync + rename, for any output (CSV, PNG, reports) |
//! | [`dtk`] | the 3DTK uos ↔ metric conversions and pose maths (DESIGN §5) |
//!
//! ## Formats and conventions
//! - **PLY** ascii / binary little / big endian; x y z of any scalar type; keeps `intensity`
//!   (also `scalar_intensity`, `reflectance`), `temperature`, `red green blue` (uchar; float
//!   channels are taken as 0..1, ushort as 0..65535), `nx ny nz`; skips every other property,
//!   lists included, and every other element. A `comment georef_offset X Y Z` sets
//!   [`Ensemble::georef_offset`]. Faces are read only by [`read_mesh_ply`] (polygons are
//!   fan-triangulated; `nx ny nz`, `red green blue` and other scalar face properties are kept).
//! - **PCD** v0.7 ascii / binary / binary_compressed (LZF via the `lzf` crate, column-major);
//!   FIELDS/SIZE/TYPE/COUNT with any extra fields; packed `rgb`/`rgba`; organised clouds
//!   (HEIGHT > 1) have their NaN pixels dropped and counted — always, since in an organised
//!   cloud they mean "no return", not bad data. `VIEWPOINT` becomes the scan's
//!   `world_from_scan` and sensor origin; as in PCL the points are taken as stored (already in
//!   the dataset frame), the viewpoint does not move them.
//! - **XYZ / TXT / CSV / PTS**: whitespace or comma separated, `#` comments, an optional header
//!   line of names, or a column spec ([`ReadOptions::columns`], e.g. `x,y,z,intensity,_,temperature`,
//!   `_` skips). Without either, 3 fields are xyz, 4 xyz+intensity, 6 xyz+rgb, 7 xyz+i+rgb.
//!   Text colours are 0..255.
//! - **LAS / LAZ** through the `las` crate (scale/offset applied by it), read in batches of
//!   262,144 points; intensity, colour 16 → 8 bits (kept as is when every value is ≤ 255).
//! - **3DTK** folders of `scanNNN.3d` (uos, uosr, uos_rgb, uos_rrgbt by the column count of the
//!   first data line, and the old `W x H` first line), `scanNNN.pose` or `scanNNN.frames` (last
//!   line wins over `.pose`), scan ranges via [`ReadOptions::start`]/[`ReadOptions::end`];
//!   centimetres, left-handed, y up converted by `x = z/100, y = -x/100, z = y/100` and the pose
//!   conjugated by that axis change (see [`dtk`]). Points are returned in the world frame,
//!   `sensor_origin_in_world` is the translation of `world_from_scan`.
//!
//! Every reader drops NaN/Inf points, counts them in [`Loaded::dropped_nonfinite`] and adds
//! one warning; [`ReadOptions::strict_nonfinite`] makes them an error naming the line or index.
//! An empty result is an error. When any coordinate exceeds 100 km in magnitude (UTM-scale
//! LAS, georeferenced PLY), all points are shifted by the floored minimum of the bounds and
//! the shift is recorded in [`Ensemble::georef_offset`] (and in the warnings).
//!
//! Writers: binary PLY stores float32 world coordinates, a `comment georef_offset X Y Z` when
//! the offset is non-zero, `uchar`/`int` face lists (`uint` beyond 2³¹ vertices), per-face
//! `nx ny nz` float when [`TriangleMesh::face_normals`] is set, `red green blue` uchar when
//! [`TriangleMesh::face_colors`] is set, and one float face property per [`mb_core::FaceScalar`].
//! OBJ stores f64 positions in shortest round-trip form, one `vn` per face (given or computed
//! from the winding) and `f a//n b//n c//n`; OBJ carries no per-face colour or scalars.
//!
//! ## Why hand-written PLY and PCD parsers
//! Evaluated: `ply-rs-bw` 4.0.1 caps preallocation (good) but decodes every vertex into a
//! per-record `IndexMap<String, Property>` (a heap map per point, far below the 5 M vertices/s
//! target) and reports binary truncation as a bare `UnexpectedEof` with no byte offset, and it
//! does not let us check a claimed count against the remaining bytes before parsing. `pcd-rs`
//! 0.13 allocates `compressed_size` bytes straight from the header (`vec![0u8; size]`) before
//! checking the file, bundles its own LZF, and decodes into dynamic per-point records. Both
//! format grammars are small; the readers here work on the file's bytes with precomputed
//! record offsets, check every claimed size against the remaining file length (u128
//! arithmetic) before allocating, and carry line / byte / field locations into [`IoError`].
//! The text formats use one parallel chunked parser (rayon; chunks cut at newlines by byte
//! count, so results do not depend on the thread count) with an exact Clinger fast path for
//! decimals that falls back to `str::parse` (a proptest checks equality).
//!
//! ## Performance
//! 2-core shared VM (load average 3–7 from other engineers' builds while measuring), release
//! profile. `cargo bench -p mb-io --bench read -- --warm-up-time 1 --measurement-time 3`
//! (criterion medians, wall clock):
//! - 3DTK `uos_rrgbt`, one 1.2 M-point scan (8 columns, 57 MB of text, with a pose):
//!   **2.6 M points/s wall** under that load. CPU time is the robust figure here:
//!   `time target/release/examples/profile_read <folder> 1 5` gives 0.20 s of CPU per scan
//!   (**≈ 6 M points/s per core**), and with 2 threads the CPU total stays 0.20 s (no parallel
//!   overhead), i.e. **≈ 12 M points/s on 2 idle cores** (best observed wall: 5.9 M/s for 1.2 M
//!   points, 13.6 M/s for the 244,080-point real sample, both with the other cores busy).
//!   Profile (perf): ~76 % in the line parser itself, ~6 % kernel read copy, ~2 % appends.
//! - binary little-endian PLY cloud, 1 M vertices (x y z float + intensity):
//!   **17.6–23.6 M vertices/s** (target ≥ 5 M/s).
//!
//! The 3DTK reader streams the file in 8 MiB blocks (one reused buffer, reused per-chunk
//! column buffers) rather than reading it whole: on this VM first-touching fresh memory costs
//! ~1 ms/MB, and dropping the whole-file buffer and per-chunk fresh vectors doubled the
//! throughput (2.3 → 4.7 M points/s single-threaded, measured the same session).

//! ## Example
//! ```
//! use mb_io::{read_input, write_mesh, read_mesh_ply, MeshFormat, ReadOptions};
//! use mb_core::{nalgebra::Point3, TriangleMesh};
//!
//! let dir = tempfile::tempdir().unwrap();
//! let xyz = dir.path().join("cloud.xyz");
//! std::fs::write(&xyz, "# x y z intensity\n0 0 0 1\n1 0 0 2\n0 1 0 3\nnan 0 0 4\n").unwrap();
//! let loaded = read_input(&xyz, &ReadOptions::default()).unwrap();
//! assert_eq!(loaded.ensemble.point_count(), 3);
//! assert_eq!(loaded.dropped_nonfinite, 1);
//!
//! let mesh = TriangleMesh {
//!     vertices: loaded.ensemble.scans[0].cloud.positions.clone(),
//!     triangles: vec![[0, 1, 2]],
//!     ..TriangleMesh::default()
//! };
//! let out = dir.path().join("mesh.ply");
//! let bytes = write_mesh(&out, &mesh, MeshFormat::from_path(&out).unwrap()).unwrap();
//! assert!(bytes > 0);
//! let back = read_mesh_ply(&out).unwrap();
//! assert_eq!(back.triangles, vec![[0, 1, 2]]);
//! assert_eq!(back.vertices[1], Point3::new(1.0, 0.0, 0.0));
//! ```

use std::path::Path;

use mb_core::{Ensemble, PointCloud, Scan, TriangleMesh};
use nalgebra::{Translation3, Vector3};

mod atomic;
pub mod dtk;
mod error;
mod lasio;
mod num;
mod obj;
mod pcd;
mod ply;
mod table;
mod xyz;

pub use atomic::atomic_write;
pub use error::IoError;

/// Input formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputFormat {
    /// Stanford PLY (ascii, binary little/big endian).
    Ply,
    /// Point Cloud Library PCD (ascii, binary, binary_compressed).
    Pcd,
    /// Whitespace- or comma-separated text with a column spec.
    Xyz,
    /// ASPRS LAS / LAZ.
    Las,
    /// A 3DTK scan folder (uos family), or one `scanNNN.3d` file with its pose.
    Dtk,
}

impl InputFormat {
    /// Parse a format name as a user would type it: `ply`, `pcd`, `xyz` (also `txt`, `csv`,
    /// `pts`), `las` (also `laz`), `3dtk` (also `dtk`, `uos`).
    pub fn from_name(name: &str) -> Option<InputFormat> {
        Some(match name.trim().to_ascii_lowercase().as_str() {
            "ply" => InputFormat::Ply,
            "pcd" => InputFormat::Pcd,
            "xyz" | "txt" | "csv" | "pts" | "asc" => InputFormat::Xyz,
            "las" | "laz" => InputFormat::Las,
            "3dtk" | "dtk" | "uos" | "3d" => InputFormat::Dtk,
            _ => return None,
        })
    }

    /// Short lower-case name (`ply`, `pcd`, `xyz`, `las`, `3dtk`).
    pub fn name(self) -> &'static str {
        match self {
            InputFormat::Ply => "ply",
            InputFormat::Pcd => "pcd",
            InputFormat::Xyz => "xyz",
            InputFormat::Las => "las",
            InputFormat::Dtk => "3dtk",
        }
    }
}

impl std::fmt::Display for InputFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Options for [`read_input`].
#[derive(Debug, Clone, Default)]
pub struct ReadOptions {
    /// Force a format instead of detecting it.
    pub format: Option<InputFormat>,
    /// Column spec for text formats, e.g. `"x,y,z,intensity,_,temperature"` (`_` skips).
    pub columns: Option<String>,
    /// 3DTK: first scan index to read (inclusive).
    pub start: Option<usize>,
    /// 3DTK: last scan index to read (inclusive).
    pub end: Option<usize>,
    /// Make NaN/Inf points an error instead of dropping them (NaN pixels of organised PCD
    /// clouds are always dropped).
    pub strict_nonfinite: bool,
    /// 3DTK `uosr`: the fourth column holds temperature (°C, the thermal scan sets) rather than
    /// reflectance.
    pub reflectance_is_temperature: bool,
}

/// What [`read_input`] returns.
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The scans.
    pub ensemble: Ensemble,
    /// Name of the detected format, e.g. `"ply binary_little_endian"`, `"3dtk uosr"`.
    pub format: String,
    /// Points dropped because a coordinate was NaN or infinite.
    pub dropped_nonfinite: usize,
    /// Human-readable warnings (already counted, for the caller to print once).
    pub warnings: Vec<String>,
}

/// Mesh output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MeshFormat {
    /// Binary little-endian PLY (default).
    #[default]
    PlyBinary,
    /// ASCII PLY.
    PlyAscii,
    /// Wavefront OBJ (no per-face colour or scalars).
    Obj,
}

impl MeshFormat {
    /// By extension: `.ply` → [`MeshFormat::PlyBinary`], `.obj` → [`MeshFormat::Obj`]
    /// (case-insensitive); anything else is an [`IoError::UnknownFormat`].
    pub fn from_path(path: &Path) -> Result<MeshFormat, IoError> {
        match extension(path).as_deref() {
            Some("ply") => Ok(MeshFormat::PlyBinary),
            Some("obj") => Ok(MeshFormat::Obj),
            other => Err(IoError::UnknownFormat {
                path: path.to_path_buf(),
                reason: format!(
                    "mesh output needs a .ply or .obj extension, found {}",
                    other.map_or("none".to_string(), |e| format!("'.{e}'"))
                ),
            }),
        }
    }
}

/// Options for [`write_mesh_with`] and [`write_cloud_ply_with`].
#[derive(Debug, Clone, Default)]
pub struct WriteOptions {
    /// Written as `comment georef_offset X Y Z` (PLY) / `# georef_offset X Y Z` (OBJ) when
    /// non-zero; pass [`Ensemble::georef_offset`] so georeferenced coordinates can be restored.
    pub georef_offset: Vector3<f64>,
}

fn extension(path: &Path) -> Option<String> {
    path.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
}

fn read_file(path: &Path) -> Result<Vec<u8>, IoError> {
    std::fs::read(path).map_err(|source| IoError::Read {
        path: path.to_path_buf(),
        source,
    })
}

/// Detect the format of a file or folder: a folder holding `scanNNN.3d` files is 3DTK; a file
/// is judged by its extension (`.ply .pcd .xyz .txt .csv .pts .asc .las .laz .3d`), otherwise
/// by its first bytes (`ply`, `LASF`, a PCD header).
pub fn detect_format(path: &Path) -> Result<InputFormat, IoError> {
    let meta = std::fs::metadata(path).map_err(|source| IoError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    if meta.is_dir() {
        return if dtk::is_scan_folder(path) {
            Ok(InputFormat::Dtk)
        } else {
            Err(IoError::UnknownFormat {
                path: path.to_path_buf(),
                reason: "the folder holds no scanNNN.3d files".into(),
            })
        };
    }
    let ext = extension(path);
    if let Some(f) = ext.as_deref().and_then(|e| match e {
        "3d" => Some(InputFormat::Dtk),
        "ply" | "pcd" | "xyz" | "txt" | "csv" | "pts" | "asc" | "las" | "laz" => {
            InputFormat::from_name(e)
        }
        _ => None,
    }) {
        return Ok(f);
    }
    let mut head = [0u8; 64];
    let n = {
        use std::io::Read;
        let mut f = std::fs::File::open(path).map_err(|source| IoError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        let mut n = 0;
        while n < head.len() {
            match f.read(&mut head[n..]) {
                Ok(0) => break,
                Ok(k) => n += k,
                Err(source) => {
                    return Err(IoError::Read {
                        path: path.to_path_buf(),
                        source,
                    })
                }
            }
        }
        n
    };
    let head = &head[..n];
    if head.starts_with(b"ply\n") || head.starts_with(b"ply\r\n") {
        return Ok(InputFormat::Ply);
    }
    if head.starts_with(b"LASF") {
        return Ok(InputFormat::Las);
    }
    if head.starts_with(b"# .PCD") || head.starts_with(b"VERSION") || head.starts_with(b"FIELDS") {
        return Ok(InputFormat::Pcd);
    }
    Err(IoError::UnknownFormat {
        path: path.to_path_buf(),
        reason: format!(
            "{} and the first bytes are not a PLY, PCD or LAS header",
            ext.map_or("no extension".to_string(), |e| format!(
                "extension '.{e}' is not known"
            ))
        ),
    })
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .map_or_else(|| "cloud".to_string(), |s| s.to_string_lossy().into_owned())
}

/// Read a file or a 3DTK folder into an ensemble in metric, right-handed, z-up world
/// coordinates. See the crate doc for the formats; errors name the file and location.
pub fn read_input(path: &Path, options: &ReadOptions) -> Result<Loaded, IoError> {
    let format = match options.format {
        Some(f) => f,
        None => detect_format(path)?,
    };
    let mut extra_warning = None;
    let mut loaded = match format {
        InputFormat::Dtk => dtk::read(path, options)?,
        InputFormat::Ply => {
            let bytes = read_file(path)?;
            let c = ply::read_cloud_bytes(path, &bytes, options.strict_nonfinite)?;
            let mut ensemble = Ensemble::single(Scan::from_world_cloud(stem(path), c.cloud));
            if let Some(g) = c.georef {
                ensemble.georef_offset = g;
            }
            Loaded {
                ensemble,
                format: format!("ply {}", c.encoding.name()),
                dropped_nonfinite: c.dropped,
                warnings: Vec::new(),
            }
        }
        InputFormat::Pcd => {
            let bytes = read_file(path)?;
            let c = pcd::read_bytes(path, &bytes, options.strict_nonfinite)?;
            let mut scan = Scan::from_world_cloud(stem(path), c.cloud);
            if let Some(v) = c.viewpoint {
                scan.world_from_scan = v;
                scan.sensor_origin_in_world = Some(v.translation.vector.into());
            }
            let organised = c.height > 1;
            if organised && c.dropped > 0 {
                extra_warning = Some(format!(
                    " (invalid pixels of the organised {} x {} cloud)",
                    c.width, c.height
                ));
            }
            Loaded {
                ensemble: Ensemble::single(scan),
                format: if organised {
                    format!("pcd {} (organised {} x {})", c.data, c.width, c.height)
                } else {
                    format!("pcd {}", c.data)
                },
                dropped_nonfinite: c.dropped,
                warnings: Vec::new(),
            }
        }
        InputFormat::Xyz => {
            let bytes = read_file(path)?;
            let c = xyz::read_bytes(
                path,
                &bytes,
                options.columns.as_deref(),
                options.strict_nonfinite,
            )?;
            Loaded {
                ensemble: Ensemble::single(Scan::from_world_cloud(stem(path), c.cloud)),
                format: format!("xyz ({})", c.layout),
                dropped_nonfinite: c.dropped,
                warnings: Vec::new(),
            }
        }
        InputFormat::Las => {
            let file = std::fs::File::open(path).map_err(|source| IoError::Read {
                path: path.to_path_buf(),
                source,
            })?;
            let len = file
                .metadata()
                .map_err(|source| IoError::Read {
                    path: path.to_path_buf(),
                    source,
                })?
                .len();
            let c = lasio::read_from(
                path,
                std::io::BufReader::new(file),
                len,
                options.strict_nonfinite,
            )?;
            Loaded {
                ensemble: Ensemble::single(Scan::from_world_cloud(stem(path), c.cloud)),
                format: c.format,
                dropped_nonfinite: c.dropped,
                warnings: Vec::new(),
            }
        }
    };
    finish(path, &mut loaded, extra_warning.as_deref())?;
    Ok(loaded)
}

/// Shared post-processing: the non-finite warning, the empty check, the local-origin shift.
fn finish(path: &Path, loaded: &mut Loaded, detail: Option<&str>) -> Result<(), IoError> {
    if loaded.dropped_nonfinite > 0 {
        loaded.warnings.insert(
            0,
            format!(
                "{}: dropped {} points with non-finite (NaN/Inf) coordinates{}",
                path.display(),
                loaded.dropped_nonfinite,
                detail.unwrap_or("")
            ),
        );
    }
    if loaded.ensemble.is_empty() {
        return Err(IoError::EmptyCloud {
            path: path.to_path_buf(),
            detail: if loaded.dropped_nonfinite > 0 {
                format!(
                    " ({} non-finite points were dropped)",
                    loaded.dropped_nonfinite
                )
            } else {
                String::new()
            },
        });
    }
    // Finite coordinates can still span more than an f64 holds (±1e308, a corrupt LAS scale):
    // the local-origin shift would turn them into infinities (found by fuzzing).
    if let Some(b) = loaded.ensemble.bounds() {
        let extent = b.extent();
        if !(extent.x.is_finite() && extent.y.is_finite() && extent.z.is_finite()) {
            return Err(IoError::Corrupt {
                path: path.to_path_buf(),
                offset: 0,
                message: format!(
                    "the coordinates span from ({:e}, {:e}, {:e}) to ({:e}, {:e}, {:e}), more \
                     than a 64-bit float can hold; the file (or its LAS scale/offset) is corrupt",
                    b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z
                ),
            });
        }
    }
    if let Some(off) = shift_to_local_origin(&mut loaded.ensemble) {
        loaded.warnings.push(format!(
            "{}: coordinates exceed {LARGE_COORDINATE} m; shifted to a local origin by \
             ({}, {}, {}) (recorded as georef_offset)",
            path.display(),
            off.x,
            off.y,
            off.z
        ));
    }
    Ok(())
}

/// Coordinates beyond this magnitude (metres) trigger the local-origin shift.
pub const LARGE_COORDINATE: f64 = 1e5;

/// When any coordinate's magnitude exceeds [`LARGE_COORDINATE`], subtract the floored minimum
/// of the bounds from every point, pose and sensor origin, add it to
/// [`Ensemble::georef_offset`] and return it.
pub fn shift_to_local_origin(ensemble: &mut Ensemble) -> Option<Vector3<f64>> {
    use rayon::prelude::*;
    // Largest coordinate magnitude, in parallel (this runs on every read).
    let m = ensemble
        .scans
        .iter()
        .map(|s| {
            s.cloud
                .positions
                .par_iter()
                .map(|p| p.coords.abs().max())
                .reduce(|| 0.0, f64::max)
        })
        .fold(0.0, f64::max);
    if m <= LARGE_COORDINATE {
        return None;
    }
    let b = ensemble.bounds()?;
    let off = b.min.coords.map(f64::floor);
    for s in &mut ensemble.scans {
        for p in &mut s.cloud.positions {
            *p -= off;
        }
        s.world_from_scan = Translation3::from(-off) * s.world_from_scan;
        if let Some(o) = s.sensor_origin_in_world.as_mut() {
            *o -= off;
        }
    }
    ensemble.georef_offset += off;
    Some(off)
}

/// Write a mesh atomically (see the crate doc for the layouts); returns the bytes written.
pub fn write_mesh(path: &Path, mesh: &TriangleMesh, format: MeshFormat) -> Result<u64, IoError> {
    write_mesh_with(path, mesh, format, &WriteOptions::default())
}

/// [`write_mesh`] with options (georeference offset).
pub fn write_mesh_with(
    path: &Path,
    mesh: &TriangleMesh,
    format: MeshFormat,
    options: &WriteOptions,
) -> Result<u64, IoError> {
    ply::check_mesh(path, mesh)?;
    let g = options.georef_offset;
    match format {
        MeshFormat::PlyBinary => atomic_write(path, |w| ply::write_mesh(w, mesh, true, &g)),
        MeshFormat::PlyAscii => atomic_write(path, |w| ply::write_mesh(w, mesh, false, &g)),
        MeshFormat::Obj => atomic_write(path, |w| obj::write_mesh(w, mesh, &g)),
    }
}

/// Write a point cloud atomically as PLY (binary little-endian or ascii): float32 x y z plus
/// `intensity`, `temperature` (float), `red green blue` (uchar) and `nx ny nz` (float) where
/// present. Returns the bytes written.
pub fn write_cloud_ply(path: &Path, cloud: &PointCloud, binary: bool) -> Result<u64, IoError> {
    write_cloud_ply_with(path, cloud, binary, &WriteOptions::default())
}

/// [`write_cloud_ply`] with options (georeference offset).
pub fn write_cloud_ply_with(
    path: &Path,
    cloud: &PointCloud,
    binary: bool,
    options: &WriteOptions,
) -> Result<u64, IoError> {
    ply::check_cloud(path, cloud)?;
    atomic_write(path, |w| {
        ply::write_cloud(w, cloud, binary, &options.georef_offset)
    })
}

/// Read a triangle mesh from a PLY file (ascii or binary; float or double vertices; any
/// integer list types for faces, `vertex_indices` or `vertex_index`). Polygons are
/// fan-triangulated; faces with fewer than 3 vertices are skipped; face `nx ny nz`,
/// `red green blue` and other scalar face properties are kept.
pub fn read_mesh_ply(path: &Path) -> Result<TriangleMesh, IoError> {
    let bytes = read_file(path)?;
    ply::read_mesh_bytes(path, &bytes)
}

#[cfg(test)]
mod tests;
