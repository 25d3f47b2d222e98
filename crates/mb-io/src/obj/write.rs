//! Wavefront OBJ writer.

use std::io::Write;

use mb_core::TriangleMesh;
use nalgebra::Vector3;

/// Write `v` lines (f64, shortest round-trip form), one `vn` per face and `f a//n b//n c//n`.
pub(crate) fn write_mesh<W: Write>(
    w: &mut W,
    mesh: &TriangleMesh,
    georef: &Vector3<f64>,
) -> std::io::Result<()> {
    writeln!(
        w,
        "# written by meshbench mb-io (metres, right-handed, z up)"
    )?;
    if georef.iter().any(|v| *v != 0.0) {
        writeln!(w, "# georef_offset {} {} {}", georef.x, georef.y, georef.z)?;
    }
    writeln!(
        w,
        "# {} vertices, {} triangles",
        mesh.vertices.len(),
        mesh.triangles.len()
    )?;
    for p in &mesh.vertices {
        writeln!(w, "v {} {} {}", p.x, p.y, p.z)?;
    }
    let computed;
    let normals = match &mesh.face_normals {
        Some(n) => n,
        None => {
            computed = mesh.computed_face_normals();
            &computed
        }
    };
    for n in normals {
        writeln!(w, "vn {} {} {}", n.x, n.y, n.z)?;
    }
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let n = t + 1;
        writeln!(
            w,
            "f {}//{n} {}//{n} {}//{n}",
            tri[0] + 1,
            tri[1] + 1,
            tri[2] + 1
        )?;
    }
    Ok(())
}
