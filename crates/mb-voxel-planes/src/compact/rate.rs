//! Rate control: the coarsest normal and offset codes whose quantisation error is a small
//! share of the planes' own residuals.
//!
//! A voxel's points lie at mean squared distance `r² = nᵀCn` from its plane (`C` their
//! covariance; the plane passes through their centroid). Quantising the offset with step
//! `Δ` moves the plane by an error of variance `Δ²/12`; quantising the normal by angle `θ`
//! about the centroid (the pivot of [`crate::compact::CompactVoxel`]'s quantisation) moves
//! a point at in-plane offset `u` by `θ·u`, on average `θ²·(tr C − r²)/2` squared. Summed
//! over the points, each code gets half of a budget `ε·Σ r²`: the points' mean squared
//! distance to the decoded planes exceeds that to the full-precision ones by at most a
//! share `ε`, so a map of planes fitted through few points (whose residual is small) gets
//! fine codes and a dense noisy one coarse codes.

use crate::compact::octahedral;
use crate::compact::params::CompactParams;
use crate::compact::voxel::{half_reach, CompactQuant};
use crate::key::VoxelKey;
use crate::map::VoxelMap;
use crate::mesh::plane_record::PlaneRecord;

/// The range of bits rate control chooses from: normals (8 bits, about 0.2° of mean error,
/// keep shading smooth), offsets.
const NORMAL_BITS: std::ops::RangeInclusive<u8> = 8..=14;
const OFFSET_BITS: std::ops::RangeInclusive<u8> = 6..=14;

/// At most this many voxels, evenly spread over the map, estimate the errors.
const SAMPLE: usize = 4096;

/// The quantisation of `records` (voxels of `map`): the fixed bits of `params` when its
/// `rate_tolerance` is 0, else the coarsest within it (module doc).
pub(crate) fn choose_quant(
    map: &VoxelMap,
    records: &[(VoxelKey, PlaneRecord)],
    params: &CompactParams,
) -> CompactQuant {
    let fixed = CompactQuant {
        normal_bits: params.normal_bits,
        offset_bits: params.offset_bits,
        rect_bits: params.rect_bits,
    };
    if params.rate_tolerance <= 0.0 || records.is_empty() {
        return fixed;
    }
    let stride = records.len().div_ceil(SAMPLE).max(1);
    // Per sampled voxel: point count, residual r², in-plane spread tr C − r², normal.
    let sample: Vec<(f64, f64, f64, [f64; 3])> = records
        .iter()
        .step_by(stride)
        .filter_map(|(k, r)| {
            let own = map.get(*k)?;
            let c = own.covariance()?;
            let (n, _) = r.plane();
            let [xx, xy, xz, yy, yz, zz] = c;
            let cn = [
                xx * n[0] + xy * n[1] + xz * n[2],
                xy * n[0] + yy * n[1] + yz * n[2],
                xz * n[0] + yz * n[1] + zz * n[2],
            ];
            let r2 = (n[0] * cn[0] + n[1] * cn[1] + n[2] * cn[2]).max(0.0);
            let spread = (xx + yy + zz - r2).max(0.0);
            Some((f64::from(own.n), r2, spread, n))
        })
        .collect();
    let budget = 0.5 * params.rate_tolerance * sample.iter().map(|s| s.0 * s.1).sum::<f64>();
    let offset_error = |bits: u8| {
        let m = f64::from((1u32 << (bits - 1)) - 1);
        sample
            .iter()
            .map(|(w, _, _, n)| {
                let step = half_reach(*n) / m;
                w * step * step / 12.0
            })
            .sum::<f64>()
    };
    let normal_error = |bits: u8| {
        sample
            .iter()
            .map(|(w, _, spread, n)| {
                let q = octahedral::decode(octahedral::encode(*n, bits), bits);
                let c = (n[0] * q[0] + n[1] * q[1] + n[2] * q[2]).clamp(-1.0, 1.0);
                let t2 = 2.0 * (1.0 - c); // θ² to second order
                w * t2 * spread / 2.0
            })
            .sum::<f64>()
    };
    let pick = |range: std::ops::RangeInclusive<u8>, err: &dyn Fn(u8) -> f64| {
        let top = *range.end();
        range.into_iter().find(|b| err(*b) <= budget).unwrap_or(top)
    };
    CompactQuant {
        normal_bits: pick(NORMAL_BITS, &normal_error),
        offset_bits: pick(OFFSET_BITS, &offset_error),
        rect_bits: params.rect_bits,
    }
}
