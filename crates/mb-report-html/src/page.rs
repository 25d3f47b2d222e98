//! A whole page: the style, the body and the viewer script inlined (a page opened from
//! file:// may not load sibling scripts as modules), written atomically.

use std::path::Path;

use crate::error::ReportError;

/// The viewer, built from `viewer/` at the workspace root by `npm run build` (three.js bundled).
pub const VIEWER_JS: &str = include_str!("../assets/viewer.js");

const STYLE: &str = r#"
body { font: 15px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 1400px; padding: 0 1.2em 3em; color: #222; }
h1 { margin-top: 0.8em; } h2 { border-bottom: 1px solid #ddd; padding-bottom: 0.2em; margin-top: 1.8em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 13px; display: block; overflow-x: auto; }
th, td { border: 1px solid #ddd; padding: 3px 7px; text-align: right; white-space: nowrap; }
th { background: #f2f2f2; position: sticky; top: 0; }
td:first-child, th:first-child { text-align: left; }
th.mb-sortable { cursor: pointer; } th[data-sort=asc]::after { content: " ▲"; } th[data-sort=desc]::after { content: " ▼"; }
img, svg { max-width: 100%; height: auto; }
code { background: #f4f4f4; padding: 0 3px; }
blockquote { border-left: 4px solid #e0b000; margin: 0.5em 0; padding: 0.2em 1em; background: #fffbe8; }
.mb-scene { margin: 1em 0 2em; }
.mb-toolbar { display: flex; flex-wrap: wrap; gap: 0.4em 1.2em; align-items: center; padding: 0.4em 0; font-size: 14px; }
.mb-toolbar label { white-space: nowrap; } .mb-methods label { margin-right: 0.6em; }
.mb-caption { color: #666; margin-right: 0.4em; } .mb-help { color: #777; font-size: 12px; }
.mb-stage { display: grid; width: 100%; user-select: none; }
.mb-cell { position: relative; background: #f4f4f4; touch-action: none; overflow: hidden; }
.mb-canvas { position: fixed; left: 0; top: 0; pointer-events: none; z-index: 1; }
.mb-view { position: absolute; left: 0; top: 0; z-index: 2; padding: 4px 8px; font-size: 13px; pointer-events: none; }
.mb-view a { pointer-events: auto; }
.mb-view-title { background: rgba(255,255,255,0.8); display: inline-block; padding: 0 4px; }
.mb-view-note, .mb-view-mode { font-size: 12px; color: #555; background: rgba(255,255,255,0.7); display: inline-block; padding: 0 4px; margin-top: 2px; }
.mb-legend { font-size: 13px; min-height: 1.6em; padding: 0.3em 0; } .mb-legend-note { color: #555; font-size: 12px; }
.mb-gradient { display: inline-block; width: 220px; height: 12px; vertical-align: middle; border: 1px solid #aaa; }
.mb-status { color: #a00; }
"#;

/// A complete HTML document around `body` (already HTML) with the viewer script.
pub fn page(title: &str, body: &str) -> String {
    // A literal "</script" inside the script would close the element: escape the slash.
    let script = VIEWER_JS.replace("</script", "<\\/script");
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{body}\n<script>{script}</script>\n</body>\n</html>\n",
        escape(title)
    )
}

/// Write `page(title, body)` to `path` atomically; returns the bytes written.
///
/// # Errors
/// [`ReportError::Io`] when the file cannot be written.
pub fn write_page(path: &Path, title: &str, body: &str) -> Result<u64, ReportError> {
    let html = page(title, body);
    mb_atomic::write_bytes(path, html.as_bytes()).map_err(|source| ReportError::Io {
        path: path.display().to_string(),
        source,
    })
}

/// `text` with the characters HTML gives a meaning escaped.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn page_inlines_the_viewer_and_escapes_the_title() {
        let p = page("a <b>", "<p>x</p>");
        assert!(p.contains("<title>a &lt;b&gt;</title>"));
        assert!(p.contains("__meshbench"), "the viewer script is inlined");
        // the only closing script tag is the page's own
        assert_eq!(p.matches("</script>").count(), 1);
        // nothing is loaded from elsewhere: no script or style file, no web address
        assert!(!p.contains("<script src") && !p.contains("<link"));
        assert!(!p.contains("https://"));
    }
}
