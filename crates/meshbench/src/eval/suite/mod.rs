//! `meshbench eval real`: the harness on every real cloud of `datasets/real/`, each at its own
//! cell, into one results folder: one CSV, one report with a table per cloud, plots across the
//! clouds, and each cloud's renders. Real clouds have no ground truth: the error is
//! point-to-surface both ways plus coverage. A cloud whose files are absent or differ from
//! upstream, or whose format this build cannot read, is skipped with a notice.

mod load;
mod manifest;
mod outcome;
mod plots;
mod report;

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::Result;

use manifest::CloudManifest;
use outcome::{CloudRun, SuiteRun};

use super::args::EvalArgs;
use super::context::EvalContext;
use super::renders::Renders;
use super::row_log::RowLog;
use super::runner;
use crate::interrupt::{Interrupted, Stop};
use crate::out_lock::OutputLock;
use crate::paths;
use crate::peers::PeerSetup;

/// The target name that selects the suite.
pub const TARGET: &str = "real";

/// Run the suite.
pub fn run(args: EvalArgs, params: BTreeMap<String, String>) -> Result<()> {
    let stop = Stop::install()?;
    let t0 = Instant::now();
    let manifests = manifest::load_all(&paths::datasets_dir().join("real"))?;
    let data_root = paths::real_data_dir(args.real_data.clone());
    let data_label =
        paths::display_from_workspace(&paths::real_data_choice(args.real_data.clone()));
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results").join(TARGET));
    // One run per results folder: held until the suite returns (or the process ends).
    let _lock = OutputLock::acquire(&out)?;
    let peers = if args.peers {
        PeerSetup::discover()
    } else {
        PeerSetup::default()
    };
    eprintln!(
        "eval real: {} clouds from {}",
        manifests.len(),
        data_root.display()
    );
    let mut suite = SuiteRun {
        out: out.clone(),
        data_label,
        clouds: Vec::new(),
    };
    let mut log = RowLog::new(out.join("results.csv"));
    for manifest in manifests {
        if let Err(e) = stop.check() {
            report::write(&suite, log.rows(), true)?;
            return Err(e);
        }
        let data = match load::resolve(&manifest, &data_root) {
            Ok(d) => d,
            Err(why) => {
                eprintln!("note: real suite: skipping {}: {why}", manifest.name);
                suite.clouds.push(CloudRun {
                    manifest,
                    outcome: Err(why.to_string()),
                });
                continue;
            }
        };
        for w in &data.warnings {
            eprintln!("warning: {}: {w}", manifest.name);
        }
        let ctx = EvalContext::new(
            cloud_args(&args, &manifest),
            params.clone(),
            data,
            out.clone(),
            peers.clone(),
        )?
        .with_subfolder(&manifest.name)?;
        ctx.announce();
        match runner::run_plan(&ctx, &mut log, &|| stop.check()) {
            Ok(renders) => suite.clouds.push(CloudRun {
                manifest,
                outcome: Ok((ctx, renders)),
            }),
            Err(e) => {
                if e.downcast_ref::<Interrupted>().is_some() {
                    suite.clouds.push(CloudRun {
                        manifest,
                        outcome: Ok((ctx, Renders::default())),
                    });
                    report::write(&suite, log.rows(), true)?;
                }
                return Err(e);
            }
        }
    }
    plots::plots(&suite, log.rows())?;
    report::write(&suite, log.rows(), false)?;
    eprintln!(
        "eval real done in {:.1} s: {}",
        t0.elapsed().as_secs_f64(),
        out.join("report.md").display()
    );
    Ok(())
}

/// The options of one cloud's run: the cloud's cell (unless `--voxel-sizes` is given), and no
/// scaling experiment unless `--skip` says otherwise.
fn cloud_args(args: &EvalArgs, cloud: &CloudManifest) -> EvalArgs {
    let mut a = args.clone();
    a.target = cloud.name.clone();
    if a.voxel_sizes.is_none() {
        a.voxel_sizes = Some(vec![cloud.voxel_size]);
    }
    if a.skip.is_empty() {
        a.skip = vec!["scaling".to_string()];
    }
    a
}
