//! Arranging a fringe point's fan (PCL's step after the visibility region is known): the
//! visible candidates in connection order, the gaps the fan must leave and the skinny
//! triangles it may avoid.

use super::mesh_front::MeshFront;
use super::point_state::PointState;
use super::visibility::{visible, CENTER};
use crate::builder::has_zero_area;

/// The fan of a centre, over its sorted visible candidates.
pub struct FanLayout {
    /// Sorted candidate positions in the order the fan connects them, first and last being
    /// the centre's front neighbours.
    pub order: Vec<usize>,
    /// Per sorted position `j`: no triangle between `j` and the fan's next point (the angle
    /// reaches `maximum_angle` or the edge exceeds the search radius).
    pub gaps: Vec<bool>,
}

impl MeshFront<'_> {
    /// Build and emit the fan of `r` from sorted position `start` to `end` (through the
    /// largest angles back to 0 when `start > end`), over the visible candidates up to
    /// `last_visible`; `r` becomes `Boundary` if the fan has a gap, else `Completed`.
    pub fn fan(&mut self, r: u32, start: usize, end: usize, last_visible: usize) {
        let k = last_visible + 1;
        let mut gaps = vec![false; k];
        let mut skinny = vec![false; k];
        let mut dif = vec![0.0f64; k];
        let mut order: Vec<usize> = Vec::with_capacity(k);
        let (min_a, max_a) = (self.cfg.min_angle, self.cfg.max_angle);
        let mut is_boundary = false;
        let mut is_skinny = false;
        // PCL: the angle from each fan point to the next; below `minimum_angle` it is skinny,
        // from `maximum_angle` on (or with an edge longer than the search radius) a gap.
        let mut step = |f: &Self, j: usize, next: usize, wrap: bool| {
            let mut d = f.cand[next].angle - f.cand[j].angle;
            if wrap {
                d += 2.0 * std::f64::consts::PI;
            }
            dif[j] = d;
            if d < min_a {
                skinny[j] = true;
                is_skinny = true;
            } else if max_a <= d {
                gaps[j] = true;
                is_boundary = true;
            }
            if !gaps[j] && f.sqr_dist(f.cand[next].index, f.cand[j].index) > f.sqr_max_edge {
                gaps[j] = true;
                is_boundary = true;
            }
        };
        if start > end {
            // The fan wraps: start .. last visible, then round to 0 .. end.
            for j in start..last_visible {
                step(self, j, j + 1, false);
                order.push(j);
            }
            step(self, last_visible, 0, true);
            order.push(last_visible);
            for j in 0..end {
                step(self, j, j + 1, false);
                order.push(j);
            }
        } else {
            for j in start..end {
                step(self, j, j + 1, false);
                order.push(j);
            }
        }
        order.push(end);
        self.set(
            r,
            if is_boundary {
                PointState::Boundary
            } else {
                PointState::Completed
            },
        );

        // PCL: with more than one gap, keep only the parts before the first gap and after the
        // last one (the points between would be cut off from the front).
        let is_gap = |p: &usize| gaps[order[*p]];
        let first_gap = (0..order.len() - 1).find(is_gap);
        let last_gap = (0..order.len() - 1).rev().find(is_gap);
        if let (Some(first), Some(last)) = (first_gap, last_gap) {
            if first < last {
                order.drain(first + 1..last + 1);
            }
        }

        let mut layout = FanLayout { order, gaps };
        if is_skinny {
            self.drop_skinny(&mut layout, &skinny, &dif);
        }
        self.emit_fan(r, &layout);
    }

    /// PCL's neglecting of points that would form skinny triangles: leave out a fan point
    /// next to an angle below `minimum_angle` where the merged triangle stays below the
    /// combined-angle limit, one of the two points is unconnected, no point would be left
    /// uncovered, and a gap is only extended over a point farther than its neighbour.
    ///
    /// "Uncovered" is PCL's inclusion check: the point must not lie on the centre's side of
    /// the chord between its fan neighbours. A point straight behind a chord end, seen from the
    /// centre, is outside that triangle, yet the segment test counts its touching sight line
    /// as visible; PCL's `float` projection decides such exact ties by rounding noise, either
    /// way, whereas in `f64` they stay exact (quantised depth images put whole rows of points
    /// on exact lines) and would all keep a zero-area triangle. So that case is decided
    /// geometrically: the point can be left out.
    fn drop_skinny(&self, layout: &mut FanLayout, skinny: &[bool], dif: &[f64]) {
        let FanLayout { order, gaps } = layout;
        let max_combined = self
            .cfg
            .max_angle
            .min(std::f64::consts::PI - 2.0 * self.cfg.min_angle);
        let mut so_far = 0.0;
        let mut to_erase: Vec<usize> = Vec::new();
        let c = &self.cand;
        for pos in 1..order.len().saturating_sub(1) {
            let (it, prev, next) = (order[pos], order[pos - 1], order[pos + 1]);
            so_far = if gaps[prev] { 0.0 } else { so_far + dif[prev] };
            let would_be = if gaps[it] { so_far } else { so_far + dif[it] };
            let ok = (skinny[it] || skinny[prev])
                && (self.st(c[it].index).is_unconnected()
                    || self.st(c[prev].index).is_unconnected())
                && (!gaps[it] || c[it].nn_index > c[prev].nn_index)
                && (!gaps[prev] || c[it].nn_index > c[next].nn_index)
                && would_be < max_combined;
            if !ok {
                so_far = 0.0;
                continue;
            }
            if gaps[prev] {
                // Next to a gap before it: widen the gap over this point.
                gaps[it] = true;
                to_erase.push(it);
            } else if gaps[it] {
                // Next to a gap after it: widen the gap back over this point.
                gaps[prev] = true;
                to_erase.push(it);
            } else if !self.straight_behind(c[it].index, c[prev].index)
                && !self.straight_behind(c[it].index, c[next].index)
                && visible(c[it].uv, c[prev].uv, c[next].uv, CENTER)
            {
                // The point lies on r's side of the chord: skipping it would leave it uncovered.
                so_far = 0.0;
            } else {
                to_erase.push(it);
            }
        }
        for e in to_erase {
            if let Some(p) = order.iter().position(|&x| x == e) {
                order.remove(p);
            }
        }
    }

    /// Does `p` lie on the ray from the centre through `q`, beyond `q` (the triangle centre,
    /// `q`, `p` has zero area by the guard's test)? Then `p` is outside any fan triangle with
    /// the corner `q`.
    fn straight_behind(&self, p: u32, q: u32) -> bool {
        let (r, pp, pq) = (self.p(self.center), self.p(p), self.p(q));
        let (to_p, to_q) = (pp - r, pq - r);
        has_zero_area(&r, &pq, &pp)
            && to_p.dot(&to_q) > 0.0
            && to_p.norm_squared() > to_q.norm_squared()
    }
}
