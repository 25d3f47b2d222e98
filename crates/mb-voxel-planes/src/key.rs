//! Integer voxel keys: `key = floor(point_in_world / s)` per axis.

use nalgebra::Point3;

/// Largest absolute voxel index the map accepts (2^30). Keeps `key ± 2` and the key arithmetic
/// of the window and of [`crate::VoxelMap::coarsen`] far from `i32` overflow.
pub const MAX_KEY: i64 = 1 << 30;

/// The integer index of one voxel of edge `s`: voxel `k` spans `[k·s, (k+1)·s)` on each axis.
///
/// Ordered **block-major**: first by the 8×8×8 block holding the voxel (`(x>>3, y>>3, z>>3)`
/// lexicographically), then by `(x, y, z)` inside the block. That is the map's storage order
/// (module `block`), so outputs sorted this way are produced without a sort; every output of
/// this crate (polygons, deltas, saved maps) is sorted in this order, so it is byte-identical
/// from run to run. [`VoxelKey::block`] and [`VoxelKey::block_major`] expose it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct VoxelKey {
    /// Index along x.
    pub x: i32,
    /// Index along y.
    pub y: i32,
    /// Index along z.
    pub z: i32,
}

impl VoxelKey {
    /// A key from its three indices.
    pub const fn new(x: i32, y: i32, z: i32) -> Self {
        Self { x, y, z }
    }

    /// The voxel holding `point_in_world` for a map whose inverse voxel size is
    /// `inv_voxel_size` (`1/s`). The caller guarantees `|p / s| < 2^30` (the map checks it).
    #[inline(always)]
    pub fn of_point(point_in_world: &Point3<f64>, inv_voxel_size: f64) -> Self {
        Self {
            x: floor_i32(point_in_world.x * inv_voxel_size),
            y: floor_i32(point_in_world.y * inv_voxel_size),
            z: floor_i32(point_in_world.z * inv_voxel_size),
        }
    }

    /// The key shifted by `(dx, dy, dz)` voxels.
    #[inline(always)]
    pub const fn offset(self, dx: i32, dy: i32, dz: i32) -> Self {
        Self {
            x: self.x + dx,
            y: self.y + dy,
            z: self.z + dz,
        }
    }

    /// The key of the voxel of edge `2s` that contains this voxel of edge `s` (floor division).
    #[inline]
    pub const fn parent(self) -> Self {
        Self {
            x: self.x >> 1,
            y: self.y >> 1,
            z: self.z >> 1,
        }
    }

    /// The voxel's minimum corner in the world frame, for voxel size `s`.
    pub fn corner_in_world(self, voxel_size: f64) -> Point3<f64> {
        Point3::new(
            self.x as f64 * voxel_size,
            self.y as f64 * voxel_size,
            self.z as f64 * voxel_size,
        )
    }

    /// The key as `[x, y, z]`.
    pub const fn to_array(self) -> [i32; 3] {
        [self.x, self.y, self.z]
    }

    /// The 8×8×8 block holding this voxel, as a key in block units (floor division by 8).
    #[inline(always)]
    pub const fn block(self) -> Self {
        Self {
            x: self.x >> 3,
            y: self.y >> 3,
            z: self.z >> 3,
        }
    }

    /// The sort key of the order: `(block x, block y, block z, local x, local y, local z)`.
    #[inline]
    pub const fn block_major(self) -> (i32, i32, i32, i32, i32, i32) {
        (
            self.x >> 3,
            self.y >> 3,
            self.z >> 3,
            self.x & 7,
            self.y & 7,
            self.z & 7,
        )
    }

    /// Lexicographic `(x, y, z)` comparison (used for block keys, whose order is that).
    #[inline]
    pub(crate) fn cmp_xyz(&self, o: &Self) -> std::cmp::Ordering {
        (self.x, self.y, self.z).cmp(&(o.x, o.y, o.z))
    }
}

impl Ord for VoxelKey {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.block_major().cmp(&o.block_major())
    }
}

impl PartialOrd for VoxelKey {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

/// `floor(v)` as `i32` for `|v| < 2^30`. Adding `1.5·2^52` rounds `v` to the nearest integer
/// and leaves it in the low mantissa bits (two's complement); one compare steps down where it
/// rounded up. Exact in the default rounding mode; avoids both a libm `floor` call on baseline
/// x86-64 and the range checks of a saturating `as` cast.
#[inline(always)]
pub(crate) fn floor_i32(v: f64) -> i32 {
    const MAGIC: f64 = 6_755_399_441_055_744.0; // 1.5 · 2^52
    let s = v + MAGIC;
    let rounded = s - MAGIC;
    (s.to_bits() as u32 as i32) - i32::from(rounded > v)
}

/// A hash map keyed by voxel (Fx hashing).
pub(crate) type KeyMap<V> = std::collections::HashMap<VoxelKey, V, rustc_hash::FxBuildHasher>;

/// Which of the map's shards a block (key in block units, [`VoxelKey::block`]) lives in: a
/// hash of the block, so consecutive scan points usually land in one shard. The shard count
/// is fixed ([`crate::map::SHARDS`]); it never depends on the thread count.
#[inline(always)]
pub(crate) fn shard_of_block(b: VoxelKey, shards: usize) -> usize {
    let bx = b.x as u32;
    let by = b.y as u32;
    let bz = b.z as u32;
    let h = bx
        .wrapping_mul(0x9E37_79B1)
        .wrapping_add(by.wrapping_mul(0x85EB_CA77))
        .wrapping_add(bz.wrapping_mul(0xC2B2_AE3D));
    ((h ^ (h >> 15)) as usize) & (shards - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_matches_std() {
        for &v in &[
            0.0,
            -0.0,
            0.5,
            -0.5,
            -1.0,
            1.0,
            -1e-300,
            12345.999,
            -12345.0001,
            1e9,
            -1e9,
        ] {
            assert_eq!(floor_i32(v), v.floor() as i32, "{v}");
        }
        let mut rng = mb_core::synth::SplitMix64::new(8);
        for _ in 0..200_000 {
            let scale = [1.0, 1e3, 1e6, 1.07e9][(rng.next_u64() % 4) as usize];
            let v = rng.range(-scale, scale);
            assert_eq!(floor_i32(v), v.floor() as i32, "{v}");
            let i = (rng.next_u64() % (1 << 31)) as i64 - (1 << 30);
            for w in [
                i as f64,
                (i as f64).next_up(),
                (i as f64).next_down(),
                i as f64 + 0.5,
            ] {
                if w.abs() < (1u64 << 30) as f64 {
                    assert_eq!(floor_i32(w), w.floor() as i32, "{w}");
                }
            }
        }
        assert_eq!(VoxelKey::new(-1, 0, 3).parent(), VoxelKey::new(-1, 0, 1));
        assert_eq!(VoxelKey::new(-2, -3, 5).parent(), VoxelKey::new(-1, -2, 2));
    }

    #[test]
    fn order_is_block_major() {
        let mut rng = mb_core::synth::SplitMix64::new(5);
        let mut keys: Vec<VoxelKey> = (0..3000)
            .map(|_| {
                let mut r = || (rng.next_u64() % 40) as i32 - 20;
                VoxelKey::new(r(), r(), r())
            })
            .collect();
        keys.sort();
        for w in keys.windows(2) {
            let (a, b) = (w[0], w[1]);
            let (ba, bb) = (a.block(), b.block());
            assert!(ba.cmp_xyz(&bb).is_lt() || ba == bb && a.cmp_xyz(&b).is_le());
        }
        assert_eq!(VoxelKey::new(-1, 0, 0).block(), VoxelKey::new(-1, 0, 0));
        assert!(VoxelKey::new(7, 7, 7) < VoxelKey::new(0, 0, 8));
    }
}
