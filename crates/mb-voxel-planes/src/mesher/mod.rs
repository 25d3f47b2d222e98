//! The harness's meshers, all on the one batch path of [`VoxelPlanesBatch`] (scans borrowed as
//! slices) or on the [`IncrementalMap`](crate::IncrementalMap): the factory (parameters,
//! ablations), the batch, streaming and incremental meshers.

mod batch;
mod batch_mesher;
mod factory;
mod incremental;
mod streaming;

pub use batch::{mesh_map, ScanSlices, VoxelPlanesBatch};
pub use batch_mesher::VoxelPlanesMesher;
pub use factory::{params_from_settings, VoxelPlanesFactory};
pub use incremental::VoxelPlanesIncremental;
pub use streaming::VoxelPlanesStreaming;

/// The registered name.
pub const NAME: &str = "voxel-planes";
