//! Memory guard: refuse, up front and with an explanation, a run whose input will not fit in
//! memory, instead of being killed by the kernel's OOM killer half-way through.
//!
//! The point count of an input is estimated without reading it: PLY (`element vertex N`),
//! PCD (`POINTS N`) and LAS (header point count) state it; text formats (XYZ/CSV, 3DTK
//! `scanNNN.3d`) are estimated as file size / mean line length of the first 64 KiB. The run's
//! need is `points × bytes per point` (the ensemble, the merged copy, the point index, the
//! error sample and the mesher's working set: [`EVAL_BYTES_PER_POINT`] for `eval`,
//! [`MESH_BYTES_PER_POINT`] for `mesh`) plus a fixed reserve, compared with `MemAvailable` from
//! `/proc/meminfo`. `MESHBENCH_MEM_LIMIT_MB` overrides the available figure (to cap a run on
//! a shared machine, or to force a run whose estimate is wrong: set it high).
//!
//! Wiring (meshbench `eval`'s context preparation): before `mb_datasets::resolve`, when
//! `args.target` is an existing path, call [`check_input_memory`]`(path, EVAL_BYTES_PER_POINT,
//! "eval")?`; after resolving (named datasets), call [`check_points_memory`]`(data.ensemble
//! .point_count(), EVAL_BYTES_PER_POINT, "eval")?` before any measurement. In
//! `commands::mesh`, call `check_input_memory(&job.input, MESH_BYTES_PER_POINT, "mesh")?`
//! before `load`.

use std::io::Read;
use std::path::Path;

/// Estimated peak bytes per input point of `meshbench eval`: ensemble positions and attributes
/// (≈ 40 B), the merged point copy (24 B), the k-d tree index (≈ 40 B), the error sample (24 B)
/// and the largest mesher's working set (greedy projection: neighbours, normals, front, ≈ 120 B).
pub const EVAL_BYTES_PER_POINT: u64 = 250;
/// Estimated peak bytes per input point of `meshbench mesh` (ensemble + one mesher).
pub const MESH_BYTES_PER_POINT: u64 = 160;
/// Fixed reserve (thread stacks, the mesh output of a small run, allocator slack).
pub const RESERVE_BYTES: u64 = 256 << 20;
/// Environment variable overriding `MemAvailable`, in MiB.
pub const LIMIT_ENV: &str = "MESHBENCH_MEM_LIMIT_MB";

/// Why a run was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "refusing to {what}: {points} input points (estimated from {counted_from}) need about {need_mib} MiB \
     ({per_point} B per point + {reserve_mib} MiB), but only {avail_mib} MiB are available ({avail_source}). \
     Free memory, mesh a subset (fewer scans of a 3DTK folder, a cropped or subsampled file{quick}), \
     or set {env}=<MiB> if the estimate is wrong"
)]
pub struct MemoryRefusal {
    /// `eval` or `mesh`.
    pub what: String,
    /// Estimated points.
    pub points: u64,
    /// How the count was found (`"the PLY header"`, `"file sizes"`, ...).
    pub counted_from: String,
    /// Estimated need, MiB.
    pub need_mib: u64,
    /// Bytes per point used.
    pub per_point: u64,
    /// Reserve, MiB.
    pub reserve_mib: u64,
    /// Available, MiB.
    pub avail_mib: u64,
    /// `MemAvailable` or the variable's name.
    pub avail_source: String,
    /// Extra hint for eval.
    pub quick: String,
    /// The override variable.
    pub env: &'static str,
}

/// Available memory in bytes and where the figure came from: `MESHBENCH_MEM_LIMIT_MB`, else
/// `MemAvailable` of `/proc/meminfo`; `None` when neither is known (no guard then).
pub fn available_bytes() -> Option<(u64, String)> {
    if let Some(v) = std::env::var_os(LIMIT_ENV) {
        if let Some(mb) = v.to_str().and_then(|s| s.trim().parse::<u64>().ok()) {
            return Some((mb.saturating_mul(1 << 20), format!("{LIMIT_ENV}={mb}")));
        }
    }
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some((kb.saturating_mul(1024), "MemAvailable".into()))
}

/// Estimated point count of a file or 3DTK folder, and how it was found. `None` when the
/// input cannot be inspected (the reader will report that properly).
pub fn estimate_points(path: &Path) -> Option<(u64, String)> {
    let meta = std::fs::metadata(path).ok()?;
    if meta.is_dir() {
        let mut total = 0u64;
        let mut any = false;
        for e in std::fs::read_dir(path).ok()?.flatten() {
            let p = e.path();
            let is_scan = p
                .file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("scan") && n.ends_with(".3d"));
            if is_scan {
                if let Some(n) = text_points(&p) {
                    total = total.saturating_add(n);
                    any = true;
                }
            }
        }
        return any.then(|| (total, "3DTK scan file sizes".to_string()));
    }
    let head = read_head(path, 64 << 10)?;
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    if head.starts_with(b"ply") {
        return header_number(&head, b"element vertex ").map(|n| (n, "the PLY header".into()));
    }
    if head.starts_with(b"LASF") && head.len() >= 111 {
        let legacy = u32::from_le_bytes([head[107], head[108], head[109], head[110]]) as u64;
        let minor = head.get(25).copied().unwrap_or(0);
        let n = if legacy == 0 && minor >= 4 && head.len() >= 255 {
            let mut w = [0u8; 8];
            w.copy_from_slice(&head[247..255]);
            u64::from_le_bytes(w)
        } else {
            legacy
        };
        return Some((n, "the LAS header".into()));
    }
    if ext == "pcd" || head.starts_with(b"# .PCD") || head.starts_with(b"VERSION") {
        return header_number(&head, b"\nPOINTS ").map(|n| (n, "the PCD header".into()));
    }
    if ext == "laz" {
        // compressed: about 10 bytes per point is typical
        return Some((meta.len() / 10, "the LAZ file size".into()));
    }
    text_points(path).map(|n| (n, "the file size and mean line length".into()))
}

fn read_head(path: &Path, n: usize) -> Option<Vec<u8>> {
    let mut f = std::fs::File::open(path).ok()?;
    let mut buf = vec![0u8; n];
    let mut got = 0;
    while got < n {
        match f.read(&mut buf[got..]) {
            Ok(0) => break,
            Ok(k) => got += k,
            Err(_) => return None,
        }
    }
    buf.truncate(got);
    Some(buf)
}

/// The number after `key` in a text header.
fn header_number(head: &[u8], key: &[u8]) -> Option<u64> {
    let at = head.windows(key.len()).position(|w| w == key)? + key.len();
    let digits: Vec<u8> = head[at..]
        .iter()
        .copied()
        .skip_while(|b| *b == b' ')
        .take_while(u8::is_ascii_digit)
        .collect();
    std::str::from_utf8(&digits).ok()?.parse().ok()
}

/// Text file: size / mean length of the data lines in the first 64 KiB.
fn text_points(path: &Path) -> Option<u64> {
    let size = std::fs::metadata(path).ok()?.len();
    let head = read_head(path, 64 << 10)?;
    let lines = head
        .split(|b| *b == b'\n')
        .filter(|l| !l.is_empty() && !l.starts_with(b"#"))
        .count()
        .max(1) as u64;
    let mean = (head.len() as u64 / lines).max(1);
    Some(size / mean)
}

/// Refuse when `points × per_point + reserve` exceeds the available memory.
pub fn check_points_memory(
    points: u64,
    per_point: u64,
    what: &str,
) -> Result<(), Box<MemoryRefusal>> {
    check(points, per_point, what, "the loaded input")
}

/// Estimate the input's points ([`estimate_points`]) and refuse when they will not fit.
/// Inputs that cannot be inspected pass (the reader reports them).
pub fn check_input_memory(
    path: &Path,
    per_point: u64,
    what: &str,
) -> Result<(), Box<MemoryRefusal>> {
    match estimate_points(path) {
        Some((n, source)) => check(
            n,
            per_point,
            what,
            &format!("{source} of {}", path.display()),
        ),
        None => Ok(()),
    }
}

fn check(points: u64, per_point: u64, what: &str, source: &str) -> Result<(), Box<MemoryRefusal>> {
    check_against(points, per_point, what, source, available_bytes())
}

/// The decision of [`check_points_memory`] against a given available figure (`None`: pass).
pub fn check_against(
    points: u64,
    per_point: u64,
    what: &str,
    source: &str,
    available: Option<(u64, String)>,
) -> Result<(), Box<MemoryRefusal>> {
    let Some((avail, avail_source)) = available else {
        return Ok(());
    };
    let need = points
        .saturating_mul(per_point)
        .saturating_add(RESERVE_BYTES);
    if need <= avail {
        return Ok(());
    }
    Err(Box::new(MemoryRefusal {
        what: what.to_string(),
        points,
        counted_from: source.to_string(),
        need_mib: need >> 20,
        per_point,
        reserve_mib: RESERVE_BYTES >> 20,
        avail_mib: avail >> 20,
        avail_source,
        quick: match what {
            "eval" => ", or a named dataset with --quick".into(),
            // `mesh` checks the input only for the meshers that hold every point; the hint
            // names the ones whose factory streams, so it stays true as meshers are added.
            "mesh" => streaming_hint(),
            _ => String::new(),
        },
        env: LIMIT_ENV,
    }))
}

/// `, or --method a / b, which stream the points and need memory for the map only`, naming
/// every registered mesher whose factory builds a streaming mesher (empty when none does).
fn streaming_hint() -> String {
    let names = crate::registry::streaming_names();
    if names.is_empty() {
        return String::new();
    }
    let verb = if names.len() == 1 {
        "streams"
    } else {
        "stream"
    };
    format!(
        ", or --method {}, which {verb} the points and need memory for the map only",
        names.join(" / ")
    )
}
