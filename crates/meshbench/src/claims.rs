//! The paper's claims, as data beside the registry: which method is held against which, on
//! what quantity, and the factor the paper reports. `meshbench eval` measures each claim in
//! every run and its report puts the measured factor under the paper's; the harness itself
//! names no mesher.
//!
//! Ryde, Dhiman & Platt (IROS 2013) report voxel planes about 3× faster than marching cubes
//! over a distance field, with about 10× lower point-to-surface error, and about 300× the
//! compression of greedy projection triangulation. The compression claim is measured twice:
//! mesh against mesh, and voxel planes' own representation (its compact map file) against
//! greedy projection's binary PLY. With `--peers`, each claim is also measured against the
//! libraries' implementations of its baseline.

/// What a claim compares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Median wall time of the mesh step (lower is better).
    Time,
    /// Mean point-to-surface distance (lower is better).
    Error,
    /// Input bytes over output bytes, both meshes counted as 12 bytes a vertex and 12 a
    /// triangle (higher is better).
    Compression,
    /// Bytes of the stored result: the subject's compact map file (`compact_bytes`) against
    /// the baseline's binary PLY (`ply_bytes`) (lower is better).
    StoredBytes,
}

impl Quantity {
    /// The word the report uses.
    pub fn word(self) -> &'static str {
        match self {
            Quantity::Time => "time",
            Quantity::Error => "error",
            Quantity::Compression => "compression",
            Quantity::StoredBytes => "bytes",
        }
    }

    /// What the report calls the quantity of the subject's (`subject`) or the baseline's row.
    pub fn word_of(self, subject: bool) -> &'static str {
        match (self, subject) {
            (Quantity::Compression, _) => "mesh compression",
            (Quantity::StoredBytes, true) => "compact file bytes",
            (Quantity::StoredBytes, false) => "PLY bytes",
            _ => self.word(),
        }
    }

    /// Whether a larger value is the better one.
    pub fn higher_is_better(self) -> bool {
        matches!(self, Quantity::Compression)
    }
}

/// One claim: `subject` is `paper_factor` times better than `baseline` on `quantity`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Claim {
    /// The method the claim is about (a registered mesher name).
    pub subject: &'static str,
    /// The method it is held against (a registered mesher name).
    pub baseline: &'static str,
    /// The quantity compared.
    pub quantity: Quantity,
    /// The factor as the paper states it, for the report (`≈ 3×`).
    pub paper_factor: &'static str,
    /// Also measure the claim on one thread at the reference voxel size.
    pub one_thread: bool,
    /// Peers ([`crate::peers::PEERS`]) that implement the baseline in other libraries: with
    /// `--peers`, the claim is also measured against each of them.
    pub peer_baselines: &'static [&'static str],
}

/// The short and long name of a method in the claim tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MethodLabel {
    /// The registered name.
    pub method: &'static str,
    /// The abbreviation in column headers.
    pub short: &'static str,
    /// What the abbreviation stands for (the legend under the table).
    pub long: &'static str,
}

/// The paper's claims, in the order the report lists them.
pub static CLAIMS: &[Claim] = &[
    Claim {
        subject: "voxel-planes",
        baseline: "marching-cubes",
        quantity: Quantity::Time,
        paper_factor: "≈ 3×",
        one_thread: true,
        peer_baselines: &[
            "vtk-unsigned-distance",
            "vtk-signed-distance",
            "pcl-marching-cubes-hoppe",
        ],
    },
    Claim {
        subject: "voxel-planes",
        baseline: "marching-cubes",
        quantity: Quantity::Error,
        paper_factor: "≈ 10×",
        one_thread: false,
        peer_baselines: &[
            "vtk-unsigned-distance",
            "vtk-signed-distance",
            "pcl-marching-cubes-hoppe",
        ],
    },
    Claim {
        subject: "voxel-planes",
        baseline: "greedy-projection",
        quantity: Quantity::Compression,
        paper_factor: "≈ 300×",
        one_thread: false,
        peer_baselines: &["pcl-greedy-projection"],
    },
    Claim {
        subject: "voxel-planes",
        baseline: "greedy-projection",
        quantity: Quantity::StoredBytes,
        paper_factor: "≈ 300×",
        one_thread: false,
        peer_baselines: &["pcl-greedy-projection"],
    },
];

/// How many claims the paper makes: [`CLAIMS`] measures one of them twice (the same subject,
/// baseline and factor on another quantity).
pub fn paper_claim_count() -> usize {
    let mut seen: Vec<(&str, &str, &str)> = Vec::new();
    for c in CLAIMS {
        let k = (c.subject, c.baseline, c.paper_factor);
        if !seen.contains(&k) {
            seen.push(k);
        }
    }
    seen.len()
}

/// Labels of the methods the claims name.
pub static LABELS: &[MethodLabel] = &[
    MethodLabel {
        method: "voxel-planes",
        short: "VP",
        long: "voxel planes",
    },
    MethodLabel {
        method: "marching-cubes",
        short: "MC",
        long: "marching cubes (the parameters in the CSV say which field)",
    },
    MethodLabel {
        method: "greedy-projection",
        short: "GP",
        long: "greedy projection",
    },
    MethodLabel {
        method: "vtk-unsigned-distance",
        short: "VTK-UD",
        long: "VTK's unsigned distance + marching cubes",
    },
    MethodLabel {
        method: "vtk-signed-distance",
        short: "VTK-SD",
        long: "VTK's signed distance + marching cubes",
    },
    MethodLabel {
        method: "pcl-marching-cubes-hoppe",
        short: "PCL-MC",
        long: "PCL's marching cubes (Hoppe)",
    },
    MethodLabel {
        method: "pcl-greedy-projection",
        short: "PCL-GP",
        long: "PCL's greedy projection",
    },
];

/// The label of `method`, if it has one.
pub fn label(method: &str) -> Option<&'static MethodLabel> {
    LABELS.iter().find(|l| l.method == method)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_makes_three_claims_and_compression_is_measured_twice() {
        assert_eq!(paper_claim_count(), 3);
        let compression: Vec<Quantity> = CLAIMS
            .iter()
            .filter(|c| c.baseline == "greedy-projection")
            .map(|c| c.quantity)
            .collect();
        assert_eq!(compression, [Quantity::Compression, Quantity::StoredBytes]);
    }

    #[test]
    fn every_claim_names_registered_methods_with_labels() {
        for c in CLAIMS {
            for m in [c.subject, c.baseline] {
                assert!(crate::registry::find(m).is_some(), "{m} is not registered");
                assert!(label(m).is_some(), "{m} has no label");
            }
            for p in c.peer_baselines {
                assert!(crate::peers::find(p).is_some(), "{p} is not a peer");
                assert!(label(p).is_some(), "{p} has no label");
            }
        }
    }
}
