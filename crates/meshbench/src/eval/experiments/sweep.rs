//! The main sweep (every method at every voxel size, all threads) and the one-thread run at the
//! reference size: time the mesh step, write the mesh, score it.

use anyhow::Result;
use mb_core::{MesherFactory, MesherSettings};
use mb_voxel_planes::compact::CompactParams;

use super::{failed, fmt_size, settings_for, Bench, Experiment};
use crate::eval::compact::{PlanesMap, METHOD};
use crate::eval::context::EvalContext;
use crate::eval::csv::{Row, Variant};
use crate::eval::renders::RenderMesh;
use crate::eval::timing::timed;

/// One timed measurement of one mesher.
pub struct SweepUnit {
    /// The mesher.
    pub factory: &'static dyn MesherFactory,
    /// Voxel size in metres.
    pub voxel_size: f64,
    /// Worker threads.
    pub threads: usize,
    /// Main, single-thread or ablation.
    pub experiment: Experiment,
    /// The parameter value an ablation sets.
    pub variant: Option<Variant>,
}

impl SweepUnit {
    /// The progress bar's text.
    pub fn describe(&self) -> String {
        let name = self.factory.name();
        match (self.experiment, &self.variant) {
            (_, Some(v)) => {
                let with: String = v.with.iter().map(|(p, x)| format!(" {p}={x}")).collect();
                format!("{name} {}={}{with}", v.param, v.value)
            }
            (Experiment::SingleThread, None) => format!("{name} one thread"),
            _ => format!("{name} s={} m", self.voxel_size),
        }
    }
}

/// Every selected method at each of its sweep's voxel sizes, on the run's threads.
pub fn plan_main(ctx: &EvalContext) -> Vec<SweepUnit> {
    let mut plan = Vec::new();
    for f in &ctx.methods {
        for s in ctx.sizes_for(f.name()) {
            plan.push(SweepUnit {
                factory: *f,
                voxel_size: s,
                threads: ctx.threads,
                experiment: Experiment::Main,
                variant: None,
            });
        }
    }
    plan
}

/// Every selected method at the reference size on one thread (nothing when the run is on one
/// thread already).
pub fn plan_single_thread(ctx: &EvalContext) -> Vec<SweepUnit> {
    if ctx.threads == 1 {
        return Vec::new();
    }
    ctx.methods
        .iter()
        .map(|f| SweepUnit {
            factory: *f,
            voxel_size: ctx.reference_size,
            threads: 1,
            experiment: Experiment::SingleThread,
            variant: None,
        })
        .collect()
}

/// Time `mesh` `repeats` times, then (main sweep) write the mesh and (except one-thread runs)
/// score it; main-sweep meshes at the reference size are kept for the renders. In the main
/// sweep, voxel planes' map is also written as its compact file and measured.
pub fn run(unit: &SweepUnit, ctx: &EvalContext, bench: &mut Bench) -> Result<Row> {
    let (f, s) = (unit.factory, unit.voxel_size);
    let mut row = bench.base_row(ctx, unit.experiment, f.name(), s);
    row.threads = unit.threads;
    row.repeats = ctx.repeats;
    row.variant = unit.variant;
    let mut settings = settings_for(ctx, f, s);
    if let Some(v) = unit.variant {
        for (p, x) in v.with {
            settings.values.insert((*p).into(), (*x).into());
        }
        settings.values.insert(v.param.into(), v.value.into());
    }
    let pool = bench.pools.get(unit.threads)?;
    let run = match timed(
        f,
        &settings,
        &ctx.data.ensemble,
        pool,
        ctx.repeats,
        ctx.args.repeat_budget_s,
    ) {
        Ok(t) => t,
        Err(e) => return Ok(failed(row, &e)),
    };
    run.fill(&mut row);
    let mesh = run.output.mesh;
    if unit.experiment == Experiment::Main {
        let rel = ctx.file("meshes", &format!("{}_{}.ply", f.name(), fmt_size(s)));
        row.ply_bytes = Some(mb_io::write_mesh_with(
            &ctx.out.join(&rel),
            &mesh,
            mb_io::MeshFormat::PlyBinary,
            &mb_io::WriteOptions {
                georef_offset: ctx.data.ensemble.georef_offset,
            },
        )?);
        row.mesh_path = rel;
    }
    if unit.experiment != Experiment::SingleThread {
        bench.scorer.score(ctx, &mut row, &mesh, s)?;
    }
    if unit.experiment == Experiment::Main && f.name() == METHOD {
        // The mesh row stands without its compact columns; the reason goes in `error`.
        if let Err(e) = compact_file(ctx, bench, &settings, &mut row) {
            row.error = format!("compact file: {e:#}");
        }
    }
    if unit.experiment == Experiment::Main && ctx.is_reference(s) {
        bench.kept.push(RenderMesh {
            method: f.name().to_string(),
            mesh,
        });
    }
    Ok(row)
}

/// Voxel planes' compact file (default quantisation) of the map `row` measured: written beside
/// its PLY, and its columns filled.
fn compact_file(
    ctx: &EvalContext,
    bench: &mut Bench,
    settings: &MesherSettings,
    row: &mut Row,
) -> Result<()> {
    let pool = bench.pools.get(row.threads)?;
    let map = PlanesMap::build(ctx, settings, pool)?;
    let encoded = map.encode(ctx, &CompactParams::default(), pool)?;
    let rel = ctx.file(
        "meshes",
        &format!("{METHOD}_{}.vpz", fmt_size(row.voxel_size)),
    );
    mb_io::atomic_write(&ctx.out.join(&rel), |w| {
        std::io::Write::write_all(w, &encoded.bytes)
    })?;
    let full = row.p2s_mean;
    encoded.fill(row, &bench.scorer, full)
}
