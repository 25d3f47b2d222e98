//! The embedded font (DejaVu Sans, Bitstream Vera licence, see `assets/DejaVuSans-LICENSE.txt`).
//!
//! Registered with plotters' `ab_glyph` text backend under the family names `sans-serif` and
//! `DejaVu Sans` on first use, so charts and labels never depend on the system's fonts.

use std::sync::OnceLock;

use crate::error::EvalError;

/// DejaVu Sans 2.37 (from Debian's `fonts-dejavu-core`).
pub static DEJAVU_SANS: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// The family name to use in plotters text styles.
pub const FONT_FAMILY: &str = "sans-serif";

/// Register the embedded font with plotters (idempotent, thread-safe).
///
/// # Errors
/// [`EvalError::Draw`] if the embedded font cannot be parsed (a corrupted build).
pub fn ensure_fonts() -> Result<(), EvalError> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        for family in [FONT_FAMILY, "DejaVu Sans", "serif", "monospace"] {
            plotters::style::register_font(family, plotters::style::FontStyle::Normal, DEJAVU_SANS)
                .map_err(|_| "the embedded DejaVu Sans font is not a valid TTF".to_string())?;
            plotters::style::register_font(family, plotters::style::FontStyle::Bold, DEJAVU_SANS)
                .map_err(|_| "the embedded DejaVu Sans font is not a valid TTF".to_string())?;
        }
        Ok(())
    })
    .clone()
    .map_err(|message| EvalError::Draw {
        what: "font registration".into(),
        message,
    })
}
