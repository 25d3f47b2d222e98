//! Batch meshing of scans borrowed as slices: the one path from points to a mesh.

use std::time::{Duration, Instant};

use mb_core::{MeshError, MeshOutput, MesherSettings, Scan};
use nalgebra::Point3;

use crate::error::VoxelMapError;
use crate::map::{PointAttributes, VoxelMap};
use crate::mesh::MeshParams;
use crate::mesher::factory::{map_err, params_from_settings};

/// One scan borrowed as slices: world-frame positions, optional per-point attributes and the
/// sensor origin that orients the normals.
#[derive(Debug, Clone, Copy)]
pub struct ScanSlices<'a> {
    /// The scan's name, for error messages.
    pub name: &'a str,
    /// Points in the world frame.
    pub positions: &'a [Point3<f64>],
    /// Per-point intensity / temperature (each one value per point or `None`).
    pub attributes: PointAttributes<'a>,
    /// The sensor's position in the world frame (`None`: normals face away from the centroid
    /// of the points inserted without one).
    pub sensor_origin_in_world: Option<Point3<f64>>,
}

impl<'a> ScanSlices<'a> {
    /// The slices of a reader's scan.
    pub fn of_scan(scan: &'a Scan) -> Self {
        Self {
            name: &scan.name,
            positions: &scan.cloud.positions,
            attributes: PointAttributes::of_cloud(&scan.cloud),
            sensor_origin_in_world: scan.sensor_origin_in_world,
        }
    }
}

/// The batch voxel-planes mesh of scans handed over one by one as borrowed slices (nothing is
/// copied): a map without change tracking that each scan is inserted into, meshed by
/// [`VoxelPlanesBatch::finish`]. [`crate::VoxelPlanesMesher`] and [`crate::VoxelPlanesStreaming`]
/// run exactly this, so a caller holding its points elsewhere (numpy arrays) gets their output
/// to the byte.
///
/// ```
/// use mb_core::MesherSettings;
/// use mb_voxel_planes::{PointAttributes, ScanSlices, VoxelPlanesBatch};
/// use nalgebra::Point3;
///
/// let pts: Vec<Point3<f64>> = (0..400)
///     .map(|i| Point3::new((i % 20) as f64 * 0.01, (i / 20) as f64 * 0.01, 0.05))
///     .collect();
/// let mut batch = VoxelPlanesBatch::from_settings(&MesherSettings::new(0.1))?;
/// batch.insert(ScanSlices {
///     name: "floor",
///     positions: &pts,
///     attributes: PointAttributes::default(),
///     sensor_origin_in_world: Some(Point3::new(0.1, 0.1, 2.0)),
/// })?;
/// let out = batch.finish()?;
/// assert_eq!(out.counters["points"], 400.0);
/// assert!(out.mesh.triangle_count() > 0);
/// # Ok::<(), mb_core::MeshError>(())
/// ```
#[derive(Debug, Clone)]
pub struct VoxelPlanesBatch {
    map: VoxelMap,
    params: MeshParams,
    /// Time spent inserting so far.
    accumulate: Duration,
}

impl VoxelPlanesBatch {
    /// An empty batch of voxel edge `voxel_size` metres meshed with `params`.
    pub fn new(voxel_size: f64, params: MeshParams) -> Result<Self, MeshError> {
        let map = VoxelMap::new(voxel_size)
            .map_err(map_err)?
            .without_change_tracking();
        Ok(Self {
            map,
            params,
            accumulate: Duration::ZERO,
        })
    }

    /// An empty batch with the voxel size and parameters of `settings` (unknown names and bad
    /// values rejected, as [`crate::VoxelPlanesFactory`] does).
    pub fn from_settings(settings: &MesherSettings) -> Result<Self, MeshError> {
        let (voxel_size, params) = params_from_settings(settings)?;
        Self::new(voxel_size, params)
    }

    /// Insert one scan. A non-finite point is [`MeshError::NonFiniteInput`] naming the scan
    /// and the point's index; on any error nothing of the scan is inserted.
    pub fn insert(&mut self, scan: ScanSlices<'_>) -> Result<(), MeshError> {
        self.insert_from(scan, 0)
    }

    /// [`VoxelPlanesBatch::insert`] of a part of a scan whose first point has index `first`
    /// in the scan (for the error's index).
    pub(crate) fn insert_from(
        &mut self,
        scan: ScanSlices<'_>,
        first: usize,
    ) -> Result<(), MeshError> {
        let t0 = Instant::now();
        let r = self
            .map
            .insert(scan.positions, scan.sensor_origin_in_world, scan.attributes)
            .map_err(|e| insert_error(scan.name, first, e));
        self.accumulate += t0.elapsed();
        r
    }

    /// Points inserted so far.
    pub fn point_count(&self) -> u64 {
        self.map.point_count()
    }

    /// The map built so far.
    pub fn map(&self) -> &VoxelMap {
        &self.map
    }

    /// Mesh the map: the phases `accumulate` (the inserts), `window`, `fit`, `fill`, `cut`,
    /// `triangulate` and the counters of [`mesh_map`]. [`MeshError::EmptyInput`] when no point
    /// was inserted.
    pub fn finish(mut self) -> Result<MeshOutput, MeshError> {
        self.map.release_insert_buffers();
        if self.map.is_empty() {
            return Err(MeshError::EmptyInput);
        }
        let mut out = MeshOutput::default();
        out.timings.push("accumulate", self.accumulate);
        mesh_map(&self.map, &self.params, self.map.point_count(), &mut out);
        Ok(out)
    }
}

/// The error of inserting the points of scan `scan` whose first has index `first` in it: a
/// non-finite point named by its index in the scan, anything else the mesher's failure.
pub(crate) fn insert_error(scan: &str, first: usize, e: VoxelMapError) -> MeshError {
    match e {
        VoxelMapError::NonFinitePoint { index } => MeshError::NonFiniteInput {
            scan: scan.to_string(),
            index: first + index,
        },
        e => map_err(e),
    }
}

/// Mesh a built map into `out`: the phases after `accumulate` and the counters
/// (`occupied_voxels`, `polygons`, `planar_voxels`, `map_bytes`, `map_bytes_per_voxel`,
/// `points`) that [`VoxelPlanesMesher`] reports, for callers that build the map themselves.
pub fn mesh_map(map: &VoxelMap, params: &MeshParams, points: u64, out: &mut MeshOutput) {
    let (mesh, polygons, planar) = map.triangle_mesh_timed(params, &mut out.timings);
    out.mesh = mesh;
    let c = &mut out.counters;
    c.insert("occupied_voxels".into(), map.len() as f64);
    c.insert("polygons".into(), polygons as f64);
    c.insert("planar_voxels".into(), planar as f64);
    c.insert("map_bytes".into(), map.map_bytes() as f64);
    c.insert(
        "map_bytes_per_voxel".into(),
        map.map_bytes() as f64 / map.len().max(1) as f64,
    );
    c.insert("points".into(), points as f64);
}
