//! `meshbench map`: voxel-planes maps built, merged and meshed apart, for schedulers without
//! Python (Slurm arrays, GNU parallel).
//!
//! `map build FILES -s S -o part.map` streams inputs into a map (the readers of `mesh`);
//! `map merge PARTS -o all.map` adds maps (exact sums: any split of the inputs, any order of
//! merges gives the same map); `map mesh all.map -o out.ply` meshes it — whole, the same bytes
//! as `meshbench mesh` of every input, or one tile (`--tile I,J,K --tile-blocks N`: the
//! whole mesh's polygons in that tile); `map tiles all.map --tile-blocks N` lists the tiles as
//! JSON. Every output is written atomically.

mod build;
mod merge;
mod mesh;
mod tiles;

use std::path::PathBuf;

use anyhow::Result;
use clap::Subcommand;

use meshbench::ReadArgs;

/// The `map` actions.
#[derive(Subcommand, Debug)]
pub enum MapAction {
    /// Stream inputs into a voxel-planes map file (no mesh)
    Build {
        /// Point-cloud files or 3DTK scan folders, read in order
        #[arg(required = true, num_args = 1..)]
        inputs: Vec<PathBuf>,
        /// Output map file
        #[arg(short, long)]
        output: PathBuf,
        /// Voxel size in metres
        #[arg(short = 's', long)]
        voxel_size: f64,
        /// The local origin subtracted from every point (default: the first point's, floored,
        /// when a coordinate exceeds 100 km, as `mesh` decides it; give the same to every part)
        #[arg(long, value_name = "X,Y,Z", value_parser = meshbench::parse_point)]
        local_origin: Option<[f64; 3]>,
        /// Worker threads (default: all cores)
        #[arg(long)]
        threads: Option<usize>,
        #[command(flatten)]
        read: ReadArgs,
    },
    /// Merge map files of the same voxel size into one
    Merge {
        /// Map files
        #[arg(required = true, num_args = 1..)]
        parts: Vec<PathBuf>,
        /// Output map file
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Mesh a map file, whole or one tile (voxel-planes parameters as for `mesh`)
    Mesh {
        /// Map file
        map: PathBuf,
        /// Output mesh: .ply (binary unless --ascii) or .obj
        #[arg(short, long)]
        output: PathBuf,
        /// Mesh only this tile (its index I,J,K; see `map tiles`; negative indices allowed)
        #[arg(
            long,
            value_name = "I,J,K",
            value_parser = parse_tile,
            requires = "tile_blocks",
            allow_hyphen_values = true
        )]
        tile: Option<[i32; 3]>,
        /// Tile edge in blocks of 8 voxels
        #[arg(long)]
        tile_blocks: Option<u32>,
        /// Offset to record in the mesh (a PLY `georef_offset` comment): the local origin
        /// `map build` printed
        #[arg(long, value_name = "X,Y,Z", value_parser = meshbench::parse_point)]
        georef_offset: Option<[f64; 3]>,
        /// Write ASCII PLY instead of binary
        #[arg(long)]
        ascii: bool,
        /// Worker threads (default: all cores)
        #[arg(long)]
        threads: Option<usize>,
    },
    /// List a map's tiles (index, bounds, voxel and point counts) as JSON
    Tiles {
        /// Map file
        map: PathBuf,
        /// Tile edge in blocks of 8 voxels
        #[arg(long)]
        tile_blocks: u32,
        /// Write the JSON to this file (default: standard output)
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
}

/// Run a `map` action; `params` are the mesher parameter flags given (for `map mesh`).
pub fn run(action: MapAction, params: std::collections::BTreeMap<String, String>) -> Result<()> {
    match action {
        MapAction::Build {
            inputs,
            output,
            voxel_size,
            local_origin,
            threads,
            read,
        } => build::run(&inputs, &output, voxel_size, local_origin, threads, &read),
        MapAction::Merge { parts, output } => merge::run(&parts, &output),
        MapAction::Mesh {
            map,
            output,
            tile,
            tile_blocks,
            georef_offset,
            ascii,
            threads,
        } => mesh::run(mesh::MeshArgs {
            map,
            output,
            tile: tile.zip(tile_blocks),
            georef_offset,
            ascii,
            threads,
            params,
        }),
        MapAction::Tiles {
            map,
            tile_blocks,
            output,
        } => tiles::run(&map, tile_blocks, output.as_deref()),
    }
}

/// Parse a tile index `I,J,K` (three integers).
fn parse_tile(s: &str) -> Result<[i32; 3], String> {
    let v: Vec<i32> = s
        .split(',')
        .map(|t| t.trim().parse::<i32>().map_err(|e| format!("'{t}': {e}")))
        .collect::<Result<_, _>>()?;
    match v.as_slice() {
        [i, j, k] => Ok([*i, *j, *k]),
        _ => Err(format!(
            "expected a tile index I,J,K of three integers, found '{s}'"
        )),
    }
}

/// Load a map file, naming it in the error.
fn load(path: &std::path::Path) -> Result<mb_voxel_planes::VoxelMap> {
    Ok(mb_voxel_planes::VoxelMap::load(path)?)
}
