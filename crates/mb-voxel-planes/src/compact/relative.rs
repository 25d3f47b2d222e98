//! Deltas coded against their base map (format version 4). A robot streaming its map sends
//! mostly voxels the operator already holds, whose planes moved a little: coded as
//! differences from the receiver's own codes of the same voxel (normal, offset, rectangle)
//! instead of from the previous voxel of the stream, their columns shrink. Voxels the base
//! does not hold are predicted as in any file. The file names its base by a digest of the
//! base's voxels, so a delta applied to another map (one that missed a delta) is refused,
//! never decoded into wrong planes.

use crate::compact::error::CompactError;
use crate::compact::format::CompactKind;
use crate::compact::map::CompactMap;
use crate::compact::voxel::{class_code, source_code, CompactVoxel};
use crate::key::VoxelKey;

impl CompactMap {
    /// The file's bytes of this delta coded against `base`, the map it will be applied to
    /// (the sender's mirror of the receiver's map); read them with
    /// [`CompactMap::apply_bytes`] on that map.
    ///
    /// # Errors
    /// [`CompactError::DeltaMismatch`] unless this is a delta and `base` a map of the same
    /// voxel size, quantisation and georeference offset.
    pub fn to_delta_bytes(
        &self,
        zstd_level: i32,
        base: &CompactMap,
    ) -> Result<Vec<u8>, CompactError> {
        base.check_delta(self)?;
        Ok(self.encode(zstd_level, Some(base)))
    }

    /// Read the bytes of a delta (coded against this map or self-contained) and apply it.
    ///
    /// # Errors
    /// The errors of [`CompactMap::from_bytes`]; [`CompactError::DeltaMismatch`] when the
    /// delta was coded against another map (its digest differs: a delta was lost on the
    /// way) or does not fit this map.
    pub fn apply_bytes(&mut self, bytes: &[u8]) -> Result<(), CompactError> {
        let delta = Self::decode(bytes, Some(self))?;
        self.apply(&delta)
    }

    /// Whether `delta` may be applied to this map.
    pub(crate) fn check_delta(&self, delta: &CompactMap) -> Result<(), CompactError> {
        if self.kind != CompactKind::Map || delta.kind != CompactKind::Delta {
            return Err(CompactError::DeltaMismatch(
                "a delta file applies to a map file".into(),
            ));
        }
        if self.voxel_size != delta.voxel_size
            || self.quant != delta.quant
            || self.georef_offset != delta.georef_offset
        {
            return Err(CompactError::DeltaMismatch(format!(
                "the map has voxel size {} m, {:?} and offset {:?}, the delta {} m, {:?} and {:?}",
                self.voxel_size,
                self.quant,
                self.georef_offset,
                delta.voxel_size,
                delta.quant,
                delta.georef_offset
            )));
        }
        Ok(())
    }

    /// This map's voxel of `key`, if it holds one (the voxels are sorted by key).
    pub(crate) fn held(&self, key: VoxelKey) -> Option<&CompactVoxel> {
        self.voxels
            .binary_search_by(|v| v.key.cmp(&key))
            .ok()
            .map(|i| &self.voxels[i])
    }

    /// The CRC-32 of this map's voxels: every code and label of each, in order. Equal maps
    /// have equal digests; a sender's mirror and a receiver that applied the same deltas
    /// agree.
    pub fn digest(&self) -> u32 {
        let mut h = crc32fast::Hasher::new();
        // The voxels' bytes are hashed 64 KiB at a time: one hasher call per voxel would
        // cost more than the hashing.
        let mut b = Vec::with_capacity(1 << 16);
        for v in &self.voxels {
            // A fixed layout of 42 bytes a voxel.
            let mut e = [0u8; 42];
            for (i, c) in [v.key.x, v.key.y, v.key.z, v.offset]
                .into_iter()
                .enumerate()
            {
                e[4 * i..4 * i + 4].copy_from_slice(&c.to_le_bytes());
            }
            e[16..18].copy_from_slice(&v.normal[0].to_le_bytes());
            e[18..20].copy_from_slice(&v.normal[1].to_le_bytes());
            e[20] = class_code(v.class);
            e[21] = source_code(v.source);
            e[22] = v.extent;
            if let Some(r) = v.rect {
                e[23..29].copy_from_slice(&[
                    1,
                    r.centre[0],
                    r.centre[1],
                    r.angle,
                    r.half[0],
                    r.half[1],
                ]);
            }
            e[29] = v.planarity.unwrap_or(0);
            for (i, a) in [v.intensity, v.temperature].into_iter().enumerate() {
                e[30 + 4 * i..34 + 4 * i]
                    .copy_from_slice(&a.map_or(u32::MAX, f32::to_bits).to_le_bytes());
            }
            if let Some(c) = v.colour {
                e[38..42].copy_from_slice(&[1, c[0], c[1], c[2]]);
            }
            b.extend_from_slice(&e);
            if b.len() > (1 << 16) - 64 {
                h.update(&b);
                b.clear();
            }
        }
        h.update(&b);
        h.finalize()
    }
}
