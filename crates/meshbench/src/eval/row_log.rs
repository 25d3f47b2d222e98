//! The rows of a run, kept in memory and on disk: `results.csv` is rewritten atomically after
//! every row, so an interrupted run leaves a complete, parseable file.

use std::path::PathBuf;

use anyhow::Result;

use super::csv::{self as table, Row};

/// Every row so far and the file they go to.
pub struct RowLog {
    rows: Vec<Row>,
    path: PathBuf,
}

impl RowLog {
    /// An empty log writing to `path`.
    pub fn new(path: PathBuf) -> Self {
        Self {
            rows: Vec::new(),
            path,
        }
    }

    /// The rows so far.
    pub fn rows(&self) -> &[Row] {
        &self.rows
    }

    /// Add a row and rewrite the file.
    pub fn push(&mut self, row: Row) -> Result<()> {
        self.rows.push(row);
        let bytes = table::to_csv(&self.rows)?;
        mb_io::atomic_write(&self.path, |w| std::io::Write::write_all(w, &bytes))?;
        Ok(())
    }
}
