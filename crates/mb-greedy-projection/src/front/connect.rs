//! Joining a fan point to the front (PCL's `connectPoint`).

use super::mesh_front::{MeshFront, Side, NO_POINT};
use super::point_state::PointState;
use super::visibility::visible;

/// Which extra triangle joins a touched fan point's front to its fan neighbours: one of its
/// front neighbours (by [`Side`]) with the fan's previous or next point (PCL's `min_dist`
/// cases 0–3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Stitch {
    Prev(Side),
    Next(Side),
}

impl MeshFront<'_> {
    /// Update the front around the fan point `self.fan_point` now connected to the fan's
    /// `prev` and `next` points (`next_next`: the fan point after `next`, or the centre after
    /// a gap, or [`NO_POINT`]; `uv_*`: tangent-plane coordinates).
    pub fn connect_point(
        &mut self,
        prev: u32,
        next: u32,
        next_next: u32,
        uv_cur: [f64; 2],
        uv_prev: [f64; 2],
        uv_next: [f64; 2],
    ) {
        let cur = self.fan_point.index;
        let r = self.center;
        // PCL: a new point takes the fan neighbours as its front neighbours.
        if self.fan_point.was_free {
            self.set_front_neighbor(cur, Side::First, prev);
            self.set_front_neighbor(cur, Side::Second, next);
            return;
        }
        // PCL: a front point adjacent to both fan neighbours is closed in; one adjacent to one
        // of them takes the other in its place.
        let (on_prev, on_next) = (
            self.fan_point.prev_is_neighbor,
            self.fan_point.next_is_neighbor,
        );
        if (on_prev[0] && on_next[1]) || (on_prev[1] && on_next[0]) {
            self.set(cur, PointState::Completed);
            return;
        }
        for side in Side::BOTH {
            let (s, o) = (side.index(), side.other().index());
            if on_prev[s] && !on_next[o] {
                self.set_front_neighbor(cur, side, next);
                return;
            }
            if on_next[s] && !on_prev[o] {
                self.set_front_neighbor(cur, side, prev);
                return;
            }
        }
        // The point is touched: on the front, but adjacent to neither fan neighbour.
        let [cur_first, cur_second] = self.front_of(cur);
        if cur_first == NO_POINT || cur_second == NO_POINT {
            return;
        }
        // PCL: a front neighbour of cur that is also a front neighbour of prev (or next)
        // closes a triangle cur–neighbour–prev (or next) at once.
        if prev != r {
            for side in Side::BOTH {
                let g = self.front_neighbor(cur, side);
                if self.is_front_neighbor_of(g, prev) {
                    self.add_triangle(cur, g, prev);
                    self.set(prev, PointState::Completed);
                    self.set(g, PointState::Completed);
                    self.set_front_neighbor(cur, side, next);
                    return;
                }
            }
        }
        if next != NO_POINT && self.st(next).is_connected() {
            for side in Side::BOTH {
                let g = self.front_neighbor(cur, side);
                if self.is_front_neighbor_of(g, next) {
                    self.add_triangle(cur, g, next);
                    let next_side = if self.front_neighbor(next, Side::First) == g {
                        Side::First
                    } else {
                        Side::Second
                    };
                    self.set_front_neighbor(next, next_side, cur);
                    self.set(g, PointState::Completed);
                    self.set_front_neighbor(cur, side, prev);
                    return;
                }
            }
        }
        // PCL: otherwise stitch one of cur's front neighbours to prev or next, whichever pair
        // can be joined without crossing the fan and is nearest.
        match self.choose_stitch(prev, next, uv_cur, uv_prev, uv_next) {
            Some(Stitch::Prev(side)) => self.stitch_to_prev(prev, next, side),
            Some(Stitch::Next(side)) => {
                self.stitch_to_next(prev, next, next_next, side, uv_cur, uv_next)
            }
            None => {}
        }
    }

    /// PCL's choice among the four stitches: those whose new edge crosses neither the fan's
    /// other edge nor cur's other front edge, and among several, the shortest.
    fn choose_stitch(
        &self,
        prev: u32,
        next: u32,
        uv_cur: [f64; 2],
        uv_prev: [f64; 2],
        uv_next: [f64; 2],
    ) -> Option<Stitch> {
        use Side::{First, Second};
        let cur = self.fan_point.index;
        let [c1, c2] = self.front_of(cur);
        let (uf1, uf2) = (self.uv(c1), self.uv(c2));
        let prev_f1 = visible(uv_prev, uv_next, uv_cur, uf1) && visible(uv_prev, uf2, uv_cur, uf1);
        let prev_f2 = visible(uv_prev, uv_next, uv_cur, uf2) && visible(uv_prev, uf1, uv_cur, uf2);
        let next_f1 = visible(uv_next, uv_prev, uv_cur, uf1) && visible(uv_next, uf2, uv_cur, uf1);
        let next_f2 = visible(uv_next, uv_prev, uv_cur, uf2) && visible(uv_next, uf1, uv_cur, uf2);
        let d = |a: u32, b: u32| self.sqr_dist(a, b);
        let nearer = |a: (f64, Stitch), b: (f64, Stitch)| if a.0 < b.0 { a.1 } else { b.1 };
        let (p1, p2) = (Stitch::Prev(First), Stitch::Prev(Second));
        let (n1, n2) = (Stitch::Next(First), Stitch::Next(Second));
        if prev_f1 && prev_f2 && next_f1 && next_f2 {
            // All four possible: the nearest pair; on a tie the later option wins.
            let options = [
                (d(c1, prev), p1),
                (d(c2, prev), p2),
                (d(c1, next), n1),
                (d(c2, next), n2),
            ];
            let mut best = options[0];
            for &o in &options[1..] {
                if o.0 <= best.0 {
                    best = o;
                }
            }
            return Some(best.1);
        }
        // The clear cases: prev with one neighbour, next with the other.
        if prev_f1 && next_f2 {
            return Some(nearer((d(c1, prev), p1), (d(c2, next), n2)));
        }
        if prev_f2 && next_f1 {
            return Some(nearer((d(c2, prev), p2), (d(c1, next), n1)));
        }
        // Exactly one is possible.
        match (prev_f1, prev_f2, next_f1, next_f2) {
            (true, false, false, false) => return Some(p1),
            (false, true, false, false) => return Some(p2),
            (false, false, true, false) => return Some(n1),
            (false, false, false, true) => return Some(n2),
            _ => {}
        }
        // Two possible that share an end: the nearer.
        if prev_f1 {
            if prev_f2 {
                Some(nearer((d(c2, prev), p2), (d(c1, prev), p1)))
            } else if next_f1 {
                Some(nearer((d(c1, next), n1), (d(c1, prev), p1)))
            } else {
                None
            }
        } else if next_f2 {
            if prev_f2 {
                Some(nearer((d(c2, prev), p2), (d(c2, next), n2)))
            } else if next_f1 {
                Some(nearer((d(c1, next), n1), (d(c2, next), n2)))
            } else {
                None
            }
        } else {
            None
        }
    }
}
