//! The sparse, incremental voxel map.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::error::VoxelMapError;
use crate::key::{floor_i32, shard_of, KeyMap, VoxelKey, MAX_KEY};
use crate::mesh::{MeshParams, Polygon};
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

#[derive(Debug, Clone, Default)]
pub(crate) struct Shard {
    pub voxels: KeyMap<VoxelStats>,
    pub attrs: KeyMap<AttrSums>,
    pub dirty: Vec<VoxelKey>,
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
    entries: Vec<(VoxelKey, VoxelStats)>,
    attrs: Vec<AttrSums>,
    offsets: [u32; SHARDS + 1],
}

impl ChunkPartial {
    fn bucket(&self, s: usize) -> std::ops::Range<usize> {
        self.offsets[s] as usize..self.offsets[s + 1] as usize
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
    pub(crate) cache: KeyMap<Polygon>,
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
        self.shards.iter().map(|s| s.voxels.len()).sum()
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
        self.shards[shard_of(key, SHARDS)].voxels.get(&key)
    }

    /// The attribute sums of one voxel.
    pub fn attributes(&self, key: VoxelKey) -> Option<&AttrSums> {
        self.shards[shard_of(key, SHARDS)].attrs.get(&key)
    }

    /// All voxels with their statistics, sorted by key.
    pub fn voxels(&self) -> Vec<(VoxelKey, VoxelStats)> {
        self.sorted_voxels()
    }

    /// All voxels copied into one array sorted by key: sort references, then gather (the
    /// window stage then streams through memory instead of chasing hash-table slots).
    pub(crate) fn sorted_voxels(&self) -> Vec<(VoxelKey, VoxelStats)> {
        let (v, order) = self.sorted_order();
        let mut out = Vec::with_capacity(v.len());
        match order {
            Some(order) => out.par_extend(order.par_iter().map(|&i| {
                let (k, s) = v[i as usize];
                (k, *s)
            })),
            None => out.par_extend(v.par_iter().map(|(k, s)| (*k, **s))),
        }
        out
    }

    /// All voxels as references, sorted by key (deterministic: keys are unique).
    pub(crate) fn sorted_refs(&self) -> Vec<(VoxelKey, &VoxelStats)> {
        match self.sorted_order() {
            (v, Some(order)) => order.into_iter().map(|i| v[i as usize]).collect(),
            (v, None) => v,
        }
    }

    /// All voxels as references in table order, and the permutation that sorts them by key
    /// (`None` when they are already sorted). Keys are packed into one `u64` by the extents of
    /// the map's bounding box and radix-sorted; a map too wide for that (over 2^64 cells in its
    /// box) or small falls back to a comparison sort.
    fn sorted_order(&self) -> (Vec<(VoxelKey, &VoxelStats)>, Option<Vec<u32>>) {
        let n = self.len();
        let mut v: Vec<(VoxelKey, &VoxelStats)> = Vec::with_capacity(n);
        for s in &self.shards {
            v.extend(s.voxels.iter().map(|(k, st)| (*k, st)));
        }
        // Bounding box from the compact copy (one pass over the tables, not two).
        let mut lo = [i32::MAX; 3];
        let mut hi = [i32::MIN; 3];
        for (k, _) in &v {
            let a = k.to_array();
            for i in 0..3 {
                lo[i] = lo[i].min(a[i]);
                hi[i] = hi[i].max(a[i]);
            }
        }
        if n == 0 {
            return (v, None);
        }
        let bits = |i: usize| 64 - ((hi[i] as i64 - lo[i] as i64) as u64).leading_zeros();
        let (bx, by, bz) = (bits(0), bits(1), bits(2));
        if bx + by + bz > 64 || n < 2048 {
            v.par_sort_unstable_by_key(|e| e.0);
            return (v, None);
        }
        let pack = |k: &VoxelKey| -> u64 {
            let x = (k.x as i64 - lo[0] as i64) as u64;
            let y = (k.y as i64 - lo[1] as i64) as u64;
            let z = (k.z as i64 - lo[2] as i64) as u64;
            // Shifts by 64 cannot occur: bx + by + bz ≤ 64 and a width-0 axis contributes 0.
            (x.checked_shl(by + bz).unwrap_or(0)) | (y.checked_shl(bz).unwrap_or(0)) | z
        };
        let mut a: Vec<(u64, u32)> = v
            .iter()
            .enumerate()
            .map(|(i, e)| (pack(&e.0), i as u32))
            .collect();
        radix_sort(&mut a, bx + by + bz);
        let order = a.into_iter().map(|(_, i)| i).collect();
        (v, Some(order))
    }

    /// Bytes of heap memory held by the map's voxel tables (statistics, keys, attribute sums,
    /// hash-table control bytes and slack, pending change lists), excluding the polygon cache.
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
                table(&s.voxels)
                    + table(&s.attrs)
                    + s.dirty.capacity() * std::mem::size_of::<VoxelKey>()
            })
            .sum::<usize>()
            + std::mem::size_of::<Self>()
    }

    /// Bytes held by the polygon cache of incremental meshing.
    pub fn cache_bytes(&self) -> usize {
        let cap = self.cache.capacity();
        (cap * 8 / 7 + 1) * (std::mem::size_of::<(VoxelKey, Polygon)>() + 1)
    }

    /// Release slack capacity of the tables.
    pub fn shrink_to_fit(&mut self) {
        for s in &mut self.shards {
            s.voxels.shrink_to_fit();
            s.attrs.shrink_to_fit();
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
                if shard.voxels.is_empty() {
                    let n: usize = partials.iter().map(|p| p.bucket(s).len()).sum();
                    shard.voxels.reserve(n);
                }
                for p in &partials {
                    for i in p.bucket(s) {
                        let (k, st) = &p.entries[i];
                        let v = shard.voxels.entry(*k).or_default();
                        if v.n as u64 + st.n as u64 >= 1 << 31 {
                            overflow = overflow.or(Some(*k));
                            continue;
                        }
                        v.merge(st);
                        if with_attrs {
                            let a = shard.attrs.entry(*k).or_default();
                            if let Some(pa) = p.attrs.get(i) {
                                a.merge(pa);
                            }
                        }
                        if track {
                            shard.dirty.push(*k);
                        }
                    }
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
                        let held = shard.voxels.get(&k).map_or(0, |v| v.n);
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
                for p in &partials {
                    for i in p.bucket(s) {
                        let (k, st) = &p.entries[i];
                        let mut empty = false;
                        if let Some(v) = shard.voxels.get_mut(k) {
                            v.subtract(st);
                            empty = v.n == 0;
                        }
                        if let (Some(a), Some(pa)) = (shard.attrs.get_mut(k), p.attrs.get(i)) {
                            a.subtract(pa);
                        }
                        if empty {
                            shard.voxels.remove(k);
                            shard.attrs.remove(k);
                        }
                        if track {
                            shard.dirty.push(*k);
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
        // Fast vectorisable pass first; locate the culprit only on failure.
        let ok = points.par_chunks(CHUNK).all(|c| {
            c.iter().fold(true, |ok, p| {
                ok & (p.x.abs() < limit) & (p.y.abs() < limit) & (p.z.abs() < limit)
            })
        });
        if !ok {
            for (i, p) in points.iter().enumerate() {
                check(i, p)?;
            }
        }
        if let Some(o) = &sensor {
            check(usize::MAX, o)?;
        }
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
        Ok(points
            .par_chunks(CHUNK)
            .enumerate()
            .map(|(ci, pts)| {
                let r = ci * CHUNK..ci * CHUNK + pts.len();
                accumulate_chunk(
                    pts,
                    inv,
                    orient,
                    attributes.intensity.map(|a| &a[r.clone()]),
                    attributes.temperature.map(|a| &a[r]),
                )
            })
            .collect())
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
        for (k, st) in self.sorted_refs() {
            let p = k.parent();
            let o = [
                (k.x - 2 * p.x) as f64,
                (k.y - 2 * p.y) as f64,
                (k.z - 2 * p.z) as f64,
            ];
            let moved = st.shifted(o).scaled(0.5);
            let shard = &mut out.shards[shard_of(p, SHARDS)];
            shard.voxels.entry(p).or_default().merge(&moved);
            if with_attrs {
                let a = shard.attrs.entry(p).or_default();
                if let Some(fa) = self.attributes(k) {
                    a.merge(fa);
                }
            }
        }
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
        for (k, st, a) in voxels {
            let shard = &mut m.shards[shard_of(k, SHARDS)];
            shard.voxels.insert(k, st);
            if let Some(a) = a {
                shard.attrs.insert(k, a);
            }
        }
        Ok(m)
    }

    /// Take the pending change lists (sorted, deduplicated); `None` when everything must be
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
        v.par_sort_unstable();
        v.dedup();
        Some(v)
    }
}

fn accumulate_chunk(
    points: &[Point3<f64>],
    inv: f64,
    orient: Orient,
    intensity: Option<&[f32]>,
    temperature: Option<&[f32]>,
) -> ChunkPartial {
    let with_attrs = intensity.is_some() || temperature.is_some();
    let mut index: KeyMap<u32> =
        KeyMap::with_capacity_and_hasher(points.len() / 8 + 16, Default::default());
    let mut entries: Vec<(VoxelKey, VoxelStats)> = Vec::with_capacity(points.len() / 8 + 16);
    let mut attrs: Vec<AttrSums> = Vec::new();
    let (o, sign) = match orient {
        Orient::Towards(o) => (o, 1.0),
        Orient::AwayFrom(c) => (c, -1.0),
    };
    let o_scaled = [o[0] * inv, o[1] * inv, o[2] * inv];

    let mut cur_key = VoxelKey::new(i32::MIN, i32::MIN, i32::MIN);
    let mut cur = 0usize;
    for (i, p) in points.iter().enumerate() {
        let vx = p.x * inv;
        let vy = p.y * inv;
        let vz = p.z * inv;
        let k = VoxelKey::new(floor_i32(vx), floor_i32(vy), floor_i32(vz));
        if k != cur_key {
            cur_key = k;
            cur = *index.entry(k).or_insert_with(|| {
                entries.push((k, VoxelStats::default()));
                if with_attrs {
                    attrs.push(AttrSums::default());
                }
                (entries.len() - 1) as u32
            }) as usize;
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
        .map(|(k, _)| shard_of(*k, SHARDS) as u8)
        .collect();
    for &s in &shard_ids {
        counts[s as usize + 1] += 1;
    }
    for s in 0..SHARDS {
        counts[s + 1] += counts[s];
    }
    let offsets = counts;
    let mut next = counts;
    let mut sorted = vec![(VoxelKey::default(), VoxelStats::default()); entries.len()];
    let mut sorted_attrs = if with_attrs {
        vec![AttrSums::default(); entries.len()]
    } else {
        Vec::new()
    };
    for (i, &s) in shard_ids.iter().enumerate() {
        let j = next[s as usize] as usize;
        next[s as usize] += 1;
        sorted[j] = entries[i];
        if with_attrs {
            sorted_attrs[j] = attrs[i];
        }
    }
    ChunkPartial {
        entries: sorted,
        attrs: sorted_attrs,
        offsets,
    }
}

/// Stable LSD radix sort of `(key, payload)` pairs on the low `bits` bits of the key, in as
/// few passes of at most 12-bit digits as cover them (24 bits: 2 passes of 12).
fn radix_sort(a: &mut Vec<(u64, u32)>, bits: u32) {
    let passes = bits.div_ceil(12).max(1);
    let d = bits.div_ceil(passes).max(1);
    let mut tmp = vec![(0u64, 0u32); a.len()];
    let mut shift = 0;
    while shift < bits {
        let mask = (1u64 << d) - 1;
        let mut count = vec![0usize; 1 << d];
        for e in a.iter() {
            count[((e.0 >> shift) & mask) as usize] += 1;
        }
        let mut sum = 0;
        for c in count.iter_mut() {
            let t = *c;
            *c = sum;
            sum += t;
        }
        for e in a.iter() {
            let b = ((e.0 >> shift) & mask) as usize;
            tmp[count[b]] = *e;
            count[b] += 1;
        }
        std::mem::swap(a, &mut tmp);
        shift += d;
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn radix_sorted_refs_match_comparison_sort() {
        let mut rng = mb_core::synth::SplitMix64::new(4);
        for spread in [3.0, 50.0, 4000.0] {
            let pts: Vec<Point3<f64>> = (0..20000)
                .map(|_| {
                    Point3::new(
                        rng.range(-spread, spread),
                        rng.range(-1.0, spread),
                        rng.range(-spread, 2.0),
                    )
                })
                .collect();
            let mut m = VoxelMap::new(0.1).unwrap();
            m.insert(&pts, None, PointAttributes::default()).unwrap();
            let got: Vec<VoxelKey> = m.sorted_refs().iter().map(|e| e.0).collect();
            let mut want: Vec<VoxelKey> = m
                .shards
                .iter()
                .flat_map(|s| s.voxels.keys().copied())
                .collect();
            want.sort();
            assert_eq!(got, want);
        }
    }
}
