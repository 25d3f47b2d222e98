//! The compact voxel-planes file (`.vpz`): what a receiver needs to draw the map, and nothing
//! more — per voxel with a polygon its key and its plane quantised, the polygon's class, plane
//! source, (for a splat) extent and (for a polygon bounded by its points, [`crate::Extent`])
//! rectangle, optionally planarity, intensity, temperature and colour. Decoding
//! cuts the decoded planes with the mesher's own cut ([`crate::mesh::plane_record`]), so the
//! decoded mesh is the full-precision one up to the quantisation of the planes. An update of
//! the incremental map encodes as a delta in the same coding ([`CompactMap::from_delta`],
//! [`CompactMap::apply`]), self-contained or coded against the receiver's map
//! ([`CompactMap::to_delta_bytes`], [`CompactMap::apply_bytes`]).
//!
//! ## Layout (version 4, little-endian)
//! A 116-byte header — magic [`MAGIC`], version (u16), kind (u8: 0 map, 1 delta), coder (u8:
//! 0 stored, 1 one zstd frame, 2 a zstd frame per column), flags (u16: 1 intensity, 2
//! temperature, 4 planarity, 8 plane source, 16 colour, 32 a delta coded against its base),
//! normal bits, offset bits, attribute
//! bits, rectangle bits (u8 each), 2 reserved bytes, voxel size (f64),
//! georeference offset (3×f64, added to every decoded vertex's frame by the caller), voxel
//! count, removed-key count (u64), intensity and temperature grids (minimum and step,
//! f64), payload length and stored payload length (u64) — then the stored payload, then the
//! CRC-32 of everything before it. The payload is a sequence of columns (u32 length, bytes);
//! with coder 2 each column is stored as its length (varint), a frame byte (0 stored, 1 zstd)
//! and, for zstd, the frame's length (varint) and the frame (module `coder`). The columns:
//! for a delta coded against its base the base's digest (u32, [`CompactMap::digest`]; the
//! voxels the base holds are then predicted from the base's own codes, module `relative`);
//! for a delta the removed keys; the keys (module `keys`: per 8³ block a delta-coded block key
//! and three levels of octree child masks); the normal as octahedral codes (module
//! `octahedral`) and the offset from the voxel centre along the normal, both as differences
//! from a prediction by the previous voxel (module `columns`), in low- and high-byte columns
//! when wider than 8 bits; class, source and a rectangle bit (a byte); splat extents; the
//! rectangles (module `rect`: five columns of codes — the centre's two offsets from the cut's
//! centre as they are, the angle and half-extents as differences from the previous
//! rectangle's; a rectangle that clips at most [`CompactParams::rect_min_clip`] of the cut is
//! not stored); then the optional planarity, attribute and colour columns (presence bits,
//! then red, green and blue as differences from the previous voxel's). The encoder chooses
//! the normal and offset bits from the planes' residuals (module `rate`,
//! [`CompactParams::rate_tolerance`]). Version 3 (no deltas coded against a base), version 2
//! (one zstd frame, every rectangle code a difference) and version 1 (no rectangles, no
//! colour) are read too. A file's version is
//! the format's; [`VERSION`] is what this build writes.
//!
//! Counts are checked against the bytes that hold them before anything is allocated, the
//! payload is decompressed into a buffer that grows with the data (never to a length a header
//! claims), and every failed check is a [`CompactError`] naming the byte and the field.
//!
//! ## Example
//! ```
//! use mb_voxel_planes::compact::{CompactMap, CompactParams};
//! use mb_voxel_planes::{MeshParams, PointAttributes, VoxelMap};
//! use nalgebra::Point3;
//!
//! let pts: Vec<Point3<f64>> = (0..40_000)
//!     .map(|i| {
//!         let (x, y) = ((i % 200) as f64 * 0.01, (i / 200) as f64 * 0.01);
//!         Point3::new(x, y, 0.3 * x + 0.1 * y)
//!     })
//!     .collect();
//! let mut map = VoxelMap::new(0.1)?;
//! map.insert(&pts, Some(Point3::new(1.0, 1.0, 5.0)), PointAttributes::default())?;
//! let params = MeshParams::default();
//! let compact = CompactMap::from_map(&map, &params, &CompactParams::default());
//! let bytes = compact.to_bytes(9);
//! assert!(bytes.len() < 3 * compact.voxels.len() + 200); // a few bytes a voxel
//! let back = CompactMap::from_bytes(&bytes)?;
//! assert_eq!(back, compact);
//! let full = map.mesh(&params).polygons;
//! let decoded = back.polygons().polygons;
//! assert_eq!(decoded.len(), full.len()); // a polygon for every voxel
//! for (a, b) in decoded.iter().zip(&full) {
//!     assert!(a.normal.dot(&b.normal) > 0.99999);
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod build;
mod bytes;
mod coder;
mod columns;
mod decode;
mod encode;
mod error;
mod format;
mod keys;
mod map;
mod octahedral;
mod params;
mod rate;
mod rect;
mod relative;
mod unchanged;
mod voxel;

#[cfg(test)]
mod tests;

pub use build::SolvedPlanes;
pub use error::{CompactError, Place};
pub use format::{checksum, CompactKind, MAGIC, VERSION};
pub use map::CompactMap;
pub use params::CompactParams;
pub use rect::RectCode;
pub use voxel::{CompactQuant, CompactVoxel};

/// The mesh of a compact file's bytes (a map file; for a delta, the mesh of its changed
/// voxels).
pub fn decode_mesh(bytes: &[u8]) -> Result<mb_core::TriangleMesh, CompactError> {
    Ok(CompactMap::from_bytes(bytes)?.to_triangle_mesh())
}

/// The raw columns of a compact map's payload with their names, for measuring entropy
/// coders against each other (the crate's `compact_coders` example).
#[doc(hidden)]
pub fn payload_columns(map: &CompactMap) -> Vec<Vec<u8>> {
    map.sections(None).0
}
