//! Inserting scans and points into the map.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::block::{local_of, PendingVoxel};
use crate::error::VoxelMapError;
use crate::key::VoxelKey;
use crate::map::attributes::PointAttributes;
use crate::map::voxel_map::VoxelMap;

impl VoxelMap {
    /// Insert a scan: its world-frame points, sensor origin and attributes.
    pub fn insert_scan(&mut self, scan: &mb_core::Scan) -> Result<(), VoxelMapError> {
        self.insert(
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
}
