//! The meshbench harness as a library: the mesher registry, the paper's claims and the peers
//! (PCL, VTK, Open3D) beside it,
//! command-line pieces, the shared environment (paths, thread pools, interruption) and the
//! evaluation (`meshbench eval`). The binary in `main.rs` is a thin shell over it; integration
//! tests use the registry to run every mesher.

pub mod alloc;
pub mod claims;
pub mod commands;
pub mod compact_out;
pub mod eval;
pub mod guard;
pub mod interrupt;
pub mod mesh_file;
pub mod out_lock;
pub mod params;
pub mod paths;
pub mod peers;
pub mod pools;
pub mod registry;
pub mod stream_mesh;
pub mod view;

use clap::{Args, ValueEnum};

/// Options for reading inputs.
#[derive(Args, Debug, Clone, Default)]
pub struct ReadArgs {
    /// Force the input format instead of detecting it
    #[arg(long, value_enum)]
    pub format: Option<FormatArg>,
    /// Column spec for text inputs and the record layout of raw float32 files,
    /// e.g. x,y,z,intensity (`_` skips a column, `ring` is read and discarded)
    #[arg(long)]
    pub columns: Option<String>,
    /// 3DTK: first scan index to read
    #[arg(long)]
    pub start: Option<usize>,
    /// 3DTK: last scan index to read (inclusive)
    #[arg(long)]
    pub end: Option<usize>,
    /// Treat NaN/Inf points as an error instead of dropping them
    #[arg(long)]
    pub strict_nonfinite: bool,
    /// 3DTK uosr: the fourth column is temperature, not reflectance
    #[arg(long)]
    pub reflectance_is_temperature: bool,
    /// Where the sensor was, in the file's frame, for a single-scan file without one
    /// (e.g. 0,0,0 for a KITTI sweep or a depth-camera frame)
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_point)]
    pub sensor_origin: Option<[f64; 3]>,
}

/// Parse `X,Y,Z` (three finite numbers), as the command line's point options take them.
pub fn parse_point(s: &str) -> Result<[f64; 3], String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|t| t.trim().parse::<f64>().map_err(|e| format!("'{t}': {e}")))
        .collect::<Result<_, _>>()?;
    match v.as_slice() {
        [x, y, z] if v.iter().all(|c| c.is_finite()) => Ok([*x, *y, *z]),
        _ => Err(format!("expected three finite numbers X,Y,Z, found '{s}'")),
    }
}

/// Input formats that can be forced.
#[derive(ValueEnum, Debug, Clone, Copy)]
pub enum FormatArg {
    /// Stanford PLY
    Ply,
    /// PCL PCD
    Pcd,
    /// Text columns (XYZ, TXT, CSV)
    Xyz,
    /// LAS / LAZ
    Las,
    /// Headerless float32 records (KITTI .bin, nuScenes .pcd.bin, SUN RGB-D); needs --columns
    Raw,
    /// 3DTK scan folder
    #[value(name = "3dtk")]
    Dtk,
}

impl ReadArgs {
    /// As mb-io options.
    pub fn options(&self) -> mb_io::ReadOptions {
        mb_io::ReadOptions {
            format: self.format.map(|f| match f {
                FormatArg::Ply => mb_io::InputFormat::Ply,
                FormatArg::Pcd => mb_io::InputFormat::Pcd,
                FormatArg::Xyz => mb_io::InputFormat::Xyz,
                FormatArg::Las => mb_io::InputFormat::Las,
                FormatArg::Raw => mb_io::InputFormat::Raw,
                FormatArg::Dtk => mb_io::InputFormat::Dtk,
            }),
            columns: self.columns.clone(),
            start: self.start,
            end: self.end,
            strict_nonfinite: self.strict_nonfinite,
            reflectance_is_temperature: self.reflectance_is_temperature,
            sensor_origin: self
                .sensor_origin
                .map(|[x, y, z]| mb_core::nalgebra::Point3::new(x, y, z)),
        }
    }
}
