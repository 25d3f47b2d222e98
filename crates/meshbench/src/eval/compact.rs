//! Voxel planes' compact map file (`.vpz`, [`mb_voxel_planes::compact`]) in the evaluation:
//! the map the mesher measured, encoded at given quantisation, decoded, and the decoded mesh
//! scored with the metric code that scores the full mesh.

use std::time::Instant;

use anyhow::Result;
use mb_core::{MesherSettings, TriangleMesh};
use mb_voxel_planes::compact::{CompactMap, CompactParams, CompactQuant};
use mb_voxel_planes::mesher::params_from_settings;
use mb_voxel_planes::{MeshParams, ScanSlices, VoxelPlanesBatch};

use super::context::EvalContext;
use super::csv::Row;
use super::scoring::Scorer;

/// The method whose map has a compact file.
pub const METHOD: &str = mb_voxel_planes::mesher::NAME;

/// The voxel-planes map of a measurement, built as [`mb_voxel_planes::VoxelPlanesMesher`]
/// builds it (the same scans in the same order into a [`VoxelPlanesBatch`]), so its compact
/// file holds the planes of the mesh the row measured.
pub struct PlanesMap {
    batch: VoxelPlanesBatch,
    params: MeshParams,
}

impl PlanesMap {
    /// Build the map of the run's scans with `settings` on `pool`.
    pub fn build(
        ctx: &EvalContext,
        settings: &MesherSettings,
        pool: &rayon::ThreadPool,
    ) -> Result<Self> {
        let (_, params) = params_from_settings(settings)?;
        let mut batch = VoxelPlanesBatch::from_settings(settings)?;
        pool.install(|| -> Result<()> {
            for scan in &ctx.data.ensemble.scans {
                batch.insert(ScanSlices::of_scan(scan))?;
            }
            Ok(())
        })?;
        Ok(Self { batch, params })
    }

    /// Encode the map with `compact` on `pool`, then decode the bytes into a mesh, timing both.
    pub fn encode(
        &self,
        ctx: &EvalContext,
        compact: &CompactParams,
        pool: &rayon::ThreadPool,
    ) -> Result<Encoded> {
        pool.install(|| {
            // The planes are solved as the mesh step solves them (that is the mesh's cost);
            // the codec's is what follows: quantise and code, then read back the planes.
            let planes = self.batch.map();
            let solved = CompactMap::solve(planes, &self.params);
            let t0 = Instant::now();
            let mut map = CompactMap::from_solved(planes, &self.params, solved, compact);
            let o = ctx.data.ensemble.georef_offset;
            map.georef_offset = [o.x, o.y, o.z];
            let bytes = map.to_bytes(compact.zstd_level);
            let encode_ms = t0.elapsed().as_secs_f64() * 1e3;
            let t1 = Instant::now();
            let back = CompactMap::from_bytes(&bytes)?;
            let decode_ms = t1.elapsed().as_secs_f64() * 1e3;
            // Drawing the decoded planes is the mesh's own cut, not timed as the codec's.
            let decoded = back.to_triangle_mesh();
            Ok(Encoded {
                params: *compact,
                quant: map.quant,
                voxels: map.voxels.len(),
                bytes,
                encode_ms,
                decode_ms,
                decoded,
            })
        })
    }
}

/// One compact file of a map and its decoded mesh.
pub struct Encoded {
    /// The quantisation and coding asked for.
    pub params: CompactParams,
    /// The bits it was written with (rate control's choice, or the parameters' own).
    pub quant: CompactQuant,
    /// Voxels it holds.
    pub voxels: usize,
    /// The file's bytes.
    pub bytes: Vec<u8>,
    /// Quantise the solved planes + code them, milliseconds.
    pub encode_ms: f64,
    /// Read the bytes back into planes, milliseconds (drawing them is the mesh's cut).
    pub decode_ms: f64,
    /// The decoded mesh.
    pub decoded: TriangleMesh,
}

impl Encoded {
    /// Fill the compact columns of `row` (whose `input_points` and `input_bytes` are set): the decoded mesh is
    /// scored by `scorer` and compared with `full_p2s`, the full-precision mesh's mean.
    pub fn fill(&self, row: &mut Row, scorer: &Scorer, full_p2s: Option<f64>) -> Result<()> {
        let p = &self.params;
        row.compact_params = serde_json::json!({
            "rate_tolerance": p.rate_tolerance,
            "normal_bits": self.quant.normal_bits,
            "offset_bits": self.quant.offset_bits,
            "rect_bits": self.quant.rect_bits,
            "zstd_level": p.zstd_level,
        })
        .to_string();
        let voxels = self.voxels.max(1) as f64;
        row.compact_voxels = Some(self.voxels);
        row.compact_bytes = Some(self.bytes.len() as u64);
        row.compact_bytes_per_voxel = Some(self.bytes.len() as f64 / voxels);
        row.points_per_voxel = Some(row.input_points as f64 / voxels);
        row.compact_encode_ms = Some(self.encode_ms);
        row.compact_decode_ms = Some(self.decode_ms);
        row.compact_p2s_mean = scorer.p2s_mean(&self.decoded)?;
        row.compact_compression_bytes = row
            .input_bytes
            .map(|b| b as f64 / self.bytes.len().max(1) as f64);
        row.compact_p2s_ratio = match (row.compact_p2s_mean, full_p2s) {
            (Some(d), Some(f)) if f > 0.0 => Some(d / f),
            _ => None,
        };
        Ok(())
    }
}
