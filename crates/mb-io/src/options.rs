//! What a read is asked to do: the input formats and the read options.

use nalgebra::Point3;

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
    /// Headerless little-endian float32 records (KITTI `.bin`, nuScenes `.pcd.bin`, SUN RGB-D),
    /// laid out by [`ReadOptions::columns`].
    Raw,
    /// A 3DTK scan folder (uos family), or one `scanNNN.3d` file with its pose.
    Dtk,
}

impl InputFormat {
    /// Parse a format name as a user would type it: `ply`, `pcd`, `xyz` (also `txt`, `csv`,
    /// `pts`), `las` (also `laz`), `raw` (also `bin`), `3dtk` (also `dtk`, `uos`).
    pub fn from_name(name: &str) -> Option<InputFormat> {
        Some(match name.trim().to_ascii_lowercase().as_str() {
            "ply" => InputFormat::Ply,
            "pcd" => InputFormat::Pcd,
            "xyz" | "txt" | "csv" | "pts" | "asc" => InputFormat::Xyz,
            "las" | "laz" => InputFormat::Las,
            "raw" | "bin" => InputFormat::Raw,
            "3dtk" | "dtk" | "uos" | "3d" => InputFormat::Dtk,
            _ => return None,
        })
    }

    /// Short lower-case name (`ply`, `pcd`, `xyz`, `las`, `raw`, `3dtk`).
    pub fn name(self) -> &'static str {
        match self {
            InputFormat::Ply => "ply",
            InputFormat::Pcd => "pcd",
            InputFormat::Xyz => "xyz",
            InputFormat::Las => "las",
            InputFormat::Raw => "raw",
            InputFormat::Dtk => "3dtk",
        }
    }
}

impl std::fmt::Display for InputFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Options for [`crate::read_input`] and [`crate::PointStream::open`].
#[derive(Debug, Clone, Default)]
pub struct ReadOptions {
    /// Force a format instead of detecting it.
    pub format: Option<InputFormat>,
    /// Column spec for text formats, e.g. `"x,y,z,intensity,_,temperature"` (`_` skips), and
    /// the record layout of raw float32 files (required there), e.g. `"x,y,z,intensity"`.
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
    /// Where the sensor was, in the file's own (world) frame, for a single-scan file: KITTI
    /// `.bin` sweeps and depth-camera frames have the sensor at the origin, so pass
    /// `Point3::origin()`. It becomes the scan's `sensor_origin_in_world` (replacing a PCD
    /// `VIEWPOINT` translation; the points are not moved). Refused for 3DTK input, whose pose
    /// files give each scan's origin.
    pub sensor_origin: Option<Point3<f64>>,
}
