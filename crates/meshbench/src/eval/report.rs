//! `report.md`: what a person reads after `meshbench eval`.

use std::fmt::Write as _;

use anyhow::Result;

use super::csv::Row;
use super::measure::Renders;
use super::EvalContext;

fn f(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.digits$}"),
        _ => "–".into(),
    }
}

fn mm(v: Option<f64>) -> String {
    f(v.map(|x| x * 1000.0), 2)
}

/// Machine description from /proc (Linux), else a placeholder.
fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let mem = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemTotal"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<f64>().ok())
        })
        .map(|kb| format!("{:.1} GiB", kb / 1024.0 / 1024.0))
        .unwrap_or_else(|| "unknown memory".into());
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    format!("{cpu}, {cores} cores, {mem}")
}

fn find<'a>(rows: &'a [Row], exp: &str, method: &str, s: f64) -> Option<&'a Row> {
    rows.iter().find(|r| {
        r.experiment == exp
            && r.method == method
            && r.status == "ok"
            && (r.voxel_size - s).abs() < 1e-12
    })
}

fn ratio(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 && a.is_finite() && b.is_finite() => Some(a / b),
        _ => None,
    }
}

/// Write `report.md` (atomically). `partial` marks a run stopped by a signal.
pub fn write(ctx: &EvalContext, rows: &[Row], renders: &Renders, partial: bool) -> Result<()> {
    let mut md = String::new();
    let p = &ctx.data.provenance;
    let _ = writeln!(md, "# meshbench evaluation: {}\n", ctx.name);
    if partial {
        let _ = writeln!(
            md,
            "> **Partial run**: interrupted after {} measurements. The tables below hold what was measured.\n",
            rows.len()
        );
    }
    let _ = writeln!(md, "## Data\n");
    let _ = writeln!(md, "- dataset: **{}** ({})", ctx.name, p.kind);
    let _ = writeln!(md, "- source: {}", p.source);
    if let Some(seed) = p.seed {
        let _ = writeln!(
            md,
            "- simulated: seed {seed}, recipe version {}",
            p.recipe_version
                .map(|v| v.to_string())
                .unwrap_or_else(|| "?".into())
        );
    }
    if let Some(n) = &ctx.data.notice {
        let _ = writeln!(md, "- note: {n}");
    }
    let e = &ctx.data.ensemble;
    let _ = writeln!(md, "- {} scans, {} points", e.scans.len(), e.point_count());
    if let Some(b) = e.bounds() {
        let x = b.extent();
        let _ = writeln!(md, "- extent {:.1} × {:.1} × {:.1} m", x.x, x.y, x.z);
    }
    let attrs = e.attributes().names();
    if !attrs.is_empty() {
        let _ = writeln!(md, "- attributes: {}", attrs.join(", "));
    }
    let _ = writeln!(md, "\n## Machine and settings\n");
    let _ = writeln!(md, "- {}", machine());
    let _ = writeln!(
        md,
        "- {} threads for the main runs (plus one-thread runs), median of {} repeats",
        ctx.threads, ctx.repeats
    );
    let _ = writeln!(
        md,
        "- voxel sizes {:?} m; reference size {} m (one-thread, ablation, scaling, incremental, renders)",
        ctx.voxel_sizes, ctx.reference_size
    );
    let _ = writeln!(
        md,
        "- point-to-surface over at most {} input points (seeded sample), reverse distance from 200,000 area-uniform mesh samples; coverage = share of points within s/2 of the mesh",
        ctx.args.max_error_points
    );

    // The paper's claims.
    let _ = writeln!(md, "\n## The paper's three claims, measured\n");
    let _ = writeln!(
        md,
        "| voxel size | MC time / VP time ({} thr) | MC time / VP time (1 thr) | MC error / VP error | VP compression / GP compression |",
        ctx.threads
    );
    let _ = writeln!(md, "|---|---|---|---|---|");
    let paper = "| paper | ≈ 3× | ≈ 3× | ≈ 10× | ≈ 300× |";
    let _ = writeln!(md, "{paper}");
    for &s in &ctx.voxel_sizes {
        let vp = find(rows, "main", "voxel-planes", s);
        let mc = find(rows, "main", "marching-cubes", s);
        let gp = find(rows, "main", "greedy-projection", s);
        let speed = ratio(mc.and_then(|r| r.time_s), vp.and_then(|r| r.time_s));
        let speed1 = if (s - ctx.reference_size).abs() < 1e-12 {
            let one = |m: &str| {
                rows.iter()
                    .find(|r| r.experiment == "single-thread" && r.method == m && r.status == "ok")
                    .and_then(|r| r.time_s)
            };
            ratio(one("marching-cubes"), one("voxel-planes"))
        } else {
            None
        };
        let err = ratio(mc.and_then(|r| r.p2s_mean), vp.and_then(|r| r.p2s_mean));
        let comp = ratio(
            vp.and_then(|r| r.compression_bytes),
            gp.and_then(|r| r.compression_bytes),
        );
        let x = |v: Option<f64>| v.map(|v| format!("{v:.1}×")).unwrap_or_else(|| "–".into());
        let _ = writeln!(
            md,
            "| {s} m | {} | {} | {} | {} |",
            x(speed),
            x(speed1),
            x(err),
            x(comp)
        );
    }
    let _ = writeln!(
        md,
        "\nRatios are taken within this one run (same machine, same moment). VP = voxel planes, MC = marching cubes (the parameters in the CSV say which field), GP = greedy projection."
    );

    let _ = writeln!(md, "\n## Results per method and voxel size\n");
    let _ = writeln!(
        md,
        "| method | s (m) | time (s) | vertices | triangles | compression | p2s mean (mm) | p2s p95 (mm) | reverse mean (mm) | coverage | peak MB | status |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows.iter().filter(|r| r.experiment == "main") {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.method,
            r.voxel_size,
            f(r.time_s, 3),
            r.vertices
                .map(|v| v.to_string())
                .unwrap_or_else(|| "–".into()),
            r.triangles
                .map(|v| v.to_string())
                .unwrap_or_else(|| "–".into()),
            f(r.compression_bytes, 1),
            mm(r.p2s_mean),
            mm(r.p2s_p95),
            mm(r.s2p_mean),
            f(r.coverage, 3),
            f(r.peak_mem_bytes.map(|b| b as f64 / 1e6), 0),
            if r.status == "ok" {
                "ok".to_string()
            } else {
                format!("failed: {}", r.error)
            }
        );
    }
    if rows.iter().any(|r| r.gt_fscore.is_some()) {
        let _ = writeln!(md, "\n## Against the exact ground truth (simulated data)\n");
        let _ = writeln!(
            md,
            "| method | s (m) | accuracy (mm) | completeness (mm) | Chamfer-L1 (mm) | precision | recall | F-score (τ = s) |"
        );
        let _ = writeln!(md, "|---|---|---|---|---|---|---|---|");
        for r in rows
            .iter()
            .filter(|r| r.experiment == "main" && r.gt_fscore.is_some())
        {
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                r.method,
                r.voxel_size,
                mm(r.gt_accuracy_mean),
                mm(r.gt_completeness_mean),
                mm(r.gt_chamfer_l1),
                f(r.gt_precision, 3),
                f(r.gt_recall, 3),
                f(r.gt_fscore, 3)
            );
        }
    }
    let single: Vec<&Row> = rows
        .iter()
        .filter(|r| r.experiment == "single-thread")
        .collect();
    if !single.is_empty() {
        let _ = writeln!(
            md,
            "\n## One thread vs {} threads (s = {} m)\n",
            ctx.threads, ctx.reference_size
        );
        let _ = writeln!(
            md,
            "| method | 1 thread (s) | {} threads (s) | speed-up |",
            ctx.threads
        );
        let _ = writeln!(md, "|---|---|---|---|");
        for r in single {
            let multi = find(rows, "main", &r.method, ctx.reference_size).and_then(|m| m.time_s);
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} |",
                r.method,
                f(r.time_s, 3),
                f(multi, 3),
                f(ratio(r.time_s, multi), 2)
            );
        }
    }
    let abl: Vec<&Row> = rows.iter().filter(|r| r.experiment == "ablation").collect();
    if !abl.is_empty() {
        let _ = writeln!(
            md,
            "\n## Voxel-planes window ablation (s = {} m)\n",
            ctx.reference_size
        );
        let _ = writeln!(
            md,
            "| parameters | time (s) | triangles | p2s mean (mm) | reverse mean (mm) | coverage |"
        );
        let _ = writeln!(md, "|---|---|---|---|---|---|");
        for r in abl {
            let _ = writeln!(
                md,
                "| `{}` | {} | {} | {} | {} | {} |",
                r.params,
                f(r.time_s, 3),
                r.triangles
                    .map(|v| v.to_string())
                    .unwrap_or_else(|| "–".into()),
                mm(r.p2s_mean),
                mm(r.s2p_mean),
                f(r.coverage, 3)
            );
        }
    }
    let inc: Vec<&Row> = rows
        .iter()
        .filter(|r| r.experiment == "incremental")
        .collect();
    if !inc.is_empty() {
        let _ = writeln!(
            md,
            "\n## Incremental updates (s = {} m)\n",
            ctx.reference_size
        );
        let _ = writeln!(md, "| method | scans | median latency per scan (ms) | max (ms) | final mesh equals batch |");
        let _ = writeln!(md, "|---|---|---|---|---|");
        let mut names: Vec<&str> = inc.iter().map(|r| r.method.as_str()).collect();
        names.dedup();
        for m in names {
            let mut lat: Vec<f64> = inc
                .iter()
                .filter(|r| r.method == m)
                .filter_map(|r| r.update_s)
                .collect();
            lat.sort_by(f64::total_cmp);
            let eq = inc
                .iter()
                .filter(|r| r.method == m)
                .find_map(|r| r.incremental_equals_batch)
                .map(|b| if b { "yes" } else { "NO" })
                .unwrap_or("–");
            let _ = writeln!(
                md,
                "| {m} | {} | {} | {} | {eq} |",
                lat.len(),
                f(lat.get(lat.len() / 2).map(|t| t * 1000.0), 1),
                f(lat.last().map(|t| t * 1000.0), 1)
            );
        }
    }
    if !renders.images.is_empty() {
        let _ = writeln!(md, "\n## Pictures\n");
        for (caption, path) in &renders.images {
            let _ = writeln!(md, "**{caption}**\n\n![{caption}]({path})\n");
        }
    }
    let plots_dir = ctx.out.join("plots");
    if plots_dir.exists() {
        let _ = writeln!(md, "\n## Plots\n");
        for (name, caption) in [
            ("time_per_method", "Time per method"),
            ("error_per_method", "Error per method"),
            ("compression_per_method", "Compression per method"),
            ("error_vs_voxel_size", "Error against voxel size"),
            (
                "compression_vs_voxel_size",
                "Compression against voxel size",
            ),
            ("time_vs_voxel_size", "Time against voxel size"),
            ("error_vs_compression", "Error against compression"),
            ("time_vs_points", "Time against points (scaling)"),
            ("incremental_latency", "Incremental latency per scan"),
            ("window_ablation", "Window ablation"),
        ] {
            if plots_dir.join(format!("{name}.png")).exists() {
                let _ = writeln!(
                    md,
                    "**{caption}** ([svg](plots/{name}.svg))\n\n![{caption}](plots/{name}.png)\n"
                );
            }
        }
    }
    let _ = writeln!(
        md,
        "\nEvery number above is a row of [results.csv](results.csv); meshes are in `meshes/`."
    );
    let bytes = md.into_bytes();
    mb_io::atomic_write(&ctx.out.join("report.md"), |w| {
        std::io::Write::write_all(w, &bytes)
    })?;
    Ok(())
}
