//! One scan's points and attributes borrowed from numpy or a `Cloud`, and inserting it into a
//! voxel map or the voxel-planes batch the way the command line's readers would hand it over.

use mb_core::Scan;
use mb_voxel_planes::{PointAttributes, ScanSlices};
use nalgebra::Point3;
use pyo3::prelude::*;

use crate::arrays::{
    colors_arg, keep_finite, nonfinite_error, origin_arg, points_arg, scalars_arg, warn_dropped,
    Points, Scalars,
};
use crate::interrupt::detached;

/// One scan's points and attributes, borrowed.
pub struct ScanRef<'a> {
    /// Name used in error messages.
    pub name: &'a str,
    /// Points in the world frame.
    pub points: &'a [Point3<f64>],
    /// The sensor's position, to orient normals.
    pub origin: Option<Point3<f64>>,
    /// Intensity per point.
    pub intensity: Option<&'a [f32]>,
    /// Temperature per point.
    pub temperature: Option<&'a [f32]>,
    /// Colour per point.
    pub colour: Option<&'a [mb_core::Rgb]>,
}

impl<'a> ScanRef<'a> {
    /// A reader's scan.
    pub fn of_scan(scan: &'a Scan) -> Self {
        Self {
            name: &scan.name,
            points: &scan.cloud.positions,
            origin: scan.sensor_origin_in_world,
            intensity: scan.cloud.intensity.as_deref(),
            temperature: scan.cloud.temperature.as_deref(),
            colour: scan.cloud.color.as_deref(),
        }
    }

    /// The scan as the voxel-planes batch takes it.
    pub fn slices(&self) -> ScanSlices<'a> {
        ScanSlices {
            name: self.name,
            positions: self.points,
            attributes: self.attributes(),
            sensor_origin_in_world: self.origin,
        }
    }

    /// The per-point attributes as the map takes them.
    pub fn attributes(&self) -> PointAttributes<'a> {
        PointAttributes {
            intensity: self.intensity,
            temperature: self.temperature,
            colour: self.colour,
        }
    }
}

/// One scan's arrays from Python, held so that a [`ScanRef`] can borrow them.
pub struct ScanArrays<'py> {
    points: Points<'py>,
    origin: Option<Point3<f64>>,
    intensity: Option<Scalars<'py>>,
    temperature: Option<Scalars<'py>>,
    colour: Option<Vec<mb_core::Rgb>>,
}

impl<'py> ScanArrays<'py> {
    /// The N×3 `points`, the sensor origin and the optional per-point values, checked.
    pub fn from_py(
        points: &Bound<'py, PyAny>,
        sensor_origin: Option<&Bound<'py, PyAny>>,
        intensity: Option<&Bound<'py, PyAny>>,
        temperature: Option<&Bound<'py, PyAny>>,
        colors: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Self> {
        let points = points_arg(points, "points")?;
        let n = points.as_slice()?.len();
        Ok(Self {
            origin: origin_arg(sensor_origin)?,
            intensity: scalars_arg(intensity, n, "intensity")?,
            temperature: scalars_arg(temperature, n, "temperature")?,
            colour: colors_arg(colors, n)?,
            points,
        })
    }

    /// The scan, borrowing the arrays.
    pub fn scan_ref(&self) -> PyResult<ScanRef<'_>> {
        Ok(ScanRef {
            name: "points",
            points: self.points.as_slice()?,
            origin: self.origin,
            intensity: self.intensity.as_ref().map(Scalars::as_slice).transpose()?,
            temperature: self
                .temperature
                .as_ref()
                .map(Scalars::as_slice)
                .transpose()?,
            colour: self.colour.as_deref(),
        })
    }
}

/// Run `insert` on `scan` the way the command line's readers would hand the scan over: when it
/// refuses a non-finite point (`nonfinite_at` reads the point's index from its error), the scan
/// is refused with `strict_nonfinite`, else inserted again without such points (with a
/// warning). The maps and the batch validate before changing anything, so the filtering copy
/// is made only for a scan that holds such a point. The insert runs with the GIL released.
pub fn insert_finite<T: Send, E: Send>(
    py: Python<'_>,
    scan: &ScanRef<'_>,
    strict_nonfinite: bool,
    nonfinite_at: impl Fn(&E) -> Option<usize>,
    mut insert: impl FnMut(&ScanRef<'_>) -> Result<T, E> + Send,
) -> PyResult<Result<T, E>> {
    let first = detached(py, || insert(scan))?;
    let Some(index) = first.as_ref().err().and_then(&nonfinite_at) else {
        return Ok(first);
    };
    if strict_nonfinite {
        return Err(nonfinite_error(scan.name, index));
    }
    let finite = keep_finite(scan.points, scan.intensity, scan.temperature, scan.colour);
    warn_dropped(py, scan.name, finite.dropped)?;
    let finite_scan = ScanRef {
        name: scan.name,
        points: &finite.points,
        origin: scan.origin,
        intensity: finite.intensity.as_deref(),
        temperature: finite.temperature.as_deref(),
        colour: finite.colour.as_deref(),
    };
    detached(py, || insert(&finite_scan))
}
