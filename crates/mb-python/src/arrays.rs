//! numpy arrays in and out.
//!
//! In: an N×3 C-contiguous float64 array is read in place (its buffer is viewed as
//! `&[Point3<f64>]`, no copy); a C-contiguous float32 array is widened to float64 in one pass
//! (the meshers compute in f64); anything else numpy can turn into numbers (other dtypes,
//! strided or Fortran-ordered arrays, lists) is converted once by `numpy.ascontiguousarray`.
//! Wrong shapes and non-numeric dtypes are refused with a message that says what was given.
//!
//! Out: a mesher's `Vec`s become numpy arrays without a copy (the `Vec` is handed to numpy,
//! which frees it with the array).

use std::ffi::CString;
use std::sync::OnceLock;

use bytemuck::{AnyBitPattern, NoUninit};
use nalgebra::Point3;
use numpy::prelude::*;
use numpy::{Element, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArray};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;

/// An N×3 array of points as the meshers take them.
pub enum Points<'py> {
    /// The caller's float64 buffer (or numpy's one conversion of the caller's data), in place.
    Borrowed(PyReadonlyArray2<'py, f64>),
    /// Widened from float32.
    Owned(Vec<Point3<f64>>),
}

impl Points<'_> {
    /// The points.
    pub fn as_slice(&self) -> PyResult<&[Point3<f64>]> {
        match self {
            Points::Owned(v) => Ok(v),
            Points::Borrowed(a) => {
                let flat = a
                    .as_slice()
                    .map_err(|e| PyValueError::new_err(format!("points: {e}")))?;
                bytemuck::try_cast_slice(flat).map_err(|e| {
                    PyRuntimeError::new_err(format!("points: cannot view as x, y, z: {e}"))
                })
            }
        }
    }
}

/// numpy's dtype kinds that hold numbers a point or scalar can be made of.
fn numeric_kind(kind: u8) -> bool {
    matches!(kind, b'i' | b'u' | b'f')
}

fn shape_text(shape: &[usize]) -> String {
    let parts: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
    if parts.len() == 1 {
        format!("({},)", parts[0])
    } else {
        format!("({})", parts.join(", "))
    }
}

/// `numpy.asarray(obj)`, refusing dtypes that are not numbers.
fn as_numeric_array<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    let py = obj.py();
    let arr = py.import("numpy")?.call_method1("asarray", (obj,))?;
    let arr = arr.cast_into::<PyUntypedArray>().map_err(|_| {
        PyTypeError::new_err(format!("{what}: numpy.asarray did not give an array"))
    })?;
    let kind = arr.dtype().kind();
    if !numeric_kind(kind) {
        return Err(PyTypeError::new_err(format!(
            "{what} must hold numbers (a float or integer dtype), got dtype {}",
            arr.dtype()
        )));
    }
    Ok(arr)
}

/// Read an N×3 array of x, y, z (see the module doc for what is copied when).
pub fn points_arg<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Points<'py>> {
    if let Ok(a) = obj.cast::<PyArray2<f64>>() {
        if a.is_c_contiguous() && a.shape()[1] == 3 {
            return Ok(Points::Borrowed(readonly(a, what)?));
        }
    }
    if let Ok(a) = obj.cast::<PyArray2<f32>>() {
        if a.is_c_contiguous() && a.shape()[1] == 3 {
            let r = readonly(a, what)?;
            let flat = r
                .as_slice()
                .map_err(|e| PyValueError::new_err(format!("{what}: {e}")))?;
            let points = flat
                .chunks_exact(3)
                .map(|c| Point3::new(c[0] as f64, c[1] as f64, c[2] as f64))
                .collect();
            return Ok(Points::Owned(points));
        }
    }
    let arr = as_numeric_array(obj, what)?;
    let shape = arr.shape();
    if shape.len() != 2 || shape[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "{what} must be an N x 3 array of x, y, z (one row per point), got shape {}",
            shape_text(shape)
        )));
    }
    let converted = obj
        .py()
        .import("numpy")?
        .call_method1("ascontiguousarray", (arr, "float64"))?;
    let converted = converted
        .cast_into::<PyArray2<f64>>()
        .map_err(|_| PyTypeError::new_err(format!("{what}: conversion to float64 failed")))?;
    Ok(Points::Borrowed(readonly(&converted, what)?))
}

fn readonly<'py, T: Element, D: numpy::ndarray::Dimension>(
    a: &Bound<'py, numpy::PyArray<T, D>>,
    what: &str,
) -> PyResult<numpy::PyReadonlyArray<'py, T, D>> {
    a.try_readonly()
        .map_err(|e| PyValueError::new_err(format!("{what}: {e}")))
}

/// One value per point (intensity, temperature) as a float32 array read in place.
pub struct Scalars<'py>(PyReadonlyArray1<'py, f32>);

impl Scalars<'_> {
    /// The values.
    pub fn as_slice(&self) -> PyResult<&[f32]> {
        self.0
            .as_slice()
            .map_err(|e| PyValueError::new_err(format!("per-point values: {e}")))
    }
}

/// Read an optional per-point array of `n` values as float32 (converted once unless it is a
/// C-contiguous float32 array already).
pub fn scalars_arg<'py>(
    obj: Option<&Bound<'py, PyAny>>,
    n: usize,
    what: &str,
) -> PyResult<Option<Scalars<'py>>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(None);
    };
    let arr = as_numeric_array(obj, what)?;
    let shape = arr.shape();
    if shape.len() != 1 || shape[0] != n {
        return Err(PyValueError::new_err(format!(
            "{what} must hold one value per point ({n},), got shape {}",
            shape_text(shape)
        )));
    }
    let converted = obj
        .py()
        .import("numpy")?
        .call_method1("ascontiguousarray", (arr, "float32"))?;
    let converted = converted
        .cast_into::<PyArray1<f32>>()
        .map_err(|_| PyTypeError::new_err(format!("{what}: conversion to float32 failed")))?;
    Ok(Some(Scalars(readonly(&converted, what)?)))
}

/// Read an optional per-point colour array of `n` rows: N×3 integers 0–255 (uint8 as the
/// readers give) or N×3 floats in [0, 1] (Open3D's convention, rounded to the nearest of 256
/// levels). A value outside its range raises `ValueError` naming its row and channel.
pub fn colors_arg(obj: Option<&Bound<'_, PyAny>>, n: usize) -> PyResult<Option<Vec<mb_core::Rgb>>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(None);
    };
    let arr = as_numeric_array(obj, "colors")?;
    let shape = arr.shape();
    if shape.len() != 2 || shape[0] != n || shape[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "colors must hold one r, g, b row per point ({n}, 3), got shape {}",
            shape_text(shape)
        )));
    }
    let np = obj.py().import("numpy")?;
    let is_float = arr.dtype().getattr("kind")?.extract::<String>()? == "f";
    let (lo, hi, range) = if is_float {
        (0.0, 1.0, "0 to 1 (float colours)")
    } else {
        (0.0, 255.0, "0 to 255 (integer colours)")
    };
    let values = np.call_method1("asarray", (arr, "float64"))?;
    // the first value outside the range (NaN included), located by row and channel
    let inside = np.call_method1(
        "logical_and",
        (
            values.call_method1("__ge__", (lo,))?,
            values.call_method1("__le__", (hi,))?,
        ),
    )?;
    let bad = np.call_method1("logical_not", (inside,))?;
    if bad.call_method0("any")?.extract::<bool>()? {
        let at: usize = bad.call_method0("argmax")?.extract()?;
        let v: f64 = values.call_method0("ravel")?.get_item(at)?.extract()?;
        return Err(PyValueError::new_err(format!(
            "colors row {} ({}) is {v}: give {range}",
            at / 3,
            ["red", "green", "blue"][at % 3]
        )));
    }
    let scaled = if is_float {
        np.call_method1("rint", (values.call_method1("__mul__", (255.0,))?,))?
    } else {
        values
    };
    let bytes = np
        .call_method1("ascontiguousarray", (scaled, "uint8"))?
        .cast_into::<PyArray2<u8>>()
        .map_err(|_| PyTypeError::new_err("colors: conversion to uint8 failed"))?;
    let view = readonly(&bytes, "colors")?;
    let flat = view
        .as_slice()
        .map_err(|e| PyValueError::new_err(format!("colors: {e}")))?;
    Ok(Some(
        flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect(),
    ))
}

/// Read an optional sensor origin `(x, y, z)`; it must be finite.
pub fn origin_arg(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Option<Point3<f64>>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(None);
    };
    let arr = as_numeric_array(obj, "sensor_origin")?;
    if arr.shape() != [3] {
        return Err(PyValueError::new_err(format!(
            "sensor_origin must be (x, y, z), got shape {}",
            shape_text(arr.shape())
        )));
    }
    let v: [f64; 3] = arr
        .call_method1("astype", ("float64",))?
        .call_method0("tolist")?
        .extract()?;
    if !v.iter().all(|c| c.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "sensor_origin ({}, {}, {}) is not finite",
            v[0], v[1], v[2]
        )));
    }
    Ok(Some(Point3::new(v[0], v[1], v[2])))
}

/// Index of the first point with a NaN or infinite coordinate.
pub fn first_nonfinite(points: &[Point3<f64>]) -> Option<usize> {
    points
        .iter()
        .position(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
}

/// Points (and their per-point values) with the non-finite points dropped.
pub struct FinitePoints {
    /// The finite points.
    pub points: Vec<Point3<f64>>,
    /// Their intensities, if given.
    pub intensity: Option<Vec<f32>>,
    /// Their temperatures, if given.
    pub temperature: Option<Vec<f32>>,
    /// Their colours, if given.
    pub colour: Option<Vec<mb_core::Rgb>>,
    /// How many points were dropped.
    pub dropped: usize,
}

/// Drop the points with a NaN or infinite coordinate, as the readers do.
pub fn keep_finite(
    points: &[Point3<f64>],
    intensity: Option<&[f32]>,
    temperature: Option<&[f32]>,
    colour: Option<&[mb_core::Rgb]>,
) -> FinitePoints {
    let kept: Vec<Point3<f64>> = points.iter().copied().filter(finite).collect();
    FinitePoints {
        dropped: points.len() - kept.len(),
        points: kept,
        intensity: intensity.map(|v| at_finite(v, points)),
        temperature: temperature.map(|v| at_finite(v, points)),
        colour: colour.map(|v| at_finite(v, points)),
    }
}

/// Whether every coordinate of `p` is finite.
fn finite(p: &Point3<f64>) -> bool {
    p.x.is_finite() && p.y.is_finite() && p.z.is_finite()
}

/// The values of `values` whose point in `points` is finite.
fn at_finite<T: Copy>(values: &[T], points: &[Point3<f64>]) -> Vec<T> {
    values
        .iter()
        .zip(points)
        .filter(|(_, p)| finite(p))
        .map(|(x, _)| *x)
        .collect()
}

/// The error for a non-finite point when `strict_nonfinite` is set (the readers' wording).
pub fn nonfinite_error(what: &str, index: usize) -> PyErr {
    PyValueError::new_err(format!(
        "{what} point {index}: non-finite coordinate (NaN or infinity); unset strict_nonfinite to drop such points instead"
    ))
}

/// The warning for dropped non-finite points (the readers' wording).
pub fn warn_dropped(py: Python<'_>, what: &str, dropped: usize) -> PyResult<()> {
    let message = format!("{what}: dropped {dropped} points with non-finite (NaN/Inf) coordinates");
    let message = CString::new(message).map_err(|e| PyValueError::new_err(e.to_string()))?;
    PyErr::warn(py, &py.get_type::<PyUserWarning>(), &message, 2)
}

/// A `Vec` of rows of three values as an R×3 numpy array, handing the buffer over.
pub fn rows3<'py, A: NoUninit, T: Element + AnyBitPattern>(
    py: Python<'py>,
    rows: Vec<A>,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    if std::mem::size_of::<A>() != 3 * std::mem::size_of::<T>() {
        return Err(PyRuntimeError::new_err("rows3: a row is not three values"));
    }
    let n = rows.len();
    let flat: Vec<T> = bytemuck::allocation::try_cast_vec(rows)
        .map_err(|(e, _)| PyRuntimeError::new_err(format!("rows3: {e}")))?;
    PyArray1::from_vec(py, flat).reshape([n, 3])
}

/// A `Vec` as a 1-D numpy array, handing the buffer over.
pub fn column<T: Element>(py: Python<'_>, values: Vec<T>) -> Bound<'_, PyArray1<T>> {
    PyArray1::from_vec(py, values)
}

/// The array in `slot`, built by `build` on first access and made read-only (it is shared by
/// every access, so a caller's write would show in the next one).
pub fn cached<'py>(
    py: Python<'py>,
    slot: &OnceLock<Py<PyAny>>,
    build: impl FnOnce() -> PyResult<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    if let Some(v) = slot.get() {
        return Ok(v.bind(py).clone());
    }
    let v = build()?;
    if !v.is_none() {
        read_only(&v)?;
    }
    let _ = slot.set(v.clone().unbind());
    Ok(slot.get().map_or(v, |s| s.bind(py).clone()))
}

/// Make a numpy array read-only (arrays handed out more than once are shared, so a caller's
/// write would show in the next access).
pub fn read_only(array: &Bound<'_, PyAny>) -> PyResult<()> {
    array.getattr("flags")?.setattr("writeable", false)
}
