//! Integer voxel keys: `key = floor(point_in_world / s)` per axis.

use nalgebra::Point3;

/// Largest absolute voxel index the map accepts (2^30). Keeps `key ± 2` and the key arithmetic
/// of the window and of [`crate::VoxelMap::coarsen`] far from `i32` overflow.
pub const MAX_KEY: i64 = 1 << 30;

/// The integer index of one voxel of edge `s`: voxel `k` spans `[k·s, (k+1)·s)` on each axis.
///
/// Ordered lexicographically by `(x, y, z)`; every output of this crate (polygons, deltas,
/// saved maps) is sorted in this order, so it is byte-identical from run to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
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
}

/// `floor(v)` as `i32` for `|v| < 2^30`: truncate, then step down for negative fractions.
/// (Avoids a libm `floor` call on baseline x86-64.)
#[inline(always)]
pub(crate) fn floor_i32(v: f64) -> i32 {
    let t = v as i64;
    (t - i64::from((t as f64) > v)) as i32
}

/// A hash map keyed by voxel (Fx hashing).
pub(crate) type KeyMap<V> = std::collections::HashMap<VoxelKey, V, rustc_hash::FxBuildHasher>;

/// Which of the map's shards a key lives in: a hash of its 8x8x8 block, so consecutive scan
/// points usually land in one shard. The shard count is fixed ([`crate::map::SHARDS`]); it
/// never depends on the thread count.
#[inline(always)]
pub(crate) fn shard_of(k: VoxelKey, shards: usize) -> usize {
    let bx = (k.x >> 3) as u32;
    let by = (k.y >> 3) as u32;
    let bz = (k.z >> 3) as u32;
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
        assert_eq!(VoxelKey::new(-1, 0, 3).parent(), VoxelKey::new(-1, 0, 1));
        assert_eq!(VoxelKey::new(-2, -3, 5).parent(), VoxelKey::new(-1, -2, 2));
    }
}
