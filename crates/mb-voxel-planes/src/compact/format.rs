//! The layout of a compact voxel-planes file (see the module doc of [`crate::compact`]).

/// First eight bytes of every compact file (PNG-style: a non-ASCII byte, the name, CR LF,
/// EOF, LF, so text-mode transfers and truncation to 7 bits are detected).
pub const MAGIC: &[u8; 8] = b"\x89VPZ\r\n\x1a\n";
/// The format version this build writes and reads.
pub const VERSION: u16 = 4;
/// Header bytes before the payload.
pub(crate) const HEADER: usize = 116;
/// Checksum bytes after the payload (CRC-32 of everything before them).
pub(crate) const CHECKSUM: usize = 4;

/// Header flag: the voxels carry a mean intensity.
pub(crate) const FLAG_INTENSITY: u16 = 1;
/// Header flag: the voxels carry a mean temperature.
pub(crate) const FLAG_TEMPERATURE: u16 = 2;
/// Header flag: the planarity column is present.
pub(crate) const FLAG_PLANARITY: u16 = 4;
/// Header flag: the map was meshed with a fill (the mesh carries `plane_source`).
pub(crate) const FLAG_SOURCE: u16 = 8;
/// Header flag: the voxels carry a mean colour.
pub(crate) const FLAG_COLOUR: u16 = 16;
/// Header flag (version 4): a delta coded against its base map (module `relative`).
pub(crate) const FLAG_RELATIVE: u16 = 32;
/// Every flag of versions 2 and 3.
pub(crate) const FLAGS_KNOWN: u16 = 31;

/// The bit of the class-and-source byte that marks a voxel whose polygon is clipped to a
/// stored rectangle.
pub(crate) const LABEL_RECT: u8 = 0x20;

/// Payload coder: stored as it is.
pub(crate) const CODER_STORED: u8 = 0;
/// Payload coder: one zstd frame.
pub(crate) const CODER_ZSTD: u8 = 1;
/// Payload coder: a zstd frame per column (module `coder`; version 3).
pub(crate) const CODER_ZSTD_COLUMNS: u8 = 2;

/// What a compact file holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CompactKind {
    /// A whole map.
    Map,
    /// The change of one incremental update: changed voxels and removed keys.
    Delta,
}

/// The CRC-32 (IEEE) a compact file ends with, over every byte before it.
pub fn checksum(bytes: &[u8]) -> u32 {
    crc32fast::hash(bytes)
}
