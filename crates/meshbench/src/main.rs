//! `meshbench`: mesh point-cloud ensembles with voxel planes, marching cubes, greedy
//! projection or occupancy cubes, and measure them side by side (speed, point-to-surface
//! error, compression).
//!
//! Subcommands: `info`, `mesh`, `convert`, `map`, `methods`, `datasets`, `eval`, `view`,
//! `sim-compare`. Run `meshbench help <cmd>`.

use meshbench::mesh_file::MeshWriteArgs;
use meshbench::{alloc, commands, eval, interrupt, params, view, ReadArgs};

mod map_cmd;
mod sim_compare;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

#[global_allocator]
static GLOBAL: alloc::CountingAlloc = alloc::CountingAlloc;

#[derive(Parser, Debug)]
#[command(
    name = "meshbench",
    version,
    about = "Mesh point-cloud ensembles (voxel planes, marching cubes, greedy projection, occupancy cubes) and measure them",
    long_about = None
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Describe an input: format, scans, points, bounds, attributes, spacing estimate
    Info {
        /// A point-cloud file (PLY, PCD, XYZ/TXT/CSV, LAS/LAZ) or a 3DTK scan folder
        input: PathBuf,
        #[command(flatten)]
        read: ReadArgs,
    },
    /// Mesh an input with one method and write the mesh (binary PLY by default, or OBJ)
    Mesh {
        /// Point-cloud files or 3DTK scan folders, read in order as one ensemble (several LAS
        /// tiles, a shell glob); voxel planes and occupancy cubes stream them scan by scan
        #[arg(required = true, num_args = 1..)]
        inputs: Vec<PathBuf>,
        /// Output: .ply (binary unless --ascii), .obj, .glb (glTF binary) or .vpz (the compact
        /// voxel-planes map, `--method voxel-planes` only)
        #[arg(short, long)]
        output: PathBuf,
        /// Meshing method (see `meshbench methods`)
        #[arg(short, long, default_value = "voxel-planes")]
        method: String,
        /// Voxel size / grid spacing in metres: the common scale of every method
        #[arg(short = 's', long)]
        voxel_size: f64,
        #[command(flatten)]
        write: MeshWriteArgs,
        /// Worker threads (default: all cores)
        #[arg(long)]
        threads: Option<usize>,
        #[command(flatten)]
        read: ReadArgs,
    },
    /// Convert a mesh between formats by extension: PLY, GLB or a compact voxel-planes map
    /// (.vpz) in; PLY, OBJ or GLB out
    Convert {
        /// The mesh to read (.ply, .glb or .vpz)
        input: PathBuf,
        /// The mesh to write (.ply, .obj or .glb)
        #[arg(short, long)]
        output: PathBuf,
        #[command(flatten)]
        write: MeshWriteArgs,
    },
    /// Voxel-planes maps built, merged and meshed apart (whole or by tile), for schedulers
    /// without Python
    Map {
        #[command(subcommand)]
        action: map_cmd::MapAction,
    },
    /// List the registered meshers and their parameters
    Methods,
    /// List the named datasets, or fetch one
    Datasets {
        #[command(subcommand)]
        action: Option<DatasetAction>,
        /// Dataset cache folder (default: ./cache, or $MESHBENCH_CACHE)
        #[arg(long, global = true)]
        cache: Option<PathBuf>,
    },
    /// Run the evaluation on a named dataset or a path; writes results/<name>/
    Eval(eval::EvalArgs),
    /// Show meshes (PLY, OBJ, GLB) and voxel-planes maps in the report's 3D viewer: writes
    /// one HTML file that opens from the file system, and prints its path
    View(view::ViewArgs),
    /// Compare a simulated cloud with a real one: the statistics that decide how meshers
    /// behave, their total-variation distances, CSV and overlaid plots
    SimCompare(sim_compare::SimCompareArgs),
}

#[derive(Subcommand, Debug)]
enum DatasetAction {
    /// List datasets and their state (default)
    List,
    /// Download, verify and unpack a real dataset into the cache
    Fetch {
        /// Dataset name
        name: String,
    },
}

/// The clap command with the mesher parameter flags added to `mesh` and `eval`.
pub fn command() -> clap::Command {
    Cli::command()
        .mut_subcommand("mesh", params::with_param_args)
        .mut_subcommand("eval", params::with_param_args)
        .mut_subcommand("map", |m| m.mut_subcommand("mesh", params::with_param_args))
}

fn main() -> ExitCode {
    // Catch SIGXFSZ (a file-size limit, `ulimit -f`): its default action kills the process
    // mid-write and leaves the atomic writer's temporary file behind; caught, the write fails
    // with EFBIG ("File too large"), which is reported and cleaned up like a full disk.
    let _ = signal_hook::flag::register(
        signal_hook::consts::SIGXFSZ,
        std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false)),
    );
    let matches = command().get_matches();
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(c) => c,
        Err(e) => e.exit(),
    };
    let sub = matches.subcommand().map(|(_, m)| m);
    // `map mesh` carries its parameter flags one level down.
    let sub = match matches.subcommand() {
        Some(("map", m)) => m.subcommand().map(|(_, m)| m),
        _ => sub,
    };
    let given = sub.map(params::given_values).unwrap_or_default();
    let result = match cli.command {
        Command::Info { input, read } => commands::info(&input, &read),
        Command::Mesh {
            inputs,
            output,
            method,
            voxel_size,
            write,
            threads,
            read,
        } => commands::mesh(commands::MeshJob {
            inputs,
            output,
            method,
            voxel_size,
            write,
            threads,
            read,
            params: given,
        }),
        Command::Convert {
            input,
            output,
            write,
        } => commands::convert(&input, &output, &write),
        Command::Map { action } => map_cmd::run(action, given),
        Command::Methods => {
            commands::methods();
            Ok(())
        }
        Command::Datasets { action, cache } => match action {
            None | Some(DatasetAction::List) => {
                commands::datasets_list(cache).and_then(|()| sim_compare::print_calibrations())
            }
            Some(DatasetAction::Fetch { name }) => commands::datasets_fetch(&name, cache),
        },
        Command::Eval(args) => eval::run(args, given),
        Command::View(args) => view::run(&args),
        Command::SimCompare(args) => sim_compare::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if let Some(interrupt::Interrupted(sig, code)) =
                e.downcast_ref::<interrupt::Interrupted>()
            {
                eprintln!("meshbench: interrupted by {sig}; results written so far are intact");
                return ExitCode::from(*code);
            }
            eprintln!("meshbench: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn command_is_consistent() {
        // Catches duplicate flags between mesher parameters and built-in options.
        command().debug_assert();
    }
}
