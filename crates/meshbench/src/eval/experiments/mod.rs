//! The experiments of an evaluation. A mesher takes part through its factory: every registered
//! mesher is in the main sweep, the one-thread run and the scaling experiment; the ablation
//! measures the parameters its factory declares ([`mb_core::MesherFactory::ablations`]); the
//! incremental experiment takes the meshers whose factory builds an incremental mesher. The
//! peers (`--peers`) join the main sweep. The rate-distortion experiment measures voxel
//! planes' compact file.

pub mod ablation;
pub mod incremental;
pub mod peers;
pub mod rate_distortion;
pub mod scaling;
pub mod sweep;

use mb_core::{MesherFactory, MesherSettings};

use super::context::EvalContext;
use super::csv::Row;
use super::renders::RenderMesh;
use super::scoring::Scorer;
use crate::params;
use crate::peers::input::PeerInput;
use crate::pools::Pools;

/// The experiments, in the order a run makes them. Their names are the CSV's `experiment`
/// column and the words `--skip` takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Experiment {
    /// Every method at every voxel size of the sweep, all threads.
    Main,
    /// Voxel planes' compact file at the reference size over a sweep of quantisation bits.
    RateDistortion,
    /// Every method at the reference size on one thread.
    SingleThread,
    /// The declared parameter variants at the reference size.
    Ablation,
    /// Seeded subsamples of the input at the reference size.
    Scaling,
    /// Scans fed one at a time to the incremental meshers.
    Incremental,
}

impl Experiment {
    /// The name in the CSV and in `--skip`.
    pub fn name(self) -> &'static str {
        match self {
            Experiment::Main => "main",
            Experiment::RateDistortion => "rate-distortion",
            Experiment::SingleThread => "single-thread",
            Experiment::Ablation => "ablation",
            Experiment::Scaling => "scaling",
            Experiment::Incremental => "incremental",
        }
    }
}

/// What every measurement of a run shares: the thread pools, the scorer and the meshes kept
/// for the renders.
pub struct Bench {
    /// One pool per thread count.
    pub pools: Pools,
    /// The input as the metrics see it.
    pub scorer: Scorer,
    /// Meshes of the main sweep at the reference size, for the renders.
    pub kept: Vec<RenderMesh>,
    /// The peers' input, written when the first peer runs.
    peer_input: Option<PeerInput>,
}

impl Bench {
    /// Prepare the scorer (merged points, error sample, index).
    pub fn new(ctx: &EvalContext) -> anyhow::Result<Self> {
        Ok(Self {
            pools: Pools::default(),
            scorer: Scorer::new(ctx)?,
            kept: Vec::new(),
            peer_input: None,
        })
    }

    /// The peers' input file, written on first use.
    pub fn peer_input(&mut self, ctx: &EvalContext) -> anyhow::Result<&PeerInput> {
        if self.peer_input.is_none() {
            self.peer_input = Some(PeerInput::write(&ctx.data.ensemble)?);
        }
        self.peer_input
            .as_ref()
            .ok_or_else(|| anyhow::anyhow!("the peers' input was not written"))
    }

    /// The row every measurement starts from.
    pub fn base_row(&self, ctx: &EvalContext, experiment: Experiment, method: &str, s: f64) -> Row {
        let p = &ctx.data.provenance;
        Row {
            experiment: experiment.name().into(),
            dataset: ctx.name.clone(),
            provenance: p.kind.to_string(),
            source: p.source.clone(),
            seed: p.seed,
            recipe_version: p.recipe_version,
            input_points: self.scorer.points.len(),
            input_scans: ctx.data.ensemble.scans.len(),
            method: method.into(),
            voxel_size: s,
            implementation: "meshbench".into(),
            library: concat!("meshbench ", env!("CARGO_PKG_VERSION")).into(),
            ..Row::default()
        }
    }
}

/// Settings for `f` at voxel size `s` with the command line's values for its parameters.
pub fn settings_for(ctx: &EvalContext, f: &dyn MesherFactory, s: f64) -> MesherSettings {
    MesherSettings {
        voxel_size: s,
        values: params::values_for(f, &ctx.params),
    }
}

/// `row` marked failed with the error's message.
pub fn failed(mut row: Row, e: &anyhow::Error) -> Row {
    row.status = "failed".into();
    row.error = format!("{e:#}");
    row
}

/// `0.1` → `0.1m`, safe in file names.
pub fn fmt_size(s: f64) -> String {
    format!("{s}m")
}
