//! The outer loop of greedy projection (PCL's `reconstructPolygons`): seed a part at the
//! first free point, grow it until the fringe queue is exhausted, repeat.

use super::mesh_front::MeshFront;
use super::point_state::PointState;

impl MeshFront<'_> {
    /// Triangulate every part of the cloud.
    pub fn run(&mut self) {
        let n = self.points.len();
        let mut next_free = 0usize;
        let mut queue_pos = 0usize;
        loop {
            // PCL: the lowest-index free point seeds the next part (points never become free
            // again, so the search resumes where it stopped).
            while next_free < n && self.state[next_free] != PointState::Free {
                next_free += 1;
            }
            if next_free == n {
                break;
            }
            self.seed(next_free as u32);
            // PCL: process the queued fringe points in order, skipping those no longer fringe.
            loop {
                while queue_pos < self.fringe_queue.len()
                    && self.st(self.fringe_queue[queue_pos]) != PointState::Fringe
                {
                    queue_pos += 1;
                }
                if queue_pos >= self.fringe_queue.len() {
                    break;
                }
                let r = self.fringe_queue[queue_pos];
                self.process_fringe_point(r, queue_pos);
                if self.st(r) == PointState::Fringe {
                    // Cannot happen by construction; never loop forever on it.
                    self.set(r, PointState::Boundary);
                }
            }
        }
    }
}
