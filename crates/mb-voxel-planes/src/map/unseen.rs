//! The points inserted without a sensor origin, summed: what orients the normals of voxels no
//! sensor saw.

use crate::key::VoxelKey;
use crate::map::chunk_partial::ChunkPartial;
use crate::stats::VoxelStats;

/// Sums of the points inserted without a sensor origin, in voxel units (`p/s = key + u`),
/// kept exactly: the keys as integers, the in-voxel offsets as the exact sums of
/// [`crate::VoxelStats::s1`]. A voxel whose statistics carry no sensor direction gets its normal
/// pointing away from these points' centroid (right for a closed object seen from outside),
/// decided when the map is meshed, so it does not depend on how the points were split into
/// inserts, streamed chunks or merged maps.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct UnseenSums {
    /// Points.
    pub count: u64,
    /// Σ key over the points.
    pub key_sum: [i128; 3],
    /// Σ u over the points (the part of `p/s` inside its voxel).
    pub offset_sum: [f64; 3],
}

impl UnseenSums {
    /// Add (`sign` 1) or take away (`sign` −1) the points of accumulated chunks.
    pub(crate) fn add_partials(&mut self, partials: &[ChunkPartial], sign: i64) {
        for p in partials {
            for (k, st) in &p.entries {
                self.add_voxel(*k, st, sign);
            }
        }
    }

    /// Add (`sign` 1) or take away (`sign` −1) the points of one voxel's statistics.
    pub(crate) fn add_voxel(&mut self, k: VoxelKey, st: &VoxelStats, sign: i64) {
        let n = i128::from(st.n);
        self.count = self.count.wrapping_add_signed(sign * i64::from(st.n));
        for (a, c) in [k.x, k.y, k.z].into_iter().enumerate() {
            self.key_sum[a] += i128::from(sign) * n * i128::from(c);
            self.offset_sum[a] += sign as f64 * st.s1[a];
        }
    }

    /// The sums of another map's unseen points added (the same voxel size and frame).
    pub(crate) fn merge(&mut self, other: &UnseenSums) {
        self.count += other.count;
        for a in 0..3 {
            self.key_sum[a] += other.key_sum[a];
            self.offset_sum[a] += other.offset_sum[a];
        }
    }

    /// The same sums in the units of voxels twice the size (for [`crate::VoxelMap::coarsen`]):
    /// `(K + O) / 2 = floor(K / 2) + (K mod 2 + O) / 2`, exactly.
    pub(crate) fn halved(&self) -> UnseenSums {
        let mut out = *self;
        for a in 0..3 {
            let k = self.key_sum[a];
            out.key_sum[a] = k.div_euclid(2);
            out.offset_sum[a] = (k.rem_euclid(2) as f64 + self.offset_sum[a]) * 0.5;
        }
        out
    }

    /// The centroid of the unseen points in voxel units, if there are any.
    pub(crate) fn centroid(&self) -> Option<[f64; 3]> {
        if self.count == 0 {
            return None;
        }
        let inv = 1.0 / self.count as f64;
        Some([0, 1, 2].map(|a| (self.key_sum[a] as f64 + self.offset_sum[a]) * inv))
    }
}
