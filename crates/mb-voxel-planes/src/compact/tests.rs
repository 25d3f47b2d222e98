//! The compact file against the full-precision mesh, under deltas, and against hostile bytes.
#![allow(clippy::unwrap_used)]

use nalgebra::Point3;

use crate::compact::{checksum, CompactError, CompactKind, CompactMap, CompactParams};
use crate::incremental::IncrementalMap;
use crate::map::{PointAttributes, VoxelMap};
use crate::mesh::params::MeshParams;
use crate::scene::{building_scene, SweepScanner};

/// A sweep: points, sensor origin, intensity per point.
type Sweep = (Vec<Point3<f64>>, Point3<f64>, Vec<f32>);

/// Sweeps of the simulated hall from a few places, with an intensity per point.
fn sweeps(n: usize) -> Vec<Sweep> {
    let scene = building_scene();
    (0..n)
        .map(|i| {
            let o = Point3::new(2.0 + 1.5 * i as f64, 3.0 + 0.7 * i as f64, 1.6);
            let pts = SweepScanner::full(o, 60_000, 7 + i as u64).scan_points(&scene);
            let intensity = pts
                .iter()
                .map(|p| (p.z * 13.0).sin() as f32 * 40.0 + 60.0)
                .collect();
            (pts, o, intensity)
        })
        .collect()
}

fn map_of(scans: &[Sweep], attrs: bool) -> VoxelMap {
    let mut map = VoxelMap::new(0.1).unwrap();
    for (p, o, i) in scans {
        let a = PointAttributes {
            intensity: attrs.then_some(&i[..]),
            temperature: None,
            colour: None,
        };
        map.insert(p, Some(*o), a).unwrap();
    }
    map
}

#[test]
fn decoded_mesh_is_the_full_one_up_to_quantisation() {
    let map = map_of(&sweeps(2), true);
    for (mesh, params) in [
        (MeshParams::default(), CompactParams::default()),
        (
            whole_cut(),
            CompactParams {
                normal_bits: 8,
                offset_bits: 8,
                planarity: true,
                zstd_level: 0,
                ..CompactParams::default()
            },
        ),
        (
            MeshParams::default(),
            CompactParams {
                rect_bits: 8,
                ..CompactParams::default()
            },
        ),
        (
            MeshParams::default(),
            CompactParams {
                rect_bits: 6,
                ..CompactParams::default()
            },
        ),
    ] {
        let full = map.mesh(&mesh);
        let c = CompactMap::from_map(&map, &mesh, &params);
        let bytes = c.to_bytes(params.zstd_level);
        let back = CompactMap::from_bytes(&bytes).unwrap();
        assert_eq!(back, c);
        assert_eq!(
            back.to_bytes(params.zstd_level),
            bytes,
            "re-encoding changes the file"
        );
        let dec = back.polygons();
        assert_eq!(
            dec.polygons.len(),
            full.polygons.len(),
            "a polygon for every voxel"
        );
        assert!(dec.has_intensity && dec.has_source);
        // The tilt of an octahedral code of b bits is below 1.6 cells of 2/(2^b − 1) rad
        // (module `octahedral`'s test).
        let tilt = 3.2 / f64::from((1u32 << c.quant.normal_bits) - 1);
        for (a, b) in dec.polygons.iter().zip(&full.polygons) {
            assert_eq!((a.key, a.class, a.source), (b.key, b.class, b.source));
            assert!(a.normal.dot(&b.normal) > tilt.cos(), "{:?}", a.key);
            let (ia, ib) = (a.intensity.unwrap(), b.intensity.unwrap());
            assert!((ia - ib).abs() <= 0.5 * 80.0 / 4095.0 + 1e-3, "{ia} {ib}");
            if params.planarity {
                assert!((a.planarity - b.planarity).abs() <= 0.5 / 255.0 + 1e-6);
            }
        }
        let per_voxel = bytes.len() as f64 / c.voxels.len() as f64;
        let cols: Vec<String> = crate::compact::payload_columns(&c)
            .iter()
            .map(|col| {
                format!(
                    "{:.3}",
                    zstd::bulk::compress(col, 9).unwrap().len() as f64 / c.voxels.len() as f64
                )
            })
            .collect();
        let rects = c.voxels.iter().filter(|v| v.rect.is_some()).count();
        eprintln!(
            "extent {}, rect bits {}: {per_voxel:.3} bytes a voxel, {} voxels ({rects} with a rectangle), columns {cols:?}",
            mesh.extent.as_str(),
            params.rect_bits,
            c.voxels.len()
        );
        let m = back.to_triangle_mesh();
        m.validate().unwrap();
        let (a, b) = (m.area(), full.to_triangle_mesh().area());
        eprintln!("  area decoded / full {:.4}", a / b);
        // Within 1 % with the default 8-bit rectangle codes; 6-bit ones (steps of 1/64 voxel
        // edge, the floor of a lone point) round the small fill polygons' half-extents by more.
        let tol = if params.rect_bits >= 8 { 0.01 } else { 0.03 };
        assert!((a - b).abs() < tol * b, "area {a} decoded, {b} full");
        assert!(per_voxel < 12.0, "{per_voxel} bytes a voxel");
    }
}

/// The incremental map of the delta tests before their first step: sweep 0, meshed.
fn first_sweep_map(scans: &[Sweep], mesh: &MeshParams) -> IncrementalMap {
    let mut map = IncrementalMap::with_voxel_size(0.1).unwrap();
    map.insert(&scans[0].0, Some(scans[0].1), PointAttributes::default())
        .unwrap();
    map.update(mesh);
    map
}

/// Step `step` (1 to 4) of the delta tests: insert sweeps 1, 2 and 3, then remove sweep 0, so
/// the deltas hold every kind of change.
fn change_step(map: &mut IncrementalMap, scans: &[Sweep], step: usize) {
    let none = PointAttributes::default();
    if step < 4 {
        map.insert(&scans[step].0, Some(scans[step].1), none)
            .unwrap();
    } else {
        map.remove(&scans[0].0, Some(scans[0].1), none).unwrap();
    }
}

#[test]
fn deltas_applied_to_the_base_give_the_final_map() {
    let scans = sweeps(4);
    let params = CompactParams::default();
    let mesh = MeshParams::default();
    let mut map = first_sweep_map(&scans, &mesh);
    let base_bytes = CompactMap::from_map(map.map(), &mesh, &params).to_bytes(3);
    let mut receiver = CompactMap::from_bytes(&base_bytes).unwrap();
    // The deltas take the receiver's bits (the map's were chosen by rate control); a
    // second receiver gets the deltas thinned against what it holds.
    let params = params.with_quant(receiver.quant);
    let mut thin_receiver = receiver.clone();
    let (mut sent, mut changed) = (0, 0);
    for step in 1..5 {
        change_step(&mut map, &scans, step);
        let delta = map.update(&mesh);
        let d = CompactMap::from_delta(&map, &delta, &params);
        assert_eq!(d.kind, CompactKind::Delta);
        let bytes = d.to_bytes(3);
        let back = CompactMap::from_bytes(&bytes).unwrap();
        assert_eq!(back, d);
        if step == 4 {
            assert!(
                !back.removed.is_empty(),
                "removing a sweep removes polygons"
            );
        }
        receiver.apply(&back).unwrap();
        let thin = d.without_unchanged(&thin_receiver);
        changed += back.voxels.len() + back.removed.len();
        sent += thin.voxels.len() + thin.removed.len();
        let thin = CompactMap::from_bytes(&thin.to_bytes(3)).unwrap();
        thin_receiver.apply(&thin).unwrap();
        assert_eq!(
            thin_receiver, receiver,
            "step {step}: thinning changes nothing"
        );
    }
    assert!(sent < changed, "{sent} voxels sent of {changed} changed");
    let last = CompactMap::from_map(map.map(), &mesh, &params);
    assert_eq!(receiver.voxels, last.voxels);
    assert!(receiver.apply(&last).is_err(), "a map is not a delta");
}

#[test]
fn deltas_coded_against_the_receiver_give_the_final_map_in_fewer_bytes() {
    let scans = sweeps(4);
    let mesh = MeshParams::default();
    let mut map = first_sweep_map(&scans, &mesh);
    let first = CompactMap::from_map(map.map(), &mesh, &CompactParams::default());
    let mut receiver = CompactMap::from_bytes(&first.to_bytes(3)).unwrap();
    let params = CompactParams::default().with_quant(receiver.quant);
    let (mut relative, mut alone) = (0, 0);
    for step in 1..5 {
        change_step(&mut map, &scans, step);
        let delta = map.update(&mesh);
        let d = CompactMap::from_delta(&map, &delta, &params).without_unchanged(&receiver);
        // The sender's mirror is the receiver here; a second map stands for a receiver
        // that missed this delta.
        let bytes = d.to_delta_bytes(3, &receiver).unwrap();
        relative += bytes.len();
        alone += d.to_bytes(3).len();
        let e = CompactMap::from_bytes(&bytes).unwrap_err().to_string();
        assert!(e.contains("apply_bytes"), "{e}");
        let mut expected = receiver.clone();
        expected.apply(&d).unwrap();
        let stale = receiver.clone();
        receiver.apply_bytes(&bytes).unwrap();
        assert_eq!(receiver, expected, "step {step}");
        // Applied again (to the map it already changed), the delta is refused.
        if !d.voxels.is_empty() && stale != receiver {
            let e = receiver
                .clone()
                .apply_bytes(&bytes)
                .unwrap_err()
                .to_string();
            assert!(e.contains("digest") && e.contains("missed"), "{e}");
        }
        // A self-contained delta still applies through apply_bytes.
        let mut again = stale;
        again.apply_bytes(&d.to_bytes(3)).unwrap();
        assert_eq!(again, expected);
    }
    let last = CompactMap::from_map(map.map(), &mesh, &params);
    assert_eq!(receiver.voxels, last.voxels);
    assert!(
        relative < alone,
        "{relative} bytes coded against the receiver, {alone} alone"
    );
    assert!(
        last.to_delta_bytes(3, &receiver).is_err(),
        "a map is not coded against a base"
    );
}

#[test]
fn damaged_relative_deltas_give_located_errors() {
    let scans = sweeps(2);
    let mesh = MeshParams::default();
    let mut map = first_sweep_map(&scans, &mesh);
    let base = CompactMap::from_map(map.map(), &mesh, &CompactParams::default());
    let params = CompactParams::default().with_quant(base.quant);
    change_step(&mut map, &scans, 1);
    let delta = map.update(&mesh);
    // Stored (level 0), so the payload's bytes stand in the file as they are.
    let bytes = CompactMap::from_delta(&map, &delta, &params)
        .to_delta_bytes(0, &base)
        .unwrap();
    let reseal = |mut b: Vec<u8>| {
        let body = b.len() - 4;
        let crc = checksum(&b[..body]);
        b[body..].copy_from_slice(&crc.to_le_bytes());
        b
    };
    // Truncated: every cut fails cleanly, the checksum named.
    for cut in (0..bytes.len()).step_by(bytes.len() / 20 + 1) {
        assert!(base.clone().apply_bytes(&bytes[..cut]).is_err());
    }
    let e = base
        .clone()
        .apply_bytes(&bytes[..bytes.len() - 1])
        .unwrap_err()
        .to_string();
    assert!(e.contains("checksum"), "{e}");
    // The base digest (the payload's first column: its u32 length, then 4 bytes) changed and
    // resealed: refused as coded against another map.
    let mut b = bytes.clone();
    b[crate::compact::format::HEADER + 4] ^= 1;
    let e = base
        .clone()
        .apply_bytes(&reseal(b))
        .unwrap_err()
        .to_string();
    assert!(e.contains("digest"), "{e}");
    // The digest column's length changed: a located error naming the column.
    let mut b = bytes.clone();
    b[crate::compact::format::HEADER] = 9;
    let e = base
        .clone()
        .apply_bytes(&reseal(b))
        .unwrap_err()
        .to_string();
    assert!(e.contains("base map digest") && e.contains("byte"), "{e}");
    // Flipped bytes elsewhere, resealed: an error or a map whose mesh is valid.
    let mut rng = mb_core::synth::SplitMix64::new(9);
    for _ in 0..200 {
        let mut b = bytes.clone();
        let i = crate::compact::format::HEADER
            + 8
            + (rng.next_u64() % (b.len() - crate::compact::format::HEADER - 12) as u64) as usize;
        b[i] ^= 1 << (rng.next_u64() % 8);
        let mut m = base.clone();
        if m.apply_bytes(&reseal(b)).is_ok() {
            m.to_triangle_mesh().validate().unwrap();
        }
    }
}

#[test]
fn hostile_bytes_give_located_errors() {
    let map = map_of(&sweeps(1), true);
    let c = CompactMap::from_map(&map, &MeshParams::default(), &CompactParams::default());
    assert!(c.voxels.iter().any(|v| v.rect.is_some()));
    for level in [0, 3] {
        let bytes = c.to_bytes(level);
        // Every truncation fails cleanly.
        for cut in (0..bytes.len())
            .step_by(bytes.len() / 30 + 1)
            .chain([bytes.len() - 1])
        {
            assert!(CompactMap::from_bytes(&bytes[..cut]).is_err());
        }
        // Flipped bytes, resealed so the checks behind the checksum are reached: an error or a
        // map whose mesh is valid, never a panic.
        let mut rng = mb_core::synth::SplitMix64::new(5);
        for _ in 0..100 {
            let mut b = bytes.clone();
            let body = b.len() - 4;
            let i = (rng.next_u64() % body as u64) as usize;
            b[i] ^= 1 << (rng.next_u64() % 8);
            let crc = checksum(&b[..body]);
            b[body..].copy_from_slice(&crc.to_le_bytes());
            if let Ok(m) = CompactMap::from_bytes(&b) {
                m.to_triangle_mesh().validate().unwrap();
            }
        }
    }
    let mut b = c.to_bytes(0);
    let body = b.len() - 4;
    let e = CompactMap::from_bytes(&b[..b.len() - 1])
        .unwrap_err()
        .to_string();
    assert!(e.contains("checksum"), "{e}");
    // A voxel count far beyond the payload is refused before any allocation.
    b[52..60].copy_from_slice(&u64::MAX.to_le_bytes());
    let crc = checksum(&b[..body]);
    b[body..].copy_from_slice(&crc.to_le_bytes());
    let e = CompactMap::from_bytes(&b).unwrap_err();
    assert!(
        matches!(
            e,
            CompactError::Malformed {
                field: "voxel count",
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("byte 52"), "{e}");
    let e = CompactMap::from_bytes(b"MBVOXMAP whatever")
        .unwrap_err()
        .to_string();
    assert!(e.contains("magic") && e.contains("byte 0"), "{e}");
}

#[test]
fn one_solve_gives_the_mesh_and_the_compact_map() {
    let map = map_of(&sweeps(1), true);
    let mesh = MeshParams::default();
    let params = CompactParams::default();
    let (c, m) = CompactMap::from_map_meshed(&map, &mesh, &params);
    assert_eq!(c, CompactMap::from_map(&map, &mesh, &params));
    let full = map.triangle_mesh_timed(&mesh, &mut Default::default()).0;
    assert_eq!(m.triangles, full.triangles);
    assert_eq!(m.vertices, full.vertices);
}

#[test]
fn rate_control_follows_the_tolerance() {
    let map = map_of(&sweeps(1), false);
    let mesh = MeshParams::default();
    let bits = |t: f64| {
        let p = CompactParams {
            rate_tolerance: t,
            ..CompactParams::default()
        };
        let q = CompactMap::from_map(&map, &mesh, &p).quant;
        (q.normal_bits, q.offset_bits)
    };
    let (loose, tight) = (bits(0.05), bits(0.0005));
    assert!(
        tight.0 >= loose.0 && tight.1 > loose.1,
        "{tight:?} against {loose:?}"
    );
    assert_eq!(bits(0.0), (10, 10), "0: the fixed bits");
}

#[test]
fn version_2_files_still_load() {
    // Without rectangles and stored, version 2's columns are version 3's: a version 3 file
    // relabelled as version 2 (checksum recomputed) loads to the same map.
    let map = map_of(&sweeps(1), true);
    let c = CompactMap::from_map(&map, &whole_cut(), &CompactParams::default());
    assert!(c.voxels.iter().all(|v| v.rect.is_none()));
    let mut b = c.to_bytes(0);
    b[8..10].copy_from_slice(&2u16.to_le_bytes());
    let body = b.len() - 4;
    let crc = checksum(&b[..body]);
    b[body..].copy_from_slice(&crc.to_le_bytes());
    assert_eq!(CompactMap::from_bytes(&b).unwrap(), c);
    // A version 2 file cannot use the per-column coder.
    let mut z = c.to_bytes(3);
    z[8..10].copy_from_slice(&2u16.to_le_bytes());
    let body = z.len() - 4;
    let crc = checksum(&z[..body]);
    z[body..].copy_from_slice(&crc.to_le_bytes());
    let e = CompactMap::from_bytes(&z).unwrap_err().to_string();
    assert!(e.contains("coder"), "{e}");
}

#[test]
fn empty_map_round_trips() {
    let map = VoxelMap::new(0.5).unwrap();
    let c = CompactMap::from_map(&map, &whole_cut(), &CompactParams::default());
    let back = CompactMap::from_bytes(&c.to_bytes(9)).unwrap();
    assert_eq!(back, c);
    assert!(back.polygons().polygons.is_empty());
}

/// Whole-cube cuts (no rectangles).
fn whole_cut() -> MeshParams {
    MeshParams {
        extent: crate::mesh::params::Extent::Cube,
        ..MeshParams::default()
    }
}

#[test]
fn decoded_area_is_the_full_one_within_a_percent() {
    let map = map_of(&sweeps(2), false);
    let mesh = MeshParams::default();
    let (c, full) = CompactMap::from_map_meshed(&map, &mesh, &CompactParams::default());
    let decoded = CompactMap::from_bytes(&c.to_bytes(9))
        .unwrap()
        .to_triangle_mesh();
    let (a, b) = (decoded.area(), full.area());
    assert!((a / b - 1.0).abs() < 0.01, "area {a} against {b}");
}
