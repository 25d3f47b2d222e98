//! # mb-core: the types every mesher shares
//!
//! The small crate at the bottom of the meshbench workspace: point clouds and registered scan
//! ensembles ([`cloud`]), indexed triangle meshes ([`mesh`]), the [`Mesher`] trait with its
//! factory, parameters and per-phase timings ([`mesher`]), and seeded synthetic clouds for tests
//! and benchmarks ([`synth`]). It depends on nalgebra, serde_json and thiserror only, so a new
//! mesher crate pulls in nothing heavy. File formats live in `mb-io`, the harness in `meshbench`.
//!
//! Coordinate spaces are named: `point_in_world = world_from_scan * point_in_scan`, metres,
//! right-handed, z up.
//!
//! ```
//! use mb_core::{synth, Mesher, MeshError, MeshOutput, Ensemble, TriangleMesh, check_input};
//!
//! /// A toy mesher: one triangle through the first three points.
//! struct FirstTriangle;
//! impl Mesher for FirstTriangle {
//!     fn name(&self) -> &'static str { "first-triangle" }
//!     fn params(&self) -> serde_json::Value { serde_json::json!({}) }
//!     fn mesh(&self, input: &Ensemble) -> Result<MeshOutput, MeshError> {
//!         check_input(input)?;
//!         let cloud = input.merged_cloud();
//!         if cloud.len() < 3 {
//!             return Err(MeshError::Failed { mesher: self.name().into(), message: "need 3 points".into() });
//!         }
//!         let mut out = MeshOutput::default();
//!         out.mesh = out.timings.time("build", || TriangleMesh {
//!             vertices: cloud.positions[..3].to_vec(),
//!             triangles: vec![[0, 1, 2]],
//!             ..TriangleMesh::default()
//!         });
//!         Ok(out)
//!     }
//! }
//!
//! let mut rng = synth::SplitMix64::new(1);
//! let pts = synth::sphere(nalgebra::Point3::origin(), 1.0, 10, 0.0, &mut rng);
//! let out = FirstTriangle.mesh(&synth::ensemble(pts, None)).unwrap();
//! assert_eq!(out.mesh.triangle_count(), 1);
//! assert!(out.mesh.validate().is_ok());
//! assert_eq!(FirstTriangle.mesh(&Ensemble::default()), Err(MeshError::EmptyInput));
//! ```

pub mod cloud;
pub mod mesh;
pub mod mesher;
pub mod order;
pub mod synth;

pub use cloud::{Aabb, AttributeSet, CloudError, Ensemble, PointCloud, Rgb, Scan};
pub use mesh::{FaceScalar, MeshValidationError, TriangleMesh};
pub use mesher::{
    check_input, Ablation, IncrementalMesher, MeshError, MeshOutput, Mesher, MesherFactory,
    MesherSettings, ParamKind, ParamSpec, PhaseTimings, StreamingMesher, UpdateStats,
};
pub use nalgebra;
