//! `meshbench eval`: the evaluation of one dataset.
//!
//! Plan: resolve the dataset (real, simulated look-alike or a user path), then run the
//! experiments ([`experiments`]): the main sweep over voxel sizes (all threads, median of
//! repeats; voxel planes' map also written as its compact file, decoded and scored: [`compact`]),
//! the compact file's rate-distortion sweep of quantisation bits, a one-thread run at the
//! reference voxel size, the ablations the meshers declare,
//! the scaling experiment (seeded subsamples 1/16..1) and the incremental experiment (scans fed
//! one at a time). Every measurement is one CSV row; the CSV is rewritten atomically after each
//! row, so an interrupted run leaves a complete, parseable file. Then plots, renders and
//! `report.md`, whose claim tables come from [`crate::claims`]. `eval real` runs the real-data
//! suite ([`suite`]): the same on every real cloud, into one report.

mod args;
mod compact;
mod context;
mod csv;
mod experiments;
mod plan;
mod plots;
mod renders;
mod report;
mod row_log;
mod runner;
mod scoring;
mod suite;
mod timing;
mod views;

use std::collections::BTreeMap;
use std::time::Instant;

use anyhow::Result;

pub use args::EvalArgs;

use crate::interrupt::{Interrupted, Stop};
use context::EvalContext;
use renders::Renders;
use row_log::RowLog;

/// Run the evaluation.
pub fn run(args: EvalArgs, params: BTreeMap<String, String>) -> Result<()> {
    if args.target == suite::TARGET {
        return suite::run(args, params);
    }
    let stop = Stop::install()?;
    let t0 = Instant::now();
    let ctx = EvalContext::prepare(args, params)?;
    ctx.announce();
    let mut log = RowLog::new(ctx.out.join("results.csv"));
    // Whatever happens, the rows measured so far are on disk (rewritten after each row).
    let renders = match runner::run_plan(&ctx, &mut log, &|| stop.check()) {
        Ok(renders) => renders,
        Err(e) => {
            if e.downcast_ref::<Interrupted>().is_some() {
                report::write(&ctx, log.rows(), &Renders::default(), true)?;
            }
            return Err(e);
        }
    };
    plots::plots(&ctx, log.rows())?;
    report::write(&ctx, log.rows(), &renders, false)?;
    eprintln!(
        "eval {} done in {:.1} s: {}",
        ctx.name,
        t0.elapsed().as_secs_f64(),
        ctx.out.join("report.md").display()
    );
    Ok(())
}
