//! The rate-distortion experiment: voxel planes' map at the reference size written as its
//! compact file over a sweep of quantisation bits, each file decoded and its mesh scored, for
//! bytes per voxel against the decoded error relative to the full-precision mesh's.

use anyhow::Result;
use mb_voxel_planes::compact::CompactParams;

use super::{failed, settings_for, Bench, Experiment};
use crate::eval::compact::{PlanesMap, METHOD};
use crate::eval::context::EvalContext;
use crate::eval::csv::Row;
use crate::eval::report::format::find;

/// Bits of the normal and offset codes swept at fixed bits (no rate control), the
/// rectangles at their default.
pub const PLANE_BITS: [u8; 4] = [6, 8, 10, 12];

/// Bits of the rectangle codes swept with rate-controlled normal and offset bits (the
/// default's own rectangle bits are the sweep's default point).
pub const RECT_BITS: [u8; 3] = [5, 6, 7];

/// The sweep: fixed normal and offset bits of [`PLANE_BITS`], then the defaults (rate
/// control), then the defaults with the rectangle bits of [`RECT_BITS`].
pub fn settings() -> Vec<CompactParams> {
    let d = CompactParams::default();
    let plane = PLANE_BITS.iter().map(|&b| CompactParams {
        rate_tolerance: 0.0,
        normal_bits: b,
        offset_bits: b,
        ..d
    });
    let rect = RECT_BITS
        .iter()
        .map(|&b| CompactParams { rect_bits: b, ..d });
    plane.chain(std::iter::once(d)).chain(rect).collect()
}

/// The sweep on the map of one voxel size.
pub struct RateDistortionUnit {
    /// Voxel size in metres (the reference size).
    pub voxel_size: f64,
}

impl RateDistortionUnit {
    /// The progress bar's text.
    pub fn describe(&self) -> String {
        format!(
            "{METHOD} compact file rate-distortion s={} m",
            self.voxel_size
        )
    }
}

/// The sweep at the reference size when voxel planes is among the methods.
pub fn plan(ctx: &EvalContext) -> Vec<RateDistortionUnit> {
    if !ctx.methods.iter().any(|f| f.name() == METHOD) {
        return Vec::new();
    }
    vec![RateDistortionUnit {
        voxel_size: ctx.reference_size,
    }]
}

/// Build the map once, then a row per setting of [`settings`]; the ratio is to the main
/// sweep's voxel-planes row at the same size. `check` is polled between settings.
pub fn run(
    unit: &RateDistortionUnit,
    ctx: &EvalContext,
    bench: &mut Bench,
    rows: &[Row],
    check: &dyn Fn() -> Result<()>,
) -> Result<Vec<Row>> {
    let s = unit.voxel_size;
    let main = find(rows, Experiment::Main.name(), METHOD, s);
    let mut base = bench.base_row(ctx, Experiment::RateDistortion, METHOD, s);
    base.threads = ctx.threads;
    base.repeats = 1;
    base.params = main.map(|r| r.params.clone()).unwrap_or_default();
    base.input_bytes = main.and_then(|r| r.input_bytes);
    let full_p2s = main.and_then(|r| r.p2s_mean);
    let Some(factory) = ctx.methods.iter().find(|f| f.name() == METHOD) else {
        return Ok(Vec::new());
    };
    let mesher_settings = settings_for(ctx, *factory, s);
    let pool = bench.pools.get(ctx.threads)?;
    let map = match PlanesMap::build(ctx, &mesher_settings, pool) {
        Ok(m) => m,
        Err(e) => return Ok(vec![failed(base, &e)]),
    };
    let mut out = Vec::new();
    for compact in settings() {
        check()?;
        let mut row = base.clone();
        row.status = "ok".into();
        let measured = map
            .encode(ctx, &compact, pool)
            .and_then(|enc| enc.fill(&mut row, &bench.scorer, full_p2s));
        out.push(match measured {
            Ok(()) => row,
            Err(e) => failed(row, &e),
        });
    }
    Ok(out)
}
