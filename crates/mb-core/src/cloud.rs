//! Point clouds and scan ensembles.
//!
//! Coordinate spaces are named in every field: `*_in_world` is the ensemble's common metric,
//! right-handed, z-up frame; `*_in_scan` is one scanner's own frame; `world_from_scan` maps the
//! second to the first (`point_in_world = world_from_scan * point_in_scan`).
//!
//! Positions are `f64`. A scan 5 km from its georeference origin still resolves 10 µm in `f64`,
//! while `f32` would round to 0.5 mm at 5 km and to 0.5 m at UTM scale (5·10⁶ m); readers shift
//! large coordinates to a local origin (recorded in [`Ensemble::georef_offset`]) but `f64` keeps
//! the unshifted case exact too. Memory is 24 bytes per position, i.e. 29 MB for one 1.2 M-point
//! thermogauss scan.

use nalgebra::{Isometry3, Point3, Vector3};

/// One RGB colour, 8 bits per channel.
pub type Rgb = [u8; 3];

/// A set of points with optional per-point attributes (structure of arrays).
///
/// Every `Some` attribute vector has exactly `positions.len()` entries; [`PointCloud::validate`]
/// checks this and that every position is finite.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PointCloud {
    /// Point positions in metres, in the frame named by the owner (world for [`Scan::cloud`]).
    pub positions: Vec<Point3<f64>>,
    /// Reflectance or intensity, in the unit of the source (3DTK reflectance, LAS intensity, ...).
    pub intensity: Option<Vec<f32>>,
    /// Temperature in degrees Celsius (the thermal scan sets).
    pub temperature: Option<Vec<f32>>,
    /// Colour.
    pub color: Option<Vec<Rgb>>,
    /// Unit normals, when the source provides them.
    pub normals: Option<Vec<Vector3<f32>>>,
}

/// Which optional attributes a cloud carries.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct AttributeSet {
    /// Intensity / reflectance present.
    pub intensity: bool,
    /// Temperature present.
    pub temperature: bool,
    /// Colour present.
    pub color: bool,
    /// Normals present.
    pub normals: bool,
}

impl AttributeSet {
    /// Names of the attributes present, in a fixed order.
    pub fn names(&self) -> Vec<&'static str> {
        let mut v = Vec::new();
        if self.intensity {
            v.push("intensity");
        }
        if self.temperature {
            v.push("temperature");
        }
        if self.color {
            v.push("color");
        }
        if self.normals {
            v.push("normals");
        }
        v
    }
}

/// An inconsistency found by [`PointCloud::validate`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CloudError {
    /// An attribute vector's length differs from the number of positions.
    #[error("attribute `{attribute}` has {found} values but the cloud has {expected} points")]
    AttributeLength {
        /// Attribute name.
        attribute: &'static str,
        /// Number of positions.
        expected: usize,
        /// Number of attribute values.
        found: usize,
    },
    /// A position is NaN or infinite.
    #[error("point {index} has a non-finite coordinate ({x}, {y}, {z})")]
    NonFinite {
        /// Index of the point.
        index: usize,
        /// x coordinate.
        x: f64,
        /// y coordinate.
        y: f64,
        /// z coordinate.
        z: f64,
    },
}

impl PointCloud {
    /// A cloud of bare positions.
    pub fn from_positions(positions: Vec<Point3<f64>>) -> Self {
        Self {
            positions,
            ..Self::default()
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// True when the cloud has no points.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// Append one point; each attribute value is stored only when the cloud carries that
    /// attribute (the others are ignored), so the vectors stay aligned.
    pub fn push_point(
        &mut self,
        position: Point3<f64>,
        intensity: f32,
        temperature: f32,
        color: Rgb,
        normal: Vector3<f32>,
    ) {
        self.positions.push(position);
        if let Some(v) = self.intensity.as_mut() {
            v.push(intensity);
        }
        if let Some(v) = self.temperature.as_mut() {
            v.push(temperature);
        }
        if let Some(v) = self.color.as_mut() {
            v.push(color);
        }
        if let Some(v) = self.normals.as_mut() {
            v.push(normal);
        }
    }

    /// Remove every point, keeping the vectors (and their capacity) of the attributes present.
    pub fn clear(&mut self) {
        self.positions.clear();
        for v in [&mut self.intensity, &mut self.temperature]
            .into_iter()
            .flatten()
        {
            v.clear();
        }
        if let Some(v) = self.color.as_mut() {
            v.clear();
        }
        if let Some(v) = self.normals.as_mut() {
            v.clear();
        }
    }

    /// Which attributes are present.
    pub fn attributes(&self) -> AttributeSet {
        AttributeSet {
            intensity: self.intensity.is_some(),
            temperature: self.temperature.is_some(),
            color: self.color.is_some(),
            normals: self.normals.is_some(),
        }
    }

    /// Check attribute lengths and that all positions are finite.
    pub fn validate(&self) -> Result<(), CloudError> {
        let n = self.positions.len();
        let check = |attribute: &'static str, found: Option<usize>| match found {
            Some(found) if found != n => Err(CloudError::AttributeLength {
                attribute,
                expected: n,
                found,
            }),
            _ => Ok(()),
        };
        check("intensity", self.intensity.as_ref().map(Vec::len))?;
        check("temperature", self.temperature.as_ref().map(Vec::len))?;
        check("color", self.color.as_ref().map(Vec::len))?;
        check("normals", self.normals.as_ref().map(Vec::len))?;
        if let Some((index, p)) = self
            .positions
            .iter()
            .enumerate()
            .find(|(_, p)| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
        {
            return Err(CloudError::NonFinite {
                index,
                x: p.x,
                y: p.y,
                z: p.z,
            });
        }
        Ok(())
    }

    /// Axis-aligned bounds of the positions, `None` when empty.
    pub fn bounds(&self) -> Option<Aabb> {
        Aabb::from_points(self.positions.iter())
    }

    /// Append another cloud. Attributes present in only one of the two are dropped, so the
    /// result stays consistent.
    pub fn append(&mut self, other: &PointCloud) {
        let was_empty = self.positions.is_empty();
        fn merge<T: Clone>(mine: &mut Option<Vec<T>>, theirs: &Option<Vec<T>>, was_empty: bool) {
            match (mine.as_mut(), theirs) {
                (Some(a), Some(b)) => a.extend_from_slice(b),
                (None, Some(b)) if was_empty => *mine = Some(b.clone()),
                _ => *mine = None,
            }
        }
        merge(&mut self.intensity, &other.intensity, was_empty);
        merge(&mut self.temperature, &other.temperature, was_empty);
        merge(&mut self.color, &other.color, was_empty);
        merge(&mut self.normals, &other.normals, was_empty);
        self.positions.extend_from_slice(&other.positions);
    }

    /// Keep the points whose index satisfies `keep`, with their attributes.
    pub fn filter_by_index(&self, mut keep: impl FnMut(usize) -> bool) -> PointCloud {
        let idx: Vec<usize> = (0..self.len()).filter(|&i| keep(i)).collect();
        fn pick<T: Clone>(v: &Option<Vec<T>>, idx: &[usize]) -> Option<Vec<T>> {
            v.as_ref()
                .map(|v| idx.iter().map(|&i| v[i].clone()).collect())
        }
        PointCloud {
            positions: idx.iter().map(|&i| self.positions[i]).collect(),
            intensity: pick(&self.intensity, &idx),
            temperature: pick(&self.temperature, &idx),
            color: pick(&self.color, &idx),
            normals: pick(&self.normals, &idx),
        }
    }
}

/// An axis-aligned bounding box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// Minimum corner.
    pub min: Point3<f64>,
    /// Maximum corner.
    pub max: Point3<f64>,
}

impl Aabb {
    /// Bounds of a set of points, `None` when there are none.
    pub fn from_points<'a>(points: impl IntoIterator<Item = &'a Point3<f64>>) -> Option<Self> {
        let mut it = points.into_iter();
        let first = *it.next()?;
        let mut b = Aabb {
            min: first,
            max: first,
        };
        for p in it {
            b.grow(p);
        }
        Some(b)
    }

    /// Enlarge to contain `p`.
    pub fn grow(&mut self, p: &Point3<f64>) {
        self.min = self.min.inf(p);
        self.max = self.max.sup(p);
    }

    /// Smallest box containing both.
    pub fn union(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: self.min.inf(&other.min),
            max: self.max.sup(&other.max),
        }
    }

    /// Edge lengths.
    pub fn extent(&self) -> Vector3<f64> {
        self.max - self.min
    }

    /// Length of the diagonal.
    pub fn diagonal(&self) -> f64 {
        self.extent().norm()
    }
}

/// One registered scan: its points in the world frame, its pose and its sensor origin.
#[derive(Debug, Clone, PartialEq)]
pub struct Scan {
    /// A short name (`scan001`, a file stem, ...).
    pub name: String,
    /// The scanner pose: maps scan-frame coordinates to world coordinates.
    pub world_from_scan: Isometry3<f64>,
    /// Where the sensor was, in the world frame. For a terrestrial scanner this is the
    /// translation of `world_from_scan`; `None` when the source does not say (a bare PLY).
    pub sensor_origin_in_world: Option<Point3<f64>>,
    /// The points, already transformed into the world frame.
    pub cloud: PointCloud,
}

impl Scan {
    /// A scan whose points are given in the world frame, with an identity pose.
    pub fn from_world_cloud(name: impl Into<String>, cloud: PointCloud) -> Self {
        Self {
            name: name.into(),
            world_from_scan: Isometry3::identity(),
            sensor_origin_in_world: None,
            cloud,
        }
    }
}

/// Several registered scans of one place, in one world frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Ensemble {
    /// The scans, in acquisition order.
    pub scans: Vec<Scan>,
    /// Offset added to world coordinates to get back the source's (georeferenced) coordinates:
    /// `point_in_georef = point_in_world + georef_offset`. Zero unless a reader shifted large
    /// coordinates to a local origin.
    pub georef_offset: Vector3<f64>,
}

impl Ensemble {
    /// An ensemble of one scan.
    pub fn single(scan: Scan) -> Self {
        Self {
            scans: vec![scan],
            georef_offset: Vector3::zeros(),
        }
    }

    /// Total number of points over all scans.
    pub fn point_count(&self) -> usize {
        self.scans.iter().map(|s| s.cloud.len()).sum()
    }

    /// True when no scan holds a point.
    pub fn is_empty(&self) -> bool {
        self.point_count() == 0
    }

    /// Bounds over all scans.
    pub fn bounds(&self) -> Option<Aabb> {
        self.scans
            .iter()
            .filter_map(|s| s.cloud.bounds())
            .reduce(|a, b| a.union(&b))
    }

    /// Attributes present in every scan.
    pub fn attributes(&self) -> AttributeSet {
        let mut it = self.scans.iter().map(|s| s.cloud.attributes());
        let Some(mut a) = it.next() else {
            return AttributeSet::default();
        };
        for b in it {
            a.intensity &= b.intensity;
            a.temperature &= b.temperature;
            a.color &= b.color;
            a.normals &= b.normals;
        }
        a
    }

    /// All points of all scans in one cloud (attributes kept where every scan has them).
    pub fn merged_cloud(&self) -> PointCloud {
        let mut out = PointCloud::default();
        out.positions.reserve(self.point_count());
        for s in &self.scans {
            out.append(&s.cloud);
        }
        out
    }

    /// For every point of [`Ensemble::merged_cloud`], the sensor origin of its scan (`None` for
    /// scans without one). Meshers use it to orient normals.
    pub fn sensor_origins_per_point(&self) -> Vec<Option<Point3<f64>>> {
        let mut v = Vec::with_capacity(self.point_count());
        for s in &self.scans {
            v.extend(std::iter::repeat_n(s.sensor_origin_in_world, s.cloud.len()));
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64, z: f64) -> Point3<f64> {
        Point3::new(x, y, z)
    }

    #[test]
    fn validate_catches_length_and_nan() {
        let mut c = PointCloud::from_positions(vec![p(0.0, 0.0, 0.0), p(1.0, 2.0, 3.0)]);
        assert!(c.validate().is_ok());
        c.intensity = Some(vec![1.0]);
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains("intensity") && e.contains("1 values"), "{e}");
        c.intensity = None;
        c.positions[1].y = f64::NAN;
        assert!(matches!(
            c.validate(),
            Err(CloudError::NonFinite { index: 1, .. })
        ));
    }

    #[test]
    fn merge_keeps_common_attributes_only() {
        let mut a = PointCloud::from_positions(vec![p(0.0, 0.0, 0.0)]);
        a.temperature = Some(vec![20.0]);
        a.intensity = Some(vec![1.0]);
        let mut b = PointCloud::from_positions(vec![p(1.0, 0.0, 0.0)]);
        b.temperature = Some(vec![21.0]);
        let mut e = Ensemble::single(Scan::from_world_cloud("a", a));
        e.scans.push(Scan::from_world_cloud("b", b));
        let m = e.merged_cloud();
        assert_eq!(m.len(), 2);
        assert_eq!(m.temperature, Some(vec![20.0, 21.0]));
        assert_eq!(m.intensity, None);
        assert!(m.validate().is_ok());
        assert_eq!(e.attributes().names(), vec!["temperature"]);
        let b = e.bounds().unwrap();
        assert_eq!(b.extent(), Vector3::new(1.0, 0.0, 0.0));
    }

    #[test]
    fn filter_keeps_attributes_aligned() {
        let mut c = PointCloud::from_positions((0..5).map(|i| p(i as f64, 0.0, 0.0)).collect());
        c.intensity = Some((0..5).map(|i| i as f32).collect());
        let f = c.filter_by_index(|i| i % 2 == 0);
        assert_eq!(f.len(), 3);
        assert_eq!(f.intensity, Some(vec![0.0, 2.0, 4.0]));
    }
}
