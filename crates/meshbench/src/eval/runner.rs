//! Running the plan: a progress bar, a stop check between steps, every row logged as it is
//! made, then the renders of the kept meshes.

use std::time::Instant;

use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};

use super::context::EvalContext;
use super::csv::Row;
use super::experiments::Bench;
use super::plan::plan;
use super::renders::{self, Renders};
use super::row_log::RowLog;

/// Run every step of the plan into `log`; `check` returns an error when the run must stop.
/// Returns the renders made (none when skipped).
pub fn run_plan(
    ctx: &EvalContext,
    log: &mut RowLog,
    check: &dyn Fn() -> Result<()>,
) -> Result<Renders> {
    let mut bench = Bench::new(ctx)?;
    let steps = plan(ctx);
    let bar = ProgressBar::new(steps.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    for step in steps {
        check()?;
        bar.set_message(step.describe());
        let t0 = Instant::now();
        let rows = step.run(ctx, &mut bench, log.rows(), check)?;
        for r in rows {
            bar.suspend(|| eprintln!("{} ({:.1} s)", summary(&r), t0.elapsed().as_secs_f64()));
            log.push(r)?;
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    if ctx.skips("renders") {
        return Ok(Renders::default());
    }
    check()?;
    let mut out = renders::renders(ctx, &bench.scorer.points, &bench.kept)?;
    out.scene = super::views::scene_html(ctx, &bench, log.rows())?;
    Ok(out)
}

/// One line for the log.
fn summary(r: &Row) -> String {
    if r.status == "failed" {
        return format!(
            "{} {} s={}: FAILED: {}",
            r.experiment, r.method, r.voxel_size, r.error
        );
    }
    let mut s = format!(
        "{} {} s={} t={}",
        r.experiment, r.method, r.voxel_size, r.threads
    );
    if let Some(t) = r.time_s {
        s.push_str(&format!(": {t:.3} s"));
    }
    if let Some(t) = r.triangles {
        s.push_str(&format!(", {t} triangles"));
    }
    if let Some(e) = r.p2s_mean {
        s.push_str(&format!(", p2s mean {:.2} mm", e * 1000.0));
    }
    if let Some(c) = r.compression_bytes {
        s.push_str(&format!(", compression {c:.1}x"));
    }
    if let (Some(b), Some(x)) = (r.compact_bytes_per_voxel, r.compact_p2s_ratio) {
        s.push_str(&format!(
            ", compact file {b:.2} B/voxel (decoded p2s {x:.4}x the full mesh's)"
        ));
    }
    if let Some(i) = r.scan_index {
        s.push_str(&format!(", scan {i}"));
    }
    if let Some(eq) = r.incremental_equals_batch {
        s.push_str(&format!(", equals batch: {eq}"));
    }
    s
}
