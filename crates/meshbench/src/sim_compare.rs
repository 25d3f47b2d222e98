//! `meshbench sim-compare SIMULATED REAL --voxel-size S [--csv OUT]`: the calibration
//! statistics of a simulated cloud against a real one (nearest-neighbour spacing against range,
//! points per occupied voxel, per-voxel planarity, share of voxels with fewer than 4 points),
//! their total-variation distances, a CSV and overlaid plots; and the calibration listing of
//! `meshbench datasets`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use mb_core::nalgebra::Point3;
use mb_core::Ensemble;
use mb_datasets::calibration as cal;
use mb_eval::calibration::plot::{write_calibration_plots, ComparedClouds};
use mb_eval::calibration::{
    compare, CalibrationStatistics, StatisticComparison, StatisticsOptions,
};

use meshbench::commands;
use meshbench::ReadArgs;

/// Distance above which a statistic counts as uncalibrated.
pub const CALIBRATION_TARGET: f64 = 0.15;

/// Arguments of `meshbench sim-compare`.
#[derive(clap::Args, Debug)]
pub struct SimCompareArgs {
    /// The simulated cloud: a dataset name (its look-alike, simulated at REAL's calibration
    /// profile when the dataset lists REAL in its [[calibration]]) or a path
    pub simulated: String,
    /// The real cloud: a path (file or 3DTK folder) or a dataset name
    pub real: String,
    /// Voxel size in metres (default: the calibration entry's)
    #[arg(short = 's', long)]
    pub voxel_size: Option<f64>,
    /// Write the table as CSV (`statistic,simulated,real,distance`) and the histograms beside it
    /// (`OUT` with `.bins.csv`)
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Folder for the overlaid plots (default: results/sim-compare/<simulated>-vs-<real>)
    #[arg(long)]
    pub plots: Option<PathBuf>,
    /// Calibration profile to use instead of matching REAL's path
    #[arg(long)]
    pub profile: Option<String>,
    /// Dataset cache folder (default: ./cache, or $MESHBENCH_CACHE)
    #[arg(long)]
    pub cache: Option<PathBuf>,
    /// Worker threads (default: all cores)
    #[arg(long)]
    pub threads: Option<usize>,
    /// Reader options for REAL when it is a path (`--sensor-origin` also serves a registered
    /// real cloud whose scans have no sensor position)
    #[command(flatten)]
    pub read: ReadArgs,
}

/// One side of the comparison.
struct Cloud {
    label: String,
    ensemble: Ensemble,
    fallback_origin: Option<Point3<f64>>,
}

fn registry() -> Result<mb_datasets::Registry> {
    Ok(mb_datasets::Registry::load(
        &meshbench::paths::datasets_dir(),
    )?)
}

fn from_path_or_dataset(
    name: &str,
    registry: &mb_datasets::Registry,
    cache: &Path,
    read: &ReadArgs,
) -> Result<Cloud> {
    if registry.get(name).is_some() {
        let r = mb_datasets::resolve(name, registry, cache, false)?;
        if let Some(n) = &r.notice {
            eprintln!("{n}");
        }
        return Ok(Cloud {
            label: r.provenance.label(),
            ensemble: r.ensemble,
            fallback_origin: None,
        });
    }
    let loaded = commands::load(Path::new(name), read)?;
    Ok(Cloud {
        label: format!("{} ({})", name, loaded.format),
        ensemble: loaded.ensemble,
        fallback_origin: None,
    })
}

/// `meshbench sim-compare`.
pub fn run(args: SimCompareArgs) -> Result<()> {
    let pool = meshbench::pools::pool(args.threads)?;
    pool.install(|| run_in_pool(args))
}

fn run_in_pool(args: SimCompareArgs) -> Result<()> {
    let registry = registry()?;
    let cache = meshbench::paths::cache_dir(args.cache.clone());
    let manifest = registry.get(&args.simulated);
    let real_arg = Path::new(&args.real);
    let by_path =
        manifest.and_then(|_| cal::find_calibration(&registry, &args.simulated, real_arg, None));
    let entry = match (&args.profile, manifest) {
        (Some(p), Some(m)) => Some(m.calibration.iter().find(|c| &c.profile == p).with_context(|| {
            format!("dataset `{}` has no calibration profile `{p}`; `meshbench datasets` lists them", m.name)
        })?),
        (Some(_), None) => bail!("--profile needs SIMULATED to be a dataset name"),
        (None, _) => by_path,
    };
    let simulated = match (entry, manifest) {
        (Some(entry), Some(m)) => {
            let t0 = std::time::Instant::now();
            let (ensemble, version, seed) = cal::simulate_profile(m, entry)?;
            eprintln!(
                "simulated {} at the {} profile in {:.1} s",
                m.name,
                entry.profile,
                t0.elapsed().as_secs_f64()
            );
            Cloud {
                label: format!(
                    "simulated {} at the {} profile (mb-sim recipe v{version}, seed {seed})",
                    m.name, entry.profile
                ),
                ensemble,
                fallback_origin: None,
            }
        }
        _ => {
            if manifest.is_some() {
                eprintln!(
                    "note: `{}` lists no calibration against {}; comparing its look-alike as generated",
                    args.simulated, args.real
                );
            }
            from_path_or_dataset(&args.simulated, &registry, &cache, &ReadArgs::default())?
        }
    };
    let entry_origin = entry.and_then(|e| e.sensor_origin).map(Point3::from);
    let mut real = match by_path.filter(|_| args.profile.is_none() || by_path == entry) {
        // The registered real cloud: read with the entry's settings, all of its files.
        Some(e) => {
            let (ensemble, path) = cal::read_real(e, &cal::workspace_root(&registry))?;
            Cloud {
                label: format!("real {} ({})", path.display(), e.sensor_class),
                ensemble,
                fallback_origin: None,
            }
        }
        None => from_path_or_dataset(&args.real, &registry, &cache, &args.read)?,
    };
    real.fallback_origin = args.read.sensor_origin.map(Point3::from).or(entry_origin);
    let Some(voxel_size) = args.voxel_size.or(entry.map(|e| e.voxel_size)) else {
        bail!(
            "--voxel-size is needed: `{}` has no calibration entry for {}",
            args.simulated,
            args.real
        );
    };
    let stats = |c: &Cloud| {
        CalibrationStatistics::of_ensemble(
            &c.ensemble,
            voxel_size,
            &StatisticsOptions {
                fallback_sensor_origin: c.fallback_origin,
            },
        )
        .with_context(|| format!("statistics of {}", c.label))
    };
    let (s_sim, s_real) = (stats(&simulated)?, stats(&real)?);
    let table = compare(&s_sim, &s_real);
    print!(
        "{}",
        format_table(&simulated.label, &real.label, &s_sim, &s_real, &table)
    );
    if let Some(csv) = &args.csv {
        write_csv(csv, &table)?;
        eprintln!("wrote {} and {}", csv.display(), bins_path(csv).display());
    }
    let plots = args.plots.clone().unwrap_or_else(|| {
        let stem = |s: &str| {
            Path::new(s)
                .file_stem()
                .map_or_else(|| s.to_string(), |f| f.to_string_lossy().into_owned())
        };
        PathBuf::from("results/sim-compare").join(format!(
            "{}-vs-{}",
            stem(&args.simulated),
            stem(&args.real)
        ))
    });
    std::fs::create_dir_all(&plots)
        .with_context(|| format!("cannot create {}", plots.display()))?;
    let names = ComparedClouds {
        simulated: "simulated".into(),
        real: "real".into(),
    };
    let files = write_calibration_plots(&plots, &table, &s_sim, &s_real, &names)?;
    eprintln!("wrote {} plots to {}", files.len(), plots.display());
    Ok(())
}

fn fmt_value(v: f64) -> String {
    if v.is_nan() {
        "n/a".into()
    } else if v != 0.0 && v.abs() < 0.01 {
        format!("{v:.5}")
    } else {
        format!("{v:.3}")
    }
}

/// The table as printed.
pub fn format_table(
    simulated: &str,
    real: &str,
    s_sim: &CalibrationStatistics,
    s_real: &CalibrationStatistics,
    table: &[StatisticComparison],
) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "simulated: {simulated}\n           {} points, {} occupied voxels",
        s_sim.points, s_sim.occupied_voxels
    );
    let _ = writeln!(
        out,
        "real:      {real}\n           {} points, {} occupied voxels",
        s_real.points, s_real.occupied_voxels
    );
    let _ = writeln!(out, "voxel size {} m\n", s_sim.voxel_size);
    let _ = writeln!(
        out,
        "{:<20} {:>10} {:>10} {:>9}  summary (the distance is the total variation of the histograms)",
        "statistic", "simulated", "real", "distance"
    );
    for r in table {
        let _ = writeln!(
            out,
            "{:<20} {:>10} {:>10} {:>9}  {}",
            r.statistic,
            fmt_value(r.simulated),
            fmt_value(r.real),
            fmt_value(r.distance),
            r.summary
        );
    }
    let measured: Vec<&StatisticComparison> =
        table.iter().filter(|r| !r.distance.is_nan()).collect();
    let worst = measured.iter().map(|r| r.distance).fold(0.0, f64::max);
    let _ = writeln!(
        out,
        "\nlargest distance {:.3} ({}): {}",
        worst,
        if measured.len() == table.len() {
            "all statistics measured".to_string()
        } else {
            format!("{} of {} statistics measured", measured.len(), table.len())
        },
        if worst <= CALIBRATION_TARGET {
            format!("within the target {CALIBRATION_TARGET}")
        } else {
            format!("OUTSIDE the target {CALIBRATION_TARGET}")
        }
    );
    out
}

fn bins_path(csv: &Path) -> PathBuf {
    csv.with_extension("bins.csv")
}

/// Write `statistic,simulated,real,distance` and, beside it, `statistic,bin,simulated,real`.
fn write_csv(path: &Path, table: &[StatisticComparison]) -> Result<()> {
    let mut main = String::from("statistic,simulated,real,distance\n");
    let mut bins = String::from("statistic,bin,simulated,real\n");
    let num = |v: f64| {
        if v.is_nan() {
            String::new()
        } else {
            format!("{v}")
        }
    };
    for r in table {
        let _ = writeln!(
            main,
            "{},{},{},{}",
            r.statistic,
            num(r.simulated),
            num(r.real),
            num(r.distance)
        );
        if let (Some(a), Some(b)) = &r.histograms {
            for ((label, p), q) in a.labels.iter().zip(a.shares()).zip(b.shares()) {
                let _ = writeln!(bins, "{},{},{},{}", r.statistic, label, num(p), num(q));
            }
        }
    }
    for (p, text) in [(path.to_path_buf(), main), (bins_path(path), bins)] {
        mb_io::atomic_write(&p, |w| std::io::Write::write_all(w, text.as_bytes()))?;
    }
    Ok(())
}

/// The calibration lines of `meshbench datasets`: which look-alike and profile is calibrated
/// against which real cloud.
pub fn print_calibrations() -> Result<()> {
    let registry = registry()?;
    let entries = cal::calibrations(&registry);
    if entries.is_empty() {
        return Ok(());
    }
    println!("\ncalibration (`meshbench sim-compare NAME REAL`):");
    println!(
        "{:<14} {:<12} {:<13} {:>5}  real cloud",
        "look-alike", "profile", "sensor class", "s (m)"
    );
    for (m, c) in entries {
        println!(
            "{:<14} {:<12} {:<13} {:>5}  {}{}",
            m.name,
            c.profile,
            c.sensor_class,
            c.voxel_size,
            c.real,
            if c.more_real.is_empty() {
                String::new()
            } else {
                format!(" (+{} more)", c.more_real.len())
            }
        );
    }
    Ok(())
}
