//! The quantisation and coding parameters of a compact file.

/// How a compact file quantises and codes. The defaults keep the decoded mesh's
/// point-to-surface error within 1 % of the full-precision mesh's on the real clouds of the
/// crate's measurements (README, "Compact file").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompactParams {
    /// Bits per axis of the octahedral normal code (4–16).
    pub normal_bits: u8,
    /// Bits of the plane's offset from the voxel centre along the normal (4–16), relative to
    /// the largest offset at which the plane still cuts the cube.
    pub offset_bits: u8,
    /// Bits of each code of a bounded polygon's rectangle (4–8): its centre's two in-plane
    /// offsets, its axis angle and its two half-extents.
    pub rect_bits: u8,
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
            normal_bits: 10,
            offset_bits: 10,
            rect_bits: 8,
            attribute_bits: 12,
            planarity: false,
            zstd_level: 9,
        }
    }
}

impl CompactParams {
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
        if !(0..=22).contains(&self.zstd_level) {
            return Err(format!(
                "zstd_level = {}: give 1 to 22, or 0 to store uncompressed",
                self.zstd_level
            ));
        }
        Ok(())
    }
}
