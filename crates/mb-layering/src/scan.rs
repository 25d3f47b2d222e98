//! Finding the crate-relative paths a source file names.

/// One crate-relative path named by a file: the top-level module (or crate-root item) it reaches.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Import {
    /// 1-based line of the path.
    pub line: usize,
    /// The first segment after the crate root: a top-level module or an item of the root.
    pub target: String,
}

/// The crate-relative paths named by `source`, a file whose module path is `module_path`
/// (`["map", "insert"]` for `src/map/insert.rs`, `["map"]` for `src/map/mod.rs`). Paths
/// that stay inside the file's own top-level module are left out, and so is everything in
/// comments, string literals and `#[cfg(test)]` items.
pub fn crate_imports(source: &str, module_path: &[String]) -> Vec<Import> {
    let code = without_test_items(&blank_comments_and_strings(source));
    let bytes = code.as_bytes();
    let mut imports = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if !starts_word(bytes, i) {
            i += 1;
            continue;
        }
        let word = word_at(bytes, i);
        let after_word = i + word.len();
        let preceded_by_path = i >= 2 && &bytes[i - 2..i] == b"::";
        let preceded_by_dollar = i >= 1 && bytes[i - 1] == b'$';
        if preceded_by_path || preceded_by_dollar || (word != "crate" && word != "super") {
            i = after_word.max(i + 1);
            continue;
        }
        // Walk `crate::` or a chain of `super::`, then read what it reaches.
        let mut climbs = 0usize;
        let mut j = i;
        let from_root = word == "crate";
        loop {
            let w = word_at(bytes, j);
            let Some(next) = path_separator_after(bytes, j + w.len()) else {
                break;
            };
            if w == "super" {
                climbs += 1;
            }
            j = next;
            if from_root || word_at(bytes, j) != "super" {
                break;
            }
        }
        let reaches_root = from_root || (climbs > 0 && climbs == module_path.len());
        if reaches_root && j != i {
            let line = line_of(bytes, i);
            for target in first_segments(bytes, j) {
                let same_module = module_path.first().is_some_and(|top| *top == target);
                if !same_module && target != "self" && target != "super" {
                    imports.push(Import { line, target });
                }
            }
        }
        i = j.max(after_word);
    }
    imports
}

/// The names of child modules declared test-only: `#[cfg(test)] mod name;`.
pub(crate) fn test_modules(source: &str) -> Vec<String> {
    let code = blank_comments_and_strings(source);
    let mut names = Vec::new();
    let mut rest = code.as_str();
    while let Some(at) = rest.find("#[cfg(test)]") {
        rest = &rest[at + "#[cfg(test)]".len()..];
        let item = rest.trim_start();
        let item = item.strip_prefix("pub(crate)").unwrap_or(item).trim_start();
        let item = item.strip_prefix("pub").unwrap_or(item).trim_start();
        if let Some(decl) = item.strip_prefix("mod ") {
            let decl = decl.trim_start();
            let name: String = decl
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if decl[name.len()..].trim_start().starts_with(';') {
                names.push(name);
            }
        }
    }
    names
}

fn is_ident_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

fn starts_word(bytes: &[u8], i: usize) -> bool {
    is_ident_byte(bytes[i]) && (i == 0 || !is_ident_byte(bytes[i - 1]))
}

fn word_at(bytes: &[u8], i: usize) -> &str {
    let end = (i..bytes.len())
        .find(|&k| !is_ident_byte(bytes[k]))
        .unwrap_or(bytes.len());
    std::str::from_utf8(&bytes[i..end]).unwrap_or("")
}

fn skip_space(bytes: &[u8], mut i: usize) -> usize {
    while i < bytes.len() && bytes[i].is_ascii_whitespace() {
        i += 1;
    }
    i
}

/// The index after `::` (and white space) when `::` follows `i`.
fn path_separator_after(bytes: &[u8], i: usize) -> Option<usize> {
    let i = skip_space(bytes, i);
    (bytes.get(i..i + 2) == Some(b"::".as_slice())).then(|| skip_space(bytes, i + 2))
}

/// The first segment of the path at `i`, or of each path of a `{...}` group there.
fn first_segments(bytes: &[u8], i: usize) -> Vec<String> {
    if bytes.get(i) != Some(&b'{') {
        let w = word_at(bytes, i);
        return if w.is_empty() {
            Vec::new()
        } else {
            vec![w.to_string()]
        };
    }
    let mut segments = Vec::new();
    let mut depth = 0usize;
    let mut expect_item = true;
    let mut k = i;
    while k < bytes.len() {
        match bytes[k] {
            b'{' => {
                depth += 1;
                if depth == 1 {
                    expect_item = true;
                }
            }
            b'}' => {
                depth -= 1;
                if depth == 0 {
                    break;
                }
            }
            b',' if depth == 1 => expect_item = true,
            b if depth == 1 && expect_item && is_ident_byte(b) => {
                let w = word_at(bytes, k);
                segments.push(w.to_string());
                expect_item = false;
                k += w.len();
                continue;
            }
            _ => {}
        }
        k += 1;
    }
    segments
}

fn line_of(bytes: &[u8], i: usize) -> usize {
    1 + bytes[..i].iter().filter(|&&b| b == b'\n').count()
}

/// The source with comments and the contents of string and char literals replaced by spaces
/// (new lines kept, so line numbers stay).
fn blank_comments_and_strings(source: &str) -> String {
    let chars: Vec<char> = source.chars().collect();
    let mut out = String::with_capacity(source.len());
    let blank = |c: char| if c == '\n' { '\n' } else { ' ' };
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0usize;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(chars[i]));
                    i += 1;
                }
            }
        } else if c == 'r'
            && (next == Some('"') || next == Some('#'))
            && (i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_'))
        {
            // Raw string r"..." or r#"..."#.
            let mut hashes = 0;
            let mut k = i + 1;
            while chars.get(k) == Some(&'#') {
                hashes += 1;
                k += 1;
            }
            if chars.get(k) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            out.push('r');
            out.extend(std::iter::repeat_n(' ', k - i));
            i = k + 1;
            while i < chars.len() {
                let closes =
                    chars[i] == '"' && (1..=hashes).all(|h| chars.get(i + h) == Some(&'#'));
                if closes {
                    out.push('"');
                    out.extend(std::iter::repeat_n(' ', hashes));
                    i += 1 + hashes;
                    break;
                }
                out.push(blank(chars[i]));
                i += 1;
            }
        } else if c == '"' {
            out.push('"');
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                if chars[i] == '\\' {
                    out.push(' ');
                    i += 1;
                }
                if i < chars.len() {
                    out.push(blank(chars[i]));
                    i += 1;
                }
            }
            out.push('"');
            i += 1;
        } else if c == '\'' {
            // A char literal ('x', '\n', '\u{1F600}') or a lifetime ('a): only a literal closes.
            let close = if next == Some('\\') {
                (i + 2..chars.len().min(i + 12)).find(|&k| chars[k] == '\'')
            } else if chars.get(i + 2) == Some(&'\'') {
                Some(i + 2)
            } else {
                None
            };
            match close {
                Some(end) => {
                    out.push('\'');
                    out.extend(std::iter::repeat_n(' ', end - i - 1));
                    out.push('\'');
                    i = end + 1;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// The code with every `#[cfg(test)]` item (up to its closing brace or semicolon) blanked.
fn without_test_items(code: &str) -> String {
    const MARK: &str = "#[cfg(test)]";
    let mut bytes = code.as_bytes().to_vec();
    let mut from = 0;
    while let Some(found) = code[from..].find(MARK) {
        let start = from + found;
        let mut k = start + MARK.len();
        let mut depth = 0usize;
        while k < bytes.len() {
            match bytes[k] {
                b'{' => depth += 1,
                b'}' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        k += 1;
                        break;
                    }
                }
                b';' if depth == 0 => {
                    k += 1;
                    break;
                }
                _ => {}
            }
            k += 1;
        }
        for b in &mut bytes[start..k.min(code.len())] {
            if *b != b'\n' {
                *b = b' ';
            }
        }
        from = k.min(code.len());
    }
    String::from_utf8(bytes).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn targets(source: &str, path: &[&str]) -> Vec<(usize, String)> {
        let path: Vec<String> = path.iter().map(|s| s.to_string()).collect();
        crate_imports(source, &path)
            .into_iter()
            .map(|i| (i.line, i.target))
            .collect()
    }

    #[test]
    fn finds_use_paths_groups_and_inline_paths() {
        let src = "use crate::bytes::Source;\nuse crate::{chunk::Chunk, ply};\nfn f() { crate::num::parse(); }\n";
        assert_eq!(
            targets(src, &["pcd"]),
            vec![
                (1, "bytes".into()),
                (2, "chunk".into()),
                (2, "ply".into()),
                (3, "num".into())
            ]
        );
    }

    #[test]
    fn super_counts_only_when_it_climbs_out() {
        let src = "use super::header::H;\nuse super::super::stream::S;\n";
        // src/pcd/body.rs: `super::header` stays in pcd; `super::super::stream` is the root's.
        assert_eq!(targets(src, &["pcd", "body"]), vec![(2, "stream".into())]);
        // src/pcd.rs: one `super` reaches the root.
        assert_eq!(
            targets("use super::stream::S;\n", &["pcd"]),
            vec![(1, "stream".into())]
        );
    }

    #[test]
    fn ignores_comments_strings_macros_own_module_and_tests() {
        let src = "// use crate::stream;\n/* crate::x */\nlet s = \"crate::stream\";\n\
                   let r = r#\"crate::y\"#;\n$crate::z!();\nuse crate::pcd::inner;\n\
                   pub(crate) fn g<'a>(c: char) -> bool { c == '\"' }\n\
                   #[cfg(test)]\nmod tests { use crate::stream::S; }\nuse crate::after::A;\n";
        assert_eq!(targets(src, &["pcd"]), vec![(10, "after".into())]);
    }

    #[test]
    fn lists_test_only_module_files() {
        let src = "mod a;\n#[cfg(test)]\nmod cut_tests;\n#[cfg(test)] mod inline { }\n";
        assert_eq!(test_modules(src), vec!["cut_tests".to_string()]);
    }
}
