//! The layer order of one crate, read from its `layers.txt`.

use std::collections::HashMap;
use std::path::Path;

/// Where one top-level module sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Place {
    /// Layer index, 0 = lowest.
    pub layer: usize,
    /// Whether modules of this layer may import each other.
    pub siblings_may_import: bool,
}

/// The layers of a crate, lowest first.
#[derive(Debug, Clone, Default)]
pub struct Layers {
    places: HashMap<String, Place>,
    lines: Vec<String>,
}

/// A `layers.txt` that cannot be used.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LayerError {
    /// The file could not be read.
    Read {
        /// The file.
        path: String,
        /// The OS error.
        message: String,
    },
    /// A module is named on two lines.
    Repeated {
        /// The module.
        module: String,
        /// The 1-based line where it is named again.
        line: usize,
    },
    /// A line mixes `|` with plain spaces between modules, or has an empty entry.
    Malformed {
        /// The 1-based line.
        line: usize,
        /// The line's text.
        text: String,
    },
}

impl std::fmt::Display for LayerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LayerError::Read { path, message } => write!(f, "cannot read {path}: {message}"),
            LayerError::Repeated { module, line } => {
                write!(
                    f,
                    "layers.txt line {line}: module `{module}` is already in a layer"
                )
            }
            LayerError::Malformed { line, text } => write!(
                f,
                "layers.txt line {line}: `{text}` is not a layer (write `a b c`, or `a | b | c` \
                 for modules that may not import each other)"
            ),
        }
    }
}

impl std::error::Error for LayerError {}

impl Layers {
    /// Parse the text of a `layers.txt`.
    pub fn parse(text: &str) -> Result<Layers, LayerError> {
        let mut layers = Layers::default();
        for (index, raw) in text.lines().enumerate() {
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let separated = line.contains('|');
            let names: Vec<&str> = if separated {
                line.split('|').map(str::trim).collect()
            } else {
                line.split_whitespace().collect()
            };
            if names
                .iter()
                .any(|n| n.is_empty() || n.contains(char::is_whitespace))
            {
                return Err(LayerError::Malformed {
                    line: index + 1,
                    text: line.to_string(),
                });
            }
            let place = Place {
                layer: layers.lines.len(),
                siblings_may_import: !separated,
            };
            for name in names {
                if layers.places.insert(name.to_string(), place).is_some() {
                    return Err(LayerError::Repeated {
                        module: name.to_string(),
                        line: index + 1,
                    });
                }
            }
            layers.lines.push(line.to_string());
        }
        Ok(layers)
    }

    /// Read and parse a `layers.txt` file.
    pub fn read(path: &Path) -> Result<Layers, LayerError> {
        let text = std::fs::read_to_string(path).map_err(|e| LayerError::Read {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Layers::parse(&text)
    }

    /// Where a top-level module sits, `None` when it is in no layer.
    pub fn place(&self, module: &str) -> Option<Place> {
        self.places.get(module).copied()
    }

    /// The layer lines as written, lowest first.
    pub fn lines(&self) -> &[String] {
        &self.lines
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_layers_and_separated_siblings() {
        let layers = Layers::parse("# bottom\nbytes chunk\n\nply | pcd\nstream\n").unwrap();
        assert_eq!(
            layers.place("chunk"),
            Some(Place {
                layer: 0,
                siblings_may_import: true
            })
        );
        assert_eq!(
            layers.place("pcd"),
            Some(Place {
                layer: 1,
                siblings_may_import: false
            })
        );
        assert_eq!(layers.place("stream").map(|p| p.layer), Some(2));
        assert_eq!(layers.place("nowhere"), None);
    }

    #[test]
    fn refuses_repeats_and_empty_entries() {
        assert_eq!(
            Layers::parse("a\nb a\n").unwrap_err(),
            LayerError::Repeated {
                module: "a".into(),
                line: 2
            }
        );
        assert!(matches!(
            Layers::parse("a | | b\n"),
            Err(LayerError::Malformed { line: 1, .. })
        ));
    }
}
