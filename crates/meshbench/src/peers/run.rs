//! Running one peer: start its runner on the input, read the `PEER_RESULT` line (phase times of
//! every repeat, parameters) and the mesh it wrote.

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use anyhow::{bail, Context, Result};
use mb_core::{PhaseTimings, TriangleMesh};
use serde::Deserialize;

use super::discover::Tool;
use super::input::PeerInput;
use super::Peer;

/// How a peer is to run.
pub struct PeerJob<'a> {
    /// The peer.
    pub peer: &'a Peer,
    /// Its library's runner.
    pub tool: &'a Tool,
    /// The runner's options (from [`Peer::options`]).
    pub options: super::RunnerOptions,
    /// Worker threads the library may use.
    pub threads: usize,
    /// Timed repeats.
    pub repeats: usize,
    /// Stop repeating once the repeats have taken this many seconds (at least one run).
    pub budget_s: f64,
}

/// What a peer produced.
pub struct PeerRun {
    /// The mesh of the last repeat.
    pub mesh: TriangleMesh,
    /// The phase times of every repeat, in the order the phases ran.
    pub repeats: Vec<PhaseTimings>,
    /// The parameters the runner used, with the library's name and version.
    pub params: serde_json::Value,
}

/// The runner's result line.
#[derive(Deserialize)]
struct ResultLine {
    library: String,
    vertices: usize,
    triangles: usize,
    repeats: Vec<Vec<(String, f64)>>,
    params: serde_json::Value,
}

/// The prefix of the runner's result line.
const RESULT_PREFIX: &str = "PEER_RESULT ";

impl PeerJob<'_> {
    /// Run the peer on `input`; its mesh goes to the input's work folder.
    pub fn run(&self, input: &PeerInput, tag: &str) -> Result<PeerRun> {
        let output = input.work_file(&format!("{tag}.ply"));
        let mut cmd = Command::new(&self.tool.program);
        if let Some(script) = &self.tool.script {
            cmd.arg(script);
        }
        cmd.arg(self.peer.method).arg(input.path()).arg(&output);
        for (key, value) in &self.options {
            cmd.arg(format!("--{key}")).arg(value);
        }
        cmd.args(["--threads", &self.threads.to_string()])
            .args(["--repeats", &self.repeats.to_string()])
            .args(["--budget", &self.budget_s.to_string()])
            .env("OMP_NUM_THREADS", self.threads.to_string());
        let out = cmd
            .output()
            .with_context(|| format!("cannot start {}", self.tool.program.display()))?;
        let stdout = String::from_utf8_lossy(&out.stdout);
        if !out.status.success() {
            let stderr = String::from_utf8_lossy(&out.stderr);
            let said: Vec<&str> = stderr.lines().rev().take(3).collect();
            bail!(
                "{} failed ({}): {}",
                self.peer.name,
                out.status,
                said.into_iter().rev().collect::<Vec<_>>().join(" / ")
            );
        }
        let result = parse_result(&stdout)
            .with_context(|| format!("{}: no usable {RESULT_PREFIX}line", self.peer.name))?;
        let mut mesh = read_mesh(&output, &result)?;
        let degenerate = drop_repeated_index_triangles(&mut mesh);
        let repeats = result
            .repeats
            .iter()
            .map(|phases| {
                let mut t = PhaseTimings::default();
                for (name, seconds) in phases {
                    t.push(name.clone(), Duration::from_secs_f64(seconds.max(0.0)));
                }
                t
            })
            .collect::<Vec<_>>();
        if repeats.is_empty() {
            bail!("{}: the runner reported no repeat", self.peer.name);
        }
        let mut params = serde_json::json!({ "library": result.library });
        if let Some(all) = params.as_object_mut() {
            if let serde_json::Value::Object(used) = result.params {
                all.extend(used);
            }
            if degenerate > 0 {
                all.insert("dropped_repeated_index_triangles".into(), degenerate.into());
            }
        }
        Ok(PeerRun {
            mesh,
            repeats,
            params,
        })
    }
}

/// Remove the triangles that name one vertex twice (zero area; PCL's greedy projection makes a
/// few) and return how many there were.
fn drop_repeated_index_triangles(mesh: &mut TriangleMesh) -> usize {
    let before = mesh.triangles.len();
    mesh.triangles
        .retain(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
    before - mesh.triangles.len()
}

/// The result line among the runner's output.
fn parse_result(stdout: &str) -> Result<ResultLine> {
    let line = stdout
        .lines()
        .rev()
        .find_map(|l| l.strip_prefix(RESULT_PREFIX))
        .context("the runner printed none")?;
    Ok(serde_json::from_str(line)?)
}

/// The runner's mesh, checked against the counts it reported.
fn read_mesh(path: &Path, result: &ResultLine) -> Result<TriangleMesh> {
    let mesh = mb_io::read_mesh_ply(path)?;
    if mesh.vertex_count() != result.vertices || mesh.triangle_count() != result.triangles {
        bail!(
            "{}: the runner reported {} vertices and {} triangles, the file holds {} and {}",
            path.display(),
            result.vertices,
            result.triangles,
            mesh.vertex_count(),
            mesh.triangle_count()
        );
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn the_result_line_is_found_among_library_chatter() {
        let out = "Not enough neighbors are considered\nPEER_RESULT {\"library\":\"PCL 1.13.0\",\"points\":3,\"vertices\":3,\"triangles\":1,\"repeats\":[[[\"normals\",0.5],[\"mesh\",0.25]]],\"params\":{\"mu\":2.5}}\n";
        let r = parse_result(out).unwrap();
        assert_eq!(r.library, "PCL 1.13.0");
        assert_eq!(r.repeats[0][1], ("mesh".to_string(), 0.25));
        assert!(parse_result("nothing here\n").is_err());
        assert!(parse_result("PEER_RESULT {broken\n").is_err());
    }

    #[test]
    fn triangles_naming_a_vertex_twice_are_dropped_and_counted() {
        use mb_core::nalgebra::Point3;
        let mut mesh = TriangleMesh {
            vertices: vec![
                Point3::origin(),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
            ],
            triangles: vec![[0, 1, 2], [0, 0, 1], [2, 1, 2]],
            ..TriangleMesh::default()
        };
        assert_eq!(drop_repeated_index_triangles(&mut mesh), 2);
        assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
        mesh.validate().unwrap();
    }
}
