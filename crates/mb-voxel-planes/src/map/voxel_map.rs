//! The sparse, incremental voxel map: the type and its state, in one place.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::block::{key_at, local_of, mask_iter, Block};
use crate::error::VoxelMapError;
use crate::key::{shard_of_block, KeyMap, VoxelKey};
use crate::map::locality::GroupingBuffers;
use crate::map::shard::Shard;
use crate::map::unseen::UnseenSums;
use crate::stats::{AttrSums, VoxelStats};

use crate::map::layout::SHARDS;

/// The sparse voxel map: per occupied voxel of edge `s`, the sufficient statistics of its
/// points ([`VoxelStats`]) and the attribute sums, with the list of voxels changed since it
/// was last meshed.
///
/// Points can be inserted and removed scan by scan at any time; the incremental layer's
/// `IncrementalMap` keeps a map meshed and re-meshes only what changed. All results are independent of the rayon thread count: points are
/// accumulated in fixed chunks of 32,768 and merged into 32 fixed shards in chunk order.
#[derive(Debug, Clone)]
pub struct VoxelMap {
    pub(crate) voxel_size: f64,
    pub(crate) inv: f64,
    pub(crate) shards: Vec<Shard>,
    pub(crate) has_intensity: bool,
    pub(crate) has_temperature: bool,
    pub(crate) has_colour: bool,
    pub(crate) points: u64,
    pub(crate) track_changes: bool,
    /// Set when the dirty lists are incomplete (load, coarsen, tracking off): the next update
    /// re-meshes everything.
    pub(crate) all_dirty: bool,
    /// The points inserted without a sensor origin (orientation of the voxels they fill).
    pub(crate) unseen: UnseenSums,
    /// The arrays a scattered run is grouped in, kept for the next run (working memory).
    pub(crate) grouping: GroupingBuffers,
}

impl VoxelMap {
    /// An empty map of voxel edge `voxel_size` metres.
    pub fn new(voxel_size: f64) -> Result<Self, VoxelMapError> {
        if !(voxel_size.is_finite() && voxel_size > 0.0) {
            return Err(VoxelMapError::InvalidVoxelSize(voxel_size));
        }
        Ok(Self {
            voxel_size,
            inv: 1.0 / voxel_size,
            shards: vec![Shard::default(); SHARDS],
            has_intensity: false,
            has_temperature: false,
            has_colour: false,
            points: 0,
            track_changes: true,
            // Nothing is meshed yet: the first update meshes everything.
            all_dirty: true,
            unseen: UnseenSums::default(),
            grouping: GroupingBuffers::default(),
        })
    }

    /// Turn change tracking off (batch use: nothing is recorded for an incremental update,
    /// which then re-meshes everything). Saves 12 bytes per touched voxel and chunk.
    pub fn without_change_tracking(mut self) -> Self {
        self.track_changes = false;
        self.mark_all_dirty();
        self
    }

    /// Free the working memory kept between inserts (the arrays a run of points in random
    /// order is grouped in: about 30 bytes a point of the largest run, up to 2^22 points); the next
    /// such insert allocates it again. For when the inserts are over and memory matters.
    pub fn release_insert_buffers(&mut self) {
        self.grouping = GroupingBuffers::default();
    }

    /// Voxel edge length in metres.
    pub fn voxel_size(&self) -> f64 {
        self.voxel_size
    }

    /// Number of occupied voxels.
    pub fn len(&self) -> usize {
        self.shards.iter().map(|s| s.voxels).sum()
    }

    /// True when no voxel is occupied.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Points currently held (inserted minus removed).
    pub fn point_count(&self) -> u64 {
        self.points
    }

    /// Whether some inserted scan carried intensity / temperature.
    pub fn has_attributes(&self) -> (bool, bool) {
        (self.has_intensity, self.has_temperature)
    }

    /// Whether some inserted scan carried colour.
    pub fn has_colour(&self) -> bool {
        self.has_colour
    }

    /// Whether the voxels keep attribute sums ([`AttrSums`]): some scan carried intensity,
    /// temperature or colour.
    pub(crate) fn keeps_attrs(&self) -> bool {
        self.has_intensity || self.has_temperature || self.has_colour
    }

    /// The centroid, in voxel units, of the points inserted without a sensor origin: normals of
    /// the voxels no sensor saw point away from it.
    pub(crate) fn unseen_centroid(&self) -> Option<[f64; 3]> {
        self.unseen.centroid()
    }

    /// The key of the voxel that holds `point_in_world`.
    pub fn key_of(&self, point_in_world: &Point3<f64>) -> VoxelKey {
        VoxelKey::of_point(point_in_world, self.inv)
    }

    /// The statistics of one voxel.
    #[inline]
    pub fn get(&self, key: VoxelKey) -> Option<&VoxelStats> {
        self.block(key.block())?.get(local_of(key))
    }

    /// The attribute sums of one voxel.
    pub fn attributes(&self, key: VoxelKey) -> Option<&AttrSums> {
        let b = self.block(key.block())?;
        b.attrs.get(b.index_of(local_of(key))?)
    }

    /// The block of key `b` (block units), if occupied.
    #[inline]
    pub(crate) fn block(&self, b: VoxelKey) -> Option<&Block> {
        self.shards[shard_of_block(b, SHARDS)].block(b)
    }

    /// All voxels with their statistics, sorted by key (block-major, see [`VoxelKey`]).
    pub fn voxels(&self) -> Vec<(VoxelKey, VoxelStats)> {
        let mut out = Vec::with_capacity(self.len());
        for (bk, b) in self.sorted_blocks() {
            out.extend(
                mask_iter(&b.occ)
                    .zip(&b.stats)
                    .map(|(l, s)| (key_at(bk, l), *s)),
            );
        }
        out
    }

    /// All blocks sorted by block key (`(x, y, z)` lexicographically), which puts their voxels
    /// in key order.
    pub(crate) fn sorted_blocks(&self) -> Vec<(VoxelKey, &Block)> {
        let mut v: Vec<(VoxelKey, &Block)> =
            Vec::with_capacity(self.shards.iter().map(|s| s.blocks.len()).sum());
        for s in &self.shards {
            v.extend(s.blocks.iter().map(|(k, b)| (*k, b)));
        }
        v.par_sort_unstable_by(|a, b| a.0.cmp_xyz(&b.0));
        v
    }

    /// Bytes of heap memory held by the map (block tables with their control bytes and slack,
    /// statistics and attribute arrays, pending change lists).
    pub fn map_bytes(&self) -> usize {
        fn table<V>(m: &KeyMap<V>) -> usize {
            let cap = m.capacity();
            if cap == 0 {
                return 0;
            }
            let buckets = if cap < 8 {
                (cap + 1).next_power_of_two()
            } else {
                (cap * 8 / 7).next_power_of_two()
            };
            buckets * (std::mem::size_of::<(VoxelKey, V)>() + 1) + 16
        }
        self.shards
            .iter()
            .map(|s| {
                table(&s.index)
                    + s.blocks.capacity() * std::mem::size_of::<(VoxelKey, Block)>()
                    + s.blocks.iter().map(|b| b.1.heap_bytes()).sum::<usize>()
                    + s.dirty.capacity() * std::mem::size_of::<VoxelKey>()
            })
            .sum::<usize>()
            + std::mem::size_of::<Self>()
            + self.shards.capacity() * std::mem::size_of::<Shard>()
    }

    /// Release slack capacity of the tables.
    pub fn shrink_to_fit(&mut self) {
        for s in &mut self.shards {
            s.blocks.shrink_to_fit();
            s.index.shrink_to_fit();
            s.dirty.shrink_to_fit();
        }
    }

    /// Whether inserts and removals record the voxels they touch: not while the next update
    /// re-meshes everything anyway (tracking off, nothing meshed yet, or the fallback
    /// orientation changed).
    pub(crate) fn records_changes(&self) -> bool {
        self.track_changes && !self.all_dirty
    }

    /// The next update re-meshes everything: the change lists are dropped.
    pub(crate) fn mark_all_dirty(&mut self) {
        self.all_dirty = true;
        for s in &mut self.shards {
            s.dirty = Vec::new();
        }
    }

    /// After a change: once the lists hold more entries than a quarter of the voxels, the
    /// next update re-meshes everything (`IncrementalMap::update`), and it stays so as voxels
    /// are added (each adds an entry), so recording stops and the lists are dropped.
    pub(crate) fn settle_changes(&mut self) {
        let entries: usize = self.shards.iter().map(|s| s.dirty.len()).sum();
        if entries > 0 && entries * 4 > self.len() {
            self.mark_all_dirty();
        }
    }

    /// Take the pending change lists (unsorted, with repeats); `None` when everything must be
    /// re-meshed.
    pub(crate) fn take_dirty(&mut self) -> Option<Vec<VoxelKey>> {
        let all = self.all_dirty;
        self.all_dirty = !self.track_changes;
        let mut lists: Vec<Vec<VoxelKey>> = self
            .shards
            .iter_mut()
            .map(|s| std::mem::take(&mut s.dirty))
            .collect();
        if all {
            return None;
        }
        let mut v: Vec<VoxelKey> = Vec::with_capacity(lists.iter().map(Vec::len).sum());
        for l in &mut lists {
            v.append(l);
        }
        Some(v)
    }
}
