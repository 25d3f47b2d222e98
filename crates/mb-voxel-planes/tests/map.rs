//! The map: incremental == batch, thread-count determinism, coarsen, save/load, the factory.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::needless_range_loop)]

mod common;

use common::mesh_bytes;
use mb_core::synth::SplitMix64;
use mb_core::{Ensemble, MeshError, MesherFactory, MesherSettings, PointCloud, Scan};
use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::{
    FillStrategy, IncrementalMap, MeshParams, Polygon, VoxelMap, VoxelMapError, VoxelPlanesFactory,
    VoxelPolygons, WindowMode,
};
use nalgebra::Point3;
use rustc_hash::FxHashMap;

const S: f64 = 0.1;

/// Small scans of the hall from several poses, sectors of a sweep, with attributes on some.
fn scans(count: usize, points: usize) -> Vec<Scan> {
    let scene = building_scene();
    (0..count)
        .map(|i| {
            let mut rng = SplitMix64::new(i as u64 + 100);
            let origin = Point3::new(
                rng.range(-15.0, 15.0),
                rng.range(-8.0, 8.0),
                rng.range(1.0, 2.0),
            );
            let a0 = rng.range(0.0, 6.0);
            let mut sc = SweepScanner::full(origin, points, i as u64);
            sc.azimuth = (a0, a0 + 0.6);
            let mut scan = sc.scan(&scene, &format!("scan{i}"));
            if i % 2 == 0 {
                let n = scan.cloud.len();
                scan.cloud.temperature =
                    Some((0..n).map(|j| 20.0 + (j % 17) as f32 * 0.1).collect());
                scan.cloud.intensity = Some((0..n).map(|j| (j % 251) as f32).collect());
            }
            if i % 3 != 1 {
                // Colour from the position, with noise, so sums and rounding are exercised.
                let c = scan
                    .cloud
                    .positions
                    .iter()
                    .map(|p| {
                        let f = |v: f64, k: f64| ((v * k).sin() * 100.0 + 128.0) as u8;
                        [
                            f(p.x, 1.3),
                            f(p.y, 0.7),
                            f(p.z, 2.1).wrapping_add((rng.next_u64() % 7) as u8),
                        ]
                    })
                    .collect();
                scan.cloud.color = Some(c);
            }
            scan
        })
        .collect()
}

fn batch(scans: &[&Scan], params: &MeshParams) -> VoxelPolygons {
    let mut m = VoxelMap::new(S).unwrap();
    for s in scans {
        m.insert_scan(s).unwrap();
    }
    m.mesh(params)
}

#[test]
fn incremental_equals_batch_under_random_insert_remove() {
    // Exact statistics: after any sequence of inserts and removals, the incremental mesh is
    // byte for byte the batch mesh of the surviving scans, for every window mode and fill
    // strategy, on any thread count.
    let all = scans(8, 40_000);
    let fills = [
        FillStrategy::LodSplat,
        FillStrategy::None,
        FillStrategy::Lod,
    ];
    for (seed, threads) in [(1u64, 1usize), (2, 3), (3, 2), (4, 8), (5, 1), (6, 2)] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut rng = SplitMix64::new(seed);
            let params = MeshParams {
                window: WindowMode::NAMES
                    .iter()
                    .filter_map(|n| WindowMode::parse(n))
                    .nth((seed % 3) as usize)
                    .unwrap(),
                fill: fills[(seed % 3) as usize],
                ..MeshParams::default()
            };
            let mut map = IncrementalMap::with_voxel_size(S).unwrap();
            let mut inside = vec![false; all.len()];
            // A replica fed only by deltas must track the map's polygons.
            let mut replica: FxHashMap<_, Polygon> = FxHashMap::default();
            for step in 0..14 {
                let i = (rng.next_u64() % all.len() as u64) as usize;
                if inside[i] {
                    map.remove_scan(&all[i]).unwrap();
                } else {
                    map.insert_scan(&all[i]).unwrap();
                }
                inside[i] = !inside[i];
                if step % 3 == 2 || step == 13 {
                    let d = map.update(&params);
                    for k in &d.deleted {
                        assert!(replica.remove(k).is_some());
                    }
                    for (k, p) in d.changed {
                        replica.insert(k, p);
                    }
                    let cur = map.polygons().polygons;
                    assert_eq!(cur.len(), replica.len());
                    assert!(cur.iter().all(|p| replica.get(&p.key) == Some(p)));
                    // The cache equals a batch mesh of the same map exactly.
                    assert_eq!(
                        cur,
                        map.map().mesh(&params).polygons,
                        "seed {seed} step {step}"
                    );
                    let survivors: Vec<&Scan> = all
                        .iter()
                        .zip(&inside)
                        .filter(|x| *x.1)
                        .map(|x| x.0)
                        .collect();
                    let b = batch(&survivors, &params);
                    assert_eq!(
                        cur, b.polygons,
                        "seed {seed} step {step}: not the batch mesh"
                    );
                }
            }
        });
    }
}

#[test]
fn removing_everything_empties_the_map() {
    let all = scans(3, 20_000);
    let mut map = IncrementalMap::with_voxel_size(S).unwrap();
    for s in &all {
        map.insert_scan(s).unwrap();
    }
    let params = MeshParams::default();
    let first = map.update(&params);
    assert!(first.full && !first.changed.is_empty());
    for s in &all {
        map.remove_scan(s).unwrap();
    }
    assert!(map.map().is_empty());
    assert_eq!(map.map().point_count(), 0);
    let d = map.update(&params);
    assert_eq!(d.deleted.len(), first.changed.len());
    assert!(map.current_mesh().is_empty());
    // Removing what is not there is refused and leaves the map unchanged.
    let e = map.remove_scan(&all[0]).unwrap_err();
    assert!(matches!(e, VoxelMapError::RemoveMismatch { .. }), "{e}");
    assert!(e.to_string().contains("remove exactly the scan"));
}

#[test]
fn thread_count_does_not_change_the_mesh() {
    let all = scans(2, 120_000); // several 32k-point chunks per scan
    let ens = Ensemble {
        scans: all,
        ..Ensemble::default()
    };
    let mesher = VoxelPlanesFactory.create(&MesherSettings::new(S)).unwrap();
    let mut outs = Vec::new();
    for n in [1, 2, 8] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap();
        let out = pool.install(|| mesher.mesh(&ens)).unwrap();
        outs.push(mesh_bytes(&out.mesh));
        // The mesher triangulates as it cuts; the polygon route must give the same bytes.
        let polys = pool.install(|| {
            batch(
                &ens.scans.iter().collect::<Vec<_>>(),
                &MeshParams::default(),
            )
        });
        assert_eq!(out.counters["polygons"], polys.polygons.len() as f64);
        let via = pool.install(|| polys.to_triangle_mesh());
        assert!(
            outs.last() == Some(&mesh_bytes(&via)),
            "{n} threads: the polygon route differs"
        );
    }
    assert!(outs[0].len() > 1000);
    assert!(
        outs.iter().all(|b| *b == outs[0]),
        "mesh bytes differ across thread counts"
    );
}

#[test]
fn coarsen_equals_direct_build_at_twice_the_size() {
    let all = scans(3, 30_000);
    let mut fine = VoxelMap::new(S).unwrap();
    let mut direct = VoxelMap::new(2.0 * S).unwrap();
    for s in &all {
        fine.insert_scan(s).unwrap();
        direct.insert_scan(s).unwrap();
    }
    let coarse = fine.coarsen();
    assert_eq!(coarse.voxel_size(), 2.0 * S);
    let (a, b) = (coarse.voxels(), direct.voxels());
    assert_eq!(a.len(), b.len());
    for ((ka, sa), (kb, sb)) in a.iter().zip(&b) {
        assert_eq!(ka, kb);
        assert_eq!(sa.n, sb.n);
        // The fine map rounded coordinates to s/65536, the direct one to 2s/65536: the sums
        // agree to that rounding (half a step per point and coordinate).
        let n = f64::from(sa.n);
        for (x, y) in sa.s1.iter().zip(&sb.s1) {
            assert!((x - y).abs() <= n * 2e-5, "{ka:?}: {x} vs {y}");
        }
        for (x, y) in sa.s2.iter().zip(&sb.s2) {
            assert!((x - y).abs() <= n * 4e-5, "{ka:?}: {x} vs {y}");
        }
        // Sensor sums are per run of points in a voxel, so they agree in direction only.
        let (u, v) = (
            nalgebra::Vector3::from(sa.sensor.map(f64::from)),
            nalgebra::Vector3::from(sb.sensor.map(f64::from)),
        );
        assert!(u.normalize().dot(&v.normalize()) > 0.99, "{ka:?}");
        let (xa, xb) = (coarse.attributes(*ka), direct.attributes(*kb));
        assert_eq!(xa.map(|x| x.n_temperature), xb.map(|x| x.n_temperature));
        // Colour sums are integers: coarsening keeps them exactly.
        assert_eq!(xa.map(|x| (x.rgb, x.n_rgb)), xb.map(|x| (x.rgb, x.n_rgb)));
    }
    // The meshes are equally good: the rounding of coordinates (s/65536 against 2s/65536)
    // moves centroids across the middle of a voxel (another octant window) and turns planes
    // whose two smallest eigenvalues nearly tie, so polygons are compared by the mean distance
    // of the points to them.
    for fill in [FillStrategy::None, FillStrategy::LodSplat] {
        let params = MeshParams {
            fill,
            ..MeshParams::default()
        };
        let (a, b) = (coarse.mesh(&params).polygons, direct.mesh(&params).polygons);
        assert_eq!(a.len(), b.len(), "{fill:?}");
        let sample: Vec<Point3<f64>> = all
            .iter()
            .flat_map(|s| s.cloud.positions.iter().step_by(50).copied())
            .collect();
        let ea = common::mean_point_to_surface(&sample, &a, 2.0 * S);
        let eb = common::mean_point_to_surface(&sample, &b, 2.0 * S);
        assert!(
            (ea - eb).abs() <= 0.02 * eb + 1e-4 * S,
            "{fill:?}: {ea} vs {eb}"
        );
    }
}

#[test]
fn save_load_round_trip_and_damaged_files() {
    let all = scans(2, 20_000);
    let mut map = VoxelMap::new(S).unwrap();
    for s in &all {
        map.insert_scan(s).unwrap();
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hall.vxm");
    map.save(&path).unwrap();
    let back = VoxelMap::load(&path).unwrap();
    assert_eq!(back.voxels(), map.voxels());
    assert_eq!(back.point_count(), map.point_count());
    assert_eq!(back.has_attributes(), (true, true));
    assert!(back.has_colour());
    for (k, _) in map.voxels() {
        assert_eq!(back.attributes(k), map.attributes(k));
    }
    let params = MeshParams::default();
    assert_eq!(back.mesh(&params), map.mesh(&params));
    assert!(IncrementalMap::new(back.clone()).update(&params).full);
    assert_eq!(back.to_bytes(), std::fs::read(&path).unwrap());
    let bytes = std::fs::read(&path).unwrap();
    let bytes_per_voxel = (bytes.len() - 128) as f64 / map.len() as f64;
    // Moments 100, intensity and temperature sums 24, colour sums 28.
    assert_eq!(bytes_per_voxel, 152.0);

    let write = |name: &str, b: &[u8]| {
        let p = dir.path().join(name);
        std::fs::write(&p, b).unwrap();
        p
    };
    let err = |p| VoxelMap::load(p).unwrap_err();
    // Foreign file.
    let e = err(write(
        "foreign.ply",
        b"ply\nformat binary_little_endian 1.0\nend_header\n",
    ));
    assert!(matches!(e, VoxelMapError::NotAVoxelMap { .. }), "{e}");
    assert!(matches!(
        err(write("empty", b"")),
        VoxelMapError::NotAVoxelMap { .. }
    ));
    // Truncated.
    let e = err(write("trunc", &bytes[..bytes.len() - 50]));
    assert!(matches!(e, VoxelMapError::Truncated { .. }), "{e}");
    assert!(e.to_string().contains("damaged"));
    // A huge voxel count is caught against the file length before any allocation.
    let mut huge = bytes.clone();
    huge[24..32].copy_from_slice(&(u64::MAX / 2).to_le_bytes());
    assert!(matches!(
        err(write("huge", &huge)),
        VoxelMapError::Truncated { .. }
    ));
    // A flipped bit in the body.
    let mut flip = bytes.clone();
    flip[200] ^= 0x10;
    let e = err(write("flip", &flip));
    assert!(matches!(e, VoxelMapError::Corrupt { .. }), "{e}");
    // Newer version.
    let mut ver = bytes.clone();
    ver[8] = 9;
    let e = err(write("ver", &ver));
    assert!(
        matches!(e, VoxelMapError::UnsupportedVersion { found: 9, .. }),
        "{e}"
    );
    // Missing file.
    assert!(matches!(
        err(dir.path().join("absent")),
        VoxelMapError::Io { .. }
    ));
    // The save replaced the file atomically: no temporary left behind.
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(left.len(), 7);
}

#[test]
fn factory_params_and_mesher_output() {
    let f = VoxelPlanesFactory;
    assert_eq!(f.name(), "voxel-planes");
    let names: Vec<_> = f.params().iter().map(|p| p.name).collect();
    assert_eq!(
        names,
        [
            "window",
            "min_points",
            "planarity_min",
            "skip_nonplanar",
            "fill",
            "fill_levels",
            "splat_scale",
            "extent",
            "extent_sigma",
            "extent_floor",
            "fill_extent_sigma"
        ]
    );
    let e = f
        .create(&MesherSettings::new(S).with("windw", "octant"))
        .err()
        .unwrap();
    assert!(e.to_string().contains("no such parameter"), "{e}");
    assert!(matches!(
        f.create(&MesherSettings::new(0.0)).err(),
        Some(MeshError::InvalidParameter { .. })
    ));
    assert!(f
        .create(&MesherSettings::new(S).with("window", "cube"))
        .is_err());
    assert!(f
        .create(&MesherSettings::new(S).with("planarity_min", "2"))
        .is_err());
    let m = f
        .create(
            &MesherSettings::new(S)
                .with("window", "anchored")
                .with("min_points", "5")
                .with("skip_nonplanar", "true"),
        )
        .unwrap();
    assert_eq!(m.params()["window"], "anchored");
    assert_eq!(m.params()["min_points"], 5);

    let all = scans(2, 30_000);
    let ens = Ensemble {
        scans: all.clone(),
        ..Ensemble::default()
    };
    let out = f
        .create(&MesherSettings::new(S))
        .unwrap()
        .mesh(&ens)
        .unwrap();
    assert!(out.mesh.validate().is_ok());
    for phase in ["accumulate", "window", "fit", "fill", "cut", "triangulate"] {
        assert!(out.timings.get(phase).is_some(), "{phase}");
    }
    for c in ["occupied_voxels", "polygons", "planar_voxels", "map_bytes"] {
        assert!(out.counters[c] > 0.0, "{c}");
    }
    let names: Vec<_> = out
        .mesh
        .face_scalars
        .iter()
        .map(|s| s.name.as_str())
        .collect();
    assert_eq!(
        names,
        ["planarity", "intensity", "temperature", "plane_source"]
    );
    let t = out.mesh.face_scalar("temperature").unwrap();
    assert!(t
        .iter()
        .filter(|v| v.is_finite())
        .all(|v| (19.9..=21.7).contains(v)));
    // Without attributes: planarity and the fill's plane source only.
    let mut bare = all[1].clone();
    bare.cloud = PointCloud::from_positions(bare.cloud.positions.clone());
    let out2 = f
        .create(&MesherSettings::new(S))
        .unwrap()
        .mesh(&Ensemble::single(bare))
        .unwrap();
    assert_eq!(out2.mesh.face_scalars.len(), 2);
    // Non-finite input is a typed error.
    let mut bad = all[1].clone();
    bad.cloud.positions[5].x = f64::NAN;
    assert!(matches!(
        f.create(&MesherSettings::new(S))
            .unwrap()
            .mesh(&Ensemble::single(bad)),
        Err(MeshError::NonFiniteInput { index: 5, .. })
    ));

    // The incremental mesher through the trait equals the batch mesh.
    let mut inc = f
        .create_incremental(&MesherSettings::new(S))
        .unwrap()
        .unwrap();
    for s in &all {
        inc.insert(s).unwrap();
        inc.update().unwrap();
    }
    assert_eq!(mesh_bytes(&inc.current_mesh()), mesh_bytes(&out.mesh));
}

#[test]
fn out_of_range_and_bad_attributes_are_rejected() {
    let mut map = VoxelMap::new(1e-6).unwrap();
    let e = map
        .insert(&[Point3::new(5.0e6, 0.0, 0.0)], None, Default::default())
        .unwrap_err();
    assert!(matches!(e, VoxelMapError::OutOfRange { .. }), "{e}");
    let e = map
        .insert(
            &[Point3::new(0.0, 0.0, 0.0)],
            None,
            mb_voxel_planes::PointAttributes {
                intensity: Some(&[1.0, 2.0]),
                temperature: None,
                colour: None,
            },
        )
        .unwrap_err();
    assert!(matches!(e, VoxelMapError::AttributeLength { .. }));
    assert!(map.is_empty());
    assert!(VoxelMap::new(-1.0).is_err());
}
