//! Mesh a point cloud file with voxel planes, as a library user does: read it with `mb-io`,
//! mesh it through the `Mesher` trait, check the result and write a PLY.
//!
//! `cargo run --release -p mb-voxel-planes --example mesh_a_cloud -- [CLOUD] [VOXEL_SIZE] [OUT.ply]`
//! (defaults: the real 3DTK sample in `../shared/data/3dtk-sample`, 0.2 m, a temporary file;
//! without the sample, a simulated sweep of a hall is meshed instead).

use std::error::Error;
use std::path::PathBuf;

use mb_core::{Ensemble, MesherFactory, MesherSettings};
use mb_voxel_planes::scene::{building_scene, SweepScanner};
use mb_voxel_planes::VoxelPlanesFactory;
use nalgebra::Point3;

fn main() -> Result<(), Box<dyn Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let default =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/3dtk-sample");
    let input = args.first().map_or(default, PathBuf::from);
    let voxel_size: f64 = args.get(1).map_or(Ok(0.2), |s| s.parse())?;
    let ensemble = if input.exists() {
        let loaded = mb_io::read_input(&input, &mb_io::ReadOptions::default())?;
        println!(
            "read {} points from {}",
            loaded.ensemble.point_count(),
            input.display()
        );
        loaded.ensemble
    } else {
        println!(
            "{} is absent; meshing a simulated sweep of a hall",
            input.display()
        );
        let scan = SweepScanner::full(Point3::new(1.0, 0.5, 1.5), 500_000, 1)
            .scan(&building_scene(), "hall");
        Ensemble {
            scans: vec![scan],
            ..Ensemble::default()
        }
    };

    // Parameters by the CLI's names; unknown names and bad values are errors.
    let mut settings = MesherSettings::new(voxel_size);
    settings.values.insert("fill".into(), "lod+splat".into());
    let mesher = VoxelPlanesFactory.create(&settings)?;
    let out = mesher.mesh(&ensemble)?;

    // At most one polygon per occupied voxel, and with the fill every occupied voxel has one.
    let voxels = out.counters["occupied_voxels"];
    let polygons = out.counters["polygons"];
    assert!(polygons <= voxels && polygons >= 0.99 * voxels);
    assert!(out.mesh.validate().is_ok());
    println!(
        "{} polygons for {} occupied voxels, {} triangles in {:.3} s",
        polygons,
        voxels,
        out.mesh.triangle_count(),
        out.timings.total().as_secs_f64()
    );

    let dir = tempfile::tempdir()?;
    let path = args
        .get(2)
        .map_or_else(|| dir.path().join("mesh.ply"), PathBuf::from);
    let bytes = mb_io::write_mesh_with(
        &path,
        &out.mesh,
        mb_io::MeshFormat::PlyBinary,
        &mb_io::WriteOptions {
            georef_offset: ensemble.georef_offset,
        },
    )?;
    assert_eq!(
        mb_io::read_mesh_ply(&path)?.triangle_count(),
        out.mesh.triangle_count()
    );
    println!("wrote {} ({bytes} bytes)", path.display());
    Ok(())
}
