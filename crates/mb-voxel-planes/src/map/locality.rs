//! Points in scan order or scattered: when to sort a run of points by voxel before accumulating.
//!
//! The ingest sums runs of consecutive points that share a voxel, and merges each chunk's
//! voxels into the map's blocks. Points in scan order arrive voxel by voxel; points in random
//! order (a cloud exported after filtering or merging) hit a different voxel and a different
//! block at every point, so the chunk tables hold one entry per point and the merge misses the
//! cache on every entry. Such a run is sorted by block first. The sums are exact, so the order
//! changes nothing but the speed; the decision depends only on the run's own points, so every
//! way of delivering them (one insert, a stream of runs) makes the same one.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::key::floor_i32;

/// Points looked at to decide whether a run is scattered.
const SAMPLE: usize = 4097;

/// Whether the run's consecutive points are far apart: the median distance between the
/// consecutive points of its first [`SAMPLE`] is over four voxels (scan lines step by a point
/// spacing, random order by the cloud's extent).
pub(crate) fn scattered(points: &[Point3<f64>], voxel_size: f64) -> bool {
    let sample = &points[..points.len().min(SAMPLE)];
    if sample.len() < 64 {
        return false;
    }
    let mut steps: Vec<f64> = sample
        .windows(2)
        .map(|w| (w[1] - w[0]).norm_squared())
        .collect();
    let mid = steps.len() / 2;
    let (_, median, _) = steps.select_nth_unstable_by(mid, f64::total_cmp);
    *median > (4.0 * voxel_size) * (4.0 * voxel_size)
}

/// The order that groups the points by 8×8×8 block of voxels (and by voxel inside a block):
/// a sort on a 64-bit key, a hash of the block in the high bits and the voxel's local index in
/// the low nine (ties broken by position), so the points of one block are consecutive. Points must be finite
/// and in range (`inv` = 1 / voxel size).
pub(crate) fn block_order(points: &[Point3<f64>], inv: f64) -> Vec<u32> {
    // (key, index) pairs sorted in place: the comparisons read no other memory, and the pairs
    // are distinct, so the unstable sort is deterministic.
    let mut keyed: Vec<(u64, u32)> = points
        .par_iter()
        .enumerate()
        .map(|(i, p)| {
            let k = [p.x, p.y, p.z].map(|c| floor_i32(c * inv));
            let block = k.map(|c| (c >> 3) as u32 as u64);
            let local = ((k[0] & 7) << 6 | (k[1] & 7) << 3 | (k[2] & 7)) as u64;
            let h = (block[0].wrapping_mul(0x9E37_79B9_7F4A_7C15)
                ^ block[1].wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
                ^ block[2].wrapping_mul(0x1656_67B1_9E37_79F9))
                >> 9;
            ((h << 9) | local, i as u32)
        })
        .collect();
    keyed.par_sort_unstable();
    keyed.into_iter().map(|(_, i)| i).collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use mb_core::synth::SplitMix64;

    #[test]
    fn scan_lines_are_not_scattered_and_shuffled_points_are() {
        // A scan line stepping 1 cm at 0.1 m voxels, and the same points shuffled.
        let line: Vec<Point3<f64>> = (0..20_000)
            .map(|i| Point3::new((i % 2000) as f64 * 0.01, (i / 2000) as f64 * 0.05, 0.0))
            .collect();
        assert!(!scattered(&line, 0.1));
        let mut shuffled = line.clone();
        let mut rng = SplitMix64::new(3);
        for i in (1..shuffled.len()).rev() {
            shuffled.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
        }
        assert!(scattered(&shuffled, 0.1));
    }

    #[test]
    fn block_order_groups_each_block_and_is_a_permutation() {
        let mut rng = SplitMix64::new(4);
        let pts: Vec<Point3<f64>> = (0..50_000)
            .map(|_| {
                Point3::new(
                    rng.range(-5.0, 5.0),
                    rng.range(-5.0, 5.0),
                    rng.range(-1.0, 1.0),
                )
            })
            .collect();
        let order = block_order(&pts, 10.0);
        let mut seen = order.clone();
        seen.sort_unstable();
        assert!(seen.iter().enumerate().all(|(i, &v)| v as usize == i));
        // Each block's points form one run (brute force over the runs).
        let block = |i: u32| {
            let p = pts[i as usize];
            [p.x, p.y, p.z].map(|c| floor_i32(c * 10.0) >> 3)
        };
        let mut finished = std::collections::HashSet::new();
        let mut current = block(order[0]);
        for &i in &order[1..] {
            let b = block(i);
            if b != current {
                assert!(finished.insert(current), "block {current:?} split");
                current = b;
            }
        }
    }
}
