//! The interactive 3D views of `report.html`: every kept mesh of the reference size (each
//! peer's among them), the ground truth on simulated sets and the input points as
//! an overlay, as one scene of the viewer. Each face carries its error: the mean distance of
//! the p2s sample points whose nearest face it is. Large meshes are shown as a light preview,
//! with a page of the full mesh (capped) beside the report; the previews shrink until the
//! scene fits its byte budget, and the full pages share one.

use std::path::Path;

use anyhow::{Context, Result};
use mb_core::TriangleMesh;
use mb_eval::metrics::MeshDistance;
use mb_report_html::{preview, Scene, ViewMesh, ViewPoints};
use nalgebra::Point3;
use rayon::prelude::*;

use super::context::EvalContext;
use super::csv::Row;
use super::experiments::{settings_for, Bench};

/// Triangles of one view's preview at most ...
const VIEW_TRIANGLES: usize = 25_000;
/// ... and of all of a scene's previews together. Software WebGL (SwiftShader on 2 cores) costs
/// about 0.6 µs a triangle; the browser tests orbit the quick thermogauss scene (29k
/// triangles) at 26–36 frames a second, most of a frame being the page's compositing.
const SCENE_TRIANGLES: usize = 50_000;
/// Coarser voxel-planes levels tried for its preview (2, 4, 8, 16 times the voxel size).
const VOXEL_PLANES_LEVELS: i32 = 4;
/// Bytes of one dataset's scene in the page at most (one eval) ...
const SCENE_BYTES: usize = 8_000_000;
/// ... and of one cloud's scene in the real-data suite (several scenes on one page).
const SUITE_SCENE_BYTES: usize = 1_400_000;
/// Triangles of a full-mesh page at most (a larger mesh is previewed there too, said so).
const FULL_PAGE_TRIANGLES: usize = 1_000_000;
/// Bytes of full-mesh pages in a results folder at most: with the scenes' budget, the page
/// script and the text, report.html and its pages stay within 25 MB.
const FULL_PAGES_BYTES: u64 = 10_000_000;
/// Input points in the overlay at most (one eval; a tenth of it per cloud of the suite).
const OVERLAY_POINTS: usize = 60_000;
/// Rounds of shrinking the previews until the scene fits its byte budget ...
const FIT_ROUNDS: usize = 4;
/// ... down to this many triangles per view.
const MIN_CAP: usize = 1_000;
/// Clouds of the real-data suite the full pages' budget is shared among.
const SUITE_CLOUDS: usize = 8;

/// The scene of this run as a page fragment, and the full-mesh pages written on the way.
pub fn scene_html(ctx: &EvalContext, bench: &Bench, rows: &[Row]) -> Result<Option<String>> {
    // A peer's view is named after its method and implementation, as its rows are.
    let implementation = |method: &str| {
        rows.iter()
            .find(|r| {
                r.experiment == "main" && r.method == method && r.implementation != "meshbench"
            })
            .map(|r| r.implementation.as_str())
    };
    let mut meshes: Vec<(String, TriangleMesh)> = bench
        .kept
        .iter()
        .map(|k| {
            let name = match implementation(&k.method) {
                Some(i) => format!("{} ({i})", k.method),
                None => k.method.clone(),
            };
            (name, k.mesh.clone())
        })
        .collect();
    if let Some(gt) = &ctx.data.ground_truth {
        meshes.push(("ground truth".into(), gt.scene.ground_truth_mesh()));
    }
    if meshes.is_empty() {
        return Ok(None);
    }
    let suite = ctx.subfolder.is_some();
    let (bytes, overlay_points) = if suite {
        (SUITE_SCENE_BYTES, OVERLAY_POINTS / 10)
    } else {
        (SCENE_BYTES, OVERLAY_POINTS)
    };
    let sample = bench.scorer.error_sample();
    let meshes = meshes
        .into_iter()
        .map(|(name, mesh)| {
            let errors = if name == "ground truth" {
                None
            } else {
                Some(face_errors(&mesh, sample)?)
            };
            let levels = if name == VOXEL_PLANES {
                coarser_levels(ctx, &mesh, sample)?
            } else {
                Vec::new()
            };
            Ok(Shown {
                name,
                mesh,
                errors,
                levels,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let points = overlay(ctx, &bench.scorer.points, overlay_points);
    let title = format!("{} at {} m", ctx.name, ctx.reference_size);
    let cap = fit(
        VIEW_TRIANGLES.min(SCENE_TRIANGLES / meshes.len()),
        bytes,
        |cap| {
            Ok(scene(&title, &meshes, cap, &points, |_, _| Ok(None))?
                .to_html()?
                .len())
        },
    )?;
    let share = FULL_PAGES_BYTES as usize / meshes.len() / if suite { SUITE_CLOUDS } else { 1 };
    let scene = scene(&title, &meshes, cap, &points, |m, note| {
        let link = full_page(ctx, m, share, cap)?;
        if link.is_none() {
            note.push_str("; the full mesh is the PLY in meshes/ (no page of it: the report's size budget is spent)");
        }
        Ok(link)
    })?;
    Ok(Some(scene.to_html()?))
}

/// The method whose map has coarser levels.
const VOXEL_PLANES: &str = "voxel-planes";

/// A mesh of the scene at full size, with its per-face error and, for voxel planes, its
/// coarser levels (finest first).
struct Shown {
    name: String,
    mesh: TriangleMesh,
    errors: Option<Vec<f32>>,
    levels: Vec<Level>,
}

/// The voxel-planes mesh at a coarser voxel size, with its own per-face error.
struct Level {
    voxel_size: f64,
    mesh: TriangleMesh,
    errors: Vec<f32>,
}

/// Voxel planes at 2, 4, ... times the reference voxel size (its map's coarser levels: the
/// map coarsened 2x2x2 equals the map built at twice the size), each with its error, until one
/// has no more than [`SCENE_TRIANGLES`] / 4 triangles.
fn coarser_levels(
    ctx: &EvalContext,
    mesh: &TriangleMesh,
    sample: &[Point3<f64>],
) -> Result<Vec<Level>> {
    let Some(factory) = ctx.methods.iter().find(|f| f.name() == VOXEL_PLANES) else {
        return Ok(Vec::new());
    };
    let mut levels = Vec::new();
    let mut triangles = mesh.triangle_count();
    for k in 1..=VOXEL_PLANES_LEVELS {
        if triangles <= SCENE_TRIANGLES / 4 {
            break;
        }
        let voxel_size = ctx.reference_size * 2f64.powi(k);
        let mesher = factory.create(&settings_for(ctx, *factory, voxel_size))?;
        let mesh = mesher.mesh(&ctx.data.ensemble)?.mesh;
        triangles = mesh.triangle_count();
        let errors = face_errors(&mesh, sample)?;
        levels.push(Level {
            voxel_size,
            mesh,
            errors,
        });
    }
    Ok(levels)
}

/// The scene with every mesh previewed at `cap` triangles at most (voxel planes: its finest
/// coarser level that fits, else vertex clustering of the coarsest); `full` gives a previewed
/// mesh its link to the full mesh (and may add to its note).
fn scene(
    title: &str,
    meshes: &[Shown],
    cap: usize,
    points: &ViewPoints,
    mut full: impl FnMut(&Shown, &mut String) -> Result<Option<(String, String)>>,
) -> Result<Scene> {
    let mut views = Vec::new();
    for m in meshes {
        let full_triangles = m.mesh.triangle_count();
        let level = (full_triangles > cap)
            .then(|| {
                m.levels
                    .iter()
                    .find(|l| l.mesh.triangle_count() <= cap)
                    .or(m.levels.last())
            })
            .flatten();
        let (source, errors) = match level {
            Some(l) => (&l.mesh, Some(&l.errors)),
            None => (&m.mesh, m.errors.as_ref()),
        };
        let shown = preview(source, cap);
        let mut view = ViewMesh {
            name: m.name.clone(),
            full_triangles,
            error: errors.map(|e| shown.source_faces.iter().map(|&f| e[f as usize]).collect()),
            ..ViewMesh::default()
        };
        if shown.mesh.triangle_count() < full_triangles {
            let mut note = match level {
                Some(l) => level_note(l, &shown, full_triangles),
                None => preview_note(&shown, full_triangles),
            };
            view.full_link = full(m, &mut note)?;
            view.note = Some(note);
        }
        view.mesh = shown.mesh;
        views.push(view);
    }
    Ok(Scene {
        title: title.to_string(),
        meshes: views,
        points: Some(points.clone()),
    })
}

/// How a coarser voxel-planes level stands for the mesh, for the line under its view.
fn level_note(l: &Level, p: &mb_report_html::Preview, full: usize) -> String {
    let clustered = if p.mesh.triangle_count() < l.mesh.triangle_count() {
        format!(", then {}", preview_how(p))
    } else {
        String::new()
    };
    format!(
        "preview: {} of {full} triangles, the map's coarser level at {} m{clustered}; its error heat map is this level's own",
        p.mesh.triangle_count(),
        l.voxel_size
    )
}

/// How a preview was made, for the line under its view.
fn preview_note(p: &mb_report_html::Preview, full: usize) -> String {
    format!(
        "preview: {} of {} triangles ({})",
        p.mesh.triangle_count(),
        full,
        preview_how(p)
    )
}

/// The decimation of a preview.
fn preview_how(p: &mb_report_html::Preview) -> String {
    match (p.cell, p.strided) {
        (Some(c), false) => format!("vertex clustering in {c:.3} m cells"),
        (Some(c), true) => format!("vertex clustering in {c:.3} m cells, then every k-th face"),
        _ => "every k-th face".to_string(),
    }
}

/// Per face of `mesh`: the mean distance of the `sample` points whose nearest face it is (the
/// same distances as the CSV's p2s columns), NaN for a face no point is nearest to.
pub fn face_errors(mesh: &TriangleMesh, sample: &[Point3<f64>]) -> Result<Vec<f32>> {
    let mut sums = vec![(0.0f64, 0u32); mesh.triangle_count()];
    if mesh.is_empty() {
        return Ok(Vec::new());
    }
    let md = MeshDistance::new(mesh)?;
    let hits: Vec<(usize, f64)> = sample
        .par_iter()
        .with_min_len(1024)
        .filter_map(|p| md.closest(p).map(|c| (c.triangle, c.distance)))
        .collect();
    for (t, d) in hits {
        if let Some(s) = sums.get_mut(t) {
            s.0 += d;
            s.1 += 1;
        }
    }
    Ok(sums
        .iter()
        .map(|&(s, n)| {
            if n == 0 {
                f32::NAN
            } else {
                (s / f64::from(n)) as f32
            }
        })
        .collect())
}

/// The input points, every k-th so that at most `max` remain, with their scalars and colours.
fn overlay(ctx: &EvalContext, points: &[Point3<f64>], max: usize) -> ViewPoints {
    let step = points.len().div_ceil(max.max(1)).max(1);
    let cloud = ctx.data.ensemble.merged_cloud();
    let pick = |v: &Vec<f32>| -> Option<Vec<f32>> {
        (v.len() == points.len()).then(|| v.iter().step_by(step).copied().collect())
    };
    let mut scalars = Vec::new();
    for (name, values) in [
        ("temperature", &cloud.temperature),
        ("intensity", &cloud.intensity),
    ] {
        if let Some(v) = values.as_ref().and_then(pick) {
            scalars.push((name.to_string(), v));
        }
    }
    ViewPoints {
        positions: points.iter().step_by(step).copied().collect(),
        scalars,
        colors: cloud
            .color
            .as_ref()
            .filter(|c| c.len() == points.len())
            .map(|c| c.iter().step_by(step).copied().collect()),
    }
}

/// Write the page of one full mesh into `views/`, or of a finer preview than the report's
/// when the mesh takes more than its `share` of [`FULL_PAGES_BYTES`]; no page when what fits
/// is not at least twice the report's `preview_cap` or the folder's budget is spent. Returns
/// the link from the report.
fn full_page(
    ctx: &EvalContext,
    m: &Shown,
    share: usize,
    preview_cap: usize,
) -> Result<Option<(String, String)>> {
    let left = FULL_PAGES_BYTES.saturating_sub(folder_bytes(&ctx.out.join("views")));
    let budget = share
        .min(usize::try_from(left).unwrap_or(usize::MAX))
        .saturating_sub(mb_report_html::VIEWER_JS.len());
    let full = m.mesh.triangle_count();
    let title = format!("{}: {} at {} m", m.name, ctx.name, ctx.reference_size);
    let scene = |cap: usize| -> Scene {
        let shown = preview(&m.mesh, cap);
        let mut view = ViewMesh {
            name: m.name.clone(),
            full_triangles: full,
            error: m
                .errors
                .as_ref()
                .map(|e| shown.source_faces.iter().map(|&f| e[f as usize]).collect()),
            ..ViewMesh::default()
        };
        if shown.mesh.triangle_count() < full {
            view.note = Some(format!(
                "{}; the full mesh is the PLY in meshes/",
                preview_note(&shown, full)
            ));
        }
        view.mesh = shown.mesh;
        Scene {
            title: title.clone(),
            meshes: vec![view],
            points: None,
        }
    };
    let cap = fit(FULL_PAGE_TRIANGLES.min(full), budget, |cap| {
        Ok(scene(cap).to_html()?.len())
    })?;
    if cap < 2 * preview_cap {
        return Ok(None);
    }
    let scene = scene(cap);
    let fragment = scene.to_html()?;
    if fragment.len() > budget {
        return Ok(None);
    }
    let file = format!("{}.html", m.name.replace([' ', '/', '(', ')'], "_"));
    let rel = ctx.file("views", &file);
    let path = ctx.out.join(&rel);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let depth = rel.matches('/').count();
    let back = "../".repeat(depth);
    let body = format!(
        "<h1>{}</h1>\n<p><a href=\"{back}report.html\">back to the report</a></p>\n{fragment}",
        mb_report_html::escape(&scene.title)
    );
    mb_report_html::write_page(&path, &scene.title, &body)?;
    let label = if cap >= full {
        "full mesh".to_string()
    } else {
        format!("finer preview ({cap} triangles at most)")
    };
    Ok(Some((rel, label)))
}

/// The largest triangle cap from `cap` down (at least [`MIN_CAP`]) whose page fragment,
/// `size_of(cap)` bytes, fits `bytes`: the size follows the triangles about linearly, so each
/// round scales the cap by the overshoot.
fn fit(
    mut cap: usize,
    bytes: usize,
    mut size_of: impl FnMut(usize) -> Result<usize>,
) -> Result<usize> {
    for _ in 0..FIT_ROUNDS {
        let size = size_of(cap)?;
        if size <= bytes || cap <= MIN_CAP {
            break;
        }
        cap = ((cap as f64 * bytes as f64 / size as f64 * 0.95) as usize).max(MIN_CAP);
    }
    Ok(cap)
}

/// Bytes of the files under `dir` (0 when it does not exist).
fn folder_bytes(dir: &Path) -> u64 {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    entries
        .flatten()
        .map(|e| match e.file_type() {
            Ok(t) if t.is_dir() => folder_bytes(&e.path()),
            Ok(_) => e.metadata().map(|m| m.len()).unwrap_or(0),
            Err(_) => 0,
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_shrinks_the_cap_until_the_bytes_fit() {
        // a page of 100 bytes a triangle and 50 kB of script
        let size = |cap: usize| Ok(50_000 + 100 * cap);
        let cap = fit(25_000, 1_000_000, size).unwrap();
        assert!(size(cap).unwrap() <= 1_000_000, "{cap}");
        assert!(cap > 8_000, "{cap}: not more than needed");
        // what fits is kept; the floor holds when nothing fits
        assert_eq!(fit(5_000, 1_000_000, size).unwrap(), 5_000);
        assert_eq!(fit(25_000, 10, size).unwrap(), MIN_CAP);
    }
}
