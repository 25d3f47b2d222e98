//! Timing a mesh step: repeats under a time budget, peak heap bytes, and the medians a row
//! records.

use std::time::{Duration, Instant};

use anyhow::Result;
use mb_core::{Ensemble, MeshOutput, MesherFactory, MesherSettings, PhaseTimings};

use super::csv::Row;
use crate::alloc;

/// The repeats of one timed measurement.
pub struct TimedRun {
    /// The output of the median-time repeat (every repeat gives the same mesh).
    pub output: MeshOutput,
    /// The phase timings of every repeat.
    pub repeats: Vec<PhaseTimings>,
    /// Peak heap bytes of any repeat above what was in use before it.
    pub peak_bytes: usize,
    /// The mesher's resolved parameters, JSON text.
    pub params: String,
}

impl TimedRun {
    /// Record the parameters, the repeats that ran, the times and the peak memory in `row`.
    pub fn fill(&self, row: &mut Row) {
        row.params = self.params.clone();
        row.repeats = self.repeats.len();
        fill_timing(
            row,
            &self.output.timings,
            &self.repeats,
            Some(self.peak_bytes),
        );
    }
}

/// Build the mesher and run `mesh` on `pool` up to `repeats` times, stopping early once the
/// repeats have taken `budget_s` seconds (at least one run).
pub fn timed(
    factory: &dyn MesherFactory,
    settings: &MesherSettings,
    input: &Ensemble,
    pool: &rayon::ThreadPool,
    repeats: usize,
    budget_s: f64,
) -> Result<TimedRun> {
    let mesher = factory.create(settings)?;
    let params = mesher.params().to_string();
    let mut outs = Vec::with_capacity(repeats);
    let mut peak = 0usize;
    let started = Instant::now();
    for _ in 0..repeats {
        if !outs.is_empty() && started.elapsed().as_secs_f64() > budget_s {
            break;
        }
        let before = alloc::current();
        alloc::reset_peak();
        let out = pool.install(|| mesher.mesh(input))?;
        peak = peak.max(alloc::peak().saturating_sub(before));
        outs.push(out);
    }
    // Keep the median-time output's mesh (all repeats give the same mesh).
    let mut order: Vec<usize> = (0..outs.len()).collect();
    order.sort_by_key(|&i| outs[i].timings.total());
    let mid = order[order.len() / 2];
    let output = outs.swap_remove(mid);
    let mut timings: Vec<PhaseTimings> = outs.into_iter().map(|o| o.timings).collect();
    timings.push(output.timings.clone());
    Ok(TimedRun {
        output,
        repeats: timings,
        peak_bytes: peak,
        params,
    })
}

/// Record the median, fastest and slowest total time, the median of every phase (in the order
/// of `order`'s phases) and the peak memory; marks the row `ok`.
pub fn fill_timing(
    row: &mut Row,
    order: &PhaseTimings,
    repeats: &[PhaseTimings],
    peak: Option<usize>,
) {
    let mut totals: Vec<f64> = repeats.iter().map(|t| t.total().as_secs_f64()).collect();
    totals.sort_by(f64::total_cmp);
    row.status = "ok".into();
    row.time_s = Some(median(&totals));
    row.time_min_s = totals.first().copied();
    row.time_max_s = totals.last().copied();
    let mut phases: Vec<String> = Vec::new();
    for (name, _) in &order.phases {
        if phases.iter().any(|p| p.starts_with(&format!("{name}:"))) {
            continue;
        }
        let mut v: Vec<f64> = repeats
            .iter()
            .map(|t| t.get(name).unwrap_or(Duration::ZERO).as_secs_f64())
            .collect();
        v.sort_by(f64::total_cmp);
        phases.push(format!("{name}:{:.6}", median(&v)));
    }
    row.phases = phases.join(";");
    row.peak_mem_bytes = peak;
}

/// Median of sorted values (NaN when empty).
pub fn median(sorted: &[f64]) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_even_and_odd() {
        assert_eq!(median(&[1.0, 2.0, 3.0]), 2.0);
        assert_eq!(median(&[1.0, 2.0, 3.0, 4.0]), 2.5);
    }

    #[test]
    fn phases_are_medians_in_the_order_of_the_run() {
        let run = |a: u64, b: u64| {
            let mut t = PhaseTimings::default();
            t.push("fit", Duration::from_millis(a));
            t.push("cut", Duration::from_millis(b));
            t
        };
        let repeats = [run(1, 10), run(3, 30), run(2, 20)];
        let mut row = Row::default();
        fill_timing(&mut row, &repeats[2], &repeats, Some(7));
        assert_eq!(row.phases, "fit:0.002000;cut:0.020000");
        assert_eq!(row.time_s, Some(0.022));
        assert_eq!(row.time_min_s, Some(0.011));
        assert_eq!(row.peak_mem_bytes, Some(7));
        assert_eq!(row.status, "ok");
    }
}
