//! What the suite measured, for its plots and report.

use std::path::PathBuf;

use super::manifest::CloudManifest;
use crate::eval::context::EvalContext;
use crate::eval::renders::Renders;

/// One cloud of the suite, measured or skipped.
pub struct CloudRun {
    /// Its manifest.
    pub manifest: CloudManifest,
    /// What happened: measured (its context and renders), or why not.
    pub outcome: std::result::Result<(EvalContext, Renders), String>,
}

/// What the suite's report needs besides the rows.
pub struct SuiteRun {
    /// Results folder.
    pub out: PathBuf,
    /// The data folder as the report shows it: relative to the workspace
    /// ([`crate::paths::display_from_workspace`]), never the machine's absolute folder.
    pub data_label: String,
    /// The clouds, in manifest order.
    pub clouds: Vec<CloudRun>,
}
