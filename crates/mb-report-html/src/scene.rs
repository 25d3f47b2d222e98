//! A scene: the meshes of one dataset (and optionally its input points) as the page's
//! viewer reads them: a JSON description and one binary blob of little-endian arrays, each
//! 4-byte aligned, gzip-compressed and base64-encoded into the page.

use std::collections::BTreeMap;
use std::io::Write as _;

use base64::Engine as _;

use mb_core::{Rgb, TriangleMesh};
use nalgebra::{Point3, Vector3};
use serde::Serialize;

use crate::error::ReportError;

/// The name of the per-face error array the viewer's heat map shows.
pub const ERROR: &str = "error";

/// One mesh of a scene.
#[derive(Debug, Clone, Default)]
pub struct ViewMesh {
    /// Name shown over the view and in the method toggle (`voxel-planes`, `ground truth`).
    pub name: String,
    /// The mesh as drawn (a preview when [`ViewMesh::full_triangles`] is larger).
    pub mesh: TriangleMesh,
    /// Per face of `mesh`: the error the heat map shows ([`ERROR`]), NaN where none.
    pub error: Option<Vec<f32>>,
    /// Triangles of the full mesh this one previews (equal to the mesh's when shown whole).
    pub full_triangles: usize,
    /// A line under the view's title (how the preview was made).
    pub note: Option<String>,
    /// A link to the full mesh (relative to the page), with its text.
    pub full_link: Option<(String, String)>,
}

/// Input points shown as an overlay.
#[derive(Debug, Clone, Default)]
pub struct ViewPoints {
    /// The points shown (a subsample).
    pub positions: Vec<Point3<f64>>,
    /// Per point scalars (`temperature`, `intensity`).
    pub scalars: Vec<(String, Vec<f32>)>,
    /// Per point colour.
    pub colors: Option<Vec<Rgb>>,
}

/// Meshes of one dataset side by side, sharing one camera.
#[derive(Debug, Clone, Default)]
pub struct Scene {
    /// Title over the scene.
    pub title: String,
    /// The meshes, in view order.
    pub meshes: Vec<ViewMesh>,
    /// The input points overlay.
    pub points: Option<ViewPoints>,
}

#[derive(Serialize)]
struct Meta {
    title: String,
    origin: [f64; 3],
    bounds: Bounds,
    modes: Vec<Mode>,
    meshes: Vec<MeshMeta>,
    points: Option<PointsMeta>,
}

#[derive(Serialize)]
struct Bounds {
    min: [f64; 3],
    max: [f64; 3],
}

#[derive(Serialize)]
struct Mode {
    id: String,
    label: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    attr: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    map: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    min: Option<f32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    max: Option<f32>,
    categorical: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    note: Option<&'static str>,
}

#[derive(Serialize)]
struct MeshMeta {
    name: String,
    /// `[byte offset, vertex count]`
    positions: [usize; 2],
    /// `[byte offset, triangle count]`
    indices: [usize; 2],
    attrs: BTreeMap<String, usize>,
    full_triangles: usize,
    note: Option<String>,
    full_href: Option<String>,
    full_label: Option<String>,
}

#[derive(Serialize)]
struct PointsMeta {
    positions: [usize; 2],
    attrs: BTreeMap<String, usize>,
}

/// name, label, colour map, unit, categorical, note
type ScalarMode = (
    &'static str,
    &'static str,
    &'static str,
    Option<&'static str>,
    bool,
    Option<&'static str>,
);

/// The scalar colour modes the viewer knows, in menu order: name, label, colour map, unit,
/// categorical, note.
const SCALARS: &[ScalarMode] = &[
    ("temperature", "temperature", "inferno", Some("°C"), false, None),
    ("intensity", "intensity", "grey", None, false, None),
    ("planarity", "planarity", "viridis", None, false, Some("voxel planes: how planar each voxel's points are (0 to 1)")),
    ("plane_source", "plane source", "viridis", None, true, Some("voxel planes: one colour per source of the face's plane (the voxel's own fit, a neighbour's, a fill level)")),
    (ERROR, "error heat map", "heat", Some("m"), false, Some("each face: the mean distance to the mesh of the input points (the p2s sample of results.csv) whose nearest face it is; grey: no sample point is nearest to it")),
];

/// Bytes of little-endian arrays, each starting at a multiple of 4.
#[derive(Default)]
struct Blob(Vec<u8>);

impl Blob {
    fn start(&mut self) -> usize {
        while !self.0.len().is_multiple_of(4) {
            self.0.push(0);
        }
        self.0.len()
    }
    fn f32s(&mut self, values: impl Iterator<Item = f32>) -> usize {
        let at = self.start();
        for v in values {
            self.0.extend_from_slice(&v.to_le_bytes());
        }
        at
    }
    fn u32s(&mut self, values: impl Iterator<Item = u32>) -> usize {
        let at = self.start();
        for v in values {
            self.0.extend_from_slice(&v.to_le_bytes());
        }
        at
    }
    fn rgb(&mut self, values: &[Rgb]) -> usize {
        let at = self.start();
        for c in values {
            self.0.extend_from_slice(c);
        }
        at
    }
}

/// The central 98 % of `values` on each axis (a few stray points do not shrink the scene).
fn robust_box(points: &[Point3<f64>]) -> Option<(Point3<f64>, Point3<f64>)> {
    if points.is_empty() {
        return None;
    }
    let step = (points.len() / 100_000).max(1);
    let mut lo = [0.0; 3];
    let mut hi = [0.0; 3];
    for k in 0..3 {
        let mut axis: Vec<f64> = points
            .iter()
            .step_by(step)
            .map(|p| p[k])
            .filter(|v| v.is_finite())
            .collect();
        if axis.is_empty() {
            return None;
        }
        axis.sort_by(f64::total_cmp);
        let n = axis.len();
        lo[k] = axis[n / 100];
        hi[k] = axis[(n * 99 / 100).min(n - 1)];
    }
    Some((Point3::from(lo), Point3::from(hi)))
}

/// The 2nd and 98th percentiles of the finite values (the colour range).
fn robust_range<'a>(arrays: impl Iterator<Item = &'a [f32]>) -> Option<(f32, f32)> {
    let mut all: Vec<f32> = Vec::new();
    for a in arrays {
        let step = (a.len() / 200_000).max(1);
        all.extend(a.iter().step_by(step).copied().filter(|v| v.is_finite()));
    }
    if all.is_empty() {
        return None;
    }
    all.sort_by(f32::total_cmp);
    let n = all.len();
    Some((all[n * 2 / 100], all[(n * 98 / 100).min(n - 1)]))
}

impl Scene {
    fn check(&self) -> Result<(), ReportError> {
        for m in &self.meshes {
            let bad = |reason: String| ReportError::InvalidMesh {
                name: m.name.clone(),
                reason,
            };
            m.mesh.validate().map_err(|e| bad(e.to_string()))?;
            if let Some(e) = &m.error {
                if e.len() != m.mesh.triangle_count() {
                    return Err(bad(format!(
                        "{} error values for {} faces",
                        e.len(),
                        m.mesh.triangle_count()
                    )));
                }
            }
        }
        if let Some(p) = &self.points {
            for (name, v) in &p.scalars {
                if v.len() != p.positions.len() {
                    return Err(ReportError::InvalidMesh {
                        name: "input points".into(),
                        reason: format!(
                            "{} {name} values for {} points",
                            v.len(),
                            p.positions.len()
                        ),
                    });
                }
            }
            if p.colors
                .as_ref()
                .is_some_and(|c| c.len() != p.positions.len())
            {
                return Err(ReportError::InvalidMesh {
                    name: "input points".into(),
                    reason: "colour count differs from the point count".into(),
                });
            }
        }
        Ok(())
    }

    /// The scene as a page fragment: a `div.mb-scene` holding the JSON description and the
    /// base64 data, which the viewer script turns into the views.
    ///
    /// # Errors
    /// [`ReportError::InvalidMesh`] for an inconsistent mesh or overlay.
    pub fn to_html(&self) -> Result<String, ReportError> {
        self.check()?;
        let (meta, blob) = self.encode()?;
        let json = serde_json::to_string(&meta).map_err(|source| ReportError::Json {
            scene: self.title.clone(),
            source,
        })?;
        // '<' never stands outside a JSON string, and "\u003c" inside one reads back the same:
        // so no "</script>" can end the element early.
        let json = json.replace('<', "\\u003c");
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::new(6));
        let io = |source| ReportError::Io {
            path: format!("(scene '{}' data)", self.title),
            source,
        };
        gz.write_all(&blob).map_err(io)?;
        let packed = gz.finish().map_err(io)?;
        Ok(format!(
            "<div class=\"mb-scene\">\n<script type=\"application/json\" class=\"mb-scene-meta\">{json}</script>\n<script type=\"application/octet-stream\" class=\"mb-scene-data\">{}</script>\n<div class=\"mb-status\">loading the 3D views… (they need JavaScript and WebGL)</div>\n</div>\n",
            base64::engine::general_purpose::STANDARD.encode(&packed)
        ))
    }

    fn encode(&self) -> Result<(Meta, Vec<u8>), ReportError> {
        let mut all: Vec<Point3<f64>> = Vec::new();
        match &self.points {
            Some(p) if !p.positions.is_empty() => all.extend(p.positions.iter().copied()),
            _ => {
                for m in &self.meshes {
                    let step = (m.mesh.vertices.len() / 100_000).max(1);
                    all.extend(m.mesh.vertices.iter().step_by(step).copied());
                }
            }
        }
        let (lo, hi) = robust_box(&all).unwrap_or((Point3::origin(), Point3::new(1.0, 1.0, 1.0)));
        // Positions are stored as f32 relative to the box centre: georeferenced coordinates
        // (10⁵–10⁶ m) would lose their centimetres as absolute f32.
        let origin = nalgebra::center(&lo, &hi);
        let rel = |p: &Point3<f64>| -> [f32; 3] {
            let d: Vector3<f64> = p - origin;
            [d.x as f32, d.y as f32, d.z as f32]
        };
        let mut blob = Blob::default();
        let meshes = self
            .meshes
            .iter()
            .map(|m| encode_mesh(&mut blob, m, &rel))
            .collect();
        let points = self.points.as_ref().map(|p| {
            let positions = blob.f32s(p.positions.iter().flat_map(rel));
            let mut attrs = BTreeMap::new();
            for (name, v) in &p.scalars {
                attrs.insert(name.clone(), blob.f32s(v.iter().copied()));
            }
            if let Some(c) = &p.colors {
                attrs.insert("color".to_string(), blob.rgb(c));
            }
            PointsMeta {
                positions: [positions, p.positions.len()],
                attrs,
            }
        });
        let meta = Meta {
            title: self.title.clone(),
            origin: [origin.x, origin.y, origin.z],
            bounds: Bounds {
                min: rel(&lo).map(f64::from),
                max: rel(&hi).map(f64::from),
            },
            modes: self.modes(),
            meshes,
            points,
        };
        Ok((meta, blob.0))
    }

    /// The colour modes some mesh or the overlay can show: normal, real colour, then the
    /// scalars present, each with one colour range over all meshes (so views compare).
    fn modes(&self) -> Vec<Mode> {
        let plain = |id: &str, label: &str, note: Option<&'static str>| Mode {
            id: id.into(),
            label: label.into(),
            attr: None,
            map: None,
            unit: None,
            min: None,
            max: None,
            categorical: false,
            note,
        };
        let mut modes = vec![plain(
            "normal",
            "normal",
            Some("RGB = the face normal's x, y, z"),
        )];
        let has_color = self.meshes.iter().any(|m| m.mesh.face_colors.is_some())
            || self.points.as_ref().is_some_and(|p| p.colors.is_some());
        if has_color {
            modes.push(plain("color", "real colour", None));
        }
        for &(name, label, map, unit, categorical, note) in SCALARS {
            let mut arrays: Vec<&[f32]> = Vec::new();
            for m in &self.meshes {
                if name == ERROR {
                    if let Some(e) = &m.error {
                        arrays.push(e);
                    }
                } else if let Some(v) = m.mesh.face_scalar(name) {
                    arrays.push(v);
                }
            }
            let mesh_arrays = arrays.len();
            if let Some(p) = &self.points {
                for (n, v) in &p.scalars {
                    if n == name {
                        arrays.push(v);
                    }
                }
            }
            if mesh_arrays == 0 && arrays.is_empty() {
                continue;
            }
            let (mut lo, hi) = robust_range(arrays.iter().copied()).unwrap_or((0.0, 1.0));
            if name == ERROR || name == "planarity" {
                lo = 0.0;
            }
            modes.push(Mode {
                id: format!("attr:{name}"),
                label: label.into(),
                attr: Some(name.into()),
                map: Some(map),
                unit,
                min: Some(lo),
                max: Some(if hi > lo { hi } else { lo + 1.0 }),
                categorical,
                note,
            });
        }
        modes
    }
}

/// The bytes of one mesh appended to `blob` (`rel` maps a vertex to its f32 position), and
/// where they lie. The one place a mesh's binary form is made: the seam where a glTF binary
/// (`mb-gltf`) can take over, with the viewer's `decode.js` reading it.
fn encode_mesh(blob: &mut Blob, m: &ViewMesh, rel: &dyn Fn(&Point3<f64>) -> [f32; 3]) -> MeshMeta {
    let positions = blob.f32s(m.mesh.vertices.iter().flat_map(rel));
    let indices = blob.u32s(m.mesh.triangles.iter().flatten().copied());
    let mut attrs = BTreeMap::new();
    if let Some(c) = &m.mesh.face_colors {
        attrs.insert("color".to_string(), blob.rgb(c));
    }
    for s in &m.mesh.face_scalars {
        attrs.insert(s.name.clone(), blob.f32s(s.values.iter().copied()));
    }
    if let Some(e) = &m.error {
        attrs.insert(ERROR.to_string(), blob.f32s(e.iter().copied()));
    }
    MeshMeta {
        name: m.name.clone(),
        positions: [positions, m.mesh.vertices.len()],
        indices: [indices, m.mesh.triangles.len()],
        attrs,
        full_triangles: m.full_triangles.max(m.mesh.triangle_count()),
        note: m.note.clone(),
        full_href: m.full_link.as_ref().map(|l| l.0.clone()),
        full_label: m.full_link.as_ref().map(|l| l.1.clone()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mb_core::FaceScalar;

    fn triangle() -> TriangleMesh {
        TriangleMesh {
            vertices: vec![
                Point3::new(1000.0, 2000.0, 3.0),
                Point3::new(1001.0, 2000.0, 3.0),
                Point3::new(1000.0, 2001.0, 3.0),
            ],
            triangles: vec![[0, 1, 2]],
            face_scalars: vec![FaceScalar {
                name: "temperature".into(),
                values: vec![21.5],
            }],
            ..TriangleMesh::default()
        }
    }

    #[test]
    fn layout_is_aligned_and_described() {
        let scene = Scene {
            title: "t".into(),
            meshes: vec![ViewMesh {
                name: "a</script>".into(),
                mesh: triangle(),
                error: Some(vec![0.25]),
                full_triangles: 1,
                ..ViewMesh::default()
            }],
            points: None,
        };
        let (meta, blob) = scene.encode().unwrap();
        let m = &meta.meshes[0];
        assert_eq!(m.positions, [0, 3]);
        assert_eq!(m.indices, [36, 1]);
        let at = m.attrs["temperature"];
        assert_eq!(at % 4, 0);
        assert_eq!(
            f32::from_le_bytes(blob[at..at + 4].try_into().unwrap()),
            21.5
        );
        let e = m.attrs[ERROR];
        assert_eq!(f32::from_le_bytes(blob[e..e + 4].try_into().unwrap()), 0.25);
        // positions relative to the centre of the box: small numbers
        let x0 = f32::from_le_bytes(blob[0..4].try_into().unwrap());
        assert!(x0.abs() < 1.0, "{x0}");
        let ids: Vec<&str> = meta.modes.iter().map(|m| m.id.as_str()).collect();
        assert_eq!(ids, ["normal", "attr:temperature", "attr:error"]);
        let html = scene.to_html().unwrap();
        assert!(
            !html.contains("a</script>"),
            "the name must not end the script element"
        );
    }

    #[test]
    fn inconsistent_error_array_is_refused() {
        let scene = Scene {
            title: "t".into(),
            meshes: vec![ViewMesh {
                name: "a".into(),
                mesh: triangle(),
                error: Some(vec![0.1, 0.2]),
                ..ViewMesh::default()
            }],
            points: None,
        };
        let e = scene.to_html().unwrap_err().to_string();
        assert!(e.contains("2 error values for 1 faces"), "{e}");
    }
}
