//! Where the harness finds things: the workspace it was built from, the dataset manifests and
//! the dataset cache.

use std::path::{Component, Path, PathBuf};

/// The workspace root this binary was built from, or the current folder when that is gone.
pub fn workspace_root() -> PathBuf {
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    if built.join("Cargo.toml").exists() {
        built.canonicalize().unwrap_or(built)
    } else {
        PathBuf::from(".")
    }
}

/// Folder of the dataset manifests: `$MESHBENCH_DATASETS`, else `./datasets` when it exists,
/// else the workspace's own `datasets/`.
pub fn datasets_dir() -> PathBuf {
    if let Some(p) = std::env::var_os("MESHBENCH_DATASETS") {
        return PathBuf::from(p);
    }
    let local = PathBuf::from("datasets");
    if local.join("README.md").exists() {
        return local;
    }
    workspace_root().join("datasets")
}

/// Dataset cache: the option, else `$MESHBENCH_CACHE`, else `<workspace>/cache`.
pub fn cache_dir(option: Option<PathBuf>) -> PathBuf {
    option
        .or_else(|| std::env::var_os("MESHBENCH_CACHE").map(PathBuf::from))
        .unwrap_or_else(|| workspace_root().join("cache"))
}

/// The real clouds of the suite (`meshbench eval real`): the option, else
/// `$MESHBENCH_REAL_DATA`, else `<workspace>/../shared/data`; canonical when it exists.
pub fn real_data_dir(option: Option<PathBuf>) -> PathBuf {
    let dir = real_data_choice(option);
    dir.canonicalize().unwrap_or(dir)
}

/// The real-data folder as chosen ([`real_data_dir`] before resolving links), for display.
pub fn real_data_choice(option: Option<PathBuf>) -> PathBuf {
    option
        .or_else(|| std::env::var_os("MESHBENCH_REAL_DATA").map(PathBuf::from))
        .unwrap_or_else(|| workspace_root().join("../shared/data"))
}

/// `path` relative to the workspace root (`../shared/data`, `results/real`), for reports that
/// are committed and must not name the machine's folders. Both paths are made absolute and
/// normalised lexically (`a/../b` is `b`; links are not followed, so a folder reached through
/// a link keeps its spelled name). A path sharing nothing with the workspace but the file
/// system's root is shown absolute.
pub fn display_from_workspace(path: &Path) -> String {
    let absolute = |p: &Path| {
        let p = if p.is_absolute() {
            p.to_path_buf()
        } else {
            std::env::current_dir().map_or_else(|_| p.to_path_buf(), |d| d.join(p))
        };
        let mut out: Vec<Component<'_>> = Vec::new();
        for c in p.components() {
            match c {
                Component::CurDir => {}
                Component::ParentDir => {
                    if matches!(out.last(), Some(Component::Normal(_))) {
                        out.pop();
                    }
                }
                c => out.push(c),
            }
        }
        out.iter()
            .map(|c| c.as_os_str().to_owned())
            .collect::<Vec<_>>()
    };
    let target = absolute(path);
    let root = absolute(&workspace_root());
    let common = target.iter().zip(&root).take_while(|(a, b)| a == b).count();
    // Only the root (`/`) in common: a relative path would climb to it, say where it is.
    if common <= 1 {
        return target.iter().collect::<PathBuf>().display().to_string();
    }
    let mut rel = PathBuf::new();
    for _ in common..root.len() {
        rel.push("..");
    }
    for c in &target[common..] {
        rel.push(c);
    }
    if rel.as_os_str().is_empty() {
        ".".to_string()
    } else {
        rel.display().to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_shown_from_the_workspace() {
        let root = workspace_root();
        assert_eq!(
            display_from_workspace(&root.join("../shared/data")),
            "../shared/data"
        );
        assert_eq!(
            display_from_workspace(&root.join("crates/meshbench/../../results/./real")),
            "results/real"
        );
        assert_eq!(display_from_workspace(&root), ".");
        if root.starts_with("/work") {
            assert_eq!(display_from_workspace(Path::new("/tmp/x")), "/tmp/x");
        }
    }
}
