//! Time this crate against VTK's vtkUnsignedDistance + vtkMarchingCubes on the real 3DTK sample,
//! same points, same grid spacing, same iso. Needs /work/peers (see its README) and the sample.
//!
//! ```text
//! cargo run --release -p mb-marching-cubes --example compare_vtk -- [H] [PEERS_DIR]
//! ```
//! Prints the median of 3 runs of each, and the ratio, in one run of the program.

#![allow(clippy::unwrap_used, clippy::expect_used)]

#[path = "../tests/common/mod.rs"]
mod common;

use std::io::Write;
use std::process::Command;
use std::time::Instant;

use mb_core::{MesherFactory, MesherSettings};
use mb_marching_cubes::MarchingCubesFactory;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let h: f64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(0.1);
    let peers = args.get(2).cloned().unwrap_or_else(|| "/work/peers".into());
    let Some(dir) = common::sample_dir() else {
        return Ok(());
    };
    let e = common::load_uos(&dir, &[0, 1, 2]);
    let pts: Vec<[f32; 3]> = e
        .scans
        .iter()
        .flat_map(|s| {
            s.cloud
                .positions
                .iter()
                .map(|p| [p.x as f32, p.y as f32, p.z as f32])
        })
        .collect();
    let tmp = std::env::temp_dir().join("mb_mc_compare");
    std::fs::create_dir_all(&tmp)?;
    let ply = tmp.join("points.ply");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&ply)?);
    write!(f, "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nend_header\n", pts.len())?;
    for p in &pts {
        for c in p {
            f.write_all(&c.to_le_bytes())?;
        }
    }
    drop(f);
    println!(
        "{} points, h = {h} m, {} threads",
        pts.len(),
        rayon::current_num_threads()
    );
    for iso_frac in [0.5, mb_marching_cubes::DEFAULT_ISO_FACTOR] {
        let mesher =
            MarchingCubesFactory.create(&MesherSettings::new(h).with("iso", iso_frac * h))?;
        let mut ours = Vec::new();
        let mut last = None;
        for _ in 0..3 {
            let t0 = Instant::now();
            let out = mesher.mesh(&e)?;
            ours.push(t0.elapsed().as_secs_f64());
            last = Some(out);
        }
        let out = last.ok_or("no run")?;
        let mut vtk = Vec::new();
        let mut vtk_tris = 0.0;
        for _ in 0..3 {
            let o = Command::new(format!("{peers}/py"))
                .arg(format!("{peers}/mesh_vtk.py"))
                .args([
                    "vtk_udist",
                    ply.to_str().ok_or("path")?,
                    tmp.join("vtk.ply").to_str().ok_or("path")?,
                ])
                .args([
                    "--cell",
                    &h.to_string(),
                    "--iso-frac",
                    &iso_frac.to_string(),
                ])
                .output()?;
            let s = String::from_utf8_lossy(&o.stdout);
            let Some(line) = s.lines().find(|l| l.starts_with("PEER_RESULT")) else {
                println!("VTK peer failed: {}", String::from_utf8_lossy(&o.stderr));
                return Ok(());
            };
            let j: serde_json::Value =
                serde_json::from_str(line.trim_start_matches("PEER_RESULT").trim())?;
            vtk.push(j["mesh_s"].as_f64().ok_or("mesh_s")?);
            vtk_tris = j["out_triangles"].as_f64().unwrap_or(0.0);
        }
        let (o, v) = (median(ours), median(vtk));
        println!(
            "iso {iso_frac:.2} h: ours {o:.3} s ({} tris, {} grid vertices; phases {:?}), VTK udist+MC {v:.3} s ({vtk_tris} tris): VTK / ours = {:.1}x",
            out.mesh.triangle_count(),
            out.counters["grid_vertices"],
            out.timings.phases.iter().map(|(n, d)| format!("{n} {:.0} ms", d.as_secs_f64() * 1e3)).collect::<Vec<_>>(),
            v / o
        );
    }
    Ok(())
}
