//! Inserting scans and points into the map.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::block::{local_of, PendingVoxel};
use crate::error::VoxelMapError;
use crate::key::VoxelKey;
use crate::map::attributes::PointAttributes;
use crate::map::contribution::Contribution;
use crate::map::layout::{GROUPED_RUN, RUN};
use crate::map::locality::scattered;
use crate::map::voxel_map::VoxelMap;
use crate::stats::MAX_VOXEL_POINTS;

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
    /// Normals are later oriented towards the sensor. Without a sensor origin (`None`), the
    /// voxels no sensor saw get normals pointing away from the centroid of all points inserted
    /// without one (right for closed objects seen from outside); where that is ambiguous,
    /// towards +z (then +y, +x).
    ///
    /// Validates every point before changing the map: on a bad point the map is unchanged.
    pub fn insert(
        &mut self,
        points_in_world: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<(), VoxelMapError> {
        // Scattered points are grouped in longer runs (see `GROUPED_RUN`).
        let run_len = if scattered(points_in_world, self.voxel_size) {
            GROUPED_RUN
        } else {
            RUN
        };
        if points_in_world.len() <= run_len {
            return self.insert_run(points_in_world, sensor_origin_in_world, attributes);
        }
        // A large insert runs by runs of points, so its working memory stays bounded: first
        // every point is checked (the map must stay unchanged on a bad one), then each run is
        // accumulated and merged in turn — the same statistics as one pass, sums being exact.
        // A voxel reaching the count limit fails the call after the rest is added, as in one
        // pass (the runs before the one that overflowed it stay in that voxel).
        self.validate(points_in_world, sensor_origin_in_world, attributes)?;
        let mut first_error = None;
        for (ri, run) in points_in_world.chunks(run_len).enumerate() {
            let attrs = attributes.slice(ri * run_len..ri * run_len + run.len());
            if let Err(e) = self.insert_run(run, sensor_origin_in_world, attrs) {
                first_error = first_error.or(Some(e));
            }
        }
        first_error.map_or(Ok(()), Err)
    }

    /// Insert a run of at most [`RUN`] points, or [`GROUPED_RUN`] scattered ones: grouped by
    /// block straight into the blocks when it is in random order, else accumulated by chunks
    /// and merged.
    fn insert_run(
        &mut self,
        run: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<(), VoxelMapError> {
        if let Some(r) = self.insert_grouped(run, sensor_origin_in_world, attributes) {
            return r;
        }
        let c = self.contribution_of(run, sensor_origin_in_world, attributes)?;
        self.add(&c)
    }

    /// [`VoxelMap::insert`], returning what it added, so that it can be taken away again
    /// with [`VoxelMap::remove_contribution`] without keeping the points.
    pub fn insert_kept(
        &mut self,
        points_in_world: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<Contribution, VoxelMapError> {
        let mut c = self.contribution_of(points_in_world, sensor_origin_in_world, attributes)?;
        self.add(&c)?;
        // Kept for later: no slack (the chunks reserve room for a voxel per four points).
        for p in &mut c.partials {
            p.shrink_to_fit();
        }
        Ok(c)
    }

    /// The statistics `points_in_world` would add (validated; the map is not changed).
    pub(crate) fn contribution_of(
        &self,
        points_in_world: &[Point3<f64>],
        sensor_origin_in_world: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<Contribution, VoxelMapError> {
        Ok(Contribution {
            partials: self.accumulate(points_in_world, sensor_origin_in_world, attributes)?,
            points: points_in_world.len() as u64,
            with_sensor: sensor_origin_in_world.is_some(),
            with_intensity: attributes.intensity.is_some(),
            with_temperature: attributes.temperature.is_some(),
            with_colour: attributes.colour.is_some(),
        })
    }

    /// Add the statistics of a contribution (the second half of an insert, and of a merge).
    /// A voxel that would reach [`MAX_VOXEL_POINTS`] keeps its old statistics and the call
    /// fails with [`VoxelMapError::CountOverflow`] after adding the rest.
    pub(crate) fn add(&mut self, contribution: &Contribution) -> Result<(), VoxelMapError> {
        let partials = &contribution.partials;
        self.has_intensity |= contribution.with_intensity;
        self.has_temperature |= contribution.with_temperature;
        self.has_colour |= contribution.with_colour;
        if !contribution.with_sensor && contribution.points > 0 {
            self.unseen.add_partials(partials, 1);
            // The fallback orientation of every voxel no sensor saw follows these sums.
            self.mark_all_dirty();
        }
        let track = self.records_changes();
        let with_attrs = self.keeps_attrs();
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
                                if b.stats[j].n as u64 + st.n as u64 >= u64::from(MAX_VOXEL_POINTS)
                                {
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
        self.points += contribution.points;
        self.settle_changes();
        if let Some(k) = overflow.into_iter().flatten().min() {
            return Err(VoxelMapError::CountOverflow(k));
        }
        Ok(())
    }
}
