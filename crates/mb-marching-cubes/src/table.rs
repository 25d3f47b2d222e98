//! The marching-cubes case table: all 256 corner configurations, derived (not typed in) from one
//! rule per cube face, with the face ambiguity resolved by the asymptotic decider.
//!
//! # Conventions (cell-local)
//! - Corner `c` (0..8) sits at offset `(c & 1, (c >> 1) & 1, (c >> 2) & 1)`; bit `c` of the case
//!   index is set when corner `c` is *inside* (`value < iso`).
//! - Edge `e = 4 * axis + j` runs along `axis` from its base corner (bit `axis` clear, the other two
//!   axes' bits taken from `j`, lower axis first) to the base corner with bit `axis` set.
//! - Face `f = 2 * axis + side` holds the corners whose bit `axis` equals `side`; its corners in
//!   canonical order are `(u, v) = (0,0), (1,0), (1,1), (0,1)` over the two other axes in
//!   increasing order. The canonical order is the same for the two cells sharing the face, so the
//!   ambiguity decision computed from it is the same in both.
//!
//! # Derivation
//! For every case and every choice of the six face decisions (`256 × 64` configurations):
//! 1. each face with two crossing edges gets one segment joining them; a face with four crossing
//!    edges (an *ambiguous* face: diagonal corners agree) gets two segments which either cut off
//!    the two outside corners (decision bit set: the inside corners are *connected* across the
//!    face) or the two inside corners (bit clear: *separated*);
//! 2. each segment is directed so that `face_normal × direction` points towards the outside
//!    corners: then the triangles of the two cells sharing a face use that segment in opposite
//!    directions, which makes the winding consistent across cells;
//! 3. the directed segments form closed loops (every crossing edge lies on two faces, so it has
//!    one incoming and one outgoing segment);
//! 4. each loop is triangulated by a minimum-length triangulation whose diagonals never join two
//!    vertices lying on one face (such a diagonal would lie in the face and could be used by the
//!    neighbouring cell too, giving an edge shared by four triangles).
//!
//! Steps 1–2 depend only on the face's four corner states and its decision bit, so adjacent cells
//! produce the same segments on their shared face; with step 4, every triangle edge is either a
//! face segment (one triangle in each of the two cells) or a loop diagonal (two triangles in one
//! cell). A closed field therefore gives a closed, consistently wound (oriented 2-manifold by
//! edge count) mesh. The tests check this exhaustively for all configurations.
//!
//! The contouring code resolves an ambiguous face with the asymptotic decider (Nielson & Hamann
//! 1991): the bilinear interpolant of the face's four values has a saddle; the inside corners are
//! connected when the saddle value is inside. With values shifted by `iso`, that is
//! `inside_a * inside_b > outside_a * outside_b`.

use std::sync::OnceLock;

/// Number of configurations: 256 cases × 64 face-decision patterns.
pub(crate) const CONFIGS: usize = 256 * 64;

/// Local corner offsets.
pub(crate) const fn corner_offset(c: usize) -> [usize; 3] {
    [c & 1, (c >> 1) & 1, (c >> 2) & 1]
}

/// The two axes other than `axis`, in increasing order.
pub(crate) const fn other_axes(axis: usize) -> (usize, usize) {
    match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

/// Edge `e`: `(axis, base corner)`.
pub(crate) const fn edge(e: usize) -> (usize, usize) {
    let axis = e / 4;
    let j = e % 4;
    let (u, v) = other_axes(axis);
    (axis, ((j & 1) << u) | ((j >> 1) << v))
}

/// The four corners of face `f` in canonical order.
pub(crate) const fn face_corners(f: usize) -> [usize; 4] {
    let axis = f / 2;
    let side = f % 2;
    let (u, v) = other_axes(axis);
    let s = side << axis;
    [s, s | (1 << u), s | (1 << u) | (1 << v), s | (1 << v)]
}

/// Whether edge `e` lies on face `f`.
const fn edge_on_face(e: usize, f: usize) -> bool {
    if e >= 12 {
        return false; // a cell-interior centre vertex
    }
    let (ea, base) = edge(e);
    let fa = f / 2;
    ea != fa && ((base >> fa) & 1) == f % 2
}

/// Whether two edges lie on a common face.
fn share_face(a: usize, b: usize) -> bool {
    (0..6).any(|f| edge_on_face(a, f) && edge_on_face(b, f))
}

/// The derived table.
pub(crate) struct Table {
    /// `offsets[i]..offsets[i + 1]` indexes `tris` for configuration `i = case * 64 + face_bits`.
    offsets: Vec<u32>,
    /// Triangles as cell edge indices, counter-clockwise seen from the outside (larger values).
    tris: Vec<[u8; 3]>,
    /// Per case, a bit mask of its ambiguous faces.
    pub(crate) ambiguous: [u8; 256],
    /// `center_offsets[i]..center_offsets[i + 1]` indexes `centers` for configuration `i`.
    center_offsets: Vec<u32>,
    /// Loops triangulated as a fan around an extra vertex at their centroid; triangle index
    /// `12 + j` refers to the configuration's `j`-th centre.
    centers: Vec<Vec<u8>>,
}

impl Table {
    /// The triangles of a configuration.
    #[inline]
    pub(crate) fn triangles(&self, case: usize, face_bits: usize) -> &[[u8; 3]] {
        let i = case * 64 + face_bits;
        &self.tris[self.offsets[i] as usize..self.offsets[i + 1] as usize]
    }

    /// The loops (cell edge indices) whose centroids are the configuration's extra vertices.
    #[inline]
    pub(crate) fn centers(&self, case: usize, face_bits: usize) -> &[Vec<u8>] {
        let i = case * 64 + face_bits;
        &self.centers[self.center_offsets[i] as usize..self.center_offsets[i + 1] as usize]
    }
}

static TABLE: OnceLock<Result<Table, String>> = OnceLock::new();

/// The table, derived on first use (about a millisecond).
pub(crate) fn table() -> Result<&'static Table, String> {
    TABLE.get_or_init(build).as_ref().map_err(Clone::clone)
}

fn inside(case: usize, c: usize) -> bool {
    (case >> c) & 1 == 1
}

/// Whether face `f` is ambiguous in `case`.
pub(crate) fn face_ambiguous(case: usize, f: usize) -> bool {
    let [a, b, c, d] = face_corners(f).map(|k| inside(case, k));
    a == c && b == d && a != b
}

fn midpoint(e: usize) -> [f64; 3] {
    let (axis, base) = edge(e);
    let o = corner_offset(base);
    let mut p = [o[0] as f64, o[1] as f64, o[2] as f64];
    p[axis] = 0.5;
    p
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The directed segments of face `f` for a case and the face's decision bit.
pub(crate) fn face_segments(case: usize, f: usize, connected: bool) -> Vec<(usize, usize)> {
    let crossing: Vec<usize> = (0..12)
        .filter(|&e| edge_on_face(e, f))
        .filter(|&e| {
            let (axis, base) = edge(e);
            inside(case, base) != inside(case, base | (1 << axis))
        })
        .collect();
    let axis = f / 2;
    let mut normal = [0.0; 3];
    normal[axis] = if f % 2 == 1 { 1.0 } else { -1.0 };
    // Pairs of edges with the corner used to orient each pair.
    let mut pairs: Vec<(usize, usize, usize)> = Vec::new();
    if crossing.len() == 2 {
        let (p, q) = (crossing[0], crossing[1]);
        // Orient against the face corner farthest from the segment's line.
        let (mp, mq) = (midpoint(p), midpoint(q));
        let side = cross(normal, sub(mq, mp));
        let best = face_corners(f)
            .into_iter()
            .max_by(|&a, &b| {
                let da = dot(side, sub(corner_pos(a), mp)).abs();
                let db = dot(side, sub(corner_pos(b), mp)).abs();
                da.total_cmp(&db)
            })
            .unwrap_or(0);
        pairs.push((p, q, best));
    } else if crossing.len() == 4 {
        let corners = face_corners(f);
        for &c in &corners {
            let cut = if connected {
                !inside(case, c)
            } else {
                inside(case, c)
            };
            if !cut {
                continue;
            }
            // The two face edges at corner c.
            let at_c: Vec<usize> = crossing
                .iter()
                .copied()
                .filter(|&e| {
                    let (ea, base) = edge(e);
                    base == c || (base | (1 << ea)) == c
                })
                .collect();
            if at_c.len() == 2 {
                pairs.push((at_c[0], at_c[1], c));
            }
        }
    }
    pairs
        .into_iter()
        .map(|(p, q, c)| {
            let (mp, mq) = (midpoint(p), midpoint(q));
            let side = dot(cross(normal, sub(mq, mp)), sub(corner_pos(c), mp));
            // `normal × d` must point towards the outside corners.
            let c_outside = !inside(case, c);
            if (side > 0.0) == c_outside {
                (p, q)
            } else {
                (q, p)
            }
        })
        .collect()
}

fn corner_pos(c: usize) -> [f64; 3] {
    let o = corner_offset(c);
    [o[0] as f64, o[1] as f64, o[2] as f64]
}

/// Minimum-length triangulation of a loop with forbidden diagonals (O(n³) dynamic programme).
fn triangulate(lp: &[usize]) -> Option<Vec<[u8; 3]>> {
    let n = lp.len();
    if n < 3 {
        return None;
    }
    let weight = |i: usize, j: usize| -> f64 {
        if j == i + 1 || (i == 0 && j == n - 1) {
            0.0
        } else if share_face(lp[i], lp[j]) {
            f64::INFINITY
        } else {
            let d = sub(midpoint(lp[i]), midpoint(lp[j]));
            dot(d, d).sqrt()
        }
    };
    let mut cost = vec![vec![0.0f64; n]; n];
    let mut split = vec![vec![usize::MAX; n]; n];
    for len in 2..n {
        for i in 0..n - len {
            let j = i + len;
            let mut best = f64::INFINITY;
            #[allow(clippy::needless_range_loop)]
            for k in i + 1..j {
                let c = cost[i][k] + cost[k][j] + weight(i, k) + weight(k, j);
                if c < best {
                    best = c;
                    split[i][j] = k;
                }
            }
            cost[i][j] = best;
        }
    }
    if !cost[0][n - 1].is_finite() {
        return None;
    }
    let mut out = Vec::new();
    let mut stack = vec![(0usize, n - 1)];
    while let Some((i, j)) = stack.pop() {
        if j < i + 2 {
            continue;
        }
        let k = split[i][j];
        out.push([lp[i] as u8, lp[k] as u8, lp[j] as u8]);
        stack.push((i, k));
        stack.push((k, j));
    }
    out.sort_unstable();
    Some(out)
}

/// Triangles (cell edge indices; `12 + j` is centre `j`) and centre loops of a configuration.
type Configuration = (Vec<[u8; 3]>, Vec<Vec<u8>>);

/// Triangles of one configuration, and the loops that needed a centre vertex.
pub(crate) fn configuration(case: usize, face_bits: usize) -> Result<Configuration, String> {
    let mut next = [usize::MAX; 12];
    let mut incoming = [0u8; 12];
    for f in 0..6 {
        for (p, q) in face_segments(case, f, (face_bits >> f) & 1 == 1) {
            if next[p] != usize::MAX {
                return Err(format!("case {case}: edge {p} has two outgoing segments"));
            }
            next[p] = q;
            incoming[q] += 1;
        }
    }
    let mut tris = Vec::new();
    let mut centers: Vec<Vec<u8>> = Vec::new();
    let mut seen = [false; 12];
    for start in 0..12 {
        if next[start] == usize::MAX || seen[start] {
            continue;
        }
        let mut lp = Vec::new();
        let mut e = start;
        while !seen[e] {
            seen[e] = true;
            lp.push(e);
            e = next[e];
            if e == usize::MAX {
                return Err(format!("case {case}: open loop"));
            }
        }
        if e != start {
            return Err(format!("case {case}: loop does not close"));
        }
        match triangulate(&lp) {
            Some(t) => tris.extend(t),
            None => {
                // Every triangulation needs a diagonal inside a face: fan around a new vertex
                // at the loop's centroid instead (its edges are interior to the cell).
                let c = (12 + centers.len()) as u8;
                for i in 0..lp.len() {
                    tris.push([c, lp[i] as u8, lp[(i + 1) % lp.len()] as u8]);
                }
                centers.push(lp.iter().map(|&e| e as u8).collect());
            }
        }
    }
    if incoming
        .iter()
        .zip(next.iter())
        .any(|(&i, &n)| (i == 1) != (n != usize::MAX) || i > 1)
    {
        return Err(format!("case {case}: inconsistent segment directions"));
    }
    Ok((tris, centers))
}

fn build() -> Result<Table, String> {
    let mut offsets = Vec::with_capacity(CONFIGS + 1);
    let mut tris = Vec::new();
    let mut ambiguous = [0u8; 256];
    let mut center_offsets = Vec::with_capacity(CONFIGS + 1);
    let mut centers = Vec::new();
    for (case, amb) in ambiguous.iter_mut().enumerate() {
        *amb = (0..6)
            .filter(|&f| face_ambiguous(case, f))
            .fold(0u8, |m, f| m | (1 << f));
        // Only the ambiguous faces' bits matter: derive each distinct configuration once.
        let mut derived: [Option<Configuration>; 64] = std::array::from_fn(|_| None);
        for face_bits in 0..64 {
            offsets.push(tris.len() as u32);
            center_offsets.push(centers.len() as u32);
            let bits = face_bits & *amb as usize;
            let (t, c) = match &derived[bits] {
                Some(config) => config,
                None => derived[bits].insert(configuration(case, bits)?),
            };
            tris.extend_from_slice(t);
            centers.extend(c.iter().cloned());
        }
    }
    offsets.push(tris.len() as u32);
    center_offsets.push(centers.len() as u32);
    Ok(Table {
        offsets,
        tris,
        ambiguous,
        center_offsets,
        centers,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    fn crossing(case: usize) -> Vec<usize> {
        (0..12)
            .filter(|&e| {
                let (a, b) = edge(e);
                inside(case, b) != inside(case, b | (1 << a))
            })
            .collect()
    }

    #[test]
    fn conventions() {
        // Every edge joins two corners differing in its axis bit; 4 edges per face.
        for e in 0..12 {
            let (a, b) = edge(e);
            assert_eq!((b >> a) & 1, 0);
        }
        for f in 0..6 {
            assert_eq!((0..12).filter(|&e| edge_on_face(e, f)).count(), 4);
            let c = face_corners(f);
            // Canonical order walks around the face: consecutive corners differ in one bit.
            for i in 0..4 {
                assert_eq!((c[i] ^ c[(i + 1) % 4]).count_ones(), 1);
            }
        }
    }

    /// Every configuration: crossing edges all used; face segments used once, in the face rule's
    /// direction; other edges used once in each direction; no diagonal inside a face.
    #[test]
    fn every_configuration_is_a_consistent_closed_piece() {
        let t = table().unwrap();
        let mut nonempty = 0;
        for case in 0..256 {
            let amb = t.ambiguous[case] as usize;
            for bits in 0..64 {
                if bits & !amb != 0 {
                    assert_eq!(t.triangles(case, bits), t.triangles(case, bits & amb));
                    continue;
                }
                let tris = t.triangles(case, bits);
                let cr = crossing(case);
                if case == 0 || case == 255 {
                    assert!(tris.is_empty());
                    continue;
                }
                nonempty += 1;
                let mut used: Vec<usize> = tris
                    .iter()
                    .flatten()
                    .map(|&e| e as usize)
                    .filter(|&e| e < 12)
                    .collect();
                used.sort_unstable();
                used.dedup();
                assert_eq!(used, cr, "case {case}");
                let mut directed: BTreeMap<(usize, usize), i32> = BTreeMap::new();
                for tri in tris {
                    assert!(tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]);
                    for i in 0..3 {
                        let (a, b) = (tri[i] as usize, tri[(i + 1) % 3] as usize);
                        *directed.entry((a, b)).or_default() += 1;
                    }
                }
                let mut segs = BTreeMap::new();
                for f in 0..6 {
                    for s in face_segments(case, f, (bits >> f) & 1 == 1) {
                        segs.insert(s, f);
                    }
                }
                for (&(a, b), &n) in &directed {
                    assert_eq!(n, 1, "case {case}: directed edge {a}->{b} used {n} times");
                    if segs.contains_key(&(a, b)) {
                        assert!(!directed.contains_key(&(b, a)), "case {case}");
                    } else {
                        assert!(
                            directed.contains_key(&(b, a)),
                            "case {case}/{bits}: interior edge {a}-{b} on one triangle only"
                        );
                        assert!(
                            !share_face(a, b),
                            "case {case}: diagonal {a}-{b} lies in a face"
                        );
                    }
                }
                for s in segs.keys() {
                    assert!(
                        directed.contains_key(s),
                        "case {case}: segment {s:?} unused"
                    );
                }
            }
        }
        assert!(nonempty > 254);
        let with_centre = (0..CONFIGS)
            .filter(|&i| !t.centers(i / 64, i % 64).is_empty())
            .count();
        eprintln!("configurations needing a centre vertex: {with_centre} of {CONFIGS}");
    }

    /// Two cells sharing a face produce the same segments on it, in opposite directions, for every
    /// pair of configurations that agree on the face.
    #[test]
    fn neighbours_agree_on_shared_faces() {
        let t = table().unwrap();
        for axis in 0..3 {
            let fa = 2 * axis + 1; // +axis face of cell A
            let fb = 2 * axis; // -axis face of cell B
            for case_a in 0..256usize {
                // B's corners on its -axis face equal A's corners on its +axis face.
                let mut shared = 0usize;
                for c in 0..8 {
                    if (c >> axis) & 1 == 1 && inside(case_a, c) {
                        shared |= 1 << (c & !(1 << axis));
                    }
                }
                for bit in 0..2usize {
                    for rest in 0..16usize {
                        // Fill B's +axis corners from `rest`.
                        let mut case_b = shared;
                        let mut r = 0;
                        for c in 0..8 {
                            if (c >> axis) & 1 == 1 {
                                if (rest >> r) & 1 == 1 {
                                    case_b |= 1 << c;
                                }
                                r += 1;
                            }
                        }
                        let seg_a = on_face(
                            t.triangles(case_a, (bit << fa) & t.ambiguous[case_a] as usize),
                            fa,
                        );
                        let seg_b = on_face(
                            t.triangles(case_b, (bit << fb) & t.ambiguous[case_b] as usize),
                            fb,
                        );
                        // Map A's +face edges to B's -face edges (clear the axis bit of the base).
                        let mapped: Vec<(usize, usize)> = seg_a
                            .iter()
                            .map(|&(p, q)| (map_edge(p, axis), map_edge(q, axis)))
                            .map(|(p, q)| (q, p))
                            .collect();
                        let mut m = mapped.clone();
                        m.sort_unstable();
                        let mut b = seg_b.clone();
                        b.sort_unstable();
                        assert_eq!(m, b, "axis {axis} case {case_a}/{case_b} bit {bit}");
                    }
                }
            }
        }
    }

    fn map_edge(e: usize, axis: usize) -> usize {
        let (ea, base) = edge(e);
        let nb = base & !(1 << axis);
        (0..12).find(|&k| edge(k) == (ea, nb)).unwrap()
    }

    /// Directed triangle edges lying on face `f` (both ends on the face).
    fn on_face(tris: &[[u8; 3]], f: usize) -> Vec<(usize, usize)> {
        let mut v = Vec::new();
        for tri in tris {
            for i in 0..3 {
                let (a, b) = (tri[i] as usize, tri[(i + 1) % 3] as usize);
                if edge_on_face(a, f) && edge_on_face(b, f) {
                    v.push((a, b));
                }
            }
        }
        v
    }

    #[test]
    fn known_cases() {
        let t = table().unwrap();
        // One corner inside: one triangle.
        for c in 0..8 {
            assert_eq!(t.triangles(1 << c, 0).len(), 1);
        }
        // Two diagonally opposite corners of the cube (no shared face): two triangles.
        assert_eq!(t.triangles(0b1000_0001, 0).len(), 2);
        // A half cube: a quad (two triangles).
        assert_eq!(t.triangles(0b0000_1111, 0).len(), 2);
        // Two corners diagonal on face z=0: ambiguous face; separated gives 2 triangles,
        // connected gives one hexagon-like band (4 triangles).
        let case = 0b0000_1001;
        assert_eq!(t.ambiguous[case], 1 << 4);
        assert_eq!(t.triangles(case, 0).len(), 2);
        assert_eq!(t.triangles(case, 1 << 4).len(), 4);
    }
}
