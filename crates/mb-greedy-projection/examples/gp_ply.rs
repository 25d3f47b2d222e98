//! Mesh a PLY point cloud with greedy projection and write a binary PLY mesh; also makes the
//! comparison clouds.
//!
//! ```text
//! cargo run --release -p mb-greedy-projection --example gp_ply -- mesh IN.ply OUT.ply --cell H \
//!     [--viewpoint X Y Z] [--search-radius R] [--mu M] [--normal-k K] [--threads N]
//! cargo run --release -p mb-greedy-projection --example gp_ply -- synth plane|sphere|bigplane OUT.ply
//! cargo run --release -p mb-greedy-projection --example gp_ply -- uos scan000.3d OUT.ply
//! ```
//! `mesh` prints `GP_RESULT {json}` with `mesh_s` (normals + triangulation, I/O excluded, as
//! the PCL peer's `mesh_s`), counts and counters.

#[path = "common/check.rs"]
mod check;
#[path = "common/ply.rs"]
mod ply;

use anyhow::{bail, Context, Result};
use mb_core::{synth, MesherFactory, MesherSettings};
use mb_greedy_projection::GreedyProjectionFactory;
use nalgebra::{Point3, Vector3};

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("mesh") => mesh(&args[1..]),
        Some("synth") => synth_cloud(&args[1..]),
        Some("uos") => {
            let [_, input, output] = &args[..] else {
                bail!("usage: uos IN.3d OUT.ply");
            };
            let pts = ply::read_uos(input.as_ref())?;
            ply::write_points(output.as_ref(), &pts)?;
            println!("{} points", pts.len());
            Ok(())
        }
        Some("check") => {
            let [_, mesh, radius] = &args[..] else {
                bail!("usage: check MESH.ply RADIUS");
            };
            let (v, t) = ply::read_mesh(mesh.as_ref())?;
            let s = check::stats(&v, &t, radius.parse()?, 10.0, 120.0);
            println!("CHECK {}", serde_json::to_string(&s)?);
            Ok(())
        }
        _ => bail!("usage: gp_ply mesh|synth|uos|check ..."),
    }
}

fn synth_cloud(args: &[String]) -> Result<()> {
    let [kind, output] = args else {
        bail!("usage: synth plane|sphere|bigplane OUT.ply");
    };
    let mut rng = synth::SplitMix64::new(42);
    let pts = match kind.as_str() {
        // 101 x 101 jittered grid, 1 cm spacing, 1 mm noise.
        "plane" => synth::PlanePatch {
            center: Point3::new(0.0, 0.0, 0.0),
            normal: Vector3::z_axis(),
            size: 1.0,
            spacing: 0.01,
            jitter: 0.5,
            noise: 0.001,
        }
        .sample(&mut rng),
        // 1e6-point plane for speed runs.
        "bigplane" => synth::PlanePatch {
            center: Point3::new(0.0, 0.0, 0.0),
            normal: Vector3::z_axis(),
            size: 10.0,
            spacing: 0.01,
            jitter: 0.5,
            noise: 0.001,
        }
        .sample(&mut rng),
        // 40k points on a 1 m sphere, 2 mm radial noise.
        "sphere" => synth::sphere(Point3::origin(), 1.0, 40_000, 0.002, &mut rng),
        _ => bail!("unknown cloud {kind}"),
    };
    ply::write_points(output.as_ref(), &pts)?;
    println!("{} points", pts.len());
    Ok(())
}

fn mesh(args: &[String]) -> Result<()> {
    if args.len() < 2 {
        bail!("usage: mesh IN.ply OUT.ply --cell H [...]");
    }
    let (input, output) = (&args[0], &args[1]);
    let mut cell = None;
    let mut viewpoint = Point3::origin();
    let mut threads = 0usize;
    let mut settings = MesherSettings::default();
    let mut i = 2;
    while i < args.len() {
        let flag = args[i].as_str();
        let val = |k: usize| -> Result<&String> {
            args.get(i + k)
                .with_context(|| format!("{flag} needs a value"))
        };
        match flag {
            "--cell" => cell = Some(val(1)?.parse::<f64>()?),
            "--threads" => threads = val(1)?.parse()?,
            "--viewpoint" => {
                viewpoint = Point3::new(val(1)?.parse()?, val(2)?.parse()?, val(3)?.parse()?);
                i += 2;
            }
            f if f.starts_with("--") => {
                settings
                    .values
                    .insert(f[2..].replace('-', "_"), val(1)?.clone());
            }
            _ => bail!("unexpected argument {flag}"),
        }
        i += 2;
    }
    settings.voxel_size = cell.unwrap_or(0.0);
    let pts = ply::read_points(input.as_ref())?;
    let n = pts.len();
    let ens = synth::ensemble(pts, Some(viewpoint));
    let mesher = GreedyProjectionFactory.create(&settings)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?;
    let t0 = std::time::Instant::now();
    let out = pool.install(|| mesher.mesh(&ens))?;
    let mesh_s = t0.elapsed().as_secs_f64();
    ply::write_mesh(output.as_ref(), &out.mesh.vertices, &out.mesh.triangles)?;
    let phases: serde_json::Map<String, serde_json::Value> = out
        .timings
        .phases
        .iter()
        .map(|(k, d)| (format!("{k}_s"), d.as_secs_f64().into()))
        .collect();
    println!(
        "GP_RESULT {}",
        serde_json::json!({
            "in_points": n,
            "out_vertices": out.mesh.vertex_count(),
            "out_triangles": out.mesh.triangle_count(),
            "mesh_s": mesh_s,
            "threads": pool.current_num_threads(),
            "phases": phases,
            "counters": out.counters,
            "params": mesher.params(),
        })
    );
    Ok(())
}
