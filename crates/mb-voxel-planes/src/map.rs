//! The sparse, incremental voxel map.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::block::{key_at, local_of, mask_iter, Block, PendingVoxel};
use crate::error::VoxelMapError;
use crate::key::{floor_i32, shard_of_block, KeyMap, VoxelKey, MAX_KEY};
use crate::mesh::{MeshParams, PolyBlock};
use crate::stats::{AttrSums, VoxelStats};

/// Fixed number of shards (independent of the thread count, so results are too).
pub(crate) const SHARDS: usize = 32;
/// Fixed number of points per accumulation chunk (independent of the thread count).
pub(crate) const CHUNK: usize = 1 << 15;

/// Optional per-point scalar attributes accompanying [`VoxelMap::insert`]: one value per point
/// or `None`.
#[derive(Debug, Clone, Copy, Default)]
pub struct PointAttributes<'a> {
    /// Intensity / reflectance per point.
    pub intensity: Option<&'a [f32]>,
    /// Temperature (°C) per point.
    pub temperature: Option<&'a [f32]>,
}

impl<'a> PointAttributes<'a> {
    /// The attributes of a cloud.
    pub fn of_cloud(cloud: &'a mb_core::PointCloud) -> Self {
        Self {
            intensity: cloud.intensity.as_deref(),
            temperature: cloud.temperature.as_deref(),
        }
    }
}

/// One of the map's fixed shards: the blocks whose key hashes to it.
#[derive(Debug, Clone, Default)]
pub(crate) struct Shard {
    /// Occupied blocks with their keys, in no particular order.
    pub blocks: Vec<(VoxelKey, Block)>,
    /// Position in `blocks` by block key (a compact table: 16-byte slots).
    pub index: KeyMap<u32>,
    /// Occupied voxels in these blocks.
    pub voxels: usize,
    /// Voxels touched since the last update (with repeats; one entry per voxel and chunk).
    pub dirty: Vec<VoxelKey>,
}

impl Shard {
    #[inline]
    fn get(&self, k: VoxelKey) -> Option<&VoxelStats> {
        self.block(k.block())?.get(local_of(k))
    }

    /// The block of key `b`.
    #[inline]
    pub fn block(&self, b: VoxelKey) -> Option<&Block> {
        let i = *self.index.get(&b)?;
        self.blocks.get(i as usize).map(|e| &e.1)
    }

    /// Position of block `b` in `blocks`, created empty if absent.
    fn slot_or_insert(&mut self, b: VoxelKey) -> usize {
        let blocks = &mut self.blocks;
        *self.index.entry(b).or_insert_with(|| {
            blocks.push((b, Block::default()));
            (blocks.len() - 1) as u32
        }) as usize
    }

    /// Remove block `b` (swapping the last block into its place).
    fn remove_block(&mut self, b: VoxelKey) {
        let Some(i) = self.index.remove(&b) else {
            return;
        };
        self.blocks.swap_remove(i as usize);
        if let Some((moved, _)) = self.blocks.get(i as usize) {
            self.index.insert(*moved, i);
        }
    }

    /// Merge new voxels (any order; equal keys merged in their order) into the blocks.
    /// Returns a voxel whose count would overflow, if any (that voxel's new points are dropped).
    fn insert_pending<'s>(
        &mut self,
        pending: &[PendingVoxel],
        src: &impl Fn([u32; 2]) -> (&'s VoxelStats, AttrSums),
        with_attrs: bool,
    ) -> Option<VoxelKey> {
        // Group by block in first-seen order (a stable counting sort on a group id), then sort
        // each group by local index, stably: equal keys keep their order.
        let mut group_of: KeyMap<u32> =
            KeyMap::with_capacity_and_hasher(pending.len() / 16 + 4, Default::default());
        let mut firsts: Vec<u32> = Vec::new();
        let mut counts: Vec<u32> = Vec::new();
        // Scan order brings runs of voxels of one block: the last block's group skips the table.
        let mut last = (VoxelKey::new(i32::MIN, i32::MIN, i32::MIN), 0u32);
        let gid: Vec<u32> = pending
            .iter()
            .enumerate()
            .map(|(i, p)| {
                if p.block != last.0 {
                    let g = *group_of.entry(p.block).or_insert_with(|| {
                        firsts.push(i as u32);
                        counts.push(0);
                        (firsts.len() - 1) as u32
                    });
                    last = (p.block, g);
                }
                counts[last.1 as usize] += 1;
                last.1
            })
            .collect();
        drop(group_of);
        let mut start: Vec<u32> = Vec::with_capacity(counts.len() + 1);
        let mut acc = 0;
        start.push(0);
        for c in &counts {
            acc += c;
            start.push(acc);
        }
        let mut next = start.clone();
        let mut order = vec![0u32; pending.len()];
        for (i, &g) in gid.iter().enumerate() {
            order[next[g as usize] as usize] = i as u32;
            next[g as usize] += 1;
        }
        drop(gid);
        self.index.reserve(firsts.len());
        self.blocks.reserve(firsts.len());
        let mut overflow = None;
        let mut keyed: Vec<u64> = Vec::new();
        for (g, &first) in firsts.iter().enumerate() {
            let idx = &mut order[start[g] as usize..start[g + 1] as usize];
            // A group's indices are increasing, so sorting (local, index) pairs as integers
            // is the stable sort by local index, without indirection in the comparisons.
            keyed.clear();
            keyed.extend(
                idx.iter()
                    .map(|&i| (u64::from(pending[i as usize].local) << 32) | u64::from(i)),
            );
            keyed.sort_unstable();
            for (o, k) in idx.iter_mut().zip(&keyed) {
                *o = *k as u32;
            }
            let bk = pending[first as usize].block;
            let slot = self.slot_or_insert(bk);
            let blk = &mut self.blocks[slot].1;
            let before = blk.len();
            if let Some(l) = blk.insert_new(idx, pending, src, with_attrs) {
                overflow = overflow.or(Some(key_at(bk, l)));
            }
            self.voxels += blk.len() - before;
        }
        overflow
    }
}

/// How normals are oriented for one inserted scan.
#[derive(Debug, Clone, Copy)]
enum Orient {
    /// Towards the sensor origin (world frame).
    Towards([f64; 3]),
    /// Away from a point (the scan's centroid; fallback when the sensor origin is unknown).
    AwayFrom([f64; 3]),
}

/// The statistics of one chunk of points, bucketed by shard.
struct ChunkPartial {
    /// Voxels of the chunk in first-seen order, with their statistics.
    entries: Vec<(VoxelKey, VoxelStats)>,
    /// Attribute sums parallel to `entries` (empty without attributes).
    attrs: Vec<AttrSums>,
    /// Indices into `entries`, grouped by shard.
    order: Vec<u32>,
    offsets: [u32; SHARDS + 1],
    /// Every point finite and within the key range (otherwise the partial is garbage).
    in_range: bool,
}

impl ChunkPartial {
    /// Indices into `entries` of the voxels of shard `s`.
    fn bucket(&self, s: usize) -> impl Iterator<Item = usize> + '_ {
        self.order[self.offsets[s] as usize..self.offsets[s + 1] as usize]
            .iter()
            .map(|&i| i as usize)
    }
}

/// The sparse voxel map: per occupied voxel of edge `s`, the sufficient statistics of its
/// points ([`VoxelStats`]), the attribute sums, and (for incremental meshing) the cached polygon.
///
/// Points can be inserted and removed scan by scan at any time; [`VoxelMap::update`] re-meshes
/// only what changed. All results are independent of the rayon thread count: points are
/// accumulated in fixed chunks of 32,768 and merged into 32 fixed shards in chunk order.
#[derive(Debug, Clone)]
pub struct VoxelMap {
    voxel_size: f64,
    inv: f64,
    pub(crate) shards: Vec<Shard>,
    has_intensity: bool,
    has_temperature: bool,
    points: u64,
    track_changes: bool,
    /// Set when the dirty lists are incomplete (load, coarsen, tracking off): the next update
    /// re-meshes everything.
    pub(crate) all_dirty: bool,
    /// Polygons of the last update, by block.
    pub(crate) cache: KeyMap<PolyBlock>,
    pub(crate) cache_params: Option<MeshParams>,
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
            points: 0,
            track_changes: true,
            all_dirty: false,
            cache: KeyMap::default(),
            cache_params: None,
        })
    }

    /// Turn change tracking off (batch use: nothing is recorded for [`VoxelMap::update`], which
    /// then re-meshes everything). Saves 12 bytes per touched voxel and chunk.
    pub fn without_change_tracking(mut self) -> Self {
        self.track_changes = false;
        self.all_dirty = true;
        for s in &mut self.shards {
            s.dirty = Vec::new();
        }
        self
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
    /// statistics and attribute arrays, pending change lists), excluding the polygon cache.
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

    /// Bytes held by the cache of incremental meshing (a 64-byte plane record per polygon).
    pub fn cache_bytes(&self) -> usize {
        let cap = self.cache.capacity();
        (cap * 8 / 7 + 1) * (std::mem::size_of::<(VoxelKey, PolyBlock)>() + 1)
            + self
                .cache
                .values()
                .map(PolyBlock::heap_bytes)
                .sum::<usize>()
    }

    /// Release slack capacity of the tables.
    pub fn shrink_to_fit(&mut self) {
        for s in &mut self.shards {
            s.blocks.shrink_to_fit();
            s.index.shrink_to_fit();
            s.dirty.shrink_to_fit();
        }
    }

    /// Insert a scan: its world-frame points, sensor origin and attributes.
    pub fn insert_scan(&mut self, scan: &mb_core::Scan) -> Result<(), VoxelMapError> {
        self.insert(
            &scan.cloud.positions,
            scan.sensor_origin_in_world,
            PointAttributes::of_cloud(&scan.cloud),
        )
    }

    /// Remove a scan inserted earlier (pass the same scan).
    pub fn remove_scan(&mut self, scan: &mb_core::Scan) -> Result<(), VoxelMapError> {
        self.remove(
            &scan.cloud.positions,
            scan.sensor_origin_in_world,
            PointAttributes::of_cloud(&scan.cloud),
        )
    }

    /// Insert points (world frame) seen from `sensor_origin_in_world`.
    ///
    /// Normals are later oriented towards the sensor. Without a sensor origin (`None`) they are
    /// oriented away from the centroid of this batch of points (right for closed objects seen
    /// from outside); where that is ambiguous, towards +z (then +y, +x).
    ///
    /// Validates everything before changing the map: on error the map is unchanged.
    pub fn insert(
        &mut self,
        points_in_world: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<(), VoxelMapError> {
        let partials = self.accumulate(points_in_world, sensor_origin_in_world, attributes)?;
        if attributes.intensity.is_some() {
            self.has_intensity = true;
        }
        if attributes.temperature.is_some() {
            self.has_temperature = true;
        }
        let track = self.track_changes;
        let with_attrs = self.has_intensity || self.has_temperature;
        let overflow: Vec<Option<VoxelKey>> = self
            .shards
            .par_iter_mut()
            .enumerate()
            .map(|(s, shard)| {
                let mut overflow = None;
                let mut pending = Vec::new();
                // The last block looked up and its position (blocks are not created in this
                // loop, so positions stay valid).
                let mut last = (VoxelKey::new(i32::MIN, i32::MIN, i32::MIN), usize::MAX);
                for (pi, p) in partials.iter().enumerate() {
                    for i in p.bucket(s) {
                        let (k, st) = &p.entries[i];
                        let (bk, l) = (k.block(), local_of(*k));
                        let pa = p.attrs.get(i).copied().unwrap_or_default();
                        if bk != last.0 {
                            last = (bk, shard.index.get(&bk).map_or(usize::MAX, |&i| i as usize));
                        }
                        let found = shard.blocks.get_mut(last.1).and_then(|(_, b)| {
                            let j = b.index_of(l)?;
                            Some((b, j))
                        });
                        match found {
                            Some((b, j)) => {
                                if b.stats[j].n as u64 + st.n as u64 >= 1 << 31 {
                                    overflow = overflow.or(Some(*k));
                                    continue;
                                }
                                b.stats[j].merge(st);
                                if with_attrs {
                                    b.ensure_attrs();
                                    b.attrs[j].merge(&pa);
                                }
                            }
                            None => pending.push(PendingVoxel {
                                block: bk,
                                local: l,
                                src: [pi as u32, i as u32],
                            }),
                        }
                        if track {
                            shard.dirty.push(*k);
                        }
                    }
                }
                if !pending.is_empty() {
                    let src = |[c, i]: [u32; 2]| {
                        let p = &partials[c as usize];
                        let at = p.attrs.get(i as usize).copied().unwrap_or_default();
                        (&p.entries[i as usize].1, at)
                    };
                    let o = shard.insert_pending(&pending, &src, with_attrs);
                    overflow = overflow.or(o);
                }
                overflow
            })
            .collect();
        self.points += points_in_world.len() as u64;
        if let Some(k) = overflow.into_iter().flatten().min() {
            return Err(VoxelMapError::CountOverflow(k));
        }
        Ok(())
    }

    /// Remove points inserted earlier with [`VoxelMap::insert`] (the same points, sensor origin
    /// and attributes). Voxels left empty are deleted. Checks first that the map holds every
    /// removed point's voxel with enough points; on error the map is unchanged.
    pub fn remove(
        &mut self,
        points_in_world: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<(), VoxelMapError> {
        let partials = self.accumulate(points_in_world, sensor_origin_in_world, attributes)?;
        // Check pass.
        let bad: Option<(VoxelKey, u32, u32)> = self
            .shards
            .par_iter()
            .enumerate()
            .filter_map(|(s, shard)| {
                let mut need: KeyMap<u64> = KeyMap::default();
                for p in &partials {
                    for i in p.bucket(s) {
                        let (k, st) = &p.entries[i];
                        *need.entry(*k).or_default() += st.n as u64;
                    }
                }
                need.into_iter()
                    .filter_map(|(k, n)| {
                        let held = shard.get(k).map_or(0, |v| v.n);
                        (n > held as u64).then_some((k, held, n.min(u32::MAX as u64) as u32))
                    })
                    .min()
            })
            .min();
        if let Some((key, held, removed)) = bad {
            return Err(VoxelMapError::RemoveMismatch { key, held, removed });
        }
        let track = self.track_changes;
        self.shards
            .par_iter_mut()
            .enumerate()
            .for_each(|(s, shard)| {
                let mut emptied: Vec<VoxelKey> = Vec::new();
                for p in &partials {
                    for i in p.bucket(s) {
                        let (k, st) = &p.entries[i];
                        let (bk, l) = (k.block(), local_of(*k));
                        let slot = shard.index.get(&bk).map_or(usize::MAX, |&i| i as usize);
                        if let Some((_, b)) = shard.blocks.get_mut(slot) {
                            if let Some(j) = b.index_of(l) {
                                b.stats[j].subtract(st);
                                if let (Some(a), Some(pa)) = (b.attrs.get_mut(j), p.attrs.get(i)) {
                                    a.subtract(pa);
                                }
                                if b.stats[j].n == 0 {
                                    emptied.push(bk);
                                }
                            }
                        }
                        if track {
                            shard.dirty.push(*k);
                        }
                    }
                }
                emptied.sort_unstable_by(VoxelKey::cmp_xyz);
                emptied.dedup();
                for bk in emptied {
                    let slot = shard.index.get(&bk).map_or(usize::MAX, |&i| i as usize);
                    if let Some((_, b)) = shard.blocks.get_mut(slot) {
                        let before = b.len();
                        b.drop_empty();
                        shard.voxels -= before - b.len();
                        if b.len() == 0 {
                            shard.remove_block(bk);
                        }
                    }
                }
            });
        self.points = self.points.saturating_sub(points_in_world.len() as u64);
        Ok(())
    }

    /// Validate and accumulate points into per-chunk statistics (parallel, deterministic).
    fn accumulate(
        &self,
        points: &[Point3<f64>],
        sensor: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<Vec<ChunkPartial>, VoxelMapError> {
        let n = points.len();
        for (name, a) in [
            ("intensity", attributes.intensity),
            ("temperature", attributes.temperature),
        ] {
            if let Some(a) = a {
                if a.len() != n {
                    return Err(VoxelMapError::AttributeLength {
                        attribute: name,
                        expected: n,
                        found: a.len(),
                    });
                }
            }
        }
        let limit = (MAX_KEY - 2) as f64 * self.voxel_size;
        let check = |index: usize, p: &Point3<f64>| -> Result<(), VoxelMapError> {
            for c in [p.x, p.y, p.z] {
                if !c.is_finite() {
                    return Err(VoxelMapError::NonFinitePoint { index });
                }
                if c.abs() >= limit {
                    return Err(VoxelMapError::OutOfRange {
                        index,
                        coordinate: c,
                        voxel_size: self.voxel_size,
                    });
                }
            }
            Ok(())
        };
        let orient = match sensor {
            Some(o) => Orient::Towards([o.x, o.y, o.z]),
            None => {
                let sums: Vec<[f64; 3]> = points
                    .par_chunks(CHUNK)
                    .map(|c| {
                        c.iter()
                            .fold([0.0; 3], |a, p| [a[0] + p.x, a[1] + p.y, a[2] + p.z])
                    })
                    .collect();
                let s = sums
                    .iter()
                    .fold([0.0; 3], |a, b| [a[0] + b[0], a[1] + b[1], a[2] + b[2]]);
                let inv = 1.0 / n.max(1) as f64;
                Orient::AwayFrom([s[0] * inv, s[1] * inv, s[2] * inv])
            }
        };
        let inv = self.inv;
        let partials: Vec<ChunkPartial> = points
            .par_chunks(CHUNK)
            .enumerate()
            .map(|(ci, pts)| {
                let r = ci * CHUNK..ci * CHUNK + pts.len();
                accumulate_chunk(
                    pts,
                    inv,
                    limit,
                    orient,
                    attributes.intensity.map(|a| &a[r.clone()]),
                    attributes.temperature.map(|a| &a[r]),
                )
            })
            .collect();
        // The chunks flag points out of range (or not finite) as they go; locate the culprit
        // only then. Nothing has touched the map yet.
        if partials.iter().any(|p| !p.in_range) {
            for (i, p) in points.iter().enumerate() {
                check(i, p)?;
            }
        }
        if let Some(o) = &sensor {
            check(usize::MAX, o)?;
        }
        Ok(partials)
    }

    /// A map of edge `2s` made by merging 2x2x2 blocks of voxels. Equals (up to rounding) the
    /// map built directly at `2s` from the same points. The result re-meshes fully on its first
    /// update.
    pub fn coarsen(&self) -> VoxelMap {
        let mut out = VoxelMap {
            voxel_size: self.voxel_size * 2.0,
            inv: self.inv * 0.5,
            shards: vec![Shard::default(); SHARDS],
            has_intensity: self.has_intensity,
            has_temperature: self.has_temperature,
            points: self.points,
            track_changes: self.track_changes,
            all_dirty: true,
            cache: KeyMap::default(),
            cache_params: None,
        };
        let with_attrs = self.has_intensity || self.has_temperature;
        let mut pending: Vec<Vec<PendingVoxel>> = vec![Vec::new(); SHARDS];
        let mut moved: Vec<Vec<(VoxelStats, AttrSums)>> = vec![Vec::new(); SHARDS];
        for (bk, b) in self.sorted_blocks() {
            for ((l, st), j) in mask_iter(&b.occ).zip(&b.stats).zip(0..) {
                let k = key_at(bk, l);
                let p = k.parent();
                let o = [
                    (k.x - 2 * p.x) as f64,
                    (k.y - 2 * p.y) as f64,
                    (k.z - 2 * p.z) as f64,
                ];
                let pb = p.block();
                let sh = shard_of_block(pb, SHARDS);
                pending[sh].push(PendingVoxel {
                    block: pb,
                    local: local_of(p),
                    src: [0, moved[sh].len() as u32],
                });
                moved[sh].push((
                    st.shifted(o).scaled(0.5),
                    b.attrs.get(j).copied().unwrap_or_default(),
                ));
            }
        }
        out.shards
            .par_iter_mut()
            .zip(pending.into_par_iter().zip(moved))
            .for_each(|(shard, (p, m))| {
                shard.insert_pending(
                    &p,
                    &|[_, i]| (&m[i as usize].0, m[i as usize].1),
                    with_attrs,
                );
            });
        out
    }

    /// Rebuild a map from raw parts (used by `load`).
    pub(crate) fn from_parts(
        voxel_size: f64,
        points: u64,
        has_intensity: bool,
        has_temperature: bool,
        voxels: Vec<(VoxelKey, VoxelStats, Option<AttrSums>)>,
    ) -> Result<Self, VoxelMapError> {
        let mut m = VoxelMap::new(voxel_size)?;
        m.points = points;
        m.has_intensity = has_intensity;
        m.has_temperature = has_temperature;
        m.all_dirty = true;
        let with_attrs = has_intensity || has_temperature;
        let mut pending: Vec<Vec<PendingVoxel>> = vec![Vec::new(); SHARDS];
        for (i, (k, _, _)) in voxels.iter().enumerate() {
            let block = k.block();
            pending[shard_of_block(block, SHARDS)].push(PendingVoxel {
                block,
                local: local_of(*k),
                src: [0, i as u32],
            });
        }
        let src = |[_, i]: [u32; 2]| {
            let (_, st, a) = &voxels[i as usize];
            (st, a.unwrap_or_default())
        };
        for (shard, p) in m.shards.iter_mut().zip(pending) {
            shard.insert_pending(&p, &src, with_attrs);
        }
        Ok(m)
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

fn accumulate_chunk(
    points: &[Point3<f64>],
    inv: f64,
    limit: f64,
    orient: Orient,
    intensity: Option<&[f32]>,
    temperature: Option<&[f32]>,
) -> ChunkPartial {
    let with_attrs = intensity.is_some() || temperature.is_some();
    let mut index: KeyMap<u32> =
        KeyMap::with_capacity_and_hasher(points.len() / 4 + 16, Default::default());
    let mut entries: Vec<(VoxelKey, VoxelStats)> = Vec::with_capacity(points.len() / 4 + 16);
    let mut attrs: Vec<AttrSums> = Vec::new();
    let (o, sign) = match orient {
        Orient::Towards(o) => (o, 1.0),
        Orient::AwayFrom(c) => (c, -1.0),
    };
    let o_scaled = [o[0] * inv, o[1] * inv, o[2] * inv];

    const RECENT_BITS: u32 = 12;
    let mut recent = vec![u32::MAX; 1 << RECENT_BITS];
    let mut cur_key = VoxelKey::new(i32::MIN, i32::MIN, i32::MIN);
    let mut cur = 0usize;
    let mut in_range = true;
    for (i, p) in points.iter().enumerate() {
        in_range &= (p.x.abs() < limit) & (p.y.abs() < limit) & (p.z.abs() < limit);
        let vx = p.x * inv;
        let vy = p.y * inv;
        let vz = p.z * inv;
        let k = VoxelKey::new(floor_i32(vx), floor_i32(vy), floor_i32(vz));
        // Branch-free key comparison: one well-predicted branch per point.
        if ((k.x ^ cur_key.x) | (k.y ^ cur_key.y) | (k.z ^ cur_key.z)) != 0 {
            cur_key = k;
            // A direct-mapped cache of recent voxels in front of the hash map: scan lines
            // revisit the voxels of the previous line.
            let h = (k.x as u32).wrapping_mul(0x9E37_79B1)
                ^ (k.y as u32).wrapping_mul(0x85EB_CA77)
                ^ (k.z as u32).wrapping_mul(0xC2B2_AE3D);
            let slot = &mut recent[(h >> (32 - RECENT_BITS)) as usize];
            match entries.get(*slot as usize) {
                Some(e) if e.0 == k => cur = *slot as usize,
                _ => {
                    cur = *index.entry(k).or_insert_with(|| {
                        entries.push((k, VoxelStats::default()));
                        if with_attrs {
                            attrs.push(AttrSums::default());
                        }
                        (entries.len() - 1) as u32
                    }) as usize;
                    *slot = cur as u32;
                }
            }
        }
        entries[cur]
            .1
            .add_local_point([vx - k.x as f64, vy - k.y as f64, vz - k.z as f64]);
        if with_attrs {
            let a = &mut attrs[cur];
            if let Some(v) = intensity {
                a.intensity += v[i] as f64;
                a.n_intensity += 1;
            }
            if let Some(v) = temperature {
                a.temperature += v[i] as f64;
                a.n_temperature += 1;
            }
        }
    }
    // One unit direction towards the sensor per voxel of this chunk, weighted by its points.
    for (k, st) in &mut entries {
        let n = st.n as f64;
        let inv_n = 1.0 / n;
        let d = [
            sign * (o_scaled[0] - k.x as f64 - st.s1[0] * inv_n),
            sign * (o_scaled[1] - k.y as f64 - st.s1[1] * inv_n),
            sign * (o_scaled[2] - k.z as f64 - st.s1[2] * inv_n),
        ];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        if len > 0.0 {
            let f = n / len;
            st.sensor = [(d[0] * f) as f32, (d[1] * f) as f32, (d[2] * f) as f32];
        }
    }

    // Bucket by shard (counting sort; order inside a bucket does not affect any sum, since a
    // key occurs once per chunk).
    let mut counts = [0u32; SHARDS + 1];
    let shard_ids: Vec<u8> = entries
        .iter()
        .map(|(k, _)| shard_of_block(k.block(), SHARDS) as u8)
        .collect();
    for &s in &shard_ids {
        counts[s as usize + 1] += 1;
    }
    for s in 0..SHARDS {
        counts[s + 1] += counts[s];
    }
    let offsets = counts;
    let mut next = counts;
    let mut order = vec![0u32; entries.len()];
    for (i, &s) in shard_ids.iter().enumerate() {
        order[next[s as usize] as usize] = i as u32;
        next[s as usize] += 1;
    }
    ChunkPartial {
        entries,
        attrs,
        order,
        offsets,
        in_range,
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    /// The block store against a plain hash map of per-voxel statistics, under inserts and
    /// removals straddling block boundaries and negative coordinates.
    #[test]
    fn block_store_matches_hash_map_oracle() {
        let mut rng = mb_core::synth::SplitMix64::new(21);
        let s = 0.1;
        let scans: Vec<Vec<Point3<f64>>> = (0..6)
            .map(|_| {
                (0..20_000)
                    .map(|_| {
                        Point3::new(
                            rng.range(-1.7, 1.3),
                            rng.range(-0.9, 0.85),
                            rng.range(-0.4, 0.45),
                        )
                    })
                    .collect()
            })
            .collect();
        let mut map = VoxelMap::new(s).unwrap();
        let mut live = vec![false; scans.len()];
        for step in 0..14 {
            let i = (rng.next_u64() % scans.len() as u64) as usize;
            if live[i] {
                map.remove(&scans[i], None, PointAttributes::default())
                    .unwrap();
            } else {
                map.insert(&scans[i], None, PointAttributes::default())
                    .unwrap();
            }
            live[i] = !live[i];
            let mut oracle: HashMap<VoxelKey, (u32, [f64; 3])> = HashMap::new();
            for (scan, _) in scans.iter().zip(&live).filter(|e| *e.1) {
                for p in scan {
                    let k = map.key_of(p);
                    let e = oracle.entry(k).or_default();
                    e.0 += 1;
                    e.1[0] += p.x / s - k.x as f64;
                    e.1[1] += p.y / s - k.y as f64;
                    e.1[2] += p.z / s - k.z as f64;
                }
            }
            assert_eq!(map.len(), oracle.len(), "step {step}");
            let all = map.voxels();
            assert!(
                all.windows(2).all(|w| w[0].0 < w[1].0),
                "voxels() not sorted"
            );
            for (k, st) in &all {
                let (n, s1) = oracle[k];
                assert_eq!(st.n, n, "{k:?}");
                for (got, want) in st.s1.iter().zip(s1) {
                    assert!((got - want).abs() < 1e-9, "{k:?}");
                }
                assert_eq!(map.get(*k), Some(st));
            }
            for _ in 0..2000 {
                let k = VoxelKey::new(
                    (rng.next_u64() % 40) as i32 - 20,
                    (rng.next_u64() % 24) as i32 - 12,
                    (rng.next_u64() % 12) as i32 - 6,
                );
                assert_eq!(map.get(k).is_some(), oracle.contains_key(&k), "{k:?}");
            }
        }
    }
}
