//! The columns of the payload, in order, and the prediction both sides share.
//!
//! Each column is a `u32` byte length and its bytes. Codes wider than 8 bits are split into a
//! column of low bytes and one of high bytes, so the entropy coder sees the regular high
//! bytes apart from the noisy low ones. Normal codes are stored as differences from the
//! previous voxel's (mod `2^bits`); offset codes as differences from the offset the previous
//! voxel's plane predicts when it is a neighbour (a continuous surface continues its plane).

use crate::compact::voxel::{half_reach, CompactQuant, CompactVoxel};
use crate::key::VoxelKey;

/// Names of the columns (the `field` of a located error).
pub(crate) mod name {
    pub(crate) const BASE_DIGEST: &str = "base map digest";
    pub(crate) const REMOVED_BLOCKS: &str = "removed block keys";
    pub(crate) const REMOVED_MASKS: &str = "removed occupancy masks";
    pub(crate) const BLOCKS: &str = "block keys";
    pub(crate) const MASKS: &str = "occupancy masks";
    pub(crate) const NORMAL_U: [&str; 2] = ["normal u (low bytes)", "normal u (high bytes)"];
    pub(crate) const NORMAL_V: [&str; 2] = ["normal v (low bytes)", "normal v (high bytes)"];
    pub(crate) const OFFSET: [&str; 2] = ["offset (low bytes)", "offset (high bytes)"];
    pub(crate) const LABELS: &str = "class and plane source";
    pub(crate) const EXTENTS: &str = "splat extents";
    pub(crate) const RECT: [&str; 5] = [
        "rectangle centre u",
        "rectangle centre v",
        "rectangle angle",
        "rectangle major half-extent",
        "rectangle minor half-extent",
    ];
    pub(crate) const PLANARITY: &str = "planarity";
    pub(crate) const INTENSITY_PRESENT: &str = "intensity presence bits";
    pub(crate) const INTENSITY: [&str; 2] = ["intensity (low bytes)", "intensity (high bytes)"];
    pub(crate) const TEMPERATURE_PRESENT: &str = "temperature presence bits";
    pub(crate) const TEMPERATURE: [&str; 2] =
        ["temperature (low bytes)", "temperature (high bytes)"];
    pub(crate) const COLOUR_PRESENT: &str = "colour presence bits";
    pub(crate) const COLOUR: [&str; 3] = ["red", "green", "blue"];
}

/// `a − b` modulo `2^bits`.
pub(crate) fn wrap_sub(a: u32, b: u32, bits: u8) -> u32 {
    a.wrapping_sub(b) & ((1u32 << bits) - 1)
}

/// `a + b` modulo `2^bits`.
pub(crate) fn wrap_add(a: u32, b: u32, bits: u8) -> u32 {
    a.wrapping_add(b) & ((1u32 << bits) - 1)
}

/// The previous voxel of the stream, from which the next one's codes are predicted.
#[derive(Default)]
pub(crate) struct Predictor {
    prev: Option<(VoxelKey, [u16; 2], [f64; 3], f64)>,
}

impl Predictor {
    /// The predicted normal code.
    pub(crate) fn normal(&self) -> [u16; 2] {
        self.prev.map_or([0, 0], |p| p.1)
    }

    /// The predicted offset code of voxel `key` whose decoded normal code is `normal`: the
    /// previous voxel's plane, when that voxel is a neighbour, through the foot of the
    /// centre of `key` on it; 0 (the centre) otherwise.
    pub(crate) fn offset(&self, key: VoxelKey, normal: [u16; 2], q: CompactQuant) -> i32 {
        let Some((pk, _, pn, pd)) = self.prev else {
            return 0;
        };
        let dk = [key.x - pk.x, key.y - pk.y, key.z - pk.z];
        if dk.iter().any(|v| v.abs() > 1) {
            return 0;
        }
        let dk = dk.map(f64::from);
        // The previous plane in this voxel's frame: pn·u = pd − pn·Δk; the foot of the
        // centre c on it is c − (pn·c − pd + pn·Δk)·pn, at offset t = −e·(n·pn) along n.
        let n = crate::compact::octahedral::decode(normal, q.normal_bits);
        let e = 0.5 * (pn[0] + pn[1] + pn[2]) - pd + pn[0] * dk[0] + pn[1] * dk[1] + pn[2] * dk[2];
        let t = -e * (n[0] * pn[0] + n[1] * pn[1] + n[2] * pn[2]);
        if !t.is_finite() || t.abs() >= half_reach(n) {
            return 0;
        }
        q.offset_code(n, t)
    }

    /// Move on past voxel `v`.
    pub(crate) fn advance(&mut self, v: &CompactVoxel, q: CompactQuant) {
        let (n, d) = q.plane(v.normal, v.offset);
        self.prev = Some((v.key, v.normal, n, d));
    }
}
