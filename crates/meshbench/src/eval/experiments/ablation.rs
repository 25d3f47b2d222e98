//! The ablation: each parameter a mesher's factory declares
//! ([`mb_core::MesherFactory::ablations`]) measured at each of its values, the other parameters
//! at their defaults, at the reference size on the run's threads.

use super::sweep::SweepUnit;
use super::Experiment;
use crate::eval::context::EvalContext;
use crate::eval::csv::{Row, Variant};
use crate::registry;
use mb_core::MesherFactory;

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
                        with: a.with,
                    }),
                });
            }
        }
    }
    plan
}

/// The rows of one declared ablation (one mesher, one parameter, one setting of the others),
/// in the order measured.
pub struct AblationGroup<'a> {
    /// The mesher.
    pub method: &'a str,
    /// The parameter varied.
    pub param: &'static str,
    /// The other parameters set ([`mb_core::Ablation::with`]).
    pub with: &'static [(&'static str, &'static str)],
    /// Its rows (failed ones included).
    pub rows: Vec<&'a Row>,
    /// The plot's file stem: `<param>_ablation` (`<param>_<name>-<value>_ablation` with
    /// `with`), prefixed by the method when two meshers vary a parameter of the same name.
    pub plot_name: String,
}

impl AblationGroup<'_> {
    /// The parameter with the others' setting, e.g. `fill` or `fill (extent = cube)`.
    pub fn title(&self) -> String {
        let with: Vec<String> = self
            .with
            .iter()
            .map(|(p, v)| format!("{p} = {v}"))
            .collect();
        match with.is_empty() {
            true => self.param.to_string(),
            false => format!("{} ({})", self.param, with.join(", ")),
        }
    }

    /// What `value` is to its mesher: `default`, `paper` (the published algorithm's choice,
    /// when the factory declares one) or nothing.
    /// (`default` only where the other parameters are at theirs too).
    pub fn role(&self, value: &str) -> Option<&'static str> {
        value_role(registry::find(self.method)?, self.param, value)
            .filter(|r| *r != "default" || self.with.is_empty())
    }

    /// `value` with its role, e.g. `octant (default)`.
    pub fn label(&self, value: &str) -> String {
        match self.role(value) {
            Some(role) => format!("{value} ({role})"),
            None => value.to_string(),
        }
    }
}

/// What `value` of `param` is to `factory`: `paper` when its declared ablation of `param` names
/// it as the published algorithm's choice, `default` when it is the parameter's default.
fn value_role(factory: &dyn MesherFactory, param: &str, value: &str) -> Option<&'static str> {
    let declared = factory.ablations().iter().find(|a| a.param == param);
    if declared.and_then(|a| a.paper) == Some(value) {
        return Some("paper");
    }
    let spec = factory.params().iter().find(|p| p.name == param)?;
    (spec.default == value).then_some("default")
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
            .find(|g| g.method == r.method && g.param == v.param && g.with == v.with)
        {
            Some(g) => g.rows.push(r),
            None => groups.push(AblationGroup {
                method: &r.method,
                param: v.param,
                with: v.with,
                rows: vec![r],
                plot_name: String::new(),
            }),
        }
    }
    let stem = |g: &AblationGroup<'_>| {
        let with: String = g.with.iter().map(|(p, v)| format!("_{p}-{v}")).collect();
        format!("{}{with}", g.param)
    };
    let shared = |g: &AblationGroup<'_>| {
        groups
            .iter()
            .filter(|o| o.method != g.method && stem(o) == stem(g))
            .count()
            > 0
    };
    let names: Vec<String> = groups
        .iter()
        .map(|g| match shared(g) {
            true => format!("{}_{}_ablation", g.method, stem(g)),
            false => format!("{}_ablation", stem(g)),
        })
        .collect();
    for (g, name) in groups.iter_mut().zip(names) {
        g.plot_name = name;
    }
    groups
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;

    #[test]
    fn every_declared_ablation_measures_valid_values_and_marks_default_and_paper() {
        for f in registry::FACTORIES {
            for a in f.ablations() {
                let spec = f
                    .params()
                    .iter()
                    .find(|p| p.name == a.param)
                    .expect("an ablation of a parameter the factory does not take");
                assert!(a.values.contains(&spec.default), "{}: {a:?}", f.name());
                for v in a.values {
                    let settings = mb_core::MesherSettings::new(0.1).with(a.param, v);
                    assert!(f.create(&settings).is_ok(), "{} {}={v}", f.name(), a.param);
                }
                for (p, v) in a.with {
                    assert!(f.params().iter().any(|q| q.name == *p), "{p}");
                    let settings = mb_core::MesherSettings::new(0.1).with(p, v);
                    assert!(f.create(&settings).is_ok(), "{} {p}={v}", f.name());
                }
                let group = AblationGroup {
                    method: f.name(),
                    param: a.param,
                    with: a.with,
                    rows: Vec::new(),
                    plot_name: String::new(),
                };
                // A group measured with other parameters fixed (`with`) does not hold the
                // default configuration, so none of its rows is marked default.
                let expected = a.with.is_empty().then_some("default");
                assert_eq!(
                    group.role(spec.default),
                    expected,
                    "{} {}",
                    f.name(),
                    a.param
                );
                if let Some(paper) = a.paper {
                    assert!(a.values.contains(&paper) && paper != spec.default);
                    assert_eq!(group.label(paper), format!("{paper} (paper)"));
                }
            }
        }
    }

    /// A mesher declaring two ablations with text values, as voxel planes does (`window` with
    /// the paper's `octant`, `fill` with the paper's `none`).
    struct TwoAblations;

    impl MesherFactory for TwoAblations {
        fn name(&self) -> &'static str {
            "two-ablations"
        }
        fn summary(&self) -> &'static str {
            "test mesher"
        }
        fn params(&self) -> &'static [mb_core::ParamSpec] {
            &[
                mb_core::ParamSpec {
                    name: "window",
                    kind: mb_core::ParamKind::Choice(&["single", "anchored", "octant"]),
                    default: "single",
                    help: "",
                },
                mb_core::ParamSpec {
                    name: "fill",
                    kind: mb_core::ParamKind::Choice(&["none", "lod", "lod+splat"]),
                    default: "lod+splat",
                    help: "",
                },
            ]
        }
        fn ablations(&self) -> &'static [mb_core::Ablation] {
            &[
                mb_core::Ablation {
                    param: "window",
                    values: &["single", "anchored", "octant"],
                    paper: Some("octant"),
                    with: &[],
                },
                mb_core::Ablation {
                    param: "fill",
                    values: &["none", "lod", "lod+splat"],
                    paper: Some("none"),
                    with: &[],
                },
            ]
        }
        fn create(
            &self,
            _: &mb_core::MesherSettings,
        ) -> Result<Box<dyn mb_core::Mesher>, mb_core::MeshError> {
            Err(mb_core::MeshError::EmptyInput)
        }
    }

    #[test]
    fn each_of_two_declared_ablations_marks_its_own_default_and_paper_value() {
        let f = TwoAblations;
        let roles: Vec<(&str, &str, Option<&str>)> = f
            .ablations()
            .iter()
            .flat_map(|a| a.values.iter().map(|v| (a.param, *v)))
            .map(|(param, v)| (param, v, value_role(&f, param, v)))
            .collect();
        assert_eq!(
            roles,
            [
                ("window", "single", Some("default")),
                ("window", "anchored", None),
                ("window", "octant", Some("paper")),
                ("fill", "none", Some("paper")),
                ("fill", "lod", None),
                ("fill", "lod+splat", Some("default")),
            ]
        );
        assert_eq!(value_role(&f, "window", "none"), None);
        assert_eq!(value_role(&f, "radius", "single"), None);
    }

    #[test]
    fn groups_follow_the_rows_and_name_shared_parameters_by_method() {
        let row = |method: &str, param: &'static str, value: &'static str| Row {
            experiment: Experiment::Ablation.name().into(),
            method: method.into(),
            variant: Some(Variant {
                param,
                value,
                with: &[],
            }),
            ..Row::default()
        };
        let at_cube = |method: &str, value: &'static str| Row {
            variant: Some(Variant {
                param: "fill",
                value,
                with: &[("extent", "cube")],
            }),
            ..row(method, "fill", value)
        };
        let rows = vec![
            row("a", "window", "one"),
            row("a", "window", "two"),
            row("a", "fill", "none"),
            at_cube("a", "none"),
            row("b", "fill", "none"),
            at_cube("a", "lod"),
            Row::default(),
        ];
        let groups = groups(&rows);
        let names: Vec<(&str, &str, usize, &str)> = groups
            .iter()
            .map(|g| (g.method, g.param, g.rows.len(), g.plot_name.as_str()))
            .collect();
        assert_eq!(
            names,
            [
                ("a", "window", 2, "window_ablation"),
                ("a", "fill", 1, "a_fill_ablation"),
                ("a", "fill", 2, "fill_extent-cube_ablation"),
                ("b", "fill", 1, "b_fill_ablation"),
            ]
        );
        assert_eq!(groups[2].title(), "fill (extent = cube)");
    }
}
