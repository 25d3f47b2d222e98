//! The state of every input point while the front grows.

/// Where a point stands in the greedy triangulation. PCL keeps the same five states as
/// ordered integers and tests some of them by order; here each such test is a named method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PointState {
    /// Left out: not a fan candidate (no normal, a seed that found no first triangle, or a new
    /// point that fell between two gaps of a fan). It can still be joined by a stitching
    /// triangle. PCL's `NONE`.
    Skipped,
    /// Not reached by the mesh yet.
    Free,
    /// On the front, waiting in the queue for its own fan.
    Fringe,
    /// Done, but its fan has a gap: it lies on the mesh boundary.
    Boundary,
    /// Done, with a closed fan: an interior point.
    Completed,
}

impl PointState {
    /// Not a corner of any triangle yet: `Skipped` or `Free` (PCL's `state <= FREE`).
    pub fn is_unconnected(self) -> bool {
        matches!(self, Self::Skipped | Self::Free)
    }

    /// Already a corner of some triangle (PCL's `state > FREE`).
    pub fn is_connected(self) -> bool {
        !self.is_unconnected()
    }

    /// On the front, so it has two front neighbours and its two front edges can hide
    /// candidates: `Fringe` or `Boundary`.
    pub fn is_on_front(self) -> bool {
        matches!(self, Self::Fringe | Self::Boundary)
    }

    /// Can take a new fan triangle: `Free` or `Fringe` (not finished and not left out).
    pub fn accepts_triangles(self) -> bool {
        matches!(self, Self::Free | Self::Fringe)
    }

    /// Its own fan has been decided (or given up on): `Boundary` or `Completed`.
    pub fn is_finished(self) -> bool {
        matches!(self, Self::Boundary | Self::Completed)
    }
}
