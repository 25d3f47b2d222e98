//! Exact nearest-neighbour spacing of every point of a cloud, through a hierarchy of uniform
//! hash grids.
//!
//! Level `k` buckets the points into cubic cells of edge `c·4^k`. A query looks at the 27
//! cells around its own cell on the finest level; every point within one cell edge of the
//! query lies in those cells, so a nearest distance no larger than the edge is exact. Otherwise
//! the query moves one level up. Dense parts of a scan are answered on the fine levels, isolated
//! points on the coarse ones, and no level is searched beyond its 27 cells.

use nalgebra::Point3;
use rayon::prelude::*;
use rustc_hash::FxHashMap;

type CellKey = (i64, i64, i64);

struct Level {
    edge: f64,
    /// Point indices sorted by cell.
    order: Vec<u32>,
    /// Cell → `order[start..end]`.
    cells: FxHashMap<CellKey, (u32, u32)>,
}

fn cell_of(p: &[f64; 3], edge: f64) -> CellKey {
    (
        (p[0] / edge).floor() as i64,
        (p[1] / edge).floor() as i64,
        (p[2] / edge).floor() as i64,
    )
}

impl Level {
    fn new(local: &[[f64; 3]], edge: f64) -> Self {
        let mut keyed: Vec<(CellKey, u32)> = local
            .par_iter()
            .enumerate()
            .map(|(i, p)| (cell_of(p, edge), i as u32))
            .collect();
        keyed.par_sort_unstable();
        let mut cells = FxHashMap::default();
        let mut start = 0usize;
        while start < keyed.len() {
            let key = keyed[start].0;
            let mut end = start + 1;
            while end < keyed.len() && keyed[end].0 == key {
                end += 1;
            }
            cells.insert(key, (start as u32, end as u32));
            start = end;
        }
        Self {
            edge,
            order: keyed.into_iter().map(|(_, i)| i).collect(),
            cells,
        }
    }

    /// Squared distance from point `i` to its nearest other point among the 27 cells around it.
    fn nearest_in_block(&self, local: &[[f64; 3]], i: usize) -> f64 {
        let p = local[i];
        let (cx, cy, cz) = cell_of(&p, self.edge);
        let mut best = f64::INFINITY;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let Some(&(s, e)) = self.cells.get(&(
                        cx.saturating_add(dx),
                        cy.saturating_add(dy),
                        cz.saturating_add(dz),
                    )) else {
                        continue;
                    };
                    for &j in &self.order[s as usize..e as usize] {
                        if j as usize == i {
                            continue;
                        }
                        let q = local[j as usize];
                        let d2 =
                            (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) + (q[2] - p[2]).powi(2);
                        if d2 < best {
                            best = d2;
                        }
                    }
                }
            }
        }
        best
    }
}

/// Distance from every point to its nearest *other* point (0 for duplicates), exact up to
/// `max_distance`; points with no other point within `max_distance` get `f64::INFINITY`.
///
/// `finest_cell` is the edge of the finest grid (about the smallest spacing of interest, e.g.
/// a sixteenth of the voxel size); each coarser level is 4× larger, up to `max_distance`.
/// Non-finite points get NaN and are not neighbours of anything. The result does not depend on
/// the thread count.
pub fn nearest_neighbour_distances(
    points: &[Point3<f64>],
    finest_cell: f64,
    max_distance: f64,
) -> Vec<f64> {
    let finite = |p: &Point3<f64>| p.x.is_finite() && p.y.is_finite() && p.z.is_finite();
    let Some(origin) = points.iter().find(|p| finite(p)).copied() else {
        return vec![f64::NAN; points.len()];
    };
    if !(finest_cell > 0.0 && finest_cell.is_finite() && max_distance.is_finite()) {
        return vec![f64::NAN; points.len()];
    }
    // Non-finite points are moved far away from everything (and reported as NaN below).
    let far = 1e300;
    let local: Vec<[f64; 3]> = points
        .iter()
        .map(|p| {
            if finite(p) {
                [p.x - origin.x, p.y - origin.y, p.z - origin.z]
            } else {
                [far, far, far]
            }
        })
        .collect();
    let mut levels = vec![Level::new(&local, finest_cell)];
    while levels.last().is_some_and(|l| l.edge < max_distance) {
        let edge = levels.last().map_or(finest_cell, |l| l.edge * 4.0);
        levels.push(Level::new(&local, edge));
    }
    let max2 = max_distance * max_distance;
    (0..points.len())
        .into_par_iter()
        .with_min_len(1024)
        .map(|i| {
            if !finite(&points[i]) {
                return f64::NAN;
            }
            for level in &levels {
                let d2 = level.nearest_in_block(&local, i);
                if d2 <= level.edge * level.edge {
                    return if d2 <= max2 { d2.sqrt() } else { f64::INFINITY };
                }
            }
            f64::INFINITY
        })
        .collect()
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use mb_core::synth::SplitMix64;

    fn brute_force(points: &[Point3<f64>], max_distance: f64) -> Vec<f64> {
        (0..points.len())
            .map(|i| {
                let mut best = f64::INFINITY;
                for (j, q) in points.iter().enumerate() {
                    if j != i {
                        best = best.min((q - points[i]).norm());
                    }
                }
                if best <= max_distance {
                    best
                } else {
                    f64::INFINITY
                }
            })
            .collect()
    }

    fn cloud(seed: u64) -> Vec<Point3<f64>> {
        let mut rng = SplitMix64::new(seed);
        let mut v = Vec::new();
        // A dense cluster, a sparse spread, duplicates and a far outlier.
        for _ in 0..600 {
            v.push(Point3::new(
                rng.range(0.0, 0.3),
                rng.range(0.0, 0.3),
                rng.range(0.0, 0.01),
            ));
        }
        for _ in 0..300 {
            v.push(Point3::new(
                rng.range(-20.0, 20.0),
                rng.range(-20.0, 20.0),
                rng.range(-2.0, 5.0),
            ));
        }
        for i in 0..20 {
            v.push(v[i * 7]);
        }
        v.push(Point3::new(500.0, 0.0, 0.0));
        v
    }

    #[test]
    fn matches_brute_force() {
        for seed in 1..4 {
            let pts = cloud(seed);
            for (finest, max) in [(0.01, 4.0), (0.003, 100.0), (1.0, 0.5)] {
                let fast = nearest_neighbour_distances(&pts, finest, max);
                let slow = brute_force(&pts, max);
                for (i, (a, b)) in fast.iter().zip(&slow).enumerate() {
                    assert!(
                        a == b || (a - b).abs() < 1e-12,
                        "seed {seed} point {i}: grid {a}, brute force {b} (finest {finest}, max {max})"
                    );
                }
            }
        }
    }

    #[test]
    fn thread_count_does_not_matter_and_bad_input_is_nan() {
        let pts = cloud(9);
        let run = |n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
                .install(|| nearest_neighbour_distances(&pts, 0.01, 8.0))
        };
        let one = run(1);
        assert_eq!(one, run(2));
        assert_eq!(one, run(8));
        let mut bad = pts.clone();
        bad[3] = Point3::new(f64::NAN, 0.0, 0.0);
        let d = nearest_neighbour_distances(&bad, 0.01, 8.0);
        assert!(d[3].is_nan() && d[4].is_finite());
        assert!(nearest_neighbour_distances(&pts, 0.0, 1.0)[0].is_nan());
        assert!(nearest_neighbour_distances(&[], 0.1, 1.0).is_empty());
        assert_eq!(
            nearest_neighbour_distances(&[Point3::origin()], 0.1, 1.0),
            vec![f64::INFINITY]
        );
    }
}
