//! Mesher parameters from Python keyword arguments, as the command line's flag values.
//!
//! The names are the command line's flags in snake_case (`--min-points` is `min_points`); each
//! value is turned into the text a user would type after the flag and handed to the mesher's
//! factory, which parses and checks it exactly as for the command line (so the errors are the
//! same). `None` leaves a parameter at its default.

use std::collections::BTreeMap;

use mb_core::MesherSettings;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};

/// The text of one value: `True` → `true`, floats in shortest round-trip form, integers and
/// strings as they are, anything else (numpy scalars included) through `str()`.
fn value_text(v: &Bound<'_, PyAny>) -> PyResult<String> {
    let type_name = v.get_type().name()?.to_string();
    if v.is_instance_of::<PyBool>() || type_name == "bool_" || type_name == "bool" {
        return Ok(if v.is_truthy()? { "true" } else { "false" }.to_string());
    }
    if v.is_instance_of::<PyString>() {
        return v.extract();
    }
    if v.is_instance_of::<PyFloat>() {
        // Shortest round-trip text (numpy 2's repr of its float64 is `np.float64(..)`).
        let x: f64 = v.extract()?;
        return Ok(format!("{x:?}"));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(v.str()?.to_string());
    }
    Ok(v.str()?.to_string())
}

/// The keyword arguments as flag values (names `snake_case`; `-` accepted for `_`).
pub fn param_values(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<BTreeMap<String, String>> {
    let mut out = BTreeMap::new();
    if let Some(kwargs) = kwargs {
        for (k, v) in kwargs.iter() {
            if v.is_none() {
                continue;
            }
            let name: String = k.extract()?;
            out.insert(name.replace('-', "_"), value_text(&v)?);
        }
    }
    Ok(out)
}

/// Settings for a factory: the voxel size and the given values.
pub fn settings(voxel_size: f64, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<MesherSettings> {
    Ok(MesherSettings {
        voxel_size,
        values: param_values(kwargs)?,
    })
}
