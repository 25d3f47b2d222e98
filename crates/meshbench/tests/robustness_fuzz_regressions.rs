//! Robustness (issue 8): the fuzz targets' inputs under plain `cargo test`.
//!
//! `replay(target, bytes)` does exactly what the cargo-fuzz target of that name in `fuzz/`
//! does with one input. Every file under `tests/fuzz_regressions/<target>/` (crashes found by
//! fuzzing, kept as regressions) is replayed under `catch_unwind`, and named hostile inputs
//! (headers claiming 10^12 elements, broken compression, NaN poses, ...) must give a clear,
//! located error quickly, never a panic, a hang or a huge allocation.

#![allow(clippy::unwrap_used, clippy::expect_used)] // test helpers outside #[test] fns

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use mb_io::{read_input, InputFormat, ReadOptions};
use mb_voxel_planes::{MeshParams, VoxelMap};

fn check_loaded(l: &mb_io::Loaded) {
    assert!(l.ensemble.point_count() > 0);
    for s in &l.ensemble.scans {
        s.cloud.validate().expect("valid cloud");
        assert!(s
            .cloud
            .positions
            .iter()
            .all(|p| p.x.is_finite() && p.y.is_finite() && p.z.is_finite()));
    }
}

fn read_checked(path: &Path, format: InputFormat, options: ReadOptions) -> Result<(), String> {
    match read_input(
        path,
        &ReadOptions {
            format: Some(format),
            ..options
        },
    ) {
        Ok(l) => {
            check_loaded(&l);
            Ok(())
        }
        Err(e) => Err(e.to_string()),
    }
}

use mb_voxel_planes::io::checksum as map_checksum;

/// What fuzz target `target` does with `data`; `Err` is the reader's error message.
fn replay(dir: &Path, target: &str, data: &[u8]) -> Result<(), String> {
    let put = |name: &str, bytes: &[u8]| -> PathBuf {
        let p = dir.join(name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(&p, bytes).unwrap();
        p
    };
    let split = || data.split_first().map(|(s, r)| (*s, r));
    match target {
        "ply_ascii" => {
            let mut b = b"ply\nformat ascii 1.0\n".to_vec();
            b.extend_from_slice(data);
            read_checked(&put("in.ply", &b), InputFormat::Ply, ReadOptions::default())
        }
        "ply_binary" => {
            let Some((sel, rest)) = split() else {
                return Ok(());
            };
            let mut b = if sel & 1 == 0 {
                b"ply\nformat binary_little_endian 1.0\n".to_vec()
            } else {
                b"ply\nformat binary_big_endian 1.0\n".to_vec()
            };
            b.extend_from_slice(rest);
            let o = ReadOptions {
                strict_nonfinite: sel & 2 != 0,
                ..ReadOptions::default()
            };
            read_checked(&put("in.ply", &b), InputFormat::Ply, o)
        }
        "ply_mesh" => match mb_io::read_mesh_ply(&put("mesh.ply", data)) {
            Ok(m) => m
                .validate()
                .map_err(|e| format!("INVALID MESH {e}"))
                .map(|_| ()),
            Err(e) => Err(e.to_string()),
        },
        "pcd" => read_checked(
            &put("in.pcd", data),
            InputFormat::Pcd,
            ReadOptions::default(),
        ),
        "pcd_compressed" => {
            if data.len() < 3 {
                return Ok(());
            }
            const LAYOUTS: [(&str, &str, &str, &str); 4] = [
                ("x y z", "4 4 4", "F F F", "1 1 1"),
                ("x y z intensity", "4 4 4 4", "F F F F", "1 1 1 1"),
                ("x y z rgb", "4 4 4 4", "F F F U", "1 1 1 1"),
                ("x y z normal_x _", "8 8 8 4 1", "F F F F U", "1 1 1 1 3"),
            ];
            let (fields, size, ty, count) = LAYOUTS[(data[0] & 3) as usize];
            let width = u16::from_le_bytes([data[1], data[2]]) as u32 % 5000;
            let height = if data[0] & 4 != 0 { 2 } else { 1 };
            let mut b = format!(
                "# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {ty}\nCOUNT {count}\n\
                 WIDTH {width}\nHEIGHT {height}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {}\nDATA binary_compressed\n",
                width * height
            )
            .into_bytes();
            b.extend_from_slice(&data[3..]);
            read_checked(&put("in.pcd", &b), InputFormat::Pcd, ReadOptions::default())
        }
        "xyz" => {
            let Some((sel, rest)) = split() else {
                return Ok(());
            };
            const SPECS: [Option<&str>; 4] = [
                None,
                Some("x,y,z"),
                Some("x,y,z,intensity,_,temperature"),
                Some("_,x,y,z,red,green,blue"),
            ];
            let name = if sel & 8 != 0 { "in.csv" } else { "in.xyz" };
            let o = ReadOptions {
                columns: SPECS[(sel & 3) as usize].map(str::to_string),
                strict_nonfinite: sel & 4 != 0,
                ..ReadOptions::default()
            };
            read_checked(&put(name, rest), InputFormat::Xyz, o)
        }
        "las" => read_checked(
            &put("in.las", data),
            InputFormat::Las,
            ReadOptions::default(),
        ),
        "dtk_scan" => {
            let Some((sel, rest)) = split() else {
                return Ok(());
            };
            put("dtk_scan/scan000.pose", b"0 0 0\n0 0 0\n");
            put("dtk_scan/scan000.3d", rest);
            let o = ReadOptions {
                reflectance_is_temperature: sel & 1 != 0,
                ..ReadOptions::default()
            };
            read_checked(&dir.join("dtk_scan"), InputFormat::Dtk, o)
        }
        "dtk_pose" => {
            let Some((sel, rest)) = split() else {
                return Ok(());
            };
            let sub = if sel & 1 == 0 {
                "dtk_pose"
            } else {
                "dtk_frames"
            };
            put(
                &format!("{sub}/scan000.3d"),
                b"100 0 0\n0 100 0\n0 0 100\n50 50 50\n",
            );
            let name = if sel & 1 == 0 {
                "scan000.pose"
            } else {
                "scan000.frames"
            };
            put(&format!("{sub}/{name}"), rest);
            read_checked(&dir.join(sub), InputFormat::Dtk, ReadOptions::default())
        }
        "voxel_map" => {
            let Some((sel, rest)) = split() else {
                return Ok(());
            };
            let mut b = rest.to_vec();
            if sel & 1 == 1 {
                let c = map_checksum(&b);
                b.extend_from_slice(&c.to_le_bytes());
            }
            match VoxelMap::from_bytes(&b, Path::new("fuzz.vmap")) {
                Ok(map) => {
                    let mesh = map.mesh(&MeshParams::default()).to_triangle_mesh();
                    mesh.validate().map_err(|e| format!("INVALID MESH {e}"))?;
                    let saved = map.to_bytes();
                    if b.get(8..12) == Some(&mb_voxel_planes::io::FORMAT_VERSION.to_le_bytes()[..])
                    {
                        assert_eq!(saved, b, "map does not round-trip");
                    } else {
                        let back = VoxelMap::from_bytes(&saved, Path::new("fuzz.vmap"))
                            .map_err(|e| format!("SAVED MAP DOES NOT LOAD {e}"))?;
                        assert_eq!(
                            back.voxels(),
                            map.voxels(),
                            "old-version map changes on re-saving"
                        );
                    }
                    Ok(())
                }
                Err(e) => Err(e.to_string()),
            }
        }
        other => panic!("unknown fuzz target {other}"),
    }
}

/// Replay under catch_unwind and a time limit; returns the outcome.
fn replay_guarded(target: &str, data: &[u8]) -> Result<Result<(), String>, String> {
    let dir = tempfile::tempdir().unwrap();
    let t0 = Instant::now();
    let r = catch_unwind(AssertUnwindSafe(|| replay(dir.path(), target, data)));
    let dt = t0.elapsed();
    if dt > Duration::from_secs(10) {
        return Err(format!("{target}: took {dt:?}"));
    }
    r.map_err(|p| {
        let msg = p
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        format!("{target}: PANIC {msg}")
    })
}

#[test]
fn saved_fuzz_regressions_replay_without_panic() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let mut n = 0;
    let mut bad = Vec::new();
    for t in std::fs::read_dir(&root)
        .map(|r| r.flatten().collect::<Vec<_>>())
        .unwrap_or_default()
    {
        if !t.path().is_dir() {
            continue;
        }
        let target = t.file_name().to_string_lossy().into_owned();
        for f in std::fs::read_dir(t.path()).unwrap().flatten() {
            let data = std::fs::read(f.path()).unwrap();
            n += 1;
            match replay_guarded(&target, &data) {
                Ok(Ok(())) => {}
                Ok(Err(e)) if !e.starts_with("INVALID") => {}
                Ok(Err(e)) => bad.push(format!("{}: {e}", f.path().display())),
                Err(e) => bad.push(format!("{}: {e}", f.path().display())),
            }
        }
    }
    println!("replayed {n} saved fuzz inputs");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// Hostile inputs that must be refused with a located error (substring of the message).
#[test]
fn hostile_headers_are_refused_quickly_with_located_errors() {
    let xyz3 = "property float x\nproperty float y\nproperty float z\n";
    let cases: Vec<(&str, &str, Vec<u8>, &str)> = vec![
        ("ply ascii 1e12 vertices", "ply_ascii", format!("element vertex 1000000000000\n{xyz3}end_header\n0 0 0\n").into_bytes(), "in.ply"),
        ("ply binary 1e12 vertices", "ply_binary", [&[0u8][..], format!("element vertex 1000000000000\n{xyz3}end_header\n").as_bytes(), &[0u8; 24]].concat(), "in.ply"),
        ("ply binary u64::MAX vertices", "ply_binary", [&[1u8][..], format!("element vertex 18446744073709551615\n{xyz3}end_header\n").as_bytes()].concat(), "in.ply"),
        ("ply negative count", "ply_ascii", format!("element vertex -5\n{xyz3}end_header\n").into_bytes(), "in.ply"),
        ("ply faces 1e12", "ply_mesh", format!("ply\nformat binary_little_endian 1.0\nelement vertex 3\n{xyz3}element face 1000000000000\nproperty list uchar int vertex_indices\nend_header\n").into_bytes().into_iter().chain([0u8; 36]).collect(), "mesh.ply"),
        ("ply face index out of range", "ply_mesh", format!("ply\nformat ascii 1.0\nelement vertex 3\n{xyz3}element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").into_bytes(), "mesh.ply"),
        ("ply no end_header", "ply_ascii", format!("element vertex 1\n{xyz3}0 0 0\n").into_bytes(), "in.ply"),
        ("pcd POINTS 1e12", "pcd", b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1000000000000\nHEIGHT 1\nPOINTS 1000000000000\nDATA binary\n\0\0\0\0".to_vec(), "in.pcd"),
        ("pcd compressed sizes 4 GiB", "pcd_compressed", [&[0u8, 5, 0][..], &0xFFFF_FFF0u32.to_le_bytes(), &0xFFFF_FFF0u32.to_le_bytes(), &[0u8; 8]].concat(), "in.pcd"),
        ("pcd compressed bad back-reference", "pcd_compressed", [&[0u8, 1, 0][..], &3u32.to_le_bytes(), &12u32.to_le_bytes(), &[0xE0, 0xFF, 0xFF]].concat(), "in.pcd"),
        ("pcd COUNT 1e9", "pcd", b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1000000000\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n\0\0\0\0".to_vec(), "in.pcd"),
        ("xyz one endless line", "xyz", [&[0u8][..], &"1 ".repeat(100_000).into_bytes()].concat(), "in.xyz"),
        ("xyz only NaN", "xyz", [&[0u8][..], &b"nan nan nan\ninf 0 0\n"[..]].concat(), "in.xyz"),
        ("las 4e9 points", "las", {
            let mut h = vec![0u8; 227];
            h[..4].copy_from_slice(b"LASF");
            h[24] = 1;
            h[25] = 2;
            h[94..96].copy_from_slice(&227u16.to_le_bytes());
            h[96..100].copy_from_slice(&227u32.to_le_bytes());
            h[104] = 0;
            h[105..107].copy_from_slice(&20u16.to_le_bytes());
            h[107..111].copy_from_slice(&u32::MAX.to_le_bytes());
            for k in 0..3 {
                h[131 + 8 * k..139 + 8 * k].copy_from_slice(&0.01f64.to_le_bytes());
            }
            h
        }, "in.las"),
        ("3dtk W x H claiming 1e12", "dtk_scan", [&[0u8][..], &b"1000000 x 1000000\n1 2 3\n"[..]].concat(), "scan"),
        ("3dtk NaN pose", "dtk_pose", [&[0u8][..], &b"nan 0 0\n0 0 0\n"[..]].concat(), "pose"),
        ("3dtk frames short line", "dtk_pose", [&[1u8][..], &b"1 0 0 0 0 1\n"[..]].concat(), "frames"),
        ("voxel map 1e12 voxels", "voxel_map", {
            let mut b = b"MBVOXMAP".to_vec();
            b.extend_from_slice(&1u32.to_le_bytes());
            b.extend_from_slice(&0u32.to_le_bytes());
            b.extend_from_slice(&0.5f64.to_le_bytes());
            b.extend_from_slice(&1_000_000_000_000u64.to_le_bytes());
            b.extend_from_slice(&1u64.to_le_bytes());
            [&[1u8][..], &b].concat()
        }, "vmap"),
    ];
    let mut bad = Vec::new();
    for (name, target, data, located) in cases {
        match replay_guarded(target, &data) {
            Ok(Err(e)) if !e.starts_with("INVALID") => {
                println!("{name}: {e}");
                if !e.contains(located) {
                    bad.push(format!(
                        "{name}: error does not name the file ({located}): {e}"
                    ));
                }
            }
            // the old `W x H` first line is only a header: one point follows, so one point
            // is read, without preallocating W x H
            Ok(Ok(())) if name == "3dtk W x H claiming 1e12" => {}
            Ok(Ok(())) => bad.push(format!("{name}: accepted a hostile input")),
            Ok(Err(e)) | Err(e) => bad.push(format!("{name}: {e}")),
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// Regression (fuzz target `las`, saved as `fuzz_regressions/las/local_origin_shift_overflows_to_inf`):
/// coordinates of ±1e308 are finite, but the shift to a local origin (any coordinate beyond
/// 100 km) subtracted the floored minimum and produced `inf`, so a reader returned a
/// non-finite point. The same through PLY (double coordinates) must be a clear error too.
#[test]
fn local_origin_shift_never_produces_infinite_points() {
    let dir = tempfile::tempdir().unwrap();
    let ply = dir.path().join("span.ply");
    std::fs::write(
        &ply,
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\nend_header\n\
         -1.7e308 0 0\n1.7e308 0 0\n0 1 0\n",
    )
    .unwrap();
    match read_input(&ply, &ReadOptions::default()) {
        Ok(l) => check_loaded(&l),
        Err(e) => {
            let m = e.to_string();
            assert!(m.contains("span.ply") && m.contains("span"), "{m}");
        }
    }
    let saved = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz_regressions/las/local_origin_shift_overflows_to_inf");
    let r = replay_guarded("las", &std::fs::read(saved).unwrap());
    assert!(matches!(r, Ok(Err(_)) | Ok(Ok(()))), "{r:?}");
}

/// Regression (fuzz target `las`, saved as
/// `fuzz_regressions/las/header_point_count_times_record_length_overflows`): las 0.11.2
/// overflows `u64` in `Header::offset_to_end_of_points` on a header whose point count times
/// record length exceeds 2^64 (a panic in overflow-checked builds, a wrapped size otherwise).
/// mb-io catches it: the user gets a LAS error naming the file, never a crash.
#[test]
fn las_header_size_overflow_is_a_clear_error() {
    let saved = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz_regressions/las/header_point_count_times_record_length_overflows");
    match replay_guarded("las", &std::fs::read(saved).unwrap()) {
        Ok(Err(m)) => assert!(m.contains("in.las") && m.contains("LAS"), "{m}"),
        other => panic!("expected a LAS error, got {other:?}"),
    }
}

/// Regression (fuzz target `las`, saved as `fuzz_regressions/las/evlr_length_70_terabytes`): a
/// 600-byte LAS 1.4 file whose extended VLR claims 0x3f847ae147ae bytes made las 0.11.2
/// `Vec::resize` to 70 TB inside `Reader::new` — an allocation failure aborts the process,
/// which no `catch_unwind` can stop. mb-io now checks every EVLR header against the file
/// length before handing the file to the las crate.
#[test]
fn las_evlr_claiming_terabytes_is_refused_before_allocating() {
    let saved = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz_regressions/las/evlr_length_70_terabytes");
    match replay_guarded("las", &std::fs::read(saved).unwrap()) {
        Ok(Err(m)) => assert!(m.contains("in.las"), "{m}"),
        other => panic!("expected a LAS error, got {other:?}"),
    }
}

/// A LAS 1.4 file: `n` points of format 0, then one extended VLR whose length field says
/// `evlr_claim` bytes (of which `evlr_len` are present).
fn las14(n: u32, evlr_claim: u64, evlr_len: usize) -> Vec<u8> {
    let mut h = vec![0u8; 375];
    h[..4].copy_from_slice(b"LASF");
    h[24] = 1;
    h[25] = 4;
    h[94..96].copy_from_slice(&375u16.to_le_bytes()); // header size
    h[96..100].copy_from_slice(&375u32.to_le_bytes()); // offset to point data
    h[105..107].copy_from_slice(&20u16.to_le_bytes()); // point format 0, 20 bytes
    h[107..111].copy_from_slice(&n.to_le_bytes());
    for k in 0..3 {
        h[131 + 8 * k..139 + 8 * k].copy_from_slice(&0.01f64.to_le_bytes());
    }
    let evlr_at = 375 + 20 * u64::from(n);
    h[235..243].copy_from_slice(&evlr_at.to_le_bytes()); // start of first EVLR
    h[243..247].copy_from_slice(&1u32.to_le_bytes()); // one EVLR
    h[247..255].copy_from_slice(&u64::from(n).to_le_bytes());
    for i in 0..n as i32 {
        let mut r = [0u8; 20];
        r[..4].copy_from_slice(&(100 * i).to_le_bytes());
        r[4..8].copy_from_slice(&(50 * i).to_le_bytes());
        r[8..12].copy_from_slice(&(25 * i).to_le_bytes());
        r[14] = 0x11;
        h.extend_from_slice(&r);
    }
    let mut evlr = vec![0u8; 60];
    evlr[2..6].copy_from_slice(b"test");
    evlr[20..28].copy_from_slice(&evlr_claim.to_le_bytes());
    h.extend_from_slice(&evlr);
    h.extend(std::iter::repeat_n(7u8, evlr_len));
    h
}

/// The deterministic form of `las_evlr_claiming_terabytes_is_refused_before_allocating`: a
/// well-formed LAS 1.4 header followed by one extended VLR that claims 64 GiB (without the
/// EVLR check, las 0.11.2 tries to allocate the 64 GiB and the process aborts). A valid EVLR
/// still reads.
#[test]
fn las14_evlr_claiming_64_gib_is_refused_before_allocating() {
    let t0 = Instant::now();
    match replay_guarded("las", &las14(0, 64 << 30, 0)) {
        Ok(Err(m)) => {
            println!("{m}");
            assert!(m.contains("in.las") && m.contains("extended VLR"), "{m}");
        }
        other => panic!("expected a LAS error, got {other:?}"),
    }
    assert!(t0.elapsed() < Duration::from_secs(5));
    assert_eq!(replay_guarded("las", &las14(3, 16, 16)), Ok(Ok(())));
    assert!(matches!(
        replay_guarded("las", &las14(3, 17, 16)),
        Ok(Err(_))
    ));
}

/// Regression (fuzz target `voxel_map`, saved as `fuzz_regressions/voxel_map/voxel_size_9e307_*`):
/// a map file with a valid checksum and a voxel size of 9e307 m loaded, and meshing it
/// produced infinite vertices (the corner of voxel key 1 is 2 × 9e307 = inf). A loaded map
/// must mesh to finite vertices or be refused as corrupt.
#[test]
fn voxel_map_with_an_absurd_voxel_size_is_refused_or_meshes_finite() {
    for name in ["voxel_size_9e307_infinite_vertices", "voxel_size_9e307_b"] {
        let saved = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fuzz_regressions/voxel_map")
            .join(name);
        let r = replay_guarded("voxel_map", &std::fs::read(saved).unwrap());
        match &r {
            Ok(Err(m)) => assert!(m.contains("too large"), "{name}: {m}"),
            other => panic!("{name}: expected a refusal, got {other:?}"),
        }
    }
    // a real map, then with its voxel size patched to 1e300 (checksum fixed by the replay)
    let mut map = VoxelMap::new(0.5).unwrap();
    let mut rng = mb_core::synth::SplitMix64::new(2);
    let pts: Vec<_> = (0..400)
        .map(|_| {
            mb_core::nalgebra::Point3::new(
                rng.range(0.0, 2.0),
                rng.range(0.0, 2.0),
                0.3 + 0.001 * rng.normal(),
            )
        })
        .collect();
    let scan = mb_core::Scan::from_world_cloud("s", mb_core::PointCloud::from_positions(pts));
    map.insert_scan(&scan).unwrap();
    let mut bytes = map.to_bytes();
    bytes.truncate(bytes.len() - 8);
    assert_eq!(
        replay_guarded("voxel_map", &[&[1u8][..], &bytes].concat()),
        Ok(Ok(()))
    );
    bytes[16..24].copy_from_slice(&1e300f64.to_le_bytes());
    let r = replay_guarded("voxel_map", &[&[1u8][..], &bytes].concat());
    assert!(matches!(&r, Ok(Err(m)) if m.contains("too large")), "{r:?}");
}
