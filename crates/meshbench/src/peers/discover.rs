//! Finding the installed peers: meshbench's PCL runner (built by `just peers` into
//! `target/peers/`, or `$MESHBENCH_PEERS`) and a Python that imports VTK or Open3D (Debian's
//! `/usr/bin/python3`, or only `$MESHBENCH_PEER_PYTHON` when it is set) with the runner scripts
//! in `scripts/peers/`.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::Library;
use crate::paths;

/// How to start one library's runner, and the library's version.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Tool {
    /// The program to start (the PCL runner, or a Python interpreter).
    pub program: PathBuf,
    /// The script the program runs first (Python runners).
    pub script: Option<PathBuf>,
    /// Name and version, e.g. `PCL 1.13.0`.
    pub version: String,
}

/// What was found of each library: its tool, or why it is missing.
#[derive(Debug, Clone, Default)]
pub struct Installed {
    found: Vec<(Library, Result<Tool, String>)>,
}

/// Where `just peers` puts the PCL runner: `$MESHBENCH_PEERS`, else `<workspace>/target/peers`.
pub fn runner_dir() -> PathBuf {
    std::env::var_os("MESHBENCH_PEERS")
        .map(PathBuf::from)
        .unwrap_or_else(|| paths::workspace_root().join("target").join("peers"))
}

/// The runner scripts: `<workspace>/scripts/peers`.
pub fn scripts_dir() -> PathBuf {
    paths::workspace_root().join("scripts").join("peers")
}

/// The command that installs the peers.
pub const INSTALL_HINT: &str =
    "install them with `just peers` (root, Debian 12: apt packages libpcl-dev, python3-vtk9, python3-open3d and the PCL runner build; see scripts/peers/README.md)";

impl Installed {
    /// Look for every library.
    pub fn discover() -> Self {
        let pythons = python_candidates();
        let found = Library::ALL
            .iter()
            .map(|&lib| {
                let tool = match lib {
                    Library::Pcl => pcl_runner(&runner_dir().join("pcl_runner")),
                    Library::Vtk => python_runner(
                        &pythons,
                        "vtk",
                        "print('VTK ' + vtk.vtkVersion.GetVTKVersion())",
                        "vtk_runner.py",
                    ),
                    Library::Open3d => python_runner(
                        &pythons,
                        "open3d",
                        "print('Open3D ' + open3d.__version__)",
                        "open3d_runner.py",
                    ),
                };
                (lib, tool)
            })
            .collect();
        Self { found }
    }

    /// The tool of `library`, when it is installed.
    pub fn tool(&self, library: Library) -> Option<&Tool> {
        self.found
            .iter()
            .find(|(l, _)| *l == library)
            .and_then(|(_, t)| t.as_ref().ok())
    }

    /// Why each missing library is missing (empty when all are installed).
    pub fn missing(&self) -> Vec<String> {
        self.found
            .iter()
            .filter_map(|(l, t)| t.as_ref().err().map(|why| format!("{}: {why}", l.name())))
            .collect()
    }
}

/// `$MESHBENCH_PEER_PYTHON` alone when set, else Debian's interpreter, then `python3` on the
/// path (a pyenv or venv Python earlier on the path does not see Debian's packages).
fn python_candidates() -> Vec<PathBuf> {
    match std::env::var_os("MESHBENCH_PEER_PYTHON") {
        Some(p) => vec![PathBuf::from(p)],
        None => vec![PathBuf::from("/usr/bin/python3"), PathBuf::from("python3")],
    }
}

/// The first line `program args` prints, when it runs and succeeds.
fn first_line(program: &Path, args: &[&str]) -> Option<String> {
    let out = Command::new(program).args(args).output().ok()?;
    if !out.status.success() {
        return None;
    }
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines().next().map(|l| l.trim().to_string())
}

fn pcl_runner(path: &Path) -> Result<Tool, String> {
    if !path.is_file() {
        return Err(format!("no PCL runner at {}", path.display()));
    }
    match first_line(path, &["--version"]) {
        Some(version) if version.starts_with("PCL ") => Ok(Tool {
            program: path.to_path_buf(),
            script: None,
            version,
        }),
        _ => Err(format!(
            "{} does not run (`--version` failed): rebuild it",
            path.display()
        )),
    }
}

fn python_runner(
    pythons: &[PathBuf],
    module: &str,
    print_version: &str,
    script: &str,
) -> Result<Tool, String> {
    let script = scripts_dir().join(script);
    if !script.is_file() {
        return Err(format!("no runner script {}", script.display()));
    }
    let probe = format!("import numpy, {module}; {print_version}");
    for python in pythons {
        if let Some(version) = first_line(python, &["-c", &probe]) {
            return Ok(Tool {
                program: python.clone(),
                script: Some(script),
                version,
            });
        }
    }
    Err(format!(
        "no Python among {} imports numpy and {module}",
        pythons
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    ))
}
