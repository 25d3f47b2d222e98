//! Sorted voxel keys as per-block octrees: per occupied 8×8×8 block its key as a delta from
//! the previous block's (zigzag varints, blocks in `(x, y, z)` order), and its occupancy as
//! three levels of 8-bit child masks (4³ octants, 2³ cells, voxels), depth first. Surfaces
//! occupy few cells of each level, so this costs well under a byte per voxel before the
//! entropy coder, against 64 bytes per block for a flat 512-bit mask.

use crate::block::{key_at, local_of, mask_iter, split_local, Mask};
use crate::compact::bytes::{put_zigzag, Reader};
use crate::compact::error::CompactError;
use crate::key::{VoxelKey, MAX_KEY};

/// Largest absolute block index of a valid key (`MAX_KEY / 8`).
const MAX_BLOCK: i64 = MAX_KEY >> 3;

/// The child index (0–7) at `level` (0: the 4³ octant, 2: the voxel) of a local position.
fn child(x: u16, y: u16, z: u16, level: u16) -> u8 {
    let s = 2 - level;
    ((((x >> s) & 1) << 2) | (((y >> s) & 1) << 1) | ((z >> s) & 1)) as u8
}

/// Append the octree masks of one block's local positions.
fn put_block_masks(mask: &Mask, out: &mut Vec<u8>) {
    // Children present under each node: level 0 one node, level 1 eight, level 2 sixty-four.
    let mut m0 = 0u8;
    let mut m1 = [0u8; 8];
    let mut m2 = [0u8; 64];
    for l in mask_iter(mask) {
        let (x, y, z) = (l >> 6, (l >> 3) & 7, l & 7);
        let (c0, c1, c2) = (child(x, y, z, 0), child(x, y, z, 1), child(x, y, z, 2));
        m0 |= 1 << c0;
        m1[c0 as usize] |= 1 << c1;
        m2[(c0 * 8 + c1) as usize] |= 1 << c2;
    }
    out.push(m0);
    for c0 in bits(m0) {
        out.push(m1[c0 as usize]);
        for c1 in bits(m1[c0 as usize]) {
            out.push(m2[(c0 * 8 + c1) as usize]);
        }
    }
}

/// The set bits of a byte, increasing.
fn bits(m: u8) -> impl Iterator<Item = u8> {
    (0..8u8).filter(move |b| (m >> b) & 1 == 1)
}

/// Append sorted keys (block-major, [`VoxelKey`]'s order) to the block and mask columns.
pub(crate) fn put_keys(keys: &[VoxelKey], blocks: &mut Vec<u8>, masks: &mut Vec<u8>) {
    let mut prev = VoxelKey::default();
    let mut i = 0;
    while i < keys.len() {
        let b = keys[i].block();
        let mut mask: Mask = [0; 8];
        while i < keys.len() && keys[i].block() == b {
            let (w, bit) = split_local(local_of(keys[i]));
            mask[w] |= 1 << bit;
            i += 1;
        }
        for (a, p) in b.to_array().into_iter().zip(prev.to_array()) {
            put_zigzag(blocks, i64::from(a) - i64::from(p));
        }
        put_block_masks(&mask, masks);
        prev = b;
    }
}

/// Read the keys written by [`put_keys`]: every block of `blocks`, checked to be in order and
/// in range, with non-empty masks; `count` keys expected in all.
pub(crate) fn read_keys(
    blocks: &mut Reader<'_>,
    masks: &mut Reader<'_>,
    count: u64,
    field: (&'static str, &'static str),
) -> Result<Vec<VoxelKey>, CompactError> {
    // At most 8 voxels per mask byte: the count cannot make this allocate more than the data.
    let cap = count.min(masks.remaining() as u64 * 8) as usize;
    let mut keys = Vec::with_capacity(cap);
    let mut prev: Option<[i64; 3]> = None;
    while blocks.remaining() > 0 {
        let place = blocks.place();
        let mut b = [0i64; 3];
        let base = prev.unwrap_or([0; 3]);
        for a in 0..3 {
            b[a] = base[a] + i64::from(blocks.zigzag_i32(field.0)?);
        }
        if b.iter().any(|v| !(-MAX_BLOCK..MAX_BLOCK).contains(v)) {
            return Err(CompactError::at(
                place,
                field.0,
                format!("block {b:?} lies beyond 2^27 blocks (2^30 voxels) of the origin"),
            ));
        }
        if prev.is_some_and(|p| b <= p) {
            return Err(CompactError::at(
                place,
                field.0,
                format!(
                    "block {b:?} does not follow {:?} in (x, y, z) order",
                    prev.unwrap_or_default()
                ),
            ));
        }
        prev = Some(b);
        let mask = read_block_masks(masks, field.1)?;
        let bk = VoxelKey::new(b[0] as i32, b[1] as i32, b[2] as i32);
        keys.extend(mask_iter(&mask).map(|l| key_at(bk, l)));
        if keys.len() as u64 > count {
            return Err(CompactError::at(
                place,
                field.0,
                format!("more voxels than the {count} the header announces"),
            ));
        }
    }
    masks.finish(field.1)?;
    if keys.len() as u64 != count {
        return Err(CompactError::at(
            blocks.place(),
            field.0,
            format!("{} voxels where the header announces {count}", keys.len()),
        ));
    }
    Ok(keys)
}

/// One block's octree masks; a set bit with an empty child mask is an error.
fn read_block_masks(r: &mut Reader<'_>, field: &'static str) -> Result<Mask, CompactError> {
    let mut mask: Mask = [0; 8];
    let nonzero = |r: &mut Reader<'_>| {
        let place = r.place();
        match r.u8(field)? {
            0 => Err(CompactError::at(
                place,
                field,
                "an occupied node with no occupied child",
            )),
            m => Ok(m),
        }
    };
    let m0 = nonzero(r)?;
    for c0 in bits(m0) {
        let m1 = nonzero(r)?;
        for c1 in bits(m1) {
            let m2 = nonzero(r)?;
            for c2 in bits(m2) {
                let coord = |bit: u8| {
                    u16::from((c0 >> bit) & 1) * 4
                        + u16::from((c1 >> bit) & 1) * 2
                        + u16::from((c2 >> bit) & 1)
                };
                let l = (coord(2) << 6) | (coord(1) << 3) | coord(0);
                let (w, b) = split_local(l);
                mask[w] |= 1 << b;
            }
        }
    }
    Ok(mask)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_round_trip() {
        let mut rng = mb_core::synth::SplitMix64::new(11);
        let mut keys: Vec<VoxelKey> = (0..5000)
            .map(|_| {
                let mut r = |s: u64| (rng.next_u64() % s) as i32 - (s / 2) as i32;
                VoxelKey::new(r(200), r(60), r(30))
            })
            .chain([VoxelKey::new(-(1 << 30), (1 << 30) - 1, 0)])
            .collect();
        keys.sort();
        keys.dedup();
        let (mut b, mut m) = (Vec::new(), Vec::new());
        put_keys(&keys, &mut b, &mut m);
        let back = read_keys(
            &mut Reader::payload(&b),
            &mut Reader::payload(&m),
            keys.len() as u64,
            ("blocks", "masks"),
        )
        .unwrap();
        assert_eq!(back, keys);
        // A wrong count is located.
        let e = read_keys(
            &mut Reader::payload(&b),
            &mut Reader::payload(&m),
            3,
            ("blocks", "masks"),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("`blocks`") && e.contains("more voxels"), "{e}");
        // An empty child mask is located.
        let mut bad = m.clone();
        if let Some(p) = bad.iter().position(|&x| x != 0).map(|p| p + 1) {
            bad[p] = 0;
        }
        assert!(read_keys(
            &mut Reader::payload(&b),
            &mut Reader::payload(&bad),
            keys.len() as u64,
            ("blocks", "masks")
        )
        .is_err());
    }
}
