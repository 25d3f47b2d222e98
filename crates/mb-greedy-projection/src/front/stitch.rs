//! The stitching triangles of `connectPoint` that join a touched fan point's front to the
//! fan (PCL's `min_dist` cases 0–3 and, after joining `next`, the triangle to one of `next`'s
//! own front neighbours).

use super::mesh_front::{MeshFront, Side, NO_POINT};
use super::point_state::PointState;
use super::visibility::visible;

impl MeshFront<'_> {
    /// PCL cases 0 and 1: the triangle cur–`g`–`prev`, `g` being cur's front neighbour on
    /// `side`; `g` takes cur's place on prev's front (or r's, or becomes the gap neighbour when
    /// prev is the centre), prev takes cur's place on g's, and cur's front continues to `next`.
    pub fn stitch_to_prev(&mut self, prev: u32, next: u32, side: Side) {
        let cur = self.fan_point.index;
        let r = self.center;
        let g = self.front_neighbor(cur, side);
        self.add_triangle(cur, g, prev);
        if let Some(s) = self.side_of(prev, cur) {
            self.set_front_neighbor(prev, s, g);
        } else if let Some(s) = self.side_of(prev, r) {
            self.set_front_neighbor(prev, s, g);
        } else if prev == r {
            self.gap_neighbor = g;
        }
        if let Some(s) = self.side_of(g, cur) {
            self.set_front_neighbor(g, s, prev);
        }
        self.set_front_neighbor(cur, side, next);
    }

    /// PCL cases 2 and 3: the triangle cur–`g`–`next`, `g` being cur's front neighbour on
    /// `side`. An unconnected `next` joins the front between cur and `g`; a front `next`
    /// replaces r (or `next_next`, whose connection is then made, see
    /// [`MeshFront::next_already_linked`]) by `g`, or else gets a second triangle to whichever
    /// of its own front neighbours `g` can see. `g` closes if that leaves it surrounded.
    pub fn stitch_to_next(
        &mut self,
        prev: u32,
        next: u32,
        next_next: u32,
        side: Side,
        uv_cur: [f64; 2],
        uv_next: [f64; 2],
    ) {
        let cur = self.fan_point.index;
        let r = self.center;
        let g = self.front_neighbor(cur, side);
        self.add_triangle(cur, g, next);
        // The point that takes cur's place on g's front.
        let mut neighbor_update = next;
        if self.st(next).is_unconnected() {
            self.set(next, PointState::Fringe);
            self.set_front_neighbor(next, Side::First, cur);
            self.set_front_neighbor(next, Side::Second, g);
        } else if let Some(s) = self.side_of(next, r) {
            self.set_front_neighbor(next, s, g);
        } else if next == r {
            self.gap_neighbor = g;
            if next_next == g {
                self.next_already_linked = true;
            }
        } else if let Some(s) = self.side_of(next, next_next) {
            self.next_already_linked = true;
            self.set_front_neighbor(next, s, g);
        } else if let Some(h_side) = self.second_stitch_side(next, g, uv_cur, uv_next) {
            // PCL's `connect2ffn` / `connect2sfn`: the triangle next–g–h.
            let h = self.front_neighbor(next, h_side);
            self.add_triangle(next, g, h);
            neighbor_update = h;
            if self.is_front_neighbor_of(g, h) {
                self.set(h, PointState::Completed);
            } else if let Some(s) = self.side_of(h, next) {
                self.set_front_neighbor(h, s, g);
            }
            self.set_front_neighbor(next, h_side, cur);
        }
        if self.is_front_neighbor_of(neighbor_update, g) {
            self.set(g, PointState::Completed);
        } else if let Some(s) = self.side_of(g, cur) {
            self.set_front_neighbor(g, s, neighbor_update);
        }
        self.set_front_neighbor(cur, side, prev);
    }

    /// Which front neighbour `h` of `next` can `g` be joined to without crossing next's other
    /// front edge or the edge next–cur (the nearer one if both)? None if neither, or if next
    /// lacks a front neighbour.
    fn second_stitch_side(
        &self,
        next: u32,
        g: u32,
        uv_cur: [f64; 2],
        uv_next: [f64; 2],
    ) -> Option<Side> {
        let [n1, n2] = self.front_of(next);
        if n1 == NO_POINT || n2 == NO_POINT {
            return None;
        }
        let (u1, u2, ug) = (self.uv(n1), self.uv(n2), self.uv(g));
        let to_n1 = visible(u1, uv_next, uv_cur, ug) && visible(u1, uv_next, u2, ug);
        let to_n2 = visible(u2, uv_next, uv_cur, ug) && visible(u2, uv_next, u1, ug);
        if to_n1 && to_n2 {
            Some(if self.sqr_dist(g, n1) >= self.sqr_dist(g, n2) {
                Side::Second
            } else {
                Side::First
            })
        } else if to_n1 {
            Some(Side::First)
        } else if to_n2 {
            Some(Side::Second)
        } else {
            None
        }
    }
}
