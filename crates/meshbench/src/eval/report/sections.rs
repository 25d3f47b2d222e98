//! The report's sections, each for the rows of one dataset; `h` is the heading level (`##` in
//! a dataset's report, `###` under a cloud in the real-data suite's).

use std::fmt::Write as _;

use super::format::{capitalised, f, find, machine, mm, ratio};
use crate::eval::context::EvalContext;
use crate::eval::csv::Row;
use crate::eval::experiments::{ablation, Experiment};
use crate::eval::renders::Renders;
use crate::peers::label;

/// The machine, the threads and the repeats of the run (two list lines).
pub fn machine_and_threads(md: &mut String, ctx: &EvalContext) {
    let _ = writeln!(md, "- {}", machine());
    let _ = writeln!(
        md,
        "- {} threads for the main runs (plus one-thread runs), median of {} repeats",
        ctx.threads, ctx.repeats
    );
}

/// Every main-sweep row: time, counts, compression, error both ways, coverage, memory.
pub fn results(md: &mut String, h: &str, rows: &[Row]) {
    let _ = writeln!(md, "\n{h} Results per method and voxel size\n");
    let _ = writeln!(
        md,
        "| method | s (m) | time (s) | vertices | triangles | compression | p2s mean (mm) | p2s p95 (mm) | reverse mean (mm) | coverage | peak MB | status |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    for r in rows.iter().filter(|r| r.experiment == "main") {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            label::inline(&r.method, &r.params),
            r.voxel_size,
            f(r.time_s, 3),
            r.vertices
                .map(|v| v.to_string())
                .unwrap_or_else(|| "–".into()),
            r.triangles
                .map(|v| v.to_string())
                .unwrap_or_else(|| "–".into()),
            f(r.compression_bytes, 1),
            mm(r.p2s_mean),
            mm(r.p2s_p95),
            mm(r.s2p_mean),
            f(r.coverage, 3),
            f(r.peak_mem_bytes.map(|b| b as f64 / 1e6), 0),
            if r.status == "ok" {
                "ok".to_string()
            } else {
                format!("failed: {}", r.error)
            }
        );
    }
}

/// Voxel planes' compact map file: the main sweep's (default quantisation) and the
/// rate-distortion sweep's, each with its size, codec times and decoded error.
pub fn compact_file(md: &mut String, h: &str, rows: &[Row]) {
    let encoded: Vec<&Row> = rows
        .iter()
        .filter(|r| r.status == "ok" && r.compact_bytes.is_some())
        .filter(|r| {
            r.experiment == Experiment::Main.name()
                || r.experiment == Experiment::RateDistortion.name()
        })
        .collect();
    if encoded.is_empty() {
        return;
    }
    let _ = writeln!(md, "\n{h} Compact map file (`.vpz`)\n");
    let _ = writeln!(
        md,
        "The map each voxel-planes row meshed, quantised and coded (`compact_params`: rate \
         control's tolerance, the normal, offset and rectangle bits written, zstd level), then decoded and its mesh scored by the same \
         point-to-surface code; rate-distortion rows sweep the bits at the reference size. \
         Encode: quantise the solved planes and code them; decode: read the bytes back into \
         planes (the solve and the cut that draws them are the mesh step's; one run each).\n"
    );
    let _ = writeln!(
        md,
        "| experiment | s (m) | bits (normal / offset / rect) | voxels | points / voxel | bytes | bytes / voxel | input bytes / file bytes | encode (ms) | decode (ms) | decoded p2s mean (mm) | / full mesh |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    for r in encoded {
        let bits = serde_json::from_str::<serde_json::Value>(&r.compact_params)
            .ok()
            .map(|v| {
                let b = |k: &str| v.get(k).map_or_else(|| "?".into(), |x| x.to_string());
                format!(
                    "{} / {} / {}",
                    b("normal_bits"),
                    b("offset_bits"),
                    b("rect_bits")
                )
            })
            .unwrap_or_else(|| "–".into());
        let _ = writeln!(
            md,
            "| {} | {} | {bits} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.experiment,
            r.voxel_size,
            r.compact_voxels
                .map_or_else(|| "–".into(), |v| v.to_string()),
            f(r.points_per_voxel, 1),
            r.compact_bytes
                .map_or_else(|| "–".into(), |v| v.to_string()),
            f(r.compact_bytes_per_voxel, 2),
            f(r.compact_compression_bytes, 1),
            f(r.compact_encode_ms, 1),
            f(r.compact_decode_ms, 1),
            mm(r.compact_p2s_mean),
            f(r.compact_p2s_ratio, 4)
        );
    }
}

/// Accuracy, completeness and F-score against the exact surface (simulated data only).
pub fn ground_truth(md: &mut String, h: &str, rows: &[Row]) {
    if rows.iter().any(|r| r.gt_fscore.is_some()) {
        let _ = writeln!(
            md,
            "\n{h} Against the exact ground truth (simulated data)\n"
        );
        let _ = writeln!(
            md,
            "| method | s (m) | accuracy (mm) | completeness (mm) | Chamfer-L1 (mm) | precision | recall | F-score (τ = s) |"
        );
        let _ = writeln!(md, "|---|---|---|---|---|---|---|---|");
        for r in rows
            .iter()
            .filter(|r| r.experiment == "main" && r.gt_fscore.is_some())
        {
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                label::inline(&r.method, &r.params),
                r.voxel_size,
                mm(r.gt_accuracy_mean),
                mm(r.gt_completeness_mean),
                mm(r.gt_chamfer_l1),
                f(r.gt_precision, 3),
                f(r.gt_recall, 3),
                f(r.gt_fscore, 3)
            );
        }
    }
}

/// The published protocol's figures (simulated data only), beside ours.
pub fn published_protocol(md: &mut String, h: &str, rows: &[Row]) {
    let scored: Vec<&Row> = rows
        .iter()
        .filter(|r| r.experiment == "main" && r.proto_fscore.is_some())
        .collect();
    if scored.is_empty() {
        return;
    }
    let p = crate::eval::scoring::protocol_params(0);
    let _ = writeln!(
        md,
        "\n{h} The published protocol ({} settings of SHINE-Mapping / PIN-SLAM `eval_mesh`)\n",
        p.name
    );
    let _ = writeln!(
        md,
        "Mesh cropped to the ground truth's box, {} area-uniform samples, both sets down-sampled \
         to {} m, accuracy distances of {} m and more dropped, completeness clamped at {} m, \
         precision / recall at τ = {} m: the figures papers on LiDAR mapping print, to put \
         beside them (the table above is ours, at τ = s).\n",
        p.mesh_samples,
        p.downsample_m,
        p.truncation_accuracy_m,
        p.truncation_completeness_m,
        p.threshold_m
    );
    let _ = writeln!(
        md,
        "| method | s (m) | accuracy (mm) | completeness (mm) | Chamfer-L1 (mm) | Chamfer-L2 (mm) | precision | recall | F-score |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|");
    for r in scored {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            label::inline(&r.method, &r.params),
            r.voxel_size,
            mm(r.proto_accuracy_mean),
            mm(r.proto_completeness_mean),
            mm(r.proto_chamfer_l1),
            mm(r.proto_chamfer_l2),
            f(r.proto_precision, 3),
            f(r.proto_recall, 3),
            f(r.proto_fscore, 3)
        );
    }
}

/// One thread against the run's threads at the reference size.
pub fn single_thread(md: &mut String, h: &str, ctx: &EvalContext, rows: &[Row]) {
    let single: Vec<&Row> = rows
        .iter()
        .filter(|r| r.experiment == "single-thread")
        .collect();
    if !single.is_empty() {
        let _ = writeln!(
            md,
            "\n{h} One thread vs {} threads (s = {} m)\n",
            ctx.threads, ctx.reference_size
        );
        let _ = writeln!(
            md,
            "| method | 1 thread (s) | {} threads (s) | speed-up |",
            ctx.threads
        );
        let _ = writeln!(md, "|---|---|---|---|");
        for r in single {
            let multi = find(rows, "main", &r.method, ctx.reference_size).and_then(|m| m.time_s);
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} |",
                r.method,
                f(r.time_s, 3),
                f(multi, 3),
                f(ratio(r.time_s, multi), 2)
            );
        }
    }
}

/// One table per declared ablation: time, size, both directions of the error against the
/// points and, on sets with a ground truth, both directions against the truth.
pub fn ablations(md: &mut String, h: &str, ctx: &EvalContext, rows: &[Row]) {
    for group in ablation::groups(rows) {
        let _ = writeln!(
            md,
            "\n{h} {} {} ablation (s = {} m)\n",
            capitalised(group.method),
            group.title(),
            ctx.reference_size
        );
        let truth = group.rows.iter().any(|r| r.gt_precision.is_some());
        let mut head = format!(
            "| {} | parameters | time (s) | triangles | p2s mean (mm) | reverse mean (mm) | reverse p95 (mm) | coverage |",
            group.param
        );
        if truth {
            head.push_str(" accuracy (mm) | precision | recall | F-score | protocol F-score |");
        }
        let cols = head.matches('|').count() - 1;
        let _ = writeln!(md, "{head}\n|{}", "---|".repeat(cols));
        for r in &group.rows {
            let mut line = format!(
                "| {} | `{}` | {} | {} | {} | {} | {} | {} |",
                r.variant.map_or_else(String::new, |v| group.label(v.value)),
                r.params,
                f(r.time_s, 3),
                r.triangles
                    .map(|v| v.to_string())
                    .unwrap_or_else(|| "–".into()),
                mm(r.p2s_mean),
                mm(r.s2p_mean),
                mm(r.s2p_p95),
                f(r.coverage, 3)
            );
            if truth {
                line.push_str(&format!(
                    " {} | {} | {} | {} | {} |",
                    mm(r.gt_accuracy_mean),
                    f(r.gt_precision, 3),
                    f(r.gt_recall, 3),
                    f(r.gt_fscore, 3),
                    f(r.proto_fscore, 3)
                ));
            }
            let _ = writeln!(md, "{line}");
        }
    }
}

/// Latency per scan and whether the final incremental mesh equals the batch mesh.
pub fn incremental(md: &mut String, h: &str, ctx: &EvalContext, rows: &[Row]) {
    let inc: Vec<&Row> = rows
        .iter()
        .filter(|r| r.experiment == "incremental")
        .collect();
    if !inc.is_empty() {
        let _ = writeln!(
            md,
            "\n{h} Incremental updates (s = {} m)\n",
            ctx.reference_size
        );
        let _ = writeln!(md, "| method | scans | median latency per scan (ms) | max (ms) | final mesh equals batch |");
        let _ = writeln!(md, "|---|---|---|---|---|");
        let mut names: Vec<&str> = inc.iter().map(|r| r.method.as_str()).collect();
        names.dedup();
        for m in names {
            let mut lat: Vec<f64> = inc
                .iter()
                .filter(|r| r.method == m)
                .filter_map(|r| r.update_s)
                .collect();
            lat.sort_by(f64::total_cmp);
            let eq = inc
                .iter()
                .filter(|r| r.method == m)
                .find_map(|r| r.incremental_equals_batch)
                .map(|b| if b { "yes" } else { "NO" })
                .unwrap_or("–");
            let _ = writeln!(
                md,
                "| {m} | {} | {} | {} | {eq} |",
                lat.len(),
                f(lat.get(lat.len() / 2).map(|t| t * 1000.0), 1),
                f(lat.last().map(|t| t * 1000.0), 1)
            );
        }
    }
}

/// The renders, side by side first.
pub fn pictures(md: &mut String, h: &str, renders: &Renders) {
    if !renders.images.is_empty() {
        let _ = writeln!(md, "\n{h} Pictures\n");
        for (caption, path) in &renders.images {
            let _ = writeln!(md, "**{caption}**\n\n![{caption}]({path})\n");
        }
    }
}
