//! Column specs in the XYZ spelling (`x,y,z,intensity,_,temperature`): parsed, checked and
//! printed. The text tables (XYZ, 3DTK) and the raw float32 records are laid out by them.

use std::path::Path;

use super::Target;
use crate::error::IoError;

/// Parse a column spec such as `x,y,z,intensity,_,temperature` (commas or blanks).
pub(crate) fn parse_spec(path: &Path, spec: &str) -> Result<Vec<Target>, IoError> {
    let mut out = Vec::new();
    for name in spec
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|s| !s.is_empty())
    {
        match Target::from_name(name) {
            Some(t) => out.push(t),
            None => {
                return Err(IoError::InvalidOption {
                    path: path.to_path_buf(),
                    message: format!(
                        "unknown column '{name}' in column spec '{spec}' (valid: x y z intensity \
                         temperature r g b nx ny nz, ring (read and discarded), and _ to skip a \
                         column)"
                    ),
                })
            }
        }
    }
    check_targets(path, &out, &format!("column spec '{spec}'"))?;
    Ok(out)
}

/// Check a column list: x, y and z exactly once, no attribute twice, at most
/// [`MAX_FIELDS`](super::MAX_FIELDS) columns; `what` names the list in the error.
pub(crate) fn check_targets(path: &Path, t: &[Target], what: &str) -> Result<(), IoError> {
    if t.len() > super::MAX_FIELDS {
        return Err(IoError::InvalidOption {
            path: path.to_path_buf(),
            message: format!("{what} has more than {} columns", super::MAX_FIELDS),
        });
    }
    for (axis, tt) in [("x", Target::X), ("y", Target::Y), ("z", Target::Z)] {
        let c = t.iter().filter(|&&x| x == tt).count();
        if c != 1 {
            return Err(IoError::InvalidOption {
                path: path.to_path_buf(),
                message: format!(
                    "{what} must name column '{axis}' exactly once (found {c}); e.g. x,y,z,intensity"
                ),
            });
        }
    }
    for tt in [
        Target::Intensity,
        Target::Temperature,
        Target::R,
        Target::G,
        Target::B,
        Target::Nx,
        Target::Ny,
        Target::Nz,
    ] {
        if t.iter().filter(|&&x| x == tt).count() > 1 {
            return Err(IoError::InvalidOption {
                path: path.to_path_buf(),
                message: format!("{what} names {tt:?} twice"),
            });
        }
    }
    Ok(())
}

/// A layout as a column spec (`x,y,z,intensity,_`).
pub(crate) fn layout_name(t: &[Target]) -> String {
    t.iter()
        .map(|t| match t {
            Target::X => "x",
            Target::Y => "y",
            Target::Z => "z",
            Target::Intensity => "intensity",
            Target::Temperature => "temperature",
            Target::R => "r",
            Target::G => "g",
            Target::B => "b",
            Target::Nx => "nx",
            Target::Ny => "ny",
            Target::Nz => "nz",
            Target::Skip => "_",
        })
        .collect::<Vec<_>>()
        .join(",")
}
