//! Checking every file of a crate against its layers.

use std::path::{Path, PathBuf};

use crate::layers::{LayerError, Layers};
use crate::scan::{crate_imports, test_modules};

/// One import that breaks the layer order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Violation {
    /// The file, relative to the crate's folder.
    pub file: PathBuf,
    /// 1-based line.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

/// Why a crate does not pass: its layers file is unusable, or imports break the order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LayerReport {
    /// `layers.txt` is missing or malformed.
    Layers(LayerError),
    /// A source file could not be read.
    Read {
        /// The file.
        file: PathBuf,
        /// The OS error.
        message: String,
    },
    /// Imports that reach up (or across separated siblings), in file and line order.
    Violations(Vec<Violation>),
}

impl std::fmt::Display for LayerReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LayerReport::Layers(e) => write!(f, "{e}"),
            LayerReport::Read { file, message } => {
                write!(f, "cannot read {}: {message}", file.display())
            }
            LayerReport::Violations(list) => {
                writeln!(
                    f,
                    "{} import(s) break the layer order of layers.txt:",
                    list.len()
                )?;
                for v in list {
                    writeln!(f, "  {}:{}: {}", v.file.display(), v.line, v.message)?;
                }
                Ok(())
            }
        }
    }
}

impl std::error::Error for LayerReport {}

/// Check the crate in `manifest_dir` (its `layers.txt` and every `.rs` file under `src/`).
pub fn check_crate(manifest_dir: &Path) -> Result<(), LayerReport> {
    let layers = Layers::read(&manifest_dir.join("layers.txt")).map_err(LayerReport::Layers)?;
    let src = manifest_dir.join("src");
    let mut files = Vec::new();
    collect_rs_files(&src, &mut files)?;
    files.sort();
    let sources = files
        .iter()
        .map(|path| {
            std::fs::read_to_string(path)
                .map(|text| (path.clone(), module_path(&src, path), text))
                .map_err(|e| LayerReport::Read {
                    file: path.clone(),
                    message: e.to_string(),
                })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let test_only: Vec<Vec<String>> = sources
        .iter()
        .flat_map(|(_, module, text)| {
            test_modules(text).into_iter().map(move |name| {
                let mut child = module.clone();
                child.push(name);
                child
            })
        })
        .collect();
    let top_modules: Vec<String> = sources
        .iter()
        .filter_map(|(_, module, _)| module.first().cloned())
        .collect();
    let mut violations = Vec::new();
    for (path, module, text) in &sources {
        let Some(top) = module.first() else {
            continue; // the crate root sits above every layer
        };
        if test_only.iter().any(|t| module.starts_with(t)) {
            continue;
        }
        let file = path
            .strip_prefix(manifest_dir)
            .unwrap_or(path)
            .to_path_buf();
        let Some(from) = layers.place(top) else {
            violations.push(Violation {
                file,
                line: 1,
                message: format!("module `{top}` is in no layer: add it to a line of layers.txt"),
            });
            continue;
        };
        for import in crate_imports(text, module) {
            let target = &import.target;
            let message = if !top_modules.contains(target) {
                Some(format!(
                    "`crate::{target}` is an item of the crate root, which sits above every \
                     layer: import it from the module that defines it"
                ))
            } else {
                match layers.place(target) {
                    None => Some(format!("module `{target}` is in no layer of layers.txt")),
                    Some(to) if to.layer > from.layer => Some(format!(
                        "`{top}` (layer {}) imports `{target}` from a higher layer ({})",
                        from.layer + 1,
                        to.layer + 1
                    )),
                    Some(to) if to.layer == from.layer && !from.siblings_may_import => {
                        Some(format!(
                            "`{top}` imports its sibling `{target}` (layer {} is written with `|`: \
                             its modules may not import each other)",
                            from.layer + 1
                        ))
                    }
                    Some(_) => None,
                }
            };
            if let Some(message) = message {
                violations.push(Violation {
                    file: file.clone(),
                    line: import.line,
                    message,
                });
            }
        }
    }
    if violations.is_empty() {
        Ok(())
    } else {
        Err(LayerReport::Violations(violations))
    }
}

fn collect_rs_files(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), LayerReport> {
    let read_error = |e: std::io::Error| LayerReport::Read {
        file: dir.to_path_buf(),
        message: e.to_string(),
    };
    for entry in std::fs::read_dir(dir).map_err(read_error)? {
        let path = entry.map_err(read_error)?.path();
        if path.is_dir() {
            collect_rs_files(&path, out)?;
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    Ok(())
}

/// `src/map/insert.rs` → `[map, insert]`; `src/map/mod.rs` → `[map]`; `src/lib.rs` → `[]`.
fn module_path(src: &Path, file: &Path) -> Vec<String> {
    let relative = file.strip_prefix(src).unwrap_or(file).with_extension("");
    let mut parts: Vec<String> = relative
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    if parts.last().is_some_and(|last| last == "mod") {
        parts.pop();
    }
    if parts.len() == 1 && (parts[0] == "lib" || parts[0] == "main") {
        parts.clear();
    }
    parts
}
