//! Triangle meshes between Rust and Python.
//!
//! A mesher's [`TriangleMesh`] becomes a dict of numpy arrays (handed over without a copy) that
//! the pure-Python `meshbench.Mesh` wraps; any object with `vertices` and `triangles` (and
//! optionally `face_normals`, `face_colors`, `face_scalars`, `georef_offset`) — a
//! `meshbench.Mesh`, or one a user built from Open3D's arrays — converts back, checked by
//! [`TriangleMesh::validate`].

use mb_core::{FaceScalar, MeshOutput, TriangleMesh};
use nalgebra::{Point3, Vector3};
use numpy::prelude::*;
use numpy::{Element, PyArray1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::arrays::{column, points_arg, rows3};

/// A mesher's result with what the Python `Mesh` records beside the arrays.
pub struct MeshResult {
    /// The mesh, phase timings and counters.
    pub out: MeshOutput,
    /// The mesher's name.
    pub method: String,
    /// The mesher's resolved parameters.
    pub params: serde_json::Value,
    /// The offset to add to the coordinates to restore georeferenced ones.
    pub georef_offset: Vector3<f64>,
}

/// The arrays of a mesh as a dict (`vertices`, `triangles`, `face_normals`, `face_colors`,
/// `face_scalars`).
pub fn mesh_dict(py: Python<'_>, mesh: TriangleMesh) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("vertices", rows3::<Point3<f64>, f64>(py, mesh.vertices)?)?;
    d.set_item("triangles", rows3::<[u32; 3], u32>(py, mesh.triangles)?)?;
    match mesh.face_normals {
        Some(n) => d.set_item("face_normals", rows3::<Vector3<f32>, f32>(py, n)?)?,
        None => d.set_item("face_normals", py.None())?,
    }
    match mesh.face_colors {
        Some(c) => d.set_item("face_colors", rows3::<[u8; 3], u8>(py, c)?)?,
        None => d.set_item("face_colors", py.None())?,
    }
    let scalars = PyDict::new(py);
    for s in mesh.face_scalars {
        scalars.set_item(s.name, column(py, s.values))?;
    }
    d.set_item("face_scalars", scalars)?;
    Ok(d)
}

/// A mesher's result as a `meshbench.Mesh`.
pub fn mesh_result_to_py(py: Python<'_>, r: MeshResult) -> PyResult<Bound<'_, PyAny>> {
    let d = mesh_dict(py, r.out.mesh)?;
    let timings = PyList::empty(py);
    for (name, t) in &r.out.timings.phases {
        timings.append((name, t.as_secs_f64()))?;
    }
    d.set_item("timings", timings)?;
    let counters = PyDict::new(py);
    for (k, v) in &r.out.counters {
        counters.set_item(k, v)?;
    }
    d.set_item("counters", counters)?;
    d.set_item("params", json_to_py(py, &r.params)?)?;
    d.set_item("method", r.method)?;
    d.set_item("georef_offset", offset_to_py(py, r.georef_offset))?;
    wrap_mesh(py, d)
}

/// `meshbench.Mesh` built from a dict of [`mesh_dict`]'s keys (plus any of `timings`,
/// `counters`, `params`, `method`, `georef_offset`).
pub fn wrap_mesh<'py>(py: Python<'py>, d: Bound<'py, PyDict>) -> PyResult<Bound<'py, PyAny>> {
    py.import("meshbench._mesh")?
        .getattr("Mesh")?
        .call_method1("_from_native", (d,))
}

/// A JSON value as the Python object `json.loads` makes of it.
pub fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (v.to_string(),))
}

/// A georeferencing offset as a (3,) float64 array.
pub fn offset_to_py(py: Python<'_>, o: Vector3<f64>) -> Bound<'_, PyArray1<f64>> {
    PyArray1::from_vec(py, vec![o.x, o.y, o.z])
}

/// `numpy.ascontiguousarray(value, dtype)` of a `rows` × `width` (or `rows`,) array, copied out.
/// `integers` refuses float dtypes (indices, colours); `range` bounds every value.
fn owned<T: Element + Copy>(
    value: &Bound<'_, PyAny>,
    what: &str,
    dtype: &str,
    shape: (Option<usize>, Option<usize>),
    integers: bool,
    range: Option<(i64, i64)>,
) -> PyResult<(Vec<T>, usize)> {
    let np = value.py().import("numpy")?;
    let arr = np.call_method1("asarray", (value,))?;
    let arr = arr
        .cast_into::<numpy::PyUntypedArray>()
        .map_err(|_| PyTypeError::new_err(format!("{what} is not an array")))?;
    let kind = arr.dtype().kind();
    let ok_kind = if integers {
        matches!(kind, b'i' | b'u')
    } else {
        matches!(kind, b'i' | b'u' | b'f')
    };
    if !ok_kind {
        return Err(PyTypeError::new_err(format!(
            "{what} must hold {}, got dtype {}",
            if integers { "integers" } else { "numbers" },
            arr.dtype()
        )));
    }
    let dims = arr.shape().to_vec();
    let (rows, width) = shape;
    let shape_ok = match width {
        Some(w) => dims.len() == 2 && dims[1] == w,
        None => dims.len() == 1,
    } && rows.is_none_or(|r| dims[0] == r);
    if !shape_ok {
        let want = match (rows, width) {
            (Some(r), Some(w)) => format!("({r}, {w})"),
            (None, Some(w)) => format!("(N, {w})"),
            (Some(r), None) => format!("({r},)"),
            (None, None) => "(N,)".to_string(),
        };
        return Err(PyValueError::new_err(format!(
            "{what} must have shape {want}, got {:?}",
            dims
        )));
    }
    if let Some((lo, hi)) = range {
        if dims[0] > 0 {
            let min: i64 = arr.call_method0("min")?.extract()?;
            let max: i64 = arr.call_method0("max")?.extract()?;
            if min < lo || max > hi {
                return Err(PyValueError::new_err(format!(
                    "{what} must lie in [{lo}, {hi}], found values from {min} to {max}"
                )));
            }
        }
    }
    let flat = np
        .call_method1("ascontiguousarray", (arr, dtype))?
        .call_method0("ravel")?
        .cast_into::<PyArray1<T>>()
        .map_err(|_| PyTypeError::new_err(format!("{what}: conversion to {dtype} failed")))?;
    let values = flat
        .readonly()
        .as_slice()
        .map(|s| s.to_vec())
        .map_err(|e| PyValueError::new_err(format!("{what}: {e}")))?;
    Ok((values, dims[0]))
}

fn attr<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
    match obj.getattr(name) {
        Ok(v) if v.is_none() => Ok(None),
        Ok(v) => Ok(Some(v)),
        Err(e) if e.is_instance_of::<pyo3::exceptions::PyAttributeError>(obj.py()) => Ok(None),
        Err(e) => Err(e),
    }
}

/// A mesh from any object with `vertices` (V×3) and `triangles` (T×3 integers), and optional
/// `face_normals` (T×3), `face_colors` (T×3, 0..255), `face_scalars` (name → T values) and
/// `georef_offset` (3,). Checked: indices in range, finite vertices, attribute lengths.
pub fn mesh_from_py(obj: &Bound<'_, PyAny>) -> PyResult<(TriangleMesh, Vector3<f64>)> {
    let vertices_obj = attr(obj, "vertices")?.ok_or_else(|| {
        PyTypeError::new_err("a mesh needs `vertices` (V x 3) and `triangles` (T x 3)")
    })?;
    let triangles_obj = attr(obj, "triangles")?.ok_or_else(|| {
        PyTypeError::new_err("a mesh needs `vertices` (V x 3) and `triangles` (T x 3)")
    })?;
    let vertices = points_arg(&vertices_obj, "vertices")?.as_slice()?.to_vec();
    let max_index = (vertices.len() as i64 - 1).max(0);
    let (flat, t) = owned::<u32>(
        &triangles_obj,
        "triangles",
        "uint32",
        (None, Some(3)),
        true,
        Some((0, max_index.min(u32::MAX as i64))),
    )?;
    let triangles: Vec<[u32; 3]> = flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let face_normals = match attr(obj, "face_normals")? {
        None => None,
        Some(n) => {
            let (flat, _) = owned::<f32>(
                &n,
                "face_normals",
                "float32",
                (Some(t), Some(3)),
                false,
                None,
            )?;
            Some(
                flat.chunks_exact(3)
                    .map(|c| Vector3::new(c[0], c[1], c[2]))
                    .collect(),
            )
        }
    };
    let face_colors = match attr(obj, "face_colors")? {
        None => None,
        Some(c) => {
            let (flat, _) = owned::<u8>(
                &c,
                "face_colors",
                "uint8",
                (Some(t), Some(3)),
                true,
                Some((0, 255)),
            )?;
            Some(flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect())
        }
    };
    let mut face_scalars = Vec::new();
    if let Some(s) = attr(obj, "face_scalars")? {
        let s = s
            .cast_into::<PyDict>()
            .map_err(|_| PyTypeError::new_err("face_scalars must be a dict of name -> values"))?;
        for (name, values) in s.iter() {
            let name: String = name.extract()?;
            let what = format!("face scalar `{name}`");
            let (values, _) =
                owned::<f32>(&values, &what, "float32", (Some(t), None), false, None)?;
            face_scalars.push(FaceScalar { name, values });
        }
    }
    let georef_offset = match attr(obj, "georef_offset")? {
        None => Vector3::zeros(),
        Some(o) => {
            let (v, _) =
                owned::<f64>(&o, "georef_offset", "float64", (Some(3), None), false, None)?;
            Vector3::new(v[0], v[1], v[2])
        }
    };
    let mesh = TriangleMesh {
        vertices,
        triangles,
        face_normals,
        face_colors,
        face_scalars,
    };
    mesh.validate()
        .map_err(|e| PyValueError::new_err(format!("invalid mesh: {e}")))?;
    Ok((mesh, georef_offset))
}
