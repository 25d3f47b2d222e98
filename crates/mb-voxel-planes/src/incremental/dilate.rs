//! Dilating a block's change mask by one voxel along an axis, with the spill into the
//! neighbouring blocks.

use crate::block::Mask;

/// Dilate a mask by one voxel along one axis (`axis` 0 = x, 1 = y, 2 = z): set voxels spread
/// to `+e` when `up` and to `−e` when `down`, i.e. `out(v) = m(v) ∨ (up ∧ m(v − e)) ∨
/// (down ∧ m(v + e))`.
/// Returns the mask inside the block and the spill into the block below (`-e`) and above (`+e`).
pub(crate) fn dilate_axis(m: &Mask, axis: usize, down: bool, up: bool) -> (Mask, Mask, Mask) {
    let mut inner = *m;
    let mut below = [0u64; 8];
    let mut above = [0u64; 8];
    match axis {
        0 => {
            for w in 0..8 {
                if up && w > 0 {
                    inner[w] |= m[w - 1];
                }
                if down && w < 7 {
                    inner[w] |= m[w + 1];
                }
            }
            if up {
                above[0] = m[7];
            }
            if down {
                below[7] = m[0];
            }
        }
        1 => {
            for w in 0..8 {
                if up {
                    inner[w] |= m[w] << 8;
                    above[w] = m[w] >> 56;
                }
                if down {
                    inner[w] |= m[w] >> 8;
                    below[w] = m[w] << 56;
                }
            }
        }
        _ => {
            const LZ0: u64 = 0x0101_0101_0101_0101;
            const LZ7: u64 = LZ0 << 7;
            for w in 0..8 {
                if up {
                    inner[w] |= (m[w] << 1) & !LZ0;
                    above[w] = (m[w] & LZ7) >> 7;
                }
                if down {
                    inner[w] |= (m[w] >> 1) & !LZ7;
                    below[w] = (m[w] & LZ0) << 7;
                }
            }
        }
    }
    (inner, below, above)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::block::split_local;

    #[test]
    fn dilation_matches_brute_force() {
        let mut rng = mb_core::synth::SplitMix64::new(9);
        for _ in 0..200 {
            let mut m = [0u64; 8];
            for w in m.iter_mut() {
                *w = rng.next_u64() & rng.next_u64() & rng.next_u64();
            }
            for axis in 0..3 {
                for (down, up) in [(true, true), (true, false), (false, true)] {
                    let (inner, below, above) = dilate_axis(&m, axis, down, up);
                    // Brute force over a 3-block line along the axis.
                    let set = |mm: &Mask, l: [i32; 3]| {
                        let l = ((l[0] << 6) | (l[1] << 3) | l[2]) as u16;
                        let (w, b) = split_local(l);
                        (mm[w] >> b) & 1 == 1
                    };
                    for x in 0..8 {
                        for y in 0..8 {
                            for z in 0..8 {
                                let v = [x, y, z];
                                for (blk, got) in [(-1, &below), (0, &inner), (1, &above)] {
                                    let mut g = v;
                                    g[axis] += 8 * blk; // coordinate in the centre block's frame
                                    let src = |o: i32| {
                                        let mut s = g;
                                        s[axis] += o;
                                        (0..8).contains(&s[axis]) && set(&m, s)
                                    };
                                    let want =
                                        src(0) && blk == 0 || up && src(-1) || down && src(1);
                                    assert_eq!(set(got, v), want, "{axis} {down} {up} {v:?} {blk}");
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}
