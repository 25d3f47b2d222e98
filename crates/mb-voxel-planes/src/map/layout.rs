//! The map's fixed layout: shards and the chunks points are accumulated in, independent of
//! the thread count (so results are too).

/// Fixed number of shards (independent of the thread count, so results are too).
pub(crate) const SHARDS: usize = 32;
/// Fixed number of points per accumulation chunk (independent of the thread count).
pub(crate) const CHUNK: usize = 1 << 15;
/// Points an insert accumulates and merges at a time (a multiple of [`CHUNK`]): the unit in
/// which a scattered run is sorted, and the bound on an insert's working memory.
pub(crate) const RUN: usize = 1 << 20;
/// Points a scattered insert groups at a time ([`crate::map`]'s `grouped_insert`; a multiple
/// of [`RUN`]). A point in random order lands in a voxel of its own in a run, so each run's
/// merge passes over the whole map: four times the run is a quarter of those passes, for
/// about 30 bytes a point of working memory. Streaming callers that see scattered points
/// should hand this many at a time ([`crate::VoxelPlanesStreaming`] asks for it).
pub const GROUPED_RUN: usize = 1 << 22;
