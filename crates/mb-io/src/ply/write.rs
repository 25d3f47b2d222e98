//! The PLY writers of whole meshes and clouds (binary little-endian or ascii).

use std::io::Write;
use std::path::Path;

use mb_core::{PointCloud, TriangleMesh};
use nalgebra::Vector3;

use crate::error::IoError;
use crate::ply::records_writer::write_records;

/// `comment georef_offset X Y Z` when the offset is non-zero.
fn georef_comment(georef: &Vector3<f64>) -> String {
    if georef.iter().any(|v| *v != 0.0) {
        format!(
            "comment georef_offset {} {} {}\n",
            georef.x, georef.y, georef.z
        )
    } else {
        String::new()
    }
}

/// The first lines of every PLY the writers make: magic, format, who wrote it, the georef
/// comment.
pub(crate) fn header_start(binary: bool, georef: &Vector3<f64>) -> String {
    let mut hdr = String::from("ply\n");
    hdr += if binary {
        "format binary_little_endian 1.0\n"
    } else {
        "format ascii 1.0\n"
    };
    hdr += "comment written by meshbench mb-io (metres, right-handed, z up)\n";
    hdr += &georef_comment(georef);
    hdr
}

/// A PLY property name without blanks.
fn clean_name(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| if c.is_whitespace() { '_' } else { c })
        .collect();
    if s.is_empty() {
        "scalar".into()
    } else {
        s
    }
}

/// Check a mesh before writing.
pub(crate) fn check_mesh(path: &Path, mesh: &TriangleMesh) -> Result<(), IoError> {
    let bad = |message: String| IoError::InvalidData {
        path: path.to_path_buf(),
        message,
    };
    let nv = mesh.vertices.len();
    if let Some(i) = mesh
        .vertices
        .iter()
        .position(|p| !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()))
    {
        return Err(bad(format!("vertex {i} is not finite")));
    }
    for (t, tri) in mesh.triangles.iter().enumerate() {
        if let Some(&i) = tri.iter().find(|&&i| i as usize >= nv) {
            return Err(bad(format!(
                "triangle {t} refers to vertex {i} but the mesh has {nv} vertices"
            )));
        }
    }
    let nt = mesh.triangles.len();
    let mut lens: Vec<(String, usize)> = Vec::new();
    if let Some(n) = &mesh.face_normals {
        lens.push(("face_normals".into(), n.len()));
    }
    if let Some(c) = &mesh.face_colors {
        lens.push(("face_colors".into(), c.len()));
    }
    for s in &mesh.face_scalars {
        lens.push((s.name.clone(), s.values.len()));
    }
    for (name, len) in lens {
        if len != nt {
            return Err(bad(format!(
                "face attribute '{name}' has {len} values for {nt} triangles"
            )));
        }
    }
    Ok(())
}

/// Write a mesh as PLY.
pub(crate) fn write_mesh<W: Write + Send>(
    w: &mut W,
    mesh: &TriangleMesh,
    binary: bool,
    georef: &Vector3<f64>,
) -> std::io::Result<()> {
    let idx_type = if mesh.vertices.len() > i32::MAX as usize {
        "uint"
    } else {
        "int"
    };
    let mut hdr = header_start(binary, georef);
    hdr += &format!(
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
        mesh.vertices.len()
    );
    hdr += &format!(
        "element face {}\nproperty list uchar {idx_type} vertex_indices\n",
        mesh.triangles.len()
    );
    if mesh.face_normals.is_some() {
        hdr += "property float nx\nproperty float ny\nproperty float nz\n";
    }
    if mesh.face_colors.is_some() {
        hdr += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    }
    for s in &mesh.face_scalars {
        hdr += &format!("property float {}\n", clean_name(&s.name));
    }
    hdr += "end_header\n";
    w.write_all(hdr.as_bytes())?;
    if binary {
        write_records(w, mesh.vertices.len(), |i, out| {
            let p = &mesh.vertices[i];
            for c in [p.x, p.y, p.z] {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        })?;
        write_records(w, mesh.triangles.len(), |t, out| {
            out.push(3);
            for &i in &mesh.triangles[t] {
                out.extend_from_slice(&i.to_le_bytes());
            }
            if let Some(n) = &mesh.face_normals {
                for c in [n[t].x, n[t].y, n[t].z] {
                    out.extend_from_slice(&c.to_le_bytes());
                }
            }
            if let Some(c) = &mesh.face_colors {
                out.extend_from_slice(&c[t]);
            }
            for s in &mesh.face_scalars {
                out.extend_from_slice(&s.values[t].to_le_bytes());
            }
        })?;
    } else {
        for p in &mesh.vertices {
            writeln!(w, "{} {} {}", p.x as f32, p.y as f32, p.z as f32)?;
        }
        for (t, tri) in mesh.triangles.iter().enumerate() {
            write!(w, "3 {} {} {}", tri[0], tri[1], tri[2])?;
            if let Some(n) = &mesh.face_normals {
                write!(w, " {} {} {}", n[t].x, n[t].y, n[t].z)?;
            }
            if let Some(c) = &mesh.face_colors {
                write!(w, " {} {} {}", c[t][0], c[t][1], c[t][2])?;
            }
            for s in &mesh.face_scalars {
                write!(w, " {}", s.values[t])?;
            }
            writeln!(w)?;
        }
    }
    Ok(())
}

/// Check a cloud before writing.
pub(crate) fn check_cloud(path: &Path, cloud: &PointCloud) -> Result<(), IoError> {
    cloud.validate().map_err(|e| IoError::InvalidData {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// Write a cloud as PLY (positions as float32 plus the attributes present).
pub(crate) fn write_cloud<W: Write>(
    w: &mut W,
    cloud: &PointCloud,
    binary: bool,
    georef: &Vector3<f64>,
) -> std::io::Result<()> {
    let mut hdr = header_start(binary, georef);
    hdr += &format!(
        "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
        cloud.len()
    );
    if cloud.intensity.is_some() {
        hdr += "property float intensity\n";
    }
    if cloud.temperature.is_some() {
        hdr += "property float temperature\n";
    }
    if cloud.color.is_some() {
        hdr += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    }
    if cloud.normals.is_some() {
        hdr += "property float nx\nproperty float ny\nproperty float nz\n";
    }
    hdr += "end_header\n";
    w.write_all(hdr.as_bytes())?;
    let mut rec: Vec<u8> = Vec::with_capacity(64);
    let mut txt = String::with_capacity(128);
    for (i, p) in cloud.positions.iter().enumerate() {
        let mut floats: [f32; 8] = [0.0; 8];
        let mut nf = 0;
        let mut put = |v: f32| {
            floats[nf] = v;
            nf += 1;
        };
        put(p.x as f32);
        put(p.y as f32);
        put(p.z as f32);
        if let Some(v) = &cloud.intensity {
            put(v[i]);
        }
        if let Some(v) = &cloud.temperature {
            put(v[i]);
        }
        let color = cloud.color.as_ref().map(|c| c[i]);
        let normal = cloud.normals.as_ref().map(|n| n[i]);
        if binary {
            rec.clear();
            for f in &floats[..nf] {
                rec.extend_from_slice(&f.to_le_bytes());
            }
            if let Some(c) = color {
                rec.extend_from_slice(&c);
            }
            if let Some(n) = normal {
                for f in [n.x, n.y, n.z] {
                    rec.extend_from_slice(&f.to_le_bytes());
                }
            }
            w.write_all(&rec)?;
        } else {
            use std::fmt::Write as _;
            txt.clear();
            for (k, f) in floats[..nf].iter().enumerate() {
                let _ = write!(txt, "{}{f}", if k == 0 { "" } else { " " });
            }
            if let Some(c) = color {
                let _ = write!(txt, " {} {} {}", c[0], c[1], c[2]);
            }
            if let Some(n) = normal {
                let _ = write!(txt, " {} {} {}", n.x, n.y, n.z);
            }
            txt.push('\n');
            w.write_all(txt.as_bytes())?;
        }
    }
    Ok(())
}
