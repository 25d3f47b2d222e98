//! `meshbench.read_chunks`: any supported input read chunk by chunk, over the command line's
//! streaming readers ([`mb_io::PointStream`]).
//!
//! Each chunk comes with its scan's name, index and sensor origin and the chunk's attributes;
//! the points are shifted to the same local origin as `meshbench.read` (decided by the first
//! point) unless `shift` is given (a multi-file run passes the first file's shift to every
//! file), so the chunks of a file concatenated are `meshbench.read(path).points`.

use std::path::PathBuf;
use std::sync::Mutex;

use mb_io::{PointStream, ReadOptions, ScanInfo, StreamItem};
use nalgebra::{Point3, Vector3};
use pyo3::exceptions::{PyRuntimeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::arrays::{column, origin_arg, rows3};
use crate::errors::io_error;
use crate::mesh_arrays::offset_to_py;
use crate::read::input_format;

/// An iterator over the point chunks of one input (see the module doc). Each item is a tuple
/// `(positions, scan_name, scan_index, sensor_origin, intensity, temperature, georef_offset,
/// first_point)`; the Python package wraps it as `meshbench.Chunk`.
#[pyclass(module = "meshbench._native", name = "ChunkReader")]
pub struct ChunkReader {
    /// The open stream (`None` once it ended or failed); in a mutex only so the class is
    /// `Sync`: iteration takes `&mut self` and never locks.
    stream: Mutex<Option<PointStream>>,
    path: PathBuf,
    /// The local-origin shift: `None` until the first point decides it, `Some(None)`: none.
    shift: Option<Option<Vector3<f64>>>,
    /// The offset the chunks' points are relative to (the PLY georef comment plus the shift).
    georef_offset: Vector3<f64>,
    scan: Option<ScanInfo>,
    dropped: usize,
    /// A PLY input (whose first scan's georef comment `read` keeps).
    is_ply: bool,
}

/// Open `path` for reading in chunks of `chunk_points` points (the options are those of
/// `meshbench.read`); `shift` is the local origin to subtract (`None`: decided as `read`
/// decides it; `(0, 0, 0)`: none).
#[pyfunction]
#[pyo3(signature = (path, chunk_points=mb_io::DEFAULT_CHUNK_POINTS, *, shift=None, format=None, columns=None, strict_nonfinite=false, reflectance_is_temperature=false, sensor_origin=None))]
#[allow(clippy::too_many_arguments)]
pub fn read_chunks(
    py: Python<'_>,
    path: PathBuf,
    chunk_points: usize,
    shift: Option<&Bound<'_, PyAny>>,
    format: Option<&str>,
    columns: Option<String>,
    strict_nonfinite: bool,
    reflectance_is_temperature: bool,
    sensor_origin: Option<&Bound<'_, PyAny>>,
) -> PyResult<ChunkReader> {
    if chunk_points == 0 {
        return Err(PyValueError::new_err(
            "read_chunks: chunk_points must be at least 1",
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
    let open_path = path.clone();
    let stream = py
        .detach(move || PointStream::open(&open_path, &options, chunk_points))
        .map_err(io_error)?;
    let is_ply = stream.format() == mb_io::InputFormat::Ply;
    Ok(ChunkReader {
        is_ply,
        stream: Mutex::new(Some(stream)),
        path,
        shift,
        georef_offset: Vector3::zeros(),
        scan: None,
        dropped: 0,
    })
}

/// The read options of a streamed input (those of `meshbench.read` but a point range).
pub(crate) fn stream_options(
    format: Option<&str>,
    columns: Option<String>,
    strict_nonfinite: bool,
    reflectance_is_temperature: bool,
    sensor_origin: Option<&Bound<'_, PyAny>>,
) -> PyResult<ReadOptions> {
    Ok(ReadOptions {
        format: input_format(format)?,
        columns,
        start: None,
        end: None,
        strict_nonfinite,
        reflectance_is_temperature,
        sensor_origin: origin_arg(sensor_origin)?,
    })
}

/// A `shift` argument: `None` (decided by the first point), or the origin to subtract
/// (`Some(None)` for `(0, 0, 0)`).
pub(crate) fn shift_arg(
    shift: Option<&Bound<'_, PyAny>>,
) -> PyResult<Option<Option<Vector3<f64>>>> {
    Ok(origin_arg(shift)?.map(|p| (p.coords != Vector3::zeros()).then_some(p.coords)))
}

/// Move a chunk's points and its scan's sensor origin to the local origin: the one `shift`
/// holds, or (`None`) the one the chunk's first point decides, kept in `shift` for the
/// chunks after it. Returns the shift applied and the moved origin.
pub(crate) fn shift_chunk(
    shift: &mut Option<Option<Vector3<f64>>>,
    positions: &mut [Point3<f64>],
    origin: Option<Point3<f64>>,
) -> (Option<Vector3<f64>>, Option<Point3<f64>>) {
    let off = *shift.get_or_insert_with(|| positions.first().and_then(mb_io::local_origin_for));
    match off {
        Some(off) => {
            positions.iter_mut().for_each(|p| *p -= off);
            (Some(off), origin.map(|o| o - off))
        }
        None => (None, origin),
    }
}

/// Warn that `dropped` points of `path` had a non-finite coordinate.
pub(crate) fn warn_dropped(py: Python<'_>, path: &std::path::Path, dropped: usize) -> PyResult<()> {
    if dropped == 0 {
        return Ok(());
    }
    let message = std::ffi::CString::new(format!(
        "{}: dropped {dropped} points with non-finite (NaN/Inf) coordinates",
        path.display()
    ))
    .map_err(|e| PyValueError::new_err(e.to_string()))?;
    PyErr::warn(py, &py.get_type::<PyUserWarning>(), &message, 1)
}

#[pymethods]
impl ChunkReader {
    fn __iter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }

    fn __next__<'py>(&mut self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyTuple>>> {
        let slot = self
            .stream
            .get_mut()
            .map_err(|_| PyRuntimeError::new_err("read_chunks: the reader failed earlier"))?;
        loop {
            let Some(stream) = slot.as_mut() else {
                return Ok(None);
            };
            let item = py.detach(|| stream.next());
            let chunk = match item {
                None => {
                    *slot = None;
                    warn_dropped(py, &self.path, self.dropped)?;
                    return Ok(None);
                }
                Some(Err(e)) => {
                    *slot = None;
                    return Err(io_error(e));
                }
                Some(Ok(StreamItem::Scan(info))) => {
                    // `read` takes the georef comment of a PLY input's first scan.
                    if info.index == 0 && self.is_ply {
                        self.georef_offset = info.georef_offset;
                    }
                    self.scan = Some(info);
                    continue;
                }
                Some(Ok(StreamItem::Chunk(chunk))) => chunk,
            };
            self.dropped += chunk.dropped_nonfinite;
            if chunk.cloud.is_empty() {
                continue;
            }
            let mut positions = chunk.cloud.positions;
            let origin = self.scan.as_ref().and_then(|s| s.sensor_origin_in_world);
            let (shift, origin) = shift_chunk(&mut self.shift, &mut positions, origin);
            let georef = self.georef_offset + shift.unwrap_or_else(Vector3::zeros);
            let (name, index) = self
                .scan
                .as_ref()
                .map_or((String::new(), chunk.scan), |s| (s.name.clone(), s.index));
            let origin_py = origin.map(|o| column(py, vec![o.x, o.y, o.z]));
            let items: Vec<Bound<'py, PyAny>> = vec![
                rows3::<_, f64>(py, positions)?.into_any(),
                name.into_pyobject(py)?.into_any(),
                index.into_pyobject(py)?.into_any(),
                origin_py.into_pyobject(py)?.into_any(),
                chunk
                    .cloud
                    .intensity
                    .map(|v| column(py, v))
                    .into_pyobject(py)?
                    .into_any(),
                chunk
                    .cloud
                    .temperature
                    .map(|v| column(py, v))
                    .into_pyobject(py)?
                    .into_any(),
                offset_to_py(py, georef).into_any(),
                chunk.first_point.into_pyobject(py)?.into_any(),
            ];
            return Ok(Some(PyTuple::new(py, items)?));
        }
    }

    /// The input being read.
    #[getter]
    fn path(&self) -> PathBuf {
        self.path.clone()
    }
}
