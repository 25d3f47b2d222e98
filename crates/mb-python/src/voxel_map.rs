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
use pyo3::types::{PyBytes, PyDict, PyTuple};

use crate::chunks::{shift_arg, stream_options, warn_dropped};
use crate::errors::{map_error, mesh_error};
use crate::insert_file::insert_file;
use crate::interrupt::detached;
use crate::map_tiles;
use crate::mesh_arrays::{json_to_py, mesh_result_to_py, MeshResult};
use crate::params;
use crate::polygons::{MapDelta, Polygons};
use crate::scan_ref::{insert_finite, ScanArrays};

/// The incremental voxel-planes map (Ryde, Dhiman & Platt 2013): per-voxel sufficient
/// statistics of every point inserted, meshed as one plane polygon per voxel, re-meshed only
/// around what changed.
#[pyclass(module = "meshbench._native", name = "VoxelMap")]
pub struct PyVoxelMap {
    pub(crate) map: IncrementalMap,
    pub(crate) settings: MesherSettings,
    pub(crate) params: MeshParams,
    kept: BTreeMap<u64, Contribution>,
    next_scan: u64,
}

pub(crate) const PREFIX: &str = "VoxelMap: ";

impl PyVoxelMap {
    /// A Python map of `map` with the meshing parameters given as the constructor's keywords.
    pub(crate) fn from_map_with(
        map: mb_voxel_planes::VoxelMap,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let settings = params::settings(map.voxel_size(), params)?;
        Self::with_map(map, settings)
    }

    /// A Python map of `map` with `settings` (its voxel size must be the map's).
    pub(crate) fn with_settings(
        map: mb_voxel_planes::VoxelMap,
        settings: MesherSettings,
    ) -> PyResult<Self> {
        Self::with_map(map, settings)
    }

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
    /// per-point `intensity` / `temperature` / `colors` (N×3 uint8, or floats in [0, 1]). NaN/Inf points are dropped with a warning (an
    /// error with `strict_nonfinite=True`); on any error the map is unchanged. Returns the
    /// scan's id for `remove`.
    #[pyo3(signature = (points, sensor_origin=None, *, intensity=None, temperature=None, colors=None, keep=true, strict_nonfinite=false))]
    #[allow(clippy::too_many_arguments)]
    fn insert(
        &mut self,
        py: Python<'_>,
        points: &Bound<'_, PyAny>,
        sensor_origin: Option<&Bound<'_, PyAny>>,
        intensity: Option<&Bound<'_, PyAny>>,
        temperature: Option<&Bound<'_, PyAny>>,
        colors: Option<&Bound<'_, PyAny>>,
        keep: bool,
        strict_nonfinite: bool,
    ) -> PyResult<u64> {
        let arrays = ScanArrays::from_py(points, sensor_origin, intensity, temperature, colors)?;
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
        .map_err(|e| map_error(e, PREFIX));
        // A Python map holds its statistics between calls, not the grouping arrays of a
        // shuffled insert (`__sizeof__` counts the map alone).
        map.release_insert_buffers();
        let kept = kept?;
        let id = self.next_scan;
        self.next_scan += 1;
        if let Some(kept) = kept {
            self.kept.insert(id, kept);
        }
        Ok(id)
    }

    /// Stream an input file (or 3DTK folder) into the map chunk by chunk, as
    /// `read_chunks(path, chunk_points, shift=..., ...)` reads it (its scans' sensor origins
    /// and attributes, colour included; non-finite points dropped with a warning), without a
    /// Python array per chunk; GIL released. Returns the points inserted. The scans cannot be
    /// removed (as `insert(keep=False)`). On an error, which names the file and where, the
    /// chunks before it stay inserted.
    #[pyo3(signature = (path, chunk_points=mb_io::DEFAULT_CHUNK_POINTS, *, shift=None, format=None, columns=None, strict_nonfinite=false, reflectance_is_temperature=false, sensor_origin=None))]
    #[allow(clippy::too_many_arguments)]
    fn insert_file(
        &mut self,
        py: Python<'_>,
        path: PathBuf,
        chunk_points: usize,
        shift: Option<&Bound<'_, PyAny>>,
        format: Option<&str>,
        columns: Option<String>,
        strict_nonfinite: bool,
        reflectance_is_temperature: bool,
        sensor_origin: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<u64> {
        if chunk_points == 0 {
            return Err(pyo3::exceptions::PyValueError::new_err(
                "insert_file: chunk_points must be at least 1",
            ));
        }
        let options = stream_options(
            format,
            columns,
            strict_nonfinite,
            reflectance_is_temperature,
            sensor_origin,
        )?;
        let shift = shift_arg(shift)?;
        let done = insert_file(py, &mut self.map, &path, &options, chunk_points, shift)?;
        warn_dropped(py, &path, done.dropped)?;
        Ok(done.points)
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

    /// The map's bytes (the format of `save`): send a map to another process or machine and
    /// rebuild it with `VoxelMap.from_bytes`. Kept scans and meshing parameters are not in it.
    fn to_bytes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        map_tiles::to_bytes(py, self.map.map())
    }

    /// A map from the bytes of `to_bytes` (or of a map file), with meshing parameters as for
    /// the constructor.
    #[staticmethod]
    #[pyo3(signature = (data, **params))]
    fn from_bytes(
        py: Python<'_>,
        data: &[u8],
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PyVoxelMap> {
        let map = map_tiles::from_bytes(py, data, "<bytes>")?;
        Self::from_map_with(map, params)
    }

    /// Pickling: the map's bytes and its meshing parameters (kept scans are not pickled).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        map_tiles::reduce(py, self)
    }

    /// Add another map's statistics: exactly the map one ingest of both maps' points would
    /// have built, in any order of merges. Refuses a map of another voxel size or other
    /// meshing parameters (`ValueError`); the next `update` re-meshes what it touched.
    fn merge(&mut self, py: Python<'_>, other: PyRef<'_, PyVoxelMap>) -> PyResult<()> {
        map_tiles::merge(py, self, &other)
    }

    /// A new map of this map's and `other`'s statistics, neither changed (as a copy of this
    /// map merged with `other`; for pure tasks of a distributed build).
    fn merged(&self, py: Python<'_>, other: PyRef<'_, PyVoxelMap>) -> PyResult<PyVoxelMap> {
        map_tiles::merged(py, self, &other)
    }

    /// The bytes the map holds (`memory_bytes` and the object): what `sys.getsizeof` and Dask's
    /// memory accounting see.
    fn __sizeof__(&self) -> usize {
        self.memory_bytes() + std::mem::size_of::<Self>()
    }

    /// The halo (blocks of 8 voxels) that meshing a tile with this map's parameters reads: 1,
    /// or 0 for the single window without the fill.
    #[getter]
    fn halo_blocks(&self) -> u32 {
        mb_voxel_planes::halo_blocks(&self.params)
    }

    /// The voxels of tile `(i, j, k)` (tiles of `tile_blocks` blocks of 8 voxels per edge) and
    /// of the `halo` blocks around it (default: `halo_blocks`), with the map's global sums.
    #[pyo3(signature = (tile, tile_blocks, halo=None))]
    fn restrict(
        &self,
        py: Python<'_>,
        tile: (i32, i32, i32),
        tile_blocks: u32,
        halo: Option<u32>,
    ) -> PyResult<PyVoxelMap> {
        let (t, h) = (map_tiles::tiling(tile_blocks)?, map_tiles::halo(self, halo));
        let map = self.map.map();
        let sub = detached(py, || map.restrict(t, map_tiles::tile_id(tile), h))?
            .map_err(|e| map_error(e, PREFIX))?;
        map_tiles::like(self, sub)
    }

    /// The map cut into tiles for a distributed build: `{(i, j, k): VoxelMap}`, each voxel in
    /// its own tile and in every tile whose halo holds it, without the global sums (merge
    /// `global_part()` of every part into each tile's owner).
    #[pyo3(signature = (tile_blocks, halo=None))]
    fn split_tiles<'py>(
        &self,
        py: Python<'py>,
        tile_blocks: u32,
        halo: Option<u32>,
    ) -> PyResult<Bound<'py, PyDict>> {
        map_tiles::split(py, self, tile_blocks, halo)
    }

    /// A map without voxels carrying this map's global sums (the points without a sensor
    /// origin, the attribute flags).
    fn global_part(&self, py: Python<'_>) -> PyResult<PyVoxelMap> {
        let map = self.map.map();
        let g = detached(py, || map.global_part())?.map_err(|e| map_error(e, PREFIX))?;
        map_tiles::like(self, g)
    }

    /// The mesh of tile `(i, j, k)`: exactly the triangles of `mesh()` of the whole map whose
    /// voxels lie in the tile, when this map holds the tile and its halo.
    fn mesh_tile<'py>(
        &self,
        py: Python<'py>,
        tile: (i32, i32, i32),
        tile_blocks: u32,
    ) -> PyResult<Bound<'py, PyAny>> {
        map_tiles::mesh_tile(py, self, tile, tile_blocks)
    }

    /// The compact `.vpz` bytes of tile `(i, j, k)`'s planes (those `mesh_tile` solves, lossily
    /// quantised at fixed bits shared by every tile, where `meshbench mesh -o map.vpz` lets rate
    /// control choose; `meshbench convert` decodes them), with
    /// `georef_offset` as the file's offset to the world frame.
    #[pyo3(signature = (tile, tile_blocks, georef_offset=(0.0, 0.0, 0.0)))]
    fn compact_tile<'py>(
        &self,
        py: Python<'py>,
        tile: (i32, i32, i32),
        tile_blocks: u32,
        georef_offset: (f64, f64, f64),
    ) -> PyResult<Bound<'py, PyBytes>> {
        let (x, y, z) = georef_offset;
        map_tiles::compact_tile(py, self, tile, tile_blocks, [x, y, z])
    }

    /// The tiles holding a voxel: a list of dicts with `tile`, `voxels`, `points`, `blocks`
    /// and `bounds` (metres), sorted by tile.
    fn tiles<'py>(&self, py: Python<'py>, tile_blocks: u32) -> PyResult<Vec<Bound<'py, PyDict>>> {
        map_tiles::tiles(py, self, tile_blocks)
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
    pub(crate) fn resolved_params(&self) -> serde_json::Value {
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
