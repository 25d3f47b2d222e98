//! `report.html` beside `report.md`: the same text and tables (sortable), the plots inline as
//! SVG, the static renders as links, and a section of interactive 3D views, one scene per
//! dataset, after the first section.

use std::path::Path;

use anyhow::Result;

/// Write `out/report.html` from the report's markdown `md` and the scenes' page fragments
/// (`(dataset, fragment)`); returns the bytes written.
pub fn write(out: &Path, title: &str, md: &str, scenes: &[(String, String)]) -> Result<u64> {
    // The static renders show the meshes the 3D views show: linked, not loaded, so that the
    // page and what it loads stay within their size budget.
    let body = mb_report_html::markdown_to_html(md, out, &["renders/"]);
    let mut views = String::new();
    if !scenes.is_empty() {
        views.push_str("<h2 id=\"views\">3D views</h2>\n<p>Every method's mesh at the reference voxel size, side by side with linked cameras (drag to orbit, right-drag to pan, wheel to zoom). Colour modes: normal, real colour, intensity and temperature where the scans carry them, planarity and plane source (voxel planes), and the error heat map (per face, the distance of the input points nearest to it, the numbers of results.csv's p2s columns). Large meshes are light previews, said so over their view, with the full mesh one click away.</p>\n");
        for (name, fragment) in scenes {
            if scenes.len() > 1 {
                views.push_str(&format!("<h3>{}</h3>\n", mb_report_html::escape(name)));
            }
            views.push_str(fragment);
        }
    }
    let body = insert_before_second_h2(&body, &views);
    Ok(mb_report_html::write_page(
        &out.join("report.html"),
        title,
        &body,
    )?)
}

/// `html` with `insert` placed before its second `<h2` (after the first section), or at the end.
fn insert_before_second_h2(html: &str, insert: &str) -> String {
    let first = html.find("<h2");
    let second = first.and_then(|f| html[f + 3..].find("<h2").map(|s| f + 3 + s));
    match second {
        Some(at) => format!("{}{insert}{}", &html[..at], &html[at..]),
        None => format!("{html}{insert}"),
    }
}

#[cfg(test)]
mod tests {
    use super::insert_before_second_h2;

    #[test]
    fn views_go_after_the_first_section() {
        let h = "<h1>t</h1><h2>Data</h2><p>d</p><h2>More</h2>";
        assert_eq!(
            insert_before_second_h2(h, "<V>"),
            "<h1>t</h1><h2>Data</h2><p>d</p><V><h2>More</h2>"
        );
        assert_eq!(insert_before_second_h2("<p>x</p>", "<V>"), "<p>x</p><V>");
    }
}
