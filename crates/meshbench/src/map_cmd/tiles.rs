//! `meshbench map tiles`: a map's tiles as JSON.

use std::path::Path;

use anyhow::{bail, Result};
use mb_voxel_planes::Tiling;

/// List the tiles of `tile_blocks` blocks holding a voxel of the map: index, bounds in metres
/// (`min`, `max`), voxel, point and block counts; to `output` (atomically) or standard output.
pub fn run(map: &Path, tile_blocks: u32, output: Option<&Path>) -> Result<()> {
    let Some(tiling) = Tiling::new(tile_blocks) else {
        bail!("--tile-blocks must lie in 1..=1048576, not {tile_blocks}");
    };
    let m = super::load(map)?;
    let s = m.voxel_size();
    let tiles: Vec<serde_json::Value> = m
        .tiles(tiling)
        .into_iter()
        .map(|t| {
            let (min, max) = tiling.world_bounds(t.tile, s);
            serde_json::json!({
                "tile": t.tile.to_array(),
                "min": min,
                "max": max,
                "voxels": t.voxels,
                "points": t.points,
                "blocks": t.blocks,
            })
        })
        .collect();
    let doc = serde_json::json!({
        "map": map.display().to_string(),
        "voxel_size": s,
        "tile_blocks": tile_blocks,
        "halo_blocks_default": mb_voxel_planes::halo_blocks(&Default::default()),
        "tiles": tiles,
    });
    let text = format!("{}\n", serde_json::to_string_pretty(&doc)?);
    match output {
        Some(p) => {
            mb_io::atomic_write(p, |w| std::io::Write::write_all(w, text.as_bytes()))?;
        }
        None => print!("{text}"),
    }
    Ok(())
}
