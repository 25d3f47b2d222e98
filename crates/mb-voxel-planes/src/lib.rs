//! Voxel planes (Ryde, Dhiman & Platt, IROS 2013): an incremental sparse map of per-voxel sufficient statistics, meshed as one plane polygon per voxel.
