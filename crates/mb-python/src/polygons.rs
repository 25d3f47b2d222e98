//! `meshbench.Polygons` and `meshbench.MapDelta`: a voxel map's polygons and the change one
//! update makes to them, as numpy arrays.
//!
//! One polygon per voxel, a convex polygon of 3–10 vertices (the plane's cut of the cube,
//! clipped to the rectangle of the voxel's points); polygons are ordered by voxel key in the map's
//! order (block-major: by 8×8×8 block, then `(x, y, z)` inside it) and stored ragged: polygon
//! `i` has the vertices `vertices[offsets[i]:offsets[i+1]]`, counter-clockwise seen from the
//! side its normal points to. The arrays are built on first access and cached, read-only; the
//! four geometry arrays (keys, offsets, vertices, normals) are built together, in one pass over
//! the polygons, on the first access of any of them.

use std::sync::OnceLock;

use mb_voxel_planes::{
    polygons_to_mesh, FaceScalars, MeshDelta, PlanarityClass, Polygon, VoxelKey,
};
use nalgebra::Point3;
use pyo3::prelude::*;

use crate::arrays::{cached, column, read_only, rows3};
use crate::mesh_arrays::{mesh_dict, wrap_mesh};

/// A polygon's class as stored in `Polygons.classes`.
fn class_code(c: PlanarityClass) -> u8 {
    match c {
        PlanarityClass::Planar => 0,
        PlanarityClass::Linear => 1,
        PlanarityClass::Scattered => 2,
    }
}

/// The polygons, as the map hands them over (a delta keeps its `(key, polygon)` pairs, so
/// getting a delta to Python copies nothing).
enum Store {
    Plain(Vec<Polygon>),
    Keyed(Vec<(VoxelKey, Polygon)>),
}

impl Store {
    fn len(&self) -> usize {
        match self {
            Store::Plain(v) => v.len(),
            Store::Keyed(v) => v.len(),
        }
    }

    fn iter(&self) -> Box<dyn Iterator<Item = &Polygon> + '_> {
        match self {
            Store::Plain(v) => Box::new(v.iter()),
            Store::Keyed(v) => Box::new(v.iter().map(|(_, p)| p)),
        }
    }
}

/// Keys, offsets, vertices and normals as numpy arrays (read-only).
struct Geometry {
    keys: Py<PyAny>,
    offsets: Py<PyAny>,
    vertices: Py<PyAny>,
    normals: Py<PyAny>,
}

#[derive(Default)]
struct PolygonArrays {
    geometry: OnceLock<Geometry>,
    planarity: OnceLock<Py<PyAny>>,
    classes: OnceLock<Py<PyAny>>,
    window_points: OnceLock<Py<PyAny>>,
    plane_source: OnceLock<Py<PyAny>>,
    intensity: OnceLock<Py<PyAny>>,
    temperature: OnceLock<Py<PyAny>>,
}

/// Voxel-planes polygons, one per voxel, sorted by voxel key (see the module doc).
#[pyclass(frozen, module = "meshbench._native")]
pub struct Polygons {
    store: Store,
    scalars: FaceScalars,
    arrays: PolygonArrays,
}

impl Polygons {
    /// The polygons of a map.
    pub fn new(polys: mb_voxel_planes::VoxelPolygons) -> Self {
        Self {
            scalars: polys.face_scalars(),
            store: Store::Plain(polys.polygons),
            arrays: PolygonArrays::default(),
        }
    }

    fn to_vec(&self) -> Vec<Polygon> {
        self.store.iter().copied().collect()
    }

    /// The geometry arrays, built in one pass: a polygon's data is read from memory once for
    /// all four, not once per array (a delta's fetch is bound by that read).
    fn geometry(&self, py: Python<'_>) -> PyResult<&Geometry> {
        if let Some(g) = self.arrays.geometry.get() {
            return Ok(g);
        }
        let n = self.store.len();
        let mut keys: Vec<[i32; 3]> = Vec::with_capacity(n);
        let mut offsets: Vec<i64> = Vec::with_capacity(n + 1);
        let mut normals: Vec<[f64; 3]> = Vec::with_capacity(n);
        // At most six vertices a polygon; the slack is given back below.
        let mut vertices: Vec<Point3<f64>> = Vec::with_capacity(6 * n);
        offsets.push(0);
        for p in self.store.iter() {
            keys.push(p.key.to_array());
            vertices.extend_from_slice(p.vertices());
            offsets.push(vertices.len() as i64);
            normals.push([p.normal.x, p.normal.y, p.normal.z]);
        }
        vertices.shrink_to_fit();
        let shared = |a: Bound<'_, PyAny>| -> PyResult<Py<PyAny>> {
            read_only(&a)?;
            Ok(a.unbind())
        };
        let g = Geometry {
            keys: shared(rows3::<_, i32>(py, keys)?.into_any())?,
            offsets: shared(column(py, offsets).into_any())?,
            vertices: shared(rows3::<_, f64>(py, vertices)?.into_any())?,
            normals: shared(rows3::<_, f64>(py, normals)?.into_any())?,
        };
        let _ = self.arrays.geometry.set(g);
        self.arrays
            .geometry
            .get()
            .ok_or_else(|| pyo3::exceptions::PyRuntimeError::new_err("polygon arrays not built"))
    }

    fn scalar<'py>(
        &self,
        py: Python<'py>,
        present: bool,
        slot: &OnceLock<Py<PyAny>>,
        value: fn(&Polygon) -> Option<f32>,
    ) -> PyResult<Bound<'py, PyAny>> {
        cached(py, slot, || {
            if !present {
                return Ok(py.None().into_bound(py));
            }
            let v: Vec<f32> = self
                .store
                .iter()
                .map(|p| value(p).unwrap_or(f32::NAN))
                .collect();
            Ok(column(py, v).into_any())
        })
    }
}

#[pymethods]
impl Polygons {
    /// Voxel key `(i, j, k)` of each polygon (the voxel spans `[i s, (i+1) s)` on x, ...),
    /// P×3 int32.
    #[getter]
    fn keys<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(self.geometry(py)?.keys.bind(py).clone())
    }

    /// Where each polygon's vertices start in `vertices`, (P+1,) int64 (the last entry is the
    /// vertex count).
    #[getter]
    fn offsets<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(self.geometry(py)?.offsets.bind(py).clone())
    }

    /// Every polygon's vertices, one after the other, V×3 float64 (world frame, metres).
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(self.geometry(py)?.vertices.bind(py).clone())
    }

    /// Unit normal of each polygon (oriented towards the sensors), P×3 float64.
    #[getter]
    fn normals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(self.geometry(py)?.normals.bind(py).clone())
    }

    /// Planarity `(l1 - l0) / l2` of each polygon's window, (P,) float32 in [0, 1].
    #[getter]
    fn planarity<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cached(py, &self.arrays.planarity, || {
            let v: Vec<f32> = self.store.iter().map(|p| p.planarity).collect();
            Ok(column(py, v).into_any())
        })
    }

    /// Shape class of each window: 0 planar, 1 linear, 2 scattered; (P,) uint8.
    #[getter]
    fn classes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cached(py, &self.arrays.classes, || {
            let v: Vec<u8> = self.store.iter().map(|p| class_code(p.class)).collect();
            Ok(column(py, v).into_any())
        })
    }

    /// Points in each polygon's window, (P,) uint32.
    #[getter]
    fn window_points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cached(py, &self.arrays.window_points, || {
            let v: Vec<u32> = self.store.iter().map(|p| p.window_points).collect();
            Ok(column(py, v).into_any())
        })
    }

    /// Where each polygon's plane came from, (P,) float32: 0 its own window, 1 the octant
    /// window (the fill's first step), 2-4 the coarser levels 2s-8s, -1 a splat; None when
    /// the fill is off (`fill="none"`).
    #[getter]
    fn plane_source<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.scalar(py, self.scalars.source, &self.arrays.plane_source, |p| {
            Some(p.source.as_scalar())
        })
    }

    /// Mean intensity of each voxel's points, (P,) float32 (NaN where its points had none), or
    /// None when no inserted scan carried intensity.
    #[getter]
    fn intensity<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.scalar(py, self.scalars.intensity, &self.arrays.intensity, |p| {
            p.intensity
        })
    }

    /// Mean temperature of each voxel's points, like `intensity`.
    #[getter]
    fn temperature<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.scalar(
            py,
            self.scalars.temperature,
            &self.arrays.temperature,
            |p| p.temperature,
        )
    }

    /// The polygons fan-triangulated into a `meshbench.Mesh` (vertices not shared between
    /// polygons; face normals and the `planarity` face scalar, plus `intensity`,
    /// `temperature` and `plane_source` when the map has them), exactly as the map's `mesh()`
    /// triangulates.
    fn to_mesh<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let polys = self.to_vec();
        let scalars = self.scalars;
        let mesh = crate::interrupt::detached(py, || polygons_to_mesh(&polys, scalars))?;
        wrap_mesh(py, mesh_dict(py, mesh)?)
    }

    /// These polygons with `delta` applied: the delta's changed polygons replace or join
    /// them, its deleted keys leave. Applied to the polygons as of the previous update, this
    /// gives the map's polygons after the update that made `delta`.
    fn apply(&self, delta: &MapDelta) -> Polygons {
        let changed = delta.changed.get();
        let mut out = Vec::with_capacity(self.store.len() + changed.store.len());
        let mut new = changed.store.iter().peekable();
        let mut deleted = delta.deleted.iter().peekable();
        for p in self.store.iter() {
            while let Some(c) = new.next_if(|c| c.key < p.key) {
                out.push(*c);
            }
            if let Some(c) = new.next_if(|c| c.key == p.key) {
                out.push(*c);
                continue;
            }
            while deleted.next_if(|k| **k < p.key).is_some() {}
            if deleted.next_if(|k| **k == p.key).is_some() {
                continue;
            }
            out.push(*p);
        }
        out.extend(new.copied());
        Polygons {
            store: Store::Plain(out),
            scalars: FaceScalars {
                intensity: self.scalars.intensity || changed.scalars.intensity,
                temperature: self.scalars.temperature || changed.scalars.temperature,
                source: self.scalars.source || changed.scalars.source,
            },
            arrays: PolygonArrays::default(),
        }
    }

    fn __len__(&self) -> usize {
        self.store.len()
    }

    fn __repr__(&self) -> String {
        format!("Polygons({} polygons)", self.store.len())
    }
}

/// The change one `VoxelMap.update()` made to the map's polygons.
#[pyclass(frozen, module = "meshbench._native")]
pub struct MapDelta {
    changed: Py<Polygons>,
    deleted: Vec<VoxelKey>,
    recomputed: usize,
    full: bool,
    deleted_array: OnceLock<Py<PyAny>>,
}

impl MapDelta {
    /// A delta as Python sees it; no polygon is copied.
    pub fn new(py: Python<'_>, delta: MeshDelta, scalars: FaceScalars) -> PyResult<Self> {
        let changed = Polygons {
            store: Store::Keyed(delta.changed),
            scalars,
            arrays: PolygonArrays::default(),
        };
        Ok(Self {
            changed: Py::new(py, changed)?,
            deleted: delta.deleted,
            recomputed: delta.recomputed,
            full: delta.full,
            deleted_array: OnceLock::new(),
        })
    }
}

#[pymethods]
impl MapDelta {
    /// Polygons that are new or different, sorted by key.
    #[getter]
    fn changed(&self, py: Python<'_>) -> Py<Polygons> {
        self.changed.clone_ref(py)
    }

    /// Keys of the voxels that lost their polygon, D×3 int32, sorted.
    #[getter]
    fn deleted<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        cached(py, &self.deleted_array, || {
            let v: Vec<[i32; 3]> = self.deleted.iter().map(|k| k.to_array()).collect();
            Ok(rows3::<_, i32>(py, v)?.into_any())
        })
    }

    /// Windows re-solved by the update.
    #[getter]
    fn recomputed(&self) -> usize {
        self.recomputed
    }

    /// Whether the update re-meshed the whole map (the first update, changed parameters, a
    /// loaded or coarsened map, or more than a quarter of the voxels touched).
    #[getter]
    fn full(&self) -> bool {
        self.full
    }

    fn __repr__(&self) -> String {
        format!(
            "MapDelta({} changed, {} deleted, {} recomputed{})",
            self.changed.get().store.len(),
            self.deleted.len(),
            self.recomputed,
            if self.full { ", full" } else { "" }
        )
    }
}
