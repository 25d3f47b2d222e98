//! Several georeferenced inputs: the streamed ingest places every point exactly where the
//! whole-file read of the same inputs does, bit for bit, and records the same georeference.
//!
//! Regression: the whole-file read used to shift each input by its own first point and re-base
//! it onto the first input's shift afterwards (`p - off₂ + (off₂ - off₁)`), while the stream
//! subtracted the first input's shift once (`p - off₁`): the two differed in the last bit. And
//! the stream ignored a later PLY's `georef_offset` comment, which the whole-file read added.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};

use mb_core::nalgebra::{Point3, Vector3};
use mb_core::synth::SplitMix64;
use mb_core::{MeshError, MeshOutput, PointCloud, StreamingMesher, TriangleMesh};
use meshbench::interrupt::Stop;
use meshbench::stream_mesh::mesh_streamed;
use meshbench::{commands, ReadArgs};

/// A streaming "mesher" whose mesh is the points it was given, in order.
#[derive(Default)]
struct Recorder {
    points: Vec<Point3<f64>>,
}

impl StreamingMesher for Recorder {
    fn begin_scan(&mut self, _name: &str, _sensor_origin_in_world: Option<Point3<f64>>) {}

    fn push(&mut self, chunk: &PointCloud) -> Result<(), MeshError> {
        self.points.extend_from_slice(&chunk.positions);
        Ok(())
    }

    fn state_bytes(&self) -> usize {
        self.points.capacity() * std::mem::size_of::<Point3<f64>>()
    }

    fn bytes_per_voxel(&self) -> f64 {
        1.0
    }

    fn finish(self: Box<Self>) -> Result<MeshOutput, MeshError> {
        Ok(MeshOutput {
            mesh: TriangleMesh {
                vertices: self.points,
                ..TriangleMesh::default()
            },
            ..MeshOutput::default()
        })
    }
}

/// `n` seeded points around `origin`, as a double-precision PLY with `comment`.
fn utm_ply(path: &Path, origin: Vector3<f64>, comment: Vector3<f64>, n: usize, seed: u64) {
    let mut rng = SplitMix64::new(seed);
    let points: Vec<Point3<f64>> = (0..n)
        .map(|_| {
            Point3::from(
                origin
                    + Vector3::new(
                        rng.range(0.0, 80.0),
                        rng.range(0.0, 80.0),
                        rng.range(-40.0, 40.0),
                    ),
            )
        })
        .collect();
    let layout = mb_io::PlyPointsLayout {
        count: n as u64,
        coordinates: mb_io::PlyCoordinate::Float64,
        georef_offset: comment,
        ..Default::default()
    };
    mb_io::write_points_ply(path, &layout, |w| w.write_chunk(&points, None)).unwrap();
}

fn bits(points: &[Point3<f64>]) -> Vec<[u64; 3]> {
    points
        .iter()
        .map(|p| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()])
        .collect()
}

fn assert_streamed_points_are_the_whole_reads(inputs: &[PathBuf], chunk: usize) {
    let read = ReadArgs::default();
    let ensemble = commands::load_all(inputs, &read).unwrap();
    let whole: Vec<Point3<f64>> = ensemble
        .scans
        .iter()
        .flat_map(|s| s.cloud.positions.iter().copied())
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let stop = Stop::install().unwrap();
    let streamed = mesh_streamed(
        inputs,
        &read.options(),
        chunk,
        Box::<Recorder>::default(),
        1.0,
        &pool,
        &stop,
    )
    .unwrap();
    assert_eq!(streamed.georef_offset, ensemble.georef_offset);
    let got = &streamed.output.mesh.vertices;
    assert_eq!(got.len(), whole.len());
    let differ = bits(got)
        .iter()
        .zip(bits(&whole))
        .filter(|(a, b)| **a != *b)
        .count();
    assert_eq!(differ, 0, "{differ} of {} points differ", whole.len());
}

#[test]
fn streamed_georeferenced_inputs_are_placed_as_the_whole_read_places_them() {
    let dir = tempfile::tempdir().unwrap();
    // Two UTM-sized tiles whose first points floor to different local origins. Heights near
    // 0 lose bits when the second tile's own origin height is subtracted (inexact), which the
    // old re-basing then could not restore: it rounded twice where the stream rounds once.
    let a = dir.path().join("a.ply");
    let b = dir.path().join("b.ply");
    utm_ply(
        &a,
        Vector3::new(512_000.0, 5_412_000.0, 0.0),
        Vector3::zeros(),
        20_000,
        1,
    );
    utm_ply(
        &b,
        Vector3::new(512_061.0, 5_412_017.0, 0.0),
        Vector3::zeros(),
        20_000,
        2,
    );
    for chunk in [mb_io::DEFAULT_CHUNK_POINTS, 3_001] {
        assert_streamed_points_are_the_whole_reads(&[a.clone(), b.clone()], chunk);
    }
}

#[test]
fn a_later_inputs_georef_comment_is_honoured_when_streaming() {
    let dir = tempfile::tempdir().unwrap();
    // Local coordinates with a comment each: the second tile lies 80 m east of the first.
    let a = dir.path().join("a.ply");
    let b = dir.path().join("b.ply");
    let base = Vector3::new(512_000.0, 5_412_000.0, 0.0);
    utm_ply(&a, Vector3::zeros(), base, 5_000, 3);
    utm_ply(
        &b,
        Vector3::zeros(),
        base + Vector3::new(80.0, 0.0, 0.0),
        5_000,
        4,
    );
    let inputs = [a, b];
    assert_streamed_points_are_the_whole_reads(&inputs, 1_000);
    let ensemble = commands::load_all(&inputs, &ReadArgs::default()).unwrap();
    assert_eq!(ensemble.georef_offset, base);
    let second_min_x = ensemble.scans[1]
        .cloud
        .positions
        .iter()
        .map(|p| p.x)
        .fold(f64::INFINITY, f64::min);
    assert!(second_min_x >= 80.0, "{second_min_x}");
}
