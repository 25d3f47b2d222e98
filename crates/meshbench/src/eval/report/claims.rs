//! The report's claim tables: each claim of [`crate::claims::CLAIMS`] measured at every voxel
//! size of the sweep (or, in the real-data suite, on every cloud at its cell), under the
//! paper's factor.

use std::fmt::Write as _;

use super::format::{f, find, ratio};
use crate::claims::{self, Claim, Quantity, CLAIMS};
use crate::eval::context::EvalContext;
use crate::eval::csv::Row;
use crate::eval::experiments::Experiment;

/// The value a claim compares in `row`, the subject's (`subject`) or the baseline's.
fn value(quantity: Quantity, row: &Row, subject: bool) -> Option<f64> {
    match quantity {
        Quantity::Time => row.time_s,
        Quantity::Error => row.p2s_mean,
        Quantity::Compression => row.compression_bytes,
        Quantity::StoredBytes if subject => row.compact_bytes.map(|b| b as f64),
        Quantity::StoredBytes => row.ply_bytes.map(|b| b as f64),
    }
}

/// The abbreviation of `method` (its name when it has none).
fn short(method: &str) -> &str {
    claims::label(method).map_or(method, |l| l.short)
}

/// One column of the table: a claim against its baseline or one of the baseline's peers, on
/// the run's threads or on one thread.
struct Column<'a> {
    claim: &'a Claim,
    baseline: &'a str,
    one_thread: bool,
}

impl Column<'_> {
    fn header(&self, threads: usize) -> String {
        let q = self.claim.quantity;
        let subject = (self.claim.subject, q.word_of(true));
        let baseline = (self.baseline, q.word_of(false));
        let (top, bottom) = if q.higher_is_better() {
            (subject, baseline)
        } else {
            (baseline, subject)
        };
        let mut h = format!(
            "{} {} / {} {}",
            short(top.0),
            top.1,
            short(bottom.0),
            bottom.1
        );
        if q == Quantity::Time {
            let t = if self.one_thread { 1 } else { threads };
            let _ = write!(h, " ({t} thr)");
        }
        h
    }

    /// The measured factor at voxel size `s` (one-thread columns: at the reference size only).
    fn factor(&self, ctx: &EvalContext, rows: &[Row], s: f64) -> Option<f64> {
        let q = self.claim.quantity;
        let of = |method: &str, subject: bool| -> Option<f64> {
            let row = if self.one_thread {
                if !ctx.is_reference(s) {
                    return None;
                }
                rows.iter().find(|r| {
                    r.experiment == Experiment::SingleThread.name()
                        && r.method == method
                        && r.status == "ok"
                })
            } else {
                find(rows, Experiment::Main.name(), method, s)
            };
            row.and_then(|r| value(q, r, subject))
        };
        let (subject, baseline) = (of(self.claim.subject, true), of(self.baseline, false));
        if q.higher_is_better() {
            ratio(subject, baseline)
        } else {
            ratio(baseline, subject)
        }
    }
}

/// A count as a word, for the section title.
pub fn count_word(n: usize) -> String {
    const WORDS: [&str; 11] = [
        "no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
    ];
    WORDS
        .get(n)
        .map_or_else(|| n.to_string(), |w| (*w).to_string())
}

/// Where one line of the claim table is measured: a label, the dataset's context and rows, and
/// the voxel size.
pub struct At<'a> {
    /// The line's label (`0.2 m`, or a cloud's name and cell).
    pub label: String,
    /// The dataset's context.
    pub ctx: &'a EvalContext,
    /// The dataset's rows.
    pub rows: &'a [Row],
    /// The voxel size.
    pub s: f64,
}

/// The claims against our baselines (one column each, the one-thread column where the claim
/// asks for it) and, among the peers measured in `rows`, against their implementations of the
/// baselines.
fn columns(rows: &[Row]) -> (Vec<Column<'static>>, Vec<Column<'static>>) {
    let measured = |method: &str| {
        rows.iter()
            .any(|r| r.experiment == Experiment::Main.name() && r.method == method)
    };
    let mut ours: Vec<Column<'static>> = Vec::new();
    let mut peers: Vec<Column<'static>> = Vec::new();
    for claim in CLAIMS {
        let column = |baseline, one_thread| Column {
            claim,
            baseline,
            one_thread,
        };
        ours.push(column(claim.baseline, false));
        if claim.one_thread {
            ours.push(column(claim.baseline, true));
        }
        for peer in claim.peer_baselines.iter().filter(|p| measured(p)) {
            peers.push(column(peer, false));
        }
    }
    (ours, peers)
}

/// Append the claim section to `md` for one dataset: a line per voxel size of the sweep.
pub fn write(md: &mut String, ctx: &EvalContext, rows: &[Row]) {
    let lines: Vec<At<'_>> = ctx
        .voxel_sizes
        .iter()
        .map(|&s| At {
            label: format!("{s} m"),
            ctx,
            rows,
            s,
        })
        .collect();
    let _ = writeln!(
        md,
        "\n## The paper's {} claims, measured\n",
        count_word(claims::paper_claim_count())
    );
    tables(md, "voxel size", &lines, rows);
}

/// Append the claim tables measured at `lines` to `md` (`first` heads the label column); `all`
/// are every row of the run (which peers ran).
pub fn tables(md: &mut String, first: &str, lines: &[At<'_>], all: &[Row]) {
    let (ours, peers) = columns(all);
    let threads = lines.first().map_or(1, |l| l.ctx.threads);
    let x = |v: Option<f64>| v.map(|v| format!("{v:.1}×")).unwrap_or_else(|| "–".into());
    // The compact file's size depends on how many points each voxel summarises: stated
    // beside the factors.
    let stored = CLAIMS.iter().find(|c| c.quantity == Quantity::StoredBytes);
    let mut headers: Vec<String> = ours.iter().map(|c| c.header(threads)).collect();
    if let Some(c) = stored {
        headers.push(format!("{} points / voxel", short(c.subject)));
    }
    let _ = writeln!(md, "| {first} | {} |", headers.join(" | "));
    let _ = writeln!(md, "|---|{}", "---|".repeat(headers.len()));
    let mut paper: Vec<&str> = ours.iter().map(|c| c.claim.paper_factor).collect();
    if stored.is_some() {
        paper.push("–");
    }
    let _ = writeln!(md, "| paper | {} |", paper.join(" | "));
    for at in lines {
        let mut cells: Vec<String> = ours
            .iter()
            .map(|c| x(c.factor(at.ctx, at.rows, at.s)))
            .collect();
        if let Some(c) = stored {
            let density = find(at.rows, Experiment::Main.name(), c.subject, at.s)
                .and_then(|r| r.points_per_voxel);
            cells.push(f(density, 1));
        }
        let _ = writeln!(md, "| {} | {} |", at.label, cells.join(" | "));
    }
    if !peers.is_empty() {
        let labels: Vec<&str> = lines.iter().map(|l| l.label.as_str()).collect();
        let _ = writeln!(
            md,
            "\nThe same claims against the libraries' implementations of the baselines (`--peers`):\n"
        );
        let _ = writeln!(md, "| claim | paper | {} |", labels.join(" | "));
        let _ = writeln!(md, "|---|---|{}", "---|".repeat(labels.len()));
        for c in &peers {
            let cells: Vec<String> = lines
                .iter()
                .map(|at| x(c.factor(at.ctx, at.rows, at.s)))
                .collect();
            let _ = writeln!(
                md,
                "| {} | {} | {} |",
                c.header(threads),
                c.claim.paper_factor,
                cells.join(" | ")
            );
        }
    }
    let mut named: Vec<&str> = Vec::new();
    for c in ours.iter().chain(&peers) {
        for m in [c.claim.subject, c.baseline] {
            if !named.contains(&m) {
                named.push(m);
            }
        }
    }
    let legend: Vec<String> = named
        .iter()
        .filter_map(|m| claims::label(m))
        .map(|l| format!("{} = {}", l.short, l.long))
        .collect();
    let _ = writeln!(
        md,
        "\nRatios are taken within this one run (same machine, same moment). {}.",
        legend.join(", ")
    );
    if let Some(c) = stored {
        let long = |m: &'static str| claims::label(m).map_or(m, |l| l.long);
        let _ = writeln!(
            md,
            "\nThe compression claim is measured two ways. *Mesh compression* compares the \
             meshes: for each method the input points as 12 bytes each over its mesh as 12 \
             bytes a vertex and 12 a triangle (what a binary PLY of positions and faces holds), \
             and the column is the ratio of the two methods' figures. *Compact file bytes* \
             compares the representations: the bytes of the binary PLY file of {} as written \
             to `meshes/` over the bytes of the compact map file (`.vpz`, default \
             quantisation) of {}, for the map whose mesh is measured; the decoded file's error against the full \
             mesh's is `compact_p2s_ratio` in `results.csv`. Points per voxel: the input points \
             over the voxels the compact file holds.",
            long(c.baseline),
            long(c.subject)
        );
    }
}
