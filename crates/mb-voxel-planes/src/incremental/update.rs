//! Incremental meshing: re-solve the windows around the changed voxels.

use rayon::prelude::*;

use crate::block::{key_at, local_of, mask_iter, split_local, Block, Mask};
use crate::incremental::affected::affected;
use crate::incremental::cache::{CachedBlock, MeshCache};
use crate::incremental::cache_update::CacheUpdate;
use crate::incremental::delta::MeshDelta;
use crate::incremental::fill_reach::FillReach;
use crate::incremental::incremental_map::IncrementalMap;
use crate::key::{KeyMap, VoxelKey};
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::solve_block::{solve_block, BlockJob, SolveMode, SolveScratch, PHASES};

/// The run length that gives each thread one run of consecutive items (`with_min_len`), so a
/// fold makes one output per thread and the join copies at most once.
pub(crate) fn run_len(n: usize) -> usize {
    (n / rayon::current_num_threads().max(1)).max(1)
}

/// `a` followed by `b`, copying nothing when `a` is empty (the reduction's identity).
pub(crate) fn concat<T>(mut a: Vec<T>, mut b: Vec<T>) -> Vec<T> {
    if a.is_empty() {
        return b;
    }
    a.append(&mut b);
    a
}

impl IncrementalMap {
    /// Re-mesh what changed since the last update and return the delta. The first update (or
    /// one with different parameters, or after `load`/`coarsen`) re-meshes everything. After
    /// it, [`IncrementalMap::polygons`] equals `self.map().mesh(params).polygons` exactly.
    ///
    /// Only the windows that may contain a changed voxel are re-solved: the changed voxels
    /// become per-block bit masks, dilated by the window's reach with word shifts, and each
    /// affected block is solved like the batch path does, against its cached plane records.
    pub fn update(&mut self, params: &MeshParams) -> MeshDelta {
        let dirty = self.map.take_dirty();
        let same_params = self.cache.params.as_ref() == Some(params);
        match dirty {
            Some(d) if same_params && d.len() * 4 <= self.map.len() => self.update_dirty(d, params),
            _ => self.update_full(params),
        }
    }

    /// The incremental part of [`IncrementalMap::update`]: re-solve the windows around `dirty`.
    #[inline(never)]
    fn update_dirty(&mut self, dirty: Vec<VoxelKey>, params: &MeshParams) -> MeshDelta {
        let mut masks: KeyMap<Mask> =
            KeyMap::with_capacity_and_hasher(dirty.len() / 16 + 16, Default::default());
        for k in &dirty {
            let (w, b) = split_local(local_of(*k));
            masks.entry(k.block()).or_insert([0; 8])[w] |= 1 << b;
        }
        drop(dirty);
        let mut blocks: Vec<(VoxelKey, Mask)> = masks.iter().map(|(k, m)| (*k, *m)).collect();
        blocks.sort_unstable_by(|a, b| a.0.cmp_xyz(&b.0));
        let dirty_blocks: Vec<VoxelKey> = blocks.iter().map(|(k, _)| *k).collect();
        let reach = params
            .fill
            .uses_levels()
            .then(|| FillReach::new(&blocks, params));
        let mut jobs: Vec<(VoxelKey, Mask, Mask, CachedBlock)> = affected(blocks, params.window)
            .into_iter()
            .map(|(bk, m)| {
                let cached = self.cache.blocks.remove(&bk).unwrap_or_default();
                (bk, m, [0; 8], cached)
            })
            .collect();
        if let Some(reach) = &reach {
            self.add_fill_jobs(&dirty_blocks, reach, &mut jobs);
        }
        let this = &self.map;
        let masks = &masks;
        let empty = Block::default();
        // One run of consecutive blocks per thread appends its polygons to one delta (in block
        // order); the runs are joined in order, so a polygon is copied at most once, and not
        // at all on one thread (the delta of a sparse 100k-point scan is ~11 MB). Each run
        // reserves room for its share of the voxels it may re-solve.
        let run = run_len(jobs.len());
        let bound: usize = jobs
            .iter()
            .map(|(bk, m, _, _)| {
                let occ = this.block(*bk).map_or([0; 8], |b| b.occ);
                let both = m.iter().zip(&occ).map(|(a, b)| (a & b).count_ones());
                both.sum::<u32>() as usize
            })
            .sum();
        let reserve = bound / jobs.len().div_ceil(run).max(1);
        let (delta, blocks) = jobs
            .into_par_iter()
            .with_min_len(run)
            .fold(
                || {
                    let changed = Vec::with_capacity(reserve);
                    let delta = MeshDelta {
                        changed,
                        ..MeshDelta::default()
                    };
                    (delta, Vec::new(), SolveScratch::default())
                },
                |(mut delta, mut blocks, mut bufs), (bk, m, force, cached)| {
                    let block = this.block(bk).unwrap_or(&empty);
                    let mut up = CacheUpdate::new(bk, this.voxel_size(), cached, &mut delta);
                    let job = BlockJob {
                        map: this,
                        params,
                        key: bk,
                        block,
                        mask: &m,
                    };
                    let mode = SolveMode::Changed {
                        changed: masks,
                        force: &force,
                    };
                    let solved = solve_block(job, mode, &mut bufs, &mut [0.0; PHASES], |l, p| {
                        up.put(l, p)
                    });
                    blocks.push((bk, up.finish()));
                    delta.recomputed += solved;
                    (delta, blocks, bufs)
                },
            )
            .map(|(delta, blocks, _)| (delta, blocks))
            .reduce(
                || (MeshDelta::default(), Vec::new()),
                |(a, ab), (b, bb)| {
                    let delta = MeshDelta {
                        changed: concat(a.changed, b.changed),
                        deleted: concat(a.deleted, b.deleted),
                        recomputed: a.recomputed + b.recomputed,
                        full: false,
                    };
                    (delta, concat(ab, bb))
                },
            );
        for (bk, block) in blocks {
            if !block.records.is_empty() {
                self.cache.blocks.insert(bk, block);
            }
        }
        delta
    }

    /// Add to `jobs` (sorted by block) the voxels whose polygon may change through the fill:
    /// every level-`L` window (`L ≤ 3`) of a voxel lies within the 27 blocks around the
    /// voxel's block, so a change in block `D` can alter, through the fill, the voxels of the
    /// blocks around `D` that have a fill plane or no polygon — those of them whose consulted
    /// windows hold a changed voxel (`reach`). They are re-solved whatever their own window
    /// (`force`).
    fn add_fill_jobs(
        &mut self,
        dirty_blocks: &[VoxelKey],
        reach: &FillReach,
        jobs: &mut Vec<(VoxelKey, Mask, Mask, CachedBlock)>,
    ) {
        let mut around: KeyMap<()> =
            KeyMap::with_capacity_and_hasher(dirty_blocks.len() * 8, Default::default());
        for d in dirty_blocks {
            for o in 0..27 {
                around.insert(d.offset(o / 9 - 1, (o / 3) % 3 - 1, o % 3 - 1), ());
            }
        }
        let around: Vec<VoxelKey> = around.into_keys().collect();
        let at: KeyMap<usize> = jobs.iter().enumerate().map(|(i, j)| (j.0, i)).collect();
        // The candidates of each block around, found in parallel (everything read is fixed
        // here), then merged into the jobs, which are sorted again if blocks were added.
        let map = &self.map;
        let cache = &self.cache.blocks;
        let found: Vec<(VoxelKey, Option<usize>, Mask)> = {
            let jobs = &*jobs;
            around
                .par_iter()
                .with_min_len(run_len(around.len()))
                .filter_map(|&bk| {
                    let block = map.block(bk)?;
                    let index = at.get(&bk).copied();
                    let cached = match index {
                        Some(i) => jobs.get(i).map(|j| &j.3),
                        None => cache.get(&bk),
                    };
                    let all = cached.map_or(block.occ, |c| c.fill_candidates(&block.occ));
                    let candidates = reach.reached(bk, &all, cached);
                    candidates
                        .iter()
                        .any(|w| *w != 0)
                        .then_some((bk, index, candidates))
                })
                .collect()
        };
        let mut extra = false;
        for (bk, index, candidates) in found {
            match index.and_then(|i| jobs.get_mut(i)) {
                Some((_, mask, force, _)) => {
                    for ((m, f), c) in mask.iter_mut().zip(force.iter_mut()).zip(&candidates) {
                        *m |= c;
                        *f |= c;
                    }
                }
                None => {
                    extra = true;
                    let cached = self.cache.blocks.remove(&bk).unwrap_or_default();
                    jobs.push((bk, candidates, candidates, cached));
                }
            }
        }
        if extra {
            jobs.sort_unstable_by(|a, b| a.0.cmp_xyz(&b.0));
        }
    }

    /// The full part of [`IncrementalMap::update`]: solve every window (as
    /// [`crate::map::VoxelMap::mesh`] does),
    /// keep the plane records, and hand out the polygons whose record changed.
    fn update_full(&mut self, params: &MeshParams) -> MeshDelta {
        let blocks = self.map.sorted_blocks();
        let (runs, _) = self.map.solve_runs(
            &blocks,
            params,
            Vec::with_capacity,
            |out: &mut Vec<(VoxelKey, PlaneRecord)>, k, r| out.push((k, *r)),
        );
        drop(blocks);
        let s = self.map.voxel_size();
        let mut delta = MeshDelta {
            recomputed: self.map.len(),
            full: true,
            ..MeshDelta::default()
        };
        let mut cache: KeyMap<CachedBlock> = KeyMap::default();
        for run in &runs {
            for group in run.chunk_by(|a, b| a.0.block() == b.0.block()) {
                let bk = group[0].0.block();
                let old = self.cache.blocks.get(&bk);
                let mut cached = CachedBlock {
                    records: Vec::with_capacity(group.len()),
                    ..CachedBlock::default()
                };
                for (key, record) in group {
                    // A record whose plane misses the cube has no polygon (as in `mesh`).
                    let Some(polygon) = record.polygon(*key, s) else {
                        continue;
                    };
                    let l = local_of(*key);
                    if old.and_then(|o| o.get(l)) != Some(record) {
                        delta.changed.push((*key, polygon));
                    }
                    cached.push(l, *record);
                }
                cache.insert(bk, cached);
            }
        }
        for (bk, old) in &self.cache.blocks {
            let new = cache.get(bk);
            for l in mask_iter(&old.polygon_mask) {
                if new.and_then(|n| n.get(l)).is_none() {
                    delta.deleted.push(key_at(*bk, l));
                }
            }
        }
        delta.deleted.sort_unstable();
        self.cache = MeshCache {
            blocks: cache,
            params: Some(*params),
        };
        delta
    }
}
