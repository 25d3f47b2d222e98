//! # mb-datasets: named datasets, fetch, and resolution to real or simulated data
//!
//! The registry of the evaluation data. `datasets/` at the workspace root holds one TOML
//! [`Manifest`] per named set (`thermogauss`, `thermolab`, `lidar-street`, `tabletop`) with its
//! provenance, format, units, scan count, default voxel sizes, a download [`manifest::Source`]
//! (archive address, optional SHA-256) and/or a [`manifest::Simulation`] recipe of `mb-sim`,
//! and the real clouds the look-alike is calibrated against ([`manifest::Calibration`]).
//!
//! - [`Registry::load`] reads the manifests; [`Registry::list`] reports each set's
//!   [`DatasetState`] (present, simulated, downloadable, simulate-on-demand) in the cache.
//! - [`fetch`] downloads (ureq), verifies the checksum when the manifest records one (else
//!   against the digest [`trust`]ed on first use, recording it the first time), unpacks
//!   `.tar.gz`, `.tar` or `.zip` inside `<cache>/.partial/` refusing entries that escape it
//!   ([`unpack`]), checks the scans read with `mb_io::read_input`, and only then renames them
//!   to `<cache>/real/NAME/`: a failed download leaves nothing behind.
//! - [`calibration`]: the `[[calibration]]` entries of the manifests — which real cloud of its
//!   sensor class each look-alike is compared with, at which mb-sim profile and voxel size — and
//!   the pair of ensembles to compare ([`calibration::load_pair`]).
//! - [`resolve`] turns a name or a path into a [`Resolved`] ensemble with its [`Provenance`]
//!   (`real` / `simulated` / `user`, seed and recipe version) for every CSV row. A registered
//!   name uses the real data when cached; otherwise the simulated look-alike is generated once
//!   into `<cache>/sim/NAME-vV-seedS[-quick]/` (reused while the recipe version and seed match; a
//!   marker file is written last), read back through the same 3DTK reader as real data, and a
//!   notice says plainly that it is simulated and how to fetch the real set. Simulated sets carry
//!   exact [`GroundTruth`].
//!
//! **How it differs from its neighbours.** `mb-io` reads files; `mb-sim` makes scans; this crate
//! knows *which* data a name means and where they live. The cache (default
//! `<workspace>/cache`, or `$MESHBENCH_CACHE`, see [`default_cache_dir`]) writes its own
//! `.gitignore` so generated data never enter git.
//!
//! **Performance** (2-core shared VM under load, release): resolving `thermogauss` the first
//! time generates and writes the 3 × 1.2 M-point simulation in ≈14 s, then reads it back through
//! `mb_io`; later runs only read. Measure with
//! `cargo test --release -p mb-datasets --test resolve -- --ignored --nocapture`.
//!
//! **Caveats.** The archive addresses of the real sets are guesses (file names on the Robotic 3D
//! Scan Repository were not verifiable from our machines) and carry no checksum yet; correct
//! them in the manifests. The quick variant of a real set is the full real set (only the voxel
//! sizes change); quick simulations are reduced and labelled `quick` in the provenance.
//!
//! ```
//! use mb_datasets::{Registry, DatasetState};
//! let dir = tempfile::tempdir().unwrap();
//! let registry = Registry::load(&mb_datasets::default_manifest_dir())
//!     .unwrap()
//!     .with_cache_dir(dir.path());
//! let list = registry.list();
//! let tg = list.iter().find(|s| s.name == "thermogauss").unwrap();
//! assert_eq!(tg.state, DatasetState::Downloadable); // empty cache, real source known
//! assert_eq!(tg.scan_count, 3);
//! let street = list.iter().find(|s| s.name == "lidar-street").unwrap();
//! assert_eq!(street.state, DatasetState::SimulateOnDemand);
//! ```

pub mod calibration;
pub mod fetch;
pub mod manifest;
pub mod registry;
pub mod resolve;
pub mod trust;
pub mod unpack;

use std::path::PathBuf;

pub use fetch::{fetch, fetch_with};
pub use manifest::{ArchiveKind, Calibration, Manifest, ReadSettings, Simulation, Source};
pub use registry::{
    default_cache_dir, default_manifest_dir, DatasetState, DatasetStatus, Registry,
};
pub use resolve::{
    resolve, resolve_with, simulate_into_cache, GroundTruth, Provenance, ProvenanceKind, Resolved,
    SimulatedSet,
};

/// Errors of the registry, fetch and resolution.
#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    /// A file-system operation failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A manifest is malformed.
    #[error("manifest {}: {message}", path.display())]
    Manifest {
        /// The manifest file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// Neither a registered name nor an existing path.
    #[error("`{name}` is neither a registered dataset ({known}) nor an existing file or folder")]
    UnknownDataset {
        /// What was asked for.
        name: String,
        /// Registered names.
        known: String,
    },
    /// `fetch` of a dataset without a download source.
    #[error("dataset `{name}` has no download source (it is simulation-only); evaluate it to generate it")]
    NoSource {
        /// Dataset name.
        name: String,
    },
    /// Neither real data in the cache nor a simulation recipe.
    #[error("dataset `{name}` is not in the cache and has no simulation recipe; run `just fetch {name}`")]
    NotAvailable {
        /// Dataset name.
        name: String,
    },
    /// The HTTP request failed.
    #[error("download of {url} failed: {message} (check the network, or correct source.url in the manifest)")]
    Download {
        /// Address.
        url: String,
        /// Cause.
        message: String,
    },
    /// The connection ended before the announced length.
    #[error(
        "download of {url} ended after {got} of {expected} bytes; nothing was kept, try again"
    )]
    Truncated {
        /// Address.
        url: String,
        /// Bytes received.
        got: u64,
        /// Bytes announced.
        expected: u64,
    },
    /// Every address of a source failed.
    #[error("could not download `{name}` from any address:\n{errors}")]
    AllSourcesFailed {
        /// Dataset name.
        name: String,
        /// One line per address.
        errors: String,
    },
    /// The archive's SHA-256 differs from the manifest's.
    #[error("checksum mismatch for {url}: expected sha256 {expected}, got {actual}; nothing was kept (a corrupt download, or the manifest's sha256 is outdated)")]
    ChecksumMismatch {
        /// Address.
        url: String,
        /// Recorded digest.
        expected: String,
        /// Digest of the download.
        actual: String,
    },
    /// The archive's SHA-256 differs from the one recorded when the first download of a
    /// dataset without a manifest checksum was trusted on first use ([`trust`]).
    #[error("checksum mismatch for {url}: expected sha256 {expected}, the digest trusted on first use (recorded in {}), got {actual}; nothing was kept. The upstream archive changed or was tampered with: check it, then delete {} to trust the new one (or record a sha256 in the manifest)", record.display(), record.display())]
    TrustedChecksumMismatch {
        /// Address.
        url: String,
        /// Digest recorded on first use.
        expected: String,
        /// Digest of the download.
        actual: String,
        /// The record file.
        record: PathBuf,
    },
    /// The archive could not be unpacked.
    #[error("cannot unpack {}: {message}", path.display())]
    Archive {
        /// The archive.
        path: PathBuf,
        /// Cause.
        message: String,
    },
    /// The unpacked archive holds no `scanNNN.3d` files.
    #[error("{} holds no scanNNN.3d files (searched 4 levels deep); is source.url the right archive?", path.display())]
    ArchiveLayout {
        /// The unpacked folder.
        path: PathBuf,
    },
    /// Reading the scans failed.
    #[error("cannot read the scans in {}: {source}", path.display())]
    Read {
        /// The folder or file.
        path: PathBuf,
        /// The reader's error.
        source: Box<mb_io::IoError>,
    },
    /// A cache file is corrupt.
    #[error("{}: {message}", path.display())]
    Cache {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The simulator failed.
    #[error(transparent)]
    Simulation(mb_sim::SimError),
}
