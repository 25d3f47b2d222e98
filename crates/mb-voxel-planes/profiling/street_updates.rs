//! The harness's incremental experiment outside the harness: the simulated street's sweeps fed
//! one at a time to an [`IncrementalMap`], insert and update timed apart, with the windows each
//! update re-solved:
//! `cargo run --release -p mb-voxel-planes --example street_updates -- [cell] [threads] [recipe]
//! [sweeps]` (defaults 0.2, 2, lidar-street, all). Prints the medians over the sweeps after the
//! first (which meshes everything) and the time per re-solved window. Under callgrind, count
//! the updates alone with `--collect-atstart=no --toggle-collect='*IncrementalMap*update*'`;
//! `MB_SCANS=FILE` keeps the simulated sweeps in FILE (written on the first run, read after),
//! so a run under valgrind does not simulate.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

use mb_voxel_planes::{IncrementalMap, MeshParams};

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cell: f64 = args.first().map_or(0.2, |v| v.parse().unwrap());
    let threads: usize = args.get(1).map_or(2, |v| v.parse().unwrap());
    let recipe = args.get(2).map_or("lidar-street", String::as_str);
    let sweeps: usize = args.get(3).map_or(usize::MAX, |v| v.parse().unwrap());
    let cached = std::env::var_os("MB_SCANS").map(std::path::PathBuf::from);
    let scans = match cached.as_deref().filter(|p| p.exists()) {
        Some(p) => read_scans(p),
        None => {
            let ensemble = mb_sim::recipes::recipe(recipe, false)
                .expect("recipe")
                .ensemble(1);
            if let Some(p) = &cached {
                write_scans(p, &ensemble.scans);
            }
            ensemble.scans
        }
    };
    let params = MeshParams::default();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let mut map = IncrementalMap::with_voxel_size(cell).unwrap();
    let (mut insert, mut update, mut both, mut per_window) = (vec![], vec![], vec![], vec![]);
    let mut windows = vec![];
    for (i, scan) in scans.iter().take(sweeps).enumerate() {
        let (ti, tu, solved) = pool.install(|| {
            let t0 = Instant::now();
            map.insert_scan(scan).unwrap();
            let t1 = Instant::now();
            let delta = map.update(&params);
            let t2 = Instant::now();
            let solved = delta.recomputed;
            drop(delta);
            ((t1 - t0).as_secs_f64(), (t2 - t1).as_secs_f64(), solved)
        });
        if i == 0 {
            continue; // the first update meshes the whole map
        }
        insert.push(ti * 1e3);
        update.push(tu * 1e3);
        both.push((ti + tu) * 1e3);
        per_window.push((ti + tu) * 1e6 / solved.max(1) as f64);
        windows.push(solved as f64);
    }
    println!(
        "{recipe} at {cell} m, {threads} threads, {} sweeps: insert + update median {:.2} ms (max {:.2}); \
         insert {:.2} ms, update {:.2} ms; {:.0} windows re-solved, {:.3} µs a window",
        both.len(),
        median(both.clone()),
        both.iter().copied().fold(0.0, f64::max),
        median(insert),
        median(update),
        median(windows),
        median(per_window)
    );
}

/// The sweeps as raw little-endian numbers: per scan the point count, the sensor origin, the
/// positions and the intensities (NaN where the scan has none).
fn write_scans(path: &std::path::Path, scans: &[mb_core::Scan]) {
    let mut out: Vec<u8> = Vec::new();
    out.extend((scans.len() as u64).to_le_bytes());
    for s in scans {
        out.extend((s.cloud.len() as u64).to_le_bytes());
        let o = s
            .sensor_origin_in_world
            .expect("simulated sweeps have a sensor");
        for v in [o.x, o.y, o.z] {
            out.extend(v.to_le_bytes());
        }
        for (i, p) in s.cloud.positions.iter().enumerate() {
            for v in [p.x, p.y, p.z] {
                out.extend(v.to_le_bytes());
            }
            let intensity = s.cloud.intensity.as_ref().map_or(f32::NAN, |v| v[i]);
            out.extend(intensity.to_le_bytes());
        }
    }
    std::fs::write(path, out).unwrap();
}

/// The sweeps [`write_scans`] wrote.
fn read_scans(path: &std::path::Path) -> Vec<mb_core::Scan> {
    let bytes = std::fs::read(path).unwrap();
    let mut at = 0;
    let mut take = |n: usize| {
        at += n;
        &bytes[at - n..at]
    };
    let u64_at = |b: &[u8]| u64::from_le_bytes(b.try_into().unwrap());
    let f64_at = |b: &[u8]| f64::from_le_bytes(b.try_into().unwrap());
    let count = u64_at(take(8));
    (0..count)
        .map(|i| {
            let n = u64_at(take(8)) as usize;
            let o = [0; 3].map(|_| f64_at(take(8)));
            let mut cloud = mb_core::PointCloud::default();
            let mut intensity = Vec::with_capacity(n);
            for _ in 0..n {
                let p = [0; 3].map(|_| f64_at(take(8)));
                cloud
                    .positions
                    .push(nalgebra::Point3::new(p[0], p[1], p[2]));
                intensity.push(f32::from_le_bytes(take(4).try_into().unwrap()));
            }
            if intensity.iter().all(|v| !v.is_nan()) {
                cloud.intensity = Some(intensity);
            }
            let mut scan = mb_core::Scan::from_world_cloud(format!("sweep{i}"), cloud);
            scan.sensor_origin_in_world = Some(nalgebra::Point3::new(o[0], o[1], o[2]));
            scan
        })
        .collect()
}
