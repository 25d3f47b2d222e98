//! Helpers shared by the examples.

/// CPU time of the whole process (all threads) in seconds, from `/proc/self/task/*/schedstat`
/// (0 where that is not available): what "one core" means on a shared machine.
pub fn cpu_s() -> f64 {
    let mut ns = 0u64;
    if let Ok(rd) = std::fs::read_dir("/proc/self/task") {
        for t in rd.flatten() {
            if let Ok(s) = std::fs::read_to_string(t.path().join("schedstat")) {
                ns += s
                    .split_whitespace()
                    .next()
                    .and_then(|v| v.parse::<u64>().ok())
                    .unwrap_or(0);
            }
        }
    }
    ns as f64 * 1e-9
}
