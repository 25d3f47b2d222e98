//! `report.md`: what a person reads after `meshbench eval`.

use std::fmt::Write as _;

use anyhow::Result;

mod claims;
mod format;
mod peers;

use super::context::EvalContext;
use super::csv::Row;
use super::experiments::ablation;
use super::renders::Renders;
use format::{f, find, machine, mm, ratio};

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

    claims::write(&mut md, ctx, rows);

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
    for group in ablation::groups(rows) {
        let _ = writeln!(
            md,
            "\n## {} {} ablation (s = {} m)\n",
            capitalised(group.method),
            group.param,
            ctx.reference_size
        );
        let _ = writeln!(
            md,
            "| {} | parameters | time (s) | triangles | p2s mean (mm) | reverse mean (mm) | coverage |",
            group.param
        );
        let _ = writeln!(md, "|---|---|---|---|---|---|---|");
        for r in &group.rows {
            let _ = writeln!(
                md,
                "| {} | `{}` | {} | {} | {} | {} | {} |",
                r.variant.map_or_else(String::new, |v| group.label(v.value)),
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
    peers::write(&mut md, ctx, rows);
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
        ]
        .into_iter()
        .map(|(name, caption)| (name.to_string(), caption.to_string()))
        .chain(
            ablation::groups(rows)
                .into_iter()
                .map(|g| (g.plot_name, format!("{} ablation", capitalised(g.param)))),
        ) {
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

/// `text` with its first letter in upper case.
fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(c) => c.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}
