//! Occupancy cubes: every occupied voxel drawn as its exposed cube faces, the occupancy-grid rendering the voxel-planes paper argues against.
