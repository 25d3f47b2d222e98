//! # mb-io: point-cloud readers and mesh writers
//!
//! Reads point clouds and scan ensembles from the formats robotics and survey people have —
//! PLY, PCD, XYZ/TXT/CSV, LAS/LAZ, raw float32 LiDAR records and 3DTK scan folders — into an
//! [`mb_core::Ensemble`] in one metric, right-handed, z-up world frame, whole or as a stream of
//! bounded chunks, and writes meshes (binary/ascii PLY, OBJ) and clouds (PLY, also chunk by
//! chunk) atomically. Every error names the file and the line, byte offset, point or field.
//!
//! | call | what |
//! | --- | --- |
//! | [`read_input`] | a file or 3DTK folder → [`Loaded`] (ensemble, format name, warnings) |
//! | [`PointStream::open`] | the same input as [`StreamItem`]s: each scan's [`ScanInfo`], then its [`PointChunk`]s |
//! | [`StreamCollector`] | stream items → the [`Loaded`] that [`read_input`] returns |
//! | [`read_inputs`] | several inputs → one [`Loaded`], in one [`LocalFrame`] (the frame a consumer of their streams places chunks in) |
//! | [`detect_format`] | extension, folder layout, then magic bytes → [`InputFormat`] |
//! | [`write_mesh`], [`write_mesh_with`] | [`TriangleMesh`] → PLY (binary default) / OBJ |
//! | [`write_cloud_ply`], [`write_cloud_ply_with`] | [`PointCloud`] → PLY with attributes |
//! | [`write_points_ply`] | N points fed chunk by chunk ([`PlyPointWriter`]) → binary PLY |
//! | [`read_mesh_ply`] | peer meshes (PCL, VTK, Open3D PLYs) → [`TriangleMesh`] |
//! | [`atomic_write`] | temp file + fsync + rename, for any output (CSV, PNG, reports) |
//! | [`dtk`] | the 3DTK uos ↔ metric conversions and pose maths |
//!
//! ## Formats and conventions
//!
//! | format | detected by | encodings | attributes |
//! | --- | --- | --- | --- |
//! | PLY | `.ply`, `ply` magic | ascii, binary little / big endian | intensity, temperature, colour, normals |
//! | PCD | `.pcd`, PCD header | ascii, binary, binary_compressed | intensity, temperature, packed rgb(a), normals |
//! | XYZ / TXT / CSV / PTS | `.xyz .txt .csv .pts .asc` | text | by header line or column spec |
//! | LAS / LAZ | `.las .laz`, `LASF` | LAS 1.0–1.4, LAZ | intensity, colour |
//! | raw float32 records | `.bin`, `.pcd.bin` without a PLY/PCD/LAS header | little-endian float32 | by the column spec (required) |
//! | 3DTK | a folder of `scanNNN.3d`, `.3d` | uos, uosr, uos_rgb, uos_rrgbt | reflectance (or temperature), colour, temperature |
//!
//! - **PLY**: x y z of any scalar type; keeps `intensity` (also `scalar_intensity`,
//!   `reflectance`), `temperature`, `red green blue` (uchar; float channels are taken as 0..1,
//!   ushort as 0..65535), `nx ny nz`; skips every other property, lists included, and every
//!   other element. A `comment georef_offset X Y Z` sets [`mb_core::Ensemble::georef_offset`].
//!   Faces are read only by [`read_mesh_ply`] (polygons are fan-triangulated; `nx ny nz`,
//!   `red green blue` and other scalar face properties are kept).
//! - **PCD** v0.7 (LZF via the `lzf` crate): FIELDS/SIZE/TYPE/COUNT with any extra fields;
//!   packed `rgb`/`rgba`; organised clouds (HEIGHT > 1) have their NaN pixels dropped and
//!   counted — always, since in an organised cloud they mean "no return", not bad data.
//!   `VIEWPOINT` becomes the scan's `world_from_scan` and sensor origin; as in PCL the points
//!   are taken as stored (already in the dataset frame), the viewpoint does not move them.
//! - **XYZ / TXT / CSV / PTS**: whitespace or comma separated, `#` comments, an optional header
//!   line of names, or a column spec ([`ReadOptions::columns`], e.g. `x,y,z,intensity,_,temperature`,
//!   `_` skips, `ring` is read and discarded). Without either, 3 fields are xyz, 4
//!   xyz+intensity, 6 xyz+rgb, 7 xyz+i+rgb. Text colours are 0..255.
//! - **LAS / LAZ** through the `las` crate (scale/offset applied by it), decoded in batches of
//!   65,536 points on a worker thread of the reader's own; intensity; colour 16 → 8 bits,
//!   unless every colour value of the first batch is in 1..=255 (a writer that put 8-bit values
//!   in the 16-bit fields): then the values are kept, and later values above 255 saturate.
//! - **Raw float32 records** (KITTI `.bin`: `x,y,z,intensity`; nuScenes `.pcd.bin`:
//!   `x,y,z,intensity,ring`; SUN RGB-D: `x,y,z,r,g,b`): no header, so the layout comes from
//!   [`ReadOptions::columns`] in the XYZ spelling, 4 bytes per field; `r g b` are 0–1 floats
//!   (× 255, rounded, clamped, like PLY float colour), `ring` and `_` are discarded, any other
//!   name is refused. The file size must be a whole number of records. There is no sensor
//!   position in the file: [`ReadOptions::sensor_origin`] says where it was (the origin, for
//!   KITTI sweeps and depth-camera frames).
//! - **3DTK** folders of `scanNNN.3d` (the variant by the column count of the first data line;
//!   the old `W x H` first line), `scanNNN.pose` or `scanNNN.frames` (last line wins over
//!   `.pose`), scan ranges via [`ReadOptions::start`]/[`ReadOptions::end`]; centimetres,
//!   left-handed, y up converted by `x = z/100, y = -x/100, z = y/100` and the pose conjugated
//!   by that axis change (see [`dtk`]). Points are returned in the world frame,
//!   `sensor_origin_in_world` is the translation of `world_from_scan`.
//!
//! Every reader drops NaN/Inf points, counts them in [`Loaded::dropped_nonfinite`] and adds
//! one warning; [`ReadOptions::strict_nonfinite`] makes them an error naming the line, vertex,
//! point or record. An empty result is an error. When a coordinate of the first point exceeds
//! 100 km in magnitude (UTM-scale LAS, georeferenced PLY), all points are shifted by that point
//! floored, and the shift is recorded in [`mb_core::Ensemble::georef_offset`] (and in the
//! warnings); deciding by the first point lets a stream apply the same shift chunk by chunk
//! ([`local_origin_for`]).
//!
//! Writers: binary PLY stores float32 world coordinates, a `comment georef_offset X Y Z` when
//! the offset is non-zero, `uchar`/`int` face lists (`uint` beyond 2³¹ vertices), per-face
//! `nx ny nz` float when [`TriangleMesh::face_normals`] is set, `red green blue` uchar when
//! [`TriangleMesh::face_colors`] is set, and one float face property per [`mb_core::FaceScalar`].
//! OBJ stores f64 positions in shortest round-trip form, one `vn` per face (given or computed
//! from the winding) and `f a//n b//n c//n`; OBJ carries no per-face colour or scalars.
//! [`write_points_ply`] writes `float` or `double` x y z and an optional `float intensity`,
//! the count declared up front, the points as they come.
//!
//! ## Streaming
//! [`PointStream::open`] reads and checks the header (a claimed size the file cannot hold is
//! refused there, before anything is allocated) and the stream then yields, scan by scan, a
//! [`StreamItem::Scan`] — name, `world_from_scan`, sensor origin, attributes, declared count —
//! and that scan's [`StreamItem::Chunk`]s: owned, `Send` clouds of at most the chunk size in
//! points (every chunk but the last of a scan holds exactly that many; [`DEFAULT_CHUNK_POINTS`]
//! = 2²⁰). [`read_input`] is this stream collected ([`PointStream::read_all`]), so both give
//! the same points bit for bit; only the local-origin shift, which needs every point, is left
//! to the collector. After damage the stream delivers the points before it, then the error the
//! whole-file read reports. [`PointStream::progress`] counts bytes read out of the input's size
//! for a progress bar on another thread. The stream itself is `Send`: open it, move it to a
//! reader thread, send the chunks to an ingest thread.
//!
//! Memory beyond the chunk being filled: one 8 MiB block of the file (text: plus the points it
//! parses to), for every format but two. A PCD `binary_compressed` body is one LZF block of
//! column-major data, so no point is complete before all of it is decompressed: its reader
//! holds the decompressed body (POINTS × record size; the compressed bytes only while
//! decompressing). LAS/LAZ holds at most three 65,536-point batches (being decoded, in the
//! channel, being handed out).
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
//! Measured with `target/release/examples/profile_read <input> 2 <runs> whole|stream` under
//! `/usr/bin/time -v` on the 2-core shared VM (load average 10–11 from other builds while
//! measuring, so wall rates are a fraction of the idle machine's): a 5·10⁷-point binary PLY
//! (x y z float + intensity, 800 MB, written by `examples/make_points_ply`) streams at
//! **10.6 M points/s wall, 1.5 s of CPU, 46 MB peak RSS**, read whole at 7.5 M points/s,
//! 2.2 s of CPU, 1.35 GB (medians of 3). `cargo bench -p mb-io --bench read` has the 1 M-vertex
//! PLY and a 1.2 M-point 3DTK scan, whole and streamed (figures in `benches/README.md`).
//!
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
//!
//! Streaming, here in chunks of 2 points, on a reader thread:
//! ```
//! use mb_io::{read_input, PointStream, ReadOptions, StreamCollector, StreamItem};
//!
//! let dir = tempfile::tempdir().unwrap();
//! let path = dir.path().join("sweep.xyz");
//! std::fs::write(&path, "0 0 0 1\n1 0 0 2\nnan 0 0 3\n0 1 0 4\n0 0 1 5\n").unwrap();
//! let stream = PointStream::open(&path, &ReadOptions::default(), 2).unwrap();
//! let progress = stream.progress();
//! let reader = std::thread::spawn(move || stream.collect::<Result<Vec<_>, _>>());
//! let items = reader.join().unwrap().unwrap();
//! let StreamItem::Scan(info) = &items[0] else { panic!("the scan header comes first") };
//! assert_eq!((info.name.as_str(), info.format.as_str()), ("sweep", "xyz (x,y,z,intensity)"));
//! let sizes: Vec<usize> = items[1..]
//!     .iter()
//!     .map(|i| match i { StreamItem::Chunk(c) => c.cloud.len(), _ => 0 })
//!     .collect();
//! assert_eq!(sizes, [2, 2]);
//! assert_eq!(progress.bytes_consumed(), progress.bytes_total());
//! // Collected, the items are exactly the whole-file read.
//! let mut collector = StreamCollector::new(&path, mb_io::InputFormat::Xyz);
//! items.into_iter().for_each(|i| collector.push(i));
//! assert_eq!(collector.finish().unwrap(), read_input(&path, &ReadOptions::default()).unwrap());
//! ```

use std::path::Path;

use mb_core::{PointCloud, TriangleMesh};
use nalgebra::Vector3;

// The modules' layers, lowest first, are `layers.txt` (checked by `tests/layers.rs`): the
// byte source and chunk types, then the text tables, then one folder per format, then the
// dispatch (detect, stream, collect, ensemble).
mod atomic;
mod bytes;
mod chunk;
mod collect;
mod detect;
pub mod dtk;
mod ensemble;
mod error;
mod las;
mod local_origin;
mod num;
mod obj;
mod options;
mod pcd;
mod ply;
mod raw;
mod stream;
mod table;
mod xyz;

pub use atomic::atomic_write;
pub use chunk::{PointChunk, Progress, ScanInfo, StreamItem, DEFAULT_CHUNK_POINTS};
pub use collect::{Loaded, StreamCollector};
pub use detect::detect_format;
pub use ensemble::read_inputs;
pub use error::IoError;
pub use local_origin::{
    local_origin_for, shift_to_local_origin, shift_warning, LocalFrame, LARGE_COORDINATE,
};
pub use options::{InputFormat, ReadOptions};
pub use ply::points_writer::{write_points_ply, PlyCoordinate, PlyPointWriter, PlyPointsLayout};
pub use stream::PointStream;

use bytes::{ByteSource, BLOCK_BYTES};

/// Read a file or a 3DTK folder into an ensemble in metric, right-handed, z-up world
/// coordinates: [`PointStream::open`] collected by [`PointStream::read_all`]. See the crate doc
/// for the formats; errors name the file and location.
pub fn read_input(path: &Path, options: &ReadOptions) -> Result<Loaded, IoError> {
    PointStream::open(path, options, DEFAULT_CHUNK_POINTS)?.read_all()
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
        match detect::extension(path).as_deref() {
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
    /// non-zero; pass [`mb_core::Ensemble::georef_offset`] so georeferenced coordinates can be
    /// restored.
    pub georef_offset: Vector3<f64>,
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
    ply::write::check_mesh(path, mesh)?;
    let g = options.georef_offset;
    match format {
        MeshFormat::PlyBinary => atomic_write(path, |w| ply::write::write_mesh(w, mesh, true, &g)),
        MeshFormat::PlyAscii => atomic_write(path, |w| ply::write::write_mesh(w, mesh, false, &g)),
        MeshFormat::Obj => atomic_write(path, |w| obj::write::write_mesh(w, mesh, &g)),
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
    ply::write::check_cloud(path, cloud)?;
    atomic_write(path, |w| {
        ply::write::write_cloud(w, cloud, binary, &options.georef_offset)
    })
}

/// Read a triangle mesh from a PLY file (ascii or binary; float or double vertices; any
/// integer list types for faces, `vertex_indices` or `vertex_index`). Polygons are
/// fan-triangulated; faces with fewer than 3 vertices are skipped; face `nx ny nz`,
/// `red green blue` and other scalar face properties are kept.
pub fn read_mesh_ply(path: &Path) -> Result<TriangleMesh, IoError> {
    let read_err = |source| IoError::Read {
        path: path.to_path_buf(),
        source,
    };
    let file = std::fs::File::open(path).map_err(read_err)?;
    let len = file.metadata().map_err(read_err)?.len();
    ply::mesh::read_mesh(ByteSource::new(path, Box::new(file), len, BLOCK_BYTES))
}

#[cfg(test)]
mod tests;
