//! The 256-case table of the plane–cube cut: cut edges by corner-sign configuration.

use crate::mesh::polygon::MAX_CUT_VERTICES;

/// The cube's corners: corner `i` is `(i&1, i>>1&1, i>>2&1)`.
pub(crate) const CORNERS: [[f64; 3]; 8] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [1.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 0.0, 1.0],
    [0.0, 1.0, 1.0],
    [1.0, 1.0, 1.0],
];

/// The cube's 12 edges as (corner a, corner b, axis); corners as in [`CORNERS`].
pub(crate) const EDGES: [(usize, usize, usize); 12] = [
    (0, 1, 0),
    (2, 3, 0),
    (4, 5, 0),
    (6, 7, 0),
    (0, 2, 1),
    (1, 3, 1),
    (4, 6, 1),
    (5, 7, 1),
    (0, 4, 2),
    (1, 5, 2),
    (2, 6, 2),
    (3, 7, 2),
];

/// The cut edges of a corner-sign configuration, in counter-clockwise order around the normal
/// (which points to the positive corners); `len` 0 for configurations no plane produces.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CutCase {
    pub(crate) len: u8,
    pub(crate) edges: [u8; MAX_CUT_VERTICES],
}

/// [`CutCase`] by corner-sign mask (bit `i` set when corner `i` is on the positive side).
pub(crate) static CUT_TABLE: std::sync::LazyLock<[CutCase; 256]> =
    std::sync::LazyLock::new(cut_table);

/// Build the cut table: the cut edges are those whose corners differ in sign; consecutive cut
/// edges share a cube face (each face a plane crosses has exactly two); the orientation makes
/// the polygon of edge midpoints counter-clockwise around the direction from the negative to
/// the positive corners.
pub(crate) fn cut_table() -> [CutCase; 256] {
    let mut table = [CutCase {
        len: 0,
        edges: [0; MAX_CUT_VERTICES],
    }; 256];
    let corner = |c: usize| [(c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64];
    // Face f: axis f / 2 at side f % 2; an edge lies on it when both corners do.
    let on_face = |e: usize, f: usize| {
        let (a, b, _) = EDGES[e];
        let (ax, side) = (f / 2, f % 2);
        (a >> ax) & 1 == side && (b >> ax) & 1 == side
    };
    'masks: for (m, slot) in table.iter_mut().enumerate() {
        let pos = |c: usize| (m >> c) & 1 == 1;
        // Only configurations some plane produces (separable by an integer normal with
        // components in -3..=3, which covers every threshold function of three variables).
        let separable = (0..343).any(|i: i32| {
            let w = [i % 7 - 3, (i / 7) % 7 - 3, i / 49 - 3];
            let h = |c: usize| {
                w[0] * (c & 1) as i32 + w[1] * ((c >> 1) & 1) as i32 + w[2] * ((c >> 2) & 1) as i32
            };
            let lo = (0..8).filter(|&c| pos(c)).map(h).min().unwrap_or(i32::MAX);
            let hi = (0..8).filter(|&c| !pos(c)).map(h).max().unwrap_or(i32::MIN);
            hi < lo
        });
        if !separable {
            continue;
        }
        let cut: Vec<usize> = (0..12)
            .filter(|&e| pos(EDGES[e].0) != pos(EDGES[e].1))
            .collect();
        if cut.len() < 3 || cut.len() > MAX_CUT_VERTICES {
            continue;
        }
        for f in 0..6 {
            let c = cut.iter().filter(|&&e| on_face(e, f)).count();
            if c != 0 && c != 2 {
                continue 'masks;
            }
        }
        let mut cycle = vec![cut[0]];
        let mut came = usize::MAX;
        loop {
            let cur = cycle[cycle.len() - 1];
            let Some(f) = (0..6).find(|&f| f != came && on_face(cur, f)) else {
                continue 'masks;
            };
            let Some(&next) = cut.iter().find(|&&e| e != cur && on_face(e, f)) else {
                continue 'masks;
            };
            if next == cycle[0] {
                break;
            }
            if cycle.contains(&next) {
                continue 'masks;
            }
            cycle.push(next);
            came = f;
        }
        if cycle.len() != cut.len() {
            continue;
        }
        let mid = |e: usize| {
            let (a, _, axis) = EDGES[e];
            let mut p = corner(a);
            p[axis] = 0.5;
            p
        };
        let mut normal = [0.0; 3];
        for i in 0..cycle.len() {
            let (p, q) = (mid(cycle[i]), mid(cycle[(i + 1) % cycle.len()]));
            normal[0] += p[1] * q[2] - p[2] * q[1];
            normal[1] += p[2] * q[0] - p[0] * q[2];
            normal[2] += p[0] * q[1] - p[1] * q[0];
        }
        let np = m.count_ones() as f64;
        let mut dir = [0.0; 3];
        for c in 0..8 {
            let s = if pos(c) { 1.0 / np } else { -1.0 / (8.0 - np) };
            for (d, v) in dir.iter_mut().zip(corner(c)) {
                *d += s * v;
            }
        }
        if normal[0] * dir[0] + normal[1] * dir[1] + normal[2] * dir[2] < 0.0 {
            cycle.reverse();
        }
        slot.len = cycle.len() as u8;
        for (d, e) in slot.edges.iter_mut().zip(&cycle) {
            *d = *e as u8;
        }
    }
    table
}
