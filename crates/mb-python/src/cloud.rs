//! `meshbench.Cloud` and `meshbench.Scan`: what `meshbench.read` returns.
//!
//! A cloud keeps the reader's [`Ensemble`] itself, so `meshbench.mesh(cloud, ...)` meshes
//! exactly what `meshbench mesh FILE` meshes (every scan with its own sensor origin, the
//! georeferencing offset). Its arrays are copies made on first access and cached, read-only.

use std::sync::{Arc, OnceLock};

use mb_core::{Ensemble, PointCloud};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::arrays::{cached, column, rows3};
use crate::mesh_arrays::offset_to_py;

/// Arrays built once per object, shared by every access.
#[derive(Default)]
struct ArrayCache {
    points: OnceLock<Py<PyAny>>,
    intensity: OnceLock<Py<PyAny>>,
    temperature: OnceLock<Py<PyAny>>,
    colors: OnceLock<Py<PyAny>>,
    normals: OnceLock<Py<PyAny>>,
}

/// The arrays of a point cloud (or of several concatenated).
fn cloud_arrays<'py>(
    py: Python<'py>,
    clouds: &[&PointCloud],
    cache: &ArrayCache,
    field: Field,
) -> PyResult<Bound<'py, PyAny>> {
    let all = |f: &dyn Fn(&PointCloud) -> bool| clouds.iter().all(|c| f(c));
    match field {
        Field::Points => cached(py, &cache.points, || {
            let v: Vec<_> = clouds
                .iter()
                .flat_map(|c| c.positions.iter().copied())
                .collect();
            Ok(rows3::<_, f64>(py, v)?.into_any())
        }),
        Field::Intensity => cached(py, &cache.intensity, || {
            if !all(&|c| c.intensity.is_some()) {
                return Ok(py.None().into_bound(py));
            }
            let v = clouds
                .iter()
                .flat_map(|c| c.intensity.iter().flatten().copied())
                .collect();
            Ok(column::<f32>(py, v).into_any())
        }),
        Field::Temperature => cached(py, &cache.temperature, || {
            if !all(&|c| c.temperature.is_some()) {
                return Ok(py.None().into_bound(py));
            }
            let v = clouds
                .iter()
                .flat_map(|c| c.temperature.iter().flatten().copied())
                .collect();
            Ok(column::<f32>(py, v).into_any())
        }),
        Field::Colors => cached(py, &cache.colors, || {
            if !all(&|c| c.color.is_some()) {
                return Ok(py.None().into_bound(py));
            }
            let v: Vec<[u8; 3]> = clouds
                .iter()
                .flat_map(|c| c.color.iter().flatten().copied())
                .collect();
            Ok(rows3::<_, u8>(py, v)?.into_any())
        }),
        Field::Normals => cached(py, &cache.normals, || {
            if !all(&|c| c.normals.is_some()) {
                return Ok(py.None().into_bound(py));
            }
            let v: Vec<_> = clouds
                .iter()
                .flat_map(|c| c.normals.iter().flatten().copied())
                .collect();
            Ok(rows3::<_, f32>(py, v)?.into_any())
        }),
    }
}

#[derive(Clone, Copy)]
enum Field {
    Points,
    Intensity,
    Temperature,
    Colors,
    Normals,
}

/// A point cloud read from a file or 3DTK folder: every scan, its sensor pose and per-point
/// attributes, in metres, right-handed, z up. Pass it to `meshbench.mesh` as it is.
#[pyclass(frozen, module = "meshbench._native")]
pub struct Cloud {
    /// The scans as the reader made them.
    pub ensemble: Arc<Ensemble>,
    format: String,
    dropped_nonfinite: usize,
    warnings: Vec<String>,
    cache: ArrayCache,
}

impl Cloud {
    /// A cloud from a reader's result.
    pub fn new(loaded: mb_io::Loaded) -> Self {
        Self {
            ensemble: Arc::new(loaded.ensemble),
            format: loaded.format,
            dropped_nonfinite: loaded.dropped_nonfinite,
            warnings: loaded.warnings,
            cache: ArrayCache::default(),
        }
    }

    fn clouds(&self) -> Vec<&PointCloud> {
        self.ensemble.scans.iter().map(|s| &s.cloud).collect()
    }
}

#[pymethods]
impl Cloud {
    /// All points of all scans, N×3 float64 (read-only).
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &self.clouds(), &self.cache, Field::Points)
    }

    /// Intensity / reflectance per point (float32), or None unless every scan has it.
    #[getter]
    fn intensity<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &self.clouds(), &self.cache, Field::Intensity)
    }

    /// Temperature (°C) per point (float32), or None unless every scan has it.
    #[getter]
    fn temperature<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &self.clouds(), &self.cache, Field::Temperature)
    }

    /// RGB per point, N×3 uint8, or None unless every scan has it.
    #[getter]
    fn colors<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &self.clouds(), &self.cache, Field::Colors)
    }

    /// Unit normal per point, N×3 float32, or None unless every scan has it.
    #[getter]
    fn normals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &self.clouds(), &self.cache, Field::Normals)
    }

    /// The scans, in acquisition order.
    #[getter]
    fn scans(&self) -> Vec<Scan> {
        (0..self.ensemble.scans.len())
            .map(|index| Scan {
                ensemble: Arc::clone(&self.ensemble),
                index,
                cache: ArrayCache::default(),
            })
            .collect()
    }

    /// Offset to add to the points to get the file's (georeferenced) coordinates back; zero
    /// unless the reader shifted coordinates beyond 100 km to a local origin.
    #[getter]
    fn georef_offset<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        offset_to_py(py, self.ensemble.georef_offset)
    }

    /// The format the reader detected, e.g. `"3dtk uosr"`, `"ply binary_little_endian"`.
    #[getter]
    fn format(&self) -> &str {
        &self.format
    }

    /// Points dropped because a coordinate was NaN or infinite.
    #[getter]
    fn dropped_nonfinite(&self) -> usize {
        self.dropped_nonfinite
    }

    /// The reader's warnings (also issued as Python warnings when reading).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    fn __len__(&self) -> usize {
        self.ensemble.point_count()
    }

    fn __repr__(&self) -> String {
        format!(
            "Cloud({} points in {} scan(s), format {:?})",
            self.ensemble.point_count(),
            self.ensemble.scans.len(),
            self.format
        )
    }
}

/// One scan of a `Cloud`: its points in the world frame, its pose and sensor origin.
#[pyclass(frozen, module = "meshbench._native")]
pub struct Scan {
    ensemble: Arc<Ensemble>,
    index: usize,
    cache: ArrayCache,
}

impl Scan {
    fn scan(&self) -> PyResult<&mb_core::Scan> {
        self.ensemble
            .scans
            .get(self.index)
            .ok_or_else(|| pyo3::exceptions::PyIndexError::new_err("scan index out of range"))
    }
}

#[pymethods]
impl Scan {
    /// The scan's name (file stem, e.g. `scan000`).
    #[getter]
    fn name(&self) -> PyResult<String> {
        Ok(self.scan()?.name.clone())
    }

    /// Points in the world frame, N×3 float64 (read-only).
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &[&self.scan()?.cloud], &self.cache, Field::Points)
    }

    /// Intensity / reflectance per point (float32) or None.
    #[getter]
    fn intensity<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &[&self.scan()?.cloud], &self.cache, Field::Intensity)
    }

    /// Temperature (°C) per point (float32) or None.
    #[getter]
    fn temperature<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &[&self.scan()?.cloud], &self.cache, Field::Temperature)
    }

    /// RGB per point (N×3 uint8) or None.
    #[getter]
    fn colors<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &[&self.scan()?.cloud], &self.cache, Field::Colors)
    }

    /// Unit normal per point (N×3 float32) or None.
    #[getter]
    fn normals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cloud_arrays(py, &[&self.scan()?.cloud], &self.cache, Field::Normals)
    }

    /// The sensor's position in the world frame, (3,) float64, or None when unknown.
    #[getter]
    fn sensor_origin<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArray1<f64>>>> {
        Ok(self
            .scan()?
            .sensor_origin_in_world
            .map(|o| PyArray1::from_vec(py, vec![o.x, o.y, o.z])))
    }

    /// The scan's pose: the 4×4 homogeneous matrix with `point_in_world = world_from_scan @
    /// point_in_scan`.
    #[getter]
    fn world_from_scan<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let m = self.scan()?.world_from_scan.to_homogeneous();
        let rows: Vec<Vec<f64>> = (0..4)
            .map(|r| (0..4).map(|c| m[(r, c)]).collect())
            .collect();
        PyArray2::from_vec2(py, &rows)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    fn __len__(&self) -> PyResult<usize> {
        Ok(self.scan()?.cloud.len())
    }

    fn __repr__(&self) -> PyResult<String> {
        let s = self.scan()?;
        Ok(format!("Scan({:?}, {} points)", s.name, s.cloud.len()))
    }
}
