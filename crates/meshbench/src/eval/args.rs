//! The options of `meshbench eval`.

use std::path::PathBuf;

use clap::Args;

/// Options of `meshbench eval`.
#[derive(Args, Debug, Clone)]
pub struct EvalArgs {
    /// A dataset name (see `meshbench datasets`), a path to a point-cloud file / 3DTK folder, or
    /// `real`: the real-data suite (every cloud of `datasets/real/`, each at its cell)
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
    /// Experiments to skip, comma-separated: rate-distortion, single-thread, ablation, scaling,
    /// incremental, renders
    /// (the real-data suite skips scaling unless --skip is given)
    #[arg(long, value_delimiter = ',')]
    pub skip: Vec<String>,
    /// Also run the peers (PCL greedy projection and marching cubes Hoppe, VTK unsigned and
    /// signed distance + marching cubes, Open3D Poisson) in the main sweep; `just peers`
    /// installs them
    #[arg(long)]
    pub peers: bool,
    /// The real-data suite: the folder its manifests' paths start from (default:
    /// $MESHBENCH_REAL_DATA, else ../shared/data beside the workspace)
    #[arg(long)]
    pub real_data: Option<PathBuf>,
    /// Seed for every sampled quantity (subsamples, mesh samples)
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// How to read a user path (ignored for registered datasets, which carry their own settings)
    #[command(flatten)]
    pub read: crate::ReadArgs,
}
