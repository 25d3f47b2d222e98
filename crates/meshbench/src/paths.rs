//! Where the harness finds things: the workspace it was built from, the dataset manifests and
//! the dataset cache.

use std::path::{Path, PathBuf};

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
/// `$MESHBENCH_REAL_DATA`, else `<workspace>/../shared/data`.
pub fn real_data_dir(option: Option<PathBuf>) -> PathBuf {
    let dir = option
        .or_else(|| std::env::var_os("MESHBENCH_REAL_DATA").map(PathBuf::from))
        .unwrap_or_else(|| workspace_root().join("../shared/data"));
    dir.canonicalize().unwrap_or(dir)
}
