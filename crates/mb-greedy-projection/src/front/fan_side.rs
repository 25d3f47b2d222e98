//! On which side of its two front neighbours a fringe point's free region lies (PCL's
//! "visibility region of R" and its `need_invert` decision).

use std::f64::consts::PI;

use super::mesh_front::{angle_of, MeshFront, NO_POINT};

impl MeshFront<'_> {
    /// Given the sorted positions `start` < `end` of `r`'s two front neighbours, does `r`'s
    /// free region wrap around from `end` through the largest angles back to `start` (true),
    /// rather than lie between them (false)? The mesh already built around `r` lies on the
    /// other side. PCL decides, in this order, by:
    /// 1. `r` was queued by one of its front neighbours: the free side is the wider one;
    /// 2. the point that queued `r` is a candidate: the mesh is on its side;
    /// 3. else a visible unconnected candidate lies on the free side;
    /// 4. else the nearest finished neighbour lies on the mesh side — when it is one of the
    ///    front neighbours themselves, the side holding the other finished candidates (the
    ///    narrower side if they lie on both or none);
    /// 5. with no finished neighbour either, a fan of adjacent front neighbours wraps.
    pub fn free_side_wraps(&self, r: u32, start: usize, end: usize, last_visible: usize) -> bool {
        let c = &self.cand;
        let k = c.len();
        let src = self.queued_by[r as usize];
        let [r_first, r_second] = self.front_of(r);
        let span_lt_pi = c[end].angle - c[start].angle < PI;
        // 1. Queued by a front neighbour.
        if src == r_first || src == r_second {
            return span_lt_pi;
        }
        // 2. The source is a candidate.
        if let Some(sp) = (src != NO_POINT)
            .then(|| c.iter().position(|x| x.index == src))
            .flatten()
        {
            let a_sp = angle_of(&c[sp]);
            return c[start].angle < a_sp && a_sp < c[end].angle;
        }
        // The source is out of sight: find a visible unconnected candidate and the nearest
        // finished neighbour.
        let mut vis_free = None;
        let mut nearest_finished = None;
        for (i, (near, cand)) in self.nn.iter().zip(c.iter()).enumerate().take(k).skip(1) {
            if self.st(near.index).is_finished() && nearest_finished.is_none() {
                nearest_finished = Some(i);
                if vis_free.is_some() {
                    break;
                }
            }
            if self.st(cand.index).is_unconnected() && i <= last_visible {
                vis_free = Some(i);
                if nearest_finished.is_some() {
                    break;
                }
            }
        }
        // 3. A visible unconnected candidate.
        if let Some(vf) = vis_free {
            return vf < start || vf > end;
        }
        // 5. Nothing finished nearby.
        let Some(nearest_finished) = nearest_finished else {
            return start + 1 == end;
        };
        // 4. The nearest finished neighbour.
        let target = self.nn[nearest_finished].index;
        let Some(ncb) = c.iter().position(|x| x.index == target) else {
            return false;
        };
        if ncb == start || ncb == end {
            let (mut inside, mut outside) = (false, false);
            for (i, x) in c.iter().enumerate() {
                if self.st(x.index).is_finished() && i != start && i != end {
                    let a_x = angle_of(x);
                    if c[start].angle <= a_x && a_x <= c[end].angle {
                        inside = true;
                        if outside {
                            break;
                        }
                    } else {
                        outside = true;
                        if inside {
                            break;
                        }
                    }
                }
            }
            if inside && !outside {
                true
            } else if !inside && outside {
                false
            } else {
                span_lt_pi
            }
        } else {
            let a_ncb = angle_of(&c[ncb]);
            a_ncb > c[start].angle && a_ncb < c[end].angle
        }
    }
}
