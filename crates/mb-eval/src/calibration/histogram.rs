//! Labelled histograms and the total-variation distance between two of them.

use serde::Serialize;

/// Counts in named bins. Two histograms of the same statistic have the same labels.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Histogram {
    /// One label per bin, e.g. `"0.99-1"` or `"4-5"`.
    pub labels: Vec<String>,
    /// Count per bin.
    pub counts: Vec<u64>,
}

impl Histogram {
    /// An empty histogram over `labels`.
    pub fn new(labels: Vec<String>) -> Self {
        let counts = vec![0; labels.len()];
        Self { labels, counts }
    }

    /// Sum of the counts.
    pub fn total(&self) -> u64 {
        self.counts.iter().sum()
    }

    /// The share of each bin (all NaN when the histogram is empty).
    pub fn shares(&self) -> Vec<f64> {
        let total = self.total();
        self.counts
            .iter()
            .map(|&c| {
                if total == 0 {
                    f64::NAN
                } else {
                    c as f64 / total as f64
                }
            })
            .collect()
    }

    /// Add the counts of `other` (same bins).
    pub fn add(&mut self, other: &Histogram) {
        for (c, o) in self.counts.iter_mut().zip(&other.counts) {
            *c += o;
        }
    }
}

/// Total-variation distance `½ Σ |p_i − q_i|` between the normalised histograms: 0 for equal
/// shapes, 1 for disjoint supports. NaN when either histogram is empty or their bins differ.
pub fn total_variation(a: &Histogram, b: &Histogram) -> f64 {
    if a.labels != b.labels || a.total() == 0 || b.total() == 0 {
        return f64::NAN;
    }
    0.5 * a
        .shares()
        .iter()
        .zip(b.shares())
        .map(|(p, q)| (p - q).abs())
        .sum::<f64>()
}

/// Index of the bin of `value` among ascending lower `edges` (`edges[0]` is the lowest bin's
/// lower edge; values below it go to bin 0, values at or above the last edge to the last bin).
pub fn bin_of(value: f64, edges: &[f64]) -> usize {
    edges
        .partition_point(|&e| e <= value)
        .saturating_sub(1)
        .min(edges.len().saturating_sub(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hist(counts: &[u64]) -> Histogram {
        Histogram {
            labels: (0..counts.len()).map(|i| i.to_string()).collect(),
            counts: counts.to_vec(),
        }
    }

    #[test]
    fn total_variation_by_hand() {
        // Shares (0.5, 0.5, 0) and (0.25, 0.25, 0.5): ½ (0.25 + 0.25 + 0.5) = 0.5.
        assert!((total_variation(&hist(&[2, 2, 0]), &hist(&[1, 1, 2])) - 0.5).abs() < 1e-15);
        assert_eq!(total_variation(&hist(&[3, 0]), &hist(&[0, 7])), 1.0);
        assert_eq!(total_variation(&hist(&[3, 1]), &hist(&[6, 2])), 0.0);
        // The planarity example: 98 % vs 39 % above 0.99.
        let sim = hist(&[1, 0, 1, 98]);
        let real = hist(&[18, 12, 31, 39]);
        assert!((total_variation(&sim, &real) - 0.59).abs() < 1e-12);
        assert!(total_variation(&hist(&[0, 0]), &hist(&[1, 1])).is_nan());
        assert!(total_variation(&hist(&[1]), &hist(&[1, 1])).is_nan());
    }

    #[test]
    fn bins_by_lower_edges() {
        let edges = [0.0, 0.9, 0.95, 0.99];
        assert_eq!(bin_of(-1.0, &edges), 0);
        assert_eq!(bin_of(0.5, &edges), 0);
        assert_eq!(bin_of(0.9, &edges), 1);
        assert_eq!(bin_of(0.97, &edges), 2);
        assert_eq!(bin_of(0.99, &edges), 3);
        assert_eq!(bin_of(1.0, &edges), 3);
        let mut h = hist(&[1, 2]);
        h.add(&hist(&[3, 4]));
        assert_eq!(h.counts, vec![4, 6]);
        assert_eq!(h.shares(), vec![0.4, 0.6]);
    }
}
