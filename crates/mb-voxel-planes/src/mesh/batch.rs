//! Batch meshing of the whole map.

use std::time::Instant;

use mb_core::{PhaseTimings, TriangleMesh};
use rayon::prelude::*;

use crate::block::{key_at, Block};
use crate::key::VoxelKey;
use crate::map::VoxelMap;
use crate::mesh::block_rows::BlockRows;
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::polygon::{Polygon, VoxelPolygons, NO_POLYGON};
use crate::mesh::solve_block::{solve_block, BlockJob, SolveMode, SolveScratch, PHASES};
use crate::mesh::triangulate::{batch_run, join, FaceScalars, MeshArrays, MeshBuilder};

/// Cut the polygon of record `r` (voxel `key`) straight into the end of `out`, if its plane
/// meets the cube.
#[inline]
pub(crate) fn push_polygon(
    out: &mut Vec<Polygon>,
    r: &PlaneRecord,
    key: VoxelKey,
    voxel_size: f64,
) {
    out.push(NO_POLYGON);
    let made = out
        .last_mut()
        .is_some_and(|p| r.write_polygon(p, key, voxel_size));
    if !made {
        out.pop();
    }
}

/// Record the phases `window` (`sort` plus its share), `fit`, `fill` and `cut` of a pass of
/// wall time `pass` whose CPU time per phase is `cpu`.
pub(crate) fn push_phases(
    timings: &mut PhaseTimings,
    sort: std::time::Duration,
    pass: std::time::Duration,
    cpu: &[f64; PHASES],
) {
    let total = cpu.iter().sum::<f64>().max(1e-12);
    let share = |i: usize| std::time::Duration::from_secs_f64(pass.as_secs_f64() * cpu[i] / total);
    timings.push("window", sort + share(0));
    timings.push("fit", share(1));
    timings.push("fill", share(2));
    timings.push("cut", share(3));
}

impl VoxelMap {
    /// The face scalars a mesh of this map made with `params` carries.
    pub fn face_scalars(&self, params: &MeshParams) -> FaceScalars {
        let (intensity, temperature) = self.has_attributes();
        FaceScalars {
            intensity,
            temperature,
            source: params.fill.uses_levels(),
        }
    }

    /// Mesh the whole map (batch).
    pub fn mesh(&self, params: &MeshParams) -> VoxelPolygons {
        self.mesh_timed(params, &mut PhaseTimings::default())
    }

    /// [`VoxelMap::mesh`] recording the phases `window` (block sort + window merge), `fit`
    /// (eigen-solve, classify, orient) and `cut` (plane–cube polygons, cut straight into the
    /// vector of their run of blocks; the runs are joined in parallel). The three run block by
    /// block on all threads; each is reported as its share of the CPU time times the wall time
    /// of the pass.
    pub fn mesh_timed(&self, params: &MeshParams, timings: &mut PhaseTimings) -> VoxelPolygons {
        let t_all = Instant::now();
        let blocks = self.sorted_blocks();
        let t_sort = t_all.elapsed();
        let t1 = Instant::now();
        let s = self.voxel_size();
        let (parts, c) = self.solve_runs(&blocks, params, Vec::with_capacity, |out, k, r| {
            push_polygon(out, r, k, s)
        });
        let polygons = join(parts);
        push_phases(timings, t_sort, t1.elapsed(), &c);
        let (has_intensity, has_temperature) = self.has_attributes();
        VoxelPolygons {
            polygons,
            has_intensity,
            has_temperature,
            has_source: params.fill.uses_levels(),
        }
    }

    /// Mesh the whole map into a triangle mesh, recording the phases of
    /// [`VoxelMap::mesh_timed`] and `triangulate`; also returns the number of polygons and of
    /// planar ones. The mesh equals `self.mesh(params).to_triangle_mesh()`, but no polygon
    /// array is made: each polygon is cut on the stack and fan-triangulated onto the end of
    /// its run's mesh at once, so the triangulation is timed within `cut`; `triangulate` joins
    /// the runs (`batch_run`) in order. Against cutting into a polygon array first, 224
    /// bytes per voxel less memory written and read (10% faster at 10⁷ points on one thread).
    pub fn triangle_mesh_timed(
        &self,
        params: &MeshParams,
        timings: &mut PhaseTimings,
    ) -> (TriangleMesh, usize, usize) {
        let t_all = Instant::now();
        let blocks = self.sorted_blocks();
        let t_sort = t_all.elapsed();
        let t1 = Instant::now();
        let s = self.voxel_size();
        let scalars = self.face_scalars(params);
        let make = |voxels| {
            let b = MeshBuilder::with_capacity(voxels, scalars);
            (b, NO_POLYGON)
        };
        let (parts, c) = self.solve_runs(&blocks, params, make, |(b, poly), k, r| {
            // Cut on the stack, then append the fan.
            if r.write_polygon(poly, k, s) {
                b.push(poly);
            }
        });
        let polygons = parts.iter().map(|(b, _)| b.polygons).sum();
        let planar = parts.iter().map(|(b, _)| b.planar).sum();
        push_phases(timings, t_sort, t1.elapsed(), &c);
        let mesh = timings.time("triangulate", || {
            let parts = parts.into_iter().map(|(b, _)| b.out).collect();
            MeshArrays::concat(parts, scalars).into_mesh()
        });
        (mesh, polygons, planar)
    }

    /// Solve every window of `blocks` in runs of consecutive blocks ([`batch_run`]), in
    /// parallel: each run's output starts as `make(voxels in the run)` and `emit(output, key,
    /// record)` adds each voxel with a plane to it, in key order. Returns the outputs in block
    /// order and the CPU time of the phases.
    pub(crate) fn solve_runs<O: Send>(
        &self,
        blocks: &[(VoxelKey, &Block)],
        params: &MeshParams,
        make: impl Fn(usize) -> O + Sync,
        emit: impl Fn(&mut O, VoxelKey, &PlaneRecord) + Sync,
    ) -> (Vec<O>, [f64; PHASES]) {
        let run = batch_run(blocks.len());
        let parts: Vec<(O, [f64; PHASES])> = blocks
            .par_chunks(run)
            .enumerate()
            .map(|(ri, chunk)| {
                let mut out = make(chunk.iter().map(|(_, b)| b.len()).sum());
                let mut c = [0.0; PHASES];
                let range = ri * run..ri * run + chunk.len();
                self.solve_run(blocks, range, params, &mut c, |k, r| emit(&mut out, k, r));
                (out, c)
            })
            .collect();
        let mut cpu = [0.0; PHASES];
        for (_, t) in &parts {
            for (a, b) in cpu.iter_mut().zip(t) {
                *a += b;
            }
        }
        (parts.into_iter().map(|(o, _)| o).collect(), cpu)
    }

    /// Solve every window of the blocks `blocks[range]` on this thread, calling
    /// `emit(key, record)` for each voxel with a plane, in key order; adds the phases' CPU
    /// time to `times`.
    fn solve_run(
        &self,
        blocks: &[(VoxelKey, &Block)],
        range: std::ops::Range<usize>,
        params: &MeshParams,
        times: &mut [f64; PHASES],
        mut emit: impl FnMut(VoxelKey, &PlaneRecord),
    ) {
        let mut bufs = SolveScratch::default();
        let mut rows = BlockRows::new(blocks, range.start);
        for i in range {
            let Some((bk, b)) = blocks.get(i) else {
                break;
            };
            let near = rows.around(i);
            let job = BlockJob {
                map: self,
                params,
                key: *bk,
                block: b,
                mask: &b.occ,
            };
            solve_block(
                job,
                SolveMode::Batch { near: &near },
                &mut bufs,
                times,
                |l, r| {
                    if let Some(r) = r {
                        emit(key_at(*bk, l), r);
                    }
                },
            );
        }
    }
}
