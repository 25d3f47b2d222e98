//! Mesher parameters as command-line flags, built from the registry.
//!
//! Every [`mb_core::ParamSpec`] of every registered mesher becomes one `--kebab-case` flag
//! (a name shared by two meshers is one flag). The values a user gives are handed, as text, to
//! the factory of the chosen method, which parses and checks them.

use std::collections::BTreeMap;

use clap::{Arg, ArgMatches, Command};
use mb_core::{MesherFactory, ParamKind};

use crate::registry::FACTORIES;

/// The clap id of a parameter flag (prefixed so it never collides with a built-in option).
fn arg_id(name: &str) -> String {
    format!("param_{name}")
}

/// `snake_case` to `kebab-case`.
pub fn flag_name(name: &str) -> String {
    name.replace('_', "-")
}

/// One flag per distinct parameter name over all meshers.
pub fn param_args() -> Vec<Arg> {
    let mut by_name: BTreeMap<&'static str, Vec<(&'static str, &mb_core::ParamSpec)>> =
        BTreeMap::new();
    for f in FACTORIES {
        for p in f.params() {
            by_name.entry(p.name).or_default().push((f.name(), p));
        }
    }
    by_name
        .into_iter()
        .map(|(name, users)| {
            let help = users
                .iter()
                .map(|(m, p)| format!("[{m}] {} (default: {})", p.help, p.default))
                .collect::<Vec<_>>()
                .join("; ");
            let value_name = match users[0].1.kind {
                ParamKind::Float => "X".to_string(),
                ParamKind::Integer => "N".to_string(),
                ParamKind::Bool => "BOOL".to_string(),
                ParamKind::Choice(c) => c.join("|"),
            };
            Arg::new(arg_id(name))
                .long(flag_name(name))
                .value_name(value_name)
                .help(help)
                .help_heading("Mesher parameters")
                .num_args(1)
        })
        .collect()
}

/// Add the parameter flags to a subcommand.
pub fn with_param_args(cmd: Command) -> Command {
    cmd.args(param_args())
}

/// Every parameter flag the user gave, keyed by snake_case name.
pub fn given_values(matches: &ArgMatches) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for f in FACTORIES {
        for p in f.params() {
            if let Ok(Some(v)) = matches.try_get_one::<String>(&arg_id(p.name)) {
                out.insert(p.name.to_string(), v.clone());
            }
        }
    }
    out
}

/// The subset of `values` that `factory` takes.
pub fn values_for(
    factory: &dyn MesherFactory,
    values: &BTreeMap<String, String>,
) -> BTreeMap<String, String> {
    values
        .iter()
        .filter(|(k, _)| factory.params().iter().any(|p| p.name == k.as_str()))
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect()
}
