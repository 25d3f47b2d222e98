//! The peers in the main sweep: each installed peer at the voxel sizes of the mesher it stands
//! beside, timed the same way as ours (the mesh step only, median of repeats), its mesh written
//! and scored by the same metrics.

use anyhow::Result;

use super::{failed, fmt_size, Bench, Experiment};
use crate::eval::context::EvalContext;
use crate::eval::csv::Row;
use crate::eval::renders::RenderMesh;
use crate::eval::timing::fill_timing;
use crate::peers::run::PeerJob;
use crate::peers::{Peer, Scale};

/// One peer at one voxel size.
pub struct PeerUnit {
    /// The peer.
    pub peer: &'static Peer,
    /// Voxel size in metres.
    pub voxel_size: f64,
}

impl PeerUnit {
    /// The progress bar's text.
    pub fn describe(&self) -> String {
        format!("{} s={} m", self.peer.name, self.voxel_size)
    }
}

/// Every runnable peer at its voxel sizes.
pub fn plan(ctx: &EvalContext) -> Vec<PeerUnit> {
    let mut plan = Vec::new();
    for &peer in &ctx.peers.runnable {
        for voxel_size in ctx.sizes_for(peer.mirrors.unwrap_or(peer.name)) {
            plan.push(PeerUnit { peer, voxel_size });
        }
    }
    plan
}

/// Run the peer, write its mesh, score it; its mesh at the reference size is kept for the
/// renders.
pub fn run(unit: &PeerUnit, ctx: &EvalContext, bench: &mut Bench) -> Result<Row> {
    let (peer, s) = (unit.peer, unit.voxel_size);
    let mut row = bench.base_row(ctx, Experiment::Main, peer.name, s);
    row.implementation = "peer".into();
    row.threads = ctx.threads;
    row.repeats = ctx.repeats;
    let Some(tool) = ctx.peers.installed.tool(peer.library) else {
        return Ok(failed(
            row,
            &anyhow::anyhow!("{} is not installed", peer.library.name()),
        ));
    };
    row.library = tool.version.clone();
    let options = match (peer.options)(&Scale::new(s, &ctx.params)) {
        Ok(o) => o,
        Err(e) => return Ok(failed(row, &e)),
    };
    let job = PeerJob {
        peer,
        tool,
        options,
        threads: ctx.threads,
        repeats: ctx.repeats,
        budget_s: ctx.args.repeat_budget_s,
    };
    let tag = format!("{}_{}", peer.name, fmt_size(s));
    let run = match job.run(bench.peer_input(ctx)?, &tag) {
        Ok(r) => r,
        Err(e) => return Ok(failed(row, &e)),
    };
    row.params = run.params.to_string();
    row.repeats = run.repeats.len();
    fill_timing(&mut row, &run.repeats[0], &run.repeats, None);
    let rel = ctx.file("meshes", &format!("{tag}.ply"));
    row.ply_bytes = Some(mb_io::write_mesh_with(
        &ctx.out.join(&rel),
        &run.mesh,
        mb_io::MeshFormat::PlyBinary,
        &mb_io::WriteOptions {
            georef_offset: ctx.data.ensemble.georef_offset,
        },
    )?);
    row.mesh_path = rel;
    bench.scorer.score(ctx, &mut row, &run.mesh, s)?;
    if ctx.is_reference(s) {
        bench.kept.push(RenderMesh {
            method: peer.name.to_string(),
            mesh: run.mesh,
        });
    }
    Ok(row)
}
