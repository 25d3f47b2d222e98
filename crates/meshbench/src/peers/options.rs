//! The peers' runner options at a voxel size, taken from the resolved parameters of the mesher
//! of ours each peer stands beside (with the command line's values for it), so a peer is
//! configured like ours wherever its library allows.

use std::collections::BTreeMap;

use anyhow::{anyhow, Context, Result};
use mb_core::MesherSettings;
use serde_json::Value;

use crate::{params, registry};

/// A runner's options: `--key value` pairs, keys without the dashes.
pub type RunnerOptions = Vec<(&'static str, String)>;

/// The scale a peer runs at: the voxel size and the mesher parameters given on the command line.
pub struct Scale<'a> {
    /// Voxel size in metres.
    pub voxel_size: f64,
    /// Mesher parameter values given on the command line.
    pub given: &'a BTreeMap<String, String>,
}

impl<'a> Scale<'a> {
    /// The scale of voxel size `voxel_size` with the command line's values `given`.
    pub fn new(voxel_size: f64, given: &'a BTreeMap<String, String>) -> Self {
        Self { voxel_size, given }
    }

    /// The resolved parameters of our mesher `name` at this scale, with `fixed` values on top
    /// of the command line's.
    fn ours(&self, name: &str, fixed: &[(&str, &str)]) -> Result<Value> {
        let factory = registry::find(name).with_context(|| format!("no mesher `{name}`"))?;
        let mut settings = MesherSettings {
            voxel_size: self.voxel_size,
            values: params::values_for(factory, self.given),
        };
        for (k, v) in fixed {
            settings.values.insert((*k).to_string(), (*v).to_string());
        }
        Ok(factory.create(&settings)?.params())
    }
}

/// The value of `key` in resolved parameters, as runner option text.
fn text(params: &Value, key: &str) -> Result<String> {
    match params.get(key) {
        Some(Value::Number(n)) => Ok(n.to_string()),
        Some(Value::Bool(b)) => Ok(if *b { "1" } else { "0" }.to_string()),
        Some(Value::String(s)) => Ok(s.clone()),
        _ => Err(anyhow!("resolved parameters lack `{key}`: {params}")),
    }
}

/// A length in metres as option text.
fn metres(v: f64) -> String {
    format!("{v}")
}

/// PCL greedy projection: our greedy projection's parameters.
pub fn pcl_greedy_projection(scale: &Scale<'_>) -> Result<RunnerOptions> {
    let p = scale.ours("greedy-projection", &[])?;
    Ok(vec![
        ("normal-k", text(&p, "normal_k")?),
        ("search-radius", text(&p, "search_radius")?),
        ("mu", text(&p, "mu")?),
        ("max-nn", text(&p, "maximum_nearest_neighbors")?),
        ("max-surface-angle", text(&p, "maximum_surface_angle")?),
        ("min-angle", text(&p, "minimum_angle")?),
        ("max-angle", text(&p, "maximum_angle")?),
        ("normal-consistency", text(&p, "normal_consistency")?),
    ])
}

/// The largest dense grid PCL's marching cubes is given: it visits every cell with a
/// nearest-neighbour query on one thread (10 M cells took 17 minutes on the 2-core VM).
pub const PCL_MAX_CELLS: u64 = 3_000_000;

/// PCL marching cubes (Hoppe): our signed marching cubes' grid, iso, band and normals.
pub fn pcl_marching_cubes_hoppe(scale: &Scale<'_>) -> Result<RunnerOptions> {
    let p = scale.ours("marching-cubes", &[("field", "signed")])?;
    Ok(vec![
        ("cell", text(&p, "grid_spacing")?),
        ("iso", text(&p, "iso")?),
        ("dist-ignore", text(&p, "max_distance")?),
        ("normal-k", text(&p, "normal_k")?),
        ("max-cells", PCL_MAX_CELLS.to_string()),
    ])
}

/// VTK unsigned distance: our unsigned marching cubes' grid and iso.
pub fn vtk_unsigned_distance(scale: &Scale<'_>) -> Result<RunnerOptions> {
    let p = scale.ours("marching-cubes", &[("field", "unsigned")])?;
    let h: f64 = text(&p, "grid_spacing")?.parse()?;
    Ok(vec![
        ("cell", metres(h)),
        ("iso", text(&p, "iso")?),
        ("radius", metres(2.0 * h)),
    ])
}

/// VTK signed distance: our signed marching cubes' grid, band and normals.
pub fn vtk_signed_distance(scale: &Scale<'_>) -> Result<RunnerOptions> {
    let p = scale.ours("marching-cubes", &[("field", "signed")])?;
    Ok(vec![
        ("cell", text(&p, "grid_spacing")?),
        ("radius", text(&p, "max_distance")?),
        ("k", text(&p, "normal_k")?),
    ])
}

/// Open3D Poisson: octree leaf at most the voxel size, normals as our greedy projection's, the
/// closed surface trimmed to our signed marching cubes' band around the points.
pub fn open3d_poisson(scale: &Scale<'_>) -> Result<RunnerOptions> {
    let gp = scale.ours("greedy-projection", &[])?;
    let mc = scale.ours("marching-cubes", &[("field", "signed")])?;
    Ok(vec![
        ("cell", metres(scale.voxel_size)),
        ("k", text(&gp, "normal_k")?),
        ("trim", text(&mc, "max_distance")?),
    ])
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn greedy_projection_options_follow_our_parameters_and_the_command_line() {
        let mut given = BTreeMap::new();
        let default = pcl_greedy_projection(&Scale::new(0.1, &given)).unwrap();
        let value = |opts: &[(&str, String)], k: &str| {
            opts.iter().find(|(n, _)| *n == k).map(|(_, v)| v.clone())
        };
        assert_eq!(value(&default, "normal-k").as_deref(), Some("20"));
        let radius: f64 = value(&default, "search-radius").unwrap().parse().unwrap();
        assert!((radius - 0.3).abs() < 1e-9, "{radius}");
        given.insert("mu".to_string(), "3.5".to_string());
        let changed = pcl_greedy_projection(&Scale::new(0.1, &given)).unwrap();
        assert_eq!(value(&changed, "mu").as_deref(), Some("3.5"));
    }

    #[test]
    fn marching_cubes_peers_take_the_field_they_mirror() {
        let given = BTreeMap::from([("field".to_string(), "signed".to_string())]);
        let unsigned = vtk_unsigned_distance(&Scale::new(0.2, &given)).unwrap();
        let iso: f64 = unsigned[1].1.parse().unwrap();
        assert!(iso > 0.0, "the unsigned shell needs iso > 0, got {iso}");
        let hoppe = pcl_marching_cubes_hoppe(&Scale::new(0.2, &BTreeMap::new())).unwrap();
        assert_eq!(hoppe[1].0, "iso");
        assert_eq!(hoppe[1].1.parse::<f64>().unwrap(), 0.0);
    }
}
