//! `meshbench map merge`: add map files into one.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

/// Merge `parts` (same voxel size) and save the sum to `output`.
pub fn run(parts: &[PathBuf], output: &Path) -> Result<()> {
    let Some((first, rest)) = parts.split_first() else {
        anyhow::bail!("map merge: give at least one map file");
    };
    let mut all = super::load(first)?;
    for p in rest {
        let part = super::load(p)?;
        all.merge(&part)
            .with_context(|| format!("cannot merge {} into {}", p.display(), first.display()))?;
    }
    all.save(output)?;
    eprintln!(
        "merged {} map(s): {} points, {} voxels; wrote {}",
        parts.len(),
        all.point_count(),
        all.len(),
        output.display()
    );
    Ok(())
}
