//! Marching cubes over a sparse narrow-band distance field: the unsigned baseline of the voxel-planes paper and a Hoppe-style signed variant, with incremental updates.
