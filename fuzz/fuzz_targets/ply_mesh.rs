//! PLY meshes (peer outputs) through `read_mesh_ply`: any PLY bytes; a successful read must
//! give a mesh that passes `TriangleMesh::validate` (indices in range).
#![no_main]
use libfuzzer_sys::fuzz_target;
use meshbench_fuzz::put;

fuzz_target!(|data: &[u8]| {
    let p = put("mesh.ply", data);
    if let Ok(m) = mb_io::read_mesh_ply(&p) {
        for t in &m.triangles {
            for &i in t {
                assert!((i as usize) < m.vertices.len(), "index {i} out of range");
            }
        }
    }
});
