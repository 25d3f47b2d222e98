//! Custom attribute names for per-face scalars: `planarity` ↔ `_PLANARITY`.

/// The glTF attribute name of each scalar: `_` + the name upper-cased, characters other than
/// ASCII letters, digits and `_` replaced by `_`, and a numeric suffix where two names would
/// collide.
pub(crate) fn attribute_names<'a>(names: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for name in names {
        let base: String = std::iter::once('_')
            .chain(name.chars().map(|c| {
                if c.is_ascii_alphanumeric() || c == '_' {
                    c.to_ascii_uppercase()
                } else {
                    '_'
                }
            }))
            .collect();
        let mut candidate = base.clone();
        let mut k = 2;
        while out.contains(&candidate) {
            candidate = format!("{base}_{k}");
            k += 1;
        }
        out.push(candidate);
    }
    out
}

/// The scalar name of a custom attribute without a recorded name: `_PLANARITY` →
/// `planarity`.
pub(crate) fn scalar_name(attribute: &str) -> String {
    attribute
        .strip_prefix('_')
        .unwrap_or(attribute)
        .to_ascii_lowercase()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_upper_case_unique_and_invert() {
        let n = attribute_names(["planarity", "plane_source", "a-b", "a_b"]);
        assert_eq!(n, ["_PLANARITY", "_PLANE_SOURCE", "_A_B", "_A_B_2"]);
        assert_eq!(scalar_name("_PLANE_SOURCE"), "plane_source");
    }
}
