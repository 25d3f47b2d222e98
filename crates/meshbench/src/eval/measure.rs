//! Running the measurements: timing, memory, metrics; one [`Row`] each.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use mb_core::{
    Ensemble, MeshOutput, MesherFactory, MesherSettings, PointCloud, Scan, TriangleMesh,
};
use mb_eval::metrics::{self, Compression, MeshDistance, PointIndex};
use nalgebra::Point3;

use super::csv::{self as table, Row};
use super::EvalContext;
use crate::{alloc, commands, params};

/// Number of area-uniform mesh samples for the reverse distance and ground-truth accuracy.
const MESH_SAMPLES: usize = 200_000;
/// Scaling experiment fractions.
const FRACTIONS: [f64; 5] = [1.0 / 16.0, 1.0 / 8.0, 1.0 / 4.0, 1.0 / 2.0, 1.0];
/// Window modes of the ablation.
const WINDOWS: [&str; 3] = ["single", "anchored", "octant"];

/// A mesh kept for the renders.
pub struct RenderMesh {
    /// Method name.
    pub method: String,
    /// The mesh.
    pub mesh: TriangleMesh,
}

/// What the renders produced (paths relative to the results folder).
#[derive(Default)]
pub struct Renders {
    /// `(caption, relative path)` pairs.
    pub images: Vec<(String, String)>,
}

/// Holds the rows and runs the experiments.
pub struct Runner {
    rows: Vec<Row>,
    points: Vec<Point3<f64>>,
    error_sample: Vec<Point3<f64>>,
    index: PointIndex,
    pools: BTreeMap<usize, rayon::ThreadPool>,
    csv_path: PathBuf,
    /// Images made.
    pub renders: Renders,
    keep: Vec<RenderMesh>,
}

impl Runner {
    /// Prepare: merged points and the seeded error sample.
    pub fn new(ctx: &EvalContext) -> Result<Self> {
        let points: Vec<Point3<f64>> = ctx
            .data
            .ensemble
            .scans
            .iter()
            .flat_map(|s| s.cloud.positions.iter().copied())
            .collect();
        let error_sample = if points.len() <= ctx.args.max_error_points {
            points.clone()
        } else {
            metrics::subsample_indices(points.len(), ctx.args.max_error_points, ctx.args.seed)
                .into_iter()
                .map(|i| points[i])
                .collect()
        };
        let index = PointIndex::new(&points)?;
        Ok(Self {
            rows: Vec::new(),
            points,
            error_sample,
            index,
            pools: BTreeMap::new(),
            csv_path: ctx.out.join("results.csv"),
            renders: Renders::default(),
            keep: Vec::new(),
        })
    }

    /// The rows so far.
    pub fn rows(&self) -> &[Row] {
        &self.rows
    }

    fn pool(&mut self, threads: usize) -> Result<&rayon::ThreadPool> {
        match self.pools.entry(threads) {
            std::collections::btree_map::Entry::Occupied(e) => Ok(e.into_mut()),
            std::collections::btree_map::Entry::Vacant(e) => {
                Ok(e.insert(commands::pool(Some(threads))?))
            }
        }
    }

    fn push(&mut self, row: Row) -> Result<()> {
        self.rows.push(row);
        let bytes = table::to_csv(&self.rows)?;
        mb_io::atomic_write(&self.csv_path, |w| std::io::Write::write_all(w, &bytes))?;
        Ok(())
    }

    /// Every experiment, in order; `check` returns an error when the run must stop.
    pub fn run_all(&mut self, ctx: &EvalContext, check: &dyn Fn() -> Result<()>) -> Result<()> {
        let skip = |what: &str| ctx.args.skip.iter().any(|s| s == what);
        let mut plan: Vec<Unit> = Vec::new();
        for f in &ctx.methods {
            for s in ctx.sizes_for(f.name()) {
                plan.push(Unit::Main(*f, s));
            }
        }
        if !skip("single-thread") && ctx.threads != 1 {
            for f in &ctx.methods {
                plan.push(Unit::SingleThread(*f));
            }
        }
        let vp = ctx
            .methods
            .iter()
            .find(|f| f.name() == "voxel-planes")
            .copied();
        if let (Some(vp), false) = (vp, skip("ablation")) {
            for w in WINDOWS {
                plan.push(Unit::Ablation(vp, w));
            }
        }
        if !skip("scaling") {
            for f in &ctx.methods {
                for &fr in &FRACTIONS {
                    plan.push(Unit::Scaling(*f, fr));
                }
            }
        }
        if !skip("incremental") {
            for f in &ctx.methods {
                if f.create_incremental(&settings_for(ctx, *f, ctx.reference_size))
                    .is_some()
                {
                    plan.push(Unit::Incremental(*f));
                }
            }
        }
        let bar = ProgressBar::new(plan.len() as u64);
        bar.set_style(
            ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        for unit in plan {
            check()?;
            bar.set_message(unit.describe());
            let t0 = Instant::now();
            let rows = match unit {
                Unit::Main(f, s) => vec![self.measure(ctx, f, s, ctx.threads, "main", None)?],
                Unit::SingleThread(f) => {
                    vec![self.measure(ctx, f, ctx.reference_size, 1, "single-thread", None)?]
                }
                Unit::Ablation(f, w) => {
                    vec![self.measure(
                        ctx,
                        f,
                        ctx.reference_size,
                        ctx.threads,
                        "ablation",
                        Some(("window", w)),
                    )?]
                }
                Unit::Scaling(f, fr) => vec![self.scaling(ctx, f, fr)?],
                Unit::Incremental(f) => self.incremental(ctx, f, check)?,
            };
            for r in rows {
                bar.suspend(|| eprintln!("{} ({:.1} s)", summary(&r), t0.elapsed().as_secs_f64()));
                self.push(r)?;
            }
            bar.inc(1);
        }
        bar.finish_and_clear();
        if !skip("renders") {
            check()?;
            let keep = std::mem::take(&mut self.keep);
            self.renders = super::outputs::renders(ctx, &self.points, &keep)?;
        }
        Ok(())
    }

    fn base_row(&self, ctx: &EvalContext, experiment: &str, method: &str, s: f64) -> Row {
        let p = &ctx.data.provenance;
        Row {
            experiment: experiment.into(),
            dataset: ctx.name.clone(),
            provenance: p.kind.to_string(),
            source: p.source.clone(),
            seed: p.seed,
            recipe_version: p.recipe_version,
            input_points: self.points.len(),
            input_scans: ctx.data.ensemble.scans.len(),
            method: method.into(),
            voxel_size: s,
            ..Row::default()
        }
    }

    /// Time `mesh` `repeats` times, then measure the mesh.
    fn measure(
        &mut self,
        ctx: &EvalContext,
        f: &'static dyn MesherFactory,
        s: f64,
        threads: usize,
        experiment: &str,
        extra: Option<(&str, &str)>,
    ) -> Result<Row> {
        let mut row = self.base_row(ctx, experiment, f.name(), s);
        row.threads = threads;
        row.repeats = ctx.repeats;
        let mut settings = settings_for(ctx, f, s);
        if let Some((k, v)) = extra {
            settings.values.insert(k.into(), v.into());
        }
        let input = &ctx.data.ensemble;
        let timed = self.timed(
            f,
            &settings,
            input,
            threads,
            ctx.repeats,
            ctx.args.repeat_budget_s,
        );
        let (out, times, peak, params) = match timed {
            Ok(t) => t,
            Err(e) => {
                row.status = "failed".into();
                row.error = format!("{e:#}");
                return Ok(row);
            }
        };
        row.params = params;
        row.repeats = times.len();
        fill_timing(&mut row, &out, &times, peak);
        let tag = match extra {
            Some((_, v)) => format!("{}_{}_{v}", f.name(), fmt_size(s)),
            None => format!("{}_{}", f.name(), fmt_size(s)),
        };
        let rel = if experiment == "main" {
            let rel = format!("meshes/{tag}.ply");
            row.ply_bytes = Some(mb_io::write_mesh_with(
                &ctx.out.join(&rel),
                &out.mesh,
                mb_io::MeshFormat::PlyBinary,
                &mb_io::WriteOptions {
                    georef_offset: ctx.data.ensemble.georef_offset,
                },
            )?);
            rel
        } else {
            String::new()
        };
        row.mesh_path = rel;
        if experiment != "single-thread" {
            self.fill_metrics(ctx, &mut row, &out.mesh, s)?;
        }
        if experiment == "main" && (s - ctx.reference_size).abs() < 1e-12 {
            self.keep.push(RenderMesh {
                method: f.name().to_string(),
                mesh: out.mesh,
            });
        }
        Ok(row)
    }

    #[allow(clippy::type_complexity)]
    fn timed(
        &mut self,
        f: &'static dyn MesherFactory,
        settings: &MesherSettings,
        input: &Ensemble,
        threads: usize,
        repeats: usize,
        budget_s: f64,
    ) -> Result<(MeshOutput, Vec<MeshOutput>, usize, String)> {
        let mesher = f.create(settings)?;
        let params = mesher.params().to_string();
        let pool = self.pool(threads)?;
        let mut outs = Vec::with_capacity(repeats);
        let mut peak = 0usize;
        let started = Instant::now();
        for _ in 0..repeats {
            if !outs.is_empty() && started.elapsed().as_secs_f64() > budget_s {
                break;
            }
            let before = alloc::current();
            alloc::reset_peak();
            let out = pool.install(|| mesher.mesh(input))?;
            peak = peak.max(alloc::peak().saturating_sub(before));
            outs.push(out);
        }
        // Keep the median-time output's mesh (all repeats give the same mesh).
        let mut order: Vec<usize> = (0..outs.len()).collect();
        order.sort_by_key(|&i| outs[i].timings.total());
        let mid = order[order.len() / 2];
        let first = outs.swap_remove(mid);
        let mut timings_only: Vec<MeshOutput> = outs
            .into_iter()
            .map(|o| MeshOutput {
                timings: o.timings,
                ..MeshOutput::default()
            })
            .collect();
        timings_only.push(MeshOutput {
            timings: first.timings.clone(),
            ..MeshOutput::default()
        });
        Ok((first, timings_only, peak, params))
    }

    fn fill_metrics(
        &self,
        ctx: &EvalContext,
        row: &mut Row,
        mesh: &TriangleMesh,
        s: f64,
    ) -> Result<()> {
        row.vertices = Some(mesh.vertex_count());
        row.triangles = Some(mesh.triangle_count());
        let c = Compression::of(self.points.len(), mesh);
        row.input_bytes = Some(c.input_bytes);
        row.output_bytes = Some(c.output_bytes);
        row.compression_bytes = Some(c.ratio_bytes);
        row.points_per_vertex = Some(c.points_per_vertex);
        row.points_per_triangle = Some(c.points_per_triangle);
        if mesh.is_empty() {
            return Ok(());
        }
        let md = MeshDistance::new(mesh)?;
        let d = md.distances(&self.error_sample);
        let st = metrics::DistanceStats::from_distances(d.clone());
        row.p2s_mean = Some(st.mean);
        row.p2s_rms = Some(st.rms);
        row.p2s_median = Some(st.median);
        row.p2s_p95 = Some(st.p95);
        row.p2s_max = Some(st.max);
        row.p2s_points = Some(st.count);
        row.coverage = Some(metrics::coverage(&d, s / 2.0));
        let rev = metrics::reverse_distance(mesh, &self.index, MESH_SAMPLES, ctx.args.seed)?;
        row.s2p_mean = Some(rev.mean);
        row.s2p_rms = Some(rev.rms);
        row.s2p_median = Some(rev.median);
        row.s2p_p95 = Some(rev.p95);
        row.s2p_max = Some(rev.max);
        if let Some(gt) = &ctx.data.ground_truth {
            let scene = &gt.scene;
            let dist = |p: &Point3<f64>| scene.distance(p);
            let g = metrics::ground_truth_metrics(
                mesh,
                &md,
                &dist,
                &gt.surface_samples,
                s,
                MESH_SAMPLES,
                ctx.args.seed,
            )?;
            row.gt_tau = Some(s);
            row.gt_accuracy_mean = Some(g.accuracy.mean);
            row.gt_completeness_mean = Some(g.completeness.mean);
            row.gt_chamfer_l1 = Some(g.chamfer_l1);
            row.gt_precision = Some(g.precision);
            row.gt_recall = Some(g.recall);
            row.gt_fscore = Some(g.fscore);
        }
        Ok(())
    }

    fn scaling(
        &mut self,
        ctx: &EvalContext,
        f: &'static dyn MesherFactory,
        fraction: f64,
    ) -> Result<Row> {
        let s = ctx.reference_size;
        let sub = subsample(&ctx.data.ensemble, fraction, ctx.args.seed);
        let mut row = self.base_row(ctx, "scaling", f.name(), s);
        row.input_points = sub.point_count();
        row.subsample_fraction = Some(fraction);
        row.threads = ctx.threads;
        row.repeats = ctx.repeats;
        if fraction >= 1.0 {
            // All points at the reference size is the main measurement: reuse it.
            if let Some(main) = self.rows.iter().find(|r| {
                r.experiment == "main"
                    && r.method == f.name()
                    && (r.voxel_size - s).abs() < 1e-12
                    && r.threads == ctx.threads
            }) {
                let mut reused = main.clone();
                reused.experiment = "scaling".into();
                reused.subsample_fraction = Some(1.0);
                reused.mesh_path = String::new();
                return Ok(reused);
            }
        }
        let settings = settings_for(ctx, f, s);
        match self.timed(
            f,
            &settings,
            &sub,
            ctx.threads,
            ctx.repeats,
            ctx.args.repeat_budget_s,
        ) {
            Ok((out, times, peak, params)) => {
                row.params = params;
                row.repeats = times.len();
                fill_timing(&mut row, &out, &times, peak);
                row.vertices = Some(out.mesh.vertex_count());
                row.triangles = Some(out.mesh.triangle_count());
            }
            Err(e) => {
                row.status = "failed".into();
                row.error = format!("{e:#}");
            }
        }
        Ok(row)
    }

    fn incremental(
        &mut self,
        ctx: &EvalContext,
        f: &'static dyn MesherFactory,
        check: &dyn Fn() -> Result<()>,
    ) -> Result<Vec<Row>> {
        let s = ctx.reference_size;
        let settings = settings_for(ctx, f, s);
        let threads = ctx.threads;
        let mut rows = Vec::new();
        let fail = |mut row: Row, e: anyhow::Error| {
            row.status = "failed".into();
            row.error = format!("{e:#}");
            row
        };
        let template = {
            let mut r = self.base_row(ctx, "incremental", f.name(), s);
            r.threads = threads;
            r.repeats = 1;
            r
        };
        let mut inc = match f.create_incremental(&settings) {
            Some(Ok(m)) => m,
            Some(Err(e)) => return Ok(vec![fail(template, e.into())]),
            None => return Ok(rows),
        };
        let scans = &ctx.data.ensemble.scans;
        let pool = self.pool(threads)?;
        let mut inserted = 0usize;
        for (i, scan) in scans.iter().enumerate() {
            check()?;
            let t0 = Instant::now();
            let res = pool.install(|| -> Result<mb_core::UpdateStats> {
                inc.insert(scan)?;
                Ok(inc.update()?)
            });
            let dt = t0.elapsed();
            inserted += scan.cloud.len();
            let mut row = template.clone();
            row.scan_index = Some(i);
            row.input_points = inserted;
            row.input_scans = i + 1;
            match res {
                Ok(st) => {
                    row.status = "ok".into();
                    row.update_s = Some(dt.as_secs_f64());
                    row.update_recomputed = Some(st.recomputed);
                    row.time_s = Some(dt.as_secs_f64());
                }
                Err(e) => {
                    rows.push(fail(row, e));
                    return Ok(rows);
                }
            }
            rows.push(row);
        }
        // Compare the final incremental mesh with a batch run over all scans.
        let batch = f
            .create(&settings)
            .map_err(anyhow::Error::from)
            .and_then(|m| Ok(pool.install(|| m.mesh(&ctx.data.ensemble))?));
        let current = inc.current_mesh();
        if let Some(last) = rows.last_mut() {
            match batch {
                Ok(b) => {
                    last.incremental_equals_batch = Some(meshes_equal(&current, &b.mesh, 1e-9 * s));
                    last.vertices = Some(current.vertex_count());
                    last.triangles = Some(current.triangle_count());
                }
                Err(e) => {
                    last.error = format!("batch comparison failed: {e:#}");
                }
            }
        }
        Ok(rows)
    }
}

enum Unit {
    Main(&'static dyn MesherFactory, f64),
    SingleThread(&'static dyn MesherFactory),
    Ablation(&'static dyn MesherFactory, &'static str),
    Scaling(&'static dyn MesherFactory, f64),
    Incremental(&'static dyn MesherFactory),
}

impl Unit {
    fn describe(&self) -> String {
        match self {
            Unit::Main(f, s) => format!("{} s={s} m", f.name()),
            Unit::SingleThread(f) => format!("{} one thread", f.name()),
            Unit::Ablation(f, w) => format!("{} window={w}", f.name()),
            Unit::Scaling(f, fr) => format!("{} scaling {fr}", f.name()),
            Unit::Incremental(f) => format!("{} incremental", f.name()),
        }
    }
}

/// Settings for `f` at voxel size `s` with the command line's values for its parameters.
fn settings_for(ctx: &EvalContext, f: &dyn MesherFactory, s: f64) -> MesherSettings {
    MesherSettings {
        voxel_size: s,
        values: params::values_for(f, &ctx.params),
    }
}

fn fill_timing(row: &mut Row, out: &MeshOutput, repeats: &[MeshOutput], peak: usize) {
    let mut totals: Vec<f64> = repeats
        .iter()
        .map(|o| o.timings.total().as_secs_f64())
        .collect();
    totals.sort_by(f64::total_cmp);
    row.status = "ok".into();
    row.time_s = Some(median(&totals));
    row.time_min_s = totals.first().copied();
    row.time_max_s = totals.last().copied();
    let mut phases: Vec<String> = Vec::new();
    for (name, _) in &out.timings.phases {
        if phases.iter().any(|p| p.starts_with(&format!("{name}:"))) {
            continue;
        }
        let mut v: Vec<f64> = repeats
            .iter()
            .map(|o| o.timings.get(name).unwrap_or(Duration::ZERO).as_secs_f64())
            .collect();
        v.sort_by(f64::total_cmp);
        phases.push(format!("{name}:{:.6}", median(&v)));
    }
    row.phases = phases.join(";");
    row.peak_mem_bytes = Some(peak);
}

fn median(sorted: &[f64]) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

/// One line for the log.
fn summary(r: &Row) -> String {
    if r.status == "failed" {
        return format!(
            "{} {} s={}: FAILED: {}",
            r.experiment, r.method, r.voxel_size, r.error
        );
    }
    let mut s = format!(
        "{} {} s={} t={}: {:.3} s",
        r.experiment,
        r.method,
        r.voxel_size,
        r.threads,
        r.time_s.unwrap_or(f64::NAN)
    );
    if let Some(t) = r.triangles {
        s.push_str(&format!(", {t} triangles"));
    }
    if let Some(e) = r.p2s_mean {
        s.push_str(&format!(", p2s mean {:.2} mm", e * 1000.0));
    }
    if let Some(c) = r.compression_bytes {
        s.push_str(&format!(", compression {c:.1}x"));
    }
    if let Some(i) = r.scan_index {
        s.push_str(&format!(", scan {i}"));
    }
    if let Some(eq) = r.incremental_equals_batch {
        s.push_str(&format!(", equals batch: {eq}"));
    }
    s
}

/// `0.1` → `0.1m`, safe in file names.
pub fn fmt_size(s: f64) -> String {
    format!("{s}m")
}

/// Same vertices (within `tol`) and same triangles.
fn meshes_equal(a: &TriangleMesh, b: &TriangleMesh, tol: f64) -> bool {
    a.triangles == b.triangles
        && a.vertices.len() == b.vertices.len()
        && a.vertices
            .iter()
            .zip(&b.vertices)
            .all(|(p, q)| (p - q).amax() <= tol)
}

/// A deterministic hash of an index with a seed (SplitMix64 finaliser), uniform in [0, 1).
fn unit_hash(i: u64, seed: u64) -> f64 {
    let mut z = i.wrapping_add(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// Every scan thinned to `fraction` of its points (seeded, attributes kept).
fn subsample(e: &Ensemble, fraction: f64, seed: u64) -> Ensemble {
    if fraction >= 1.0 {
        return e.clone();
    }
    let mut offset = 0u64;
    let scans = e
        .scans
        .iter()
        .map(|s| {
            let base = offset;
            offset += s.cloud.len() as u64;
            let cloud: PointCloud = s
                .cloud
                .filter_by_index(|i| unit_hash(base + i as u64, seed ^ 0x5ca1) < fraction);
            Scan { cloud, ..s.clone() }
        })
        .collect();
    Ensemble {
        scans,
        georef_offset: e.georef_offset,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subsample_is_seeded_and_proportional() {
        let pts: Vec<Point3<f64>> = (0..10_000)
            .map(|i| Point3::new(i as f64, 0.0, 0.0))
            .collect();
        let e = mb_core::synth::ensemble(pts, None);
        let a = subsample(&e, 0.25, 7);
        let b = subsample(&e, 0.25, 7);
        assert_eq!(a, b);
        let n = a.point_count() as f64;
        assert!((n / 10_000.0 - 0.25).abs() < 0.02, "{n}");
        assert_eq!(subsample(&e, 1.0, 7), e);
    }

    #[test]
    fn median_of_even_and_odd() {
        assert_eq!(median(&[1.0, 2.0, 3.0]), 2.0);
        assert_eq!(median(&[1.0, 2.0, 3.0, 4.0]), 2.5);
    }
}
