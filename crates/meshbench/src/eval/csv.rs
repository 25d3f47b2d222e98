//! The `results.csv` schema: one row per measurement, every parameter and provenance field
//! included. The column order is part of the interface (documented in the README and checked by
//! a test); add columns only at the end.

use serde::Serialize;

/// One measurement. Empty cells are measurements that do not apply to the row's experiment.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Row {
    /// `main`, `single-thread`, `ablation`, `scaling`, `incremental`, `rate-distortion`.
    pub experiment: String,
    /// Dataset name (or the input path's stem).
    pub dataset: String,
    /// `real`, `simulated` or `user`.
    pub provenance: String,
    /// Where the data came from: archive URL, simulator recipe, or path.
    pub source: String,
    /// Simulator seed.
    pub seed: Option<u64>,
    /// Simulator recipe version.
    pub recipe_version: Option<u32>,
    /// Points given to the mesher.
    pub input_points: usize,
    /// Scans given to the mesher.
    pub input_scans: usize,
    /// Mesher name.
    pub method: String,
    /// Voxel size / grid spacing in metres.
    pub voxel_size: f64,
    /// The mesher's resolved parameters, JSON.
    pub params: String,
    /// Worker threads.
    pub threads: usize,
    /// Timed repeats.
    pub repeats: usize,
    /// `ok` or `failed`.
    pub status: String,
    /// The error message of a failed run.
    pub error: String,
    /// Median wall time of `mesh` over the repeats, seconds.
    pub time_s: Option<f64>,
    /// Fastest repeat, seconds.
    pub time_min_s: Option<f64>,
    /// Slowest repeat, seconds.
    pub time_max_s: Option<f64>,
    /// Median per-phase times, `name:seconds;...`.
    pub phases: String,
    /// Peak heap bytes during `mesh` above what was in use before it.
    pub peak_mem_bytes: Option<usize>,
    /// Output vertices.
    pub vertices: Option<usize>,
    /// Output triangles.
    pub triangles: Option<usize>,
    /// Size of the binary PLY written.
    pub ply_bytes: Option<u64>,
    /// Input bytes, points × 12 (float32 xyz).
    pub input_bytes: Option<u64>,
    /// Output bytes, vertices × 12 + triangles × 12.
    pub output_bytes: Option<u64>,
    /// input_bytes / output_bytes.
    pub compression_bytes: Option<f64>,
    /// Input points per output vertex.
    pub points_per_vertex: Option<f64>,
    /// Input points per output triangle.
    pub points_per_triangle: Option<f64>,
    /// Point-to-surface distance, mean (m).
    pub p2s_mean: Option<f64>,
    /// Point-to-surface, RMS (m).
    pub p2s_rms: Option<f64>,
    /// Point-to-surface, median (m).
    pub p2s_median: Option<f64>,
    /// Point-to-surface, 95th percentile (m).
    pub p2s_p95: Option<f64>,
    /// Point-to-surface, max (m).
    pub p2s_max: Option<f64>,
    /// Points evaluated for p2s (a seeded sample when the input is larger).
    pub p2s_points: Option<usize>,
    /// Fraction of points within voxel_size / 2 of the mesh.
    pub coverage: Option<f64>,
    /// Mesh-to-points (area-uniform samples to the nearest input point), mean (m).
    pub s2p_mean: Option<f64>,
    /// Mesh-to-points, RMS (m).
    pub s2p_rms: Option<f64>,
    /// Mesh-to-points, median (m).
    pub s2p_median: Option<f64>,
    /// Mesh-to-points, 95th percentile (m).
    pub s2p_p95: Option<f64>,
    /// Mesh-to-points, max (m).
    pub s2p_max: Option<f64>,
    /// Ground-truth threshold τ (m).
    pub gt_tau: Option<f64>,
    /// Accuracy: mean distance of mesh samples to the true surface (m).
    pub gt_accuracy_mean: Option<f64>,
    /// Completeness: mean distance of true-surface samples to the mesh (m).
    pub gt_completeness_mean: Option<f64>,
    /// Chamfer-L1: mean of accuracy and completeness (m).
    pub gt_chamfer_l1: Option<f64>,
    /// Precision at τ.
    pub gt_precision: Option<f64>,
    /// Recall at τ.
    pub gt_recall: Option<f64>,
    /// F-score at τ.
    pub gt_fscore: Option<f64>,
    /// Scaling: fraction of the points kept.
    pub subsample_fraction: Option<f64>,
    /// Incremental: index of the scan just inserted (0-based).
    pub scan_index: Option<usize>,
    /// Incremental: insert + update latency of this scan, seconds.
    pub update_s: Option<f64>,
    /// Incremental: cells recomputed by this update.
    pub update_recomputed: Option<usize>,
    /// Incremental (last scan): the incremental mesh equals the batch mesh.
    pub incremental_equals_batch: Option<bool>,
    /// Mesh file, relative to the results folder.
    pub mesh_path: String,
    /// `meshbench` (our meshers) or `peer` (PCL, VTK, Open3D through `--peers`).
    pub implementation: String,
    /// The library and version that made the mesh (`meshbench 0.1.0`, `PCL 1.13.0`, ...).
    pub library: String,
    /// Simulated data: the published mesh-evaluation protocol scored (SHINE-Mapping / PIN-SLAM
    /// `eval_mesh`), by the name of its settings (`newer-college`).
    pub proto_name: Option<&'static str>,
    /// Protocol: accuracy, mean over mesh samples within the accuracy truncation (m).
    pub proto_accuracy_mean: Option<f64>,
    /// Protocol: completeness, mean of the clamped reference-to-mesh distances (m).
    pub proto_completeness_mean: Option<f64>,
    /// Protocol: Chamfer-L1 (m).
    pub proto_chamfer_l1: Option<f64>,
    /// Protocol: Chamfer-L2 (m).
    pub proto_chamfer_l2: Option<f64>,
    /// Protocol: precision at its τ.
    pub proto_precision: Option<f64>,
    /// Protocol: recall at its τ.
    pub proto_recall: Option<f64>,
    /// Protocol: F-score at its τ.
    pub proto_fscore: Option<f64>,
    /// Compact map file (voxel planes' `.vpz`, main sweep and rate-distortion rows): its
    /// quantisation and coding, JSON (`rate_tolerance`, and the `normal_bits`, `offset_bits`,
    /// `rect_bits` written, `zstd_level`).
    pub compact_params: String,
    /// Compact file: voxels it holds (every occupied voxel with a polygon).
    pub compact_voxels: Option<usize>,
    /// Compact file: bytes (header, payload and checksum).
    pub compact_bytes: Option<u64>,
    /// Compact file: bytes per voxel it holds.
    pub compact_bytes_per_voxel: Option<f64>,
    /// Compact file: input points per voxel it holds.
    pub points_per_voxel: Option<f64>,
    /// Compact file: quantising the map's planes and coding them, milliseconds (one run).
    pub compact_encode_ms: Option<f64>,
    /// Compact file: reading the bytes and cutting the decoded planes into the mesh,
    /// milliseconds (one run).
    pub compact_decode_ms: Option<f64>,
    /// Compact file: point-to-surface mean of the decoded mesh (m), over the same sample as
    /// `p2s_mean`.
    pub compact_p2s_mean: Option<f64>,
    /// Compact file: `compact_p2s_mean` over the full-precision mesh's `p2s_mean`.
    pub compact_p2s_ratio: Option<f64>,
    /// Compact file: `input_bytes` over `compact_bytes` (the compression over the input
    /// points, as `compression_bytes` is the mesh file's).
    pub compact_compression_bytes: Option<f64>,
    /// Ablation: the parameter this row varies and its value (the value is also in `params`).
    #[serde(skip)]
    pub variant: Option<Variant>,
}

/// The parameter an ablation row varies, and its value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Variant {
    /// The parameter varied.
    pub param: &'static str,
    /// Its value in this row.
    pub value: &'static str,
    /// The other parameters the ablation sets ([`mb_core::Ablation::with`]).
    pub with: &'static [(&'static str, &'static str)],
}

/// The header the writer produces (kept in sync with [`Row`] by a test).
pub const HEADER: &str = "experiment,dataset,provenance,source,seed,recipe_version,input_points,input_scans,method,voxel_size,params,threads,repeats,status,error,time_s,time_min_s,time_max_s,phases,peak_mem_bytes,vertices,triangles,ply_bytes,input_bytes,output_bytes,compression_bytes,points_per_vertex,points_per_triangle,p2s_mean,p2s_rms,p2s_median,p2s_p95,p2s_max,p2s_points,coverage,s2p_mean,s2p_rms,s2p_median,s2p_p95,s2p_max,gt_tau,gt_accuracy_mean,gt_completeness_mean,gt_chamfer_l1,gt_precision,gt_recall,gt_fscore,subsample_fraction,scan_index,update_s,update_recomputed,incremental_equals_batch,mesh_path,implementation,library,proto_name,proto_accuracy_mean,proto_completeness_mean,proto_chamfer_l1,proto_chamfer_l2,proto_precision,proto_recall,proto_fscore,compact_params,compact_voxels,compact_bytes,compact_bytes_per_voxel,points_per_voxel,compact_encode_ms,compact_decode_ms,compact_p2s_mean,compact_p2s_ratio,compact_compression_bytes";

/// The columns of the first published schema: later columns are only ever appended after them.
#[cfg(test)]
const FIRST_COLUMNS: &str = "experiment,dataset,provenance,source,seed,recipe_version,input_points,input_scans,method,voxel_size,params,threads,repeats,status,error,time_s,time_min_s,time_max_s,phases,peak_mem_bytes,vertices,triangles,ply_bytes,input_bytes,output_bytes,compression_bytes,points_per_vertex,points_per_triangle,p2s_mean,p2s_rms,p2s_median,p2s_p95,p2s_max,p2s_points,coverage,s2p_mean,s2p_rms,s2p_median,s2p_p95,s2p_max,gt_tau,gt_accuracy_mean,gt_completeness_mean,gt_chamfer_l1,gt_precision,gt_recall,gt_fscore,subsample_fraction,scan_index,update_s,update_recomputed,incremental_equals_batch,mesh_path";

/// Serialise rows to CSV text (header first).
pub fn to_csv(rows: &[Row]) -> anyhow::Result<Vec<u8>> {
    let mut w = ::csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    w.write_record(HEADER.split(','))?;
    for r in rows {
        w.serialize(r)?;
    }
    w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_matches_row_fields() {
        // serde's field order is the struct's; a header written by the csv crate from a Row
        // must equal the documented constant.
        let mut w = ::csv::Writer::from_writer(Vec::new());
        w.serialize(Row::default()).unwrap();
        let text = String::from_utf8(w.into_inner().unwrap()).unwrap();
        assert_eq!(text.lines().next().unwrap(), HEADER);
        let out = String::from_utf8(to_csv(&[Row::default()]).unwrap()).unwrap();
        assert_eq!(out.lines().next().unwrap(), HEADER);
        assert_eq!(out.lines().count(), 2);
    }

    #[test]
    fn columns_are_only_appended() {
        assert!(HEADER.starts_with(&format!("{FIRST_COLUMNS},")), "{HEADER}");
    }

    #[test]
    fn the_readme_documents_every_column_in_order() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md");
        let readme = std::fs::read_to_string(path).unwrap();
        let start = readme.find("### `results.csv` schema").unwrap();
        let section = &readme[start..];
        let section = &section[..section[4..].find("\n#").map_or(section.len(), |e| e + 4)];
        // Column names are the backticked snake_case words of the section, in order.
        let documented: Vec<&str> = section
            .split('`')
            .skip(1)
            .step_by(2)
            .filter(|w| HEADER.split(',').any(|c| c == *w))
            .collect();
        let mut first_mentions: Vec<&str> = Vec::new();
        for w in documented {
            if !first_mentions.contains(&w) {
                first_mentions.push(w);
            }
        }
        assert_eq!(first_mentions.join(","), HEADER);
    }
}
