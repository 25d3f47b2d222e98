//! `meshbench map mesh`: mesh a map file, whole or one tile.

use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::{bail, Result};
use mb_core::nalgebra::Vector3;
use mb_core::{MesherSettings, PhaseTimings};
use mb_voxel_planes::mesher::params_from_settings;
use mb_voxel_planes::{TileId, Tiling};

use meshbench::pools::pool;

/// What `map mesh` was given.
pub struct MeshArgs {
    /// The map file.
    pub map: PathBuf,
    /// The output mesh.
    pub output: PathBuf,
    /// The tile and the tile edge in blocks, or the whole map.
    pub tile: Option<([i32; 3], u32)>,
    /// The offset recorded in the mesh.
    pub georef_offset: Option<[f64; 3]>,
    /// ASCII PLY.
    pub ascii: bool,
    /// Thread count.
    pub threads: Option<usize>,
    /// The voxel-planes parameters given.
    pub params: BTreeMap<String, String>,
}

/// Mesh the map (or one tile) with the voxel-planes parameters and write it like `mesh`.
pub fn run(a: MeshArgs) -> Result<()> {
    let format = match a
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("ply") if a.ascii => mb_io::MeshFormat::PlyAscii,
        Some("ply") => mb_io::MeshFormat::PlyBinary,
        Some("obj") => mb_io::MeshFormat::Obj,
        _ => bail!("{}: output must end in .ply or .obj", a.output.display()),
    };
    let map = super::load(&a.map)?;
    let settings = MesherSettings {
        voxel_size: map.voxel_size(),
        values: a.params,
    };
    let (_, params) = params_from_settings(&settings)?;
    let pool = pool(a.threads)?;
    let mesh = match a.tile {
        None => pool.install(|| {
            map.triangle_mesh_timed(&params, &mut PhaseTimings::default())
                .0
        }),
        Some(([i, j, k], tile_blocks)) => {
            let Some(tiling) = Tiling::new(tile_blocks) else {
                bail!("--tile-blocks must lie in 1..=1048576, not {tile_blocks}");
            };
            let polys = pool.install(|| map.mesh_tile(tiling, TileId::new(i, j, k), &params))?;
            pool.install(|| polys.to_triangle_mesh())
        }
    };
    let georef_offset = a.georef_offset.map_or_else(Vector3::zeros, Vector3::from);
    let bytes = mb_io::write_mesh_with(
        &a.output,
        &mesh,
        format,
        &mb_io::WriteOptions { georef_offset },
    )?;
    eprintln!(
        "{} vertices, {} triangles; wrote {} ({bytes} bytes)",
        mesh.vertex_count(),
        mesh.triangle_count(),
        a.output.display()
    );
    Ok(())
}
