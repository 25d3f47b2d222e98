//! The local-origin shift of large (georeferenced) coordinates, and the frame several inputs
//! share.
//!
//! The shift is decided by the first point read, so a reader that streams an input chunk by
//! chunk ([`crate::PointStream`]) can apply it from the first chunk on and get the points, and
//! every mesh built from them, exactly as the whole-file read does. [`LocalFrame`] is that rule
//! for one or several inputs, the one code path of the whole-file reads
//! ([`shift_to_local_origin`], [`crate::read_inputs`]) and of a consumer of streams.

use std::path::Path;

use mb_core::{Ensemble, Scan};
use nalgebra::{Isometry3, Point3, Translation3, Vector3};

/// Coordinates beyond this magnitude (metres) trigger the local-origin shift.
pub const LARGE_COORDINATE: f64 = 1e5;

/// The shift for an input whose first point is `first`: its coordinates floored when one of
/// them exceeds [`LARGE_COORDINATE`] in magnitude (UTM-scale LAS, georeferenced PLY), else
/// `None`. Subtracting it keeps the points near the origin, where float32 output and voxel
/// keys keep their precision.
pub fn local_origin_for(first: &Point3<f64>) -> Option<Vector3<f64>> {
    (first.coords.abs().max() > LARGE_COORDINATE).then(|| first.coords.map(f64::floor))
}

/// The frame the points of one or several inputs, read in order, are placed in: each input is
/// re-based onto the first input's georeference (a PLY `georef_offset` comment) by adding the
/// difference of the two, then the local-origin shift that the first point placed decides
/// ([`local_origin_for`]) is subtracted. Every point goes through the same two roundings in the
/// same order whether it arrives in a whole ensemble or in a chunk of a stream, so both give
/// the same bits (shifting each input by its own first point and re-basing afterwards would
/// round differently in the last bit).
///
/// ```
/// use mb_io::LocalFrame;
/// use nalgebra::{Point3, Vector3};
///
/// let mut frame = LocalFrame::new();
/// frame.begin_input(Vector3::zeros());
/// let mut chunk = vec![Point3::new(512_345.25, 5_412_000.5, 3.0)];
/// let shift = frame.place(&mut chunk);
/// assert_eq!(shift, Some(Vector3::new(512_345.0, 5_412_000.0, 3.0)));
/// assert_eq!(chunk[0], Point3::new(0.25, 0.5, 0.0));
/// // A second input whose comment says its coordinates are 10 m further east.
/// frame.begin_input(Vector3::new(10.0, 0.0, 0.0));
/// let mut chunk = vec![Point3::new(512_345.25, 5_412_000.5, 3.0)];
/// assert_eq!(frame.place(&mut chunk), None);
/// assert_eq!(chunk[0], Point3::new(10.25, 0.5, 0.0));
/// assert_eq!(frame.georef_offset(), Vector3::new(512_345.0, 5_412_000.0, 3.0));
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LocalFrame {
    /// The first input's georeference comment, once it began.
    base: Option<Vector3<f64>>,
    /// What the current input's points get added: its comment minus the first's.
    rebase: Vector3<f64>,
    /// The shift, once the first point decided it (`Some(None)`: no shift).
    shift: Option<Option<Vector3<f64>>>,
}

impl LocalFrame {
    /// A frame no input has begun in.
    pub fn new() -> Self {
        LocalFrame::default()
    }

    /// The next input begins; `georef_comment` is its georeference comment
    /// ([`crate::ScanInfo::georef_offset`] of its first scan; zero but for PLY files).
    pub fn begin_input(&mut self, georef_comment: Vector3<f64>) {
        match self.base {
            None => {
                self.base = Some(georef_comment);
                self.rebase = Vector3::zeros();
            }
            Some(base) => self.rebase = georef_comment - base,
        }
    }

    /// Place points of the current input (see the type doc). Returns the shift when these
    /// points decided it (the first non-empty call), for the caller's warning
    /// ([`shift_warning`]).
    pub fn place(&mut self, positions: &mut [Point3<f64>]) -> Option<Vector3<f64>> {
        use rayon::prelude::*;
        let decided = match (self.shift, positions.first()) {
            (None, Some(first)) => {
                let shift = local_origin_for(&self.rebased(*first));
                self.shift = Some(shift);
                shift
            }
            _ => None,
        };
        if self.rebase != Vector3::zeros() || self.shift().is_some() {
            positions
                .par_iter_mut()
                .for_each(|p| *p = self.place_point(*p));
        }
        decided
    }

    /// Place every scan of an input held whole: the shift decided by its first point (unless
    /// decided before), then its points, poses and sensor origins. Returns the shift when this
    /// input decided it.
    pub fn place_scans(&mut self, scans: &mut [Scan]) -> Option<Vector3<f64>> {
        let first = scans
            .iter()
            .find_map(|s| s.cloud.positions.first().copied());
        let decided = first.and_then(|p| self.place(&mut [p]));
        for s in scans {
            self.place(&mut s.cloud.positions);
            s.world_from_scan = self.place_pose(&s.world_from_scan);
            s.sensor_origin_in_world = s.sensor_origin_in_world.map(|o| self.place_point(o));
        }
        decided
    }

    /// A point (a sensor origin) of the current input placed as its cloud's points are, once
    /// the shift is decided.
    pub fn place_point(&self, p: Point3<f64>) -> Point3<f64> {
        let p = self.rebased(p);
        match self.shift() {
            Some(off) => p - off,
            None => p,
        }
    }

    /// A scanner pose of the current input placed as its points are.
    pub fn place_pose(&self, pose: &Isometry3<f64>) -> Isometry3<f64> {
        let mut pose = *pose;
        if self.rebase != Vector3::zeros() {
            pose = Translation3::from(self.rebase) * pose;
        }
        if let Some(off) = self.shift() {
            pose = Translation3::from(-off) * pose;
        }
        pose
    }

    /// The shift subtracted, once decided.
    pub fn shift(&self) -> Option<Vector3<f64>> {
        self.shift.flatten()
    }

    /// What to add to placed coordinates to get georeferenced ones: the first input's comment
    /// plus the shift ([`Ensemble::georef_offset`]).
    pub fn georef_offset(&self) -> Vector3<f64> {
        let base = self.base.unwrap_or_else(Vector3::zeros);
        match self.shift() {
            Some(off) => base + off,
            None => base,
        }
    }

    /// `p` re-based onto the first input (unchanged when the comments agree: adding +0.0 would
    /// turn a -0.0 coordinate into +0.0).
    fn rebased(&self, p: Point3<f64>) -> Point3<f64> {
        if self.rebase == Vector3::zeros() {
            p
        } else {
            p + self.rebase
        }
    }
}

/// The shift [`local_origin_for`] the ensemble's first point, subtracted from every point,
/// pose and sensor origin and added to [`Ensemble::georef_offset`]; returns it.
pub fn shift_to_local_origin(ensemble: &mut Ensemble) -> Option<Vector3<f64>> {
    let mut frame = LocalFrame::new();
    frame.begin_input(ensemble.georef_offset);
    let off = frame.place_scans(&mut ensemble.scans)?;
    ensemble.georef_offset = frame.georef_offset();
    Some(off)
}

/// The warning a read gives when it shifted `path`'s points by `off`.
pub fn shift_warning(path: &Path, off: &Vector3<f64>) -> String {
    format!(
        "{}: coordinates exceed {LARGE_COORDINATE} m; shifted to a local origin by ({}, {}, {}) \
         (recorded as georef_offset)",
        path.display(),
        off.x,
        off.y,
        off.z
    )
}
