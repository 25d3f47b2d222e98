//! Partitioned maps: the union of the tiles' meshes equals the whole mesh, polygon for
//! polygon (key and vertices, every field), at several tile sizes and parameter sets, on a
//! seeded synthetic scene and on the 3DTK sample; and the distributed path (split into
//! pieces, merged at the owners with the global parts) gives the same.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use mb_core::synth::SplitMix64;
use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{
    FillStrategy, MeshParams, PointAttributes, Polygon, TileId, Tiling, VoxelMap, WindowMode,
};
use nalgebra::Point3;
use std::path::Path;

/// Every parameter set whose halo differs, or whose solve reads other state.
fn param_sets() -> Vec<MeshParams> {
    let d = MeshParams::default();
    vec![
        d,
        MeshParams {
            window: WindowMode::Octant,
            fill: FillStrategy::None,
            ..d
        },
        MeshParams {
            window: WindowMode::Single,
            fill: FillStrategy::None,
            ..d
        },
        MeshParams {
            window: WindowMode::Anchored,
            fill: FillStrategy::Lod,
            fill_levels: 2,
            ..d
        },
    ]
}

/// The polygons of `whole` (sorted by key) in `tile`.
fn in_tile(whole: &[Polygon], tiling: Tiling, tile: TileId) -> Vec<Polygon> {
    whole
        .iter()
        .filter(|p| tiling.tile_of(p.key) == tile)
        .cloned()
        .collect()
}

/// The byte record of a polygon list: key and vertices of each polygon.
fn records(polys: &[Polygon]) -> Vec<u8> {
    let mut b = Vec::new();
    for p in polys {
        for c in p.key.to_array() {
            b.extend_from_slice(&c.to_le_bytes());
        }
        for v in p.vertices() {
            for c in v.coords.iter() {
                b.extend_from_slice(&c.to_le_bytes());
            }
        }
        for c in p.normal.iter() {
            b.extend_from_slice(&c.to_le_bytes());
        }
    }
    b
}

/// Mesh every tile of `map` (restricted to the tile and its halo) and check that the tiles'
/// polygons, concatenated in key order, equal the whole mesh.
fn check_tiles(map: &VoxelMap, params: &MeshParams, tile_blocks: u32, what: &str) -> usize {
    let tiling = Tiling::new(tile_blocks).unwrap();
    let whole = map.mesh(params).polygons;
    let tiles = map.tiles(tiling);
    assert_eq!(
        tiles.iter().map(|t| t.voxels).sum::<u64>(),
        map.len() as u64
    );
    assert_eq!(
        tiles.iter().map(|t| t.points).sum::<u64>(),
        map.point_count()
    );
    let halo = mb_voxel_planes::halo_blocks(params);
    let mut union = Vec::with_capacity(whole.len());
    for t in &tiles {
        let sub = map.restrict(tiling, t.tile, halo).unwrap();
        // The restriction counts its halo's points too, so its bytes load as any map's.
        assert!(sub.point_count() >= t.points, "{what}");
        let loaded = VoxelMap::from_bytes(&sub.to_bytes(), Path::new("restricted")).unwrap();
        assert_eq!(loaded.to_bytes(), sub.to_bytes(), "{what}");
        let got = sub.mesh_tile(tiling, t.tile, params).unwrap().polygons;
        let want = in_tile(&whole, tiling, t.tile);
        assert_eq!(
            records(&got),
            records(&want),
            "{what}: tile {:?} of {tile_blocks} blocks, {params:?}",
            t.tile
        );
        assert_eq!(got, want, "{what}: tile {:?}", t.tile);
        union.extend(got);
    }
    union.sort_by_key(|p| p.key);
    assert_eq!(records(&union), records(&whole), "{what}: union");
    println!(
        "{what}: {} tiles of {tile_blocks} blocks, {} polygons in the union = the whole mesh's",
        tiles.len(),
        union.len()
    );
    tiles.len()
}

/// One part of a scene: its points, their sensor origin, their intensities.
type Part = (Vec<Point3<f64>>, Option<Point3<f64>>, Vec<f32>);

/// A seeded hall scanned from two positions, plus points without a sensor origin (they
/// orient the voxels no sensor saw: a global sum) and an intensity on one scan.
fn synthetic_parts() -> Vec<Part> {
    let scene = building_scene();
    let mut out = Vec::new();
    for (i, o) in [Point3::new(-8.0, 0.0, 1.5), Point3::new(9.0, 3.0, 1.7)]
        .into_iter()
        .enumerate()
    {
        let pts = SweepScanner::full(o, 60_000, 11 + i as u64).scan_points(&scene);
        let intensity = (0..pts.len()).map(|k| (k % 97) as f32).collect();
        out.push((pts, Some(o), intensity));
    }
    let mut rng = SplitMix64::new(3);
    let crate_pts: Vec<Point3<f64>> = (0..3000)
        .map(|_| Point3::new(rng.range(4.0, 6.0), rng.range(1.0, 2.5), 1.2))
        .collect();
    let n = crate_pts.len();
    out.push((crate_pts, None, vec![7.0; n]));
    out
}

fn build(parts: &[Part], s: f64) -> VoxelMap {
    let mut map = VoxelMap::new(s).unwrap();
    for (p, o, i) in parts {
        let attrs = PointAttributes {
            intensity: Some(i),
            temperature: None,
            colour: None,
        };
        map.insert(p, *o, attrs).unwrap();
    }
    map
}

#[test]
fn tiles_of_a_synthetic_scene_join_into_the_whole_mesh() {
    let map = build(&synthetic_parts(), 0.25);
    for params in param_sets() {
        for tile_blocks in [1, 3, 8] {
            let n = check_tiles(&map, &params, tile_blocks, "synthetic hall");
            assert!(n > 1, "the tiles must cut through the scene ({n})");
        }
    }
}

#[test]
fn pieces_merged_at_their_owners_mesh_as_the_whole_map() {
    let parts = synthetic_parts();
    let whole_map = build(&parts, 0.25);
    let params = MeshParams::default();
    let tiling = Tiling::new(2).unwrap();
    let halo = mb_voxel_planes::halo_blocks(&params);
    // Each part built apart (as one input file on one worker), split by tile; every piece and
    // global part travels as bytes (another process, another machine) before it is merged.
    let travel = |m: &VoxelMap, what: &str| VoxelMap::from_bytes(&m.to_bytes(), Path::new(what));
    let mut owners: std::collections::BTreeMap<TileId, VoxelMap> = Default::default();
    let mut globals = Vec::new();
    let mut halo_only_pieces = 0;
    for part in &parts {
        let m = build(std::slice::from_ref(part), 0.25);
        globals.push(travel(&m.global_part().unwrap(), "global part").unwrap());
        let own_tiles: Vec<TileId> = m.tiles(tiling).iter().map(|t| t.tile).collect();
        for (tile, piece) in m.split_tiles(tiling, halo).unwrap() {
            halo_only_pieces += usize::from(!own_tiles.contains(&tile));
            let piece = travel(&piece, "piece")
                .unwrap_or_else(|e| panic!("tile {tile:?}'s piece does not load: {e}"));
            match owners.get_mut(&tile) {
                Some(o) => o.merge(&piece).unwrap(),
                None => {
                    owners.insert(tile, piece);
                }
            }
        }
    }
    assert!(
        halo_only_pieces > 0,
        "some piece must hold halo voxels only"
    );
    let whole = whole_map.mesh(&params).polygons;
    let mut union = Vec::new();
    for (tile, owner) in &mut owners {
        for g in &globals {
            owner.merge(g).unwrap();
        }
        // The owner holds exactly the whole map's restriction to its tile and halo.
        let restricted = whole_map.restrict(tiling, *tile, halo).unwrap();
        assert_eq!(owner.to_bytes(), restricted.to_bytes(), "tile {tile:?}");
        let got = owner.mesh_tile(tiling, *tile, &params).unwrap().polygons;
        assert_eq!(got, in_tile(&whole, tiling, *tile), "tile {tile:?}");
        union.extend(got);
    }
    union.sort_by_key(|p| p.key);
    assert_eq!(records(&union), records(&whole));
}

#[test]
fn tiles_of_the_3dtk_sample_join_into_the_whole_mesh() {
    let dir = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/3dtk-sample"
    ));
    let scans = common::load_uos(dir);
    if scans.is_empty() {
        println!("skipped: 3DTK sample not found at {}", dir.display());
        return;
    }
    let mut map = VoxelMap::new(0.2).unwrap();
    for (p, o) in &scans {
        map.insert(p, Some(*o), PointAttributes::default()).unwrap();
    }
    for (params, tile_blocks) in [
        (param_sets()[0], 2),
        (param_sets()[0], 5),
        (param_sets()[1], 4),
    ] {
        let n = check_tiles(&map, &params, tile_blocks, "3dtk sample");
        assert!(n > 1, "{n}");
    }
}

#[test]
fn a_part_of_a_map_is_flagged_and_a_wrong_flag_is_damage() {
    let whole = build(&synthetic_parts(), 0.25);
    let global = whole.global_part().unwrap();
    let flags = |b: &[u8]| u32::from_le_bytes([b[12], b[13], b[14], b[15]]);
    let reseal = |mut b: Vec<u8>, flags: u32| {
        b[12..16].copy_from_slice(&flags.to_le_bytes());
        let body = b.len() - 8;
        let c = mb_voxel_planes::io::checksum(&b[..body]);
        b[body..].copy_from_slice(&c.to_le_bytes());
        b
    };
    let part_flag = mb_voxel_planes::io::FLAG_PART;
    // The whole map's unseen points are among its points: no flag, and a flag set is damage.
    let b = whole.to_bytes();
    assert_eq!(flags(&b) & part_flag, 0);
    let wrong = reseal(b.clone(), flags(&b) | part_flag);
    let e = VoxelMap::from_bytes(&wrong, Path::new("whole.map")).unwrap_err();
    assert!(e.to_string().contains("whole.map"), "{e}");
    // The global part carries the whole map's unseen sums and no point: flagged, and loads.
    let g = global.to_bytes();
    assert_ne!(flags(&g) & part_flag, 0);
    let loaded = VoxelMap::from_bytes(&g, Path::new("global.map")).unwrap();
    assert_eq!(loaded.to_bytes(), g);
    let wrong = reseal(g.clone(), flags(&g) & !part_flag);
    let e = VoxelMap::from_bytes(&wrong, Path::new("global.map")).unwrap_err();
    assert!(e.to_string().contains("without a sensor"), "{e}");
}
