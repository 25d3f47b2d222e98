//! Supplying the neighbour list of each point the front processes (PCL's `nearestKSearch` per
//! seed and fringe point): from the neighbour table, from the prefetch cache, or computed now.

use rayon::prelude::*;

use super::mesh_front::MeshFront;
use super::point_state::PointState;
use crate::knn::Neighbor;

impl MeshFront<'_> {
    /// Neighbours of `r` into `self.nn`, from the table or the cache, or computed now. Without a
    /// table, before computing, the lists of the next fringe points in the queue (from queue
    /// position `queue_pos`) are computed in one parallel batch, which is where extra threads
    /// pay off.
    pub fn load_neighbors(&mut self, r: u32, queue_pos: Option<usize>) {
        let mut nn = std::mem::take(&mut self.nn);
        let k = self.neighbors_per_point;
        if let Some(table) = self.table {
            if self.lookahead.is_none() {
                table.neighbors(self.index, r, k, &mut nn);
            } else if !table.try_neighbors(self.index, r, k, &mut nn) {
                // The helper has not got there (or is busy on that chunk): this one row now,
                // rather than waiting or filling the whole chunk (identical list).
                self.index
                    .knn_of_point_hinted(r, k, &mut nn, &mut self.knn_hint);
            }
            self.knn_queries += 1;
        } else if !self.prefetched.take(r, &mut nn) {
            if let Some(pos) = queue_pos {
                self.prefetch(pos);
            }
            if !self.prefetched.take(r, &mut nn) {
                self.index
                    .knn_of_point_hinted(r, k, &mut nn, &mut self.knn_hint);
                self.knn_queries += 1;
            }
        }
        self.nn = nn;
    }

    /// Compute, in parallel, the neighbour lists of the next `prefetch` fringe points of the
    /// queue from position `queue_pos` that are not cached yet.
    fn prefetch(&mut self, queue_pos: usize) {
        let want = self.cfg.prefetch.max(1);
        let mut batch: Vec<u32> = Vec::with_capacity(want);
        for &q in &self.fringe_queue[queue_pos..] {
            if batch.len() >= want {
                break;
            }
            if self.st(q) == PointState::Fringe && !self.prefetched.has(q) {
                batch.push(q);
            }
        }
        // Deduplicate without reordering (a point can be queued more than once).
        let mut seen = rustc_hash::FxHashSet::default();
        batch.retain(|q| seen.insert(*q));
        let index = self.index;
        let k = self.neighbors_per_point;
        let lists: Vec<Vec<Neighbor>> = batch
            .par_iter()
            .map_init(
                || (Vec::new(), f64::INFINITY),
                |(buf, hint): &mut (Vec<Neighbor>, f64), &q| {
                    index.knn_of_point_hinted(q, k, buf, hint);
                    buf.clone()
                },
            )
            .collect();
        self.knn_queries += lists.len();
        for (q, list) in batch.into_iter().zip(lists) {
            self.prefetched.insert(q, list);
        }
    }
}
