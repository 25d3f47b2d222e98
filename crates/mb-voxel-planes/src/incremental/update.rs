//! Incremental meshing: re-solve the windows around the changed voxels.

use rayon::prelude::*;

use crate::block::{key_at, local_of, mask_iter, split_local, Block, Mask};
use crate::incremental::affected::affected;
use crate::incremental::cache::{CachedBlock, MeshCache};
use crate::incremental::cache_update::CacheUpdate;
use crate::incremental::delta::MeshDelta;
use crate::key::{KeyMap, VoxelKey};
use crate::map::VoxelMap;
use crate::mesh::params::MeshParams;
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::solve_block::{solve_block, SolveScratch};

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

impl VoxelMap {
    /// Re-mesh what changed since the last update and return the delta. The first update (or
    /// one with different parameters, or after `load`/`coarsen`) re-meshes everything. After
    /// it, [`VoxelMap::polygons`] equals `self.mesh(params).polygons` exactly.
    ///
    /// Only the windows that may contain a changed voxel are re-solved: the changed voxels
    /// become per-block bit masks, dilated by the window's reach with word shifts, and each
    /// affected block is solved like the batch path does, against its cached plane records.
    pub fn update(&mut self, params: &MeshParams) -> MeshDelta {
        let dirty = self.take_dirty();
        let same_params = self.cache.params.as_ref() == Some(params);
        match dirty {
            Some(d) if same_params && d.len() * 4 <= self.len() => self.update_dirty(d, params),
            _ => self.update_full(params),
        }
    }

    /// The incremental part of [`VoxelMap::update`]: re-solve the windows around `dirty`.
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
        let jobs: Vec<(VoxelKey, Mask, CachedBlock)> = affected(blocks, params.window)
            .into_iter()
            .map(|(bk, m)| {
                let cached = self.cache.blocks.remove(&bk).unwrap_or_default();
                (bk, m, cached)
            })
            .collect();
        let this = &*self;
        let masks = &masks;
        let empty = Block::default();
        // One run of consecutive blocks per thread appends its polygons to one delta (in block
        // order); the runs are joined in order, so a polygon is copied at most once, and not
        // at all on one thread (the delta of a sparse 100k-point scan is ~11 MB). Each run
        // reserves room for its share of the voxels it may re-solve.
        let run = run_len(jobs.len());
        let bound: usize = jobs
            .iter()
            .map(|(bk, m, _)| {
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
                |(mut delta, mut blocks, mut bufs), (bk, m, cached)| {
                    let block = this.block(bk).unwrap_or(&empty);
                    let mut up = CacheUpdate::new(bk, this.voxel_size(), cached, &mut delta);
                    let solved = solve_block(
                        this,
                        bk,
                        block,
                        &m,
                        params,
                        Some(masks),
                        None,
                        &mut bufs,
                        &mut [0.0; 3],
                        |l, p| up.put(l, p),
                    );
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

    fn update_full(&mut self, params: &MeshParams) -> MeshDelta {
        let polys = self.mesh(params).polygons;
        let mut delta = MeshDelta {
            recomputed: self.len(),
            full: true,
            ..MeshDelta::default()
        };
        let mut cache: KeyMap<CachedBlock> = KeyMap::default();
        for group in polys.chunk_by(|a, b| a.key.block() == b.key.block()) {
            let bk = group[0].key.block();
            let old = self.cache.blocks.get(&bk);
            let stats = self.block(bk);
            let mut pb = CachedBlock {
                polygon_mask: [0; 8],
                records: Vec::with_capacity(group.len()),
            };
            for p in group {
                let l = local_of(p.key);
                let own = stats.and_then(|b| b.get(l));
                let Some(r) = own.and_then(|own| PlaneRecord::of_polygon(p, own)) else {
                    continue; // cannot happen: every polygon's voxel is occupied
                };
                if old.and_then(|o| o.get(l)) != Some(&r) {
                    delta.changed.push((p.key, *p));
                }
                pb.push(l, r);
            }
            cache.insert(bk, pb);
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
