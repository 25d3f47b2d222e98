//! Number formatting and look-ups shared by the report's tables.

use crate::eval::csv::Row;

/// `v` with `digits` decimals, or `–`.
pub fn f(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.digits$}"),
        _ => "–".into(),
    }
}

/// Metres as millimetres with two decimals, or `–`.
pub fn mm(v: Option<f64>) -> String {
    f(v.map(|x| x * 1000.0), 2)
}

/// Machine description from /proc (Linux), else a placeholder.
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let mem = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemTotal"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<f64>().ok())
        })
        .map(|kb| format!("{:.1} GiB", kb / 1024.0 / 1024.0))
        .unwrap_or_else(|| "unknown memory".into());
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    format!("{cpu}, {cores} cores, {mem}")
}

/// The `ok` row of `method` in experiment `exp` at voxel size `s`.
pub fn find<'a>(rows: &'a [Row], exp: &str, method: &str, s: f64) -> Option<&'a Row> {
    rows.iter().find(|r| {
        r.experiment == exp
            && r.method == method
            && r.status == "ok"
            && (r.voxel_size - s).abs() < 1e-12
    })
}

/// `a / b` when both are finite and `b > 0`.
pub fn ratio(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 && a.is_finite() && b.is_finite() => Some(a / b),
        _ => None,
    }
}

/// `text` with its first letter in upper case.
pub fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(c) => c.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}
