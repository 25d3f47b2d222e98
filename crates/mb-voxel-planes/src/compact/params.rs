//! The quantisation and coding parameters of a compact file.

use crate::compact::voxel::CompactQuant;

/// How a compact file quantises and codes. The defaults keep the decoded mesh's
/// point-to-surface error within 1 % of the full-precision mesh's on the real clouds of the
/// crate's measurements (README, "Compact file").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompactParams {
    /// Rate control ([`crate::compact`], module `rate`): a map's normal and offset bits are
    /// the coarsest (normals 8–14, offsets 6–14) whose quantisation raises the points' mean
    /// squared distance to their planes by at most this share; 0 uses `normal_bits` and
    /// `offset_bits` as given (as deltas always do: they take the receiver's bits).
    pub rate_tolerance: f64,
    /// Bits per axis of the octahedral normal code (4–16), without rate control.
    pub normal_bits: u8,
    /// Bits of the plane's offset from the voxel centre along the normal (4–16), relative to
    /// the largest offset at which the plane still cuts the cube.
    pub offset_bits: u8,
    /// Bits of each code of a bounded polygon's rectangle (4–8): its centre's two in-plane
    /// offsets, its axis angle and its two half-extents.
    pub rect_bits: u8,
    /// A bounded polygon's rectangle is stored only when it clips more than this share of
    /// the plane's cut of the voxel (0–1; 0 stores every rectangle that clips anything).
    /// Below it the decoded polygon is the whole cut: a little more area, never a larger
    /// distance from any point.
    pub rect_min_clip: f64,
    /// Bits of the intensity and temperature codes (4–16), over the range of the values.
    pub attribute_bits: u8,
    /// Whether the planarity score is stored (8 bits); without it a decoded face's
    /// `planarity` is NaN. Not needed to draw the map.
    pub planarity: bool,
    /// zstd level of the payload (1–22); 0 stores it uncompressed.
    pub zstd_level: i32,
}

impl Default for CompactParams {
    fn default() -> Self {
        Self {
            rate_tolerance: 0.002,
            normal_bits: 10,
            offset_bits: 10,
            rect_bits: 8,
            rect_min_clip: 0.0,
            attribute_bits: 12,
            planarity: false,
            zstd_level: 3,
        }
    }
}

impl CompactParams {
    /// These parameters without rate control: `normal_bits` and `offset_bits` as given. Files
    /// that must decode to the same planes whatever voxels each holds — the tiles of one map
    /// — take these, since rate control chooses each file's bits from its own voxels.
    pub fn fixed_bits(self) -> Self {
        Self {
            rate_tolerance: 0.0,
            ..self
        }
    }

    /// These parameters with the fixed bits of `quant` (e.g. a receiver's map, for its
    /// deltas) and no rate control.
    pub fn with_quant(self, quant: CompactQuant) -> Self {
        Self {
            rate_tolerance: 0.0,
            normal_bits: quant.normal_bits,
            offset_bits: quant.offset_bits,
            rect_bits: quant.rect_bits,
            ..self
        }
    }

    /// Check the bit counts and the level; the message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        for (name, b) in [
            ("normal_bits", self.normal_bits),
            ("offset_bits", self.offset_bits),
            ("attribute_bits", self.attribute_bits),
        ] {
            if !(4..=16).contains(&b) {
                return Err(format!("{name} = {b}: give 4 to 16 bits"));
            }
        }
        if !(4..=8).contains(&self.rect_bits) {
            return Err(format!("rect_bits = {}: give 4 to 8 bits", self.rect_bits));
        }
        if !(0.0..=1.0).contains(&self.rate_tolerance) {
            return Err(format!(
                "rate_tolerance = {}: give a share, 0 to 1 (0: fixed bits)",
                self.rate_tolerance
            ));
        }
        if !(0.0..=1.0).contains(&self.rect_min_clip) {
            return Err(format!(
                "rect_min_clip = {}: give a share of the cut's area, 0 to 1",
                self.rect_min_clip
            ));
        }
        if !(0..=22).contains(&self.zstd_level) {
            return Err(format!(
                "zstd_level = {}: give 1 to 22, or 0 to store uncompressed",
                self.zstd_level
            ));
        }
        Ok(())
    }
}
