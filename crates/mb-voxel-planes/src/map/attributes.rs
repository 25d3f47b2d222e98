//! Per-point attributes (scalars and colour) passed with inserted points.

/// Optional per-point attributes accompanying [`crate::VoxelMap::insert`]: one value per point
/// or `None`.
#[derive(Debug, Clone, Copy, Default)]
pub struct PointAttributes<'a> {
    /// Intensity / reflectance per point.
    pub intensity: Option<&'a [f32]>,
    /// Temperature (°C) per point.
    pub temperature: Option<&'a [f32]>,
    /// Colour per point (8-bit RGB).
    pub colour: Option<&'a [mb_core::Rgb]>,
}

impl<'a> PointAttributes<'a> {
    /// The attributes of a cloud.
    pub fn of_cloud(cloud: &'a mb_core::PointCloud) -> Self {
        Self {
            intensity: cloud.intensity.as_deref(),
            temperature: cloud.temperature.as_deref(),
            colour: cloud.color.as_deref(),
        }
    }

    /// Whether any per-point value is given.
    pub(crate) fn any(&self) -> bool {
        self.intensity.is_some() || self.temperature.is_some() || self.colour.is_some()
    }

    /// The attributes of the points `range`.
    pub(crate) fn slice(&self, range: std::ops::Range<usize>) -> Self {
        Self {
            intensity: self.intensity.map(|v| &v[range.clone()]),
            temperature: self.temperature.map(|v| &v[range.clone()]),
            colour: self.colour.map(|v| &v[range]),
        }
    }
}
