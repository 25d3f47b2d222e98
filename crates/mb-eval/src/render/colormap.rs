//! Perceptual colour maps.
//!
//! Piecewise-linear in sRGB through evenly spaced stops of matplotlib's `viridis` and
//! `inferno` (van der Walt & Smith, CC0); nine to ten stops keep the maximum deviation from
//! the 256-entry tables to a few levels of 255, well below what the eye separates in a render.

use serde::Serialize;

/// A colour map from `[0, 1]` to sRGB.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub enum Colormap {
    /// Dark blue → green → yellow; perceptually uniform, colour-blind safe (the default).
    #[default]
    Viridis,
    /// Black → purple → orange → pale yellow; good for temperature.
    Inferno,
    /// Black → white.
    Gray,
}

const VIRIDIS: [[u8; 3]; 9] = [
    [0x44, 0x01, 0x54],
    [0x47, 0x2d, 0x7b],
    [0x3b, 0x52, 0x8b],
    [0x2c, 0x72, 0x8e],
    [0x21, 0x91, 0x8c],
    [0x28, 0xae, 0x80],
    [0x5e, 0xc9, 0x62],
    [0xad, 0xdc, 0x30],
    [0xfd, 0xe7, 0x25],
];

const INFERNO: [[u8; 3]; 10] = [
    [0x00, 0x00, 0x04],
    [0x1b, 0x0c, 0x41],
    [0x4a, 0x0c, 0x6b],
    [0x78, 0x1c, 0x6d],
    [0xa5, 0x2c, 0x60],
    [0xcf, 0x44, 0x46],
    [0xed, 0x69, 0x25],
    [0xfb, 0x9b, 0x06],
    [0xf7, 0xd1, 0x3d],
    [0xfc, 0xff, 0xa4],
];

/// Colour of values that are NaN.
pub const NAN_COLOR: [u8; 3] = [160, 160, 160];

impl Colormap {
    /// Colour at `t`, clamped to `[0, 1]`; [`NAN_COLOR`] for NaN.
    pub fn map(self, t: f64) -> [u8; 3] {
        if t.is_nan() {
            return NAN_COLOR;
        }
        let t = t.clamp(0.0, 1.0);
        let stops: &[[u8; 3]] = match self {
            Colormap::Viridis => &VIRIDIS,
            Colormap::Inferno => &INFERNO,
            Colormap::Gray => {
                let g = (t * 255.0).round() as u8;
                return [g, g, g];
            }
        };
        let x = t * (stops.len() - 1) as f64;
        let i = (x.floor() as usize).min(stops.len() - 2);
        let f = x - i as f64;
        let (a, b) = (stops[i], stops[i + 1]);
        let mix = |k: usize| (a[k] as f64 + f * (b[k] as f64 - a[k] as f64)).round() as u8;
        [mix(0), mix(1), mix(2)]
    }

    /// Colour of `value` in the range `[min, max]` (the middle colour when `max <= min`).
    pub fn map_range(self, value: f64, min: f64, max: f64) -> [u8; 3] {
        if max > min {
            self.map((value - min) / (max - min))
        } else if value.is_nan() {
            NAN_COLOR
        } else {
            self.map(0.5)
        }
    }

    /// Lower-case name (`viridis`, `inferno`, `gray`).
    pub fn name(self) -> &'static str {
        match self {
            Colormap::Viridis => "viridis",
            Colormap::Inferno => "inferno",
            Colormap::Gray => "gray",
        }
    }
}

/// A robust colour range: the `lo_pct` and `hi_pct` percentiles (0–100) of the finite values,
/// so a few outliers do not wash out the map. `None` when no value is finite.
pub fn robust_range(values: &[f32], lo_pct: f64, hi_pct: f64) -> Option<(f64, f64)> {
    let mut v: Vec<f64> = values
        .iter()
        .map(|&x| x as f64)
        .filter(|x| x.is_finite())
        .collect();
    if v.is_empty() {
        return None;
    }
    v.sort_unstable_by(f64::total_cmp);
    let at = |p: f64| v[((p / 100.0).clamp(0.0, 1.0) * (v.len() - 1) as f64).round() as usize];
    Some((at(lo_pct), at(hi_pct)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn endpoints_and_monotone_luminance() {
        assert_eq!(Colormap::Viridis.map(0.0), VIRIDIS[0]);
        assert_eq!(Colormap::Viridis.map(1.0), VIRIDIS[8]);
        assert_eq!(Colormap::Inferno.map(2.0), INFERNO[9]);
        assert_eq!(Colormap::Gray.map(f64::NAN), NAN_COLOR);
        for cm in [Colormap::Viridis, Colormap::Inferno, Colormap::Gray] {
            let lum =
                |c: [u8; 3]| 0.2126 * c[0] as f64 + 0.7152 * c[1] as f64 + 0.0722 * c[2] as f64;
            let mut last = -1.0;
            for i in 0..=100 {
                let l = lum(cm.map(i as f64 / 100.0));
                assert!(l >= last - 1.5, "{} not monotone at {i}", cm.name());
                last = l;
            }
        }
        assert_eq!(
            robust_range(&[5.0, 1.0, f32::NAN, 3.0], 0.0, 100.0),
            Some((1.0, 5.0))
        );
    }
}
