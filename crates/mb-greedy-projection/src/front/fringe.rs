//! Processing one fringe point (PCL's loop over the fringe queue in `reconstructPolygons`):
//! its candidates, the angle sort, and either closing a last triangle or building a fan.

use std::f64::consts::PI;

use super::candidates::Stage;
use super::mesh_front::{angle_of, Candidate, MeshFront, NO_POINT};
use super::point_state::PointState;

impl MeshFront<'_> {
    /// Process fringe point `r`, found at position `queue_pos` of the fringe queue. It ends
    /// `Completed` or `Boundary`.
    pub fn process_fringe_point(&mut self, r: u32, queue_pos: usize) {
        let [r_first, r_second] = self.front_of(r);
        // PCL: a point whose two front neighbours coincide has its fan closed already.
        if r_first == r_second {
            self.set(r, PointState::Completed);
            return;
        }
        // Not in PCL (which would dereference them): a point without two front neighbours.
        if r_first == NO_POINT || r_second == NO_POINT {
            self.set(r, PointState::Boundary);
            return;
        }
        self.load_neighbors(r, Some(queue_pos));
        let k = self.nn.len();
        if k < 3 || !self.set_center(r) {
            self.set(r, PointState::Boundary);
            return;
        }
        // PCL: if a front neighbour lies beyond the farthest of the k neighbours, it cannot be
        // found among the candidates; give up on the point.
        let max_front_sqr_dist = self.sqr_dist(r, r_first).max(self.sqr_dist(r, r_second));
        if max_front_sqr_dist > self.nn[k - 1].sqr_dist {
            self.out_of_range += 1;
            self.set(r, PointState::Boundary);
            return;
        }
        let max_sqr_dist = self.sqr_max_edge.min(self.sqr_mu * self.nn[1].sqr_dist);
        self.collect_candidates(max_sqr_dist, Stage::Fringe);
        self.hide_behind_front_edges(Stage::Fringe);
        self.sort_by_angle();

        // PCL: only the two front neighbours are visible, so the only possible triangle is
        // the one closing the gap between them.
        if !self.cand[2].visible {
            self.close_triangle(r);
            return;
        }

        // PCL's search for the two front neighbours in the sorted list: `start` is the first
        // of them met, `end` the other one further on.
        let Some(start) = self
            .cand
            .iter()
            .position(|c| c.index == r_first || c.index == r_second)
        else {
            self.set(r, PointState::Boundary);
            return;
        };
        let other = if self.cand[start].index == r_first {
            r_second
        } else {
            r_first
        };
        let Some(end) = self.cand[start + 1..]
            .iter()
            .position(|c| c.index == other)
            .map(|p| p + start + 1)
        else {
            self.set(r, PointState::Boundary);
            return;
        };
        if !self.cand[start].visible || !self.cand[end].visible {
            self.set(r, PointState::Boundary);
            return;
        }
        // PCL's last visible candidate: the fan runs over the visible ones only.
        let mut last_visible = end;
        while last_visible + 1 < k && self.cand[last_visible + 1].visible {
            last_visible += 1;
        }
        // PCL's visibility region of R: the fan runs from `start` to `end` through the free
        // side, so swap them when that side wraps around through the largest angles.
        let (start, end) = if self.free_side_wraps(r, start, end, last_visible) {
            (end, start)
        } else {
            (start, end)
        };
        self.fan(r, start, end, last_visible);
    }

    /// PCL's angle sort: visible candidates first, then by angle (ties by neighbour rank, for
    /// determinism). Only the visible ones need their angle and their order: the rest is read
    /// by index (and its angles on demand, [`angle_of`]), unless fewer than two are visible
    /// ([`MeshFront::close_triangle`] reads the first two entries), where all are sorted as
    /// one list.
    fn sort_by_angle(&mut self) {
        let mut n_vis = 0;
        for i in 0..self.cand.len() {
            if self.cand[i].visible {
                let uv = self.cand[i].uv;
                self.cand[i].angle = uv[1].atan2(uv[0]);
                self.cand.swap(i, n_vis);
                n_vis += 1;
            }
        }
        let by_angle = |a: &Candidate, b: &Candidate| {
            b.visible
                .cmp(&a.visible)
                .then(a.angle.total_cmp(&b.angle))
                .then(a.nn_index.cmp(&b.nn_index))
        };
        if n_vis >= 2 {
            self.cand[..n_vis].sort_unstable_by(by_angle);
        } else {
            for c in &mut self.cand {
                c.angle = angle_of(c);
            }
            self.cand.sort_unstable_by(by_angle);
        }
    }

    /// PCL's `closeTriangle` case: only the two front neighbours of `r` are candidates. Close
    /// the triangle between them if they are `r`'s front neighbours, neither queued `r`, they
    /// are within the search radius of each other and the opening on `r`'s free side is below
    /// `maximum_angle`; otherwise `r` stays on the boundary.
    fn close_triangle(&mut self, r: u32) {
        let (a0, a1) = (self.cand[0], self.cand[1]);
        let [r_first, r_second] = self.front_of(r);
        let pair = (a0.index == r_first && a1.index == r_second)
            || (a0.index == r_second && a1.index == r_first);
        let src = self.queued_by[r as usize];
        if !pair
            || src == a0.index
            || src == a1.index
            || self.sqr_dist(r_first, r_second) > self.sqr_max_edge
        {
            self.set(r, PointState::Boundary);
            return;
        }
        let dif = a1.angle - a0.angle;
        // The opening is the sector between the two neighbours that does not hold the
        // direction to the point that queued `r` (its mesh lies there).
        let close = if src == NO_POINT {
            dif < self.cfg.max_angle
        } else {
            let us = self.uv(src);
            let to_source = us[1].atan2(us[0]);
            if a0.angle < to_source && to_source < a1.angle {
                dif >= 2.0 * PI - self.cfg.max_angle
            } else {
                dif < self.cfg.max_angle
            }
        };
        if !close {
            self.set(r, PointState::Boundary);
            return;
        }
        self.set(r, PointState::Completed);
        self.add_fan_triangle(a0.index, a1.index);
        for (a, b) in [(a0.index, a1.index), (a1.index, a0.index)] {
            self.replace_front_neighbor(a, r, b);
        }
    }
}
