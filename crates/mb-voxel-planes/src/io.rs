//! Compact binary map files.
//!
//! Layout (little-endian), version 4: a 120-byte header — magic `MBVOXMAP`, format version
//! (u32), flags (u32: bit 0 intensity, bit 1 temperature, bit 2 colour, bit 3 [`FLAG_PART`]),
//! voxel size (f64), voxel count (u64),
//! point count (u64), then the sums of the points inserted without a sensor origin (count u64,
//! Σ key 3×i128, Σ in-voxel offset 3×f64) — then one record per voxel sorted by key
//! (block-major, [`VoxelKey`]'s order) — key (3×i32), count (u32), sensor sum (3×i32), Σu
//! (3×f64), Σuuᵀ (6×f64): 100 bytes; plus 24 bytes of scalar attribute sums (2×f64, 2×u32)
//! when the intensity or temperature flag is set, plus 28 bytes of colour sums (Σ red, green,
//! blue as 3×u64, count u32) when the colour flag is set — and a trailing 64-bit checksum of
//! everything before it. The count is checked against the file length before anything is
//! allocated.
//!
//! Version 3 is version 4 without colour. Versions 1 and 2 are read too: a 40-byte header (no unseen sums) and the sensor sum as
//! 3×f32 unit-direction sums, which are rescaled to [`SENSOR_WEIGHT`] and rounded; version 1
//! records are sorted by `(x, y, z)` instead of block-major. Their moments were not rounded to
//! [`crate::stats::COORDINATE_STEP`], so removals from a loaded old map are exact only to
//! rounding.

use std::path::Path;

use crate::block::{key_at, mask_iter};
use crate::error::VoxelMapError;
use crate::key::{VoxelKey, MAX_KEY};
use crate::map::unseen::UnseenSums;
use crate::map::VoxelMap;
use crate::stats::{AttrSums, VoxelStats, MAX_VOXEL_POINTS, SENSOR_WEIGHT};

/// First eight bytes of every map file.
pub const MAGIC: &[u8; 8] = b"MBVOXMAP";
/// The format version this build writes. It also reads versions 1 and 2 (see the module doc).
pub const FORMAT_VERSION: u32 = 4;
/// Header bytes of versions 1 and 2.
const HEADER_V2: usize = 40;
/// Header bytes of version 3: the version-2 header and the unseen sums.
const HEADER: usize = HEADER_V2 + 8 + 48 + 24;
const RECORD: usize = 100;
/// Header flag of a part of a partitioned map (a tile with its halo, a global part:
/// [`crate::partition`]): its unseen sums are those of the whole map, so their count exceeds
/// the part's own points. Set exactly when it does; without it such a count is damage.
pub const FLAG_PART: u32 = 8;
const ATTR_RECORD: usize = 24;
const COLOUR_RECORD: usize = 28;

/// The 64-bit checksum a map file ends with, over every byte before it (exposed so tools that
/// edit or fuzz map files can re-seal them).
pub fn checksum(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0x243F_6A88_85A3_08D3;
    let mut chunks = bytes.chunks_exact(8);
    for c in &mut chunks {
        let mut w = [0u8; 8];
        w.copy_from_slice(c);
        h = (h.rotate_left(5) ^ u64::from_le_bytes(w)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
    for &b in chunks.remainder() {
        h = (h.rotate_left(5) ^ b as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
    h ^ (h >> 29)
}

impl VoxelMap {
    /// Serialise to bytes (the file format above).
    pub fn to_bytes(&self) -> Vec<u8> {
        let (hi, ht) = self.has_attributes();
        let hc = self.has_colour();
        let with_attrs = hi || ht;
        let count = self.len();
        let rec = record_len(hi || ht, hc);
        let mut b = Vec::with_capacity(HEADER + count * rec + 8);
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        let part = if self.unseen.count > self.point_count() {
            FLAG_PART
        } else {
            0
        };
        b.extend_from_slice(
            &(u32::from(hi) | (u32::from(ht) << 1) | (u32::from(hc) << 2) | part).to_le_bytes(),
        );
        b.extend_from_slice(&self.voxel_size().to_le_bytes());
        b.extend_from_slice(&(count as u64).to_le_bytes());
        b.extend_from_slice(&self.point_count().to_le_bytes());
        let unseen = &self.unseen;
        b.extend_from_slice(&unseen.count.to_le_bytes());
        for v in unseen.key_sum {
            b.extend_from_slice(&v.to_le_bytes());
        }
        for v in unseen.offset_sum {
            b.extend_from_slice(&v.to_le_bytes());
        }
        // Block by block in key order, each block's voxels in local (= key) order.
        let voxels = self.sorted_blocks().into_iter().flat_map(|(bk, blk)| {
            mask_iter(&blk.occ)
                .enumerate()
                .map(move |(j, l)| (key_at(bk, l), &blk.stats[j], blk.attrs.get(j)))
        });
        for (k, s, a) in voxels {
            for v in k.to_array() {
                b.extend_from_slice(&v.to_le_bytes());
            }
            b.extend_from_slice(&s.n.to_le_bytes());
            for v in s.sensor {
                b.extend_from_slice(&v.to_le_bytes());
            }
            for v in s.s1.iter().chain(&s.s2) {
                b.extend_from_slice(&v.to_le_bytes());
            }
            let a = a.copied().unwrap_or_default();
            if with_attrs {
                b.extend_from_slice(&a.intensity.to_le_bytes());
                b.extend_from_slice(&a.temperature.to_le_bytes());
                b.extend_from_slice(&a.n_intensity.to_le_bytes());
                b.extend_from_slice(&a.n_temperature.to_le_bytes());
            }
            if hc {
                for c in a.rgb {
                    b.extend_from_slice(&c.to_le_bytes());
                }
                b.extend_from_slice(&a.n_rgb.to_le_bytes());
            }
        }
        let c = checksum(&b);
        b.extend_from_slice(&c.to_le_bytes());
        b
    }

    /// Write the map to `path` atomically ([`mb_atomic::write`]: a temporary file in the same
    /// folder, fsync, rename; nothing is left behind on error).
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), VoxelMapError> {
        let path = path.as_ref();
        let io = |source| VoxelMapError::Io {
            action: "cannot write",
            path: path.to_path_buf(),
            source,
        };
        mb_atomic::write_bytes(path, &self.to_bytes())
            .map(drop)
            .map_err(io)
    }

    /// Read a map written by [`VoxelMap::save`]. Foreign, truncated or damaged files give a
    /// typed error naming the file. The loaded map re-meshes fully on its first update.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, VoxelMapError> {
        let path = path.as_ref();
        let bytes = std::fs::read(path).map_err(|source| VoxelMapError::Io {
            action: "cannot read",
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_bytes(&bytes, path)
    }

    /// Parse the bytes of a map file; `path` only names the source in errors.
    pub fn from_bytes(b: &[u8], path: &Path) -> Result<Self, VoxelMapError> {
        let p = || path.to_path_buf();
        let corrupt = |reason: String| VoxelMapError::Corrupt { path: p(), reason };
        // 1. Magic, then the shortest header any version has (so the version can be read).
        if b.len() < 8 || &b[..8] != MAGIC {
            return Err(VoxelMapError::NotAVoxelMap { path: p() });
        }
        if b.len() < HEADER_V2 + 8 {
            return Err(VoxelMapError::Truncated {
                path: p(),
                voxels: 0,
                expected: (HEADER_V2 + 8) as u64,
                found: b.len() as u64,
            });
        }
        // Little-endian readers at a byte offset; every offset they are given below lies
        // inside `b`, which the length checks before each use guarantee.
        let u32_at = |o: usize| u32::from_le_bytes([b[o], b[o + 1], b[o + 2], b[o + 3]]);
        let u64_at = |o: usize| {
            let mut w = [0u8; 8];
            w.copy_from_slice(&b[o..o + 8]);
            u64::from_le_bytes(w)
        };
        let f64_at = |o: usize| f64::from_bits(u64_at(o));
        // 2. The version decides the header's length (40 bytes before version 3, 120 after).
        let version = u32_at(8);
        if !(1..=FORMAT_VERSION).contains(&version) {
            return Err(VoxelMapError::UnsupportedVersion {
                path: p(),
                found: version,
                supported: FORMAT_VERSION,
            });
        }
        let header = if version >= 3 { HEADER } else { HEADER_V2 };
        if b.len() < header + 8 {
            return Err(VoxelMapError::Truncated {
                path: p(),
                voxels: 0,
                expected: (header + 8) as u64,
                found: b.len() as u64,
            });
        }
        // 3. Header fields. The record length follows from the attribute flags, so the file
        // length must be exactly header + count records + checksum: checked before anything
        // is allocated (a damaged count cannot ask for a huge vector), and in u128 so that no
        // count overflows the product.
        let flags = u32_at(12);
        let known = if version >= 4 { 7 | FLAG_PART } else { 3 };
        if flags & !known != 0 {
            return Err(corrupt(format!(
                "unknown header flags {flags:#x} for version {version}"
            )));
        }
        let part = flags & FLAG_PART != 0;
        let (hi, ht, hc) = (flags & 1 != 0, flags & 2 != 0, flags & 4 != 0);
        let rec = record_len(hi || ht, hc);
        let voxel_size = f64_at(16);
        let count = u64_at(24);
        let points = u64_at(32);
        let expected = (count as u128) * rec as u128 + (header + 8) as u128;
        if expected != b.len() as u128 {
            return Err(VoxelMapError::Truncated {
                path: p(),
                voxels: count,
                expected: expected.min(u64::MAX as u128) as u64,
                found: b.len() as u64,
            });
        }
        // 4. The checksum over everything before it, then the values the checksum cannot
        // vouch for (a file sealed by a tool with a bad voxel size).
        let body = b.len() - 8;
        if checksum(&b[..body]) != u64_at(body) {
            return Err(corrupt("checksum mismatch".into()));
        }
        if !(voxel_size.is_finite() && voxel_size > 0.0) {
            return Err(corrupt(format!(
                "voxel size {voxel_size} is not a positive number"
            )));
        }
        // Every voxel corner (key ± 2) must be a finite world coordinate: a voxel size near
        // f64::MAX passed the check above and meshed to infinite vertices (found by fuzzing).
        if !((MAX_KEY + 2) as f64 * voxel_size).is_finite() {
            return Err(corrupt(format!(
                "voxel size {voxel_size:e} m is too large: voxel corners would overflow"
            )));
        }
        // 5. Version 3's sums of the points inserted without a sensor origin (older files have
        // none: such points were not tracked).
        let unseen =
            if version >= 3 {
                let i128_at = |o: usize| {
                    let mut w = [0u8; 16];
                    w.copy_from_slice(&b[o..o + 16]);
                    i128::from_le_bytes(w)
                };
                let u = UnseenSums {
                    count: u64_at(HEADER_V2),
                    key_sum: [0, 1, 2].map(|a| i128_at(HEADER_V2 + 8 + 16 * a)),
                    offset_sum: [0, 1, 2].map(|a| f64_at(HEADER_V2 + 56 + 8 * a)),
                };
                // A part of a partitioned map carries the whole map's unseen sums (more points
                // than its own voxels hold); any other map's are a subset of its points.
                if !u.offset_sum.iter().all(|v| v.is_finite()) || (u.count > points) != part {
                    return Err(corrupt(format!(
                    "the sums of the points without a sensor are damaged ({} of {points} points{})",
                    u.count,
                    if part { ", flagged as a part of a larger map" } else { "" }
                )));
                }
                u
            } else {
                UnseenSums::default()
            };
        // 6. The records: each key in range and strictly after the previous one (block-major
        // order; version 1 wrote (x, y, z) order), a count the exact sums allow, finite sums.
        // The counts must add up to the header's point count.
        let mut voxels = Vec::with_capacity(count as usize);
        let mut prev: Option<VoxelKey> = None;
        let mut total: u64 = 0;
        for i in 0..count as usize {
            let o = header + i * rec;
            let key = VoxelKey::new(u32_at(o) as i32, u32_at(o + 4) as i32, u32_at(o + 8) as i32);
            if key.to_array().iter().any(|&v| (v as i64).abs() >= MAX_KEY) {
                return Err(corrupt(format!("voxel {i} has key {key:?} out of range")));
            }
            let in_order = |q: VoxelKey| {
                if version == 1 {
                    q.cmp_xyz(&key).is_lt()
                } else {
                    q < key
                }
            };
            if prev.is_some_and(|q| !in_order(q)) {
                return Err(corrupt(format!(
                    "voxel {i} ({key:?}) is not in increasing key order"
                )));
            }
            prev = Some(key);
            let n = u32_at(o + 12);
            let s1 = [0, 1, 2].map(|j| f64_at(o + 28 + 8 * j));
            let s2 = [0, 1, 2, 3, 4, 5].map(|j| f64_at(o + 52 + 8 * j));
            if n == 0 || n >= MAX_VOXEL_POINTS {
                return Err(corrupt(format!(
                    "voxel {i} has point count {n} (1 to 2^21 − 1 are valid)"
                )));
            }
            let sensor = if version >= 3 {
                [0, 1, 2].map(|j| u32_at(o + 16 + 4 * j) as i32)
            } else {
                let old = [0, 1, 2].map(|j| f32::from_bits(u32_at(o + 16 + 4 * j)));
                if !old.iter().all(|v| v.is_finite()) {
                    return Err(corrupt(format!("voxel {i} holds a non-finite value")));
                }
                // Sums of unit directions weighted by points: rescale to the integer weight.
                old.map(|v| (f64::from(v) * SENSOR_WEIGHT).round() as i32)
            };
            if !s1.iter().chain(&s2).all(|v| v.is_finite()) {
                return Err(corrupt(format!("voxel {i} holds a non-finite value")));
            }
            total += n as u64;
            let attrs = if rec > RECORD {
                let mut s = AttrSums::default();
                let mut a = o + RECORD;
                if hi || ht {
                    s.intensity = f64_at(a);
                    s.temperature = f64_at(a + 8);
                    s.n_intensity = u32_at(a + 16);
                    s.n_temperature = u32_at(a + 20);
                    a += ATTR_RECORD;
                }
                if !(s.intensity.is_finite() && s.temperature.is_finite()) {
                    return Err(corrupt(format!(
                        "voxel {i} holds a non-finite attribute sum"
                    )));
                }
                if hc {
                    s.rgb = [0, 1, 2].map(|j| u64_at(a + 8 * j));
                    s.n_rgb = u32_at(a + 24);
                    if s.n_rgb > n || s.rgb.iter().any(|c| *c > 255 * u64::from(s.n_rgb)) {
                        return Err(corrupt(format!(
                            "voxel {i} has colour sums {:?} of {} points (of {n}): more than 255 a point",
                            s.rgb, s.n_rgb
                        )));
                    }
                }
                Some(s)
            } else {
                None
            };
            voxels.push((key, VoxelStats { n, sensor, s1, s2 }, attrs));
        }
        if total != points {
            return Err(corrupt(format!(
                "voxel counts sum to {total} but the header says {points} points"
            )));
        }
        // 7. Build the blocks from the sorted records (the map re-meshes fully on its first
        // update: nothing of a mesh is stored).
        VoxelMap::from_parts(voxel_size, points, hi, ht, hc, unseen, voxels)
    }
}

/// Bytes of one voxel's record: the moments, then the scalar attribute and the colour sums
/// when the map keeps them.
fn record_len(scalars: bool, colour: bool) -> usize {
    RECORD + if scalars { ATTR_RECORD } else { 0 } + if colour { COLOUR_RECORD } else { 0 }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn reads_version_1_files_sorted_by_xyz() {
        // A version-1 file: the 40-byte header, f32 unit-direction sensor sums, (x, y, z) order.
        let mut rng = mb_core::synth::SplitMix64::new(12);
        let pts: Vec<Point3<f64>> = (0..5000)
            .map(|_| {
                Point3::new(
                    rng.range(-3.0, 3.0),
                    rng.range(-3.0, 3.0),
                    rng.range(-1.0, 1.0),
                )
            })
            .collect();
        let mut map = VoxelMap::new(0.25).unwrap();
        map.insert(&pts, None, crate::PointAttributes::default())
            .unwrap();
        let v3 = map.to_bytes();
        let n = map.len();
        let mut recs: Vec<Vec<u8>> = (0..n)
            .map(|i| {
                let mut r = v3[HEADER + i * RECORD..HEADER + (i + 1) * RECORD].to_vec();
                for j in 0..3 {
                    let o = 16 + 4 * j;
                    let v = i32::from_le_bytes([r[o], r[o + 1], r[o + 2], r[o + 3]]);
                    let old = (f64::from(v) / SENSOR_WEIGHT) as f32;
                    r[o..o + 4].copy_from_slice(&old.to_le_bytes());
                }
                r
            })
            .collect();
        let key = |r: &[u8]| {
            let i = |o: usize| i32::from_le_bytes([r[o], r[o + 1], r[o + 2], r[o + 3]]);
            (i(0), i(4), i(8))
        };
        recs.sort_by_key(|r| key(r));
        let mut v1 = v3[..HEADER_V2].to_vec();
        v1[8..12].copy_from_slice(&1u32.to_le_bytes());
        for r in &recs {
            v1.extend_from_slice(r);
        }
        let c = checksum(&v1);
        v1.extend_from_slice(&c.to_le_bytes());
        let back = VoxelMap::from_bytes(&v1, Path::new("old.vmap")).unwrap();
        // The points carried no sensor, so the sensor sums are zero and survive the rescaling.
        assert_eq!(back.voxels(), map.voxels());
        // The same records in version-1 order are out of order for version 2.
        v1[8..12].copy_from_slice(&2u32.to_le_bytes());
        let l = v1.len() - 8;
        let c = checksum(&v1[..l]);
        v1[l..].copy_from_slice(&c.to_le_bytes());
        let e = VoxelMap::from_bytes(&v1, Path::new("old.vmap")).unwrap_err();
        assert!(e.to_string().contains("increasing key order"), "{e}");
    }

    #[test]
    fn reads_version_3_files_and_refuses_colour_in_them() {
        let pts: Vec<Point3<f64>> = (0..2000)
            .map(|i| Point3::new((i % 50) as f64 * 0.02, (i / 50) as f64 * 0.02, 0.1))
            .collect();
        let colour: Vec<[u8; 3]> = (0..2000).map(|i| [i as u8, 7, 200]).collect();
        let mut plain = VoxelMap::new(0.25).unwrap();
        plain
            .insert(&pts, None, crate::PointAttributes::default())
            .unwrap();
        let reseal = |mut b: Vec<u8>, version: u32| {
            b[8..12].copy_from_slice(&version.to_le_bytes());
            let l = b.len() - 8;
            let c = checksum(&b[..l]);
            b[l..].copy_from_slice(&c.to_le_bytes());
            b
        };
        // Version 3 is version 4 without colour.
        let v3 = reseal(plain.to_bytes(), 3);
        let back = VoxelMap::from_bytes(&v3, Path::new("v3.vxm")).unwrap();
        assert_eq!(back.voxels(), plain.voxels());
        let mut coloured = VoxelMap::new(0.25).unwrap();
        let a = crate::PointAttributes {
            colour: Some(&colour),
            ..crate::PointAttributes::default()
        };
        coloured.insert(&pts, None, a).unwrap();
        let b = coloured.to_bytes();
        assert_eq!(
            b.len(),
            plain.to_bytes().len() + coloured.len() * COLOUR_RECORD
        );
        let back = VoxelMap::from_bytes(&b, Path::new("c.vxm")).unwrap();
        assert!(back.has_colour());
        for (k, _) in coloured.voxels() {
            assert_eq!(back.attributes(k), coloured.attributes(k));
        }
        let e = VoxelMap::from_bytes(&reseal(b.clone(), 3), Path::new("c.vxm")).unwrap_err();
        assert!(e.to_string().contains("unknown header flags"), "{e}");
        // A colour sum above 255 a point is refused.
        let mut bad = b;
        let o = HEADER + RECORD;
        bad[o..o + 8].copy_from_slice(&u64::MAX.to_le_bytes());
        let e = VoxelMap::from_bytes(&reseal(bad, 4), Path::new("c.vxm")).unwrap_err();
        assert!(e.to_string().contains("colour sums"), "{e}");
    }
}
