//! Mesh files by extension: `.ply` and `.obj` through mb-io, `.glb` through mb-gltf (the
//! dispatch lives here so mb-io needs no glTF dependency).

use std::io::{BufRead, BufReader, Read};
use std::path::Path;

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use mb_core::TriangleMesh;
use nalgebra::Vector3;

/// A mesh file format, from the file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFile {
    /// PLY (binary unless asked for ASCII).
    Ply,
    /// Wavefront OBJ (written only).
    Obj,
    /// glTF binary.
    Glb,
}

impl MeshFile {
    /// The format of `path` by its extension (case-insensitive).
    pub fn of(path: &Path) -> Result<MeshFile> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("ply") => Ok(MeshFile::Ply),
            Some("obj") => Ok(MeshFile::Obj),
            Some("glb") => Ok(MeshFile::Glb),
            _ => bail!(
                "{}: a mesh file must end in .ply, .obj or .glb",
                path.display()
            ),
        }
    }
}

/// `COLOR_0` of a GLB (`--glb-color`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum GlbColorArg {
    /// The mesh's face colours, exact (flat)
    #[default]
    Faces,
    /// Face colours averaged per vertex (smooth, fewer vertices)
    Smooth,
    /// The face scalar named by --glb-color-by through viridis
    Scalar,
    /// No colour
    None,
}

/// `NORMAL` of a GLB (`--glb-normals`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum GlbNormalsArg {
    /// The mesh's face normals (flat shading)
    #[default]
    Faces,
    /// Area-weighted vertex normals (smooth shading, fewer vertices)
    Smooth,
    /// No normals
    None,
}

/// How a GLB's arrays are coded (`--glb-compression`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum GlbCompressionArg {
    /// Plain arrays: every glTF reader opens the file
    #[default]
    None,
    /// EXT_meshopt_compression, lossless: 35-60 % of the bytes; three.js (MeshoptDecoder), gltfpack and Blender read it, Open3D does not
    Meshopt,
}

/// How a mesh file is written.
#[derive(Args, Debug, Clone, Default)]
pub struct MeshWriteArgs {
    /// Write ASCII PLY instead of binary
    #[arg(long)]
    pub ascii: bool,
    /// GLB: where the vertex colours come from
    #[arg(long, value_enum, default_value_t)]
    pub glb_color: GlbColorArg,
    /// GLB: the face scalar coloured through viridis (implies --glb-color scalar), e.g. planarity
    #[arg(long, value_name = "SCALAR")]
    pub glb_color_by: Option<String>,
    /// GLB: where the normals come from
    #[arg(long, value_enum, default_value_t)]
    pub glb_normals: GlbNormalsArg,
    /// GLB: how the arrays are coded
    #[arg(long, value_enum, default_value_t)]
    pub glb_compression: GlbCompressionArg,
}

impl MeshWriteArgs {
    /// The GLB writer's options for a mesh whose georeference offset is `georef_offset`.
    pub fn glb_options(&self, georef_offset: Vector3<f64>) -> Result<mb_gltf::GlbOptions> {
        use mb_gltf::{Normals, ScalarColors, VertexColors};
        let colors = match (self.glb_color, &self.glb_color_by) {
            (GlbColorArg::Scalar | GlbColorArg::Faces, Some(name)) => {
                VertexColors::Scalar(ScalarColors {
                    name: name.clone(),
                    range: None,
                    colormap: viridis,
                })
            }
            (GlbColorArg::Scalar, None) => bail!("--glb-color scalar needs --glb-color-by NAME"),
            (_, Some(_)) => bail!("--glb-color-by goes with --glb-color scalar"),
            (GlbColorArg::Faces, None) => VertexColors::Faces,
            (GlbColorArg::Smooth, None) => VertexColors::SmoothFaces,
            (GlbColorArg::None, None) => VertexColors::Off,
        };
        let normals = match self.glb_normals {
            GlbNormalsArg::Faces => Normals::Faces,
            GlbNormalsArg::Smooth => Normals::Smooth,
            GlbNormalsArg::None => Normals::Off,
        };
        let compression = match self.glb_compression {
            GlbCompressionArg::None => mb_gltf::GlbCompression::None,
            GlbCompressionArg::Meshopt => mb_gltf::GlbCompression::Meshopt,
        };
        Ok(mb_gltf::GlbOptions {
            georef_offset,
            normals,
            colors,
            compression,
            ..mb_gltf::GlbOptions::default()
        })
    }
}

fn viridis(t: f64) -> mb_core::Rgb {
    mb_eval::render::Colormap::Viridis.map(t)
}

/// Write `mesh` (in a frame `georef_offset` away from the georeferenced one) to `path` in
/// the format of its extension, atomically; returns the bytes written.
pub fn write_mesh_file(
    path: &Path,
    mesh: &TriangleMesh,
    georef_offset: Vector3<f64>,
    args: &MeshWriteArgs,
) -> Result<u64> {
    let format = MeshFile::of(path)?;
    if args.ascii && format != MeshFile::Ply {
        bail!("--ascii applies to PLY output only");
    }
    let io = |format| -> Result<u64> {
        Ok(mb_io::write_mesh_with(
            path,
            mesh,
            format,
            &mb_io::WriteOptions { georef_offset },
        )?)
    };
    match format {
        MeshFile::Ply if args.ascii => io(mb_io::MeshFormat::PlyAscii),
        MeshFile::Ply => io(mb_io::MeshFormat::PlyBinary),
        MeshFile::Obj => io(mb_io::MeshFormat::Obj),
        MeshFile::Glb => Ok(mb_gltf::write_glb(
            path,
            mesh,
            &args.glb_options(georef_offset)?,
        )?),
    }
}

/// A mesh read from a file, with its georeference offset.
#[derive(Debug, Clone)]
pub struct ReadMesh {
    /// The mesh, near the origin when the file was georeferenced.
    pub mesh: TriangleMesh,
    /// Added to the vertices gives the georeferenced coordinates.
    pub georef_offset: Vector3<f64>,
}

/// Read a PLY or GLB mesh. A PLY's `comment georef_offset X Y Z` is kept; a GLB's vertices
/// come back in world coordinates and are shifted to a local origin (recorded as the offset)
/// when they are large, as the point readers do.
pub fn read_mesh_file(path: &Path) -> Result<ReadMesh> {
    if crate::compact_out::is_compact_map(path) {
        // The compact voxel-planes map, decoded with the mesher's own cut.
        let bytes =
            std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
        let map = mb_voxel_planes::compact::CompactMap::from_bytes(&bytes)
            .with_context(|| path.display().to_string())?;
        let [x, y, z] = map.georef_offset;
        return Ok(ReadMesh {
            mesh: map.to_triangle_mesh(),
            georef_offset: Vector3::new(x, y, z),
        });
    }
    match MeshFile::of(path)? {
        MeshFile::Ply => Ok(ReadMesh {
            mesh: mb_io::read_mesh_ply(path)?,
            georef_offset: ply_georef_offset(path)?,
        }),
        MeshFile::Glb => {
            let mut mesh = mb_gltf::read_glb(path)?;
            let shift = mesh
                .vertices
                .first()
                .and_then(mb_io::local_origin_for)
                .unwrap_or_else(Vector3::zeros);
            for v in &mut mesh.vertices {
                *v -= shift;
            }
            Ok(ReadMesh {
                mesh,
                georef_offset: shift,
            })
        }
        MeshFile::Obj => bail!(
            "{}: OBJ meshes are written, not read; convert from PLY or GLB",
            path.display()
        ),
    }
}

/// The `comment georef_offset X Y Z` line of a PLY header (zero when absent). Only the
/// header is read, at most 1 MiB of it.
fn ply_georef_offset(path: &Path) -> Result<Vector3<f64>> {
    let file = std::fs::File::open(path).with_context(|| format!("{}", path.display()))?;
    let mut header = BufReader::new(file.take(1 << 20));
    let mut line = Vec::new();
    let mut number = 0;
    loop {
        line.clear();
        number += 1;
        if header
            .read_until(b'\n', &mut line)
            .with_context(|| format!("{}", path.display()))?
            == 0
        {
            return Ok(Vector3::zeros());
        }
        let text = String::from_utf8_lossy(&line);
        let words: Vec<&str> = text.split_whitespace().collect();
        match words.as_slice() {
            ["end_header"] => return Ok(Vector3::zeros()),
            ["comment", "georef_offset", x, y, z] => {
                let parse = |s: &str| s.parse::<f64>().ok().filter(|v| v.is_finite());
                let (Some(x), Some(y), Some(z)) = (parse(x), parse(y), parse(z)) else {
                    bail!(
                        "{}: header line {number}: georef_offset needs three finite numbers",
                        path.display()
                    );
                };
                return Ok(Vector3::new(x, y, z));
            }
            _ => {}
        }
    }
}
