//! The mesher state shared by the batch and the incremental paths: points, normals, the sparse
//! block field and the per-block meshes.

use std::collections::BTreeMap;
use std::time::Instant;

use mb_core::{MeshError, PhaseTimings, Rgb, TriangleMesh};
use rayon::prelude::*;
use rustc_hash::{FxHashMap, FxHashSet};

use crate::config::{FieldKind, MarchingCubesConfig};
use crate::contour::{contour_block, weld, BlockMesh};
use crate::field::{
    build_tree, canonical_knn, pca_normal, sample_signed, sample_signed_splat, sample_unsigned,
    Buckets, NormalSet, Tree,
};
use crate::grid::BLOCK;
use crate::grid::{activate, BlockKey, WorkEstimate, MAX_INDEX};
use crate::table::table;
use crate::unsigned_splat::{sample_unsigned_splat, ReachBuckets};

const NAME: &str = "marching-cubes";

/// Bytes of per-point state: position, origin, tree copy and index (unsigned); plus normal and
/// normal-tree copy (signed).
fn per_point_bytes(kind: FieldKind) -> usize {
    match kind {
        FieldKind::Unsigned => 24 + 32 + 32,
        FieldKind::Signed => 24 + 32 + 32 + 32 + 36,
    }
}

/// Counters of the last update.
#[derive(Debug, Clone, Default)]
pub(crate) struct UpdateReport {
    pub timings: PhaseTimings,
    pub sampled_blocks: usize,
    pub contoured_blocks: usize,
}

/// Mesher state.
pub(crate) struct Engine {
    pub cfg: MarchingCubesConfig,
    pub points: Vec<[f64; 3]>,
    /// Viewpoint per point (its scan's sensor origin, or the world origin).
    pub viewpoints: Vec<[f64; 3]>,
    pub normals: Vec<Option<[f64; 3]>>,
    /// RGB per point while every inserted scan had colour (`None` from the first without).
    pub colors: Option<Vec<Rgb>>,
    pub fields: FxHashMap<BlockKey, Box<[f32]>>,
    pub meshes: BTreeMap<BlockKey, BlockMesh>,
    /// All points listed under the blocks they reach (unsigned field, splat path).
    buckets: ReachBuckets,
    /// Points from this index on are not yet in the field.
    pending_from: usize,
    /// Blocks touched by pending points (unsigned field; computed at insert for the estimate).
    pending_blocks: FxHashSet<BlockKey>,
}

impl Engine {
    pub fn new(cfg: MarchingCubesConfig) -> Self {
        Self {
            cfg,
            points: Vec::new(),
            viewpoints: Vec::new(),
            normals: Vec::new(),
            colors: Some(Vec::new()),
            fields: FxHashMap::default(),
            meshes: BTreeMap::new(),
            buckets: ReachBuckets::default(),
            pending_from: 0,
            pending_blocks: FxHashSet::default(),
        }
    }

    /// Distance from a point within which grid vertices may change when the point is added.
    fn reach(&self) -> f64 {
        match self.cfg.field {
            FieldKind::Unsigned => self.cfg.band(),
            FieldKind::Signed => self.cfg.max_distance,
        }
    }

    /// Add points (world frame). Refuses, without changing the state, when the estimated memory
    /// exceeds the limit.
    pub fn insert(
        &mut self,
        points: &[nalgebra::Point3<f64>],
        colors: Option<&[Rgb]>,
        sensor: Option<nalgebra::Point3<f64>>,
    ) -> Result<(), MeshError> {
        let h = self.cfg.grid_spacing;
        if let Some(p) = points.iter().find(|p| {
            !(p.x.abs() / h < MAX_INDEX && p.y.abs() / h < MAX_INDEX && p.z.abs() / h < MAX_INDEX)
        }) {
            return Err(MeshError::invalid(
                "grid_spacing",
                h,
                format!(
                    "point ({}, {}, {}) is too far from the origin for this spacing (or not finite); shift the cloud to a local origin",
                    p.x, p.y, p.z
                ),
            ));
        }
        let new: Vec<[f64; 3]> = points.iter().map(|p| [p.x, p.y, p.z]).collect();
        // Estimate before allocating anything large.
        let limit_bytes = self.cfg.max_memory_mb.saturating_mul(1 << 20);
        let reach = match self.cfg.field {
            FieldKind::Unsigned => self.cfg.band(),
            // New normals may also change old points' normals within normal_radius.
            FieldKind::Signed => self.cfg.max_distance + self.cfg.normal_radius,
        };
        let per_block = crate::grid::FIELD_BYTES_PER_BLOCK
            + crate::grid::MESH_BYTES_PER_BLOCK
            + crate::grid::OVERHEAD_BYTES_PER_BLOCK;
        let point_bytes = (self.points.len() + new.len()) * per_point_bytes(self.cfg.field);
        let block_limit = limit_bytes.saturating_sub(point_bytes) / per_block;
        let mut touched = std::mem::take(&mut self.pending_blocks);
        let before = touched.clone();
        let existing_new = |t: &FxHashSet<BlockKey>, f: &FxHashMap<BlockKey, Box<[f32]>>| {
            t.iter().filter(|k| !f.contains_key(*k)).count()
        };
        let ok = activate(
            new.iter(),
            reach,
            h,
            &mut touched,
            block_limit.saturating_sub(self.fields.len()),
        );
        let total_blocks = self.fields.len() + existing_new(&touched, &self.fields);
        let est = WorkEstimate::from_counts(
            total_blocks,
            self.points.len() + new.len(),
            per_point_bytes(self.cfg.field),
            ok,
        );
        if !ok || est.total_bytes > limit_bytes {
            self.pending_blocks = before;
            return Err(self.cfg.resource_error(&est, &new));
        }
        self.pending_blocks = if self.cfg.field == FieldKind::Unsigned {
            touched
        } else {
            FxHashSet::default()
        };
        let vp = sensor.map(|s| [s.x, s.y, s.z]).unwrap_or([0.0; 3]);
        self.viewpoints.extend(std::iter::repeat_n(vp, new.len()));
        self.normals.extend(std::iter::repeat_n(None, new.len()));
        match (self.colors.as_mut(), colors) {
            (Some(all), Some(c)) if c.len() == new.len() => all.extend_from_slice(c),
            _ if new.is_empty() => {}
            _ => self.colors = None,
        }
        self.points.extend(new);
        Ok(())
    }

    /// Bring the field and meshes up to date with every inserted point.
    pub fn update(&mut self) -> Result<UpdateReport, MeshError> {
        let mut rep = UpdateReport::default();
        if self.pending_from == self.points.len() {
            return Ok(rep);
        }
        let tab = table().map_err(|message| MeshError::Failed {
            mesher: NAME.into(),
            message,
        })?;
        let h = self.cfg.grid_spacing;
        let t0 = Instant::now();
        let band = self.cfg.band();
        // Splat when every point within reach of a block lies in its 27-neighbourhood; the k-d
        // tree otherwise (and always for the signed field's normals).
        let splat_unsigned = self.cfg.field == FieldKind::Unsigned && band <= BLOCK as f64 * h;
        let tree = if splat_unsigned {
            self.buckets.add(
                &self.points,
                self.pending_from as u32..self.points.len() as u32,
                band,
                h,
            );
            None
        } else {
            build_tree(&self.points)?
        };
        rep.timings.push("tree", t0.elapsed());
        let touched: Vec<BlockKey> = match self.cfg.field {
            FieldKind::Unsigned => {
                let t0 = Instant::now();
                let mut keys: Vec<BlockKey> = std::mem::take(&mut self.pending_blocks)
                    .into_iter()
                    .collect();
                keys.sort_unstable();
                let points = &self.points;
                let buckets = &self.buckets;
                let tree = tree.as_ref();
                let computed: Vec<(BlockKey, Vec<f32>)> = keys
                    .par_iter()
                    .map(|&k| {
                        let f = match tree {
                            Some(t) => sample_unsigned(t, k, h, band),
                            None => sample_unsigned_splat(points, buckets, k, h, band),
                        };
                        (k, f)
                    })
                    .collect();
                for (k, f) in computed {
                    if f.iter().all(|v| *v == f32::INFINITY) {
                        self.fields.remove(&k);
                    } else {
                        self.fields.insert(k, f.into_boxed_slice());
                    }
                }
                rep.timings.push("field", t0.elapsed());
                keys
            }
            FieldKind::Signed => {
                let Some(tree) = tree else { return Ok(rep) };
                self.update_signed(&tree, &mut rep)?
            }
        };
        rep.sampled_blocks = touched.len();
        // Re-contour touched blocks and their -1 neighbours (their cells read touched vertices).
        let t0 = Instant::now();
        let mut redo: FxHashSet<BlockKey> = FxHashSet::default();
        for k in &touched {
            for n in 0..8i64 {
                let nk = [k[0] - (n & 1), k[1] - ((n >> 1) & 1), k[2] - (n >> 2)];
                if self.fields.contains_key(&nk) {
                    redo.insert(nk);
                } else {
                    // Not sampled (or dropped as empty): its cells cannot produce triangles.
                    self.meshes.remove(&nk);
                }
            }
        }
        let mut redo: Vec<BlockKey> = redo.into_iter().collect();
        redo.sort_unstable();
        let params = self.cfg.contour_params();
        let fields = &self.fields;
        let results: Vec<(BlockKey, BlockMesh)> = redo
            .par_iter()
            .map(|&k| {
                let nb: [Option<&[f32]>; 8] = std::array::from_fn(|n| {
                    let n = n as i64;
                    fields
                        .get(&[k[0] + (n & 1), k[1] + ((n >> 1) & 1), k[2] + (n >> 2)])
                        .map(|b| &b[..])
                });
                (k, contour_block(tab, k, &nb, &params))
            })
            .collect();
        rep.contoured_blocks = results.len();
        for (k, m) in results {
            if m.triangles.is_empty() {
                self.meshes.remove(&k);
            } else {
                self.meshes.insert(k, m);
            }
        }
        rep.timings.push("contour", t0.elapsed());
        self.pending_from = self.points.len();
        Ok(rep)
    }

    fn update_signed(
        &mut self,
        tree: &Tree,
        rep: &mut UpdateReport,
    ) -> Result<Vec<BlockKey>, MeshError> {
        let h = self.cfg.grid_spacing;
        let t0 = Instant::now();
        let nr = self.cfg.normal_radius;
        let k = self.cfg.normal_k;
        let start = self.pending_from;
        // Points whose neighbourhood may have changed: the new ones, and old ones within
        // normal_radius of a new one (a superset via cells of edge normal_radius).
        let mut affected: Vec<usize> = Vec::new();
        if start > 0 {
            let cell = |p: &[f64; 3]| {
                [
                    (p[0] / nr).floor() as i64,
                    (p[1] / nr).floor() as i64,
                    (p[2] / nr).floor() as i64,
                ]
            };
            let mut marked: FxHashSet<[i64; 3]> = FxHashSet::default();
            for p in &self.points[start..] {
                let c = cell(p);
                for dz in -1..=1 {
                    for dy in -1..=1 {
                        for dx in -1..=1 {
                            marked.insert([c[0] + dx, c[1] + dy, c[2] + dz]);
                        }
                    }
                }
            }
            affected.extend((0..start).filter(|&i| marked.contains(&cell(&self.points[i]))));
        }
        affected.extend(start..self.points.len());
        let points = &self.points;
        let viewpoints = &self.viewpoints;
        let fresh: Vec<Option<[f64; 3]>> = affected
            .par_iter()
            .map(|&i| {
                let nbrs = canonical_knn(tree, points, i, k, nr);
                pca_normal(points, &nbrs, viewpoints[i])
            })
            .collect();
        let mut changed: Vec<[f64; 3]> = Vec::new();
        for (&i, n) in affected.iter().zip(fresh) {
            let differs = match (self.normals[i], n) {
                (Some(a), Some(b)) => a.map(f64::to_bits) != b.map(f64::to_bits),
                (None, None) => false,
                _ => true,
            };
            if differs {
                changed.push(self.points[i]);
                self.normals[i] = n;
            }
        }
        let index: Vec<u32> = (0..self.points.len() as u32)
            .filter(|&i| self.normals[i as usize].is_some())
            .collect();
        let npos: Vec<[f64; 3]> = index.iter().map(|&i| self.points[i as usize]).collect();
        let maxd = self.cfg.max_distance;
        let splat = maxd <= BLOCK as f64 * h;
        let mut nbuckets = Buckets::default();
        let ntree = if splat {
            nbuckets.add(&self.points, index.iter().copied(), h);
            None
        } else {
            build_tree(&npos)?
        };
        rep.timings.push("normals", t0.elapsed());
        let t0 = Instant::now();
        let mut set: FxHashSet<BlockKey> = FxHashSet::default();
        activate(changed.iter(), self.reach(), h, &mut set, usize::MAX);
        let mut keys: Vec<BlockKey> = set.into_iter().collect();
        keys.sort_unstable();
        match (ntree.is_some() || splat) && !index.is_empty() {
            true => {
                let ns = NormalSet {
                    tree: ntree.as_ref(),
                    index: &index,
                    points: &self.points,
                    normals: &self.normals,
                };
                let nb = &nbuckets;
                let computed: Vec<(BlockKey, Vec<f32>)> = keys
                    .par_iter()
                    .map(|&k| {
                        let f = if splat {
                            sample_signed_splat(&ns, nb, k, h, maxd)
                        } else {
                            sample_signed(&ns, k, h, maxd)
                        };
                        (k, f)
                    })
                    .collect();
                for (k, f) in computed {
                    if f.iter().all(|v| v.is_nan()) {
                        self.fields.remove(&k);
                    } else {
                        self.fields.insert(k, f.into_boxed_slice());
                    }
                }
            }
            false => {
                for k in &keys {
                    self.fields.remove(k);
                }
            }
        }
        rep.timings.push("field", t0.elapsed());
        Ok(keys)
    }

    /// The welded mesh of all blocks, in block-key order, with face normals.
    pub fn mesh(&self) -> TriangleMesh {
        let (vertices, triangles) = weld(self.meshes.values());
        let mut m = TriangleMesh {
            vertices,
            triangles,
            ..TriangleMesh::default()
        };
        m.face_normals = Some(m.computed_face_normals());
        m
    }

    /// [`Engine::mesh`] with face colours from the input points when they all had colour
    /// (see [`crate::color`]).
    ///
    /// # Errors
    /// As [`crate::color::nearest_point_colors`].
    pub fn colored_mesh(&self) -> Result<TriangleMesh, MeshError> {
        let mut m = self.mesh();
        if let Some(colors) = &self.colors {
            m.face_colors = crate::color::nearest_point_colors(&m, &self.points, colors)?;
        }
        Ok(m)
    }

    /// Number of points carrying a normal (signed field).
    pub fn normal_count(&self) -> usize {
        self.normals.iter().filter(|n| n.is_some()).count()
    }
}
