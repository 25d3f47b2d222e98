//! The suite's `report.md`: the clouds, the claims on every cloud at its cell, the plots across
//! clouds, then a section per cloud (its tables and pictures) and the peers.

use std::fmt::Write as _;

use anyhow::Result;

use super::outcome::SuiteRun;
use crate::eval::context::EvalContext;
use crate::eval::csv::Row;
use crate::eval::renders::Renders;
use crate::eval::report::claims::{self, At};
use crate::eval::report::{peers, sections};

/// The plots across clouds: file stem and caption.
pub const PLOTS: [(&str, &str); 5] = [
    ("time_per_cloud", "Meshing time per cloud"),
    ("error_per_cloud", "Point-to-surface error per cloud"),
    ("reverse_error_per_cloud", "Mesh-to-points error per cloud"),
    ("coverage_per_cloud", "Coverage per cloud"),
    ("compression_per_cloud", "Compression per cloud"),
];

/// The rows of the cloud measured in `ctx`.
pub fn rows_of(ctx: &EvalContext, rows: &[Row]) -> Vec<Row> {
    rows.iter()
        .filter(|r| r.dataset == ctx.name)
        .cloned()
        .collect()
}

/// Write `report.md` (atomically). `partial` marks a run stopped by a signal.
pub fn write(suite: &SuiteRun, rows: &[Row], partial: bool) -> Result<()> {
    let mut md = String::new();
    let _ = writeln!(md, "# meshbench evaluation: real clouds\n");
    if partial {
        let _ = writeln!(
            md,
            "> **Partial run**: interrupted after {} measurements. The tables below hold what was measured.\n",
            rows.len()
        );
    }
    let measured: Vec<(&EvalContext, &Renders)> = suite
        .clouds
        .iter()
        .filter_map(|c| c.outcome.as_ref().ok().map(|(ctx, r)| (ctx, r)))
        .collect();
    let _ = writeln!(
        md,
        "Every real cloud of `datasets/real/` from `{}`, each meshed at its own cell. Real clouds have no ground truth: the error is the point-to-surface distance both ways (input points to the mesh, and area-uniform mesh samples to the nearest input point) plus coverage (the share of points within s/2 of the mesh).\n",
        suite.data_label
    );
    clouds_table(&mut md, suite);
    if let Some((first, _)) = measured.first() {
        let _ = writeln!(md, "\n## Machine and settings\n");
        sections::machine_and_threads(&mut md, first);
        let _ = writeln!(
            md,
            "- point-to-surface over at most {} input points per cloud (seeded sample), reverse distance from 200,000 area-uniform mesh samples",
            first.args.max_error_points
        );
        if !first.args.skip.is_empty() {
            let _ = writeln!(md, "- experiments skipped: {}", first.args.skip.join(", "));
        }
    }
    let per_cloud: Vec<(&EvalContext, &Renders, Vec<Row>)> = measured
        .iter()
        .map(|(ctx, r)| (*ctx, *r, rows_of(ctx, rows)))
        .collect();
    let lines: Vec<At<'_>> = per_cloud
        .iter()
        .map(|(ctx, _, rows)| At {
            label: format!("{} ({} m)", ctx.name, ctx.reference_size),
            ctx,
            rows,
            s: ctx.reference_size,
        })
        .collect();
    if !lines.is_empty() {
        let _ = writeln!(
            md,
            "\n## The paper's {} claims on real clouds\n",
            claims::count_word(crate::claims::paper_claim_count())
        );
        claims::tables(&mut md, "cloud (cell)", &lines, rows);
    }
    let plots_dir = suite.out.join("plots");
    let rate_distortion = (
        crate::eval::plots::RATE_DISTORTION_PLOT,
        "Compact map file: bytes per voxel against the decoded error (relative to the full mesh's) per cloud",
    );
    let methods = (
        crate::eval::plots::RATE_DISTORTION_METHODS_PLOT,
        "File size against error: every method's and peer's mesh file and voxel planes' compact file, bytes per input point against the point-to-surface mean in cells, one point per cloud",
    );
    let present: Vec<_> = PLOTS
        .iter()
        .chain([&rate_distortion, &methods])
        .filter(|(name, _)| plots_dir.join(format!("{name}.png")).exists())
        .collect();
    if !present.is_empty() {
        let _ = writeln!(md, "\n## Plots across clouds\n");
        for (name, caption) in present {
            let _ = writeln!(
                md,
                "**{caption}** ([svg](plots/{name}.svg))\n\n![{caption}](plots/{name}.png)\n"
            );
        }
    }
    for (ctx, renders, cloud_rows) in &per_cloud {
        cloud_section(&mut md, ctx, renders, cloud_rows);
    }
    if let Some((first, _, _)) = per_cloud.first() {
        peers::write(&mut md, first, rows);
    }
    let _ = writeln!(
        md,
        "\nEvery number above is a row of [results.csv](results.csv) (the `dataset` column names the cloud); meshes are in `meshes/<cloud>/`, pictures in `renders/<cloud>/`."
    );
    mb_io::atomic_write(&suite.out.join("report.md"), |w| {
        std::io::Write::write_all(w, md.as_bytes())
    })?;
    let scenes: Vec<(String, String)> = per_cloud
        .iter()
        .filter_map(|(ctx, r, _)| r.scene.as_ref().map(|s| (ctx.name.clone(), s.clone())))
        .collect();
    crate::eval::report::html::write(
        &suite.out,
        "meshbench evaluation: real clouds",
        &md,
        &scenes,
    )?;
    Ok(())
}

/// Every cloud: what it is, its size, its cell and where it comes from, or why it was skipped.
fn clouds_table(md: &mut String, suite: &SuiteRun) {
    let _ = writeln!(md, "## Clouds\n");
    let _ = writeln!(
        md,
        "| cloud | what it is | points | scans | extent (m) | cell (m) | source | licence |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|");
    let mut skipped = Vec::new();
    for c in &suite.clouds {
        let m = &c.manifest;
        match &c.outcome {
            Ok((ctx, _)) => {
                let e = &ctx.data.ensemble;
                let extent = e.bounds().map_or_else(
                    || "–".to_string(),
                    |b| {
                        let x = b.extent();
                        format!("{:.1} × {:.1} × {:.1}", x.x, x.y, x.z)
                    },
                );
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {} | {extent} | {} | {} | {} |",
                    m.name,
                    m.description,
                    e.point_count(),
                    e.scans.len(),
                    ctx.reference_size,
                    m.repository,
                    m.licence
                );
            }
            Err(why) => skipped.push((m, why)),
        }
    }
    for (m, why) in skipped {
        let _ = writeln!(md, "\n- **{}** skipped: {why}", m.name);
    }
}

/// One cloud's tables and pictures.
fn cloud_section(md: &mut String, ctx: &EvalContext, renders: &Renders, rows: &[Row]) {
    let e = &ctx.data.ensemble;
    let _ = writeln!(
        md,
        "\n## {}: {} points, {} scan{}, s = {} m\n",
        ctx.name,
        e.point_count(),
        e.scans.len(),
        if e.scans.len() == 1 { "" } else { "s" },
        ctx.reference_size
    );
    let attrs = e.attributes().names();
    if !attrs.is_empty() {
        let _ = writeln!(md, "Attributes: {}.", attrs.join(", "));
    }
    sections::results(md, "###", rows);
    sections::compact_file(md, "###", rows);
    sections::single_thread(md, "###", ctx, rows);
    sections::ablations(md, "###", ctx, rows);
    sections::incremental(md, "###", ctx, rows);
    let (side, each): (Vec<_>, Vec<_>) = renders
        .images
        .iter()
        .partition(|(_, path)| path.contains("side_by_side"));
    let shown = Renders {
        images: side.into_iter().cloned().collect(),
        scene: None,
    };
    sections::pictures(md, "###", &shown);
    if !each.is_empty() {
        let links: Vec<String> = each
            .iter()
            .map(|(caption, path)| format!("[{caption}]({path})"))
            .collect();
        let _ = writeln!(md, "Each alone: {}.", links.join(", "));
    }
}
