//! Meshing parameters: the window mode, the plane guards, the planarity classes.

/// Which 2x2x2 block of voxels around a voxel `v` is merged to fit `v`'s plane (docs/design.md, *Meshing a voxel*).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WindowMode {
    /// No window: `v`'s own points only (the ablation).
    Single,
    /// `v` and its +1 neighbours on each axis (the block with `v` at its minimum corner).
    Anchored,
    /// On each axis, the neighbour on the side of the half of `v` where `v`'s own centroid lies
    /// (the block centred nearest the centroid).
    Octant,
}

impl WindowMode {
    /// The accepted names, in the order of the enum.
    pub const NAMES: &'static [&'static str] = &["single", "anchored", "octant"];

    /// Parse a name from [`WindowMode::NAMES`].
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "single" => Some(Self::Single),
            "anchored" => Some(Self::Anchored),
            "octant" => Some(Self::Octant),
            _ => None,
        }
    }

    /// The name.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Single => "single",
            Self::Anchored => "anchored",
            Self::Octant => "octant",
        }
    }

    /// Per-axis range of offsets `v − d` of the voxels `v` whose window may contain voxel `d`.
    pub(crate) fn affected_range(self) -> (i32, i32) {
        match self {
            Self::Single => (0, 0),
            Self::Anchored => (-1, 0),
            Self::Octant => (-1, 1),
        }
    }
}

/// What a voxel gets whose own window yields no plane (too few points, collinear or identical
/// points): the fill strategy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FillStrategy {
    /// No polygon (the paper's method).
    None,
    /// The plane of the coarser levels of the same map (`2s`, `4s`, `8s`: the statistics of
    /// 2x2x2 voxels merged exactly, with the window taken at that level), cut within the fine
    /// voxel through its own centroid; no polygon where no level has a plane.
    Lod,
    /// [`FillStrategy::Lod`], and where no level has a plane either (isolated returns), a
    /// polygon through the voxel's centroid facing the sensors that saw it: a splat.
    LodSplat,
}

impl FillStrategy {
    /// The accepted names, in the order of the enum.
    pub const NAMES: &'static [&'static str] = &["none", "lod", "lod+splat"];

    /// Parse a name from [`FillStrategy::NAMES`].
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "none" => Some(Self::None),
            "lod" => Some(Self::Lod),
            "lod+splat" => Some(Self::LodSplat),
            _ => None,
        }
    }

    /// The name.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Lod => "lod",
            Self::LodSplat => "lod+splat",
        }
    }

    /// Whether coarse levels are consulted.
    pub fn uses_levels(self) -> bool {
        self != Self::None
    }

    /// Whether voxels without any plane get a splat.
    pub fn splats(self) -> bool {
        self == Self::LodSplat
    }
}

/// What a voxel's polygon is bounded by besides its cube.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Extent {
    /// The whole cross-section of the cube (the paper's method).
    Cube,
    /// The fill's polygons (coarse-level planes, splats) bounded as with [`Extent::Points`],
    /// the polygons of the voxels' own windows whole.
    Fill,
    /// Every polygon: the cube's cross-section clipped to the rectangle the voxel's own points
    /// occupy ([`MeshParams::extent_sigma`] standard deviations along each in-plane principal
    /// axis around their centroid, at least [`MeshParams::extent_floor`]` / √n`).
    Points,
}

impl Extent {
    /// The accepted names, in the order of the enum.
    pub const NAMES: &'static [&'static str] = &["cube", "fill", "points"];

    /// Parse a name from [`Extent::NAMES`].
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "cube" => Some(Self::Cube),
            "fill" => Some(Self::Fill),
            "points" => Some(Self::Points),
            _ => None,
        }
    }

    /// The name.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Cube => "cube",
            Self::Fill => "fill",
            Self::Points => "points",
        }
    }
}

/// The coarsest level the fill consults: `2^3 s` (a block of 8x8x8 voxels).
pub const MAX_FILL_LEVELS: u8 = 3;

/// The default [`MeshParams::extent_sigma`]: `√3` to four digits (as the factory writes it).
pub const DEFAULT_EXTENT_SIGMA: f64 = 1.732;

/// The default [`MeshParams::extent_floor`].
pub const DEFAULT_EXTENT_FLOOR: f64 = 0.015625;

/// The default [`MeshParams::fill_extent_sigma`].
pub const DEFAULT_FILL_EXTENT_SIGMA: f64 = 1.0;

/// Meshing parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshParams {
    /// Window mode.
    pub window: WindowMode,
    /// Minimum number of points in the window for a plane to be fitted.
    pub min_points: u32,
    /// A voxel is of class [`PlanarityClass::Planar`] when its planarity `(λ₁−λ₀)/λ₂` is at
    /// least this.
    pub planarity_min: f64,
    /// Emit no polygon for voxels that are not planar.
    pub skip_nonplanar: bool,
    /// What voxels without a plane of their own get.
    pub fill: FillStrategy,
    /// How many coarser levels the fill consults (`1..=`[`MAX_FILL_LEVELS`]).
    pub fill_levels: u8,
    /// Size of a splat relative to the cut of the whole voxel (`0 < splat_scale ≤ 1`).
    pub splat_scale: f32,
    /// What bounds each polygon besides its cube.
    pub extent: Extent,
    /// With [`Extent::Points`]: the half-extents of the rectangle, in standard deviations of
    /// the points along each in-plane principal axis (`√3`: uniformly spread points fill it).
    pub extent_sigma: f64,
    /// With [`Extent::Points`]: the least half-extent, in voxel edges, for a voxel of one
    /// point (divided by `√n` for `n` points), so sparse and lone returns stay visible.
    pub extent_floor: f64,
    /// With [`Extent::Points`] or [`Extent::Fill`]: [`MeshParams::extent_sigma`] for the
    /// fill's polygons (coarse-level planes and splats), whose plane was not fitted to the
    /// voxel's own points and so holds only near them.
    pub fill_extent_sigma: f64,
}

impl Default for MeshParams {
    fn default() -> Self {
        Self {
            window: WindowMode::Single,
            min_points: 4,
            planarity_min: 0.5,
            skip_nonplanar: false,
            fill: FillStrategy::LodSplat,
            fill_levels: MAX_FILL_LEVELS,
            splat_scale: 1.0,
            extent: Extent::Points,
            extent_sigma: DEFAULT_EXTENT_SIGMA,
            extent_floor: DEFAULT_EXTENT_FLOOR,
            fill_extent_sigma: DEFAULT_FILL_EXTENT_SIGMA,
        }
    }
}

/// Shape class of a voxel's window from its covariance eigenvalues `λ₀ ≤ λ₁ ≤ λ₂`
/// (Demantké et al. 2011 dimensionality features).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PlanarityClass {
    /// Planarity `(λ₁−λ₀)/λ₂ ≥ planarity_min`.
    Planar,
    /// Not planar; linearity `(λ₂−λ₁)/λ₂` exceeds scattering `λ₀/λ₂`.
    Linear,
    /// Not planar; scattering dominates.
    Scattered,
}
