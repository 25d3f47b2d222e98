//! Several inputs read as one ensemble, in order, in one [`LocalFrame`]: each input read whole
//! without the local-origin shift, then placed in the frame (re-based onto the first input's
//! georeference comment, shifted by the origin its first point decides). A consumer of the
//! inputs' streams that places every chunk in a [`LocalFrame`] gets the same bits.

use std::path::PathBuf;

use crate::chunk::DEFAULT_CHUNK_POINTS;
use crate::collect::{check_range, Loaded};
use crate::error::IoError;
use crate::local_origin::{shift_warning, LocalFrame};
use crate::options::ReadOptions;
use crate::stream::PointStream;

/// Read several files or 3DTK folders as one ensemble, in order (see the module doc): scans
/// in input order; [`LocalFrame::georef_offset`] as [`mb_core::Ensemble::georef_offset`];
/// the distinct formats joined by `", "`; the dropped counts summed; the warnings of every
/// input, then the shift's. For one input this is [`crate::read_input`].
pub fn read_inputs(inputs: &[PathBuf], options: &ReadOptions) -> Result<Loaded, IoError> {
    let mut frame = LocalFrame::new();
    let mut all: Option<Loaded> = None;
    let mut shift_warning_at = None;
    for path in inputs {
        let mut one =
            PointStream::open(path, options, DEFAULT_CHUNK_POINTS)?.read_all_unshifted()?;
        frame.begin_input(one.ensemble.georef_offset);
        if let Some(off) = frame.place_scans(&mut one.ensemble.scans) {
            shift_warning_at = Some(shift_warning(path, &off));
        }
        let Some(all) = all.as_mut() else {
            all = Some(one);
            continue;
        };
        all.ensemble.scans.append(&mut one.ensemble.scans);
        check_range(path, &all.ensemble)?;
        if !all.format.split(", ").any(|f| f == one.format) {
            all.format = format!("{}, {}", all.format, one.format);
        }
        all.dropped_nonfinite += one.dropped_nonfinite;
        all.warnings.append(&mut one.warnings);
    }
    let Some(mut all) = all else {
        return Err(IoError::InvalidOption {
            path: PathBuf::new(),
            message: "no input given".into(),
        });
    };
    all.ensemble.georef_offset = frame.georef_offset();
    all.warnings.extend(shift_warning_at);
    Ok(all)
}
