//! Writing a fan's triangles and updating the front around it (PCL's "writing edges and
//! updating edge-front" and "finishing up R").

use super::fan::FanLayout;
use super::mesh_front::{MeshFront, NO_POINT};
use super::point_state::PointState;
use super::visibility::CENTER;

impl MeshFront<'_> {
    /// Emit the triangles of the fan of `r` and join each inner fan point to the front.
    pub fn emit_fan(&mut self, r: u32, layout: &FanLayout) {
        let FanLayout { order, gaps } = layout;
        let len = order.len();
        let point_at = |f: &Self, pos: usize| f.cand[order[pos]].index;
        self.gap_neighbor = NO_POINT;
        // Not in PCL, which carries the flag over from the previous fan (where it can leave a
        // point without front neighbours): every fan starts with it clear.
        self.next_already_linked = false;
        for pos in 1..len - 1 {
            let cur = point_at(self, pos);
            let (prev, next) = (point_at(self, pos - 1), point_at(self, pos + 1));
            let (gap_before, gap_after) = (gaps[order[pos - 1]], gaps[order[pos]]);
            let (uv_cur, uv_prev, uv_next) = (
                self.cand[order[pos]].uv,
                self.cand[order[pos - 1]].uv,
                self.cand[order[pos + 1]].uv,
            );
            self.fan_point.index = cur;
            self.fan_point.was_free = false;
            if self.st(cur).is_unconnected() {
                // PCL: a new point joins the front.
                self.set(cur, PointState::Fringe);
                self.fan_point.was_free = true;
            } else if !self.next_already_linked {
                // PCL: a point already on the front; which fan edges are its front edges?
                let [first, second] = self.front_of(cur);
                self.fan_point.prev_is_neighbor =
                    [first == prev && !gap_before, second == prev && !gap_before];
                self.fan_point.next_is_neighbor =
                    [first == next && !gap_after, second == next && !gap_after];
                if !self.fan_point.prev_is_neighbor.contains(&true)
                    && !self.fan_point.next_is_neighbor.contains(&true)
                {
                    // PCL's `nr_touched`: the fan reached a front point from elsewhere.
                    self.touched += 1;
                }
            }
            match (gap_before, gap_after) {
                (true, true) => {
                    // Between two gaps no triangle touches the point: a new one is dropped.
                    if self.fan_point.was_free {
                        self.set(cur, PointState::Skipped);
                    }
                }
                (false, true) => {
                    // The fan stops here: triangle with prev, and cur becomes r's front
                    // neighbour on this side in place of the fan's first point.
                    self.add_fan_triangle(cur, prev);
                    self.add_fringe(cur, r);
                    self.gap_neighbor = cur;
                    if !self.next_already_linked {
                        self.connect_point(prev, r, next, uv_cur, uv_prev, CENTER);
                    } else {
                        self.next_already_linked = false;
                    }
                    let first = point_at(self, 0);
                    if let Some(side) = self.side_of(r, first) {
                        self.set_front_neighbor(r, side, self.gap_neighbor);
                    }
                }
                (true, false) => {
                    // The fan resumes here after a gap: cur becomes r's front neighbour in
                    // place of the fan's last point.
                    self.add_fringe(cur, r);
                    self.gap_neighbor = cur;
                    if !self.next_already_linked {
                        let next_next = if pos + 2 == len {
                            NO_POINT
                        } else {
                            point_at(self, pos + 2)
                        };
                        self.connect_point(r, next, next_next, uv_cur, CENTER, uv_next);
                    } else {
                        self.next_already_linked = false;
                    }
                    let last = point_at(self, len - 1);
                    if let Some(side) = self.side_of(r, last) {
                        self.set_front_neighbor(r, side, self.gap_neighbor);
                    }
                }
                (false, false) => {
                    // Inside the fan: triangle with prev, and cur joins the front between
                    // prev and next.
                    self.add_fan_triangle(cur, prev);
                    self.add_fringe(cur, r);
                    if !self.next_already_linked {
                        let next_next = if pos + 2 == len {
                            NO_POINT
                        } else if gaps[order[pos + 1]] {
                            r
                        } else {
                            point_at(self, pos + 2)
                        };
                        self.connect_point(prev, next, next_next, uv_cur, uv_prev, uv_next);
                    } else {
                        self.next_already_linked = false;
                    }
                }
            }
        }

        // PCL's finishing up of R: its front has closed if both its front neighbours are one
        // point; the last triangle joins the fan's last two points; the fan's end points take
        // their new neighbours along the front.
        let [r_first, r_second] = self.front_of(r);
        if r_first == r_second {
            self.set(r, PointState::Completed);
        }
        if !gaps[order[len - 2]] {
            let (penultimate, last) = (point_at(self, len - 2), point_at(self, len - 1));
            self.add_fan_triangle(penultimate, last);
            self.add_fringe(penultimate, r);
            self.replace_front_neighbor(last, r, penultimate);
        }
        if !gaps[order[0]] {
            let (first, second) = (point_at(self, 0), point_at(self, 1));
            self.replace_front_neighbor(first, r, second);
        }
    }
}
