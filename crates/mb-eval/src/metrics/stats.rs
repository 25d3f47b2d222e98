//! Summary statistics of a set of distances, coverage and seeded subsampling.

use mb_core::synth::SplitMix64;
use serde::Serialize;

/// Summary of a set of distances (metres).
///
/// Non-finite inputs are dropped and not counted. Quantiles interpolate linearly between order
/// statistics (the "type 7" rule, NumPy's default): the median of `[1, 2, 3, 4]` is 2.5. An empty
/// set gives `count = 0` and NaN everywhere else. The mean is summed sequentially in input order,
/// so the result is bit-identical for the same input.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DistanceStats {
    /// Number of finite distances summarised.
    pub count: usize,
    /// Arithmetic mean.
    pub mean: f64,
    /// Root mean square.
    pub rms: f64,
    /// Median (50th percentile).
    pub median: f64,
    /// 95th percentile.
    pub p95: f64,
    /// Maximum.
    pub max: f64,
}

impl DistanceStats {
    /// Statistics of `distances` (takes ownership to sort in place without a copy).
    pub fn from_distances(mut distances: Vec<f64>) -> Self {
        distances.retain(|d| d.is_finite());
        let n = distances.len();
        if n == 0 {
            return Self {
                count: 0,
                mean: f64::NAN,
                rms: f64::NAN,
                median: f64::NAN,
                p95: f64::NAN,
                max: f64::NAN,
            };
        }
        let (mut sum, mut sum_sq) = (0.0, 0.0);
        for &d in &distances {
            sum += d;
            sum_sq += d * d;
        }
        distances.sort_unstable_by(f64::total_cmp);
        Self {
            count: n,
            mean: sum / n as f64,
            rms: (sum_sq / n as f64).sqrt(),
            median: quantile_sorted(&distances, 0.5),
            p95: quantile_sorted(&distances, 0.95),
            max: distances[n - 1],
        }
    }

    /// The same statistic scaled (e.g. metres to millimetres with `1000.0`).
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            count: self.count,
            mean: self.mean * factor,
            rms: self.rms * factor,
            median: self.median * factor,
            p95: self.p95 * factor,
            max: self.max * factor,
        }
    }
}

/// Quantile `q` in `[0, 1]` of sorted, non-empty data (linear interpolation, type 7).
fn quantile_sorted(sorted: &[f64], q: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * q;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// Fraction of finite distances `<= threshold` (0 for an empty set). Non-finite distances
/// count as not covered.
pub fn coverage(distances: &[f64], threshold: f64) -> f64 {
    if distances.is_empty() {
        return 0.0;
    }
    let hit = distances.iter().filter(|d| **d <= threshold).count();
    hit as f64 / distances.len() as f64
}

/// Indices of a seeded uniform subsample of `k` out of `n` without replacement, sorted
/// ascending. Returns `0..n` when `k >= n`. Partial Fisher–Yates with [`SplitMix64`], so the
/// same `(n, k, seed)` gives the same indices on every platform.
pub fn subsample_indices(n: usize, k: usize, seed: u64) -> Vec<usize> {
    if k >= n {
        return (0..n).collect();
    }
    let mut idx: Vec<u32> = (0..n as u32).collect();
    let mut rng = SplitMix64::new(seed);
    for i in 0..k {
        let j = i + (rng.next_u64() % (n - i) as u64) as usize;
        idx.swap(i, j);
    }
    let mut out: Vec<usize> = idx[..k].iter().map(|&i| i as usize).collect();
    out.sort_unstable();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_of_known_values() {
        let s = DistanceStats::from_distances(vec![4.0, 1.0, 3.0, 2.0, f64::NAN]);
        assert_eq!(s.count, 4);
        assert_eq!(s.mean, 2.5);
        assert_eq!(s.median, 2.5);
        assert!((s.rms - (30.0f64 / 4.0).sqrt()).abs() < 1e-15);
        assert!((s.p95 - 3.85).abs() < 1e-12);
        assert_eq!(s.max, 4.0);
        let one = DistanceStats::from_distances(vec![7.0]);
        assert_eq!((one.median, one.p95, one.max), (7.0, 7.0, 7.0));
        let e = DistanceStats::from_distances(vec![]);
        assert_eq!(e.count, 0);
        assert!(e.mean.is_nan());
        assert!(serde_json::to_string(&s).unwrap().contains("\"p95\""));
    }

    #[test]
    fn coverage_counts_threshold_inclusive() {
        assert_eq!(coverage(&[0.0, 0.5, 1.0, 2.0], 1.0), 0.75);
        assert_eq!(coverage(&[], 1.0), 0.0);
        assert_eq!(coverage(&[f64::NAN, 0.0], 1.0), 0.5);
    }

    #[test]
    fn subsample_is_seeded_and_distinct() {
        let a = subsample_indices(1000, 100, 3);
        assert_eq!(a, subsample_indices(1000, 100, 3));
        assert_ne!(a, subsample_indices(1000, 100, 4));
        assert_eq!(a.len(), 100);
        assert!(a.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(subsample_indices(5, 10, 1), vec![0, 1, 2, 3, 4]);
    }
}
