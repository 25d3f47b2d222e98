//! A scene: the meshes of one dataset (and optionally its input points) as the page's
//! viewer reads them: a JSON description, each mesh as glTF binary (three.js's GLTFLoader
//! reads it in the page) and the overlay as one blob of little-endian arrays, each 4-byte
//! aligned; the binaries gzip-compressed and base64-encoded into the page.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::io::Write as _;

use base64::Engine as _;

use mb_core::{FaceScalar, Rgb, TriangleMesh};
use mb_gltf::{GlbCompression, GlbOptions, Normals};
use nalgebra::{Point3, Vector3};
use serde::Serialize;

use crate::error::ReportError;

/// The name of the per-face error array the viewer's heat map shows.
pub const ERROR: &str = "error";

/// The gzip level of the page's binaries.
const PAGE_GZIP: flate2::Compression = flate2::Compression::new(6);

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
    /// Triangles drawn (the preview's).
    triangles: usize,
    full_triangles: usize,
    note: Option<String>,
    full_href: Option<String>,
    full_label: Option<String>,
    /// How the mesh's GLB is coded: `meshopt` (EXT_meshopt_compression) or `plain`.
    coding: &'static str,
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

/// A scene as the page carries it.
struct Encoded {
    meta: Meta,
    /// Each mesh as glTF binary, gzip'd, in view order.
    glbs: Vec<Vec<u8>>,
    /// The overlay's arrays.
    points: Option<Vec<u8>>,
}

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

    /// The scene as a page fragment: a `div.mb-scene` holding the JSON description, one
    /// script element per mesh with its glTF binary and one with the overlay's arrays (each
    /// gzip'd and base64-encoded), which the viewer script turns into the views.
    ///
    /// # Errors
    /// [`ReportError::InvalidMesh`] for an inconsistent mesh or overlay, [`ReportError::Gltf`]
    /// when a mesh cannot be written as glTF.
    pub fn to_html(&self) -> Result<String, ReportError> {
        self.check()?;
        let Encoded { meta, glbs, points } = self.encode()?;
        let json = serde_json::to_string(&meta).map_err(|source| ReportError::Json {
            scene: self.title.clone(),
            source,
        })?;
        // '<' never stands outside a JSON string, and "\u003c" inside one reads back the same:
        // so no "</script>" can end the element early.
        let json = json.replace('<', "\\u003c");
        let mut html = format!(
            "<div class=\"mb-scene\">\n<script type=\"application/json\" class=\"mb-scene-meta\">{json}</script>\n"
        );
        for glb in &glbs {
            let data = base64::engine::general_purpose::STANDARD.encode(glb);
            html.push_str(&format!(
                "<script type=\"model/gltf-binary\" class=\"mb-mesh-data\">{data}</script>\n"
            ));
        }
        if let Some(blob) = points {
            let data = self.pack(&blob, "input points")?;
            html.push_str(&format!(
                "<script type=\"application/octet-stream\" class=\"mb-points-data\">{data}</script>\n"
            ));
        }
        html.push_str("<div class=\"mb-status\">loading the 3D views… (they need JavaScript and WebGL)</div>\n</div>\n");
        Ok(html)
    }

    /// `bytes` gzip'd and base64-encoded (base64 never holds '<': safe inside a script element).
    fn pack(&self, bytes: &[u8], what: &str) -> Result<String, ReportError> {
        let packed = gzip(bytes).map_err(|source| ReportError::Io {
            path: format!("(scene '{}': {what})", self.title),
            source,
        })?;
        Ok(base64::engine::general_purpose::STANDARD.encode(&packed))
    }

    /// The description, each mesh's GLB (gzip'd) and the overlay's arrays.
    fn encode(&self) -> Result<Encoded, ReportError> {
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
        let glbs = self
            .meshes
            .iter()
            .map(|m| mesh_glb(m, origin))
            .collect::<Result<Vec<_>, _>>()?;
        let meshes = self
            .meshes
            .iter()
            .zip(&glbs)
            .map(|(m, (_, coding))| MeshMeta {
                name: m.name.clone(),
                triangles: m.mesh.triangle_count(),
                full_triangles: m.full_triangles.max(m.mesh.triangle_count()),
                note: m.note.clone(),
                full_href: m.full_link.as_ref().map(|l| l.0.clone()),
                full_label: m.full_link.as_ref().map(|l| l.1.clone()),
                coding: coding_name(*coding),
            })
            .collect();
        let glbs = glbs.into_iter().map(|(glb, _)| glb).collect();
        let mut blob = Blob::default();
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
        let points = meta.points.is_some().then_some(blob.0);
        Ok(Encoded { meta, glbs, points })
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
            Some("RGB = the face normal's x, y, z (-1 to 1), turned so that its largest component is positive: both sides of a face alike"),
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

/// One mesh as glTF binary (`mb-gltf`): positions relative to the scene's `origin`, the
/// mesh's face colours as `COLOR_0`, its face scalars and its per-face error ([`ERROR`]) as
/// custom float attributes (`_PLANARITY`, `_ERROR`, ...). No `NORMAL`: the viewer derives the
/// flat normal of each face from its corners, which keeps the page smaller. Of the plain and
/// the meshopt-coded GLB (lossless, both read alike by the viewer), the one smaller once
/// gzip'd, returned gzip'd: meshopt's delta coding wins on meshes of distinct vertices (voxel
/// planes' polygons) and loses where gzip finds the repeated corners of a mesh split per face.
fn mesh_glb(m: &ViewMesh, origin: Point3<f64>) -> Result<(Vec<u8>, GlbCompression), ReportError> {
    let mut mesh = Cow::Borrowed(&m.mesh);
    if let Some(e) = &m.error {
        let mesh = mesh.to_mut();
        mesh.face_scalars.retain(|s| s.name != ERROR);
        mesh.face_scalars.push(FaceScalar {
            name: ERROR.to_string(),
            values: e.clone(),
        });
    }
    let glb = |compression| {
        let options = GlbOptions {
            origin: Some(origin),
            normals: Normals::Off,
            compression,
            ..GlbOptions::default()
        };
        mb_gltf::to_glb_bytes(&mesh, &options).map_err(|source| ReportError::Gltf {
            name: m.name.clone(),
            source,
        })
    };
    let gz = |glb: Vec<u8>| {
        gzip(&glb).map_err(|source| ReportError::Io {
            path: format!("(mesh '{}')", m.name),
            source,
        })
    };
    let plain = gz(glb(GlbCompression::None)?)?;
    let packed = gz(glb(GlbCompression::Meshopt)?)?;
    Ok(if packed.len() < plain.len() {
        (packed, GlbCompression::Meshopt)
    } else {
        (plain, GlbCompression::None)
    })
}

/// `data` gzip'd as the page packs it.
fn gzip(data: &[u8]) -> std::io::Result<Vec<u8>> {
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), PAGE_GZIP);
    gz.write_all(data)?;
    gz.finish()
}

/// The name of a GLB coding in the scene's description.
fn coding_name(c: GlbCompression) -> &'static str {
    match c {
        GlbCompression::None => "plain",
        GlbCompression::Meshopt => "meshopt",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

    /// The binary of every `class` script element of a fragment, un-base64'd and gunzip'd.
    fn embedded(html: &str, class: &str) -> Vec<Vec<u8>> {
        let open = format!("class=\"{class}\">");
        html.match_indices(&open)
            .map(|(at, _)| {
                let from = at + open.len();
                let to = from + html[from..].find("</script>").unwrap();
                let gz = base64::engine::general_purpose::STANDARD
                    .decode(&html[from..to])
                    .unwrap();
                let mut out = Vec::new();
                std::io::Read::read_to_end(&mut flate2::read::GzDecoder::new(&gz[..]), &mut out)
                    .unwrap();
                out
            })
            .collect()
    }

    #[test]
    fn meshes_travel_as_glb_with_their_error_and_scalars() {
        let scene = Scene {
            title: "t".into(),
            meshes: vec![ViewMesh {
                name: "a</script>".into(),
                mesh: triangle(),
                error: Some(vec![0.25]),
                full_triangles: 1,
                ..ViewMesh::default()
            }],
            points: Some(ViewPoints {
                positions: vec![Point3::new(1000.0, 2000.0, 3.0)],
                scalars: vec![("temperature".into(), vec![20.0])],
                colors: None,
            }),
        };
        let meta = scene.encode().unwrap().meta;
        assert_eq!(meta.meshes[0].triangles, 1);
        let ids: Vec<&str> = meta.modes.iter().map(|m| m.id.as_str()).collect();
        assert_eq!(ids, ["normal", "attr:temperature", "attr:error"]);
        let html = scene.to_html().unwrap();
        assert!(
            !html.contains("a</script>"),
            "the name must not end the script element"
        );
        let glbs = embedded(&html, "mb-mesh-data");
        assert_eq!(glbs.len(), 1);
        assert_eq!(&glbs[0][..4], b"glTF");
        let back = mb_gltf::from_glb_bytes(&glbs[0]).unwrap();
        assert_eq!(back.triangles.len(), 1);
        assert_eq!(back.face_scalar("temperature"), Some(&[21.5f32][..]));
        assert_eq!(back.face_scalar(ERROR), Some(&[0.25f32][..]));
        // the node's translation puts the vertices back where they were
        for (b, a) in back.vertices.iter().zip(&scene.meshes[0].mesh.vertices) {
            assert!((b - a).norm() < 1e-6, "{b} vs {a}");
        }
        // the overlay: positions relative to the centre of the box (small numbers), then the
        // temperatures
        let blob = &embedded(&html, "mb-points-data")[0];
        let x0 = f32::from_le_bytes(blob[0..4].try_into().unwrap());
        assert!(x0.abs() < 1.0, "{x0}");
        let t = meta.points.as_ref().unwrap().attrs["temperature"];
        assert_eq!(t % 4, 0);
        assert_eq!(f32::from_le_bytes(blob[t..t + 4].try_into().unwrap()), 20.0);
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
