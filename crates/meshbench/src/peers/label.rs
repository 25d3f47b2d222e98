//! How tables and plots name a row's method: a peer with the parameters it ran with (its
//! [`Peer::label_keys`](super::Peer::label_keys), read from the runner's result line stored in
//! the row's `params`), one of our meshers by its name alone.

/// The parameters that label `method`'s row, e.g. `cell=0.4, iso=0.34, radius=0.8`, or `None`
/// for our meshers (and for a peer whose parameters are not a JSON object, e.g. a failed run).
pub fn parameters(method: &str, params: &str) -> Option<String> {
    let peer = super::find(method)?;
    let values: serde_json::Map<String, serde_json::Value> = serde_json::from_str(params).ok()?;
    let shown: Vec<String> = peer
        .label_keys
        .iter()
        .filter_map(|k| values.get(*k).map(|v| format!("{k}={v}")))
        .collect();
    (!shown.is_empty()).then(|| shown.join(", "))
}

/// `method` with its labelling parameters in brackets, for a table cell.
pub fn inline(method: &str, params: &str) -> String {
    match parameters(method, params) {
        Some(p) => format!("{method} ({p})"),
        None => method.to_string(),
    }
}

/// `method` over lines of at most `width` characters (broken after hyphens), its labelling
/// parameters one per line below, for a plot's category under its bars.
pub fn stacked(method: &str, params: &str, width: usize) -> String {
    let mut lines: Vec<String> = vec![String::new()];
    for (i, part) in method.split('-').enumerate() {
        let piece = if i == 0 {
            part.to_string()
        } else {
            format!("-{part}")
        };
        let last = lines.len() - 1;
        if !lines[last].is_empty() && lines[last].len() + piece.len() > width {
            lines[last].push('-');
            lines.push(piece.trim_start_matches('-').to_string());
        } else {
            lines[last].push_str(&piece);
        }
    }
    if let Some(p) = parameters(method, params) {
        lines.extend(p.split(", ").map(String::from));
    }
    lines.join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    const VTK_PARAMS: &str = r#"{"cell":0.4,"contour":"vtkMarchingCubes","grid":[208,184,59],"iso":0.34,"library":"VTK 9.1.0","radius":0.8,"threads":2}"#;

    #[test]
    fn peers_are_labelled_with_their_parameters_and_ours_by_name() {
        assert_eq!(
            inline("vtk-unsigned-distance", VTK_PARAMS),
            "vtk-unsigned-distance (cell=0.4, iso=0.34, radius=0.8)"
        );
        assert_eq!(
            inline("marching-cubes", r#"{"grid_spacing":0.4,"iso":0.34}"#),
            "marching-cubes"
        );
        assert_eq!(inline("vtk-unsigned-distance", ""), "vtk-unsigned-distance");
    }

    #[test]
    fn stacked_labels_break_long_names_after_hyphens() {
        assert_eq!(
            stacked("vtk-unsigned-distance", VTK_PARAMS, 13),
            "vtk-unsigned-\ndistance\ncell=0.4\niso=0.34\nradius=0.8"
        );
        assert_eq!(
            stacked("pcl-marching-cubes-hoppe", "{}", 13),
            "pcl-marching-\ncubes-hoppe"
        );
        assert_eq!(stacked("voxel-planes", "{}", 13), "voxel-planes");
        assert_eq!(
            stacked("greedy-projection", "{}", 13),
            "greedy-\nprojection"
        );
    }
}
