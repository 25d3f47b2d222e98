//! Several inputs read as one ensemble, in order, with one local origin for all of them.
//!
//! Each input is read whole without the local-origin shift; a later input whose PLY
//! `georef_offset` comment differs from the first's is re-based onto the first's by the
//! difference; then the shift is decided by the ensemble's first point and subtracted from
//! every point once. A consumer of the inputs' streams that does the same — add the
//! difference of comments, then subtract the shift the first point decides
//! ([`crate::local_origin_for`]) — gets the same bits: shifting each input by its own first
//! point and re-basing afterwards would round twice.

use std::path::{Path, PathBuf};

use mb_core::Ensemble;
use nalgebra::{Translation3, Vector3};

use crate::chunk::DEFAULT_CHUNK_POINTS;
use crate::collect::{apply_local_origin, check_range, Loaded};
use crate::error::IoError;
use crate::options::ReadOptions;
use crate::stream::PointStream;

/// Read several files or 3DTK folders as one ensemble, in order (see the module doc): scans
/// in input order; the first input's georef comment (if a PLY) plus the shift as
/// [`Ensemble::georef_offset`]; the formats joined by `", "`; the dropped counts summed; the
/// warnings of every input, then the shift's. For one input this is [`crate::read_input`].
pub fn read_inputs(inputs: &[PathBuf], options: &ReadOptions) -> Result<Loaded, IoError> {
    let mut all: Option<Loaded> = None;
    for path in inputs {
        let mut one =
            PointStream::open(path, options, DEFAULT_CHUNK_POINTS)?.read_all_unshifted()?;
        let Some(all) = all.as_mut() else {
            all = Some(one);
            continue;
        };
        let delta = one.ensemble.georef_offset - all.ensemble.georef_offset;
        rebase(&mut one.ensemble, delta);
        all.ensemble.scans.append(&mut one.ensemble.scans);
        check_range(path, &all.ensemble)?;
        if !all.format.split(", ").any(|f| f == one.format) {
            all.format = format!("{}, {}", all.format, one.format);
        }
        all.dropped_nonfinite += one.dropped_nonfinite;
        all.warnings.append(&mut one.warnings);
    }
    let mut all = all.ok_or_else(|| IoError::InvalidOption {
        path: PathBuf::from("(no input)"),
        message: "no input given".into(),
    })?;
    // Every input holds a point (an empty one is an error), so the first point is the first
    // input's.
    apply_local_origin(inputs.first().map_or(Path::new(""), |p| p), &mut all);
    Ok(all)
}

/// Add `delta` to every point, pose and sensor origin (nothing when it is zero: adding +0.0
/// would turn a -0.0 coordinate into +0.0).
fn rebase(ensemble: &mut Ensemble, delta: Vector3<f64>) {
    use rayon::prelude::*;
    if delta == Vector3::zeros() {
        return;
    }
    for s in &mut ensemble.scans {
        s.cloud.positions.par_iter_mut().for_each(|p| *p += delta);
        s.world_from_scan = Translation3::from(delta) * s.world_from_scan;
        if let Some(o) = s.sensor_origin_in_world.as_mut() {
            *o += delta;
        }
    }
}
