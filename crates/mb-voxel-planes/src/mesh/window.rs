//! The sliding 2x2x2 window: merging a voxel's statistics with its neighbours'.

use crate::mesh::params::WindowMode;
use crate::stats::VoxelStats;

/// Merge the window of a voxel from its own statistics and a neighbour accessor
/// (`nb(dx, dy, dz)`), in a fixed order, in the voxel's own frame. The same function serves
/// batch and incremental meshing, so both give bit-identical windows.
///
/// Rather than shifting each neighbour into the own frame ([`VoxelStats::shifted`]), the raw
/// sums are added and the shift terms collected per axis: with neighbour offsets `o = s ∘ b`
/// (`s` the window's signs, `b ∈ {0,1}³`), `Σ shifted = Σ raw + (s_a N_a)` for the first
/// moments and `+ s_a T_ab + s_b T_ba + s_a s_b N_ab` for the second, where `N_a`, `N_ab` count
/// the points of neighbours offset along `a` (and `b`) and `T_ab` sums their `Σu_b`.
pub(crate) fn window_of<'a>(
    mode: WindowMode,
    own: &VoxelStats,
    nb: impl FnMut(i32, i32, i32) -> Option<&'a VoxelStats>,
) -> VoxelStats {
    let mut w = VoxelStats::default();
    window_into(mode, own, nb, &mut w);
    w
}

/// A voxel's neighbours at offsets `(dx, dy, dz)`: any closure, or the block-mask lookup of
/// the batch and incremental paths (a type of its own, so its lookup is inlined into the
/// window merge).
pub(crate) trait Neighbours<'a> {
    fn at(&mut self, dx: i32, dy: i32, dz: i32) -> Option<&'a VoxelStats>;
}

impl<'a, F: FnMut(i32, i32, i32) -> Option<&'a VoxelStats>> Neighbours<'a> for F {
    #[inline(always)]
    fn at(&mut self, dx: i32, dy: i32, dz: i32) -> Option<&'a VoxelStats> {
        self(dx, dy, dz)
    }
}

/// [`window_of`] writing into `w`.
#[inline]
pub(crate) fn window_into<'a>(
    mode: WindowMode,
    own: &VoxelStats,
    mut nb: impl Neighbours<'a>,
    w: &mut VoxelStats,
) {
    let (sx, sy, sz) = window_signs(mode, own);
    *w = *own;
    if mode == WindowMode::Single {
        return;
    }
    // The seven neighbours in a fixed order (offset bits x·4 + y·2 + z = 1..7), unrolled so
    // each one's axis terms are known at compile time.
    let mut acc = ShiftTerms {
        na: [0.0; 3],
        nab: [0.0; 3],
        t: [[0.0; 3]; 3],
    };
    acc.add::<false, false, true>(w, nb.at(0, 0, sz));
    acc.add::<false, true, false>(w, nb.at(0, sy, 0));
    acc.add::<false, true, true>(w, nb.at(0, sy, sz));
    acc.add::<true, false, false>(w, nb.at(sx, 0, 0));
    acc.add::<true, false, true>(w, nb.at(sx, 0, sz));
    acc.add::<true, true, false>(w, nb.at(sx, sy, 0));
    acc.add::<true, true, true>(w, nb.at(sx, sy, sz));
    let ShiftTerms { na, nab, t } = acc;
    let o = [sx as f64, sy as f64, sz as f64];
    for a in 0..3 {
        w.s1[a] += o[a] * na[a];
    }
    w.s2[0] += 2.0 * o[0] * t[0][0] + na[0];
    w.s2[1] += o[0] * t[0][1] + o[1] * t[1][0] + o[0] * o[1] * nab[0];
    w.s2[2] += o[0] * t[0][2] + o[2] * t[2][0] + o[0] * o[2] * nab[1];
    w.s2[3] += 2.0 * o[1] * t[1][1] + na[1];
    w.s2[4] += o[1] * t[1][2] + o[2] * t[2][1] + o[1] * o[2] * nab[2];
    w.s2[5] += 2.0 * o[2] * t[2][2] + na[2];
}

/// The shift terms of a window collected per axis (see [`window_of`]).
pub(crate) struct ShiftTerms {
    /// Points of the neighbours offset along each axis.
    na: [f64; 3],
    /// Points of the neighbours offset along x and y, x and z, y and z.
    nab: [f64; 3],
    /// `t[a][b]`: Σu_b of the neighbours offset along `a`.
    t: [[f64; 3]; 3],
}

impl ShiftTerms {
    /// Merge neighbour `s` (offset along x, y, z as the flags say) into the raw sums `w` and
    /// collect its shift terms.
    #[inline(always)]
    fn add<const BX: bool, const BY: bool, const BZ: bool>(
        &mut self,
        w: &mut VoxelStats,
        s: Option<&VoxelStats>,
    ) {
        let Some(s) = s else {
            return;
        };
        w.merge(s);
        let n = s.n as f64;
        for (a, on) in [BX, BY, BZ].into_iter().enumerate() {
            if on {
                self.na[a] += n;
                for (tb, v) in self.t[a].iter_mut().zip(s.s1) {
                    *tb += v;
                }
            }
        }
        if BX && BY {
            self.nab[0] += n;
        }
        if BX && BZ {
            self.nab[1] += n;
        }
        if BY && BZ {
            self.nab[2] += n;
        }
    }
}

#[inline]
pub(crate) fn window_signs(mode: WindowMode, own: &VoxelStats) -> (i32, i32, i32) {
    match mode {
        WindowMode::Single => (0, 0, 0),
        WindowMode::Anchored => (1, 1, 1),
        WindowMode::Octant => {
            let h = 0.5 * own.n as f64;
            let s = |v: f64| if v >= h { 1 } else { -1 };
            (s(own.s1[0]), s(own.s1[1]), s(own.s1[2]))
        }
    }
}
