//! `meshbench mesh ... -o map.vpz`: the voxel-planes map written as the compact file
//! (`mb_voxel_planes::compact`) instead of a mesh.

use std::time::Instant;

use anyhow::{bail, Context, Result};
use mb_core::MesherSettings;
use mb_voxel_planes::compact::{CompactMap, CompactParams};
use mb_voxel_planes::VoxelMap;

use crate::commands::{load_all, MeshJob};
use crate::interrupt::Stop;

/// Whether `path` names a compact voxel-planes map (`.vpz`, case-insensitive).
pub fn is_compact_map(path: &std::path::Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("vpz"))
}

/// Build the voxel-planes map of the job's inputs and write its compact file.
pub fn write_compact(job: &MeshJob, settings: &MesherSettings, stop: &Stop) -> Result<()> {
    if job.method != "voxel-planes" {
        bail!(
            "{}: a .vpz file holds a voxel-planes map; mesh with `--method voxel-planes`, or write .ply / .obj for `{}`",
            job.output.display(),
            job.method
        );
    }
    let (voxel_size, params) = mb_voxel_planes::mesher::params_from_settings(settings)?;
    for input in &job.inputs {
        crate::guard::check_input_memory(input, crate::guard::MESH_BYTES_PER_POINT, "mesh")?;
    }
    let ensemble = load_all(&job.inputs, &job.read)?;
    stop.check()?;
    let t0 = Instant::now();
    let mut map = VoxelMap::new(voxel_size)?.without_change_tracking();
    for scan in &ensemble.scans {
        map.insert_scan(scan)
            .with_context(|| format!("scan `{}`", scan.name))?;
    }
    let t_map = t0.elapsed();
    stop.check()?;
    let compact_params = CompactParams::default();
    let mut compact = CompactMap::from_map(&map, &params, &compact_params);
    let o = ensemble.georef_offset;
    compact.georef_offset = [o.x, o.y, o.z];
    let bytes = compact.to_bytes(compact_params.zstd_level);
    stop.check()?;
    mb_io::atomic_write(&job.output, |w| std::io::Write::write_all(w, &bytes))?;
    eprintln!(
        "voxel-planes: {} points in {} voxels ({:.1} per voxel) mapped in {:.3} s; wrote {} ({} bytes, {:.2} per voxel, {:.1}x smaller than the points as 3×f32) in {:.3} s",
        map.point_count(),
        compact.voxels.len(),
        map.point_count() as f64 / compact.voxels.len().max(1) as f64,
        t_map.as_secs_f64(),
        job.output.display(),
        bytes.len(),
        bytes.len() as f64 / compact.voxels.len().max(1) as f64,
        map.point_count() as f64 * 12.0 / bytes.len() as f64,
        (t0.elapsed() - t_map).as_secs_f64()
    );
    Ok(())
}
