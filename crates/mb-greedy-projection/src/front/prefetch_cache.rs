//! Neighbour lists computed ahead of use, for runs without a neighbour table.

use crate::knn::Neighbor;

/// No slot / no point.
const EMPTY: u32 = u32::MAX;

/// The neighbour lists of upcoming fringe points, computed in parallel batches and taken (once)
/// when the front reaches each point. Slots are reused, so memory stays at one batch.
pub struct PrefetchCache {
    slot_of: Vec<u32>,
    lists: Vec<Vec<Neighbor>>,
    free_slots: Vec<u32>,
}

impl PrefetchCache {
    /// An empty cache for `n` points.
    pub fn new(n: usize) -> Self {
        Self {
            slot_of: vec![EMPTY; n],
            lists: Vec::new(),
            free_slots: Vec::new(),
        }
    }

    /// Is the list of `p` cached?
    pub fn has(&self, p: u32) -> bool {
        self.slot_of[p as usize] != EMPTY
    }

    /// Store the list of `p`.
    pub fn insert(&mut self, p: u32, list: Vec<Neighbor>) {
        let slot = match self.free_slots.pop() {
            Some(s) => {
                self.lists[s as usize] = list;
                s
            }
            None => {
                self.lists.push(list);
                (self.lists.len() - 1) as u32
            }
        };
        self.slot_of[p as usize] = slot;
    }

    /// Move the list of `p` into `out` (if cached) and free its slot.
    pub fn take(&mut self, p: u32, out: &mut Vec<Neighbor>) -> bool {
        let slot = self.slot_of[p as usize];
        if slot == EMPTY {
            return false;
        }
        self.slot_of[p as usize] = EMPTY;
        std::mem::swap(out, &mut self.lists[slot as usize]);
        self.lists[slot as usize].clear();
        self.free_slots.push(slot);
        true
    }
}
