//! The scaling experiment: every method on seeded subsamples of the input (1/16 to all of it)
//! at the reference size, timed like the main sweep.

use anyhow::Result;
use mb_core::{Ensemble, MesherFactory, PointCloud, Scan};

use super::{failed, settings_for, Bench, Experiment};
use crate::eval::context::EvalContext;
use crate::eval::csv::Row;
use crate::eval::timing::timed;

/// The fractions of the input measured.
const FRACTIONS: [f64; 5] = [1.0 / 16.0, 1.0 / 8.0, 1.0 / 4.0, 1.0 / 2.0, 1.0];

/// One method on one subsample.
pub struct ScalingUnit {
    /// The mesher.
    pub factory: &'static dyn MesherFactory,
    /// Share of the points kept.
    pub fraction: f64,
}

impl ScalingUnit {
    /// The progress bar's text.
    pub fn describe(&self) -> String {
        format!("{} scaling {}", self.factory.name(), self.fraction)
    }
}

/// Every selected method at every fraction.
pub fn plan(ctx: &EvalContext) -> Vec<ScalingUnit> {
    let mut plan = Vec::new();
    for f in &ctx.methods {
        for &fraction in &FRACTIONS {
            plan.push(ScalingUnit {
                factory: *f,
                fraction,
            });
        }
    }
    plan
}

/// Time the mesher on the subsample; all of the input reuses the main sweep's row.
pub fn run(unit: &ScalingUnit, ctx: &EvalContext, bench: &mut Bench, rows: &[Row]) -> Result<Row> {
    let (f, fraction) = (unit.factory, unit.fraction);
    let s = ctx.reference_size;
    let sub = subsample(&ctx.data.ensemble, fraction, ctx.args.seed);
    let mut row = bench.base_row(ctx, Experiment::Scaling, f.name(), s);
    row.input_points = sub.point_count();
    row.subsample_fraction = Some(fraction);
    row.threads = ctx.threads;
    row.repeats = ctx.repeats;
    if fraction >= 1.0 {
        // All points at the reference size is the main measurement: reuse it.
        if let Some(main) = rows.iter().find(|r| {
            r.experiment == Experiment::Main.name()
                && r.method == f.name()
                && (r.voxel_size - s).abs() < 1e-12
                && r.threads == ctx.threads
        }) {
            let mut reused = main.clone();
            reused.experiment = Experiment::Scaling.name().into();
            reused.subsample_fraction = Some(1.0);
            reused.mesh_path = String::new();
            return Ok(reused);
        }
    }
    let settings = settings_for(ctx, f, s);
    let pool = bench.pools.get(ctx.threads)?;
    match timed(
        f,
        &settings,
        &sub,
        pool,
        ctx.repeats,
        ctx.args.repeat_budget_s,
    ) {
        Ok(run) => {
            run.fill(&mut row);
            row.vertices = Some(run.output.mesh.vertex_count());
            row.triangles = Some(run.output.mesh.triangle_count());
            Ok(row)
        }
        Err(e) => Ok(failed(row, &e)),
    }
}

/// A deterministic hash of an index with a seed (SplitMix64 finaliser), uniform in [0, 1).
fn unit_hash(i: u64, seed: u64) -> f64 {
    let mut z = i.wrapping_add(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// Every scan thinned to `fraction` of its points (seeded, attributes kept).
fn subsample(e: &Ensemble, fraction: f64, seed: u64) -> Ensemble {
    if fraction >= 1.0 {
        return e.clone();
    }
    let mut offset = 0u64;
    let scans = e
        .scans
        .iter()
        .map(|s| {
            let base = offset;
            offset += s.cloud.len() as u64;
            let cloud: PointCloud = s
                .cloud
                .filter_by_index(|i| unit_hash(base + i as u64, seed ^ 0x5ca1) < fraction);
            Scan { cloud, ..s.clone() }
        })
        .collect();
    Ensemble {
        scans,
        georef_offset: e.georef_offset,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn subsample_is_seeded_and_proportional() {
        let pts: Vec<Point3<f64>> = (0..10_000)
            .map(|i| Point3::new(i as f64, 0.0, 0.0))
            .collect();
        let e = mb_core::synth::ensemble(pts, None);
        let a = subsample(&e, 0.25, 7);
        let b = subsample(&e, 0.25, 7);
        assert_eq!(a, b);
        let n = a.point_count() as f64;
        assert!((n / 10_000.0 - 0.25).abs() < 0.02, "{n}");
        assert_eq!(subsample(&e, 1.0, 7), e);
    }
}
