//! The greedy front: point states, projection, visibility pruning and angle-sorted fans.
//!
//! This follows the algorithm of Marton, Rusu & Beetz (ICRA 2009) as PCL 1.13's
//! `GreedyProjectionTriangulation::reconstructPolygons` runs it, decision for decision, so
//! that the same cloud and parameters give (nearly) the same mesh. One file per step:
//!
//! * `reconstruct` — the outer loop: every point starts `Free`; the lowest-index free
//!   point seeds a part, whose fringe queue is then processed in order;
//! * `seed` — a seed gets a first triangle with its two nearest visible free neighbours that
//!   are close enough to each other; its corners become `Fringe` and join the FIFO queue;
//! * `neighbor_lists` — each point's `maximum_nearest_neighbors` nearest neighbours (from the
//!   neighbour table, a prefetch cache, or a query now);
//! * `candidates` — the neighbours within `min(search_radius, mu · d_nn)` whose normal is
//!   within `maximum_surface_angle` of the centre's, projected onto its tangent plane; those
//!   behind front edges, and fringe points whose own fan faces away, are hidden;
//! * `fringe` — per fringe point `R`: the angle sort, the closing of a last triangle when only
//!   its two front neighbours remain, the search for those neighbours in the sorted list;
//! * `fan_side` — on which side of its front neighbours `R`'s free region lies;
//! * `fan` — the fan between consecutive candidates on that side, leaving a gap where the angle
//!   reaches `maximum_angle` or an edge would exceed the radius, and skipping points that would
//!   make a triangle thinner than `minimum_angle` where that leaves no point uncovered;
//! * `emit`, `connect`, `stitch` — the fan's triangles, and each fan point joined to the
//!   front, with stitching triangles where the fan touches front points from elsewhere.
//!
//! `R` ends `Completed` (closed fan) or `Boundary` (a gap remains); every point is a vertex.
//!
//! Differences from PCL, all deliberate: the "already connected" flag is reset for each fan
//! (PCL carries it over to the next fringe point, which can leave a point without front
//! neighbours); front points without front neighbours are treated as boundary instead of being
//! dereferenced; the centre itself is candidate 0 (PCL leaves that slot of its angle list as
//! the previous point left it); ties in the angle sort are broken by neighbour rank (PCL's
//! `std::sort` leaves their order open); coordinates are `f64` (PCL's `float`), so exact
//! collinearities survive that PCL's rounding breaks, and the skinny-point step decides the
//! one that matters geometrically (a point straight behind a chord end can be left out, see
//! `fan`); and every triangle passes the [`crate::builder::TriangleSink`] guard.

mod candidates;
mod config;
mod connect;
mod emit;
mod fan;
mod fan_side;
mod fringe;
mod mesh_front;
mod neighbor_lists;
mod point_state;
mod prefetch_cache;
mod reconstruct;
mod seed;
mod stitch;
mod visibility;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, Sender};

use nalgebra::{Point3, Vector3};

use crate::builder::{Rejections, SinkOutput};
use crate::knn::{NeighborIndex, NeighborTable};
pub use config::FrontConfig;
use mesh_front::MeshFront;
pub use point_state::PointState;

/// What the front produced.
#[derive(Debug, Clone, Default)]
pub struct FrontResult {
    /// Triangles (indices into the input points), counter-clockwise around the normals.
    pub triangles: Vec<[u32; 3]>,
    /// Per triangle, the fringe point whose fan made it, `u32::MAX` for seed and stitching
    /// triangles (see [`crate::builder::TriangleSink::apex`]).
    pub apex: Vec<u32>,
    /// Final state of every point.
    pub states: Vec<PointState>,
    /// Number of seeds that started a new part (PCL `nr_parts`).
    pub seeds: usize,
    /// Fringe points whose front neighbours lay beyond the k-th neighbour (set to boundary).
    pub fringe_out_of_range: usize,
    /// Fan points that were already on the front without being adjacent (PCL `nr_touched`).
    pub touched: usize,
    /// Triangles refused by the guard.
    pub rejected: Rejections,
    /// Zero-area triangles the guard flipped away (see [`crate::builder::TriangleSink::finish`]).
    pub zero_area_flipped: usize,
    /// Neighbour queries run.
    pub knn_queries: usize,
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
    let unit_normals: Vec<Vector3<f64>> = normals
        .iter()
        .map(|n| n.unwrap_or_else(Vector3::zeros))
        .collect();
    let mut front = MeshFront::new(
        points_in_world,
        &unit_normals,
        |i| normals[i].is_some(),
        index,
        table,
        cfg,
        lookahead,
    );
    if front.neighbors_per_point >= 3 {
        front.run();
    }
    let MeshFront {
        state,
        sink,
        seeds,
        out_of_range,
        touched,
        knn_queries,
        ..
    } = front;
    let SinkOutput {
        triangles,
        apex,
        rejected,
        zero_area_flipped,
    } = sink.finish();
    FrontResult {
        triangles,
        apex,
        zero_area_flipped,
        states: state,
        seeds,
        fringe_out_of_range: out_of_range,
        touched,
        rejected,
        knn_queries,
    }
}
