//! The peers: PCL, VTK and Open3D surface reconstructions that `meshbench eval --peers` runs on
//! the same data as its own meshers, timed the same way (the mesh step only, median of
//! repeats) and scored by the same metrics.
//!
//! Each peer is driven by the project's own runners in `scripts/peers/` (a C++ program for PCL,
//! Python scripts for VTK and Open3D), installed by `just peers` from Debian's packages. A peer
//! is declared here as data: its name, library, the runner's method, what it runs, and how its
//! parameters follow ours ([`options`]).

pub mod discover;
pub mod input;
pub mod label;
pub mod options;
pub mod run;

use anyhow::Result;

pub use options::{RunnerOptions, Scale};

/// The library a peer comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Library {
    /// The Point Cloud Library (C++, through `pcl_runner`).
    Pcl,
    /// The Visualization Toolkit (Python bindings, through `vtk_runner.py`).
    Vtk,
    /// Open3D (Python bindings, through `open3d_runner.py`).
    Open3d,
}

impl Library {
    /// Every library, in the order reports list them.
    pub const ALL: [Library; 3] = [Library::Pcl, Library::Vtk, Library::Open3d];

    /// The library's name.
    pub fn name(self) -> &'static str {
        match self {
            Library::Pcl => "PCL",
            Library::Vtk => "VTK",
            Library::Open3d => "Open3D",
        }
    }
}

/// One peer.
pub struct Peer {
    /// The method name in the CSV and the report (`pcl-greedy-projection`).
    pub name: &'static str,
    /// Where it comes from.
    pub library: Library,
    /// The runner's METHOD argument.
    pub method: &'static str,
    /// What it runs, for the report.
    pub algorithm: &'static str,
    /// The mesher of ours it stands beside: its parameters follow that mesher's resolved
    /// parameters, and it is measured at that mesher's voxel sizes.
    pub mirrors: Option<&'static str>,
    /// How it is configured like ours, and where it cannot be, for the report.
    pub configured: &'static str,
    /// The parameters (keys of the runner's result line) that label it in tables and plots.
    pub label_keys: &'static [&'static str],
    /// The runner's options at a voxel size.
    pub options: fn(&Scale<'_>) -> Result<RunnerOptions>,
}

/// Every peer, in the order reports list them.
pub static PEERS: &[Peer] = &[
    Peer {
        name: "pcl-greedy-projection",
        library: Library::Pcl,
        method: "greedy-projection",
        algorithm: "pcl::NormalEstimationOMP (k nearest) + pcl::GreedyProjectionTriangulation (Marton et al. 2009)",
        mirrors: Some("greedy-projection"),
        configured: "as our greedy projection: normals from the same k nearest neighbours (20 by default), each flipped towards its scan's sensor; search radius, mu, maximum nearest neighbours, surface and triangle angles and normal consistency are our resolved values. PCL keeps every point with a normal as a vertex, as ours does",
        label_keys: &["normal_k", "search_radius", "mu"],
        options: options::pcl_greedy_projection,
    },
    Peer {
        name: "pcl-marching-cubes-hoppe",
        library: Library::Pcl,
        method: "marching-cubes-hoppe",
        algorithm: "pcl::NormalEstimationOMP (k nearest) + pcl::MarchingCubesHoppe (Hoppe et al. 1992 signed distance) on a dense grid; the triangle soup welded into shared vertices (timed)",
        mirrors: Some("marching-cubes"),
        configured: "as our marching cubes with `--field signed`: grid cell = our grid spacing, iso 0, vertices farther than our max_distance from every point left empty, normals from our normal_k nearest neighbours flipped towards each scan's sensor. PCL's grid is dense over the bounding box (extended so the thinnest axis gains two cells each side) and filled on one thread with a nearest-neighbour query per cell, so grids over 3 M cells are refused",
        label_keys: &["cell", "iso", "dist_ignore", "normal_k"],
        options: options::pcl_marching_cubes_hoppe,
    },
    Peer {
        name: "vtk-unsigned-distance",
        library: Library::Vtk,
        method: "unsigned-distance",
        algorithm: "vtkUnsignedDistance + vtkMarchingCubes: a two-sided shell around the points, the paper's baseline",
        mirrors: Some("marching-cubes"),
        configured: "as our marching cubes (unsigned field, the default): grid spacing and iso are our resolved values; the distance is computed within 2 grid spacings of the points (VTK's radius); the grid is dense over the points' box plus 2 cells",
        label_keys: &["cell", "iso", "radius"],
        options: options::vtk_unsigned_distance,
    },
    Peer {
        name: "vtk-signed-distance",
        library: Library::Vtk,
        method: "signed-distance",
        algorithm: "vtkPCANormalEstimation + vtkSignedDistance + vtkExtractSurface (marching cubes over the signed distance, empty cells skipped)",
        mirrors: Some("marching-cubes"),
        configured: "as our marching cubes with `--field signed`: grid spacing, the radius (our max_distance) and the normals' k (our normal_k) are our resolved values; normals flipped towards each scan's sensor",
        label_keys: &["cell", "radius", "normal_k"],
        options: options::vtk_signed_distance,
    },
    Peer {
        name: "open3d-poisson",
        library: Library::Open3d,
        method: "poisson",
        algorithm: "Open3D estimate_normals (k nearest) + create_from_point_cloud_poisson (screened Poisson, Kazhdan & Hoppe 2013), trimmed to the points",
        mirrors: None,
        configured: "no mesher of ours does this; normals from the k nearest neighbours (our greedy projection's k, 20 by default) flipped towards each scan's sensor, octree depth the smallest whose leaf is at most the voxel size; Poisson closes the surface also where there are no points, so vertices farther than our signed marching cubes' max_distance (2 voxels) from every point are removed (timed)",
        label_keys: &["depth", "normal_k", "trim"],
        options: options::open3d_poisson,
    },
];

/// The peers of one run: none unless `--peers` asked for them; then those whose library is
/// installed.
#[derive(Clone, Default)]
pub struct PeerSetup {
    /// Whether `--peers` asked for them.
    pub requested: bool,
    /// What was found.
    pub installed: discover::Installed,
    /// The peers that will run.
    pub runnable: Vec<&'static Peer>,
}

impl PeerSetup {
    /// Find the installed peers; say once, on standard error, what is missing and how to get
    /// it.
    pub fn discover() -> Self {
        let installed = discover::Installed::discover();
        let runnable: Vec<&'static Peer> = PEERS
            .iter()
            .filter(|p| installed.tool(p.library).is_some())
            .collect();
        let missing = installed.missing();
        if !missing.is_empty() {
            eprintln!(
                "note: --peers: {}; {}. Going on with {}.",
                missing.join("; "),
                discover::INSTALL_HINT,
                if runnable.is_empty() {
                    "our meshers only".to_string()
                } else {
                    runnable
                        .iter()
                        .map(|p| p.name)
                        .collect::<Vec<_>>()
                        .join(", ")
                }
            );
        }
        Self {
            requested: true,
            installed,
            runnable,
        }
    }
}

/// The peer named `name`.
pub fn find(name: &str) -> Option<&'static Peer> {
    PEERS.iter().find(|p| p.name == name)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn peers_have_unique_names_apart_from_ours_and_mirror_registered_meshers() {
        let mut seen = std::collections::BTreeSet::new();
        for p in PEERS {
            assert!(seen.insert(p.name), "duplicate peer {}", p.name);
            assert!(
                crate::registry::find(p.name).is_none(),
                "{} is also a mesher",
                p.name
            );
            if let Some(m) = p.mirrors {
                assert!(crate::registry::find(m).is_some(), "{m} is not registered");
            }
        }
    }

    #[test]
    fn options_follow_the_voxel_size() {
        let given = std::collections::BTreeMap::new();
        for p in PEERS {
            let small = (p.options)(&Scale::new(0.1, &given)).unwrap();
            let large = (p.options)(&Scale::new(0.4, &given)).unwrap();
            assert!(!small.is_empty(), "{}", p.name);
            assert_ne!(small, large, "{}: options ignore the voxel size", p.name);
        }
    }
}
