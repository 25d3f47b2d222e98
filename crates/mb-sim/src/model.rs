//! What a sensor measures along one ray: detection, noise, mixed pixels, spurious returns.
//!
//! - **Detection** (range-dependent density and dropout). The echo power of a diffuse target
//!   falls as `ρ·cos θ / r²` (reflectance ρ, incidence θ, range r), so the range at which half
//!   of the shots are detected grows as `√(ρ cos θ)`: `r½ = r_ref·√(ρ cos θ / ρ_ref)`, and the
//!   detection probability is `1 / (1 + (r / r½)^k)`. Dark and glancing surfaces thin out with
//!   range, as in real scans. Beyond `grazing_max_deg` nothing returns; from `grazing_start_deg`
//!   the probability falls quadratically to 0 on top of that.
//! - **Noise** (range- and incidence-dependent): Gaussian along the ray with
//!   `σ = σ₀ + σ₁·r + σ₂·r² + δ·r·tan θ / √12`, the last term the spread of ranges across the
//!   beam footprint (divergence δ) on a tilted surface.
//! - **Mixed pixels** at depth edges: when a neighbouring ray hits another surface at a range
//!   that differs by more than [`MeasurementModel::edge_jump_m`], the footprint straddles the edge with probability
//!   `min(1, δ / step)·mixed_pixel_share` and the return lands anywhere between the two ranges.
//! - **Isolated returns**: a share of the rays returns from dust, insects or spray somewhere in
//!   front of the target (or in empty space), uniformly in range.
//! - **No-return readings**: some sensors report a ray without an echo at their maximum range
//!   (SICK LMS does): `max_range_reports` is the share of the shots at a surface that return no
//!   detectable echo (too dark, too far, too oblique) which do, `open_sky_reports` the share of
//!   those that hit nothing at all.

/// The measurement model of one sensor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeasurementModel {
    /// Returns closer than this are dropped (metres).
    pub min_range_m: f64,
    /// No return beyond this (metres).
    pub max_range_m: f64,
    /// `σ₀` of the range noise (metres).
    pub noise_sigma_m: f64,
    /// `σ₁`: noise growth per metre of range.
    pub noise_per_metre: f64,
    /// `σ₂`: noise growth per square metre of range.
    pub noise_per_metre_squared: f64,
    /// Full beam divergence (radians).
    pub beam_divergence_rad: f64,
    /// `r_ref`: range at which half of the shots at a target of reflectance `ρ_ref` at normal
    /// incidence are detected (metres).
    pub detection_range_m: f64,
    /// `ρ_ref` of [`Self::detection_range_m`].
    pub detection_reflectance: f64,
    /// `k`: steepness of the detection fall-off.
    pub detection_steepness: f64,
    /// Incidence angle from the surface normal where grazing dropout starts (degrees).
    pub grazing_start_deg: f64,
    /// Incidence angle at and beyond which every return is dropped (degrees).
    pub grazing_max_deg: f64,
    /// Scale of the mixed-pixel probability at depth edges (0 disables mixed pixels).
    pub mixed_pixel_share: f64,
    /// Share of rays that return from a spurious scatterer in front of the target.
    pub isolated_return_share: f64,
    /// Spurious returns lie within this range (metres).
    pub isolated_return_max_range_m: f64,
    /// Share of the undetected shots at a surface reported at the maximum range.
    pub max_range_reports: f64,
    /// Share of the shots that hit nothing reported at the maximum range.
    pub open_sky_reports: f64,
    /// Range resolution of the output (metres); 0 for none.
    pub range_resolution_m: f64,
}

impl MeasurementModel {
    /// A Riegl VZ-400-like model: 1.5–350 m, σ 3 mm (the stated precision) rising to ~5 mm at
    /// 100 m, 0.35 mrad divergence, half-detection at 350 m for ρ = 0.9 (160 m at ρ = 0.2, the
    /// data sheet's ranges), grazing dropout 75°–88°, a spurious-return share of 2·10⁻⁴.
    pub fn riegl_vz400() -> Self {
        Self {
            min_range_m: 1.5,
            max_range_m: 350.0,
            noise_sigma_m: 0.003,
            noise_per_metre: 2.0e-5,
            noise_per_metre_squared: 0.0,
            beam_divergence_rad: 0.00035,
            detection_range_m: 350.0,
            detection_reflectance: 0.9,
            detection_steepness: 8.0,
            grazing_start_deg: 75.0,
            grazing_max_deg: 88.0,
            mixed_pixel_share: 1.0,
            isolated_return_share: 2e-4,
            isolated_return_max_range_m: 60.0,
            max_range_reports: 0.0,
            open_sky_reports: 0.0,
            range_resolution_m: 0.0,
        }
    }

    /// A SICK LMS 2xx-like model (time of flight, 32 m mode): 0.1–32.77 m, σ 12 mm, 0.25°
    /// divergence (a footprint of 4.4 cm at 10 m, so edges mix), half-detection at 30 m for
    /// ρ = 0.1, half of the undetected shots at a surface reported at 32.77 m (none into open
    /// sky), millimetre output.
    pub fn sick_lms() -> Self {
        Self {
            min_range_m: 0.08,
            max_range_m: 32.77,
            noise_sigma_m: 0.012,
            noise_per_metre: 0.0,
            noise_per_metre_squared: 0.0,
            beam_divergence_rad: 0.0044,
            detection_range_m: 30.0,
            detection_reflectance: 0.1,
            detection_steepness: 8.0,
            grazing_start_deg: 80.0,
            grazing_max_deg: 89.0,
            mixed_pixel_share: 1.0,
            isolated_return_share: 2e-3,
            isolated_return_max_range_m: 32.0,
            max_range_reports: 0.5,
            open_sky_reports: 0.0,
            range_resolution_m: 0.001,
        }
    }

    /// A Velodyne HDL-like model: 1–120 m, σ 5 mm + 0.4 mm per metre (plane-fit residuals of
    /// the KITTI sweep: 5 mm within 8 m, 8 mm at 8–15 m; the data sheet's "< 2 cm" is a bound),
    /// 2 mrad divergence, half-detection at 120 m for ρ = 0.8 (≈ 50 m on ρ = 0.1 pavement, the
    /// data sheet's figures), grazing dropout 80°–89°, a third of the footprint-straddling
    /// edge rays mixed (the strongest echo wins more often than not: about 4 % of a KITTI-like
    /// sweep's points are mixed).
    pub fn velodyne() -> Self {
        Self {
            min_range_m: 1.0,
            max_range_m: 120.0,
            noise_sigma_m: 0.005,
            noise_per_metre: 0.0004,
            noise_per_metre_squared: 0.0,
            beam_divergence_rad: 0.002,
            detection_range_m: 120.0,
            detection_reflectance: 0.8,
            detection_steepness: 6.0,
            grazing_start_deg: 80.0,
            grazing_max_deg: 89.0,
            mixed_pixel_share: 0.3,
            isolated_return_share: 5e-4,
            isolated_return_max_range_m: 30.0,
            max_range_reports: 0.0,
            open_sky_reports: 0.0,
            range_resolution_m: 0.002,
        }
    }

    /// A Kinect v1-like model: 0.5–4.5 m, axial noise `1.2 mm + 1.9 mm·(z − 0.4 m)²` (Nguyen,
    /// Izadi and Lovell, 3DIMPVT 2012), half-detection at 4.5 m for ρ = 0.5, grazing dropout
    /// 70°–85°, no mixed pixels (structured light matches windows of the speckle pattern: an
    /// edge pixel gets one side's depth or none, unlike time-of-flight cameras).
    pub fn kinect() -> Self {
        // 0.0012 + 0.0019 (z − 0.4)² = 0.001504 − 0.00152 z + 0.0019 z².
        Self {
            min_range_m: 0.5,
            max_range_m: 4.5,
            noise_sigma_m: 0.001504,
            noise_per_metre: -0.00152,
            noise_per_metre_squared: 0.0019,
            beam_divergence_rad: 0.0017,
            detection_range_m: 4.5,
            detection_reflectance: 0.5,
            detection_steepness: 10.0,
            grazing_start_deg: 70.0,
            grazing_max_deg: 85.0,
            mixed_pixel_share: 0.0,
            isolated_return_share: 0.0,
            isolated_return_max_range_m: 0.0,
            max_range_reports: 0.0,
            open_sky_reports: 0.0,
            range_resolution_m: 0.0,
        }
    }

    /// Standard deviation of the range noise at `range` and incidence cosine `cos_incidence`.
    pub fn noise_sigma(&self, range: f64, cos_incidence: f64) -> f64 {
        let base = self.noise_sigma_m
            + self.noise_per_metre * range
            + self.noise_per_metre_squared * range * range;
        let c = cos_incidence.clamp(0.087, 1.0); // tan θ capped at 85°
        let tan = (1.0 - c * c).sqrt() / c;
        base.max(0.0) + self.beam_divergence_rad * range * tan / 12f64.sqrt()
    }

    /// Probability that a shot at `range` on a target of reflectance `albedo` at incidence
    /// cosine `cos_incidence` is detected (grazing dropout included).
    pub fn detection_probability(&self, range: f64, albedo: f64, cos_incidence: f64) -> f64 {
        let cos_max = self.grazing_max_deg.to_radians().cos();
        let cos_start = self.grazing_start_deg.to_radians().cos();
        if cos_incidence <= cos_max {
            return 0.0;
        }
        let grazing = if cos_incidence < cos_start {
            let f = (cos_start - cos_incidence) / (cos_start - cos_max);
            1.0 - f * f
        } else {
            1.0
        };
        let power = (albedo * cos_incidence / self.detection_reflectance).max(1e-12);
        let half_range = self.detection_range_m * power.sqrt();
        grazing / (1.0 + (range / half_range).powf(self.detection_steepness))
    }

    /// Range difference between neighbouring rays above which their footprints straddle a
    /// depth edge: five noise deviations plus 2 cm.
    pub fn edge_jump_m(&self, range: f64) -> f64 {
        5.0 * self.noise_sigma(range, 1.0) + 0.02
    }

    /// Probability that a ray at a depth edge returns a mixed range, given the angular step
    /// between rays.
    pub fn mixed_pixel_probability(&self, angular_step_rad: f64) -> f64 {
        if angular_step_rad <= 0.0 {
            return 0.0;
        }
        (self.beam_divergence_rad / angular_step_rad).min(1.0) * self.mixed_pixel_share
    }

    /// A range rounded to the output resolution.
    pub fn quantise_range(&self, range: f64) -> f64 {
        if self.range_resolution_m > 0.0 {
            (range / self.range_resolution_m).round() * self.range_resolution_m
        } else {
            range
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detection_follows_the_data_sheet() {
        let m = MeasurementModel::riegl_vz400();
        assert!((m.detection_probability(350.0, 0.9, 1.0) - 0.5).abs() < 1e-12);
        // ρ = 0.2 at normal incidence: half-detection at 350·√(0.2/0.9) = 165 m.
        let r20 = 350.0 * (0.2f64 / 0.9).sqrt();
        assert!((m.detection_probability(r20, 0.2, 1.0) - 0.5).abs() < 1e-12);
        assert!(m.detection_probability(20.0, 0.3, 1.0) > 0.999);
        assert_eq!(
            m.detection_probability(20.0, 0.3, 88f64.to_radians().cos()),
            0.0
        );
        let mid = m.detection_probability(20.0, 0.3, 81.5f64.to_radians().cos());
        assert!(mid > 0.5 && mid < 0.9, "{mid}");
    }

    #[test]
    fn noise_grows_with_range_and_incidence() {
        let k = MeasurementModel::kinect();
        // Nguyen et al.: 1.2 mm at 0.4 m, 1.2 + 1.9·1.6² ≈ 6.1 mm at 2 m (normal incidence).
        let along = |z: f64| k.noise_sigma(z, 1.0);
        assert!((along(0.4) - 0.0012).abs() < 1e-9);
        assert!((along(2.0) - (0.0012 + 0.0019 * 1.6 * 1.6)).abs() < 1e-9);
        let v = MeasurementModel::riegl_vz400();
        assert!(v.noise_sigma(100.0, 1.0) > v.noise_sigma(10.0, 1.0));
        assert!(v.noise_sigma(50.0, 0.3) > v.noise_sigma(50.0, 1.0));
        assert!((v.quantise_range(1.23456) - 1.23456).abs() < 1e-15);
        let s = MeasurementModel::sick_lms();
        assert!((s.quantise_range(1.23456) - 1.235).abs() < 1e-12);
        // SICK footprint 0.25° against a 0.5° step: half of the edge rays mix.
        assert!((s.mixed_pixel_probability(0.5f64.to_radians()) - 0.504).abs() < 0.01);
    }
}
