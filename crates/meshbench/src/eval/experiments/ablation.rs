//! The ablation: each parameter a mesher's factory declares
//! ([`mb_core::MesherFactory::ablations`]) measured at each of its values, the other parameters
//! at their defaults, at the reference size on the run's threads.

use super::sweep::SweepUnit;
use super::Experiment;
use crate::eval::context::EvalContext;
use crate::eval::csv::{Row, Variant};

/// One measurement per declared value of every selected method's ablations.
pub fn plan(ctx: &EvalContext) -> Vec<SweepUnit> {
    let mut plan = Vec::new();
    for f in &ctx.methods {
        for a in f.ablations() {
            for value in a.values {
                plan.push(SweepUnit {
                    factory: *f,
                    voxel_size: ctx.reference_size,
                    threads: ctx.threads,
                    experiment: Experiment::Ablation,
                    variant: Some(Variant {
                        param: a.param,
                        value,
                    }),
                });
            }
        }
    }
    plan
}

/// The rows of one declared ablation (one mesher, one parameter), in the order measured.
pub struct AblationGroup<'a> {
    /// The mesher.
    pub method: &'a str,
    /// The parameter varied.
    pub param: &'static str,
    /// Its rows (failed ones included).
    pub rows: Vec<&'a Row>,
    /// The plot's file stem: `<param>_ablation`, prefixed by the method when two meshers vary
    /// a parameter of the same name.
    pub plot_name: String,
}

/// The ablation rows grouped by mesher and parameter, in the order of their first row.
pub fn groups(rows: &[Row]) -> Vec<AblationGroup<'_>> {
    let mut groups: Vec<AblationGroup<'_>> = Vec::new();
    for r in rows {
        let Some(v) = r
            .variant
            .filter(|_| r.experiment == Experiment::Ablation.name())
        else {
            continue;
        };
        match groups
            .iter_mut()
            .find(|g| g.method == r.method && g.param == v.param)
        {
            Some(g) => g.rows.push(r),
            None => groups.push(AblationGroup {
                method: &r.method,
                param: v.param,
                rows: vec![r],
                plot_name: String::new(),
            }),
        }
    }
    let shared = |param: &str| groups.iter().filter(|g| g.param == param).count() > 1;
    let names: Vec<String> = groups
        .iter()
        .map(|g| match shared(g.param) {
            true => format!("{}_{}_ablation", g.method, g.param),
            false => format!("{}_ablation", g.param),
        })
        .collect();
    for (g, name) in groups.iter_mut().zip(names) {
        g.plot_name = name;
    }
    groups
}
