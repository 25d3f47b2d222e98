//! # mb-eval: metrics, plots and renders for the meshbench harness
//!
//! The measuring half of the protocol in docs/design.md (*Measuring*), as a library the
//! `meshbench eval` harness calls. It knows nothing about meshers, CSV or the CLI (the harness owns those).
//!
//! - [`metrics`]: exact point-to-surface distance ([`metrics::MeshDistance`], parry3d-f64's
//!   BVH over the triangles, Morton-ordered batches, checked against brute force),
//!   [`metrics::point_to_surface`] with a seeded subsample, [`metrics::coverage`], the reverse
//!   direction ([`metrics::reverse_distance`]: area-uniform mesh samples to the nearest input
//!   point through a kiddo k-d tree), ground-truth accuracy / completeness / Chamfer-L1 /
//!   precision / recall / F-score ([`metrics::ground_truth_metrics`], the protocol of recent
//!   LiDAR mapping papers such as SHINE-Mapping and PIN-SLAM after Knapitsch et al.'s Tanks and
//!   Temples), compression in bytes and counts ([`metrics::Compression`]) and a topology
//!   summary ([`metrics::topology_summary`]).
//! - [`metrics::published_protocol`]: the mesh-evaluation protocol of SHINE-Mapping and
//!   PIN-SLAM (crop to the reference's box, area-uniform samples, voxel down-sampling,
//!   accuracy truncated, completeness clamped, Chamfer-L1/L2, precision / recall / F-score at τ;
//!   [`metrics::ProtocolParams::mai_city`], [`metrics::ProtocolParams::newer_college`]), so
//!   figures can be set beside published tables.
//! - [`calibration`]: the statistics that decide how meshers behave on a cloud (exact
//!   nearest-neighbour spacing over range, points per voxel, per-voxel planarity, sparse-voxel
//!   share), their total-variation distance between a simulated and a real cloud, and overlaid
//!   plots.
//! - [`plots`]: line, scatter and grouped bar charts with plotters, PNG and SVG, titles, units,
//!   legends (placed where they cover the fewest points), log axes with 1-2-5 ticks.
//! - [`render`]: a deterministic CPU rasteriser (z-buffer, two-sided Lambert + ambient, colour
//!   by normal, by a face scalar through viridis/inferno, or uniform), point splats, labelled
//!   side-by-side layouts and colour bars.
//!
//! Every file is written atomically (temporary file in the same directory, then rename:
//! [`atomic`]). Same input → same numbers and pixels for any rayon thread count (tested with
//! 1, 2 and 8 threads).
//!
//! ## Performance
//! Measured on the 2-core shared VM under a load average of 4–6 (other engineers compiling,
//! so well under the whole machine), 1,002,528-triangle height field over 10 m × 10 m,
//! criterion medians of
//! `cargo bench -p mb-eval --bench mesh_distance -- --warm-up-time 1 --measurement-time 3`:
//!
//! | what | median |
//! | --- | --- |
//! | build `MeshDistance` (parry BVH) | 0.60 s |
//! | `distances`, 200k random queries within ~2 cm of the surface | 0.55 M queries/s |
//! | `distances`, 200k queries ~0.5 m off the surface | 67 k queries/s |
//! | kiddo k-d tree build, 1M points | 0.31 s |
//! | `nearest_distances`, 200k queries, 1M points | 0.38 M queries/s |
//! | `render_mesh` 1M triangles at 1600×1000 | 0.19 s |
//!
//! Far-off queries are slow by nature (every triangle whose box is nearer than the answer is
//! examined); the error of a mesh is dominated by near queries. Morton-ordering a batch made
//! near queries 2–4x faster than random order.
//!
//! ## Caveats
//! - Distances are unsigned and to the nearest triangle, so a surface's two sides count the
//!   same; non-finite query points get NaN and are dropped (not counted) by
//!   [`metrics::DistanceStats`].
//! - The reverse error depends on the number of samples only through its noise; it measures
//!   distance to the *points*, so it includes the sampling gap of the cloud itself.
//! - The renderer does not clip: triangles with a corner behind the eye are skipped. It draws
//!   flat-shaded faces without anti-aliasing.
//! - Fonts: DejaVu Sans 2.37 is embedded (`assets/DejaVuSans.ttf`, from Debian's
//!   `fonts-dejavu-core`; Bitstream Vera licence with public-domain DejaVu changes, full text
//!   in `assets/DejaVuSans-LICENSE.txt`), so charts never depend on system fonts.
//!
//! ## Example
//! ```
//! use mb_core::TriangleMesh;
//! use mb_eval::metrics::{coverage, point_to_surface, Compression, MeshDistance};
//! use nalgebra::Point3;
//!
//! // The unit square z = 0 as two triangles; points 1 cm and 3 cm above it.
//! let mesh = TriangleMesh {
//!     vertices: vec![
//!         Point3::new(0.0, 0.0, 0.0),
//!         Point3::new(1.0, 0.0, 0.0),
//!         Point3::new(1.0, 1.0, 0.0),
//!         Point3::new(0.0, 1.0, 0.0),
//!     ],
//!     triangles: vec![[0, 1, 2], [0, 2, 3]],
//!     ..TriangleMesh::default()
//! };
//! let points = vec![Point3::new(0.5, 0.5, 0.01), Point3::new(0.2, 0.7, 0.03)];
//! let md = MeshDistance::new(&mesh)?;
//! let stats = point_to_surface(&points, &md, 1_000_000, 42);
//! assert!((stats.mean - 0.02).abs() < 1e-12);
//! assert!((stats.max - 0.03).abs() < 1e-12);
//! assert_eq!(coverage(&md.distances(&points), 0.02), 0.5);
//! // 2 points × 12 B in, 4 vertices × 12 B + 2 triangles × 12 B out.
//! assert_eq!(Compression::of(points.len(), &mesh).output_bytes, 72);
//! # Ok::<(), mb_eval::EvalError>(())
//! ```

pub mod atomic;
pub mod calibration;
pub mod error;
pub mod fonts;
pub mod metrics;
pub mod plots;
pub mod render;

pub use error::EvalError;
