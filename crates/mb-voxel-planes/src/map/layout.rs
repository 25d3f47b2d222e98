//! The map's fixed layout: shards and the chunks points are accumulated in, independent of
//! the thread count (so results are too).

/// Fixed number of shards (independent of the thread count, so results are too).
pub(crate) const SHARDS: usize = 32;
/// Fixed number of points per accumulation chunk (independent of the thread count).
pub(crate) const CHUNK: usize = 1 << 15;
/// Points an insert accumulates and merges at a time (a multiple of [`CHUNK`]): the unit in
/// which a scattered run is sorted, and the bound on an insert's working memory.
pub(crate) const RUN: usize = 1 << 20;
