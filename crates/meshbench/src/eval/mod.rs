//! `meshbench eval`: the evaluation of DESIGN §6 on one dataset.
//!
//! Plan: resolve the dataset (real, simulated look-alike or a user path), then run, for every
//! selected method, the main sweep over voxel sizes (all threads, median of repeats), a
//! one-thread run at the reference voxel size, the voxel-planes window ablation, the scaling
//! experiment (seeded subsamples 1/16..1) and the incremental experiment (scans fed one at a
//! time). Every measurement is one CSV row; the CSV is rewritten atomically after each row, so an
//! interrupted run leaves a complete, parseable file. Then plots, renders and `report.md`.

mod csv;
mod measure;
mod outputs;
mod report;

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Args;

use crate::commands;
use crate::registry;

/// Options of `meshbench eval`.
#[derive(Args, Debug, Clone)]
pub struct EvalArgs {
    /// A dataset name (see `meshbench datasets`) or a path to a point-cloud file / 3DTK folder
    pub target: String,
    /// Methods to run, comma-separated (default: all registered)
    #[arg(long, value_delimiter = ',')]
    pub methods: Option<Vec<String>>,
    /// Voxel sizes to sweep in metres, comma-separated (default: the dataset's manifest)
    #[arg(long, value_delimiter = ',')]
    pub voxel_sizes: Option<Vec<f64>>,
    /// Worker threads for the main runs (default: all cores); a 1-thread run is added
    #[arg(long)]
    pub threads: Option<usize>,
    /// Timed repeats per measurement; the median is reported (default 3, quick 1)
    #[arg(long)]
    pub repeats: Option<usize>,
    /// A smaller, faster run: reduced data, one voxel size, one repeat, fewer samples
    #[arg(long)]
    pub quick: bool,
    /// Output folder (default: results/<dataset>)
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Dataset cache folder (default: ./cache, or $MESHBENCH_CACHE)
    #[arg(long)]
    pub cache: Option<PathBuf>,
    /// At most this many input points are measured for point-to-surface error (seeded sample)
    #[arg(long, default_value_t = 500_000)]
    pub max_error_points: usize,
    /// Stop repeating a measurement once its repeats have taken this many seconds (at least one
    /// run; the CSV records how many ran)
    #[arg(long, default_value_t = 20.0)]
    pub repeat_budget_s: f64,
    /// Experiments to skip, comma-separated: single-thread, ablation, scaling, incremental, renders
    #[arg(long, value_delimiter = ',')]
    pub skip: Vec<String>,
    /// Seed for every sampled quantity (subsamples, mesh samples)
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// How to read a user path (ignored for registered datasets, which carry their own settings)
    #[command(flatten)]
    pub read: crate::ReadArgs,
}

/// Returned when SIGINT/SIGTERM stopped the run between measurements: the signal's name and
/// the exit code to use (128 + signal number: 130 for SIGINT, 143 for SIGTERM).
#[derive(Debug, thiserror::Error)]
#[error("interrupted by {0}")]
pub struct Interrupted(pub &'static str, pub u8);

/// Signal state: set by the handlers, polled between units of work (measurements, or the
/// steps of `meshbench mesh`), so a run stops where every file on disk is complete.
pub struct Stop {
    flag: Arc<AtomicBool>,
    which: Arc<AtomicUsize>,
}

impl Stop {
    /// Register SIGINT/SIGTERM: the first sets a flag polled by [`Stop::check`], a second one
    /// while the first is pending terminates at once.
    pub fn install() -> Result<Self> {
        let flag = Arc::new(AtomicBool::new(false));
        let which = Arc::new(AtomicUsize::new(0));
        for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
            // A second signal while the first is pending terminates at once (writes are
            // atomic, so nothing is left truncated).
            signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, Arc::clone(&flag))?;
            signal_hook::flag::register(sig, Arc::clone(&flag))?;
            signal_hook::flag::register_usize(sig, Arc::clone(&which), sig as usize)?;
        }
        Ok(Self { flag, which })
    }

    /// `Err(Interrupted)` once a signal has arrived.
    pub fn check(&self) -> Result<()> {
        if self.flag.load(Ordering::SeqCst) {
            let term = self.which.load(Ordering::SeqCst) == signal_hook::consts::SIGTERM as usize;
            let (name, sig) = if term {
                ("SIGTERM", signal_hook::consts::SIGTERM)
            } else {
                ("SIGINT", signal_hook::consts::SIGINT)
            };
            return Err(Interrupted(name, (128 + sig) as u8).into());
        }
        Ok(())
    }
}

/// Everything one run of the evaluation knows.
pub struct EvalContext {
    /// Options.
    pub args: EvalArgs,
    /// Dataset name used for the results folder and rows.
    pub name: String,
    /// Resolved data.
    pub data: mb_datasets::Resolved,
    /// Results folder.
    pub out: PathBuf,
    /// Threads of the main runs.
    pub threads: usize,
    /// Repeats.
    pub repeats: usize,
    /// Voxel sizes of the sweep.
    pub voxel_sizes: Vec<f64>,
    /// The reference voxel size (single-thread, ablation, scaling, incremental, renders).
    pub reference_size: f64,
    /// Methods selected.
    pub methods: Vec<&'static dyn mb_core::MesherFactory>,
    /// Mesher parameter values given on the command line.
    pub params: BTreeMap<String, String>,
}

impl EvalContext {
    /// The voxel sizes of the main sweep for one method: `--voxel-sizes` when given, else the
    /// manifest's per-method override, else the dataset's sweep.
    pub fn sizes_for(&self, method: &str) -> Vec<f64> {
        if self.args.voxel_sizes.is_some() {
            return self.voxel_sizes.clone();
        }
        match self.data.method_voxel_sizes.get(method) {
            Some(v) if !v.is_empty() => v.clone(),
            _ => self.voxel_sizes.clone(),
        }
    }
}

/// Run the evaluation.
pub fn run(args: EvalArgs, params: BTreeMap<String, String>) -> Result<()> {
    let stop = Stop::install()?;
    let t0 = Instant::now();
    let registry = mb_datasets::Registry::load(&commands::datasets_dir())?;
    let cache = commands::cache_dir(args.cache.clone());
    let target = std::path::Path::new(&args.target);
    if registry.get(&args.target).is_none() && target.exists() {
        crate::guard::check_input_memory(target, crate::guard::EVAL_BYTES_PER_POINT, "eval")?;
    }
    let data = mb_datasets::resolve_with(
        &args.target,
        &registry,
        &cache,
        args.quick,
        &args.read.options(),
    )
    .with_context(|| format!("cannot resolve `{}`", args.target))?;
    for w in &data.warnings {
        eprintln!("warning: {w}");
    }
    crate::guard::check_points_memory(
        data.ensemble.point_count() as u64,
        crate::guard::EVAL_BYTES_PER_POINT,
        "eval",
    )?;
    if let Some(n) = &data.notice {
        eprintln!("note: {n}");
    }
    let name = data.provenance.dataset.clone();
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results").join(&name));
    std::fs::create_dir_all(out.join("meshes"))
        .with_context(|| format!("cannot create the results folder {}", out.display()))?;
    let threads = args.threads.unwrap_or_else(rayon::current_num_threads);
    if threads == 0 {
        bail!("--threads must be at least 1");
    }
    let repeats = args
        .repeats
        .unwrap_or(if args.quick { 1 } else { 3 })
        .max(1);
    let mut voxel_sizes = args
        .voxel_sizes
        .clone()
        .unwrap_or_else(|| data.voxel_sizes.clone());
    if voxel_sizes.is_empty() {
        bail!("no voxel sizes: give --voxel-sizes (e.g. --voxel-sizes 0.05,0.1,0.2)");
    }
    if let Some(bad) = voxel_sizes.iter().find(|s| !(s.is_finite() && **s > 0.0)) {
        bail!("--voxel-sizes: {bad} is not a positive number of metres");
    }
    if args.quick && args.voxel_sizes.is_none() {
        voxel_sizes.truncate(1);
    }
    let reference_size = voxel_sizes[voxel_sizes.len() / 2];
    let methods = match &args.methods {
        None => registry::FACTORIES.to_vec(),
        Some(names) => names
            .iter()
            .map(|n| {
                registry::find(n).with_context(|| {
                    format!("unknown method `{n}`; registered: {}", registry::names())
                })
            })
            .collect::<Result<Vec<_>>>()?,
    };
    let ctx = EvalContext {
        args,
        name,
        data,
        out,
        threads,
        repeats,
        voxel_sizes,
        reference_size,
        methods,
        params,
    };
    eprintln!(
        "eval {}: {} points in {} scans ({}), methods {}, voxel sizes {:?} m, {} threads, {} repeats",
        ctx.name,
        ctx.data.ensemble.point_count(),
        ctx.data.ensemble.scans.len(),
        ctx.data.provenance.kind,
        ctx.methods.iter().map(|m| m.name()).collect::<Vec<_>>().join(","),
        ctx.voxel_sizes,
        ctx.threads,
        ctx.repeats
    );
    let mut runner = measure::Runner::new(&ctx)?;
    let result = runner.run_all(&ctx, &|| stop.check());
    // Whatever happened, the rows measured so far are on disk (rewritten after each row).
    let rows = runner.rows();
    match result {
        Ok(()) => {}
        Err(e) => {
            if e.downcast_ref::<Interrupted>().is_some() {
                report::write(&ctx, rows, &runner.renders, true)?;
            }
            return Err(e);
        }
    }
    outputs::plots(&ctx, rows)?;
    report::write(&ctx, rows, &runner.renders, false)?;
    eprintln!(
        "eval {} done in {:.1} s: {}",
        ctx.name,
        t0.elapsed().as_secs_f64(),
        ctx.out.join("report.md").display()
    );
    Ok(())
}
