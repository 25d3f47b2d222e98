//! The front's parameters.

/// Tuning of the front, with PCL's meanings (angles in radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrontConfig {
    /// Maximum edge length (PCL `search_radius`), m.
    pub search_radius: f64,
    /// Multiplier of the nearest-neighbour distance (PCL `mu`).
    pub mu: f64,
    /// Neighbours considered per point (PCL `nnn`).
    pub max_nearest_neighbors: usize,
    /// Maximum angle between the normals of connected points (PCL `eps_angle`), rad.
    pub max_surface_angle: f64,
    /// Preferred minimum angle of a fan triangle at the fringe point, rad.
    pub min_angle: f64,
    /// Maximum angle of a fan triangle at the fringe point, rad.
    pub max_angle: f64,
    /// Normals consistently oriented (if false, normals at more than 90° count as flipped).
    pub normal_consistency: bool,
    /// Fringe points whose neighbour lists are computed together (in parallel) ahead of use
    /// (only without a precomputed [`crate::knn::NeighborTable`]).
    pub prefetch: usize,
}
