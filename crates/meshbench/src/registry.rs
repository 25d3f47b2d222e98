//! The one list of meshers that the command line and the harness know.
//!
//! Adding a mesher (the steps: ARCHITECTURE.md, *Adding a mesher*): a crate with a type
//! implementing [`mb_core::MesherFactory`], a workspace dependency, and one line in
//! [`FACTORIES`]. Nothing else changes: its parameters become command-line flags, and
//! `meshbench eval` measures it like the others.

use mb_core::MesherFactory;

/// Every registered mesher, in the order reports list them.
pub static FACTORIES: &[&dyn MesherFactory] = &[
    &mb_voxel_planes::VoxelPlanesFactory,
    &mb_marching_cubes::MarchingCubesFactory,
    &mb_greedy_projection::GreedyProjectionFactory,
    &mb_occupancy_cubes::OccupancyCubesFactory,
];

/// Look a mesher up by name.
pub fn find(name: &str) -> Option<&'static dyn MesherFactory> {
    FACTORIES.iter().copied().find(|f| f.name() == name)
}

/// Names of the registered meshers whose factory can mesh points chunk by chunk
/// ([`MesherFactory::create_streaming`] returns a mesher for default settings), in registry
/// order.
pub fn streaming_names() -> Vec<&'static str> {
    let settings = mb_core::MesherSettings::new(1.0);
    FACTORIES
        .iter()
        .filter(|f| f.create_streaming(&settings).is_some())
        .map(|f| f.name())
        .collect()
}

/// Registered names, comma-separated (for error messages).
pub fn names() -> String {
    FACTORIES
        .iter()
        .map(|f| f.name())
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_kebab_case() {
        let mut seen = std::collections::BTreeSet::new();
        for f in FACTORIES {
            assert!(seen.insert(f.name()), "duplicate mesher {}", f.name());
            assert!(f
                .name()
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-'));
            for p in f.params() {
                assert!(p
                    .name
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'));
            }
        }
    }
}
