//! Face colours from the input points' RGB: each face takes the colour of the input point
//! nearest to its centroid (ties to the lowest point index, so the result does not depend
//! on the tree's layout or the thread count).

use mb_core::{MeshError, Rgb, TriangleMesh};
use rayon::prelude::*;

use crate::field::{build_tree, nearest_lowest_item};

/// One colour per face of `mesh`: the colour of the point of `points` nearest to the face's
/// centroid (`colors[i]` is point `i`'s). `None` for a mesh without triangles or no points.
///
/// # Errors
/// [`MeshError::ResourceLimit`] for more points than the k-d tree can index.
pub(crate) fn nearest_point_colors(
    mesh: &TriangleMesh,
    points: &[[f64; 3]],
    colors: &[Rgb],
) -> Result<Option<Vec<Rgb>>, MeshError> {
    if mesh.triangles.is_empty() {
        return Ok(None);
    }
    let Some(tree) = build_tree(points)? else {
        return Ok(None);
    };
    Ok(Some(
        (0..mesh.triangle_count())
            .into_par_iter()
            .map(|t| {
                let [a, b, c] = mesh.triangle(t);
                let m = (a.coords + b.coords + c.coords) / 3.0;
                let (_, i) = nearest_lowest_item(&tree, &[m.x, m.y, m.z]);
                colors[i as usize]
            })
            .collect(),
    ))
}
