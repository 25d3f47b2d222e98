//! Inserting a run of points in random order straight into the map's blocks.
//!
//! Points in random order hit a different voxel at nearly every point, so a chunk's table of
//! voxels holds about one entry per point and merging the chunks into the map costs a block
//! lookup and a merge per point. A scattered run is grouped by block instead (shard by shard,
//! [`BlockGrouped`]), and each shard sums its points into dense 8×8×8 blocks of parts, merged
//! into the map once per block and run. The sums are exact, so the map is exactly the one the
//! chunk path builds.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::block::{key_at, local_of, mask_iter, Mask};
use crate::error::VoxelMapError;
use crate::key::{floor_i32, VoxelKey, MAX_KEY};
use crate::map::accumulate::set_sensor;
use crate::map::attributes::PointAttributes;
use crate::map::locality::{scattered, BlockGrouped, GroupingBuffers};
use crate::map::shard::Shard;
use crate::map::unseen::UnseenSums;
use crate::map::voxel_map::VoxelMap;
use crate::stats::{AttrSums, VoxelStats};

/// Voxels in a block.
const BLOCK_VOXELS: usize = 512;
/// Blocks a shard sums at once before merging them: a bucket of the grouping holds one block's
/// points, or two or three blocks' interleaved where their hashes collide.
const OPEN_BLOCKS: usize = 4;

impl VoxelMap {
    /// Insert a run of at most [`crate::map::layout::GROUPED_RUN`] points through the grouped
    /// path, if it is scattered ([`scattered`]) and every point is finite and in range; `None`
    /// leaves the run to the chunk path (which also locates a bad point). Errors as
    /// [`VoxelMap::insert`].
    pub(crate) fn insert_grouped(
        &mut self,
        run: &[Point3<f64>],
        sensor: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Option<Result<(), VoxelMapError>> {
        if !scattered(run, self.voxel_size) {
            return None;
        }
        if let Err(e) = self.check_attribute_lengths(run.len(), attributes) {
            return Some(Err(e));
        }
        let mut buffers = std::mem::take(&mut self.grouping);
        let result = self.insert_grouped_in(run, sensor, attributes, &mut buffers);
        self.grouping = buffers;
        result
    }

    /// [`VoxelMap::insert_grouped`] of a scattered run, grouped in `buffers`.
    fn insert_grouped_in(
        &mut self,
        run: &[Point3<f64>],
        sensor: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
        buffers: &mut GroupingBuffers,
    ) -> Option<Result<(), VoxelMapError>> {
        let limit = (MAX_KEY - 2) as f64 * self.voxel_size;
        let grouped = BlockGrouped::new(run, self.inv, limit, attributes, buffers)?;
        if let Some(o) = &sensor {
            if let Err(e) = self.check_point(usize::MAX, o) {
                return Some(Err(e));
            }
        }
        self.has_intensity |= attributes.intensity.is_some();
        self.has_temperature |= attributes.temperature.is_some();
        self.has_colour |= attributes.colour.is_some();
        let inv = self.inv;
        let towards = sensor.map(|o| [o.x * inv, o.y * inv, o.z * inv]);
        let sums = ShardSums {
            inv,
            towards,
            with_attrs: self.keeps_attrs(),
            track: self.records_changes(),
        };
        let results: Vec<(UnseenSums, Option<VoxelKey>)> = self
            .shards
            .par_iter_mut()
            .enumerate()
            .map(|(s, shard)| {
                let range = grouped.shard_start[s]..grouped.shard_start[s + 1];
                let attrs = grouped.attributes().slice(range.clone());
                sums.add(shard, &grouped.points[range], attrs)
            })
            .collect();
        self.points += run.len() as u64;
        if sensor.is_none() && !run.is_empty() {
            for (unseen, _) in &results {
                self.unseen.merge(unseen);
            }
            // The fallback orientation of every voxel no sensor saw follows these sums.
            self.mark_all_dirty();
        }
        self.settle_changes();
        match results.into_iter().filter_map(|r| r.1).min() {
            Some(k) => Some(Err(VoxelMapError::CountOverflow(k))),
            None => Some(Ok(())),
        }
    }
}

/// How a shard sums its points (the same for every shard).
struct ShardSums {
    inv: f64,
    /// The sensor in voxel units, if the points have one.
    towards: Option<[f64; 3]>,
    /// The map keeps attribute sums.
    with_attrs: bool,
    /// The map records the voxels it changes.
    track: bool,
}

/// One block's parts being summed: dense statistics by local index and the mask of the voxels
/// touched.
struct OpenBlock {
    key: VoxelKey,
    touched: Mask,
    parts: Vec<VoxelStats>,
    part_attrs: Vec<AttrSums>,
}

impl ShardSums {
    /// Sum one shard's grouped points into its blocks. Returns the sums of the points as
    /// unseen points (used when there is no sensor) and a voxel whose count would overflow.
    fn add(
        &self,
        shard: &mut Shard,
        points: &[Point3<f64>],
        attributes: PointAttributes<'_>,
    ) -> (UnseenSums, Option<VoxelKey>) {
        let with_point_attrs = attributes.any();
        let mut open: Vec<OpenBlock> = Vec::with_capacity(OPEN_BLOCKS);
        let mut spare: Vec<OpenBlock> = Vec::new();
        let mut unseen = UnseenSums::default();
        let mut overflow = None;
        let mut cur = usize::MAX;
        let mut cur_key = VoxelKey::new(i32::MIN, i32::MIN, i32::MIN);
        for (i, p) in points.iter().enumerate() {
            let (vx, vy, vz) = (p.x * self.inv, p.y * self.inv, p.z * self.inv);
            let k = VoxelKey::new(floor_i32(vx), floor_i32(vy), floor_i32(vz));
            let bk = k.block();
            if bk != cur_key {
                cur_key = bk;
                cur = match open.iter().position(|b| b.key == bk) {
                    Some(at) => at,
                    None => {
                        if open.len() == OPEN_BLOCKS {
                            for mut b in open.drain(..) {
                                overflow = overflow.or(self.flush(shard, &mut b, &mut unseen));
                                spare.push(b.cleared());
                            }
                        }
                        let mut b = spare
                            .pop()
                            .unwrap_or_else(|| OpenBlock::new(self.with_attrs));
                        b.key = bk;
                        open.push(b);
                        open.len() - 1
                    }
                };
            }
            let b = &mut open[cur];
            let l = local_of(k);
            b.touched[(l >> 6) as usize] |= 1 << (l & 63);
            b.parts[l as usize].add_local_point([
                vx - k.x as f64,
                vy - k.y as f64,
                vz - k.z as f64,
            ]);
            if with_point_attrs {
                b.part_attrs[l as usize].add(
                    attributes.intensity.map(|v| v[i]),
                    attributes.temperature.map(|v| v[i]),
                    attributes.colour.map(|v| v[i]),
                );
            }
        }
        for b in &mut open {
            overflow = overflow.or(self.flush(shard, b, &mut unseen));
        }
        (unseen, overflow)
    }

    /// Merge one open block's parts into the shard (setting their sensor sums first).
    fn flush(
        &self,
        shard: &mut Shard,
        open: &mut OpenBlock,
        unseen: &mut UnseenSums,
    ) -> Option<VoxelKey> {
        for l in mask_iter(&open.touched) {
            let k = key_at(open.key, l);
            let part = &mut open.parts[l as usize];
            match self.towards {
                Some(o) => set_sensor(part, k, o),
                None => unseen.add_voxel(k, part, 1),
            }
            if self.track {
                shard.dirty.push(k);
            }
        }
        let slot = shard.slot_or_insert(open.key);
        let block = &mut shard.blocks[slot].1;
        let attrs = self.with_attrs.then_some(open.part_attrs.as_slice());
        let (added, overflow) = block.add_dense(&open.touched, &open.parts, attrs, self.with_attrs);
        shard.voxels += added;
        overflow.map(|l| key_at(open.key, l))
    }
}

impl OpenBlock {
    fn new(with_attrs: bool) -> Self {
        OpenBlock {
            key: VoxelKey::new(i32::MIN, i32::MIN, i32::MIN),
            touched: [0; 8],
            parts: vec![VoxelStats::default(); BLOCK_VOXELS],
            part_attrs: vec![AttrSums::default(); if with_attrs { BLOCK_VOXELS } else { 0 }],
        }
    }

    /// The block with its touched parts zeroed, ready for another key.
    fn cleared(mut self) -> Self {
        for l in mask_iter(&self.touched) {
            self.parts[l as usize] = VoxelStats::default();
            if let Some(a) = self.part_attrs.get_mut(l as usize) {
                *a = AttrSums::default();
            }
        }
        self.touched = [0; 8];
        self
    }
}
