//! Incremental meshing: the cache of plane records the map owns, which blocks a change
//! affects, and the update that re-solves only their windows.

pub(crate) mod affected;
pub(crate) mod cache;
mod cache_update;
mod current;
pub(crate) mod delta;
pub(crate) mod dilate;
mod fill_reach;
mod update;
