//! Removing scans and points from the map.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::block::local_of;
use crate::error::VoxelMapError;
use crate::key::{KeyMap, VoxelKey};
use crate::map::attributes::PointAttributes;
use crate::map::contribution::Contribution;
use crate::map::voxel_map::VoxelMap;

impl VoxelMap {
    /// Remove a scan inserted earlier (pass the same scan).
    pub fn remove_scan(&mut self, scan: &mb_core::Scan) -> Result<(), VoxelMapError> {
        self.remove(
            &scan.cloud.positions,
            scan.sensor_origin_in_world,
            PointAttributes::of_cloud(&scan.cloud),
        )
    }

    /// Remove points inserted earlier with [`VoxelMap::insert`] (the same points, sensor origin
    /// and attributes). Voxels left empty are deleted. Checks first that the map holds every
    /// removed point's voxel with enough points; on error the map is unchanged. The statistics
    /// are exact sums, so the map is left exactly as if the points had never been inserted.
    pub fn remove(
        &mut self,
        points_in_world: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<(), VoxelMapError> {
        let c = self.contribution_of(points_in_world, sensor_origin_in_world, attributes)?;
        self.remove_contribution(&c)
    }

    /// Take away what [`VoxelMap::insert_kept`] added (as [`VoxelMap::remove`] does with the
    /// points). Checks first that the map holds it; on error the map is unchanged.
    pub fn remove_contribution(
        &mut self,
        contribution: &Contribution,
    ) -> Result<(), VoxelMapError> {
        let partials = &contribution.partials;
        // Check pass.
        let bad: Option<(VoxelKey, u32, u32)> = self
            .shards
            .par_iter()
            .enumerate()
            .filter_map(|(s, shard)| {
                let mut need: KeyMap<u64> = KeyMap::default();
                for p in partials {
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
        let track = self.records_changes();
        self.shards
            .par_iter_mut()
            .enumerate()
            .for_each(|(s, shard)| {
                let mut emptied: Vec<VoxelKey> = Vec::new();
                for p in partials {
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
        self.points = self.points.saturating_sub(contribution.points);
        if !contribution.with_sensor && contribution.points > 0 {
            self.unseen.add_partials(partials, -1);
            // The fallback orientation of every voxel no sensor saw follows these sums.
            self.mark_all_dirty();
        }
        self.settle_changes();
        Ok(())
    }
}
