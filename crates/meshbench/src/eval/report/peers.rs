//! The report's peer section: which peers ran, from which library version, what they run, how
//! they are configured like ours and the parameters they used.

use std::fmt::Write as _;

use crate::eval::context::EvalContext;
use crate::eval::csv::Row;
use crate::eval::experiments::Experiment;
use crate::peers::discover::INSTALL_HINT;
use crate::peers::PEERS;

/// Append the peer section to `md` when `--peers` asked for the peers.
pub fn write(md: &mut String, ctx: &EvalContext, rows: &[Row]) {
    if !ctx.peers.requested {
        return;
    }
    let _ = writeln!(md, "\n## Peers: PCL, VTK and Open3D on the same data\n");
    let missing = ctx.peers.installed.missing();
    if !missing.is_empty() {
        let _ = writeln!(
            md,
            "Not installed, so not run: {}; {INSTALL_HINT}.\n",
            missing.join("; ")
        );
    }
    let ran: Vec<_> = PEERS
        .iter()
        .filter_map(|p| {
            let rows: Vec<&Row> = rows
                .iter()
                .filter(|r| r.experiment == Experiment::Main.name() && r.method == p.name)
                .collect();
            (!rows.is_empty()).then_some((p, rows))
        })
        .collect();
    if ran.is_empty() {
        return;
    }
    let _ = writeln!(
        md,
        "Each peer meshed the same points as our meshers (every scan, world frame) and was timed the same way: the mesh step only (normal estimation and reconstruction; reading and writing files excluded), median of up to {} repeats (the CSV's `repeats` says how many ran), {} threads allowed (PCL uses them for its normals, VTK through vtkSMPTools, Open3D through OpenMP). Its mesh is scored by our metrics and appears in the tables, plots and pictures above under its name; `implementation` = `peer` in the CSV.\n",
        ctx.repeats, ctx.threads
    );
    let _ = writeln!(
        md,
        "| peer | library | what it runs | configured like ours |"
    );
    let _ = writeln!(md, "|---|---|---|---|");
    for (p, rows) in &ran {
        let library = rows
            .iter()
            .map(|r| r.library.as_str())
            .find(|l| !l.is_empty())
            .unwrap_or(p.library.name());
        let _ = writeln!(
            md,
            "| {} | {library} | {} | {} |",
            p.name, p.algorithm, p.configured
        );
    }
    let _ = writeln!(md, "\nParameters used (per voxel size):\n");
    for (p, rows) in &ran {
        for r in rows {
            let used = if r.status == "ok" {
                format!("`{}`", r.params)
            } else {
                format!("failed: {}", r.error)
            };
            let _ = writeln!(md, "- {} at {} m: {used}", p.name, r.voxel_size);
        }
    }
}
