//! The sparse, incremental voxel map: the type ([`VoxelMap`], in `voxel_map.rs`) and one file
//! per operation on it.

mod accumulate;
mod attributes;
mod coarsen;
mod from_parts;
mod insert;
mod remove;
pub(crate) mod shard;
pub(crate) mod voxel_map;

#[cfg(test)]
mod tests;

pub use attributes::PointAttributes;
pub use voxel_map::VoxelMap;
