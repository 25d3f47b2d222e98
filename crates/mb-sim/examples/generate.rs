//! Generate a built-in recipe (or one of its calibration profiles) into a 3DTK folder, report
//! the time and how many points of each kind (surface, vegetation, mixed, ...) every scan has.
//!
//! `cargo run --release -p mb-sim --example generate -- thermogauss /tmp/tg [seed] [--quick]
//! [--profile 3dtk-sample]`

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

use mb_sim::ReturnKind;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let quick = args.iter().any(|a| a == "--quick");
    let profile = args
        .iter()
        .position(|a| a == "--profile")
        .and_then(|i| args.get(i + 1).cloned());
    let pos: Vec<&String> = args
        .iter()
        .enumerate()
        .filter(|(i, a)| !a.starts_with("--") && (*i == 0 || args[i - 1] != "--profile"))
        .map(|(_, a)| a)
        .collect();
    let name = pos.first().map(|s| s.as_str()).unwrap_or("thermogauss");
    let dir = pos.get(1).map(|s| s.as_str()).unwrap_or("/tmp/mb-sim-out");
    let seed: u64 = pos.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let t0 = Instant::now();
    let recipe = match &profile {
        Some(p) => mb_sim::calibration_profile(name, p),
        None => mb_sim::recipe(name, quick),
    }
    .ok_or_else(|| mb_sim::SimError::UnknownRecipe(name.into()))?;
    let t_scene = t0.elapsed();
    let summary = recipe.write_3dtk(std::path::Path::new(dir), seed, 1_000_000, &|d, n| {
        eprintln!("  scan {d}/{n} at {:.2} s", t0.elapsed().as_secs_f64())
    })?;
    let total: usize = summary.points_per_scan.iter().sum();
    println!(
        "{name} v{} quick={quick} profile={profile:?} seed={seed}: {} primitives, {} scans, {} points ({:?} per scan), {:.1} MB, scene {:.3} s, total {:.2} s, threads {}",
        recipe.version,
        recipe.scene.primitives.len(),
        summary.points_per_scan.len(),
        total,
        summary.points_per_scan,
        summary.bytes as f64 / 1e6,
        t_scene.as_secs_f64(),
        t0.elapsed().as_secs_f64(),
        rayon::current_num_threads()
    );
    let kinds = [
        ReturnKind::Surface,
        ReturnKind::Vegetation,
        ReturnKind::Mixed,
        ReturnKind::Moving,
        ReturnKind::Platform,
        ReturnKind::Spurious,
        ReturnKind::NoEcho,
    ];
    if std::env::var_os("MB_SIM_KINDS").is_some() {
        for i in 0..recipe.poses.len() {
            let scan = recipe.simulate_scan(i, seed).unwrap();
            let counts: Vec<String> = kinds
                .iter()
                .map(|k| format!("{k:?} {}", scan.count(*k)))
                .collect();
            println!(
                "  {}: rays {}, {}",
                scan.name,
                scan.rays_cast,
                counts.join(", ")
            );
            let text: String = scan
                .kind
                .iter()
                .map(|k| format!("{}\n", *k as u8))
                .collect();
            std::fs::write(format!("{dir}/{}.kind", scan.name), text)?;
        }
    }
    Ok(())
}
