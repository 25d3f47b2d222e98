//! # mb-occupancy-cubes: the occupancy-grid rendering, as a mesher
//!
//! Every voxel of edge `s` that holds at least `min_points` points is drawn as the faces of its
//! cube that are not shared with another occupied voxel (the outer hull of the occupied set, two
//! triangles per exposed face, corners welded). This is the "blocky" occupancy-grid display that
//! the voxel-planes paper (Ryde, Dhiman & Platt, IROS 2013) argues against: its error is bounded
//! only by the voxel size and it needs up to 12 triangles per voxel where voxel planes needs at
//! most 4.
//!
//! Where every input point carries RGB, each face takes the mean colour (sRGB bytes, rounded)
//! of the points in its voxel: the cell average, exact and independent of point order.
//!
//! It is also the worked example of *adding a mesher*: this crate plus one registration line in
//! the harness (`crates/meshbench/src/registry.rs`) make it appear in `meshbench methods`,
//! `meshbench mesh --method occupancy-cubes` and every `meshbench eval` output.
//!
//! Performance (2-core shared VM, release, single-threaded code): 0.31 s for the 3,587,688
//! points of the simulated thermogauss set at s = 0.2 m (988,212 triangles), about 11 M points/s
//! end to end; 1.33 s at s = 0.1 m (4.0 M triangles). Measured by `just eval thermogauss`
//! (rows `main,thermogauss,…,occupancy-cubes` of `results/thermogauss/results.csv`).
//!
//! ```
//! use mb_core::{synth, Mesher, MesherFactory, MesherSettings};
//! use mb_occupancy_cubes::OccupancyCubesFactory;
//!
//! // One point: one voxel, six exposed faces, twelve triangles, eight corners.
//! let input = synth::ensemble(vec![nalgebra::Point3::new(0.05, 0.05, 0.05)], None);
//! let mesher = OccupancyCubesFactory.create(&MesherSettings::new(0.1)).unwrap();
//! let out = mesher.mesh(&input).unwrap();
//! assert_eq!(out.mesh.triangle_count(), 12);
//! assert_eq!(out.mesh.vertex_count(), 8);
//! assert!((out.mesh.area() - 6.0 * 0.01).abs() < 1e-12);
//! ```

use mb_core::{
    check_input, Ensemble, MeshError, MeshOutput, Mesher, MesherFactory, MesherSettings, ParamKind,
    ParamSpec, PointCloud, Rgb, StreamingMesher, TriangleMesh,
};
use nalgebra::{Point3, Vector3};
use rustc_hash::FxHashMap;

const PARAMS: &[ParamSpec] = &[ParamSpec {
    name: "min_points",
    kind: ParamKind::Integer,
    default: "1",
    help: "Points a voxel needs to count as occupied",
}];

/// Factory for [`OccupancyCubes`], registered as `occupancy-cubes`.
#[derive(Debug, Clone, Copy, Default)]
pub struct OccupancyCubesFactory;

impl MesherFactory for OccupancyCubesFactory {
    fn name(&self) -> &'static str {
        "occupancy-cubes"
    }

    fn summary(&self) -> &'static str {
        "Occupied voxels drawn as their exposed cube faces (the occupancy-grid baseline)"
    }

    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }

    fn create(&self, settings: &MesherSettings) -> Result<Box<dyn Mesher>, MeshError> {
        Ok(Box::new(settings_of(settings)?))
    }

    fn create_streaming(
        &self,
        settings: &MesherSettings,
    ) -> Option<Result<Box<dyn StreamingMesher>, MeshError>> {
        Some(settings_of(settings).map(|m| Box::new(Bins::new(m)) as Box<dyn StreamingMesher>))
    }
}

/// The configured mesher from settings (unknown names and bad values refused).
fn settings_of(settings: &MesherSettings) -> Result<OccupancyCubes, MeshError> {
    settings.reject_unknown("occupancy-cubes", PARAMS)?;
    let voxel_size = settings.positive_voxel_size()?;
    let min_points = settings.usize("min_points")?.unwrap_or(1);
    if min_points == 0 {
        return Err(MeshError::invalid("min_points", 0, "must be at least 1"));
    }
    Ok(OccupancyCubes {
        voxel_size,
        min_points,
    })
}

/// The configured mesher.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OccupancyCubes {
    /// Voxel edge in metres.
    pub voxel_size: f64,
    /// Points a voxel needs to count as occupied.
    pub min_points: usize,
}

type Key = [i64; 3];

/// The six face directions with the four corner offsets of each face, counter-clockwise seen
/// from outside.
const FACES: [([i64; 3], [[i64; 3]; 4]); 6] = [
    ([1, 0, 0], [[1, 0, 0], [1, 1, 0], [1, 1, 1], [1, 0, 1]]),
    ([-1, 0, 0], [[0, 0, 0], [0, 0, 1], [0, 1, 1], [0, 1, 0]]),
    ([0, 1, 0], [[0, 1, 0], [0, 1, 1], [1, 1, 1], [1, 1, 0]]),
    ([0, -1, 0], [[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]]),
    ([0, 0, 1], [[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]),
    ([0, 0, -1], [[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]]),
];

/// Keys beyond this magnitude would overflow corner arithmetic or lose precision.
const MAX_KEY: f64 = 1e15;

impl Mesher for OccupancyCubes {
    fn name(&self) -> &'static str {
        "occupancy-cubes"
    }

    fn params(&self) -> serde_json::Value {
        serde_json::json!({ "voxel_size": self.voxel_size, "min_points": self.min_points })
    }

    fn mesh(&self, input: &Ensemble) -> Result<MeshOutput, MeshError> {
        check_input(input)?;
        let mut out = MeshOutput::default();
        let mut bins = Bins::new(*self);
        out.timings.time("bin", || {
            input
                .scans
                .iter()
                .try_for_each(|scan| bins.add(&scan.cloud.positions, scan.cloud.color.as_deref()))
        })?;
        bins.finish_into(&mut out);
        Ok(out)
    }
}

/// The points per occupied voxel, binned as they arrive: the whole state of the mesher, so it
/// streams (about 32 bytes per occupied voxel whatever the number of points, 56 with colour).
#[derive(Debug, Clone)]
pub struct Bins {
    mesher: OccupancyCubes,
    counts: FxHashMap<Key, u32>,
    /// Per voxel the sums of its points' red, green and blue bytes, while every point so far
    /// had a colour (`None` from the first point without one).
    colors: Option<FxHashMap<Key, [u64; 3]>>,
    bin_time: std::time::Duration,
}

impl Bins {
    /// Empty bins for `mesher`'s voxel size.
    pub fn new(mesher: OccupancyCubes) -> Self {
        Self {
            mesher,
            counts: FxHashMap::default(),
            colors: Some(FxHashMap::default()),
            bin_time: std::time::Duration::ZERO,
        }
    }

    /// Count `points` (world frame) into their voxels, and sum their `colors` (one per point)
    /// where given; points without colour turn the mesh's colour off.
    pub fn add(&mut self, points: &[Point3<f64>], colors: Option<&[Rgb]>) -> Result<(), MeshError> {
        let s = self.mesher.voxel_size;
        let colors = colors.filter(|c| c.len() == points.len());
        if colors.is_none() && !points.is_empty() {
            self.colors = None;
        }
        for (i, p) in points.iter().enumerate() {
            let k = [(p.x / s).floor(), (p.y / s).floor(), (p.z / s).floor()];
            if k.iter().any(|c| c.abs() > MAX_KEY) {
                return Err(MeshError::invalid(
                    "voxel_size",
                    s,
                    format!(
                        "point ({}, {}, {}) is more than 1e15 voxels from the origin; use a larger voxel size",
                        p.x, p.y, p.z
                    ),
                ));
            }
            let key = [k[0] as i64, k[1] as i64, k[2] as i64];
            let c = self.counts.entry(key).or_insert(0);
            *c = c.saturating_add(1);
            if let (Some(sums), Some(colors)) = (self.colors.as_mut(), colors) {
                let sum = sums.entry(key).or_insert([0; 3]);
                for (s, &c) in sum.iter_mut().zip(&colors[i]) {
                    *s += u64::from(c);
                }
            }
        }
        Ok(())
    }

    /// The mean colour of the points in voxel `key` (rounded), when colours are kept.
    fn mean_color(&self, key: &Key) -> Option<Rgb> {
        let sum = self.colors.as_ref()?.get(key)?;
        let n = u64::from(*self.counts.get(key)?).max(1);
        Some(sum.map(|s| ((s + n / 2) / n).min(255) as u8))
    }

    /// The mesh of the occupied voxels' exposed faces into `out` (phase `faces`, counter
    /// `occupied_voxels`).
    pub fn finish_into(&self, out: &mut MeshOutput) {
        let s = self.mesher.voxel_size;
        let min_points = self.mesher.min_points;
        let counts = &self.counts;
        let mesh = out.timings.time("faces", || {
            let mut occupied: Vec<Key> = counts
                .iter()
                .filter(|(_, &n)| n as usize >= min_points)
                .map(|(k, _)| *k)
                .collect();
            // Sorted keys make the output independent of hash order.
            occupied.sort_unstable();
            let is_occupied = |k: &Key| counts.get(k).is_some_and(|&n| n as usize >= min_points);
            let mut mesh = TriangleMesh::default();
            let mut normals = Vec::new();
            let mut colors = Vec::new();
            let mut corner_index: FxHashMap<Key, u32> = FxHashMap::default();
            for key in &occupied {
                for (dir, corners) in &FACES {
                    let neighbour = [key[0] + dir[0], key[1] + dir[1], key[2] + dir[2]];
                    if is_occupied(&neighbour) {
                        continue;
                    }
                    let mut idx = [0u32; 4];
                    for (slot, c) in idx.iter_mut().zip(corners) {
                        let corner = [key[0] + c[0], key[1] + c[1], key[2] + c[2]];
                        *slot = *corner_index.entry(corner).or_insert_with(|| {
                            mesh.vertices.push(Point3::new(
                                corner[0] as f64 * s,
                                corner[1] as f64 * s,
                                corner[2] as f64 * s,
                            ));
                            (mesh.vertices.len() - 1) as u32
                        });
                    }
                    mesh.triangles.push([idx[0], idx[1], idx[2]]);
                    mesh.triangles.push([idx[0], idx[2], idx[3]]);
                    let n = Vector3::new(dir[0] as f32, dir[1] as f32, dir[2] as f32);
                    normals.push(n);
                    normals.push(n);
                    if let Some(c) = self.mean_color(key) {
                        colors.extend([c, c]);
                    }
                }
            }
            mesh.face_normals = Some(normals);
            mesh.face_colors =
                (self.colors.is_some() && !mesh.triangles.is_empty()).then_some(colors);
            out.counters
                .insert("occupied_voxels".into(), occupied.len() as f64);
            mesh
        });
        out.mesh = mesh;
    }
}

impl StreamingMesher for Bins {
    fn begin_scan(&mut self, _name: &str, _sensor_origin_in_world: Option<Point3<f64>>) {}

    fn push(&mut self, chunk: &PointCloud) -> Result<(), MeshError> {
        let t0 = std::time::Instant::now();
        self.add(&chunk.positions, chunk.color.as_deref())?;
        self.bin_time += t0.elapsed();
        Ok(())
    }

    fn state_bytes(&self) -> usize {
        // The tables' buckets: key and value plus one control byte each.
        self.counts.capacity() * 8 / 7 * (std::mem::size_of::<(Key, u32)>() + 1)
            + self.colors.as_ref().map_or(0, |c| {
                c.capacity() * 8 / 7 * (std::mem::size_of::<(Key, [u64; 3])>() + 1)
            })
    }

    fn bytes_per_voxel(&self) -> f64 {
        let colors = if self.colors.is_some() {
            std::mem::size_of::<(Key, [u64; 3])>() + 1
        } else {
            0
        };
        (std::mem::size_of::<(Key, u32)>() + 1 + colors) as f64 * 8.0 / 7.0 * 1.5
    }

    fn finish(self: Box<Self>) -> Result<MeshOutput, MeshError> {
        if self.counts.is_empty() {
            return Err(MeshError::EmptyInput);
        }
        let mut out = MeshOutput::default();
        out.timings.push("bin", self.bin_time);
        self.finish_into(&mut out);
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mb_core::synth;

    fn mesh_points(points: Vec<Point3<f64>>, s: f64) -> TriangleMesh {
        let m = OccupancyCubesFactory
            .create(&MesherSettings::new(s))
            .unwrap();
        m.mesh(&synth::ensemble(points, None)).unwrap().mesh
    }

    #[test]
    fn two_adjacent_voxels_share_no_face() {
        let m = mesh_points(
            vec![Point3::new(0.05, 0.05, 0.05), Point3::new(0.15, 0.05, 0.05)],
            0.1,
        );
        // 2 cubes = 12 faces, minus the 2 shared ones.
        assert_eq!(m.triangle_count(), 20);
        assert_eq!(m.vertex_count(), 12);
        assert!((m.area() - 10.0 * 0.01).abs() < 1e-12);
        assert!(m.validate().is_ok());
    }

    #[test]
    fn closed_and_outward() {
        let mut rng = synth::SplitMix64::new(3);
        let pts = synth::sphere(Point3::new(0.3, -0.2, 1.0), 0.5, 4000, 0.0, &mut rng);
        let m = mesh_points(pts, 0.1);
        // Watertight: every undirected edge used exactly twice, in opposite directions.
        let mut edges: FxHashMap<(u32, u32), i32> = FxHashMap::default();
        for t in &m.triangles {
            for i in 0..3 {
                let (a, b) = (t[i], t[(i + 1) % 3]);
                *edges.entry((a.min(b), a.max(b))).or_insert(0) += if a < b { 1 } else { -1 };
            }
        }
        assert!(edges.values().all(|&v| v == 0));
        // Winding agrees with the stored outward normals.
        let computed = m.computed_face_normals();
        for (c, n) in computed.iter().zip(m.face_normals.as_ref().unwrap()) {
            assert!((c - n).norm() < 1e-6);
        }
    }

    #[test]
    fn faces_take_the_mean_colour_of_their_voxel_and_stream_alike() {
        let mut e = synth::ensemble(
            vec![
                Point3::new(0.05, 0.05, 0.05),
                Point3::new(0.06, 0.05, 0.05),
                Point3::new(0.15, 0.05, 0.05),
            ],
            None,
        );
        e.scans[0].cloud.color = Some(vec![[10, 20, 30], [11, 20, 40], [200, 0, 255]]);
        let m = OccupancyCubesFactory
            .create(&MesherSettings::new(0.1))
            .unwrap();
        let mesh = m.mesh(&e).unwrap().mesh;
        let colors = mesh.face_colors.as_ref().unwrap();
        assert_eq!(colors.len(), mesh.triangle_count());
        // Voxel (0,0,0) is first (sorted keys): 5 exposed faces, 10 triangles; 10.5 rounds up.
        assert!(colors[..10].iter().all(|c| *c == [11, 20, 35]));
        assert!(colors[10..].iter().all(|c| *c == [200, 0, 255]));
        // Streamed in two chunks: the same mesh.
        let mut s = OccupancyCubesFactory
            .create_streaming(&MesherSettings::new(0.1))
            .unwrap()
            .unwrap();
        let cloud = &e.scans[0].cloud;
        s.push(&cloud.filter_by_index(|i| i == 0)).unwrap();
        s.push(&cloud.filter_by_index(|i| i > 0)).unwrap();
        assert_eq!(s.finish().unwrap().mesh, mesh);
        // A scan without colour turns the colour off.
        e.scans[0].cloud.color = None;
        assert!(m.mesh(&e).unwrap().mesh.face_colors.is_none());
    }

    #[test]
    fn params_are_checked() {
        assert!(OccupancyCubesFactory
            .create(&MesherSettings::new(0.0))
            .is_err());
        let e = OccupancyCubesFactory
            .create(&MesherSettings::new(0.1).with("window", "octant"))
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("no such parameter"), "{e}");
        let far = synth::ensemble(vec![Point3::new(1e17, 0.0, 0.0)], None);
        let m = OccupancyCubesFactory
            .create(&MesherSettings::new(1.0))
            .unwrap();
        assert!(m.mesh(&far).is_err());
    }
}
