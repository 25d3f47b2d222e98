//! XYZ / TXT / CSV text in chunks: the layout from the first data line (or the column spec),
//! then the lines through the parallel table reader.

use nalgebra::Point3;

use super::layout::detect_layout;
use crate::bytes::ByteSource;
use crate::chunk::{OpenedScan, ScanInfo};
use crate::error::IoError;
use crate::table::reader::{buffer_first_lines, TableReader};
use crate::table::spec::layout_name;
use crate::table::{attributes_of, TableLayout};

/// Find the layout and return the scan's header with its chunk reader.
pub(crate) fn open(
    mut src: ByteSource,
    columns: Option<&str>,
    strict_nonfinite: bool,
) -> Result<OpenedScan, IoError> {
    buffer_first_lines(&mut src, 1)?;
    let path = src.path().to_path_buf();
    let lay = detect_layout(&path, src.buffered(), columns)?;
    let name = layout_name(&lay.targets);
    let info = ScanInfo::for_file(
        &path,
        src.len(),
        format!("xyz ({name})"),
        attributes_of(&lay.targets),
    );
    src.consume(lay.body_start);
    let layout = TableLayout {
        targets: lay.targets,
        comma: lay.comma,
        layout: format!("columns {name}"),
        strict_nonfinite,
    };
    let reader = TableReader::new(src, lay.body_line, layout, |p: [f64; 3]| {
        Point3::new(p[0], p[1], p[2])
    });
    Ok((info, Box::new(reader)))
}
