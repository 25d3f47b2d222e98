//! `meshbench view FILE...`: meshes and maps in the report's 3D viewer, as one HTML file that
//! opens from the file system. PLY (a mesh, or a point cloud shown as points), OBJ, GLB and
//! voxel-planes map files (meshed with the default parameters) are read; each file is one view.

pub mod obj;

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Args;
use mb_core::{PhaseTimings, TriangleMesh};
use mb_report_html::{preview, Scene, ViewMesh, ViewPoints};

/// The options of `meshbench view`.
#[derive(Args, Debug, Clone)]
pub struct ViewArgs {
    /// Meshes (PLY, OBJ, GLB), voxel-planes map files or point-cloud PLYs, one view each
    #[arg(required = true, num_args = 1..)]
    pub files: Vec<PathBuf>,
    /// The page to write (default: view.html beside the first file)
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Open the page with xdg-open once written
    #[arg(long)]
    pub open: bool,
    /// Triangles per mesh at most; a larger mesh is shown as a preview (vertex clustering)
    #[arg(long, default_value_t = 2_000_000)]
    pub max_triangles: usize,
}

/// One file as the viewer shows it.
enum Shown {
    Mesh(TriangleMesh),
    Points(mb_core::PointCloud),
}

/// Run `meshbench view`.
pub fn run(args: &ViewArgs) -> Result<()> {
    let mut meshes = Vec::new();
    let mut points: Option<ViewPoints> = None;
    for path in &args.files {
        let name = path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        match load(path)? {
            Shown::Mesh(mesh) => {
                let shown = preview(&mesh, args.max_triangles);
                let mut view = ViewMesh {
                    name,
                    full_triangles: mesh.triangle_count(),
                    ..ViewMesh::default()
                };
                if shown.mesh.triangle_count() < mesh.triangle_count() {
                    view.note = Some(format!(
                        "preview: {} of {} triangles (vertex clustering; --max-triangles raises the cap)",
                        shown.mesh.triangle_count(),
                        mesh.triangle_count()
                    ));
                }
                view.mesh = shown.mesh;
                meshes.push(view);
            }
            Shown::Points(cloud) => {
                let step = cloud.len().div_ceil(1_000_000).max(1);
                let p = points.get_or_insert_with(ViewPoints::default);
                if !p.positions.is_empty() {
                    bail!(
                        "{}: only one point cloud can be shown as the overlay",
                        path.display()
                    );
                }
                p.positions = cloud.positions.iter().step_by(step).copied().collect();
                for (n, v) in [
                    ("temperature", &cloud.temperature),
                    ("intensity", &cloud.intensity),
                ] {
                    if let Some(v) = v {
                        p.scalars
                            .push((n.into(), v.iter().step_by(step).copied().collect()));
                    }
                }
                p.colors = cloud
                    .color
                    .as_ref()
                    .map(|c| c.iter().step_by(step).copied().collect());
            }
        }
    }
    if meshes.is_empty() {
        bail!("no mesh among the files: `meshbench view` shows meshes, with at most one point cloud as an overlay");
    }
    let title = if args.files.len() == 1 {
        format!("meshbench view: {}", args.files[0].display())
    } else {
        format!("meshbench view: {} files", args.files.len())
    };
    let scene = Scene {
        title: title.clone(),
        meshes,
        points,
    };
    let out = args.output.clone().unwrap_or_else(|| {
        args.files[0]
            .parent()
            .unwrap_or_else(|| Path::new("."))
            .join("view.html")
    });
    let listing: Vec<String> = args
        .files
        .iter()
        .map(|f| {
            format!(
                "<code>{}</code>",
                mb_report_html::escape(&f.display().to_string())
            )
        })
        .collect();
    let body = format!(
        "<h1>meshbench view</h1>\n<p>{}</p>\n{}",
        listing.join(", "),
        scene.to_html()?
    );
    let bytes = mb_report_html::write_page(&out, &title, &body)?;
    println!("{}", out.display());
    eprintln!("view: {} bytes", bytes);
    if args.open {
        let status = std::process::Command::new("xdg-open")
            .arg(&out)
            .status()
            .context("cannot run xdg-open (set a default browser, or open the file by hand)")?;
        if !status.success() {
            bail!("xdg-open {} failed ({status})", out.display());
        }
    }
    Ok(())
}

/// Read one file by its first bytes or its extension.
fn load(path: &Path) -> Result<Shown> {
    let mut head = [0u8; 8];
    {
        use std::io::Read as _;
        let mut f =
            std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
        let n = f
            .read(&mut head)
            .with_context(|| format!("cannot read {}", path.display()))?;
        if n < head.len() {
            head[n..].fill(0);
        }
    }
    if &head == mb_voxel_planes::io::MAGIC {
        let map = mb_voxel_planes::VoxelMap::load(path)?;
        let (mesh, _, _) = map.triangle_mesh_timed(
            &mb_voxel_planes::MeshParams::default(),
            &mut PhaseTimings::default(),
        );
        return Ok(Shown::Mesh(mesh));
    }
    if &head[..4] == b"glTF" {
        return mb_gltf::read_glb(path).map(Shown::Mesh).map_err(Into::into);
    }
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "obj" => obj::read(path).map(Shown::Mesh),
        "ply" => {
            let mesh = mb_io::read_mesh_ply(path);
            if let Ok(m) = &mesh {
                if m.triangle_count() > 0 {
                    return mesh.map(Shown::Mesh).map_err(Into::into);
                }
            }
            // a PLY without faces: its points
            match mb_io::read_input(path, &mb_io::ReadOptions::default()) {
                Ok(loaded) if loaded.ensemble.point_count() > 0 => {
                    Ok(Shown::Points(loaded.ensemble.merged_cloud()))
                }
                _ => Err(mesh.err().map_or_else(
                    || anyhow::anyhow!("{}: neither faces nor points", path.display()),
                    Into::into,
                )),
            }
        }
        _ => bail!(
            "{}: not a mesh this command reads (PLY, OBJ, GLB or a voxel-planes map file)",
            path.display()
        ),
    }
}
