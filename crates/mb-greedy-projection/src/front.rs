//! The greedy front: point states, projection, visibility pruning and angle-sorted fans.
//!
//! This follows the algorithm of Marton, Rusu & Beetz (ICRA 2009) as PCL 1.13's
//! `GreedyProjectionTriangulation` runs it, decision for decision, so that the same cloud and
//! parameters give (nearly) the same mesh:
//!
//! * every point starts `Free`; a seed (the lowest-index free point) gets a first triangle with
//!   its two nearest visible free neighbours; its corners become `Fringe` and join a FIFO queue;
//! * each fringe point `R` in queue order takes its `maximum_nearest_neighbors` nearest
//!   neighbours, keeps those within `min(search_radius, mu · d_nn)` whose normal is within
//!   `maximum_surface_angle` of its own, projects them onto its tangent plane, hides those behind
//!   front edges (and fringe points whose own fan faces away from `R`), sorts the rest by angle
//!   and fans triangles between consecutive ones on the free side of its two front neighbours,
//!   leaving a gap where the angle reaches `maximum_angle` or an edge would exceed the radius,
//!   skipping points that would make a triangle thinner than `minimum_angle` where that leaves
//!   no point uncovered, and stitching to front points it touches;
//! * `R` ends `Completed` (closed fan) or `Boundary` (a gap remains); every point is a vertex.
//!
//! Differences from PCL, all deliberate: the seed's visibility test checks every nearby front
//! edge (PCL 1.13's seed loop stops after the first); the "already connected" flag is reset for
//! each fan (PCL carries it over to the next fringe point, which can leave a point without
//! front neighbours); front points without front neighbours are treated as boundary instead of
//! being dereferenced; and every triangle passes the [`crate::builder::TriangleSink`] guard.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, Sender};

use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use crate::builder::{Rejections, TriangleSink};
use crate::knn::{Neighbor, NeighborIndex, NeighborTable};
use crate::normals::unit_orthogonal;

const NONE: u32 = u32::MAX;

/// Point states (ordered as PCL's: `NONE < FREE < FRINGE < BOUNDARY < COMPLETED`).
pub mod state {
    /// Not triangulated and never will be (no normal, or a seed that found no triangle).
    pub const NONE: u8 = 0;
    /// Not reached yet.
    pub const FREE: u8 = 1;
    /// On the front, waiting to be processed.
    pub const FRINGE: u8 = 2;
    /// Processed, but its fan has a gap: on the mesh boundary.
    pub const BOUNDARY: u8 = 3;
    /// Processed, fan closed: interior.
    pub const COMPLETED: u8 = 4;
}
use state::{BOUNDARY, COMPLETED, FREE, FRINGE};

/// Tuning of the front, with PCL's meanings (angles in radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontConfig {
    /// Maximum edge length (PCL `search_radius`), m.
    pub search_radius: f64,
    /// Multiplier of the nearest-neighbour distance (PCL `mu`).
    pub mu: f64,
    /// Neighbours considered per point (PCL `nnn`).
    pub max_nearest_neighbors: usize,
    /// Maximum angle between the normals of connected points (PCL `eps_angle`), rad.
    pub max_surface_angle: f64,
    /// Preferred minimum angle of a fan triangle at the fringe point, rad.
    pub min_angle: f64,
    /// Maximum angle of a fan triangle at the fringe point, rad.
    pub max_angle: f64,
    /// Normals consistently oriented (if false, normals at more than 90° count as flipped).
    pub normal_consistency: bool,
    /// Fringe points whose neighbour lists are computed together (in parallel) ahead of use
    /// (only without a precomputed [`NeighborTable`]).
    pub prefetch: usize,
}

/// What the front produced.
#[derive(Debug, Clone, Default)]
pub struct FrontResult {
    /// Triangles (indices into the input points), counter-clockwise around the normals.
    pub triangles: Vec<[u32; 3]>,
    /// Per triangle, the fringe point whose fan made it, `u32::MAX` for seed and stitching
    /// triangles (see [`crate::builder::TriangleSink::apex`]).
    pub apex: Vec<u32>,
    /// Final state of every point (see [`state`]).
    pub states: Vec<u8>,
    /// Number of seeds that started a new part (PCL `nr_parts`).
    pub seeds: usize,
    /// Fringe points whose front neighbours lay beyond the k-th neighbour (set to boundary).
    pub fringe_out_of_range: usize,
    /// Fan points that were already on the front without being adjacent (PCL `nr_touched`).
    pub touched: usize,
    /// Triangles refused by the guard.
    pub rejected: Rejections,
    /// Neighbour queries run.
    pub knn_queries: usize,
}

#[derive(Debug, Clone, Copy)]
struct Cand {
    angle: f64,
    index: u32,
    nn_index: usize,
    visible: bool,
    uv: [f64; 2],
}

/// The angle of a candidate in the tangent plane (`atan2(v, u)`), computed here when it was
/// left unset (`NaN`: candidates hidden before sorting).
fn angle_of(c: &Cand) -> f64 {
    if c.angle.is_nan() {
        c.uv[1].atan2(c.uv[0])
    } else {
        c.angle
    }
}

#[derive(Debug, Clone, Copy)]
struct FrontEdge {
    nn_index: usize,
    first: [f64; 2],
    second: [f64; 2],
}

/// Is `x` visible from `r` past the segment `s1`–`s2`, i.e. do the open segments `r`–`x` and
/// `s1`–`s2` not cross? Touching at an end point counts as visible; overlapping collinear
/// segments count as hidden.
pub fn visible(x: [f64; 2], s1: [f64; 2], s2: [f64; 2], r: [f64; 2]) -> bool {
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    let d1 = orient(s1, s2, r);
    let d2 = orient(s1, s2, x);
    let d3 = orient(r, x, s1);
    let d4 = orient(r, x, s2);
    if d1 == 0.0 && d2 == 0.0 {
        // Collinear: hidden if the open intervals overlap.
        let axis = if (x[0] - r[0]).abs() >= (x[1] - r[1]).abs() {
            0
        } else {
            1
        };
        let (a0, a1) = (r[axis].min(x[axis]), r[axis].max(x[axis]));
        let (b0, b1) = (s1[axis].min(s2[axis]), s1[axis].max(s2[axis]));
        return !(a0 < b1 && b0 < a1);
    }
    !((d1 * d2 < 0.0) && (d3 * d4 < 0.0))
}

/// Neighbour lists computed ahead of use, in parallel batches.
struct NeighborCache {
    slot_of: Vec<u32>,
    lists: Vec<Vec<Neighbor>>,
    free_slots: Vec<u32>,
}

impl NeighborCache {
    fn new(n: usize) -> Self {
        Self {
            slot_of: vec![NONE; n],
            lists: Vec::new(),
            free_slots: Vec::new(),
        }
    }

    fn has(&self, p: u32) -> bool {
        self.slot_of[p as usize] != NONE
    }

    fn insert(&mut self, p: u32, list: Vec<Neighbor>) {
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
    fn take(&mut self, p: u32, out: &mut Vec<Neighbor>) -> bool {
        let slot = self.slot_of[p as usize];
        if slot == NONE {
            return false;
        }
        self.slot_of[p as usize] = NONE;
        std::mem::swap(out, &mut self.lists[slot as usize]);
        self.lists[slot as usize].clear();
        self.free_slots.push(slot);
        true
    }
}

struct Front<'a> {
    pts: &'a [Point3<f64>],
    nrm: &'a [Vector3<f64>],
    index: &'a NeighborIndex,
    table: Option<&'a NeighborTable>,
    cfg: FrontConfig,
    sqr_mu: f64,
    /// `cos(max_surface_angle)`, for the fast path of the surface test.
    cos_max_surface: f64,
    sqr_max_edge: f64,
    nnn: usize,
    state: Vec<u8>,
    fn1: Vec<u32>,
    fn2: Vec<u32>,
    source: Vec<u32>,
    queue: Vec<u32>,
    sink: TriangleSink<'a>,
    cache: NeighborCache,
    // Current fringe point and its tangent frame.
    r: u32,
    origin: Point3<f64>,
    u: Vector3<f64>,
    v: Vector3<f64>,
    // Fan bookkeeping (PCL's member flags).
    already_connected: bool,
    cur: u32,
    cur_free: bool,
    prev_is_f1: bool,
    prev_is_f2: bool,
    next_is_f1: bool,
    next_is_f2: bool,
    new2boundary: u32,
    // Buffers.
    nn: Vec<Neighbor>,
    cand: Vec<Cand>,
    edges: Vec<FrontEdge>,
    // Counters.
    seeds: usize,
    out_of_range: usize,
    touched: usize,
    knn_queries: usize,
    hint: f64,
    /// Where to send the table chunks the front will need soon (overlapped runs).
    lookahead: Option<Sender<u32>>,
    /// Per table chunk: already sent.
    requested: Vec<bool>,
}

/// Triangulate `points_in_world` with the given unit normals (`None`: the point is skipped).
pub fn triangulate(
    points_in_world: &[Point3<f64>],
    normals: &[Option<Vector3<f64>>],
    index: &NeighborIndex,
    cfg: &FrontConfig,
) -> FrontResult {
    triangulate_with_table(points_in_world, normals, index, None, cfg)
}

/// As [`triangulate`], reading neighbour lists from a precomputed table when given (identical
/// result; the sequential front then runs no tree query). A table with rows shorter than
/// `max_nearest_neighbors` (capped at the point count) is ignored.
pub fn triangulate_with_table(
    points_in_world: &[Point3<f64>],
    normals: &[Option<Vector3<f64>>],
    index: &NeighborIndex,
    table: Option<&NeighborTable>,
    cfg: &FrontConfig,
) -> FrontResult {
    run_front(points_in_world, normals, index, table, cfg, None)
}

/// As [`triangulate_with_table`] with a table that may still be partly empty
/// ([`NeighborTable::lazy`]): while the (sequential) front runs, a second task of the current
/// rayon pool fills the chunks holding the neighbour lists of newly queued fringe points (the
/// newest first), so that they are ready when the front gets there, and any other empty chunk
/// when it has no request; lists it has not got to yet the front computes itself, a row at a
/// time. Identical result; with a one-thread pool it is simply
/// [`triangulate_with_table`].
pub fn triangulate_overlapped(
    points_in_world: &[Point3<f64>],
    normals: &[Option<Vector3<f64>>],
    index: &NeighborIndex,
    table: &NeighborTable,
    cfg: &FrontConfig,
) -> FrontResult {
    if rayon::current_num_threads() < 2 {
        return triangulate_with_table(points_in_world, normals, index, Some(table), cfg);
    }
    let (tx, rx) = channel::<u32>();
    let done = &AtomicBool::new(false);
    let (res, ()) = rayon::join(
        || {
            let res = run_front(points_in_world, normals, index, Some(table), cfg, Some(tx));
            done.store(true, Ordering::Relaxed);
            res
        },
        move || {
            // Newest request first: the front reaches it last, so the two rarely meet on one
            // chunk (rows the front needs before they are ready it computes itself). Without
            // requests, the chunks still empty in row order. Ends when the front has finished
            // or every chunk is filled.
            let mut stack: Vec<u32> = Vec::new();
            let mut sweep = 0;
            while !done.load(Ordering::Relaxed) {
                stack.extend(rx.try_iter());
                if let Some(c) = stack.pop() {
                    table.ensure_chunk(index, c as usize);
                    continue;
                }
                while sweep < table.chunk_count() && table.is_filled(sweep) {
                    sweep += 1;
                }
                if sweep == table.chunk_count() {
                    break;
                }
                table.ensure_chunk(index, sweep);
            }
        },
    );
    res
}

fn run_front(
    points_in_world: &[Point3<f64>],
    normals: &[Option<Vector3<f64>>],
    index: &NeighborIndex,
    table: Option<&NeighborTable>,
    cfg: &FrontConfig,
    lookahead: Option<Sender<u32>>,
) -> FrontResult {
    let n = points_in_world.len();
    let nrm: Vec<Vector3<f64>> = normals
        .iter()
        .map(|n| n.unwrap_or_else(Vector3::zeros))
        .collect();
    let mut st = vec![FREE; n];
    for (s, n) in st.iter_mut().zip(normals) {
        if n.is_none() {
            *s = state::NONE;
        }
    }
    let nnn = cfg.max_nearest_neighbors.min(n);
    let table = table.filter(|t| t.k() >= nnn);
    let mut f = Front {
        pts: points_in_world,
        nrm: &nrm,
        index,
        table,
        cfg: *cfg,
        sqr_mu: cfg.mu * cfg.mu,
        cos_max_surface: cfg.max_surface_angle.clamp(0.0, std::f64::consts::PI).cos(),
        sqr_max_edge: cfg.search_radius * cfg.search_radius,
        nnn,
        state: st,
        fn1: vec![NONE; n],
        fn2: vec![NONE; n],
        source: vec![NONE; n],
        queue: Vec::new(),
        sink: TriangleSink::new(points_in_world, &nrm, cfg.search_radius),
        cache: NeighborCache::new(n),
        r: 0,
        origin: Point3::origin(),
        u: Vector3::x(),
        v: Vector3::y(),
        already_connected: false,
        cur: NONE,
        cur_free: false,
        prev_is_f1: false,
        prev_is_f2: false,
        next_is_f1: false,
        next_is_f2: false,
        new2boundary: NONE,
        nn: Vec::new(),
        cand: Vec::new(),
        edges: Vec::new(),
        seeds: 0,
        out_of_range: 0,
        touched: 0,
        knn_queries: 0,
        hint: f64::INFINITY,
        requested: match (&lookahead, table) {
            (Some(_), Some(t)) => vec![false; t.chunk_count()],
            _ => Vec::new(),
        },
        lookahead,
    };
    if nnn >= 3 {
        f.run();
    }
    let Front {
        state,
        sink,
        seeds,
        out_of_range,
        touched,
        knn_queries,
        ..
    } = f;
    let (triangles, apex, rejected) = sink.finish();
    FrontResult {
        triangles,
        apex,
        states: state,
        seeds,
        fringe_out_of_range: out_of_range,
        touched,
        rejected,
        knn_queries,
    }
}

impl<'a> Front<'a> {
    fn run(&mut self) {
        let n = self.pts.len();
        let mut next_free = 0usize;
        let mut fq = 0usize;
        loop {
            while next_free < n && self.state[next_free] != FREE {
                next_free += 1;
            }
            if next_free == n {
                break;
            }
            self.seed(next_free as u32);
            loop {
                while fq < self.queue.len() && self.state[self.queue[fq] as usize] != FRINGE {
                    fq += 1;
                }
                if fq >= self.queue.len() {
                    break;
                }
                let r = self.queue[fq];
                self.advance(r, fq);
                if self.state[r as usize] == FRINGE {
                    // Cannot happen by construction; never loop forever on it.
                    self.state[r as usize] = BOUNDARY;
                }
            }
        }
    }

    fn p(&self, i: u32) -> Point3<f64> {
        self.pts[i as usize]
    }

    fn sqr_dist(&self, a: u32, b: u32) -> f64 {
        (self.p(a) - self.p(b)).norm_squared()
    }

    fn st(&self, i: u32) -> u8 {
        self.state[i as usize]
    }

    fn set(&mut self, i: u32, s: u8) {
        self.state[i as usize] = s;
    }

    fn uv(&self, i: u32) -> [f64; 2] {
        let d = self.p(i) - self.origin;
        [d.dot(&self.u), d.dot(&self.v)]
    }

    fn add_fringe(&mut self, v: u32, s: u32) {
        self.source[v as usize] = s;
        self.queue.push(v);
        if let (Some(tx), Some(table)) = (&self.lookahead, self.table) {
            // Ask the helper thread for the chunk of this point's neighbour list now: the
            // queue ahead of it will take a while to reach it.
            let c = table.chunk_of(v);
            if !self.requested[c] {
                self.requested[c] = true;
                // A helper that has stopped listening only means the front fills it itself.
                let _ = tx.send(c as u32);
            }
        }
    }

    /// A triangle without an apex bound (seed, stitching).
    fn add_triangle(&mut self, a: u32, b: u32, c: u32) {
        self.sink.add(a, b, c, NONE);
    }

    /// A fan triangle of the current fringe point `self.r` (its third corner).
    fn add_fan_triangle(&mut self, a: u32, b: u32) {
        self.sink.add(a, b, self.r, self.r);
    }

    /// Neighbours of `r` into `self.nn`, from the cache or computed now. Before computing, the
    /// lists of the next fringe points in the queue (from `fq`) are computed in one parallel
    /// batch, which is where extra threads pay off.
    fn load_neighbors(&mut self, r: u32, fq: Option<usize>) {
        let mut nn = std::mem::take(&mut self.nn);
        if let Some(table) = self.table {
            if self.lookahead.is_none() {
                table.neighbors(self.index, r, self.nnn, &mut nn);
            } else if !table.try_neighbors(self.index, r, self.nnn, &mut nn) {
                // The helper has not got there (or is busy on that chunk): this one row now,
                // rather than waiting or filling the whole chunk (identical list).
                self.index
                    .knn_of_point_hinted(r, self.nnn, &mut nn, &mut self.hint);
            }
            self.knn_queries += 1;
        } else if !self.cache.take(r, &mut nn) {
            if let Some(fq) = fq {
                self.prefetch(fq);
            }
            if !self.cache.take(r, &mut nn) {
                self.index
                    .knn_of_point_hinted(r, self.nnn, &mut nn, &mut self.hint);
                self.knn_queries += 1;
            }
        }
        self.nn = nn;
    }

    fn prefetch(&mut self, fq: usize) {
        let want = self.cfg.prefetch.max(1);
        let mut batch: Vec<u32> = Vec::with_capacity(want);
        for &q in &self.queue[fq..] {
            if batch.len() >= want {
                break;
            }
            if self.state[q as usize] == FRINGE && !self.cache.has(q) {
                batch.push(q);
            }
        }
        // Deduplicate without reordering (a point can be queued more than once).
        let mut seen = rustc_hash::FxHashSet::default();
        batch.retain(|q| seen.insert(*q));
        let index = self.index;
        let k = self.nnn;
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
            self.cache.insert(q, list);
        }
    }

    /// Set the tangent frame of `r` (PCL's: `v = unitOrthogonal(n)`, `u = n × v`).
    fn set_frame(&mut self, r: u32) -> bool {
        let n = self.nrm[r as usize];
        let Some(v) = unit_orthogonal(&n) else {
            return false;
        };
        self.r = r;
        self.origin = self.p(r);
        self.v = v;
        self.u = n.cross(&v);
        true
    }

    /// Try to start a new part at free point `r`.
    fn seed(&mut self, r: u32) {
        self.set(r, state::NONE);
        self.load_neighbors(r, None);
        if self.nn.len() < 3 || !self.set_frame(r) {
            return;
        }
        let thr = self.sqr_max_edge.min(self.sqr_mu * self.nn[1].sqr_dist);
        self.collect_candidates(thr, false);
        // Hide candidates behind nearby front edges.
        for i in 1..self.cand.len() {
            if !self.cand[i].visible {
                continue;
            }
            let x = self.cand[i].uv;
            let xi = self.cand[i].index;
            let mut vis = true;
            for e in &self.edges {
                let ei = self.nn[e.nn_index].index;
                let from = self.cand[e.nn_index].uv;
                if self.fn1[ei as usize] != xi && !visible(x, from, e.first, [0.0, 0.0]) {
                    vis = false;
                    break;
                }
                if self.fn2[ei as usize] != xi && !visible(x, from, e.second, [0.0, 0.0]) {
                    vis = false;
                    break;
                }
            }
            self.cand[i].visible = vis;
        }
        // First two visible free neighbours (in distance order) close enough to each other.
        let k = self.cand.len();
        let usable = |f: &Self, i: usize| f.cand[i].visible && f.st(f.cand[i].index) <= FREE;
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
                self.add_fringe(b, r);
                self.add_fringe(a, b);
                self.add_fringe(r, a);
                self.set(r, FRINGE);
                self.set(a, FRINGE);
                self.set(b, FRINGE);
                self.fn1[r as usize] = a;
                self.fn2[r as usize] = b;
                self.fn1[a as usize] = b;
                self.fn2[a as usize] = r;
                self.fn1[b as usize] = r;
                self.fn2[b as usize] = a;
                self.add_triangle(r, a, b);
                self.seeds += 1;
                return;
            }
        }
    }

    /// Project the neighbours of `self.r` (in `self.nn`) into `self.cand` and collect the front
    /// edges of nearby fringe/boundary points. With `surface_test`, neighbours whose normal
    /// deviates too much are hidden and fringe points facing away are pruned.
    fn collect_candidates(&mut self, thr: f64, surface_test: bool) {
        let r = self.r;
        let (f1r, f2r) = (self.fn1[r as usize], self.fn2[r as usize]);
        let nr = self.nrm[r as usize];
        self.cand.clear();
        self.edges.clear();
        self.cand.push(Cand {
            angle: 0.0,
            index: r,
            nn_index: 0,
            visible: false,
            uv: [0.0, 0.0],
        });
        for i in 1..self.nn.len() {
            let Neighbor { index: q, sqr_dist } = self.nn[i];
            let uv = self.uv(q);
            let s = self.st(q);
            let mut vis = !(s == COMPLETED || s == BOUNDARY || s == state::NONE || sqr_dist > thr);
            let mut same_side = true;
            let on_front = s == FRINGE || s == BOUNDARY;
            if surface_test {
                if q == f1r || q == f2r {
                    vis = true;
                }
                // The test only matters for a point that is visible so far or on the front.
                if vis || on_front {
                    let cos = nr.dot(&self.nrm[q as usize]).clamp(-1.0, 1.0);
                    if self.across_surface(cos) {
                        vis = false;
                        same_side = false;
                    }
                }
            }
            let (qf1, qf2) = if on_front {
                (self.fn1[q as usize], self.fn2[q as usize])
            } else {
                (NONE, NONE)
            };
            if same_side && on_front && qf1 != NONE && qf2 != NONE {
                let e = FrontEdge {
                    nn_index: i,
                    first: self.uv(qf1),
                    second: self.uv(qf2),
                };
                self.edges.push(e);
                if vis && surface_test && s == FRINGE && q != f1r && q != f2r {
                    // Hide fringe points whose free side faces away from r.
                    let angle = uv[1].atan2(uv[0]);
                    let a1 = (e.first[1] - uv[1]).atan2(e.first[0] - uv[0]);
                    let a2 = (e.second[1] - uv[1]).atan2(e.second[0] - uv[0]);
                    let (amin, amax) = if a1 < a2 { (a1, a2) } else { (a2, a1) };
                    let mut ar = angle + std::f64::consts::PI;
                    if ar >= std::f64::consts::PI {
                        ar -= 2.0 * std::f64::consts::PI;
                    }
                    let inside = |a: f64| amin < a && a < amax;
                    let src = self.source[q as usize];
                    let hidden = if src == qf1 || src == qf2 {
                        if amax - amin < std::f64::consts::PI {
                            inside(ar)
                        } else {
                            ar < amin || amax < ar
                        }
                    } else if src == NONE {
                        false
                    } else {
                        let us = self.uv(src);
                        let a_s = (us[1] - uv[1]).atan2(us[0] - uv[0]);
                        if inside(a_s) {
                            inside(ar)
                        } else {
                            ar < amin || amax < ar
                        }
                    };
                    if hidden {
                        vis = false;
                    }
                }
            }
            self.cand.push(Cand {
                // Set for the visible ones once visibility is final (see `advance`).
                angle: f64::NAN,
                index: q,
                nn_index: i,
                visible: vis,
                uv,
            });
        }
    }

    /// Do two normals with this cosine lie more than `max_surface_angle` apart (PCL's test on
    /// `acos`, mirrored at 90° without `normal_consistency`)? Decided on the cosine unless it
    /// lies within 1e-9 of the threshold's, where the exact `acos` comparison is kept, so the
    /// answer is always the one of the `acos` test.
    fn across_surface(&self, cos: f64) -> bool {
        const BAND: f64 = 1e-9;
        let c = if self.cfg.normal_consistency {
            cos
        } else {
            cos.abs()
        };
        if c < self.cos_max_surface - BAND {
            return true;
        }
        if c > self.cos_max_surface + BAND {
            return false;
        }
        let mut a = cos.acos();
        if !self.cfg.normal_consistency && a > std::f64::consts::FRAC_PI_2 {
            a = std::f64::consts::PI - a;
        }
        a > self.cfg.max_surface_angle
    }

    /// Process fringe point `r` (queue position `fq`).
    fn advance(&mut self, r: u32, fq: usize) {
        let ru = r as usize;
        if self.fn1[ru] == self.fn2[ru] {
            self.set(r, COMPLETED);
            return;
        }
        if self.fn1[ru] == NONE || self.fn2[ru] == NONE {
            self.set(r, BOUNDARY);
            return;
        }
        self.load_neighbors(r, Some(fq));
        let k = self.nn.len();
        if k < 3 || !self.set_frame(r) {
            self.set(r, BOUNDARY);
            return;
        }
        let (f1, f2) = (self.fn1[ru], self.fn2[ru]);
        let max_fn = self.sqr_dist(r, f1).max(self.sqr_dist(r, f2));
        if max_fn > self.nn[k - 1].sqr_dist {
            self.out_of_range += 1;
            self.set(r, BOUNDARY);
            return;
        }
        let thr = self.sqr_max_edge.min(self.sqr_mu * self.nn[1].sqr_dist);
        self.collect_candidates(thr, true);

        // Hide candidates behind front edges.
        for i in 1..k {
            let c = self.cand[i];
            if !c.visible || c.index == f1 || c.index == f2 {
                continue;
            }
            let mut vis = true;
            for e in &self.edges {
                if e.nn_index == i {
                    continue;
                }
                let ei = self.nn[e.nn_index].index as usize;
                let from = self.cand[e.nn_index].uv;
                let ef = self.fn1[ei];
                if ef != c.index && ef != r && !visible(c.uv, from, e.first, [0.0, 0.0]) {
                    vis = false;
                    break;
                }
                let es = self.fn2[ei];
                if es != c.index && es != r && !visible(c.uv, from, e.second, [0.0, 0.0]) {
                    vis = false;
                    break;
                }
            }
            self.cand[i].visible = vis;
        }

        // Visible first, then by angle (ties by neighbour rank, for determinism). Only the
        // visible ones need their angle and their order: the rest is read by index (and its
        // angles on demand, `angle_of`), unless fewer than two are visible (`two_visible`
        // reads the first two entries), where all are sorted as one list.
        let mut n_vis = 0;
        for i in 0..k {
            if self.cand[i].visible {
                let uv = self.cand[i].uv;
                self.cand[i].angle = uv[1].atan2(uv[0]);
                self.cand.swap(i, n_vis);
                n_vis += 1;
            }
        }
        let by_angle = |a: &Cand, b: &Cand| {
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

        if !self.cand[2].visible {
            self.two_visible(r);
            return;
        }

        // Positions of the two front neighbours in the sorted list.
        let Some(start) = self
            .cand
            .iter()
            .position(|c| c.index == f1 || c.index == f2)
        else {
            self.set(r, BOUNDARY);
            return;
        };
        let other = if self.cand[start].index == f1 { f2 } else { f1 };
        let Some(end) = self.cand[start + 1..]
            .iter()
            .position(|c| c.index == other)
            .map(|p| p + start + 1)
        else {
            self.set(r, BOUNDARY);
            return;
        };
        if !self.cand[start].visible || !self.cand[end].visible {
            self.set(r, BOUNDARY);
            return;
        }
        let mut last_visible = end;
        while last_visible + 1 < k && self.cand[last_visible + 1].visible {
            last_visible += 1;
        }
        let (start, end) = if self.need_invert(r, start, end, last_visible) {
            (end, start)
        } else {
            (start, end)
        };
        self.fan(r, start, end, last_visible);
    }

    /// Only the two front neighbours are visible: close the ear or give up.
    fn two_visible(&mut self, r: u32) {
        let ru = r as usize;
        let (a0, a1) = (self.cand[0], self.cand[1]);
        let (f1, f2) = (self.fn1[ru], self.fn2[ru]);
        let pair = (a0.index == f1 && a1.index == f2) || (a0.index == f2 && a1.index == f1);
        let src = self.source[ru];
        if !pair || src == a0.index || src == a1.index || self.sqr_dist(f1, f2) > self.sqr_max_edge
        {
            self.set(r, BOUNDARY);
            return;
        }
        let dif = a1.angle - a0.angle;
        let close = if src == NONE {
            dif < self.cfg.max_angle
        } else {
            let us = self.uv(src);
            let a_s = us[1].atan2(us[0]);
            if a0.angle < a_s && a_s < a1.angle {
                dif >= 2.0 * std::f64::consts::PI - self.cfg.max_angle
            } else {
                dif < self.cfg.max_angle
            }
        };
        if !close {
            self.set(r, BOUNDARY);
            return;
        }
        self.set(r, COMPLETED);
        self.add_fan_triangle(a0.index, a1.index);
        for (a, b) in [(a0.index, a1.index), (a1.index, a0.index)] {
            self.replace_front_neighbor(a, r, b);
        }
    }

    /// `a` had `old` as a front neighbour and now has `new` instead; if `new` already was its
    /// other neighbour, `a`'s fan is closed.
    fn replace_front_neighbor(&mut self, a: u32, old: u32, new: u32) {
        let au = a as usize;
        if self.fn1[au] == old {
            if self.fn2[au] == new {
                self.set(a, COMPLETED);
            } else {
                self.fn1[au] = new;
            }
        } else if self.fn2[au] == old {
            if self.fn1[au] == new {
                self.set(a, COMPLETED);
            } else {
                self.fn2[au] = new;
            }
        }
    }

    /// Decide on which side of the front neighbours (sorted positions `start`, `end`) the free
    /// region of `r` lies; true means it wraps around from `end` through the largest angles.
    fn need_invert(&self, r: u32, start: usize, end: usize, last_visible: usize) -> bool {
        let ru = r as usize;
        let c = &self.cand;
        let k = c.len();
        let src = self.source[ru];
        let span_lt_pi = c[end].angle - c[start].angle < std::f64::consts::PI;
        if src == self.fn1[ru] || src == self.fn2[ru] {
            return span_lt_pi;
        }
        if let Some(sp) = (src != NONE)
            .then(|| c.iter().position(|x| x.index == src))
            .flatten()
        {
            let a_sp = angle_of(&c[sp]);
            return c[start].angle < a_sp && a_sp < c[end].angle;
        }
        // The source is out of sight: use a visible free neighbour, or the nearest
        // completed/boundary one.
        let mut vis_free = None;
        let mut nn_cb = None;
        for (i, (near, cand)) in self.nn.iter().zip(c.iter()).enumerate().take(k).skip(1) {
            let s = self.st(near.index);
            if (s == COMPLETED || s == BOUNDARY) && nn_cb.is_none() {
                nn_cb = Some(i);
                if vis_free.is_some() {
                    break;
                }
            }
            if self.st(cand.index) <= FREE && i <= last_visible {
                vis_free = Some(i);
                if nn_cb.is_some() {
                    break;
                }
            }
        }
        if let Some(vf) = vis_free {
            return vf < start || vf > end;
        }
        let Some(nn_cb) = nn_cb else {
            return start + 1 == end;
        };
        let target = self.nn[nn_cb].index;
        let Some(ncb) = c.iter().position(|x| x.index == target) else {
            return false;
        };
        if ncb == start || ncb == end {
            let (mut inside, mut outside) = (false, false);
            for (i, x) in c.iter().enumerate() {
                let s = self.st(x.index);
                if (s == COMPLETED || s == BOUNDARY) && i != start && i != end {
                    let a_x = angle_of(x);
                    if c[start].angle <= a_x && a_x <= c[end].angle {
                        inside = true;
                        if outside {
                            break;
                        }
                    } else {
                        outside = true;
                        if inside {
                            break;
                        }
                    }
                }
            }
            if inside && !outside {
                true
            } else if !inside && outside {
                false
            } else {
                span_lt_pi
            }
        } else {
            let a_ncb = angle_of(&c[ncb]);
            a_ncb > c[start].angle && a_ncb < c[end].angle
        }
    }

    /// Build and emit the fan of `r` from sorted position `start` to `end`.
    fn fan(&mut self, r: u32, start: usize, end: usize, last_visible: usize) {
        // Only the visible candidates (sorted positions up to `last_visible`) take part.
        let k = last_visible + 1;
        let mut gaps = vec![false; k];
        let mut skinny = vec![false; k];
        let mut dif = vec![0.0f64; k];
        let mut order: Vec<usize> = Vec::with_capacity(k);
        let (min_a, max_a) = (self.cfg.min_angle, self.cfg.max_angle);
        let mut is_boundary = false;
        let mut is_skinny = false;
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
        self.set(r, if is_boundary { BOUNDARY } else { COMPLETED });

        // With more than one gap, keep only the parts before the first and after the last.
        let is_gap = |p: &usize| gaps[order[*p]];
        let first_gap = (0..order.len() - 1).find(is_gap);
        let last_gap = (0..order.len() - 1).rev().find(is_gap);
        if let (Some(first), Some(last)) = (first_gap, last_gap) {
            if first < last {
                order.drain(first + 1..last + 1);
            }
        }

        if is_skinny {
            self.drop_skinny(&mut order, &mut gaps, &skinny, &dif);
        }
        self.emit_fan(r, &order, &gaps);
    }

    /// Leave out fan points that would make a triangle thinner than `minimum_angle`, where the
    /// merged triangle stays below the combined-angle limit and covers no skipped point.
    fn drop_skinny(&self, order: &mut Vec<usize>, gaps: &mut [bool], skinny: &[bool], dif: &[f64]) {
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
                && (self.st(c[it].index) <= FREE || self.st(c[prev].index) <= FREE)
                && (!gaps[it] || c[it].nn_index > c[prev].nn_index)
                && (!gaps[prev] || c[it].nn_index > c[next].nn_index)
                && would_be < max_combined;
            if !ok {
                so_far = 0.0;
                continue;
            }
            if gaps[prev] {
                gaps[it] = true;
                to_erase.push(it);
            } else if gaps[it] {
                gaps[prev] = true;
                to_erase.push(it);
            } else if visible(c[it].uv, c[prev].uv, c[next].uv, [0.0, 0.0]) {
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

    /// Emit the triangles of the fan and update the front.
    fn emit_fan(&mut self, r: u32, order: &[usize], gaps: &[bool]) {
        let ru = r as usize;
        let len = order.len();
        let idx = |f: &Self, pos: usize| f.cand[order[pos]].index;
        self.new2boundary = NONE;
        self.already_connected = false;
        for pos in 1..len - 1 {
            let cur = idx(self, pos);
            let (prev, next) = (idx(self, pos - 1), idx(self, pos + 1));
            let (g_prev, g_cur) = (gaps[order[pos - 1]], gaps[order[pos]]);
            let (uv_cur, uv_prev, uv_next) = (
                self.cand[order[pos]].uv,
                self.cand[order[pos - 1]].uv,
                self.cand[order[pos + 1]].uv,
            );
            self.cur = cur;
            self.cur_free = false;
            if self.st(cur) <= FREE {
                self.set(cur, FRINGE);
                self.cur_free = true;
            } else if !self.already_connected {
                let (c1, c2) = (self.fn1[cur as usize], self.fn2[cur as usize]);
                self.prev_is_f1 = c1 == prev && !g_prev;
                self.prev_is_f2 = c2 == prev && !g_prev;
                self.next_is_f1 = c1 == next && !g_cur;
                self.next_is_f2 = c2 == next && !g_cur;
                if !(self.prev_is_f1 || self.prev_is_f2 || self.next_is_f1 || self.next_is_f2) {
                    self.touched += 1;
                }
            }
            match (g_prev, g_cur) {
                (true, true) => {
                    if self.cur_free {
                        self.set(cur, state::NONE);
                    }
                }
                (false, true) => {
                    self.add_fan_triangle(cur, prev);
                    self.add_fringe(cur, r);
                    self.new2boundary = cur;
                    if !self.already_connected {
                        self.connect_point(prev, r, next, uv_cur, uv_prev, [0.0, 0.0]);
                    } else {
                        self.already_connected = false;
                    }
                    let first = idx(self, 0);
                    if self.fn1[ru] == first {
                        self.fn1[ru] = self.new2boundary;
                    } else if self.fn2[ru] == first {
                        self.fn2[ru] = self.new2boundary;
                    }
                }
                (true, false) => {
                    self.add_fringe(cur, r);
                    self.new2boundary = cur;
                    if !self.already_connected {
                        let nn = if pos + 2 == len {
                            NONE
                        } else {
                            idx(self, pos + 2)
                        };
                        self.connect_point(r, next, nn, uv_cur, [0.0, 0.0], uv_next);
                    } else {
                        self.already_connected = false;
                    }
                    let last = idx(self, len - 1);
                    if self.fn1[ru] == last {
                        self.fn1[ru] = self.new2boundary;
                    } else if self.fn2[ru] == last {
                        self.fn2[ru] = self.new2boundary;
                    }
                }
                (false, false) => {
                    self.add_fan_triangle(cur, prev);
                    self.add_fringe(cur, r);
                    if !self.already_connected {
                        let nn = if pos + 2 == len {
                            NONE
                        } else if gaps[order[pos + 1]] {
                            r
                        } else {
                            idx(self, pos + 2)
                        };
                        self.connect_point(prev, next, nn, uv_cur, uv_prev, uv_next);
                    } else {
                        self.already_connected = false;
                    }
                }
            }
        }

        if self.fn1[ru] == self.fn2[ru] {
            self.set(r, COMPLETED);
        }
        if !gaps[order[len - 2]] {
            let (pen, last) = (idx(self, len - 2), idx(self, len - 1));
            self.add_fan_triangle(pen, last);
            self.add_fringe(pen, r);
            self.replace_front_neighbor(last, r, pen);
        }
        if !gaps[order[0]] {
            let (first, second) = (idx(self, 0), idx(self, 1));
            self.replace_front_neighbor(first, r, second);
        }
    }

    /// Update the front around fan point `self.cur` connected to `prev` and `next` (PCL's
    /// `connectPoint`): a new point takes them as front neighbours; a front point adjacent to
    /// one of them swaps it; a point touched from elsewhere is stitched to the nearer compatible
    /// front neighbour with one extra triangle.
    fn connect_point(
        &mut self,
        prev: u32,
        next: u32,
        next_next: u32,
        uv_cur: [f64; 2],
        uv_prev: [f64; 2],
        uv_next: [f64; 2],
    ) {
        let cur = self.cur;
        let cu = cur as usize;
        let r = self.r;
        if self.cur_free {
            self.fn1[cu] = prev;
            self.fn2[cu] = next;
            return;
        }
        let (pf1, pf2, nf1, nf2) = (
            self.prev_is_f1,
            self.prev_is_f2,
            self.next_is_f1,
            self.next_is_f2,
        );
        if (pf1 && nf2) || (pf2 && nf1) {
            self.set(cur, COMPLETED);
            return;
        }
        if pf1 && !nf2 {
            self.fn1[cu] = next;
            return;
        }
        if nf1 && !pf2 {
            self.fn1[cu] = prev;
            return;
        }
        if pf2 && !nf1 {
            self.fn2[cu] = next;
            return;
        }
        if nf2 && !pf1 {
            self.fn2[cu] = prev;
            return;
        }
        // `cur` is touched: not adjacent along the front to prev or next.
        let (c1, c2) = (self.fn1[cu], self.fn2[cu]);
        if c1 == NONE || c2 == NONE {
            return;
        }
        let shares = |f: &Self, a: u32, b: u32| {
            b != NONE && (f.fn1[b as usize] == a || f.fn2[b as usize] == a)
        };
        if prev != r && shares(self, c1, prev) {
            self.add_triangle(cur, c1, prev);
            self.set(prev, COMPLETED);
            self.set(c1, COMPLETED);
            self.fn1[cu] = next;
            return;
        }
        if prev != r && shares(self, c2, prev) {
            self.add_triangle(cur, c2, prev);
            self.set(prev, COMPLETED);
            self.set(c2, COMPLETED);
            self.fn2[cu] = next;
            return;
        }
        if next != NONE && self.st(next) > FREE {
            let nu = next as usize;
            if shares(self, c1, next) {
                self.add_triangle(cur, c1, next);
                if self.fn1[nu] == c1 {
                    self.fn1[nu] = cur;
                } else {
                    self.fn2[nu] = cur;
                }
                self.set(c1, COMPLETED);
                self.fn1[cu] = prev;
                return;
            }
            if shares(self, c2, next) {
                self.add_triangle(cur, c2, next);
                if self.fn1[nu] == c2 {
                    self.fn1[nu] = cur;
                } else {
                    self.fn2[nu] = cur;
                }
                self.set(c2, COMPLETED);
                self.fn2[cu] = prev;
                return;
            }
        }

        // Which of cur's front neighbours can be joined to prev or next without crossing?
        let (uf1, uf2) = (self.uv(c1), self.uv(c2));
        let prev_f1 = visible(uv_prev, uv_next, uv_cur, uf1) && visible(uv_prev, uf2, uv_cur, uf1);
        let prev_f2 = visible(uv_prev, uv_next, uv_cur, uf2) && visible(uv_prev, uf1, uv_cur, uf2);
        let next_f1 = visible(uv_next, uv_prev, uv_cur, uf1) && visible(uv_next, uf2, uv_cur, uf1);
        let next_f2 = visible(uv_next, uv_prev, uv_cur, uf2) && visible(uv_next, uf1, uv_cur, uf2);
        let d = |f: &Self, a: u32, b: u32| f.sqr_dist(a, b);
        // 0: prev–fn1, 1: prev–fn2, 2: next–fn1, 3: next–fn2.
        let choice = if prev_f1 && prev_f2 && next_f1 && next_f2 {
            // Nearest pair; on a tie the later option wins.
            let ds = [
                d(self, c1, prev),
                d(self, c2, prev),
                d(self, c1, next),
                d(self, c2, next),
            ];
            let mut best = 0;
            for (i, &x) in ds.iter().enumerate().skip(1) {
                if x <= ds[best] {
                    best = i;
                }
            }
            Some(best)
        } else if prev_f1 && next_f2 {
            Some(if d(self, c1, prev) < d(self, c2, next) {
                0
            } else {
                3
            })
        } else if prev_f2 && next_f1 {
            Some(if d(self, c2, prev) < d(self, c1, next) {
                1
            } else {
                2
            })
        } else if prev_f1 && !next_f2 && !prev_f2 && !next_f1 {
            Some(0)
        } else if prev_f2 && !prev_f1 && !next_f2 && !next_f1 {
            Some(1)
        } else if next_f1 && !prev_f1 && !prev_f2 && !next_f2 {
            Some(2)
        } else if next_f2 && !prev_f1 && !prev_f2 && !next_f1 {
            Some(3)
        } else if prev_f1 {
            if prev_f2 {
                Some(if d(self, c2, prev) < d(self, c1, prev) {
                    1
                } else {
                    0
                })
            } else if next_f1 {
                Some(if d(self, c1, next) < d(self, c1, prev) {
                    2
                } else {
                    0
                })
            } else {
                None
            }
        } else if next_f2 {
            if prev_f2 {
                Some(if d(self, c2, prev) < d(self, c2, next) {
                    1
                } else {
                    3
                })
            } else if next_f1 {
                Some(if d(self, c1, next) < d(self, c2, next) {
                    2
                } else {
                    3
                })
            } else {
                None
            }
        } else {
            None
        };
        match choice {
            Some(0) => self.stitch_prev(prev, next, true),
            Some(1) => self.stitch_prev(prev, next, false),
            Some(2) => self.stitch_next(prev, next, next_next, true, uv_cur, uv_next),
            Some(3) => self.stitch_next(prev, next, next_next, false, uv_cur, uv_next),
            _ => {}
        }
    }

    /// Join `prev` to cur's first (`use_first`) or second front neighbour `g`.
    fn stitch_prev(&mut self, prev: u32, next: u32, use_first: bool) {
        let cur = self.cur;
        let cu = cur as usize;
        let r = self.r;
        let g = if use_first {
            self.fn1[cu]
        } else {
            self.fn2[cu]
        };
        self.add_triangle(cur, g, prev);
        let pu = prev as usize;
        if self.fn1[pu] == cur {
            self.fn1[pu] = g;
        } else if self.fn2[pu] == cur {
            self.fn2[pu] = g;
        } else if self.fn1[pu] == r {
            self.fn1[pu] = g;
        } else if self.fn2[pu] == r {
            self.fn2[pu] = g;
        } else if prev == r {
            self.new2boundary = g;
        }
        let gu = g as usize;
        if self.fn1[gu] == cur {
            self.fn1[gu] = prev;
        } else if self.fn2[gu] == cur {
            self.fn2[gu] = prev;
        }
        if use_first {
            self.fn1[cu] = next;
        } else {
            self.fn2[cu] = next;
        }
    }

    /// Join `next` to cur's first (`use_first`) or second front neighbour `g`, possibly with a
    /// second triangle to one of next's own front neighbours.
    fn stitch_next(
        &mut self,
        prev: u32,
        next: u32,
        next_next: u32,
        use_first: bool,
        uv_cur: [f64; 2],
        uv_next: [f64; 2],
    ) {
        let cur = self.cur;
        let cu = cur as usize;
        let r = self.r;
        let g = if use_first {
            self.fn1[cu]
        } else {
            self.fn2[cu]
        };
        self.add_triangle(cur, g, next);
        let mut neighbor_update = next;
        let nu = next as usize;
        if self.st(next) <= FREE {
            self.set(next, FRINGE);
            self.fn1[nu] = cur;
            self.fn2[nu] = g;
        } else if self.fn1[nu] == r {
            self.fn1[nu] = g;
        } else if self.fn2[nu] == r {
            self.fn2[nu] = g;
        } else if next == r {
            self.new2boundary = g;
            if next_next == g {
                self.already_connected = true;
            }
        } else if self.fn1[nu] == next_next {
            self.already_connected = true;
            self.fn1[nu] = g;
        } else if self.fn2[nu] == next_next {
            self.already_connected = true;
            self.fn2[nu] = g;
        } else {
            let (n1, n2) = (self.fn1[nu], self.fn2[nu]);
            if n1 != NONE && n2 != NONE {
                let (u1, u2, ug) = (self.uv(n1), self.uv(n2), self.uv(g));
                let to_n1 = visible(u1, uv_next, uv_cur, ug) && visible(u1, uv_next, u2, ug);
                let to_n2 = visible(u2, uv_next, uv_cur, ug) && visible(u2, uv_next, u1, ug);
                let pick = if to_n1 && to_n2 {
                    Some(self.sqr_dist(g, n1) >= self.sqr_dist(g, n2))
                } else if to_n1 {
                    Some(false)
                } else if to_n2 {
                    Some(true)
                } else {
                    None
                };
                if let Some(second) = pick {
                    let h = if second { n2 } else { n1 };
                    self.add_triangle(next, g, h);
                    neighbor_update = h;
                    let hu = h as usize;
                    if self.fn1[hu] == g || self.fn2[hu] == g {
                        self.set(h, COMPLETED);
                    } else if self.fn1[hu] == next {
                        self.fn1[hu] = g;
                    } else if self.fn2[hu] == next {
                        self.fn2[hu] = g;
                    }
                    if second {
                        self.fn2[nu] = cur;
                    } else {
                        self.fn1[nu] = cur;
                    }
                }
            }
        }
        let gu = g as usize;
        if self.fn1[gu] == neighbor_update || self.fn2[gu] == neighbor_update {
            self.set(g, COMPLETED);
        } else if self.fn1[gu] == cur {
            self.fn1[gu] = neighbor_update;
        } else if self.fn2[gu] == cur {
            self.fn2[gu] = neighbor_update;
        }
        if use_first {
            self.fn1[cu] = prev;
        } else {
            self.fn2[cu] = prev;
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::visible;

    #[test]
    fn visibility_is_segment_non_crossing() {
        let o = [0.0, 0.0];
        assert!(!visible([2.0, 0.0], [1.0, -1.0], [1.0, 1.0], o));
        assert!(visible([2.0, 0.0], [3.0, -1.0], [3.0, 1.0], o));
        // Touching at an end point is visible.
        assert!(visible([2.0, 0.0], [1.0, 0.0], [1.0, 1.0], o));
        // Collinear overlap hides, collinear disjoint does not.
        assert!(!visible([2.0, 0.0], [1.0, 0.0], [3.0, 0.0], o));
        assert!(visible([2.0, 0.0], [3.0, 0.0], [4.0, 0.0], o));
        // From a non-origin reference point.
        assert!(!visible([2.0, 2.0], [0.0, 2.0], [2.0, 0.0], [0.5, 0.5]));
    }
}
