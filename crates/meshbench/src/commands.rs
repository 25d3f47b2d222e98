//! The small subcommands: `info`, `mesh`, `methods`, `datasets`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use mb_core::{Ensemble, MesherSettings};

use crate::interrupt::Stop;
use crate::params;
use crate::paths::{cache_dir, datasets_dir};
use crate::pools::pool;
use crate::registry;
use crate::ReadArgs;

/// Read an input and print the reader's warnings once.
pub fn load(input: &Path, read: &ReadArgs) -> Result<mb_io::Loaded> {
    let t0 = Instant::now();
    let loaded = mb_io::read_input(input, &read.options())?;
    announce(&loaded, &input.display().to_string(), t0);
    Ok(loaded)
}

/// Read several inputs as one ensemble, in order ([`mb_io::read_inputs`]: one local frame, the
/// first input's, placed with the arithmetic of the streamed ingest) and print the warnings once.
pub fn load_all(inputs: &[PathBuf], read: &ReadArgs) -> Result<Ensemble> {
    if inputs.is_empty() {
        bail!("no input given");
    }
    let t0 = Instant::now();
    let loaded = mb_io::read_inputs(inputs, &read.options())?;
    announce(&loaded, &display_inputs(inputs), t0);
    Ok(loaded.ensemble)
}

/// Print a read's warnings and what it read from `what` since `t0`.
fn announce(loaded: &mb_io::Loaded, what: &str, t0: Instant) {
    for w in &loaded.warnings {
        eprintln!("warning: {w}");
    }
    eprintln!(
        "read {} points in {} scan(s) from {what} ({}) in {:.2} s",
        loaded.ensemble.point_count(),
        loaded.ensemble.scans.len(),
        loaded.format,
        t0.elapsed().as_secs_f64()
    );
}

/// The inputs for a message: the path, or the first and how many more.
pub fn display_inputs(inputs: &[PathBuf]) -> String {
    match inputs {
        [one] => one.display().to_string(),
        [first, rest @ ..] => format!("{} and {} more", first.display(), rest.len()),
        [] => String::new(),
    }
}

/// Median nearest-neighbour distance over a seeded sample of at most `max_queries` points: for
/// each sampled point, the distance to the nearest *other* point (0 where the point has a
/// duplicate). `None` for fewer than two points.
pub fn spacing_estimate(ensemble: &Ensemble, max_queries: usize) -> Option<f64> {
    use kiddo::{ImmutableKdTree, SquaredEuclidean};
    let n = ensemble.point_count();
    if n < 2 {
        return None;
    }
    let mut all = Vec::with_capacity(n);
    for s in &ensemble.scans {
        for p in &s.cloud.positions {
            all.push([p.x, p.y, p.z]);
        }
    }
    // The immutable tree takes any number of coincident points; its only construction error is
    // more points than u32 items can number.
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(&all).ok()?;
    let two = std::num::NonZeroUsize::MIN.saturating_add(1);
    let step = (n / max_queries.max(1)).max(1);
    let mut d: Vec<f64> = all
        .iter()
        .step_by(step)
        .filter_map(|q| {
            // The two nearest entries are the query itself (distance 0) and its nearest other
            // point, in either order when they coincide: the larger distance is the answer.
            tree.query(q)
                .nearest_n::<SquaredEuclidean<f64>>(two)
                .execute()
                .iter()
                .map(|nn| nn.distance)
                .max_by(f64::total_cmp)
                .map(f64::sqrt)
        })
        .collect();
    if d.is_empty() {
        return None;
    }
    d.sort_by(f64::total_cmp);
    Some(d[d.len() / 2])
}

/// `meshbench info`.
pub fn info(input: &Path, read: &ReadArgs) -> Result<()> {
    let loaded = load(input, read)?;
    let e = &loaded.ensemble;
    println!("input:       {}", input.display());
    println!("format:      {}", loaded.format);
    println!("scans:       {}", e.scans.len());
    println!("points:      {}", e.point_count());
    if loaded.dropped_nonfinite > 0 {
        println!(
            "dropped:     {} non-finite points",
            loaded.dropped_nonfinite
        );
    }
    if let Some(b) = e.bounds() {
        let x = b.extent();
        println!(
            "bounds:      [{:.3}, {:.3}, {:.3}] .. [{:.3}, {:.3}, {:.3}] m (extent {:.3} x {:.3} x {:.3} m)",
            b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z, x.x, x.y, x.z
        );
    }
    if e.georef_offset.norm() > 0.0 {
        let o = e.georef_offset;
        println!(
            "georef:      world + ({:.3}, {:.3}, {:.3}) m",
            o.x, o.y, o.z
        );
    }
    let attrs = e.attributes().names();
    println!(
        "attributes:  {}",
        if attrs.is_empty() {
            "none".to_string()
        } else {
            attrs.join(", ")
        }
    );
    match spacing_estimate(e, 20_000) {
        Some(s) => println!(
            "spacing:     {:.4} m (median nearest-neighbour distance)",
            s
        ),
        None => println!("spacing:     n/a"),
    }
    if e.scans.len() > 1
        || e.scans
            .first()
            .is_some_and(|s| s.sensor_origin_in_world.is_some())
    {
        for s in &e.scans {
            let o = s
                .sensor_origin_in_world
                .map(|o| format!("({:.3}, {:.3}, {:.3})", o.x, o.y, o.z))
                .unwrap_or_else(|| "unknown".into());
            println!(
                "  {:<12} {:>10} points, sensor at {}",
                s.name,
                s.cloud.len(),
                o
            );
        }
    }
    Ok(())
}

/// Everything `meshbench mesh` needs.
pub struct MeshJob {
    /// Input paths (files or 3DTK folders), read in this order as one ensemble.
    pub inputs: Vec<PathBuf>,
    /// Output mesh path.
    pub output: PathBuf,
    /// Method name.
    pub method: String,
    /// Voxel size in metres.
    pub voxel_size: f64,
    /// How the mesh file is written (ASCII PLY, GLB colours and normals).
    pub write: crate::mesh_file::MeshWriteArgs,
    /// Thread count.
    pub threads: Option<usize>,
    /// Read options.
    pub read: ReadArgs,
    /// Mesher parameter values given on the command line.
    pub params: BTreeMap<String, String>,
}

/// `meshbench mesh`.
pub fn mesh(job: MeshJob) -> Result<()> {
    let Some(factory) = registry::find(&job.method) else {
        bail!(
            "unknown method `{}`; registered methods: {}",
            job.method,
            registry::names()
        );
    };
    // The format and its options are checked before anything is read or meshed; a `.vpz`
    // output is the compact voxel-planes map rather than a mesh.
    let compact_map = crate::compact_out::is_compact_map(&job.output);
    if !compact_map {
        crate::mesh_file::MeshFile::of(&job.output)?;
        job.write.glb_options(Default::default())?;
    }
    let settings = MesherSettings {
        voxel_size: job.voxel_size,
        values: job.params.clone(),
    };
    // Build the mesher before reading, so a bad parameter fails fast.
    let mesher = factory.create(&settings)?;
    // Ctrl-C / SIGTERM stop between steps (a second one stops at once): the output is written
    // completely or not at all.
    let stop = Stop::install()?;
    let pool = pool(job.threads)?;
    if compact_map {
        return pool.install(|| crate::compact_out::write_compact(&job, &settings, &stop));
    }
    let t0 = Instant::now();
    let (out, georef_offset) = match factory.create_streaming(&settings) {
        // Streaming meshers never hold the points: the memory is the map's (guarded as it
        // grows), not the input's.
        Some(streaming) => {
            let streamed = crate::stream_mesh::mesh_streamed(
                &job.inputs,
                &job.read.options(),
                mb_io::DEFAULT_CHUNK_POINTS,
                streaming?,
                job.voxel_size,
                &pool,
                &stop,
            )?;
            let state = streamed
                .output
                .counters
                .get("map_bytes")
                .map_or(String::new(), |b| format!("; map {:.1} MiB", b / 1048576.0));
            eprintln!(
                "streamed {} points in {} scan(s) from {} in {:.2} s ({:.1} M points/s){state}",
                streamed.points,
                streamed.scans,
                display_inputs(&job.inputs),
                streamed.ingest_seconds,
                streamed.points as f64 / streamed.ingest_seconds.max(1e-9) / 1e6
            );
            (streamed.output, streamed.georef_offset)
        }
        None => {
            for input in &job.inputs {
                crate::guard::check_input_memory(
                    input,
                    crate::guard::MESH_BYTES_PER_POINT,
                    "mesh",
                )?;
            }
            let ensemble = load_all(&job.inputs, &job.read)?;
            stop.check()?;
            let out = pool.install(|| mesher.mesh(&ensemble))?;
            (out, ensemble.georef_offset)
        }
    };
    stop.check()?;
    let bytes =
        crate::mesh_file::write_mesh_file(&job.output, &out.mesh, georef_offset, &job.write)?;
    let phases: Vec<String> = out
        .timings
        .phases
        .iter()
        .map(|(n, d)| format!("{n} {:.3} s", d.as_secs_f64()))
        .collect();
    eprintln!(
        "{}: {} vertices, {} triangles in {:.3} s ({}); wrote {} ({} bytes); {:.2} s end to end",
        mesher.name(),
        out.mesh.vertex_count(),
        out.mesh.triangle_count(),
        out.timings.total().as_secs_f64(),
        phases.join(", "),
        job.output.display(),
        bytes,
        t0.elapsed().as_secs_f64()
    );
    eprintln!("parameters: {}", mesher.params());
    Ok(())
}

/// `meshbench convert IN -o OUT`: a mesh from one format to another (by extension), the
/// georeference offset carried over.
pub fn convert(input: &Path, output: &Path, write: &crate::mesh_file::MeshWriteArgs) -> Result<()> {
    crate::mesh_file::MeshFile::of(output)?;
    write.glb_options(Default::default())?;
    let t0 = Instant::now();
    let read = crate::mesh_file::read_mesh_file(input)?;
    let bytes = crate::mesh_file::write_mesh_file(output, &read.mesh, read.georef_offset, write)?;
    eprintln!(
        "{} -> {}: {} vertices, {} triangles, {} bytes in {:.3} s",
        input.display(),
        output.display(),
        read.mesh.vertex_count(),
        read.mesh.triangle_count(),
        bytes,
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

/// `meshbench methods`.
pub fn methods() {
    for f in registry::FACTORIES {
        println!("{}\n    {}", f.name(), f.summary());
        println!("    --voxel-size S   (common to every method, metres)");
        for p in f.params() {
            let kind = match p.kind {
                mb_core::ParamKind::Float => "X".to_string(),
                mb_core::ParamKind::Integer => "N".to_string(),
                mb_core::ParamKind::Bool => "true|false".to_string(),
                mb_core::ParamKind::Choice(c) => c.join("|"),
            };
            println!(
                "    --{} {}   {} (default: {})",
                params::flag_name(p.name),
                kind,
                p.help,
                p.default
            );
        }
        println!();
    }
}

/// `meshbench datasets list`.
pub fn datasets_list(cache: Option<PathBuf>) -> Result<()> {
    let cache = cache_dir(cache);
    let registry = mb_datasets::Registry::load(&datasets_dir())?.with_cache_dir(&cache);
    println!("{:<14} {:<12} description", "name", "state");
    for s in registry.list() {
        println!("{:<14} {:<12} {}", s.name, s.state, s.description);
    }
    println!("\ncache: {}", cache.display());
    Ok(())
}

/// `meshbench datasets fetch NAME`.
pub fn datasets_fetch(name: &str, cache: Option<PathBuf>) -> Result<()> {
    let registry = mb_datasets::Registry::load(&datasets_dir())?;
    let cache = cache_dir(cache);
    let manifest = registry
        .get(name)
        .with_context(|| format!("no dataset named `{name}`"))?;
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} {msg} {bytes}/{total_bytes} {bytes_per_sec} {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_message(format!("fetching {name}"));
    let progress = |done: u64, total: Option<u64>| {
        if let Some(t) = total {
            bar.set_length(t);
        }
        bar.set_position(done);
    };
    let warn = |w: &str| bar.suspend(|| eprintln!("warning: {w}"));
    let path = mb_datasets::fetch_with(manifest, &cache, &progress, &warn)?;
    bar.finish_and_clear();
    println!("{name}: ready in {}", path.display());
    Ok(())
}
