//! A tiny PLY reader/writer for the examples and tests (mb-io is the real one).
#![allow(dead_code)]

use std::io::{BufRead, BufReader, Read, Write};

use anyhow::{bail, Context, Result};
use nalgebra::Point3;

/// Read the vertex positions of a PLY file (ascii or binary_little_endian).
pub fn read_points(path: &std::path::Path) -> Result<Vec<Point3<f64>>> {
    Ok(read_mesh(path)?.0)
}

/// Vertex positions and triangles.
pub type Mesh = (Vec<Point3<f64>>, Vec<[u32; 3]>);

/// Read vertex positions and (binary only) triangles `uchar/int` of a PLY file.
pub fn read_mesh(path: &std::path::Path) -> Result<Mesh> {
    let f = std::fs::File::open(path).with_context(|| format!("open {}", path.display()))?;
    let mut r = BufReader::new(f);
    let mut line = String::new();
    let mut format = String::new();
    let mut n_vertex = 0usize;
    let mut in_vertex = false;
    let mut props: Vec<(String, String)> = Vec::new();
    let mut n_face = 0usize;
    loop {
        line.clear();
        if r.read_line(&mut line)? == 0 {
            bail!("{}: header ended early", path.display());
        }
        let t: Vec<&str> = line.split_whitespace().collect();
        match t.as_slice() {
            ["format", f, ..] => format = f.to_string(),
            ["element", name, n] => {
                in_vertex = *name == "vertex";
                if in_vertex {
                    n_vertex = n.parse()?;
                } else if *name == "face" {
                    n_face = n.parse()?;
                }
            }
            ["property", "list", ..] if in_vertex => bail!("list property in vertex element"),
            ["property", ty, name] if in_vertex => props.push((ty.to_string(), name.to_string())),
            ["end_header"] => break,
            _ => {}
        }
    }
    let pos = |n: &str| props.iter().position(|p| p.1 == n);
    let (ix, iy, iz) = match (pos("x"), pos("y"), pos("z")) {
        (Some(a), Some(b), Some(c)) => (a, b, c),
        _ => bail!("vertex element lacks x/y/z"),
    };
    let mut out = Vec::with_capacity(n_vertex);
    if format == "ascii" {
        for _ in 0..n_vertex {
            line.clear();
            r.read_line(&mut line)?;
            let v: Vec<f64> = line
                .split_whitespace()
                .map(|s| s.parse::<f64>())
                .collect::<Result<_, _>>()?;
            out.push(Point3::new(v[ix], v[iy], v[iz]));
        }
    } else if format == "binary_little_endian" {
        let size = |ty: &str| -> Result<usize> {
            Ok(match ty {
                "char" | "uchar" | "int8" | "uint8" => 1,
                "short" | "ushort" | "int16" | "uint16" => 2,
                "int" | "uint" | "float" | "int32" | "uint32" | "float32" => 4,
                "double" | "float64" => 8,
                _ => bail!("unknown PLY type {ty}"),
            })
        };
        let sizes: Vec<usize> = props.iter().map(|p| size(&p.0)).collect::<Result<_>>()?;
        let stride: usize = sizes.iter().sum();
        let mut buf = vec![0u8; stride];
        let offs: Vec<usize> = sizes
            .iter()
            .scan(0, |acc, s| {
                let o = *acc;
                *acc += s;
                Some(o)
            })
            .collect();
        let get = |buf: &[u8], i: usize| -> f64 {
            let o = offs[i];
            match props[i].0.as_str() {
                "float" | "float32" => {
                    f32::from_le_bytes([buf[o], buf[o + 1], buf[o + 2], buf[o + 3]]) as f64
                }
                "double" | "float64" => {
                    let mut b = [0u8; 8];
                    b.copy_from_slice(&buf[o..o + 8]);
                    f64::from_le_bytes(b)
                }
                _ => 0.0,
            }
        };
        for _ in 0..n_vertex {
            r.read_exact(&mut buf)?;
            out.push(Point3::new(get(&buf, ix), get(&buf, iy), get(&buf, iz)));
        }
        let mut tris = Vec::with_capacity(n_face);
        let mut fb = [0u8; 13];
        for _ in 0..n_face {
            r.read_exact(&mut fb)?;
            if fb[0] != 3 {
                bail!("only triangles (uchar count, int indices) are supported");
            }
            let g = |o: usize| u32::from_le_bytes([fb[o], fb[o + 1], fb[o + 2], fb[o + 3]]);
            tris.push([g(1), g(5), g(9)]);
        }
        return Ok((out, tris));
    } else {
        bail!("unsupported PLY format {format}");
    }
    Ok((out, Vec::new()))
}

/// Write points as a binary PLY (float xyz).
pub fn write_points(path: &std::path::Path, pts: &[Point3<f64>]) -> Result<()> {
    write_mesh(path, pts, &[])
}

/// Write a binary little-endian PLY mesh (float xyz, uchar/int faces).
pub fn write_mesh(path: &std::path::Path, pts: &[Point3<f64>], tris: &[[u32; 3]]) -> Result<()> {
    let f = std::fs::File::create(path).with_context(|| format!("create {}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    write!(
        w,
        "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
        pts.len()
    )?;
    if !tris.is_empty() {
        write!(
            w,
            "element face {}\nproperty list uchar int vertex_indices\n",
            tris.len()
        )?;
    }
    writeln!(w, "end_header")?;
    for p in pts {
        for c in [p.x, p.y, p.z] {
            w.write_all(&(c as f32).to_le_bytes())?;
        }
    }
    for t in tris {
        w.write_all(&[3u8])?;
        for &i in t {
            w.write_all(&(i as i32).to_le_bytes())?;
        }
    }
    w.flush()?;
    Ok(())
}

/// Read a 3DTK `uos` scan (centimetres, left-handed, y up) as metric right-handed z-up points
/// (x = z/100, y = -x/100, z = y/100; identity pose).
pub fn read_uos(path: &std::path::Path) -> Result<Vec<Point3<f64>>> {
    let text = std::fs::read_to_string(path).with_context(|| format!("read {}", path.display()))?;
    let mut out = Vec::new();
    for line in text.lines() {
        let v: Vec<f64> = line
            .split_whitespace()
            .take(3)
            .filter_map(|s| s.parse().ok())
            .collect();
        if v.len() == 3 && v.iter().all(|c| c.is_finite()) {
            out.push(Point3::new(v[2] / 100.0, -v[0] / 100.0, v[1] / 100.0));
        }
    }
    Ok(out)
}
