//! The sparse, incremental voxel map: the type ([`VoxelMap`], in `voxel_map.rs`) and one file
//! per operation on it.

mod accumulate;
mod attributes;
mod chunk_partial;
mod coarsen;
mod contribution;
mod from_parts;
mod grouped_insert;
mod insert;
mod layout;
pub(crate) mod locality;
mod merge;
mod remove;
pub(crate) mod shard;
pub(crate) mod unseen;
pub(crate) mod voxel_map;

#[cfg(test)]
mod tests;

pub use attributes::PointAttributes;
pub use contribution::Contribution;
pub use layout::GROUPED_RUN;
pub use voxel_map::VoxelMap;
