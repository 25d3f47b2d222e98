//! The incremental experiment: scans fed one at a time to each mesher whose factory builds an
//! incremental mesher, the latency of every insert + update, and whether the final mesh equals
//! the batch mesh over all scans.

use std::time::Instant;

use anyhow::Result;
use mb_core::{MesherFactory, TriangleMesh};

use super::{failed, settings_for, Bench, Experiment};
use crate::eval::context::EvalContext;
use crate::eval::csv::Row;

/// One incremental mesher over all scans.
pub struct IncrementalUnit {
    /// The mesher.
    pub factory: &'static dyn MesherFactory,
}

impl IncrementalUnit {
    /// The progress bar's text.
    pub fn describe(&self) -> String {
        format!("{} incremental", self.factory.name())
    }
}

/// Every selected method that has an incremental form.
pub fn plan(ctx: &EvalContext) -> Vec<IncrementalUnit> {
    ctx.methods
        .iter()
        .filter(|f| {
            f.create_incremental(&settings_for(ctx, **f, ctx.reference_size))
                .is_some()
        })
        .map(|f| IncrementalUnit { factory: *f })
        .collect()
}

/// One row per scan; the last carries the comparison with the batch mesh. `check` is polled
/// between scans.
pub fn run(
    unit: &IncrementalUnit,
    ctx: &EvalContext,
    bench: &mut Bench,
    check: &dyn Fn() -> Result<()>,
) -> Result<Vec<Row>> {
    let f = unit.factory;
    let s = ctx.reference_size;
    let settings = settings_for(ctx, f, s);
    let threads = ctx.threads;
    let mut rows = Vec::new();
    // The batch mesher of the same settings: its resolved parameters label the rows, and its
    // mesh over all scans is what the final incremental mesh is compared with.
    let batch_mesher = f.create(&settings);
    let template = {
        let mut r = bench.base_row(ctx, Experiment::Incremental, f.name(), s);
        r.threads = threads;
        r.repeats = 1;
        if let Ok(m) = &batch_mesher {
            r.params = m.params().to_string();
        }
        r
    };
    let mut inc = match f.create_incremental(&settings) {
        Some(Ok(m)) => m,
        Some(Err(e)) => return Ok(vec![failed(template, &e.into())]),
        None => return Ok(rows),
    };
    let scans = &ctx.data.ensemble.scans;
    let pool = bench.pools.get(threads)?;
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
                rows.push(failed(row, &e));
                return Ok(rows);
            }
        }
        rows.push(row);
    }
    // Compare the final incremental mesh with a batch run over all scans.
    let batch = batch_mesher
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

/// Same vertices (within `tol`) and same triangles.
fn meshes_equal(a: &TriangleMesh, b: &TriangleMesh, tol: f64) -> bool {
    a.triangles == b.triangles
        && a.vertices.len() == b.vertices.len()
        && a.vertices
            .iter()
            .zip(&b.vertices)
            .all(|(p, q)| (p - q).amax() <= tol)
}
