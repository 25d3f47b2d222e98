//! The growing front's data: point states, front neighbours, the fringe queue, the tangent
//! frame and candidate buffers of the point being processed, and the triangle sink.

use std::sync::mpsc::Sender;

use nalgebra::{Point3, Vector3};

use super::config::FrontConfig;
use super::point_state::PointState;
use super::prefetch_cache::PrefetchCache;
use crate::builder::TriangleSink;
use crate::knn::{Neighbor, NeighborIndex, NeighborTable};
use crate::normals::unit_orthogonal;

/// No point (an unset front neighbour, source or gap neighbour; PCL's `NONE` index).
pub const NO_POINT: u32 = u32::MAX;

/// One of the two front neighbours of a front point (PCL's "first" and "second fringe
/// neighbour", `ffn_` and `sfn_`). The two are not ordered around the point; where both could
/// apply, the first is tried first, as in PCL.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    First,
    Second,
}

impl Side {
    /// Both sides, first first.
    pub const BOTH: [Side; 2] = [Side::First, Side::Second];

    /// The other side.
    pub fn other(self) -> Self {
        match self {
            Side::First => Side::Second,
            Side::Second => Side::First,
        }
    }

    /// Position in a `[_; 2]` pair.
    pub fn index(self) -> usize {
        match self {
            Side::First => 0,
            Side::Second => 1,
        }
    }
}

/// A neighbour of the fan centre, projected onto the centre's tangent plane (PCL's `nnAngle`
/// with the projected coordinates beside it).
#[derive(Debug, Clone, Copy)]
pub struct Candidate {
    /// `atan2(v, u)` in the tangent plane; `NaN` until needed (see [`angle_of`]).
    pub angle: f64,
    /// The point.
    pub index: u32,
    /// Its rank in the centre's neighbour list (0: the centre itself).
    pub nn_index: usize,
    /// Still a possible fan corner.
    pub visible: bool,
    /// Coordinates in the tangent plane, the centre at the origin.
    pub uv: [f64; 2],
}

/// The angle of a candidate in the tangent plane (`atan2(v, u)`), computed here when it was
/// left unset (`NaN`: candidates hidden before sorting).
pub fn angle_of(c: &Candidate) -> f64 {
    if c.angle.is_nan() {
        c.uv[1].atan2(c.uv[0])
    } else {
        c.angle
    }
}

/// The two front edges of a front point near the fan centre (PCL's `doubleEdge`): from the
/// point to each of its front neighbours, in the centre's tangent plane.
#[derive(Debug, Clone, Copy)]
pub struct FrontEdgePair {
    /// The front point's rank in the centre's neighbour list (its candidate before sorting).
    pub nn_index: usize,
    /// Its first front neighbour, projected.
    pub first_end: [f64; 2],
    /// Its second front neighbour, projected.
    pub second_end: [f64; 2],
}

/// The tangent plane of the fan centre: PCL's frame `v = unitOrthogonal(n)`, `u = n × v`.
#[derive(Debug, Clone, Copy)]
pub struct TangentFrame {
    pub origin: Point3<f64>,
    pub u: Vector3<f64>,
    pub v: Vector3<f64>,
}

impl TangentFrame {
    /// Coordinates of `p` in the plane.
    pub fn project(&self, p: Point3<f64>) -> [f64; 2] {
        let d = p - self.origin;
        [d.dot(&self.u), d.dot(&self.v)]
    }
}

/// The fan point being joined to the front (PCL's `current_index_` and its flags).
#[derive(Debug, Clone, Copy)]
pub struct FanPoint {
    /// The point.
    pub index: u32,
    /// It was unconnected before this fan reached it (PCL `is_current_free_`).
    pub was_free: bool,
    /// Per [`Side`]: the fan's previous point is already that front neighbour of it and the
    /// fan keeps the edge between them (no gap) (PCL `prev_is_ffn_`, `prev_is_sfn_`).
    pub prev_is_neighbor: [bool; 2],
    /// The same for the fan's next point (PCL `next_is_ffn_`, `next_is_sfn_`).
    pub next_is_neighbor: [bool; 2],
}

/// Everything the greedy front keeps while it grows.
pub struct MeshFront<'a> {
    pub points: &'a [Point3<f64>],
    /// Unit normals (zero where a point has none; such points start `Skipped`).
    pub normals: &'a [Vector3<f64>],
    pub index: &'a NeighborIndex,
    /// Precomputed neighbour lists, when their rows are long enough.
    pub table: Option<&'a NeighborTable>,
    pub cfg: FrontConfig,
    pub sqr_mu: f64,
    /// `cos(max_surface_angle)`, for the fast path of the surface test.
    pub cos_max_surface: f64,
    pub sqr_max_edge: f64,
    /// Neighbours taken per point (`max_nearest_neighbors`, at most the point count).
    pub neighbors_per_point: usize,
    pub state: Vec<PointState>,
    /// Per point: its two neighbours along the front, by [`Side`] ([`NO_POINT`] where unset).
    pub front_neighbors: Vec<[u32; 2]>,
    /// Per point: the fan centre that queued it (PCL `source_`).
    pub queued_by: Vec<u32>,
    /// Fringe points in the order they joined the front (with repeats; PCL `fringe_queue_`).
    pub fringe_queue: Vec<u32>,
    pub sink: TriangleSink<'a>,
    pub prefetched: PrefetchCache,
    /// The fan centre: the fringe point (or seed) being processed (PCL `R_`).
    pub center: u32,
    pub frame: TangentFrame,
    pub fan_point: FanPoint,
    /// The connection of the next fan point to the front was already made while stitching
    /// the current one (PCL `already_connected_`).
    pub next_already_linked: bool,
    /// The fan point next to a gap that replaces the fan's end point as a front neighbour of
    /// the centre (PCL `new2boundary_`).
    pub gap_neighbor: u32,
    /// The centre's neighbour list (rank 0: the centre).
    pub nn: Vec<Neighbor>,
    /// The centre's neighbours as candidates, in neighbour order until sorted by angle.
    pub cand: Vec<Candidate>,
    /// Front edges of the front points among the centre's neighbours.
    pub edges: Vec<FrontEdgePair>,
    pub seeds: usize,
    pub out_of_range: usize,
    pub touched: usize,
    pub knn_queries: usize,
    /// Search-radius hint carried from one neighbour query to the next.
    pub knn_hint: f64,
    /// Where to send the table chunks the front will need soon (overlapped runs).
    pub lookahead: Option<Sender<u32>>,
    /// Per table chunk: already sent.
    pub requested: Vec<bool>,
}

impl<'a> MeshFront<'a> {
    /// A front over `points` where every point with a normal is `Free`.
    pub fn new(
        points: &'a [Point3<f64>],
        normals: &'a [Vector3<f64>],
        has_normal: impl Fn(usize) -> bool,
        index: &'a NeighborIndex,
        table: Option<&'a NeighborTable>,
        cfg: &FrontConfig,
        lookahead: Option<Sender<u32>>,
    ) -> Self {
        let n = points.len();
        let state = (0..n)
            .map(|i| {
                if has_normal(i) {
                    PointState::Free
                } else {
                    PointState::Skipped
                }
            })
            .collect();
        let neighbors_per_point = cfg.max_nearest_neighbors.min(n);
        let table = table.filter(|t| t.k() >= neighbors_per_point);
        Self {
            points,
            normals,
            index,
            table,
            cfg: *cfg,
            sqr_mu: cfg.mu * cfg.mu,
            cos_max_surface: cfg.max_surface_angle.clamp(0.0, std::f64::consts::PI).cos(),
            sqr_max_edge: cfg.search_radius * cfg.search_radius,
            neighbors_per_point,
            state,
            front_neighbors: vec![[NO_POINT; 2]; n],
            queued_by: vec![NO_POINT; n],
            fringe_queue: Vec::new(),
            sink: TriangleSink::new(points, normals, cfg.search_radius),
            prefetched: PrefetchCache::new(n),
            center: 0,
            frame: TangentFrame {
                origin: Point3::origin(),
                u: Vector3::x(),
                v: Vector3::y(),
            },
            fan_point: FanPoint {
                index: NO_POINT,
                was_free: false,
                prev_is_neighbor: [false; 2],
                next_is_neighbor: [false; 2],
            },
            next_already_linked: false,
            gap_neighbor: NO_POINT,
            nn: Vec::new(),
            cand: Vec::new(),
            edges: Vec::new(),
            seeds: 0,
            out_of_range: 0,
            touched: 0,
            knn_queries: 0,
            knn_hint: f64::INFINITY,
            requested: match (&lookahead, table) {
                (Some(_), Some(t)) => vec![false; t.chunk_count()],
                _ => Vec::new(),
            },
            lookahead,
        }
    }

    pub fn p(&self, i: u32) -> Point3<f64> {
        self.points[i as usize]
    }

    pub fn sqr_dist(&self, a: u32, b: u32) -> f64 {
        (self.p(a) - self.p(b)).norm_squared()
    }

    pub fn st(&self, i: u32) -> PointState {
        self.state[i as usize]
    }

    pub fn set(&mut self, i: u32, s: PointState) {
        self.state[i as usize] = s;
    }

    /// Coordinates of point `i` in the centre's tangent plane.
    pub fn uv(&self, i: u32) -> [f64; 2] {
        self.frame.project(self.p(i))
    }

    /// Both front neighbours of `p`, by [`Side`].
    pub fn front_of(&self, p: u32) -> [u32; 2] {
        self.front_neighbors[p as usize]
    }

    pub fn front_neighbor(&self, p: u32, side: Side) -> u32 {
        self.front_neighbors[p as usize][side.index()]
    }

    pub fn set_front_neighbor(&mut self, p: u32, side: Side, q: u32) {
        self.front_neighbors[p as usize][side.index()] = q;
    }

    /// The side on which `q` is a front neighbour of `p` (the first when it is both).
    pub fn side_of(&self, p: u32, q: u32) -> Option<Side> {
        Side::BOTH
            .into_iter()
            .find(|&s| self.front_neighbor(p, s) == q)
    }

    /// Is `a` a front neighbour of `b` (false when `b` is [`NO_POINT`])?
    pub fn is_front_neighbor_of(&self, a: u32, b: u32) -> bool {
        b != NO_POINT && self.side_of(b, a).is_some()
    }

    /// Queue `v` as a fringe point reached from the fan of `from` (PCL `addFringePoint`).
    pub fn add_fringe(&mut self, v: u32, from: u32) {
        self.queued_by[v as usize] = from;
        self.fringe_queue.push(v);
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
    pub fn add_triangle(&mut self, a: u32, b: u32, c: u32) {
        self.sink.add(a, b, c, NO_POINT);
    }

    /// A fan triangle of the centre (its third corner).
    pub fn add_fan_triangle(&mut self, a: u32, b: u32) {
        self.sink.add(a, b, self.center, self.center);
    }

    /// Make `r` the fan centre and set its tangent frame; false if its normal has no frame.
    pub fn set_center(&mut self, r: u32) -> bool {
        let n = self.normals[r as usize];
        let Some(v) = unit_orthogonal(&n) else {
            return false;
        };
        self.center = r;
        self.frame = TangentFrame {
            origin: self.p(r),
            u: n.cross(&v),
            v,
        };
        true
    }

    /// `a` had `old` as a front neighbour and now has `new` instead; if `new` already was its
    /// other neighbour, the front has closed around `a` and it is `Completed`.
    pub fn replace_front_neighbor(&mut self, a: u32, old: u32, new: u32) {
        if let Some(side) = self.side_of(a, old) {
            if self.front_neighbor(a, side.other()) == new {
                self.set(a, PointState::Completed);
            } else {
                self.set_front_neighbor(a, side, new);
            }
        }
    }
}
