//! Contouring one block of cells, and welding block meshes into one indexed mesh.

use nalgebra::Point3;
use rustc_hash::FxHashMap;

use crate::grid::{local_index, BlockKey, BLOCK};
use crate::table::{corner_offset, edge, face_corners, Table};

/// A grid edge: its lower vertex (global index) and axis.
pub type EdgeKey = ([i64; 3], u8);

/// The contour of one block's cells. Vertices are listed in order of first use by the block's
/// cells (z, y, x order); `shared` marks vertices on edges that cells of other blocks also use.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BlockMesh {
    /// Edge of each vertex.
    pub edges: Vec<EdgeKey>,
    /// Position of each vertex (world frame).
    pub positions: Vec<Point3<f64>>,
    /// Whether the vertex's edge lies on the block's boundary.
    pub shared: Vec<bool>,
    /// Triangles, local vertex indices, counter-clockwise seen from larger field values.
    pub triangles: Vec<[u32; 3]>,
}

/// What a missing sample means and how cells are filtered.
#[derive(Debug, Clone, Copy)]
pub struct ContourParams {
    /// Grid spacing in metres.
    pub h: f64,
    /// Iso level.
    pub iso: f64,
    /// Value of vertices in blocks that were not sampled (`+inf`: outside, NaN: undefined).
    pub missing: f32,
    /// Skip cells whose corner values span more than this (the tangent-plane field jumps where
    /// the nearest point switches between surfaces; a true distance field varies by at most
    /// √3 h over a cell). `None`: no filter.
    pub max_span: Option<f32>,
}

const S: usize = BLOCK as usize + 1;

/// Contour the cells of block `key`. `neighbours[n]` is the field of block `key + (n & 1,
/// (n >> 1) & 1, n >> 2)` (`neighbours[0]` is the block itself), `None` when not sampled.
pub fn contour_block(
    table: &Table,
    key: BlockKey,
    neighbours: &[Option<&[f32]>; 8],
    p: &ContourParams,
) -> BlockMesh {
    let b = BLOCK as usize;
    // Gather the (B+1)^3 samples this block's cells read.
    let mut s = vec![p.missing; S * S * S];
    for z in 0..S {
        for y in 0..S {
            for x in 0..S {
                let n = (x / b) | ((y / b) << 1) | ((z / b) << 2);
                if let Some(f) = neighbours[n] {
                    s[(z * S + y) * S + x] = f[local_index(x % b, y % b, z % b)];
                }
            }
        }
    }
    let mut out = BlockMesh::default();
    let mut slot = vec![u32::MAX; S * S * S * 3];
    let corner_index: [usize; 8] = std::array::from_fn(|c| {
        let o = corner_offset(c);
        (o[2] * S + o[1]) * S + o[0]
    });
    let iso = p.iso;
    for z in 0..b {
        for y in 0..b {
            for x in 0..b {
                let base = (z * S + y) * S + x;
                let v: [f32; 8] = std::array::from_fn(|c| s[base + corner_index[c]]);
                let mut case = 0usize;
                let mut any_nan = false;
                for (c, &val) in v.iter().enumerate() {
                    any_nan |= val.is_nan();
                    if (val as f64) < iso {
                        case |= 1 << c;
                    }
                }
                if case == 0 || case == 255 || any_nan {
                    continue;
                }
                if let Some(span) = p.max_span {
                    let (lo, hi) = v
                        .iter()
                        .fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), &a| {
                            (l.min(a), h.max(a))
                        });
                    if hi - lo > span {
                        continue;
                    }
                }
                let mut bits = 0usize;
                let amb = table.ambiguous[case];
                if amb != 0 {
                    for f in 0..6 {
                        if (amb >> f) & 1 == 0 {
                            continue;
                        }
                        let [c0, c1, c2, c3] = face_corners(f);
                        let a = v[c0] as f64 - iso;
                        let bb = v[c1] as f64 - iso;
                        let c = v[c2] as f64 - iso;
                        let d = v[c3] as f64 - iso;
                        let connected = if a < 0.0 {
                            a * c > bb * d
                        } else {
                            bb * d > a * c
                        };
                        if connected {
                            bits |= 1 << f;
                        }
                    }
                }
                let cell = Cell {
                    key,
                    x,
                    y,
                    z,
                    v: &v,
                    iso,
                    h: p.h,
                };
                let mut centre_ids = [0u32; 4];
                for (j, lp) in table.centers(case, bits).iter().enumerate().take(4) {
                    let mut acc = [0.0f64; 3];
                    for &e in lp {
                        let id = cell.edge_vertex(e as usize, &mut slot, &mut out);
                        let q = out.positions[id as usize];
                        acc[0] += q.x;
                        acc[1] += q.y;
                        acc[2] += q.z;
                    }
                    let n = lp.len().max(1) as f64;
                    centre_ids[j] = out.positions.len() as u32;
                    let g = [
                        key[0] * BLOCK + x as i64,
                        key[1] * BLOCK + y as i64,
                        key[2] * BLOCK + z as i64,
                    ];
                    out.edges.push((g, 3 + j as u8));
                    out.positions
                        .push(Point3::new(acc[0] / n, acc[1] / n, acc[2] / n));
                    out.shared.push(false);
                }
                for tri in table.triangles(case, bits) {
                    let mut idx = [0u32; 3];
                    for (k, &e) in tri.iter().enumerate() {
                        idx[k] = if e >= 12 {
                            centre_ids[(e as usize - 12).min(3)]
                        } else {
                            cell.edge_vertex(e as usize, &mut slot, &mut out)
                        };
                    }
                    out.triangles.push(idx);
                }
            }
        }
    }
    out
}

/// Weld block meshes (in the given order, which must be canonical, e.g. sorted by key) into one
/// indexed mesh: a vertex on an edge used by several blocks appears once.
pub fn weld<'a>(
    blocks: impl IntoIterator<Item = &'a BlockMesh>,
) -> (Vec<Point3<f64>>, Vec<[u32; 3]>) {
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    let mut map: FxHashMap<EdgeKey, u32> = FxHashMap::default();
    let mut local = Vec::new();
    for bm in blocks {
        local.clear();
        for i in 0..bm.positions.len() {
            let id = if bm.shared[i] {
                *map.entry(bm.edges[i]).or_insert_with(|| {
                    vertices.push(bm.positions[i]);
                    vertices.len() as u32 - 1
                })
            } else {
                vertices.push(bm.positions[i]);
                vertices.len() as u32 - 1
            };
            local.push(id);
        }
        triangles.extend(bm.triangles.iter().map(|t| {
            [
                local[t[0] as usize],
                local[t[1] as usize],
                local[t[2] as usize],
            ]
        }));
    }
    (vertices, triangles)
}

/// One cell being contoured.
struct Cell<'a> {
    key: BlockKey,
    x: usize,
    y: usize,
    z: usize,
    v: &'a [f32; 8],
    iso: f64,
    h: f64,
}

impl Cell<'_> {
    /// The block-local vertex on cell edge `e`, created on first use.
    #[inline]
    fn edge_vertex(&self, e: usize, slot: &mut [u32], out: &mut BlockMesh) -> u32 {
        let b = BLOCK as usize;
        let (axis, bc) = edge(e);
        let o = corner_offset(bc);
        let (lx, ly, lz) = (self.x + o[0], self.y + o[1], self.z + o[2]);
        let sl = ((lz * S + ly) * S + lx) * 3 + axis;
        if slot[sl] == u32::MAX {
            slot[sl] = out.positions.len() as u32;
            let va = self.v[bc] as f64;
            let vb = self.v[bc | (1 << axis)] as f64;
            let mut t = (self.iso - va) / (vb - va);
            if t.is_nan() {
                t = 0.5;
            }
            let t = t.clamp(1e-7, 1.0 - 1e-7);
            let key = self.key;
            let g = [
                key[0] * BLOCK + lx as i64,
                key[1] * BLOCK + ly as i64,
                key[2] * BLOCK + lz as i64,
            ];
            let h = self.h;
            let mut pos = [g[0] as f64 * h, g[1] as f64 * h, g[2] as f64 * h];
            pos[axis] = (g[axis] as f64 + t) * h;
            let l = [lx, ly, lz];
            let shared = (0..3).any(|a| a != axis && (l[a] == 0 || l[a] == b));
            out.edges.push((g, axis as u8));
            out.positions.push(Point3::new(pos[0], pos[1], pos[2]));
            out.shared.push(shared);
        }
        slot[sl]
    }
}
