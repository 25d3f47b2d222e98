//! Octahedral unit-vector coding (Meyer et al. 2010; Cigolle et al., "A Survey of Efficient
//! Representations for Independent Unit Vectors", JCGT 2014): the sphere projected onto the
//! octahedron `|x|+|y|+|z| = 1`, its lower half folded over the upper, the square `[-1, 1]²`
//! quantised to `bits` per axis.

/// The largest code of `bits` bits.
fn top(bits: u8) -> f64 {
    f64::from((1u32 << bits) - 1)
}

/// The point of the square `[-1, 1]²` of a unit vector.
fn to_square(n: [f64; 3]) -> [f64; 2] {
    let l1 = n[0].abs() + n[1].abs() + n[2].abs();
    let (x, y) = (n[0] / l1, n[1] / l1);
    if n[2] >= 0.0 {
        [x, y]
    } else {
        // Fold the lower half over the diagonals.
        [(1.0 - y.abs()) * sign(x), (1.0 - x.abs()) * sign(y)]
    }
}

fn sign(v: f64) -> f64 {
    if v >= 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// The unit vector of code `c` (`bits` per axis).
pub(crate) fn decode(c: [u16; 2], bits: u8) -> [f64; 3] {
    let t = top(bits);
    let x = f64::from(c[0]) / t * 2.0 - 1.0;
    let y = f64::from(c[1]) / t * 2.0 - 1.0;
    let z = 1.0 - x.abs() - y.abs();
    let (x, y) = if z < 0.0 {
        ((1.0 - y.abs()) * sign(x), (1.0 - x.abs()) * sign(y))
    } else {
        (x, y)
    };
    let l = (x * x + y * y + z * z).sqrt();
    [x / l, y / l, z / l]
}

/// The code of unit vector `n` nearest in angle: of the four codes around its point of the
/// square, the one whose decoded vector has the largest dot product with `n` (the "precise"
/// variant of the survey, about half the mean error of plain rounding).
pub(crate) fn encode(n: [f64; 3], bits: u8) -> [u16; 2] {
    let t = top(bits);
    let p = to_square(n);
    let f = p.map(|v| ((v + 1.0) * 0.5 * t).floor().clamp(0.0, t));
    let mut best = [0u16; 2];
    let mut best_dot = f64::NEG_INFINITY;
    for dx in [0.0, 1.0] {
        for dy in [0.0, 1.0] {
            let c = [(f[0] + dx).min(t) as u16, (f[1] + dy).min(t) as u16];
            let m = decode(c, bits);
            let dot = m[0] * n[0] + m[1] * n[1] + m[2] * n[2];
            if dot > best_dot {
                best_dot = dot;
                best = c;
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_is_bounded_and_sign_kept() {
        let mut rng = mb_core::synth::SplitMix64::new(3);
        for bits in [6u8, 8, 10, 12, 16] {
            let mut max: f64 = 0.0;
            let mut sum = 0.0;
            let n = 20_000;
            for _ in 0..n {
                let v = [
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                ];
                let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                if l < 1e-3 {
                    continue;
                }
                let v = v.map(|x| x / l);
                let d = decode(encode(v, bits), bits);
                let ang = (v[0] * d[0] + v[1] * d[1] + v[2] * d[2])
                    .clamp(-1.0, 1.0)
                    .acos();
                max = max.max(ang);
                sum += ang;
            }
            // The square's cell is 2/(2^bits − 1) wide; the projection stretches it by at most
            // about 1.4 on the sphere.
            let cell = 2.0 / top(bits);
            assert!(max < 1.6 * cell, "bits {bits}: max {max} rad");
            assert!(sum / n as f64 > 0.0);
        }
        for axis in [
            [1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ] {
            let d = decode(encode(axis, 8), 8);
            let dot = axis[0] * d[0] + axis[1] * d[1] + axis[2] * d[2];
            assert!(dot > 0.9999, "{axis:?} -> {d:?}");
        }
    }
}
