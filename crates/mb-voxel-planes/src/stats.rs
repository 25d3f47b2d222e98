//! Per-voxel sufficient statistics: count, first and second moments, sensor direction.

/// A voxel holds fewer than this many points (2^21 = 2,097,152): the bound under which every
/// sum of [`VoxelStats`] is exact.
pub const MAX_VOXEL_POINTS: u32 = 1 << 21;

/// The step coordinates are rounded to inside a voxel: `2^-16` of its edge.
pub const COORDINATE_STEP: f64 = 1.0 / 65536.0;

/// The step scalar attributes (intensity, temperature) are rounded to: `2^-10` of their unit.
pub const ATTRIBUTE_STEP: f64 = 1.0 / 1024.0;

/// The weight of a point's unit direction towards its sensor in [`VoxelStats::sensor`]
/// (components rounded to integers, so directions keep ~0.06°, and the sum of a voxel stays
/// below 2^31).
pub const SENSOR_WEIGHT: f64 = 1024.0;

/// `u` rounded to a multiple of [`COORDINATE_STEP`] (ties to even).
#[inline(always)]
pub fn quantize_coordinate(u: f64) -> f64 {
    (u * 65536.0).round_ties_even() * COORDINATE_STEP
}

/// `v` rounded to a multiple of [`ATTRIBUTE_STEP`] (ties to even).
#[inline(always)]
pub fn quantize_attribute(v: f64) -> f64 {
    (v * 1024.0).round_ties_even() * ATTRIBUTE_STEP
}

/// Sufficient statistics of the points in one voxel, **in voxel units relative to the voxel's
/// own minimum corner** (`u = p/s − key`, so `u ∈ [0,1)³`). Storing raw moments about the
/// corner rather than global `Σppᵀ` keeps full f64 precision at any coordinate offset: the
/// covariance is `S2/n − m mᵀ` with `m = S1/n`, all entries O(1).
///
/// **Exact.** Each coordinate is rounded to a multiple of [`COORDINATE_STEP`] (`s/65536`: 1.5
/// µm at s = 0.1 m) before it is added, so every term of `S1` is a multiple of `2^-16` and
/// every term of `S2` a multiple of `2^-32` below 1, and their sums are exact in f64 for fewer
/// than 2^21 points ([`MAX_VOXEL_POINTS`]); the sensor sum is an integer. So
/// [`VoxelStats::merge`] and [`VoxelStats::subtract`] are exact, and the statistics of a set of
/// points do not depend on the order, the grouping or the thread count in which they were
/// added or removed: inserting and removing scans leaves exactly the statistics of the points
/// that remain. Statistics kept in another frame are moved with [`VoxelStats::shifted`]
/// (exact for integer offsets). 88 bytes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VoxelStats {
    /// Number of points.
    pub n: u32,
    /// Sum of directions towards the points' sensors: per point, the unit direction from the
    /// voxel's centre to the point's sensor times [`SENSOR_WEIGHT`], each component rounded to
    /// an integer (exact sums, whatever the order or chunking of the points). Zero for points
    /// inserted without a sensor origin. Orients normals.
    pub sensor: [i32; 3],
    /// Σu (voxel units, relative to the voxel's corner).
    pub s1: [f64; 3],
    /// Σuuᵀ, upper triangle: `[xx, xy, xz, yy, yz, zz]`.
    pub s2: [f64; 6],
}

/// Per-voxel sums of the scalar attributes and the colour (kept only when some scan carried
/// them). The colour sums are integers, so they are exact under any order of insertions,
/// removals, merges and coarsening.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AttrSums {
    /// Σ intensity / reflectance.
    pub intensity: f64,
    /// Σ temperature (°C).
    pub temperature: f64,
    /// Points that carried an intensity.
    pub n_intensity: u32,
    /// Points that carried a temperature.
    pub n_temperature: u32,
    /// Σ red, green, blue (8-bit channels as the points carried them).
    pub rgb: [u64; 3],
    /// Points that carried a colour.
    pub n_rgb: u32,
}

impl AttrSums {
    /// Add another voxel's sums.
    pub fn merge(&mut self, o: &AttrSums) {
        self.intensity += o.intensity;
        self.temperature += o.temperature;
        self.n_intensity += o.n_intensity;
        self.n_temperature += o.n_temperature;
        for (a, b) in self.rgb.iter_mut().zip(o.rgb) {
            *a += b;
        }
        self.n_rgb += o.n_rgb;
    }

    /// Add one point's attributes, the scalars rounded to [`ATTRIBUTE_STEP`] (so the sums are
    /// exact).
    #[inline]
    pub fn add(
        &mut self,
        intensity: Option<f32>,
        temperature: Option<f32>,
        colour: Option<[u8; 3]>,
    ) {
        if let Some(v) = intensity {
            self.intensity += quantize_attribute(f64::from(v));
            self.n_intensity += 1;
        }
        if let Some(v) = temperature {
            self.temperature += quantize_attribute(f64::from(v));
            self.n_temperature += 1;
        }
        if let Some(c) = colour {
            for (a, b) in self.rgb.iter_mut().zip(c) {
                *a += u64::from(b);
            }
            self.n_rgb += 1;
        }
    }

    /// Remove sums previously merged (counts saturate at 0).
    pub fn subtract(&mut self, o: &AttrSums) {
        self.intensity -= o.intensity;
        self.temperature -= o.temperature;
        self.n_intensity = self.n_intensity.saturating_sub(o.n_intensity);
        self.n_temperature = self.n_temperature.saturating_sub(o.n_temperature);
        if self.n_intensity == 0 {
            self.intensity = 0.0;
        }
        if self.n_temperature == 0 {
            self.temperature = 0.0;
        }
        for (a, b) in self.rgb.iter_mut().zip(o.rgb) {
            *a = a.saturating_sub(b);
        }
        self.n_rgb = self.n_rgb.saturating_sub(o.n_rgb);
        if self.n_rgb == 0 {
            self.rgb = [0; 3];
        }
    }

    /// Mean colour (each channel rounded to the nearest integer, halves up), if any point
    /// carried one.
    pub fn mean_colour(&self) -> Option<[u8; 3]> {
        let n = u64::from(self.n_rgb);
        (n > 0).then(|| self.rgb.map(|c| ((2 * c + n) / (2 * n)).min(255) as u8))
    }

    /// Mean intensity, if any point carried one.
    pub fn mean_intensity(&self) -> Option<f32> {
        (self.n_intensity > 0).then(|| (self.intensity / self.n_intensity as f64) as f32)
    }

    /// Mean temperature, if any point carried one.
    pub fn mean_temperature(&self) -> Option<f32> {
        (self.n_temperature > 0).then(|| (self.temperature / self.n_temperature as f64) as f32)
    }
}

impl VoxelStats {
    /// Statistics of a set of points given in voxel units (`u`, relative to the corner).
    pub fn from_local_points(points: &[[f64; 3]]) -> Self {
        let mut s = Self::default();
        for u in points {
            s.add_local_point(*u);
        }
        s
    }

    /// Add one point (voxel units, relative to the corner), rounded to [`COORDINATE_STEP`].
    #[inline(always)]
    pub fn add_local_point(&mut self, u: [f64; 3]) {
        let u = u.map(quantize_coordinate);
        self.n += 1;
        self.s1[0] += u[0];
        self.s1[1] += u[1];
        self.s1[2] += u[2];
        self.s2[0] += u[0] * u[0];
        self.s2[1] += u[0] * u[1];
        self.s2[2] += u[0] * u[2];
        self.s2[3] += u[1] * u[1];
        self.s2[4] += u[1] * u[2];
        self.s2[5] += u[2] * u[2];
    }

    /// Add the statistics of another set in the same frame (the union of the two sets).
    #[inline]
    pub fn merge(&mut self, o: &VoxelStats) {
        self.n += o.n;
        for i in 0..3 {
            self.s1[i] += o.s1[i];
            // Exact for stored voxels (bounded by MAX_VOXEL_POINTS); a window of huge voxels
            // saturates, which only shortens the orientation vector.
            self.sensor[i] = self.sensor[i].saturating_add(o.sensor[i]);
        }
        for i in 0..6 {
            self.s2[i] += o.s2[i];
        }
    }

    /// Remove a subset previously merged (same frame). Returns `false`, leaving `self`
    /// unchanged, when `o` holds more points than `self`.
    pub fn subtract(&mut self, o: &VoxelStats) -> bool {
        if o.n > self.n {
            return false;
        }
        self.n -= o.n;
        if self.n == 0 {
            *self = VoxelStats::default();
            return true;
        }
        for i in 0..3 {
            self.s1[i] -= o.s1[i];
            self.sensor[i] = self.sensor[i].saturating_sub(o.sensor[i]);
        }
        for i in 0..6 {
            self.s2[i] -= o.s2[i];
        }
        true
    }

    /// The same statistics expressed in a frame whose coordinates are `u' = u + o` (e.g. `o`
    /// = neighbour key − own key, to express a neighbour in the own voxel's frame).
    #[inline]
    pub fn shifted(&self, o: [f64; 3]) -> VoxelStats {
        let n = self.n as f64;
        let s1 = self.s1;
        let s2 = &self.s2;
        VoxelStats {
            n: self.n,
            sensor: self.sensor,
            s1: [s1[0] + n * o[0], s1[1] + n * o[1], s1[2] + n * o[2]],
            s2: [
                s2[0] + 2.0 * o[0] * s1[0] + n * o[0] * o[0],
                s2[1] + o[0] * s1[1] + o[1] * s1[0] + n * o[0] * o[1],
                s2[2] + o[0] * s1[2] + o[2] * s1[0] + n * o[0] * o[2],
                s2[3] + 2.0 * o[1] * s1[1] + n * o[1] * o[1],
                s2[4] + o[1] * s1[2] + o[2] * s1[1] + n * o[1] * o[2],
                s2[5] + 2.0 * o[2] * s1[2] + n * o[2] * o[2],
            ],
        }
    }

    /// The statistics in a frame scaled by `f` (`u' = f·u`), e.g. `f = 0.5` for a voxel twice
    /// the size.
    pub fn scaled(&self, f: f64) -> VoxelStats {
        let f2 = f * f;
        VoxelStats {
            n: self.n,
            sensor: self.sensor,
            s1: self.s1.map(|v| v * f),
            s2: self.s2.map(|v| v * f2),
        }
    }

    /// Mean in voxel units (`None` when empty).
    pub fn mean(&self) -> Option<[f64; 3]> {
        if self.n == 0 {
            return None;
        }
        let inv = 1.0 / self.n as f64;
        Some([self.s1[0] * inv, self.s1[1] * inv, self.s1[2] * inv])
    }

    /// Covariance (not scatter) in voxel units², upper triangle `[xx, xy, xz, yy, yz, zz]`.
    pub fn covariance(&self) -> Option<[f64; 6]> {
        let m = self.mean()?;
        let inv = 1.0 / self.n as f64;
        let s2 = &self.s2;
        Some([
            s2[0] * inv - m[0] * m[0],
            s2[1] * inv - m[0] * m[1],
            s2[2] * inv - m[0] * m[2],
            s2[3] * inv - m[1] * m[1],
            s2[4] * inv - m[1] * m[2],
            s2[5] * inv - m[2] * m[2],
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn size_is_88_bytes() {
        assert_eq!(std::mem::size_of::<VoxelStats>(), 88);
    }

    #[test]
    fn shift_matches_recompute() {
        let pts = [[0.1, 0.2, 0.3], [0.9, 0.5, 0.1], [0.4, 0.4, 0.8]];
        let o = [1.0, -1.0, 0.0];
        let moved: Vec<[f64; 3]> = pts
            .iter()
            .map(|p| [p[0] + o[0], p[1] + o[1], p[2] + o[2]])
            .collect();
        let a = VoxelStats::from_local_points(&pts).shifted(o);
        let b = VoxelStats::from_local_points(&moved);
        for i in 0..6 {
            assert!((a.s2[i] - b.s2[i]).abs() < 1e-14);
        }
        for i in 0..3 {
            assert!((a.s1[i] - b.s1[i]).abs() < 1e-14);
        }
    }
}
