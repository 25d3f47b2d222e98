//! `meshbench sim-compare thermogauss DIR` recognises the 3DTK sample however DIR is spelled:
//! relative to the working folder, absolute, or through a symbolic link, each run compares the
//! look-alike simulated at the sample's calibration profile and prints the same table.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root (the tests' working folder is the crate's).
fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn sim_compare(real: &Path, plots: &Path) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_meshbench"))
        .current_dir(workspace())
        .args(["sim-compare", "thermogauss"])
        .arg(real)
        .arg("--plots")
        .arg(plots)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{}: {err}", real.display());
    assert!(
        err.contains("simulated thermogauss at the 3dtk-sample profile"),
        "{} not recognised as the 3DTK sample: {err}",
        real.display()
    );
    String::from_utf8(o.stdout).unwrap()
}

#[test]
fn relative_absolute_and_symlinked_spellings_give_the_same_comparison() {
    let relative = Path::new("../shared/data/3dtk-sample");
    let absolute = match workspace().join(relative).canonicalize() {
        Ok(p) if p.join("scan000.3d").is_file() => p,
        _ => {
            println!(
                "NOTICE: skipping: {} is absent beside the workspace",
                relative.display()
            );
            return;
        }
    };
    let tmp = tempfile::tempdir().unwrap();
    let link = tmp.path().join("sample-link");
    std::os::unix::fs::symlink(&absolute, &link).unwrap();
    let table = sim_compare(relative, &tmp.path().join("p0"));
    assert!(table.contains("3dtk-sample profile"), "{table}");
    for (i, spelled) in [absolute.as_path(), link.as_path()].into_iter().enumerate() {
        let other = sim_compare(spelled, &tmp.path().join(format!("p{}", i + 1)));
        assert_eq!(other, table, "{} compares differently", spelled.display());
    }
}
