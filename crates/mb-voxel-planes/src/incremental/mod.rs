//! Incremental meshing: the map kept meshed ([`IncrementalMap`]: a map and the cache of its
//! plane records), which blocks a change affects, and the update that re-solves only their
//! windows.

pub(crate) mod affected;
pub(crate) mod cache;
mod cache_update;
mod current;
pub(crate) mod delta;
pub(crate) mod dilate;
mod fill_reach;
mod incremental_map;
mod update;

pub use delta::MeshDelta;
pub use incremental_map::IncrementalMap;
