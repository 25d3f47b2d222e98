//! Generate a built-in recipe into a 3DTK folder and report the time.
//!
//! `cargo run --release -p mb-sim --example generate -- thermogauss /tmp/tg [seed] [--quick]`

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let quick = args.iter().any(|a| a == "--quick");
    let pos: Vec<&String> = args.iter().filter(|a| !a.starts_with("--")).collect();
    let name = pos.first().map(|s| s.as_str()).unwrap_or("thermogauss");
    let dir = pos.get(1).map(|s| s.as_str()).unwrap_or("/tmp/mb-sim-out");
    let seed: u64 = pos.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let t0 = Instant::now();
    let recipe =
        mb_sim::recipe(name, quick).ok_or_else(|| mb_sim::SimError::UnknownRecipe(name.into()))?;
    let t_scene = t0.elapsed();
    let summary = recipe.write_3dtk(std::path::Path::new(dir), seed, 1_000_000, &|d, n| {
        eprintln!("  scan {d}/{n} at {:.2} s", t0.elapsed().as_secs_f64())
    })?;
    let total: usize = summary.points_per_scan.iter().sum();
    println!(
        "{name} v{} quick={quick} seed={seed}: {} primitives, {} scans, {} points ({:?} per scan), {:.1} MB, scene {:.3} s, total {:.2} s, threads {}",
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
    Ok(())
}
