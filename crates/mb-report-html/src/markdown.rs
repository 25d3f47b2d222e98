//! A report's markdown as HTML (CommonMark with tables, by pulldown-cmark), with every plot
//! image whose SVG lies beside its PNG inlined as that SVG.

use std::path::Path;

use pulldown_cmark::{html, CowStr, Event, Options, Parser, Tag, TagEnd};

/// What becomes of an image's alt text and end.
#[derive(Clone, Copy, PartialEq, Eq)]
enum InImage {
    No,
    /// Replaced by its SVG: dropped.
    Inlined,
    /// Shown as a link: its text.
    Linked,
}

/// `markdown` as HTML; image links are relative to `base` (the report's folder). Images whose
/// link starts with one of `linked` become links to them (the page does not load them: its
/// size stays that of its text, plots and meshes).
pub fn to_html(markdown: &str, base: &Path, linked: &[&str]) -> String {
    let mut options = Options::empty();
    options.insert(Options::ENABLE_TABLES);
    options.insert(Options::ENABLE_STRIKETHROUGH);
    let mut events: Vec<Event<'_>> = Vec::new();
    let mut state = InImage::No;
    for event in Parser::new_ext(markdown, options) {
        match event {
            Event::Start(Tag::Image {
                link_type,
                dest_url,
                title,
                id,
            }) => {
                if let Some(svg) = inline_svg(&dest_url, base) {
                    events.push(Event::Html(CowStr::from(svg)));
                    state = InImage::Inlined;
                } else if linked.iter().any(|p| dest_url.starts_with(p)) {
                    events.push(Event::Start(Tag::Link {
                        link_type,
                        dest_url,
                        title,
                        id,
                    }));
                    state = InImage::Linked;
                } else {
                    events.push(Event::Start(Tag::Image {
                        link_type,
                        dest_url,
                        title,
                        id,
                    }));
                }
            }
            Event::End(TagEnd::Image) if state != InImage::No => {
                if state == InImage::Linked {
                    events.push(Event::End(TagEnd::Link));
                }
                state = InImage::No;
            }
            _ if state == InImage::Inlined => {}
            event => events.push(event),
        }
    }
    let mut out = String::new();
    html::push_html(&mut out, events.into_iter());
    out
}

/// The SVG beside a `.png` image link, without its XML declaration, when it exists.
fn inline_svg(url: &str, base: &Path) -> Option<String> {
    let rel = url.strip_suffix(".png")?;
    if rel.contains("://") || rel.starts_with('/') || rel.contains("..") {
        return None;
    }
    let text = std::fs::read_to_string(base.join(format!("{rel}.svg"))).ok()?;
    let start = text.find("<svg")?;
    Some(format!(
        "<figure class=\"mb-plot\">{}</figure>",
        &text[start..]
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_headings_and_inline_svg() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("plots")).unwrap();
        std::fs::write(
            dir.path().join("plots/a.svg"),
            "<?xml version=\"1.0\"?>\n<svg width=\"10\"><rect/></svg>",
        )
        .unwrap();
        let md = "# T\n\n| a | b |\n|---|--:|\n| x | 1.5 |\n\n![plot](plots/a.png)\n\n![other](renders/b.png)\n\n![c](pics/c.png)\n";
        let h = to_html(md, dir.path(), &["renders/"]);
        assert!(h.contains("<h1>T</h1>"));
        assert!(
            h.contains("<thead>") && h.contains("<td style=\"text-align: right\">1.5</td>"),
            "{h}"
        );
        assert!(
            h.contains("<figure class=\"mb-plot\"><svg width=\"10\"><rect/></svg></figure>"),
            "{h}"
        );
        assert!(!h.contains("<?xml"));
        // an image without an SVG stays an image, or becomes a link when asked
        assert!(h.contains("<img src=\"pics/c.png\" alt=\"c\""), "{h}");
        assert!(h.contains("<a href=\"renders/b.png\">other</a>"), "{h}");
    }
}
