//! # mb-layering: modules import downwards only
//!
//! A crate lists its top-level modules (the files and folders directly under `src/`) in
//! `layers.txt`, one layer per line, lowest first. [`check_crate`] reads every `.rs` file under
//! `src/`, finds the crate-relative paths it names (`use crate::x`, `crate::x::f()`,
//! `use crate::{x, y}`, and `super::` chains that climb out of the file's own top-level module)
//! and reports each one that reaches a module of a *higher* layer, or a module of the same layer
//! when that layer is written with `|` between its modules (siblings that must not know each
//! other). A module that is in no layer is reported too, so a new module has to be placed.
//! The crate root (`lib.rs`, `main.rs`) sits above every layer; code under `#[cfg(test)]` is
//! not checked (tests may reach up).
//!
//! `layers.txt` syntax: blank lines and lines starting with `#` are ignored; `a b c` is a layer
//! whose modules may import each other; `a | b | c` is a layer whose modules may not.
//!
//! Use it from a crate's `tests/layers.rs`:
//!
//! ```
//! # let dir = tempfile::tempdir().unwrap();
//! # std::fs::create_dir_all(dir.path().join("src")).unwrap();
//! # std::fs::write(dir.path().join("layers.txt"), "base\ntop\n").unwrap();
//! # std::fs::write(dir.path().join("src/base.rs"), "pub fn f() {}\n").unwrap();
//! # std::fs::write(dir.path().join("src/top.rs"), "use crate::base::f;\n").unwrap();
//! # let manifest_dir = dir.path();
//! // In a test: `let manifest_dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));`
//! mb_layering::check_crate(manifest_dir).map_err(|report| report.to_string())?;
//! # Ok::<(), String>(())
//! ```

mod check;
mod layers;
mod scan;

pub use check::{check_crate, LayerReport, Violation};
pub use layers::{LayerError, Layers};
pub use scan::{crate_imports, Import};
