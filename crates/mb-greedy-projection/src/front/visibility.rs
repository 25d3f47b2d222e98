//! The 2-D visibility test of greedy projection, in a point's tangent plane.

/// Is `x` visible from `r` past the segment `s1`–`s2`, i.e. do the open segments `r`–`x` and
/// `s1`–`s2` not cross? Touching at an end point counts as visible; overlapping collinear
/// segments count as hidden. (PCL's `isVisible` answers the same question by intersecting the
/// two lines; this decides it by orientation signs, which has no division.)
pub fn visible(x: [f64; 2], s1: [f64; 2], s2: [f64; 2], r: [f64; 2]) -> bool {
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    let d1 = orient(s1, s2, r);
    let d2 = orient(s1, s2, x);
    let d3 = orient(r, x, s1);
    let d4 = orient(r, x, s2);
    if d1 == 0.0 && d2 == 0.0 {
        // Collinear: hidden if the open intervals overlap.
        let axis = if (x[0] - r[0]).abs() >= (x[1] - r[1]).abs() {
            0
        } else {
            1
        };
        let (a0, a1) = (r[axis].min(x[axis]), r[axis].max(x[axis]));
        let (b0, b1) = (s1[axis].min(s2[axis]), s1[axis].max(s2[axis]));
        return !(a0 < b1 && b0 < a1);
    }
    !((d1 * d2 < 0.0) && (d3 * d4 < 0.0))
}

/// The fan centre's own position in its tangent frame.
pub const CENTER: [f64; 2] = [0.0, 0.0];

#[cfg(test)]
mod tests {
    use super::visible;

    #[test]
    fn visibility_is_segment_non_crossing() {
        let o = [0.0, 0.0];
        assert!(!visible([2.0, 0.0], [1.0, -1.0], [1.0, 1.0], o));
        assert!(visible([2.0, 0.0], [3.0, -1.0], [3.0, 1.0], o));
        // Touching at an end point is visible.
        assert!(visible([2.0, 0.0], [1.0, 0.0], [1.0, 1.0], o));
        // Collinear overlap hides, collinear disjoint does not.
        assert!(!visible([2.0, 0.0], [1.0, 0.0], [3.0, 0.0], o));
        assert!(visible([2.0, 0.0], [3.0, 0.0], [4.0, 0.0], o));
        // From a non-origin reference point.
        assert!(!visible([2.0, 2.0], [0.0, 2.0], [2.0, 0.0], [0.5, 0.5]));
    }
}
