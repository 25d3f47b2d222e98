//! What one run of the evaluation knows: the options, the resolved data, the results folder,
//! threads, repeats, voxel sizes and the methods.

use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::{bail, Context, Result};

use super::args::EvalArgs;
use crate::out_lock::OutputLock;
use crate::peers::PeerSetup;
use crate::{guard, paths, registry};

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
    /// The peers that run beside our meshers.
    pub peers: PeerSetup,
    /// The folder under `meshes/` and `renders/` this dataset's files go to (the real-data
    /// suite gives each cloud one); `None`: straight in.
    pub subfolder: Option<String>,
    /// The lock on the results folder, held as long as the context lives (`None`: the
    /// caller holds it, as the real-data suite does for its one folder).
    pub lock: Option<OutputLock>,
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

    /// Whether `--skip` names `what` (an experiment or `renders`).
    pub fn skips(&self, what: &str) -> bool {
        self.args.skip.iter().any(|s| s == what)
    }

    /// Whether `s` is the reference voxel size.
    pub fn is_reference(&self, s: f64) -> bool {
        (s - self.reference_size).abs() < 1e-12
    }

    /// Resolve the target of `args` (a dataset name or a path) and settle the run's threads,
    /// repeats, voxel sizes and methods; creates and locks the results folder (before
    /// resolving when `--out` names it, so a second run on it is refused at once).
    pub fn prepare(args: EvalArgs, params: BTreeMap<String, String>) -> Result<Self> {
        let early_lock = args.out.as_deref().map(OutputLock::acquire).transpose()?;
        let registry = mb_datasets::Registry::load(&paths::datasets_dir())?;
        let cache = paths::cache_dir(args.cache.clone());
        let target = std::path::Path::new(&args.target);
        if registry.get(&args.target).is_none() && target.exists() {
            guard::check_input_memory(target, guard::EVAL_BYTES_PER_POINT, "eval")?;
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
        guard::check_points_memory(
            data.ensemble.point_count() as u64,
            guard::EVAL_BYTES_PER_POINT,
            "eval",
        )?;
        if let Some(n) = &data.notice {
            eprintln!("note: {n}");
        }
        let out = args
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from("results").join(&data.provenance.dataset));
        let lock = match early_lock {
            Some(lock) => lock,
            None => OutputLock::acquire(&out)?,
        };
        let peers = if args.peers {
            PeerSetup::discover()
        } else {
            PeerSetup::default()
        };
        let mut ctx = Self::new(args, params, data, out, peers)?;
        ctx.lock = Some(lock);
        Ok(ctx)
    }

    /// The context of a run on resolved `data` writing into `out`, with `peers` beside our
    /// meshers.
    pub fn new(
        args: EvalArgs,
        params: BTreeMap<String, String>,
        data: mb_datasets::Resolved,
        out: PathBuf,
        peers: PeerSetup,
    ) -> Result<Self> {
        let name = data.provenance.dataset.clone();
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
        Ok(Self {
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
            peers,
            subfolder: None,
            lock: None,
        })
    }

    /// Put this dataset's meshes and renders under `meshes/<name>/` and `renders/<name>/`.
    pub fn with_subfolder(mut self, name: &str) -> Result<Self> {
        self.subfolder = Some(name.to_string());
        let meshes = self.out.join(self.file("meshes", ""));
        std::fs::create_dir_all(&meshes)
            .with_context(|| format!("cannot create {}", meshes.display()))?;
        Ok(self)
    }

    /// The path, relative to the results folder, of file `name` of kind `kind` (`meshes`,
    /// `renders`) of this dataset.
    pub fn file(&self, kind: &str, name: &str) -> String {
        match &self.subfolder {
            Some(sub) => format!("{kind}/{sub}/{name}"),
            None => format!("{kind}/{name}"),
        }
    }

    /// One line saying what this run measures.
    pub fn announce(&self) {
        eprintln!(
            "eval {}: {} points in {} scans ({}), methods {}{}, voxel sizes {:?} m, {} threads, {} repeats",
            self.name,
            self.data.ensemble.point_count(),
            self.data.ensemble.scans.len(),
            self.data.provenance.kind,
            self.methods
                .iter()
                .map(|m| m.name())
                .collect::<Vec<_>>()
                .join(","),
            self.peers
                .runnable
                .iter()
                .map(|p| format!(",{}", p.name))
                .collect::<String>(),
            self.voxel_sizes,
            self.threads,
            self.repeats
        );
    }
}
