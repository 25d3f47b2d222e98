//! Starting a new part of the mesh at a free point (PCL's seed step of
//! `reconstructPolygons`): its first triangle.

use super::candidates::Stage;
use super::mesh_front::{MeshFront, Side};
use super::point_state::PointState;

impl MeshFront<'_> {
    /// Try to start a new part at free point `r`: a triangle with the first two of its visible
    /// free neighbours (in distance order) that are within the search radius of each other.
    /// `r` is marked `Skipped` first, so a seed that finds no triangle is not tried again.
    pub fn seed(&mut self, r: u32) {
        self.set(r, PointState::Skipped);
        self.load_neighbors(r, None);
        if self.nn.len() < 3 || !self.set_center(r) {
            return;
        }
        // PCL's distance threshold: mu times the distance to the nearest neighbour, capped by
        // the search radius.
        let max_sqr_dist = self.sqr_max_edge.min(self.sqr_mu * self.nn[1].sqr_dist);
        self.collect_candidates(max_sqr_dist, Stage::Seed);
        self.hide_behind_front_edges(Stage::Seed);
        // PCL's choice of the first two visible free neighbours: the nearest usable one, paired
        // with the nearest further one close enough to it; else the next nearest, and so on.
        let k = self.cand.len();
        let usable =
            |f: &Self, i: usize| f.cand[i].visible && f.st(f.cand[i].index).is_unconnected();
        for left in 1..k {
            if !usable(self, left) {
                continue;
            }
            for right in left + 1..k {
                if !usable(self, right) {
                    continue;
                }
                let (a, b) = (self.cand[left].index, self.cand[right].index);
                if self.sqr_dist(a, b) > self.sqr_max_edge {
                    continue;
                }
                self.start_part(r, a, b);
                return;
            }
        }
    }

    /// The seed triangle `r`, `a`, `b`: all three join the front, each with the other two as
    /// front neighbours, queued in PCL's order (`b`, `a`, `r`).
    fn start_part(&mut self, r: u32, a: u32, b: u32) {
        self.add_fringe(b, r);
        self.add_fringe(a, b);
        self.add_fringe(r, a);
        for (p, first, second) in [(r, a, b), (a, b, r), (b, r, a)] {
            self.set(p, PointState::Fringe);
            self.set_front_neighbor(p, Side::First, first);
            self.set_front_neighbor(p, Side::Second, second);
        }
        self.add_triangle(r, a, b);
        self.seeds += 1;
    }
}
