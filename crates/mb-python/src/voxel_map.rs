//! `meshbench.VoxelMap`: the incremental voxel-planes map for a mapping loop.
//!
//! `insert` a sweep with its sensor origin (the points are read in place when they are a
//! C-contiguous float64 array), `update` to get the polygons that changed, `remove` a scan to
//! correct the map. Removal must subtract exactly what was inserted, so `insert(keep=True)`
//! keeps the statistics the scan added (a [`Contribution`], about 100 bytes per voxel it
//! touched, not its points) until it is removed (`kept_bytes`); `keep=False` keeps nothing and
//! the scan cannot be removed.

use std::collections::BTreeMap;
use std::path::PathBuf;

use mb_core::{MeshOutput, MesherSettings};
use mb_voxel_planes::mesher::params_from_settings;
use mb_voxel_planes::{Contribution, IncrementalMap, MeshParams, VoxelMapError};
use pyo3::exceptions::PyKeyError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{map_error, mesh_error};
use crate::interrupt::detached;
use crate::mesh_arrays::{json_to_py, mesh_result_to_py, MeshResult};
use crate::params;
use crate::polygons::{MapDelta, Polygons};
use crate::scan_ref::{insert_finite, ScanArrays};

/// The incremental voxel-planes map (Ryde, Dhiman & Platt 2013): per-voxel sufficient
/// statistics of every point inserted, meshed as one plane polygon per voxel, re-meshed only
/// around what changed.
#[pyclass(module = "meshbench._native", name = "VoxelMap")]
pub struct PyVoxelMap {
    map: IncrementalMap,
    settings: MesherSettings,
    params: MeshParams,
    kept: BTreeMap<u64, Contribution>,
    next_scan: u64,
}

const PREFIX: &str = "VoxelMap: ";

impl PyVoxelMap {
    fn with_map(map: mb_voxel_planes::VoxelMap, settings: MesherSettings) -> PyResult<Self> {
        let (_, params) = params_from_settings(&settings).map_err(mesh_error)?;
        Ok(Self {
            map: IncrementalMap::new(map),
            settings,
            params,
            kept: BTreeMap::new(),
            next_scan: 0,
        })
    }
}

#[pymethods]
impl PyVoxelMap {
    /// An empty map of voxels of edge `voxel_size` metres. Keyword arguments are the meshing
    /// parameters by their command-line names: `window` ("single", "anchored", "octant"),
    /// `min_points`, `planarity_min`, `skip_nonplanar`, `fill` ("none", "lod", "lod+splat"),
    /// `fill_levels`, `splat_scale` (see `meshbench.methods()`).
    #[new]
    #[pyo3(signature = (voxel_size, **params))]
    fn new(voxel_size: f64, params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let settings = params::settings(voxel_size, params)?;
        let (s, _) = params_from_settings(&settings).map_err(mesh_error)?;
        let map = mb_voxel_planes::VoxelMap::new(s).map_err(|e| map_error(e, PREFIX))?;
        Self::with_map(map, settings)
    }

    /// Insert a sweep: N×3 points in the world frame seen from `sensor_origin` (which orients
    /// the polygons; without it they face away from the sweep's centroid), with optional
    /// per-point `intensity` / `temperature`. NaN/Inf points are dropped with a warning (an
    /// error with `strict_nonfinite=True`); on any error the map is unchanged. Returns the
    /// scan's id for `remove`.
    #[pyo3(signature = (points, sensor_origin=None, *, intensity=None, temperature=None, keep=true, strict_nonfinite=false))]
    #[allow(clippy::too_many_arguments)]
    fn insert(
        &mut self,
        py: Python<'_>,
        points: &Bound<'_, PyAny>,
        sensor_origin: Option<&Bound<'_, PyAny>>,
        intensity: Option<&Bound<'_, PyAny>>,
        temperature: Option<&Bound<'_, PyAny>>,
        keep: bool,
        strict_nonfinite: bool,
    ) -> PyResult<u64> {
        let arrays = ScanArrays::from_py(points, sensor_origin, intensity, temperature)?;
        let scan = arrays.scan_ref()?;
        let map = &mut self.map;
        let kept = insert_finite(py, &scan, strict_nonfinite, nonfinite_at, |s| {
            let (points, attributes) = (s.points, s.attributes());
            if keep {
                map.insert_kept(points, s.origin, attributes).map(Some)
            } else {
                map.insert(points, s.origin, attributes).map(|()| None)
            }
        })?
        .map_err(|e| map_error(e, PREFIX))?;
        let id = self.next_scan;
        self.next_scan += 1;
        if let Some(kept) = kept {
            self.kept.insert(id, kept);
        }
        Ok(id)
    }

    /// Remove the scan `insert` returned `scan_id` for (inserted with `keep=True`): its
    /// points leave the statistics exactly, voxels left empty are deleted; the next `update`
    /// re-meshes around them.
    fn remove(&mut self, py: Python<'_>, scan_id: u64) -> PyResult<()> {
        let Some(kept) = self.kept.get(&scan_id) else {
            return Err(PyKeyError::new_err(format!(
                "no scan {scan_id} to remove: it was removed already, inserted with keep=False, \
                 or inserted into another map (kept scans: {:?})",
                self.kept.keys().collect::<Vec<_>>()
            )));
        };
        let map = &mut self.map;
        detached(py, || map.remove_contribution(kept))?.map_err(|e| map_error(e, PREFIX))?;
        self.kept.remove(&scan_id);
        Ok(())
    }

    /// Re-mesh what changed since the last update (everything the first time) and return the
    /// change: polygons new or different, keys of polygons gone. Afterwards `polygons()`
    /// equals the polygons of `mesh()` exactly.
    fn update(&mut self, py: Python<'_>) -> PyResult<MapDelta> {
        let map = &mut self.map;
        let params = &self.params;
        let delta = detached(py, || map.update(params))?;
        MapDelta::new(py, delta, self.map.map().face_scalars(&self.params))
    }

    /// The polygons as of the last `update`, sorted by voxel key.
    fn polygons(&self, py: Python<'_>) -> PyResult<Polygons> {
        let map = &self.map;
        Ok(Polygons::new(detached(py, || map.polygons())?))
    }

    /// The whole map meshed now (the batch path, independent of `update`): a
    /// `meshbench.Mesh` equal to `meshbench.mesh` of every point inserted and not removed.
    fn mesh<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut out = MeshOutput::default();
        let (map, params, timings) = (self.map.map(), &self.params, &mut out.timings);
        let (mesh, _, _) = detached(py, || map.triangle_mesh_timed(params, timings))?;
        out.mesh = mesh;
        mesh_result_to_py(
            py,
            MeshResult {
                out,
                method: mb_voxel_planes::mesher::NAME.to_string(),
                params: self.resolved_params(),
                georef_offset: nalgebra::Vector3::zeros(),
            },
        )
    }

    /// A new map of voxels twice as large, merging 2×2×2 voxels (same meshing parameters; no
    /// scan of this map can be removed from it).
    fn coarsen(&self, py: Python<'_>) -> PyResult<PyVoxelMap> {
        let map = self.map.map();
        let coarse = detached(py, || map.coarsen())?;
        let mut settings = self.settings.clone();
        settings.voxel_size = coarse.voxel_size();
        Self::with_map(coarse, settings)
    }

    /// Save the statistics to `path` (compact versioned binary, written atomically). Kept
    /// scans and meshing parameters are not saved.
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        let map = self.map.map();
        detached(py, || map.save(&path))?.map_err(|e| map_error(e, PREFIX))
    }

    /// Load a map saved by `save` (or by the Rust `VoxelMap::save`), with meshing parameters
    /// as for the constructor. The first `update` re-meshes it whole.
    #[staticmethod]
    #[pyo3(signature = (path, **params))]
    fn load(
        py: Python<'_>,
        path: PathBuf,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PyVoxelMap> {
        let map = detached(py, || mb_voxel_planes::VoxelMap::load(&path))?
            .map_err(|e| map_error(e, PREFIX))?;
        let settings = params::settings(map.voxel_size(), params)?;
        Self::with_map(map, settings)
    }

    /// Number of occupied voxels.
    fn __len__(&self) -> usize {
        self.map.map().len()
    }

    /// Voxel edge length in metres.
    #[getter]
    fn voxel_size(&self) -> f64 {
        self.map.map().voxel_size()
    }

    /// Points in the map (inserted and not removed).
    #[getter]
    fn point_count(&self) -> u64 {
        self.map.map().point_count()
    }

    /// Bytes of the voxel statistics.
    #[getter]
    fn map_bytes(&self) -> usize {
        self.map.map().map_bytes()
    }

    /// Bytes of the incremental mesh cache (the plane record of every polygon).
    #[getter]
    fn cache_bytes(&self) -> usize {
        self.map.cache_bytes()
    }

    /// Bytes of the statistics kept for `remove` (one entry per voxel a kept scan touched).
    #[getter]
    fn kept_bytes(&self) -> usize {
        self.kept.values().map(Contribution::heap_bytes).sum()
    }

    /// All of the above: the memory the map holds.
    #[getter]
    fn memory_bytes(&self) -> usize {
        self.map_bytes() + self.cache_bytes() + self.kept_bytes()
    }

    /// Ids of the scans that can be removed.
    #[getter]
    fn scan_ids(&self) -> Vec<u64> {
        self.kept.keys().copied().collect()
    }

    /// The meshing parameters, resolved (defaults filled in).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_to_py(py, &self.resolved_params())
    }

    fn __repr__(&self) -> String {
        format!(
            "VoxelMap(voxel_size={}, {} voxels, {} points, {} kept scans)",
            self.map.map().voxel_size(),
            self.map.map().len(),
            self.map.map().point_count(),
            self.kept.len()
        )
    }
}

impl PyVoxelMap {
    fn resolved_params(&self) -> serde_json::Value {
        use mb_core::Mesher;
        mb_voxel_planes::VoxelPlanesMesher {
            voxel_size: self.map.map().voxel_size(),
            params: self.params,
        }
        .params()
    }
}

/// The index of the point a map refused as non-finite.
fn nonfinite_at(e: &VoxelMapError) -> Option<usize> {
    match e {
        VoxelMapError::NonFinitePoint { index } => Some(*index),
        _ => None,
    }
}
