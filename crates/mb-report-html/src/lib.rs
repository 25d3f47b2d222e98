//! Interactive HTML pages for meshbench: a report's markdown (sortable tables, plots inlined
//! as SVG) and scenes of meshes drawn by an inlined WebGL viewer (three.js, built from the
//! workspace's `viewer/` folder), so a page opens from `file://` with no server and no network.
//!
//! A scene's meshes, light previews when large ([`preview`]: vertex clustering after Rossignac
//! & Borrel 1993), travel in the page as glTF binary (`mb-gltf`; per-face scalars and the
//! error as custom attributes; meshopt-coded where that is smaller gzip'd), gzip'd and
//! base64-encoded, read by three.js's GLTFLoader; the page has one WebGL context and draws on
//! demand.
//!
//! ```
//! use mb_core::TriangleMesh;
//! use mb_report_html::{page, Scene, ViewMesh};
//! use nalgebra::Point3;
//!
//! let mesh = TriangleMesh {
//!     vertices: vec![Point3::origin(), Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0)],
//!     triangles: vec![[0, 1, 2]],
//!     ..TriangleMesh::default()
//! };
//! let scene = Scene {
//!     title: "one triangle".into(),
//!     meshes: vec![ViewMesh { name: "t".into(), full_triangles: 1, mesh, ..ViewMesh::default() }],
//!     points: None,
//! };
//! let html = page("demo", &scene.to_html().unwrap());
//! assert!(html.contains("class=\"mb-scene\"") && html.starts_with("<!DOCTYPE html>"));
//! ```

mod decimate;
mod error;
mod markdown;
mod page;
mod scene;

pub use decimate::{preview, Preview};
pub use error::ReportError;
pub use markdown::to_html as markdown_to_html;
pub use page::{escape, page, write_page, VIEWER_JS};
pub use scene::{Scene, ViewMesh, ViewPoints, ERROR};
