//! `meshbench mesh` streaming: the streamed mesh equals the batch mesh of the whole-file read
//! (every reader, the real clouds, several inputs, georeferenced coordinates), and a corrupt or
//! truncated input gives a located error after part of it was ingested, with no output file.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

use mb_core::nalgebra::{Point3, Vector3};
use mb_core::synth::SplitMix64;
use mb_core::{MesherFactory, MesherSettings, PointCloud};
use meshbench::interrupt::Stop;
use meshbench::stream_mesh::mesh_streamed;
use meshbench::{commands, ReadArgs};

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data")
}

/// The batch mesh (whole-file read, [`Mesher::mesh`]) and the streamed one, compared.
fn assert_stream_equals_batch(
    factory: &dyn MesherFactory,
    inputs: &[PathBuf],
    read: &ReadArgs,
    s: f64,
    chunk: usize,
) {
    let settings = MesherSettings::new(s);
    let ensemble = commands::load_all(inputs, read).unwrap();
    let batch = factory.create(&settings).unwrap().mesh(&ensemble).unwrap();
    let pool = rayon::ThreadPoolBuilder::new().build().unwrap();
    let stop = Stop::install().unwrap();
    let streamed = mesh_streamed(
        inputs,
        &read.options(),
        chunk,
        factory.create_streaming(&settings).unwrap().unwrap(),
        s,
        &pool,
        &stop,
    )
    .unwrap();
    let what = format!("{} on {inputs:?} in chunks of {chunk}", factory.name());
    assert_eq!(streamed.points, ensemble.point_count() as u64, "{what}");
    assert_eq!(streamed.georef_offset, ensemble.georef_offset, "{what}");
    assert!(streamed.output.mesh.triangle_count() > 0, "{what}");
    assert!(streamed.output.mesh == batch.mesh, "{what}: meshes differ");
}

fn factories() -> [&'static dyn MesherFactory; 2] {
    [
        &mb_voxel_planes::VoxelPlanesFactory,
        &mb_occupancy_cubes::OccupancyCubesFactory,
    ]
}

/// Every real cloud of `../shared/data` with its reader settings and cell (skipped when absent).
fn real_clouds() -> Vec<(Vec<PathBuf>, ReadArgs, f64)> {
    let d = data();
    let origin = Some([0.0, 0.0, 0.0]);
    let raw = |columns: &str| ReadArgs {
        format: Some(meshbench::FormatArg::Raw),
        columns: Some(columns.into()),
        sensor_origin: origin,
        ..ReadArgs::default()
    };
    let frames: Vec<PathBuf> = [
        "frame_20121214T142255.814212.pcd",
        "frame_20121214T142256.068683.pcd",
        "frame_20121214T142256.332395.pcd",
    ]
    .iter()
    .map(|f| d.join("real-dev").join(f))
    .collect();
    let clouds = vec![
        (vec![d.join("3dtk-sample")], ReadArgs::default(), 0.2),
        (frames, ReadArgs::default(), 0.02),
        (
            vec![d.join("real-dev/five_people.pcd")],
            ReadArgs::default(),
            0.05,
        ),
        (
            vec![d.join("real-dev/kitti_000008.bin")],
            raw("x,y,z,intensity"),
            0.5,
        ),
        (
            vec![d.join("real-dev/sunrgbd_000017.bin")],
            raw("x,y,z,r,g,b"),
            0.05,
        ),
        (
            vec![d.join("real-dev/lone-star.laz")],
            ReadArgs::default(),
            0.2,
        ),
        (
            vec![d.join("real-dev/4_6_crop.las")],
            ReadArgs::default(),
            2.0,
        ),
    ];
    clouds
        .into_iter()
        .filter(|(inputs, _, _)| {
            let present = inputs.iter().all(|p| p.exists());
            if !present {
                println!("NOTICE: {inputs:?} absent; skipping it");
            }
            present
        })
        .collect()
}

#[test]
fn streamed_real_clouds_mesh_as_the_batch_does() {
    for (inputs, read, s) in real_clouds() {
        for factory in factories() {
            for chunk in [mb_io::DEFAULT_CHUNK_POINTS, 1 << 15, 10_007] {
                assert_stream_equals_batch(factory, &inputs, &read, s, chunk);
            }
        }
    }
}

/// A seeded cloud of ground and walls, `n` points in random order.
fn shuffled_scene(n: usize, seed: u64) -> PointCloud {
    let mut rng = SplitMix64::new(seed);
    let pts = (0..n)
        .map(|i| {
            let p = match i % 3 {
                0 => Point3::new(rng.range(0.0, 20.0), rng.range(0.0, 20.0), 0.0),
                1 => Point3::new(rng.range(0.0, 20.0), 0.0, rng.range(0.0, 3.0)),
                _ => Point3::new(7.0, rng.range(0.0, 20.0), rng.range(0.0, 3.0)),
            };
            let noise = Vector3::new(rng.normal(), rng.normal(), rng.normal()) * 0.005;
            p + noise
        })
        .collect();
    PointCloud::from_positions(pts)
}

#[test]
fn every_reader_streams_the_batch_mesh_across_runs() {
    // 2.5 runs of points in random order (each run sorted by block inside the ingest), written
    // in every point format; the PLY also georeferenced (UTM-sized coordinates: the shift).
    let dir = tempfile::tempdir().unwrap();
    let cloud = shuffled_scene(2_600_000, 11);
    let mut utm = cloud.clone();
    for p in &mut utm.positions {
        p.x += 512_345.25;
        p.y += 5_412_000.5;
    }
    let mut files = Vec::new();
    let ply = |name: &str, c: &PointCloud, coordinates| {
        let p = dir.path().join(name);
        let layout = mb_io::PlyPointsLayout {
            count: c.len() as u64,
            coordinates,
            ..Default::default()
        };
        mb_io::write_points_ply(&p, &layout, |w| {
            for part in c.positions.chunks(100_000) {
                w.write_chunk(part, None)?;
            }
            Ok(())
        })
        .unwrap();
        p
    };
    files.push(ply("scene.ply", &cloud, mb_io::PlyCoordinate::Float32));
    files.push(ply("utm.ply", &utm, mb_io::PlyCoordinate::Float64));
    files.push(dir.path().join("scene_ascii.ply"));
    mb_io::write_cloud_ply(&files[2], &cloud, false).unwrap();
    let pcd = dir.path().join("scene.pcd");
    let mut bytes = format!(
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n\
         WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA binary\n",
        n = cloud.len()
    )
    .into_bytes();
    let mut xyz = String::new();
    for p in &cloud.positions {
        for c in [p.x, p.y, p.z] {
            bytes.extend_from_slice(&(c as f32).to_le_bytes());
        }
        xyz += &format!("{:.4} {:.4} {:.4}\n", p.x, p.y, p.z);
    }
    std::fs::write(&pcd, bytes).unwrap();
    files.push(pcd);
    let xyz_path = dir.path().join("scene.xyz");
    std::fs::write(&xyz_path, xyz).unwrap();
    files.push(xyz_path);
    for f in &files {
        assert_stream_equals_batch(
            &mb_voxel_planes::VoxelPlanesFactory,
            std::slice::from_ref(f),
            &ReadArgs::default(),
            0.1,
            mb_io::DEFAULT_CHUNK_POINTS,
        );
    }
    // Several inputs make one ensemble, in order.
    assert_stream_equals_batch(
        &mb_voxel_planes::VoxelPlanesFactory,
        &files[..2],
        &ReadArgs::default(),
        0.1,
        mb_io::DEFAULT_CHUNK_POINTS,
    );
}

#[test]
fn a_truncated_input_fails_located_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let cloud = shuffled_scene(1_500_000, 12);
    let full = dir.path().join("full.ply");
    mb_io::write_cloud_ply(&full, &cloud, true).unwrap();
    // Cut the file in the middle of a record of the second chunk.
    let bytes = std::fs::read(&full).unwrap();
    let cut = dir.path().join("cut.ply");
    std::fs::write(&cut, &bytes[..bytes.len() - bytes.len() / 4 - 5]).unwrap();
    let out = dir.path().join("mesh.ply");
    let run = Command::new(env!("CARGO_BIN_EXE_meshbench"))
        .args(["mesh", "-s", "0.1", "-o"])
        .arg(&out)
        .arg(&cut)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success());
    assert!(stderr.contains("cut.ply"), "{stderr}");
    assert!(
        stderr.contains("vertex") || stderr.contains("byte"),
        "{stderr}"
    );
    assert!(!out.exists(), "a mesh was written after the error");
    // The untouched file meshes, through the same command.
    let run = Command::new(env!("CARGO_BIN_EXE_meshbench"))
        .args(["mesh", "-s", "0.1", "-o"])
        .arg(&out)
        .arg(&full)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(String::from_utf8_lossy(&run.stderr).contains("streamed 1500000 points"));
    assert!(out.exists());
}

#[test]
fn a_map_that_will_not_fit_is_refused_with_the_voxel_size_that_would() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("scene.ply");
    mb_io::write_cloud_ply(&input, &shuffled_scene(1_500_000, 13), true).unwrap();
    let out = dir.path().join("mesh.ply");
    let run = |limit_mib: &str, s: &str| {
        Command::new(env!("CARGO_BIN_EXE_meshbench"))
            .env("MESHBENCH_MEM_LIMIT_MB", limit_mib)
            .args(["mesh", "-s", s, "-o"])
            .arg(&out)
            .arg(&input)
            .output()
            .unwrap()
    };
    // At 5 mm the 1.4 M voxels' map and mesh need far more than 300 MiB less the reserve.
    let refused = run("300", "0.005");
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(!refused.status.success());
    assert!(stderr.contains("would fit"), "{stderr}");
    assert!(stderr.contains("MESHBENCH_MEM_LIMIT_MB"), "{stderr}");
    assert!(!out.exists());
    // The same input at a coarse voxel size fits in the same limit.
    let fits = run("300", "0.5");
    assert!(
        fits.status.success(),
        "{}",
        String::from_utf8_lossy(&fits.stderr)
    );
    assert!(out.exists());
}
