//! Wavefront OBJ: the mesh writer ([`write`]); meshes are not read from OBJ.

pub(crate) mod write;
