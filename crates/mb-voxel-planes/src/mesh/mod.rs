//! Meshing the map: the sliding window, the plane fit, the plane–cube cut, triangulation, and
//! the batch pass over the whole map. One file per operation.

pub(crate) mod batch;
pub(crate) mod block_rows;
pub(crate) mod coarse;
pub(crate) mod cut;
pub(crate) mod cut_table;
pub(crate) mod extent;
pub(crate) mod fill;
pub(crate) mod fit;
pub(crate) mod neighbourhood;
pub(crate) mod params;
pub(crate) mod plane_record;
pub(crate) mod polygon;
mod polygon_at;
pub(crate) mod solve_block;
pub(crate) mod triangulate;
pub(crate) mod window;

#[cfg(test)]
mod block_rows_tests;
#[cfg(test)]
mod cut_tests;
#[cfg(test)]
mod triangulate_tests;

pub use params::{
    Extent, FillStrategy, MeshParams, PlanarityClass, WindowMode, DEFAULT_EXTENT_FLOOR,
    DEFAULT_EXTENT_SIGMA, DEFAULT_FILL_EXTENT_SIGMA, MAX_FILL_LEVELS,
};
pub use polygon::{PlaneSource, Polygon, VoxelPolygons, MAX_POLYGON_VERTICES};
pub use triangulate::{polygons_to_mesh, FaceScalars};
