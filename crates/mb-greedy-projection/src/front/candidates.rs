//! The candidates of a fan centre: its neighbours projected onto its tangent plane, with the
//! distance, surface-angle and visibility tests that decide which of them can become corners
//! of its fan (PCL's steps from the coordinate conversion to the visibility check, before the
//! angle sort).

use std::f64::consts::PI;

use super::mesh_front::{Candidate, FrontEdgePair, MeshFront, NO_POINT};
use super::point_state::PointState;
use super::visibility::{visible, CENTER};
use crate::knn::Neighbor;

/// Which of PCL's two candidate passes runs: the seed's (no surface-angle test, no pruning of
/// front points facing away) or a fringe point's (all tests).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    Seed,
    Fringe,
}

impl MeshFront<'_> {
    /// Project the centre's neighbours (in `self.nn`) into `self.cand` and collect the front
    /// edges of nearby front points into `self.edges`. A neighbour starts visible if it can
    /// still take a triangle and lies within `max_sqr_dist`; at a fringe centre, its own front
    /// neighbours are always visible, and neighbours across the surface or front points whose
    /// free side faces away from the centre are hidden.
    pub fn collect_candidates(&mut self, max_sqr_dist: f64, stage: Stage) {
        let r = self.center;
        let [r_first, r_second] = self.front_of(r);
        let nr = self.normals[r as usize];
        self.cand.clear();
        self.edges.clear();
        self.cand.push(Candidate {
            angle: 0.0,
            index: r,
            nn_index: 0,
            visible: false,
            uv: [0.0, 0.0],
        });
        for i in 1..self.nn.len() {
            let Neighbor { index: q, sqr_dist } = self.nn[i];
            let uv = self.uv(q);
            let s = self.st(q);
            // PCL: only free and fringe points within the distance threshold can be connected.
            let mut vis = s.accepts_triangles() && sqr_dist <= max_sqr_dist;
            let mut same_side = true;
            let on_front = s.is_on_front();
            if stage == Stage::Fringe {
                // PCL: the centre's own front neighbours stay candidates whatever their state.
                if q == r_first || q == r_second {
                    vis = true;
                }
                // PCL's surface test: a neighbour whose normal deviates more than the maximum
                // surface angle is on another surface, and so are its front edges. It only
                // matters for a point that is visible so far or on the front.
                if vis || on_front {
                    let cos = nr.dot(&self.normals[q as usize]).clamp(-1.0, 1.0);
                    if self.across_surface(cos) {
                        vis = false;
                        same_side = false;
                    }
                }
            }
            if same_side && on_front {
                let [q_first, q_second] = self.front_of(q);
                if q_first != NO_POINT && q_second != NO_POINT {
                    // PCL: remember the two front edges of every nearby front point.
                    let e = FrontEdgePair {
                        nn_index: i,
                        first_end: self.uv(q_first),
                        second_end: self.uv(q_second),
                    };
                    self.edges.push(e);
                    if vis
                        && stage == Stage::Fringe
                        && s == PointState::Fringe
                        && q != r_first
                        && q != r_second
                        && self.faces_away(q, uv, &e)
                    {
                        vis = false;
                    }
                }
            }
            self.cand.push(Candidate {
                // Set for the visible ones once visibility is final (see `sort_by_angle`).
                angle: f64::NAN,
                index: q,
                nn_index: i,
                visible: vis,
                uv,
            });
        }
    }

    /// PCL's pruning of fringe points by their own front: the two front edges at fringe point
    /// `q` (projected at `q_uv`, edges `e`) split the directions around it into the sector its
    /// mesh already covers and its free sector; `q` is hidden when the centre lies in the
    /// covered one. The covered sector is the one holding the direction to the point that
    /// queued `q`, or, when that point is one of the edges' ends, the narrower sector.
    fn faces_away(&self, q: u32, q_uv: [f64; 2], e: &FrontEdgePair) -> bool {
        let [q_first, q_second] = self.front_of(q);
        let angle = q_uv[1].atan2(q_uv[0]);
        let a1 = (e.first_end[1] - q_uv[1]).atan2(e.first_end[0] - q_uv[0]);
        let a2 = (e.second_end[1] - q_uv[1]).atan2(e.second_end[0] - q_uv[0]);
        let (amin, amax) = if a1 < a2 { (a1, a2) } else { (a2, a1) };
        // Direction from q back to the centre.
        let mut to_center = angle + PI;
        if to_center >= PI {
            to_center -= 2.0 * PI;
        }
        let inside = |a: f64| amin < a && a < amax;
        let src = self.queued_by[q as usize];
        if src == q_first || src == q_second {
            if amax - amin < PI {
                inside(to_center)
            } else {
                to_center < amin || amax < to_center
            }
        } else if src == NO_POINT {
            false
        } else {
            let us = self.uv(src);
            let to_source = (us[1] - q_uv[1]).atan2(us[0] - q_uv[0]);
            if inside(to_source) {
                inside(to_center)
            } else {
                to_center < amin || amax < to_center
            }
        }
    }

    /// Do two normals with this cosine lie more than `max_surface_angle` apart (PCL's test on
    /// `acos`, mirrored at 90° without `normal_consistency`)? Decided on the cosine unless it
    /// lies within 1e-9 of the threshold's, where the exact `acos` comparison is kept, so the
    /// answer is always the one of the `acos` test.
    fn across_surface(&self, cos: f64) -> bool {
        const BAND: f64 = 1e-9;
        let c = if self.cfg.normal_consistency {
            cos
        } else {
            cos.abs()
        };
        if c < self.cos_max_surface - BAND {
            return true;
        }
        if c > self.cos_max_surface + BAND {
            return false;
        }
        let mut a = cos.acos();
        if !self.cfg.normal_consistency && a > std::f64::consts::FRAC_PI_2 {
            a = PI - a;
        }
        a > self.cfg.max_surface_angle
    }

    /// PCL's visibility check: hide every visible candidate that lies behind a front edge of
    /// a nearby front point, seen from the centre. Edges that end at the candidate itself do
    /// not hide it. At a fringe centre, its own front neighbours are kept, a point's own edges
    /// are not tested against it, and edges ending at the centre do not hide.
    pub fn hide_behind_front_edges(&mut self, stage: Stage) {
        let r = self.center;
        let [r_first, r_second] = self.front_of(r);
        for i in 1..self.cand.len() {
            let c = self.cand[i];
            if !c.visible {
                continue;
            }
            let hidden = match stage {
                Stage::Seed => self.edges.iter().any(|e| self.hidden_by(&c, e, NO_POINT)),
                Stage::Fringe => {
                    if c.index == r_first || c.index == r_second {
                        continue;
                    }
                    self.edges
                        .iter()
                        .any(|e| e.nn_index != i && self.hidden_by(&c, e, r))
                }
            };
            self.cand[i].visible = !hidden;
        }
    }

    /// Does either front edge of `e` cross the line of sight from the centre to `c`? An edge
    /// ending at `c` or at `open_end` is not tested.
    fn hidden_by(&self, c: &Candidate, e: &FrontEdgePair, open_end: u32) -> bool {
        let owner = self.nn[e.nn_index].index;
        let from = self.cand[e.nn_index].uv;
        let [first, second] = self.front_of(owner);
        (first != c.index && first != open_end && !visible(c.uv, from, e.first_end, CENTER))
            || (second != c.index
                && second != open_end
                && !visible(c.uv, from, e.second_end, CENTER))
    }
}
