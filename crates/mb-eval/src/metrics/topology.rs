//! A cheap topology summary of an indexed mesh.

use mb_core::TriangleMesh;
use serde::Serialize;

/// Edge and component counts of an indexed mesh.
///
/// Adjacency is by vertex *index*: vertices at equal positions but with different indices are
/// not welded (a mesher that does not share vertices shows every edge as a boundary edge,
/// which is exactly what this summary should reveal). Triangles repeating an index are counted
/// as degenerate and otherwise ignored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct TopologySummary {
    /// Vertex count.
    pub vertices: usize,
    /// Triangle count.
    pub triangles: usize,
    /// Distinct undirected edges.
    pub edges: usize,
    /// Edges used by exactly one triangle.
    pub boundary_edges: usize,
    /// Edges used by three or more triangles.
    pub non_manifold_edges: usize,
    /// Manifold edges whose two triangles traverse them in the same direction (inconsistent
    /// winding).
    pub inconsistent_edges: usize,
    /// Connected components of triangles (sharing a vertex index).
    pub components: usize,
    /// Vertices used by no triangle.
    pub unreferenced_vertices: usize,
    /// Triangles that repeat a vertex index or have an index out of range.
    pub degenerate_triangles: usize,
}

impl TopologySummary {
    /// True for a closed (watertight), edge-manifold, consistently wound mesh.
    pub fn is_closed_manifold(&self) -> bool {
        self.triangles > 0
            && self.boundary_edges == 0
            && self.non_manifold_edges == 0
            && self.inconsistent_edges == 0
    }
}

/// Summarise the topology of `mesh` (O(T log T): sorts the 3T directed edges).
pub fn topology_summary(mesh: &TriangleMesh) -> TopologySummary {
    let nv = mesh.vertices.len();
    let mut degenerate = 0usize;
    // (min, max, forward?) per directed edge.
    let mut edges: Vec<(u32, u32, bool)> = Vec::with_capacity(mesh.triangles.len() * 3);
    let mut parent: Vec<u32> = (0..nv as u32).collect();
    let mut used = vec![false; nv];
    fn find(parent: &mut [u32], mut x: u32) -> u32 {
        while parent[x as usize] != x {
            let p = parent[x as usize];
            parent[x as usize] = parent[p as usize];
            x = p;
        }
        x
    }
    for t in &mesh.triangles {
        if t.iter().any(|&i| i as usize >= nv) || t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            degenerate += 1;
            continue;
        }
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edges.push((a.min(b), a.max(b), a < b));
            used[a as usize] = true;
        }
        for k in 1..3 {
            let (ra, rb) = (find(&mut parent, t[0]), find(&mut parent, t[k]));
            if ra != rb {
                parent[ra.max(rb) as usize] = ra.min(rb);
            }
        }
    }
    edges.sort_unstable();
    let (mut distinct, mut boundary, mut non_manifold, mut inconsistent) = (0, 0, 0, 0);
    let mut i = 0;
    while i < edges.len() {
        let mut j = i + 1;
        while j < edges.len() && edges[j].0 == edges[i].0 && edges[j].1 == edges[i].1 {
            j += 1;
        }
        distinct += 1;
        match j - i {
            1 => boundary += 1,
            2 => {
                if edges[i].2 == edges[i + 1].2 {
                    inconsistent += 1;
                }
            }
            _ => non_manifold += 1,
        }
        i = j;
    }
    let mut components = 0;
    for v in 0..nv as u32 {
        if used[v as usize] && find(&mut parent, v) == v {
            components += 1;
        }
    }
    TopologySummary {
        vertices: nv,
        triangles: mesh.triangles.len(),
        edges: distinct,
        boundary_edges: boundary,
        non_manifold_edges: non_manifold,
        inconsistent_edges: inconsistent,
        components,
        unreferenced_vertices: used.iter().filter(|u| !**u).count(),
        degenerate_triangles: degenerate,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    /// A closed, consistently wound octahedron.
    fn octahedron() -> TriangleMesh {
        let v = vec![
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(-1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(0.0, -1.0, 0.0),
            Point3::new(0.0, 0.0, 1.0),
            Point3::new(0.0, 0.0, -1.0),
        ];
        let t = vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ];
        TriangleMesh {
            vertices: v,
            triangles: t,
            ..TriangleMesh::default()
        }
    }

    #[test]
    fn closed_and_open_meshes() {
        let o = octahedron();
        let s = topology_summary(&o);
        assert_eq!((s.edges, s.boundary_edges, s.components), (12, 0, 1));
        assert!(s.is_closed_manifold());
        let mut open = o.clone();
        open.triangles.pop();
        let s = topology_summary(&open);
        assert_eq!(s.boundary_edges, 3);
        assert!(!s.is_closed_manifold());
        let mut flipped = o.clone();
        flipped.triangles[0] = [0, 4, 2];
        assert_eq!(topology_summary(&flipped).inconsistent_edges, 3);
        let mut two = o.clone();
        let mut shifted = o.clone();
        shifted.vertices.iter_mut().for_each(|p| p.x += 5.0);
        two.append(&shifted);
        two.vertices.push(Point3::origin());
        two.triangles.push([0, 0, 1]);
        let s = topology_summary(&two);
        assert_eq!(
            (
                s.components,
                s.unreferenced_vertices,
                s.degenerate_triangles
            ),
            (2, 1, 1)
        );
        // A fin: a third triangle on edge (0, 2).
        let mut fin = o;
        fin.vertices.push(Point3::new(1.0, 1.0, 1.0));
        fin.triangles.push([0, 2, 6]);
        assert_eq!(topology_summary(&fin).non_manifold_edges, 1);
    }
}
