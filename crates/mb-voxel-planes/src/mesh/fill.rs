//! The fill: a plane for a voxel whose own window has none.
//!
//! Real scans leave many voxels without a plane of their own window: far-range returns with
//! one to three points per voxel and sparse neighbours, LiDAR rings (a voxel and its window
//! hold points on one line), isolated returns. Left without a polygon, their points end up
//! metres from any surface and dominate the error. The fill gives every occupied voxel one
//! polygon, in this order:
//!
//! 0. With a window smaller than the octant one ([`WindowMode::Single`], [`WindowMode::Anchored`]),
//!    first the octant window at the voxel's own level.
//! 1. **Coarser levels** ([`FillStrategy::Lod`]): the window of the voxel's ancestor at level
//!    1, 2, … ([`crate::mesh::coarse`]: edge `2s`, `4s`, `8s`, statistics merged exactly; the
//!    octant window where the voxels' own is the single voxel), fitted with the same guards; the first level with a plane gives the normal. The plane passes
//!    through the fine voxel's own centroid and is cut within the fine voxel, so the polygon
//!    stays inside the voxel and near its points. When the voxel's own points lie on a line (a
//!    LiDAR ring), the normal is also turned to contain that line if that brings the points
//!    closer to the plane (their mean squared distance `nᵀCn`, from the voxel's own covariance
//!    `C`).
//! 2. **Splat** ([`FillStrategy::LodSplat`]), where no level has a plane: a polygon through the
//!    centroid facing the sensors that saw the voxel (the sensor-direction sum of its
//!    statistics), turned to contain the points' line when they have one, scaled by
//!    [`MeshParams::splat_scale`].

use crate::block::Block;
use crate::eigen::sym3_eigen;
use crate::key::{KeyMap, VoxelKey};
use crate::mesh::coarse::{ancestor, level_window};
use crate::mesh::fit::{away_from, fit, Fit};
use crate::mesh::neighbourhood::{BlockNeighbourhood, WindowNeighbours};
use crate::mesh::params::{MeshParams, PlanarityClass, WindowMode, MAX_FILL_LEVELS};
use crate::mesh::plane_record::PlaneRecord;
use crate::mesh::polygon::PlaneSource;
use crate::mesh::window::window_into;
use crate::stats::{AttrSums, VoxelStats};

/// The fits of coarse windows already solved, by level and ancestor key: neighbouring fine
/// voxels share ancestors, and the map does not change while a pass runs.
#[derive(Default)]
pub(crate) struct LevelFits {
    by_level: [KeyMap<Option<Fit>>; MAX_FILL_LEVELS as usize],
}

/// A voxel the fill is asked for: its key, statistics and attribute sums.
pub(crate) struct FillVoxel<'s> {
    pub(crate) key: VoxelKey,
    pub(crate) own: &'s VoxelStats,
    pub(crate) attrs: Option<&'s AttrSums>,
}

/// The fill record of a fine voxel of block `centre` whose own window has no plane; `None`
/// when the strategy leaves it empty. `unseen` is the centroid of the points inserted
/// without a sensor (voxel units), for the orientation of voxels no sensor saw.
pub(crate) fn fill_record<'a, F: Fn(VoxelKey) -> Option<&'a Block>>(
    blocks: &mut BlockNeighbourhood<'a, Block, F>,
    centre: VoxelKey,
    voxel: FillVoxel<'_>,
    params: &MeshParams,
    unseen: Option<[f64; 3]>,
    memo: &mut LevelFits,
) -> Option<PlaneRecord> {
    let FillVoxel { key, own, attrs } = voxel;
    if !params.fill.uses_levels() {
        return None;
    }
    let shape = OwnShape::of(own);
    // Step 0: with a window smaller than the octant one, first the octant window at the fine
    // level (the nearest neighbourhood there is).
    if params.window != WindowMode::Octant {
        if let Some(centre_block) = blocks.get(0, 0, 0) {
            let at = (key.x & 7, key.y & 7, key.z & 7);
            let near = WindowNeighbours {
                block: centre_block,
                around: blocks,
                at,
            };
            let mut window = VoxelStats::default();
            window_into(WindowMode::Octant, own, near, &mut window);
            let corner = key.to_array().map(f64::from);
            if let Some(mut f) = fit(&window, params, || away_from(unseen, corner, own.mean())) {
                f.source = PlaneSource::Level(0);
                return shape.record(own, f, attrs, params);
            }
        }
    }
    // The coarser levels merge a window too (the octant one where the voxels' own window is
    // the single voxel: the point of a coarser level is a wider neighbourhood).
    let coarse_mode = match params.window {
        WindowMode::Single => WindowMode::Octant,
        mode => mode,
    };
    for level in 1..=params.fill_levels.min(MAX_FILL_LEVELS) {
        let slot = &mut memo.by_level[usize::from(level - 1)];
        let p = ancestor(key, level);
        let found = match slot.get(&p) {
            Some(f) => *f,
            None => {
                // Oriented from the ancestor's centre, so the memo holds for all its voxels.
                let side = f64::from(1u32 << level);
                let corner = p.to_array().map(|c| f64::from(c) * side);
                let middle = Some([0.5 * side; 3]);
                let f = level_window(blocks, centre, level, key, coarse_mode)
                    .and_then(|w| fit(&w, params, || away_from(unseen, corner, middle)));
                slot.insert(p, f);
                f
            }
        };
        if let Some(mut f) = found {
            f.source = PlaneSource::Level(level);
            return shape.record(own, f, attrs, params);
        }
    }
    if !params.fill.splats() {
        return None;
    }
    // Step 2: a splat facing the sensors.
    let d = own.sensor.map(f64::from);
    let away = away_from(unseen, key.to_array().map(f64::from), own.mean());
    let towards = match away {
        _ if dot(d, d) > 0.0 => d,
        Some(a) if dot(a, a) > 0.0 => a,
        _ => [0.0, 0.0, 1.0],
    };
    let normal = match shape.line {
        Some(l) => contain_line(towards, l).unwrap_or_else(|| any_normal_of(l)),
        None => unit(towards)?,
    };
    PlaneRecord::splat(own, normal, shape.planarity, shape.class, attrs, params)
        .filter(|r| r.kept_by(params))
}

/// What the fill needs of a voxel's own points: their covariance, the direction of their line
/// when they lie on one, and their shape class.
struct OwnShape {
    cov: [f64; 6],
    line: Option<[f64; 3]>,
    planarity: f32,
    class: PlanarityClass,
}

impl OwnShape {
    /// The shape of `own`'s points (one point: no line, scattered).
    fn of(own: &VoxelStats) -> Self {
        let none = Self {
            cov: [0.0; 6],
            line: None,
            planarity: 0.0,
            class: PlanarityClass::Scattered,
        };
        let Some(cov) = own.covariance() else {
            return none;
        };
        let Some(e) = sym3_eigen(&cov) else {
            return none;
        };
        let [l0, l1, l2] = e.values;
        if l2.is_nan() || l2 <= 1e-24 {
            return Self { cov, ..none }; // one point, or identical points
        }
        let planarity = ((l1 - l0.max(0.0)) / l2).clamp(0.0, 1.0) as f32;
        // Linear when the second spread is under a tenth of the first (in standard
        // deviations: λ₁ < 0.01 λ₂), which two points and a ring segment always are.
        let line = (l1 < 0.01 * l2).then(|| major_axis(&cov, l2)).flatten();
        let class = if line.is_some() {
            PlanarityClass::Linear
        } else {
            PlanarityClass::Scattered
        };
        Self {
            cov,
            line,
            planarity,
            class,
        }
    }

    /// The record of the plane `f` through the centroid of `own`, turned to contain the
    /// points' line when that brings them closer.
    fn record(
        &self,
        own: &VoxelStats,
        mut f: Fit,
        attrs: Option<&AttrSums>,
        params: &MeshParams,
    ) -> Option<PlaneRecord> {
        if let Some(turned) = self.line.and_then(|l| contain_line(f.normal, l)) {
            if self.residual(turned) < self.residual(f.normal) {
                f.normal = turned;
            }
        }
        PlaneRecord::new(own, &f, attrs, params).filter(|r| r.kept_by(params))
    }

    /// Mean squared distance of the points to the plane through their centroid with unit
    /// normal `n`: `nᵀ C n`.
    fn residual(&self, n: [f64; 3]) -> f64 {
        let [xx, xy, xz, yy, yz, zz] = self.cov;
        n[0] * n[0] * xx
            + n[1] * n[1] * yy
            + n[2] * n[2] * zz
            + 2.0 * (n[0] * n[1] * xy + n[0] * n[2] * xz + n[1] * n[2] * yz)
    }
}

/// The unit eigenvector of the largest eigenvalue `l2` of the symmetric matrix `cov` (upper
/// triangle): the longest cross product of two rows of `cov − l2·I`.
fn major_axis(cov: &[f64; 6], l2: f64) -> Option<[f64; 3]> {
    let [xx, xy, xz, yy, yz, zz] = *cov;
    let rows = [[xx - l2, xy, xz], [xy, yy - l2, yz], [xz, yz, zz - l2]];
    let candidates = [
        cross(rows[0], rows[1]),
        cross(rows[0], rows[2]),
        cross(rows[1], rows[2]),
    ];
    let best = candidates
        .into_iter()
        .max_by(|a, b| dot(*a, *a).total_cmp(&dot(*b, *b)))?;
    unit(best)
}

/// `n` turned to be perpendicular to the unit line direction `l` (the plane then contains the
/// line), keeping its side; `None` when `n` is (nearly) along the line.
fn contain_line(n: [f64; 3], l: [f64; 3]) -> Option<[f64; 3]> {
    let along = dot(n, l);
    let v = [
        n[0] - along * l[0],
        n[1] - along * l[1],
        n[2] - along * l[2],
    ];
    if dot(v, v) < 1e-4 * dot(n, n) {
        return None;
    }
    unit(v)
}

/// A unit vector perpendicular to the unit vector `l`.
fn any_normal_of(l: [f64; 3]) -> [f64; 3] {
    let helper = if l[2].abs() < 0.9 {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    contain_line(helper, l).unwrap_or([0.0, 0.0, 1.0])
}

fn unit(v: [f64; 3]) -> Option<[f64; 3]> {
    let len = dot(v, v).sqrt();
    (len > 0.0 && len.is_finite()).then(|| v.map(|c| c / len))
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
