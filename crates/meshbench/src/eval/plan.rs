//! The plan of a run: every measurement of every experiment not skipped, in order.

use anyhow::Result;

use super::context::EvalContext;
use super::csv::Row;
use super::experiments::incremental::{self, IncrementalUnit};
use super::experiments::peers::{self, PeerUnit};
use super::experiments::rate_distortion::{self, RateDistortionUnit};
use super::experiments::scaling::{self, ScalingUnit};
use super::experiments::sweep::{self, SweepUnit};
use super::experiments::{ablation, Bench, Experiment};

/// One step of the plan: one measurement (one row), or one incremental run (a row per scan).
pub enum Step {
    /// Main sweep, one-thread run or ablation.
    Sweep(SweepUnit),
    /// A peer in the main sweep.
    Peer(PeerUnit),
    /// Voxel planes' compact file over a sweep of quantisation bits.
    RateDistortion(RateDistortionUnit),
    /// A subsample.
    Scaling(ScalingUnit),
    /// Scans one at a time.
    Incremental(IncrementalUnit),
}

impl Step {
    /// The progress bar's text.
    pub fn describe(&self) -> String {
        match self {
            Step::Sweep(u) => u.describe(),
            Step::Peer(u) => u.describe(),
            Step::RateDistortion(u) => u.describe(),
            Step::Scaling(u) => u.describe(),
            Step::Incremental(u) => u.describe(),
        }
    }

    /// Measure; `rows` are the rows so far, `check` is polled inside long steps.
    pub fn run(
        &self,
        ctx: &EvalContext,
        bench: &mut Bench,
        rows: &[Row],
        check: &dyn Fn() -> Result<()>,
    ) -> Result<Vec<Row>> {
        Ok(match self {
            Step::Sweep(u) => vec![sweep::run(u, ctx, bench)?],
            Step::Peer(u) => vec![peers::run(u, ctx, bench)?],
            Step::RateDistortion(u) => rate_distortion::run(u, ctx, bench, rows, check)?,
            Step::Scaling(u) => vec![scaling::run(u, ctx, bench, rows)?],
            Step::Incremental(u) => incremental::run(u, ctx, bench, check)?,
        })
    }
}

/// Every experiment's measurements, in the order of [`Experiment`], minus those `--skip` names.
pub fn plan(ctx: &EvalContext) -> Vec<Step> {
    let mut steps: Vec<Step> = Vec::new();
    let wanted = |e: Experiment| e == Experiment::Main || !ctx.skips(e.name());
    steps.extend(sweep::plan_main(ctx).into_iter().map(Step::Sweep));
    steps.extend(peers::plan(ctx).into_iter().map(Step::Peer));
    if wanted(Experiment::RateDistortion) {
        steps.extend(
            rate_distortion::plan(ctx)
                .into_iter()
                .map(Step::RateDistortion),
        );
    }
    if wanted(Experiment::SingleThread) {
        steps.extend(sweep::plan_single_thread(ctx).into_iter().map(Step::Sweep));
    }
    if wanted(Experiment::Ablation) {
        steps.extend(ablation::plan(ctx).into_iter().map(Step::Sweep));
    }
    if wanted(Experiment::Scaling) {
        steps.extend(scaling::plan(ctx).into_iter().map(Step::Scaling));
    }
    if wanted(Experiment::Incremental) {
        steps.extend(incremental::plan(ctx).into_iter().map(Step::Incremental));
    }
    steps
}
