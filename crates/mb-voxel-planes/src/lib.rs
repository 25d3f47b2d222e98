//! # mb-voxel-planes
//!
//! (crate doc: written below after measurements)

pub mod eigen;
pub mod error;
pub mod io;
pub mod key;
pub mod map;
pub mod mesh;
pub mod mesher;
pub mod scene;
pub mod stats;

pub use eigen::{sym3_eigen, sym3_min_eigen, SymEigen3};
pub use error::VoxelMapError;
pub use key::VoxelKey;
pub use map::{PointAttributes, VoxelMap};
pub use mesh::{
    polygons_to_mesh, MeshDelta, MeshParams, PlanarityClass, Polygon, VoxelPolygons, WindowMode,
};
pub use mesher::{VoxelPlanesFactory, VoxelPlanesIncremental, VoxelPlanesMesher};
pub use stats::{AttrSums, VoxelStats};
