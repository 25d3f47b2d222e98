//! sRGB ↔ linear conversion: meshes carry sRGB bytes, glTF's `COLOR_0` is linear.

/// An sRGB byte to linear light as a normalised u16 (exact to invert, see
/// [`linear_to_srgb`]).
pub(crate) fn srgb_to_linear_u16(c: u8) -> u16 {
    let lin = srgb_to_linear(f64::from(c) / 255.0);
    (lin * 65535.0).round() as u16
}

/// sRGB value in `[0, 1]` to linear light (IEC 61966-2-1).
pub(crate) fn srgb_to_linear(s: f64) -> f64 {
    if s <= 0.04045 {
        s / 12.92
    } else {
        ((s + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear light in `[0, 1]` (clamped) to the nearest sRGB byte.
pub(crate) fn linear_to_srgb(l: f64) -> u8 {
    let l = l.clamp(0.0, 1.0);
    let s = if l <= 0.003_130_8 {
        l * 12.92
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0).round().clamp(0.0, 255.0) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_byte_survives_the_u16_linear_round_trip() {
        for c in 0..=255u8 {
            let back = linear_to_srgb(f64::from(srgb_to_linear_u16(c)) / 65535.0);
            assert_eq!(back, c);
        }
        assert_eq!(srgb_to_linear_u16(0), 0);
        assert_eq!(srgb_to_linear_u16(255), 65535);
    }
}
