//! 3DTK scan folders in chunks, scan by scan: each scan's pose is read, and its header
//! (name, `world_from_scan`, sensor origin) handed out, before its first point; the `.3d`
//! lines go through the parallel table reader with the uos → metric → world map.

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Point3};

use super::{list_scans, read_scan_pose, scan_file_index, scan_layout, uos_to_metric};
use crate::bytes::{ByteSource, Tracked};
use crate::chunk::{OpenedScan, Progress, ScanInfo, ScanOpener};
use crate::error::IoError;
use crate::options::ReadOptions;
use crate::table::reader::{buffer_first_lines, TableReader};
use crate::table::{attributes_of, TableLayout};

/// The scans of a folder (or one `scanNNN.3d` file), opened one after the other.
pub(crate) struct DtkScans {
    dir: PathBuf,
    /// The `.3d` files with their sizes, in scan order.
    files: Vec<(PathBuf, u64)>,
    next: usize,
    /// Offset of the next file within the input (the sizes before it).
    offset: u64,
    options: ReadOptions,
    progress: Progress,
    block: usize,
}

impl DtkScans {
    /// List the scans (in `options.start..=options.end`) and their sizes.
    pub(crate) fn open(path: &Path, options: &ReadOptions, block: usize) -> Result<Self, IoError> {
        if options.sensor_origin.is_some() {
            return Err(IoError::InvalidOption {
                path: path.to_path_buf(),
                message: "a sensor origin cannot be set for 3DTK input: each scan's pose file \
                          gives its origin"
                    .into(),
            });
        }
        let (dir, listed) = if path.is_dir() {
            (path.to_path_buf(), list_scans(path, options)?)
        } else {
            let dir = path
                .parent()
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
            (dir, vec![(scan_file_index(path), path.to_path_buf())])
        };
        let mut files = Vec::with_capacity(listed.len());
        for (_, file) in listed {
            let len = std::fs::metadata(&file)
                .map_err(|source| IoError::Read {
                    path: file.clone(),
                    source,
                })?
                .len();
            files.push((file, len));
        }
        let total = files.iter().map(|f| f.1).sum();
        Ok(DtkScans {
            dir,
            files,
            next: 0,
            offset: 0,
            options: options.clone(),
            progress: Progress::new(total),
            block,
        })
    }

    /// The byte progress over all the scans' `.3d` files.
    pub(crate) fn progress(&self) -> Progress {
        self.progress.clone()
    }
}

impl ScanOpener for DtkScans {
    fn next_scan(&mut self) -> Result<Option<OpenedScan>, IoError> {
        let Some((file, len)) = self.files.get(self.next).cloned() else {
            self.progress.reach(self.offset);
            return Ok(None);
        };
        self.progress.reach(self.offset);
        let stem = file
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("scan")
            .to_string();
        let pose = read_scan_pose(&self.dir, &stem)?;
        let f = std::fs::File::open(&file).map_err(|source| IoError::Read {
            path: file.clone(),
            source,
        })?;
        let tracked = Tracked::new(f, self.offset, self.progress.counter());
        let src = ByteSource::new(&file, Box::new(tracked), len, self.block);
        self.next += 1;
        self.offset += len;
        scan_source(src, &stem, pose, &self.options).map(Some)
    }
}

/// The header and chunk reader of one `.3d` scan with its pose.
pub(crate) fn scan_source(
    mut src: ByteSource,
    name: &str,
    world_from_scan: Isometry3<f64>,
    options: &ReadOptions,
) -> Result<OpenedScan, IoError> {
    buffer_first_lines(&mut src, 2)?;
    let path = src.path().to_path_buf();
    let lay = scan_layout(&path, src.buffered(), options)?;
    src.consume(lay.start);
    let mut info = ScanInfo::for_file(
        &path,
        src.len(),
        format!("3dtk {}", lay.variant.name()),
        attributes_of(&lay.targets),
    );
    info.name = name.to_string();
    info.world_from_scan = world_from_scan;
    // world = R·p_metric + t, with p_metric = uos_to_metric(p_uos) (exact for the identity).
    let r = world_from_scan.rotation.to_rotation_matrix().into_inner();
    let t = world_from_scan.translation.vector;
    info.sensor_origin_in_world = Some(Point3::from(t));
    let layout = TableLayout {
        targets: lay.targets,
        comma: false,
        layout: lay.layout,
        strict_nonfinite: options.strict_nonfinite,
    };
    let reader = TableReader::new(src, lay.line, layout, move |p: [f64; 3]| {
        Point3::from(r * uos_to_metric(p).coords + t)
    });
    Ok((info, Box::new(reader)))
}
