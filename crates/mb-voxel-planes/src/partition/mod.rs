//! Partitioned maps: the voxel key space cut into cubic tiles of whole 8×8×8 blocks, a map
//! restricted to a tile plus the halo that meshing the tile reads, and the mesh of one tile.
//!
//! A voxel's polygon depends only on voxels near it and on two global quantities of the map:
//!
//! | what the solve of voxel `v` reads | reach | halo (blocks) |
//! |---|---|---|
//! | `window = single`, `fill = none` | `v`'s own statistics | 0 |
//! | `window = anchored` / `octant` | the voxels within one voxel of `v` | 1 |
//! | `fill = lod` / `lod+splat`, any `fill_levels` (1–3) | the level-`L` ancestor of `v` (edge `2^L s`, inside `v`'s block for `L ≤ 3`) and its level-`L` window neighbours, all within the 27 blocks around `v`'s block | 1 |
//! | `min_points`, `planarity_min`, `skip_nonplanar`, `splat_scale` | nothing beyond the above | – |
//! | orientation of voxels no sensor saw | the centroid of *all* points inserted without a sensor origin (global) | kept whole |
//! | face scalars (intensity, temperature columns) | whether *any* scan carried them (global) | kept whole |
//!
//! So [`halo_blocks`] is one block for every parameter set but the single window without the
//! fill, and [`VoxelMap::restrict`](crate::VoxelMap::restrict) keeps the map's global sums (the unseen centroid and the
//! attribute flags) whole. The incremental update relies on the same bound (it re-solves the
//! 27 blocks around a changed voxel's block).
//!
//! [`VoxelMap::mesh_tile`](crate::VoxelMap::mesh_tile) of a map holding a tile and its halo is exactly the polygons of
//! the whole map's [`VoxelMap::mesh`](crate::VoxelMap::mesh) whose voxels lie in the tile, in the same (key) order:
//! the union of the tiles' meshes is the single-machine mesh, byte for byte (tested on a
//! seeded scene and the 3DTK sample at several tile sizes).
//!
//! For a distributed build, [`VoxelMap::split_tiles`](crate::VoxelMap::split_tiles) cuts a partial map (one input file's
//! points, say) into per-tile pieces, each voxel going to its own tile and to every tile whose
//! halo holds it, with the global sums left out; [`VoxelMap::global_part`](crate::VoxelMap::global_part) carries those sums
//! alone. Merging, at a tile's owner, the tile's pieces from every part and every part's
//! global part ([`VoxelMap::merge`](crate::VoxelMap::merge), exact) gives the whole map restricted to the tile.
//! Every one of these parts counts the points its voxels hold and travels as any map's bytes
//! ([`VoxelMap::to_bytes`](crate::VoxelMap::to_bytes)); one whose unseen sums (the whole
//! map's) exceed that count is flagged in the file ([`crate::io::FLAG_PART`]).

mod global_part;
mod mesh_tile;
mod restrict;
mod split;
mod summary;
mod tiling;

pub use summary::TileSummary;
pub use tiling::{halo_blocks, TileId, Tiling};
