//! `VoxelMap.insert_file`: an input streamed straight into a map, chunk by chunk, without a
//! Python array per chunk.
//!
//! The points are those `meshbench.read_chunks` yields with the same arguments (the same
//! readers, shift, sensor origins and attributes, colour included), so inserting its chunks
//! with `keep=False` builds the same map. The chunk buffers are reused
//! ([`PointStream::recycle`]): a worker of a distributed build ingests at the speed of one
//! process even where the allocator returns freed memory at once (Dask's workers run with
//! `MALLOC_TRIM_THRESHOLD_=65536`, which made a fresh array per chunk cost a third more time).

use std::path::Path;

use mb_io::{IoError, PointStream, ReadOptions, StreamItem};
use mb_voxel_planes::{IncrementalMap, PointAttributes, VoxelMapError};
use nalgebra::{Point3, Vector3};
use pyo3::prelude::*;

use crate::chunks::shift_chunk;
use crate::errors::{io_error, map_error};
use crate::interrupt::detached;
use crate::voxel_map::PREFIX;

/// What went wrong while streaming a file into the map.
enum IngestError {
    Read(IoError),
    /// A map error at point `first` of scan `scan` of the input.
    Map {
        scan: String,
        first: usize,
        error: VoxelMapError,
    },
}

/// What an ingest read: points inserted and points dropped for a non-finite coordinate.
pub struct Ingested {
    pub points: u64,
    pub dropped: usize,
}

/// Stream `path` into `map` in chunks of `chunk_points` (GIL released). `shift` is the
/// local origin to subtract: `None` decides it from the first point as `meshbench.read`
/// does, `Some(None)` subtracts nothing.
pub fn insert_file(
    py: Python<'_>,
    map: &mut IncrementalMap,
    path: &Path,
    options: &ReadOptions,
    chunk_points: usize,
    shift: Option<Option<Vector3<f64>>>,
) -> PyResult<Ingested> {
    let result = detached(py, || stream_into(map, path, options, chunk_points, shift));
    // The map outlives the call; the grouping arrays of its shuffled chunks need not.
    map.release_insert_buffers();
    let result = result?;
    result.map_err(|e| match e {
        IngestError::Read(e) => io_error(e),
        IngestError::Map { scan, first, error } => map_error(
            error,
            &format!(
                "{PREFIX}{}: scan {scan:?}, chunk from point {first}: ",
                path.display()
            ),
        ),
    })
}

fn stream_into(
    map: &mut IncrementalMap,
    path: &Path,
    options: &ReadOptions,
    chunk_points: usize,
    mut shift: Option<Option<Vector3<f64>>>,
) -> Result<Ingested, IngestError> {
    let mut stream = PointStream::open(path, options, chunk_points).map_err(IngestError::Read)?;
    let mut scan = (String::new(), None::<Point3<f64>>);
    let mut done = Ingested {
        points: 0,
        dropped: 0,
    };
    while let Some(item) = stream.next() {
        let chunk = match item.map_err(IngestError::Read)? {
            StreamItem::Scan(info) => {
                scan = (info.name, info.sensor_origin_in_world);
                continue;
            }
            StreamItem::Chunk(chunk) => chunk,
        };
        done.dropped += chunk.dropped_nonfinite;
        let mut cloud = chunk.cloud;
        if cloud.is_empty() {
            continue;
        }
        let (_, origin) = shift_chunk(&mut shift, &mut cloud.positions, scan.1);
        map.insert(&cloud.positions, origin, PointAttributes::of_cloud(&cloud))
            .map_err(|error| IngestError::Map {
                scan: scan.0.clone(),
                first: chunk.first_point,
                error,
            })?;
        done.points += cloud.positions.len() as u64;
        stream.recycle(cloud);
    }
    Ok(done)
}
