//! A binary PLY point writer fed chunk by chunk: the point count is written in the header up
//! front, the points follow as they come, so a simulator can write 10⁸ points without holding
//! them. The file goes through the atomic writer: it appears only when every declared point
//! was written.

use std::io::{Error, ErrorKind, Write};
use std::path::Path;

use nalgebra::{Point3, Vector3};

use super::write::header_start;
use crate::atomic::atomic_write;
use crate::error::IoError;

/// The type of the x, y, z properties.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlyCoordinate {
    /// `float` (4 bytes; 0.5 mm resolution at 5 km from the origin).
    #[default]
    Float32,
    /// `double` (8 bytes; exact for the f64 positions).
    Float64,
}

/// What [`write_points_ply`] writes: `count` vertices with x y z of one type and an optional
/// float `intensity`, binary little-endian.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PlyPointsLayout {
    /// Number of points, declared in the header; exactly this many must be written.
    pub count: u64,
    /// Type of x, y, z.
    pub coordinates: PlyCoordinate,
    /// Write a float `intensity` property.
    pub intensity: bool,
    /// Written as `comment georef_offset X Y Z` when non-zero.
    pub georef_offset: Vector3<f64>,
}

/// Receives the points of [`write_points_ply`], chunk by chunk.
pub struct PlyPointWriter<'a> {
    out: &'a mut mb_atomic::AtomicWriter,
    layout: PlyPointsLayout,
    written: u64,
    /// The encoded chunk.
    record: Vec<u8>,
}

fn invalid(message: String) -> Error {
    Error::new(ErrorKind::InvalidInput, message)
}

impl PlyPointWriter<'_> {
    /// Append points with their intensities (`Some` exactly when the layout has intensity,
    /// as long as `positions`). Refuses a non-finite position and more points than declared.
    pub fn write_chunk(
        &mut self,
        positions: &[Point3<f64>],
        intensity: Option<&[f32]>,
    ) -> std::io::Result<()> {
        match (self.layout.intensity, intensity) {
            (true, Some(v)) if v.len() == positions.len() => {}
            (true, Some(v)) => {
                return Err(invalid(format!(
                    "{} intensities for {} positions",
                    v.len(),
                    positions.len()
                )))
            }
            (true, None) => {
                return Err(invalid(
                    "the layout has intensity but none was given".into(),
                ))
            }
            (false, Some(_)) => {
                return Err(invalid("intensity given but the layout has none".into()))
            }
            (false, None) => {}
        }
        let after = self.written + positions.len() as u64;
        if after > self.layout.count {
            return Err(invalid(format!(
                "{after} points written but the header declares {}",
                self.layout.count
            )));
        }
        // One buffer per chunk, written at once.
        self.record.clear();
        for (k, p) in positions.iter().enumerate() {
            if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
                return Err(invalid(format!(
                    "point {} is not finite",
                    self.written + k as u64
                )));
            }
            match self.layout.coordinates {
                PlyCoordinate::Float32 => {
                    for c in [p.x, p.y, p.z] {
                        self.record.extend_from_slice(&(c as f32).to_le_bytes());
                    }
                }
                PlyCoordinate::Float64 => {
                    for c in [p.x, p.y, p.z] {
                        self.record.extend_from_slice(&c.to_le_bytes());
                    }
                }
            }
            if let Some(v) = intensity {
                self.record.extend_from_slice(&v[k].to_le_bytes());
            }
        }
        self.out.write_all(&self.record)?;
        self.written = after;
        Ok(())
    }

    /// Points written so far.
    pub fn written(&self) -> u64 {
        self.written
    }
}

/// Write a binary little-endian PLY of `layout.count` points atomically, the points supplied
/// by `fill` through [`PlyPointWriter::write_chunk`]. Returns the bytes written. When `fill`
/// fails or writes a different number of points than declared, nothing is left at `path`.
///
/// ```
/// use mb_io::{write_points_ply, PlyCoordinate, PlyPointsLayout, read_input, ReadOptions};
/// use mb_core::nalgebra::Point3;
///
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("sim.ply");
/// let layout = PlyPointsLayout { count: 1000, coordinates: PlyCoordinate::Float64, ..Default::default() };
/// write_points_ply(&path, &layout, |w| {
///     for chunk in 0..10 {
///         let pts: Vec<Point3<f64>> =
///             (0..100).map(|i| Point3::new(chunk as f64, i as f64, 0.5)).collect();
///         w.write_chunk(&pts, None)?;
///     }
///     Ok(())
/// })
/// .unwrap();
/// let cloud = &read_input(&path, &ReadOptions::default()).unwrap().ensemble.scans[0].cloud;
/// assert_eq!(cloud.len(), 1000);
/// assert_eq!(cloud.positions[999], Point3::new(9.0, 99.0, 0.5));
/// ```
pub fn write_points_ply<F>(path: &Path, layout: &PlyPointsLayout, fill: F) -> Result<u64, IoError>
where
    F: FnOnce(&mut PlyPointWriter<'_>) -> std::io::Result<()>,
{
    atomic_write(path, |w| {
        let ty = match layout.coordinates {
            PlyCoordinate::Float32 => "float",
            PlyCoordinate::Float64 => "double",
        };
        let mut hdr = header_start(true, &layout.georef_offset);
        hdr += &format!(
            "element vertex {}\nproperty {ty} x\nproperty {ty} y\nproperty {ty} z\n",
            layout.count
        );
        if layout.intensity {
            hdr += "property float intensity\n";
        }
        hdr += "end_header\n";
        w.write_all(hdr.as_bytes())?;
        let mut writer = PlyPointWriter {
            out: w,
            layout: layout.clone(),
            written: 0,
            record: Vec::new(),
        };
        fill(&mut writer)?;
        if writer.written != layout.count {
            return Err(invalid(format!(
                "{} points written but the header declares {}",
                writer.written, layout.count
            )));
        }
        Ok(())
    })
}
