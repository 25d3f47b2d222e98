//! `report.md`: what a person reads after `meshbench eval`.

use std::fmt::Write as _;

use anyhow::Result;

pub mod claims;
pub mod format;
pub mod html;
pub mod peers;
pub mod sections;

use super::context::EvalContext;
use super::csv::Row;
use super::experiments::ablation;
use super::renders::Renders;
use format::capitalised;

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
    sections::machine_and_threads(&mut md, ctx);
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

    sections::results(&mut md, "##", rows);
    sections::compact_file(&mut md, "##", rows);
    sections::ground_truth(&mut md, "##", rows);
    sections::published_protocol(&mut md, "##", rows);
    sections::single_thread(&mut md, "##", ctx, rows);
    sections::ablations(&mut md, "##", ctx, rows);
    sections::incremental(&mut md, "##", ctx, rows);
    peers::write(&mut md, ctx, rows);
    sections::pictures(&mut md, "##", renders);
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
            (
                super::plots::RATE_DISTORTION_PLOT,
                "Compact map file: bytes per voxel against the decoded mesh's error (relative to the full mesh's) over a sweep of quantisation bits",
            ),
            (
                super::plots::RATE_DISTORTION_METHODS_PLOT,
                "File size against error: every method's mesh file and voxel planes' compact file, bytes per input point against the point-to-surface mean in cells",
            ),
            ("time_vs_points", "Time against points (scaling)"),
            ("incremental_latency", "Incremental latency per scan"),
            (
                "ablation_precision_vs_coverage",
                "Precision against coverage per ablation variant",
            ),
        ]
        .into_iter()
        .map(|(name, caption)| (name.to_string(), caption.to_string()))
        .chain(ablation::groups(rows).into_iter().map(|g| {
            (
                g.plot_name.clone(),
                format!("{} ablation", capitalised(&g.title())),
            )
        })) {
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
    mb_io::atomic_write(&ctx.out.join("report.md"), |w| {
        std::io::Write::write_all(w, md.as_bytes())
    })?;
    let scenes: Vec<(String, String)> = renders
        .scene
        .iter()
        .map(|s| (ctx.name.clone(), s.clone()))
        .collect();
    html::write(
        &ctx.out,
        &format!("meshbench evaluation: {}", ctx.name),
        &md,
        &scenes,
    )?;
    Ok(())
}
