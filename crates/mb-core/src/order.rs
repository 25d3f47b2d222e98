//! Spatial orderings shared by the meshers and the metrics.

/// Spread the low 21 bits of `v` to every third bit (bit `i` goes to bit `3i`): interleave three
/// of these, shifted by 0, 1 and 2, for a 63-bit Morton (Z-order) code of a 3-D cell.
#[inline]
pub fn morton_spread21(v: u64) -> u64 {
    let mut x = v & 0x1f_ffff;
    x = (x | x << 32) & 0x1f_0000_0000_ffff;
    x = (x | x << 16) & 0x1f_0000_ff00_00ff;
    x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
    x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
    x = (x | x << 2) & 0x1249_2492_4924_9249;
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spreads_every_bit_to_three_times_its_position() {
        let mut rng = crate::synth::SplitMix64::new(3);
        for _ in 0..1000 {
            let v = rng.next_u64();
            let mut want = 0u64;
            for i in 0..21 {
                want |= ((v >> i) & 1) << (3 * i);
            }
            assert_eq!(morton_spread21(v), want);
        }
    }
}
