//! Tests of the row cursors against a brute-force search.
#![allow(clippy::unwrap_used)]

use mb_core::synth::SplitMix64;

use crate::block::Block;
use crate::key::VoxelKey;
use crate::mesh::block_rows::BlockRows;

/// The row cursors against a brute-force search of the sorted list, visiting every block
/// in order from a cold start at any index, over dense and sparse random block sets.
#[test]
fn row_cursors_find_the_same_neighbours_as_a_search() {
    let mut rng = SplitMix64::new(8);
    for (n, span) in [(300, 6), (300, 20), (40, 3)] {
        let mut keys: Vec<VoxelKey> = (0..n)
            .map(|_| {
                let c = |r: &mut SplitMix64| (r.uniform() * span as f64) as i32 - span / 2;
                VoxelKey::new(c(&mut rng), c(&mut rng), c(&mut rng))
            })
            .collect();
        keys.sort_unstable_by(|a, b| a.cmp_xyz(b));
        keys.dedup();
        let store: Vec<Block> = keys.iter().map(|_| Block::default()).collect();
        let blocks: Vec<(VoxelKey, &Block)> = keys.iter().copied().zip(&store).collect();
        let find = |k: VoxelKey| blocks.iter().find(|e| e.0 == k).map(|e| e.1);
        for start in [0, blocks.len() / 3, blocks.len() - 1] {
            let mut rows = BlockRows::new(&blocks, start);
            for (i, (k, _)) in blocks.iter().enumerate().skip(start) {
                let near = rows.around(i);
                for (j, got) in near.iter().enumerate() {
                    let o = (j as i32 / 9 - 1, (j as i32 / 3) % 3 - 1, j as i32 % 3 - 1);
                    let want = find(k.offset(o.0, o.1, o.2));
                    assert_eq!(
                        got.map(|b| b as *const Block),
                        want.map(|b| b as *const Block),
                        "block {i} offset {o:?}"
                    );
                }
            }
        }
    }
}
