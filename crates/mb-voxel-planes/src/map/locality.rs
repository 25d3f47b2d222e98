//! Points in scan order or scattered: when to sort a run of points by voxel before accumulating.
//!
//! The ingest sums runs of consecutive points that share a voxel, and merges each chunk's
//! voxels into the map's blocks. Points in scan order arrive voxel by voxel; points in random
//! order (a cloud exported after filtering or merging) hit a different voxel and a different
//! block at every point, so the chunk tables hold one entry per point and the merge misses the
//! cache on every entry. Such a run is grouped by block first. The sums are exact, so the order
//! changes nothing but the speed.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::key::{floor_i32, shard_of_block, VoxelKey};
use crate::map::attributes::PointAttributes;
use crate::map::layout::SHARDS;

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

/// Buckets of the counting sort: 2^16, far more than the blocks a run touches, so a bucket
/// holds one block's points (the few hash collisions only mix two blocks in a bucket). The
/// buckets run shard by shard (`SHARD_BITS` high bits: the block's shard), so each of the
/// map's shards gets one range of the grouped points.
const BUCKET_BITS: u32 = 16;
const SHARD_BITS: u32 = SHARDS.trailing_zeros();

/// The points of a run grouped by 8×8×8 block of voxels, with their attributes: a stable
/// counting sort on a hash of the block (two linear passes that move each point once), so
/// each block's points are consecutive and in their original order (`inv` = 1 / voxel size).
/// Grouping needs every coordinate finite and below `limit` in magnitude; [`BlockGrouped::new`]
/// checks that in its key pass and gives `None` otherwise. The arrays are
/// [`GroupingBuffers`]' and stay there for the next run.
pub(crate) struct BlockGrouped<'a> {
    pub points: &'a [Point3<f64>],
    /// Where each shard's points start in `points` (and one past the last).
    pub shard_start: [usize; SHARDS + 1],
    intensity: Option<&'a [f32]>,
    temperature: Option<&'a [f32]>,
    colour: Option<&'a [mb_core::Rgb]>,
}

/// The arrays of [`BlockGrouped`], kept from run to run: a run's arrays are tens of
/// megabytes, and allocating them afresh for every run costs a page fault every 4 KiB (half
/// the system time of a shuffled ingest) wherever the allocator hands freed memory back.
#[derive(Default)]
pub(crate) struct GroupingBuffers {
    buckets: Vec<u16>,
    start: Vec<usize>,
    at: Vec<usize>,
    points: Vec<Point3<f64>>,
    intensity: Vec<f32>,
    temperature: Vec<f32>,
    colour: Vec<mb_core::Rgb>,
}

/// Working memory, not state: a clone of a map starts without it.
impl Clone for GroupingBuffers {
    fn clone(&self) -> Self {
        Self::default()
    }
}

impl std::fmt::Debug for GroupingBuffers {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "GroupingBuffers({} points)", self.points.capacity())
    }
}

impl<'a> BlockGrouped<'a> {
    pub(crate) fn new(
        points: &[Point3<f64>],
        inv: f64,
        limit: f64,
        attributes: PointAttributes<'_>,
        buffers: &'a mut GroupingBuffers,
    ) -> Option<Self> {
        let GroupingBuffers {
            buckets,
            start,
            at,
            points: grouped,
            intensity,
            temperature,
            colour,
        } = buffers;
        buckets.clear();
        buckets.resize(points.len(), 0);
        buckets
            .par_iter_mut()
            .zip(points.par_iter())
            .try_for_each(|(bucket, p)| {
                let c = [p.x, p.y, p.z];
                // NaN fails the comparison too.
                if !c.iter().all(|v| v.abs() < limit) {
                    return None;
                }
                let b = c.map(|v| floor_i32(v * inv) >> 3);
                let shard = shard_of_block(VoxelKey::new(b[0], b[1], b[2]), SHARDS) as u64;
                let b = b.map(|v| v as u32 as u64);
                let h = b[0].wrapping_mul(0x9E37_79B9_7F4A_7C15)
                    ^ b[1].wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
                    ^ b[2].wrapping_mul(0x1656_67B1_9E37_79F9);
                let low = h >> (64 - (BUCKET_BITS - SHARD_BITS));
                *bucket = ((shard << (BUCKET_BITS - SHARD_BITS)) | low) as u16;
                Some(())
            })?;
        start.clear();
        start.resize(1 << BUCKET_BITS, 0);
        for &b in buckets.iter() {
            start[b as usize] += 1;
        }
        let mut next = 0;
        for s in start.iter_mut() {
            let count = *s;
            *s = next;
            next += count;
        }
        let shard_start = std::array::from_fn(|s| {
            start
                .get(s << (BUCKET_BITS - SHARD_BITS))
                .copied()
                .unwrap_or(points.len())
        });
        Some(BlockGrouped {
            points: permute_into(points, buckets, start, at, grouped),
            shard_start,
            intensity: attributes
                .intensity
                .map(|v| permute_into(v, buckets, start, at, intensity)),
            temperature: attributes
                .temperature
                .map(|v| permute_into(v, buckets, start, at, temperature)),
            colour: attributes
                .colour
                .map(|v| permute_into(v, buckets, start, at, colour)),
        })
    }

    pub(crate) fn attributes(&self) -> PointAttributes<'_> {
        PointAttributes {
            intensity: self.intensity,
            temperature: self.temperature,
            colour: self.colour,
        }
    }
}

/// `values` moved to their buckets' ranges (`start`: each bucket's first position), in order,
/// into `out` (`at`: scratch for the next position of each bucket).
fn permute_into<'a, T: Copy>(
    values: &[T],
    buckets: &[u16],
    start: &[usize],
    at: &mut Vec<usize>,
    out: &'a mut Vec<T>,
) -> &'a [T] {
    at.clear();
    at.extend_from_slice(start);
    // Every position is written below (the buckets' ranges tile `0..n`), so only a longer
    // run than the last needs new elements.
    out.truncate(values.len());
    if let Some(&first) = values.first() {
        out.resize(values.len(), first);
    }
    for (v, &b) in values.iter().zip(buckets) {
        out[at[b as usize]] = *v;
        at[b as usize] += 1;
    }
    out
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
    fn grouping_keeps_every_point_and_makes_each_block_one_run() {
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
        let intensity: Vec<f32> = (0..pts.len()).map(|i| i as f32).collect();
        let attributes = PointAttributes {
            intensity: Some(&intensity),
            temperature: None,
            colour: None,
        };
        // A point out of range (or not finite) is refused, not grouped.
        let mut buffers = GroupingBuffers::default();
        let mut bad = pts.clone();
        bad[49_999].z = f64::NAN;
        assert!(BlockGrouped::new(&bad, 10.0, 1e6, attributes, &mut buffers).is_none());
        bad[49_999].z = 2e6;
        assert!(BlockGrouped::new(&bad, 10.0, 1e6, attributes, &mut buffers).is_none());
        // Buffers left longer by an earlier run group a shorter run as fresh ones do.
        let longer: Vec<Point3<f64>> = pts.iter().chain(&pts).map(|p| p * 0.5).collect();
        let twice: Vec<f32> = intensity.iter().chain(&intensity).map(|v| -v).collect();
        let longer_attributes = PointAttributes {
            intensity: Some(&twice),
            ..attributes
        };
        BlockGrouped::new(&longer, 10.0, 1e6, longer_attributes, &mut buffers).unwrap();
        let mut fresh = GroupingBuffers::default();
        let expected = BlockGrouped::new(&pts, 10.0, 1e6, attributes, &mut fresh).unwrap();
        let (expected_points, expected_start) = (expected.points.to_vec(), expected.shard_start);
        let expected_intensity = expected.intensity.map(<[f32]>::to_vec);
        let grouped = BlockGrouped::new(&pts, 10.0, 1e6, attributes, &mut buffers).unwrap();
        assert_eq!(grouped.points, &expected_points[..]);
        assert_eq!(grouped.shard_start, expected_start);
        assert_eq!(grouped.intensity.map(<[f32]>::to_vec), expected_intensity);
        // A permutation, the attributes moved with their points (the intensity is the index).
        let order: Vec<usize> = grouped
            .intensity
            .unwrap()
            .iter()
            .map(|&v| v as usize)
            .collect();
        let mut seen = order.clone();
        seen.sort_unstable();
        assert!(seen.iter().enumerate().all(|(i, &v)| v == i));
        assert!(order.iter().zip(grouped.points).all(|(&i, p)| pts[i] == *p));
        // Each block's points form one run, in their original order (brute force over runs;
        // a bucket shared by two blocks would show as a split block).
        let block = |p: &Point3<f64>| [p.x, p.y, p.z].map(|c| floor_i32(c * 10.0) >> 3);
        let mut finished = std::collections::HashSet::new();
        let mut current = block(&grouped.points[0]);
        let mut splits = 0;
        for (w, p) in order.windows(2).zip(&grouped.points[1..]) {
            let b = block(p);
            if b != current {
                splits += usize::from(!finished.insert(current));
                current = b;
            } else {
                assert!(w[0] < w[1], "not stable");
            }
        }
        assert!(splits <= 2, "{splits} blocks split");
    }
}
