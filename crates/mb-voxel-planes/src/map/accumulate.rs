//! Validating points and accumulating them into per-chunk voxel statistics.

use nalgebra::Point3;
use rayon::prelude::*;

use crate::error::VoxelMapError;
use crate::key::{floor_i32, KeyMap, VoxelKey, MAX_KEY};
use crate::map::attributes::PointAttributes;
use crate::map::chunk_partial::ChunkPartial;
use crate::map::layout::{CHUNK, RUN};
use crate::map::locality::{scattered, BlockGrouped, GroupingBuffers};
use crate::map::voxel_map::VoxelMap;
use crate::stats::{AttrSums, VoxelStats, SENSOR_WEIGHT};

impl VoxelMap {
    /// Check every point (finite, within the key range), the sensor origin and the attribute
    /// lengths, as [`VoxelMap::accumulate`] does, without accumulating.
    pub(crate) fn validate(
        &self,
        points: &[Point3<f64>],
        sensor: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<(), VoxelMapError> {
        self.check_attribute_lengths(points.len(), attributes)?;
        let limit = (MAX_KEY - 2) as f64 * self.voxel_size;
        let bad = points.par_iter().position_first(|p| {
            [p.x, p.y, p.z]
                .iter()
                .any(|c| c.is_nan() || c.abs() >= limit)
        });
        if let Some(index) = bad {
            self.check_point(index, &points[index])?;
        }
        if let Some(o) = &sensor {
            self.check_point(usize::MAX, o)?;
        }
        Ok(())
    }

    /// The attribute arrays hold one value per point.
    pub(crate) fn check_attribute_lengths(
        &self,
        n: usize,
        attributes: PointAttributes<'_>,
    ) -> Result<(), VoxelMapError> {
        for (name, a) in [
            ("intensity", attributes.intensity.map(<[f32]>::len)),
            ("temperature", attributes.temperature.map(<[f32]>::len)),
            ("colour", attributes.colour.map(<[mb_core::Rgb]>::len)),
        ] {
            if let Some(a) = a {
                if a != n {
                    return Err(VoxelMapError::AttributeLength {
                        attribute: name,
                        expected: n,
                        found: a,
                    });
                }
            }
        }
        Ok(())
    }

    /// The error for point `index` (`usize::MAX`: the sensor origin), if it is not finite or
    /// not within the key range.
    pub(crate) fn check_point(&self, index: usize, p: &Point3<f64>) -> Result<(), VoxelMapError> {
        let limit = (MAX_KEY - 2) as f64 * self.voxel_size;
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
    }

    /// Validate and accumulate points into per-chunk statistics (parallel, deterministic).
    pub(crate) fn accumulate(
        &self,
        points: &[Point3<f64>],
        sensor: Option<Point3<f64>>,
        attributes: PointAttributes<'_>,
    ) -> Result<Vec<ChunkPartial>, VoxelMapError> {
        let n = points.len();
        self.check_attribute_lengths(n, attributes)?;
        let limit = (MAX_KEY - 2) as f64 * self.voxel_size;
        // The sensor in voxel units (the orientation of points without one is settled at
        // meshing time, from the map's sums of such points: `UnseenSums`).
        let towards = sensor.map(|o| [o.x * self.inv, o.y * self.inv, o.z * self.inv]);
        let inv = self.inv;
        let chunks_of = |pts: &[Point3<f64>], attrs: PointAttributes<'_>| -> Vec<ChunkPartial> {
            pts.par_chunks(CHUNK)
                .enumerate()
                .map(|(ci, c)| {
                    let a = attrs.slice(ci * CHUNK..ci * CHUNK + c.len());
                    accumulate_chunk(c, inv, limit, towards, a)
                })
                .collect()
        };
        let mut partials: Vec<ChunkPartial> = Vec::with_capacity(n.div_ceil(CHUNK));
        let mut buffers = GroupingBuffers::default();
        for (ri, run) in points.chunks(RUN).enumerate() {
            let attrs = attributes.slice(ri * RUN..ri * RUN + run.len());
            // A scattered run (points in random order) is accumulated grouped by block; the
            // sums are exact, so only the speed changes. Grouping needs every point finite and
            // in range: otherwise the run stays as it is and the check below finds the culprit.
            let grouped = scattered(run, self.voxel_size)
                .then(|| BlockGrouped::new(run, inv, limit, attrs, &mut buffers))
                .flatten();
            match grouped {
                Some(g) => partials.extend(chunks_of(g.points, g.attributes())),
                None => partials.extend(chunks_of(run, attrs)),
            }
        }
        // The chunks flag points out of range (or not finite) as they go; locate the culprit
        // only then. Nothing has touched the map yet.
        if partials.iter().any(|p| !p.in_range) {
            for (i, p) in points.iter().enumerate() {
                self.check_point(i, p)?;
            }
        }
        if let Some(o) = &sensor {
            self.check_point(usize::MAX, o)?;
        }
        Ok(partials)
    }
}

pub(crate) fn accumulate_chunk(
    points: &[Point3<f64>],
    inv: f64,
    limit: f64,
    towards: Option<[f64; 3]>,
    attributes: PointAttributes<'_>,
) -> ChunkPartial {
    let with_attrs = attributes.any();
    let PointAttributes {
        intensity,
        temperature,
        colour,
    } = attributes;
    let mut index: KeyMap<u32> =
        KeyMap::with_capacity_and_hasher(points.len() / 4 + 16, Default::default());
    let mut entries: Vec<(VoxelKey, VoxelStats)> = Vec::with_capacity(points.len() / 4 + 16);
    let mut attrs: Vec<AttrSums> = Vec::new();
    const RECENT_BITS: u32 = 12;
    let mut recent = vec![u32::MAX; 1 << RECENT_BITS];
    let mut cur_key = VoxelKey::new(i32::MIN, i32::MIN, i32::MIN);
    let mut cur = 0usize;
    let mut in_range = true;
    for (i, p) in points.iter().enumerate() {
        in_range &= (p.x.abs() < limit) & (p.y.abs() < limit) & (p.z.abs() < limit);
        let vx = p.x * inv;
        let vy = p.y * inv;
        let vz = p.z * inv;
        let k = VoxelKey::new(floor_i32(vx), floor_i32(vy), floor_i32(vz));
        // Branch-free key comparison: one well-predicted branch per point.
        if ((k.x ^ cur_key.x) | (k.y ^ cur_key.y) | (k.z ^ cur_key.z)) != 0 {
            cur_key = k;
            // A direct-mapped cache of recent voxels in front of the hash map: scan lines
            // revisit the voxels of the previous line.
            let h = (k.x as u32).wrapping_mul(0x9E37_79B1)
                ^ (k.y as u32).wrapping_mul(0x85EB_CA77)
                ^ (k.z as u32).wrapping_mul(0xC2B2_AE3D);
            let slot = &mut recent[(h >> (32 - RECENT_BITS)) as usize];
            match entries.get(*slot as usize) {
                Some(e) if e.0 == k => cur = *slot as usize,
                _ => {
                    cur = *index.entry(k).or_insert_with(|| {
                        entries.push((k, VoxelStats::default()));
                        if with_attrs {
                            attrs.push(AttrSums::default());
                        }
                        (entries.len() - 1) as u32
                    }) as usize;
                    *slot = cur as u32;
                }
            }
        }
        entries[cur]
            .1
            .add_local_point([vx - k.x as f64, vy - k.y as f64, vz - k.z as f64]);
        if with_attrs {
            attrs[cur].add(
                intensity.map(|v| v[i]),
                temperature.map(|v| v[i]),
                colour.map(|v| v[i]),
            );
        }
    }
    // The unit direction from the voxel's centre towards the sensor, rounded to integers and
    // weighted by the points (see `VoxelStats::sensor`): it depends on the voxel and the
    // sensor only, so the sums are exact whatever the order and chunking of the points.
    if let Some(o) = towards {
        for (k, st) in &mut entries {
            set_sensor(st, *k, o);
        }
    }

    ChunkPartial::bucketed(entries, attrs, in_range)
}

/// Set `st.sensor` to its points' sum of directions towards the sensor at `towards` (voxel
/// units): the unit direction from the voxel's centre, times [`SENSOR_WEIGHT`], rounded, times
/// the points (see `VoxelStats::sensor`).
pub(crate) fn set_sensor(st: &mut VoxelStats, k: VoxelKey, towards: [f64; 3]) {
    let d = [
        towards[0] - k.x as f64 - 0.5,
        towards[1] - k.y as f64 - 0.5,
        towards[2] - k.z as f64 - 0.5,
    ];
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    if len > 0.0 {
        let f = SENSOR_WEIGHT / len;
        st.sensor = d.map(|c| (c * f).round() as i32 * st.n as i32);
    }
}
