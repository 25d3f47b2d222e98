//! The rectangle a bounded polygon is clipped to ([`crate::Extent`]), quantised: its centre as
//! two in-plane offsets from the centre of the decoded plane's cut (the mean of its vertices:
//! where the points' centroid lies when they cover the voxel evenly), the angle of
//! its major axis in the plane's basis, and its two half-extents, each a code of
//! [`CompactQuant::rect_bits`] bits. The axes are built from the decoded normal, so the
//! decoded rectangle lies in the decoded plane and the mesher's own clip cuts it.

use crate::compact::voxel::CompactQuant;
use crate::mesh::cut::{cut_unit_cube_plane, plane_basis};
use crate::mesh::extent::Rect;

/// The reach of the centre codes (voxel units, either side of the cut's centre): every point
/// of a cut, so the points' centroid, lies within `√3/2` of it (the cut's centre lies within
/// the cut).
const CENTRE_REACH: f64 = 0.875;

/// The reach of the half-extent codes (voxel units): points inside a cube spread at most
/// `σ = √3/√12 = 0.5` along a line in a cut (its longest diagonal, uniformly covered), so
/// `√3·σ` and the floor (at most 1/8 by default) stay below `√3/2`.
const HALF_REACH: f64 = 1.0;

/// A quantised rectangle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RectCode {
    /// The centre's offsets along the plane basis `(e1, e2)` from the centre of the cut,
    /// offset binary: `(c − m)/m · reach` with `m = 2^(bits−1) − 1`.
    pub centre: [u8; 2],
    /// The major axis' angle from `e1`, in `π / 2^bits` (a rectangle's axis is a line).
    pub angle: u8,
    /// Half-extents along the major and the minor axis, in `2^−bits` voxel edges (so the
    /// default floor of a lone point, 1/8, is exact), 1 to `2^bits − 1`.
    pub half: [u8; 2],
}

impl CompactQuant {
    fn rect_mid(&self) -> f64 {
        f64::from((1u32 << (self.rect_bits - 1)) - 1)
    }

    fn rect_top(&self) -> f64 {
        f64::from((1u32 << self.rect_bits) - 1)
    }

    /// The step of the half-extent codes (voxel units).
    pub(crate) fn rect_half_step(&self) -> f64 {
        HALF_REACH / f64::from(1u32 << self.rect_bits)
    }

    /// The largest valid code of each field in column order (centre u and v, angle, the
    /// two half-extents).
    pub(crate) fn rect_code_max(&self) -> [u8; 5] {
        let m = self.rect_mid() as u8;
        let t = self.rect_top() as u8;
        [2 * m, 2 * m, t, t, t]
    }

    /// The code of `rect` in the plane of decoded unit normal `n` and offset `d`, each value
    /// rounded to the nearest code (half-extents to at least one step).
    pub(crate) fn rect_code(&self, rect: &Rect, n: [f64; 3], d: f64) -> RectCode {
        let (e1, e2) = plane_basis(n);
        let foot = cut_centre(n, d);
        let rel = [0, 1, 2].map(|i| rect.centre[i] - foot[i]);
        let m = self.rect_mid();
        let centre = [e1, e2].map(|e| {
            let c = (dot(rel, e) / CENTRE_REACH * m).round().clamp(-m, m);
            (c + m) as u8
        });
        let steps = f64::from(1u32 << self.rect_bits);
        let theta = dot(rect.major, e2).atan2(dot(rect.major, e1));
        let a = (theta.rem_euclid(std::f64::consts::PI) / std::f64::consts::PI * steps).round();
        let angle = (a as u32 % (1u32 << self.rect_bits)) as u8;
        let (t, step) = (self.rect_top(), self.rect_half_step());
        let half = rect.half.map(|h| (h / step).round().clamp(1.0, t) as u8);
        RectCode {
            centre,
            angle,
            half,
        }
    }

    /// The rectangle of `code` in the plane of decoded unit normal `n` and offset `d`.
    pub(crate) fn rect(&self, code: RectCode, n: [f64; 3], d: f64) -> Rect {
        let (e1, e2) = plane_basis(n);
        let foot = cut_centre(n, d);
        let m = self.rect_mid();
        let [u, v] = code.centre.map(|c| (f64::from(c) - m) / m * CENTRE_REACH);
        let steps = f64::from(1u32 << self.rect_bits);
        let theta = f64::from(code.angle) / steps * std::f64::consts::PI;
        let (s, c) = theta.sin_cos();
        let step = self.rect_half_step();
        Rect {
            centre: [0, 1, 2].map(|i| foot[i] + u * e1[i] + v * e2[i]),
            major: [0, 1, 2].map(|i| c * e1[i] + s * e2[i]),
            half: code.half.map(|h| f64::from(h) * step),
        }
    }
}

/// The mean of the vertices of the plane `n·u = d`'s cut of the cube (voxel units); the foot
/// of the cube's centre on the plane when the plane misses the cube.
fn cut_centre(n: [f64; 3], d: f64) -> [f64; 3] {
    let (cut, len) = cut_unit_cube_plane(n, d);
    if len == 0 {
        let e = 0.5 * (n[0] + n[1] + n[2]) - d;
        return [0, 1, 2].map(|i| 0.5 - e * n[i]);
    }
    let mut c = [0.0; 3];
    for v in &cut[..len] {
        for i in 0..3 {
            c[i] += v[i] / len as f64;
        }
    }
    c
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decoded_rect_is_within_a_code_step() {
        let q = CompactQuant {
            normal_bits: 10,
            offset_bits: 10,
            rect_bits: 8,
        };
        let l = (0.2f64 * 0.2 + 0.3 * 0.3 + 1.0).sqrt();
        let n = [0.2 / l, 0.3 / l, 1.0 / l];
        let d = 0.5 * (n[0] + n[1] + n[2]) + 0.05;
        let (e1, e2) = plane_basis(n);
        let foot = cut_centre(n, d);
        for (i, (u, v, th, h0, h1)) in [
            (0.1, -0.2, 0.3, 0.4, 0.1),
            (-0.5, 0.5, 2.9, 0.05, 0.02),
            (0.0, 0.0, 1.2, 0.5, 0.5),
        ]
        .into_iter()
        .enumerate()
        {
            let (s, c) = f64::sin_cos(th);
            let rect = Rect {
                centre: [0, 1, 2].map(|k| foot[k] + u * e1[k] + v * e2[k]),
                major: [0, 1, 2].map(|k| c * e1[k] + s * e2[k]),
                half: [h0, h1],
            };
            let back = q.rect(q.rect_code(&rect, n, d), n, d);
            let dc: f64 = (0..3)
                .map(|k| (back.centre[k] - rect.centre[k]).powi(2))
                .sum();
            assert!(
                dc.sqrt() <= 0.71 * 0.875 / 127.0 + 1e-12,
                "{i}: centre {dc}"
            );
            let along = dot(back.major, rect.major).abs();
            assert!(
                along >= (std::f64::consts::PI / 512.0).cos() - 1e-12,
                "{i}: axis"
            );
            for k in 0..2 {
                let dh = back.half[k] - rect.half[k];
                assert!(dh.abs() <= 0.5 / 256.0 + 1e-12, "{i}: half {dh}");
            }
            assert!(dot(back.major, n).abs() < 1e-12, "in the plane");
        }
    }
}
