//! A small document model rendered both to Markdown and to self-contained HTML.

use std::fmt::Write as _;
use std::path::Path;

/// A block of a report.
#[derive(Debug, Clone)]
pub enum Block {
    /// Heading of level 1-3.
    Heading(u8, String),
    /// A paragraph (inline `code` and **bold** are kept as written in Markdown, and rendered
    /// as such in HTML).
    Para(String),
    /// A bulleted list.
    List(Vec<String>),
    /// A table with a header row.
    Table {
        /// Column titles.
        header: Vec<String>,
        /// Rows of cells.
        rows: Vec<Vec<String>>,
    },
    /// A PNG image, by path relative to the report's directory.
    Image {
        /// Relative path of the PNG.
        path: String,
        /// Alternative text / caption.
        alt: String,
    },
}

/// Markdown text of the blocks. As in [`to_html`], every heading carries its anchor (an
/// `<a id>` line before it, the same ids) and a table of contents of the level-2 and level-3
/// headings, linked to those anchors, follows the first level-1 heading.
pub fn to_markdown(blocks: &[Block]) -> String {
    let ids = anchors(blocks);
    let mut toc_done = false;
    let mut out = String::new();
    for (b, id) in blocks.iter().zip(&ids) {
        match b {
            Block::Heading(level, text) => {
                let id = id.as_deref().unwrap_or("section");
                let _ = writeln!(out, "<a id=\"{id}\"></a>\n");
                let _ = writeln!(out, "{} {text}\n", "#".repeat(usize::from(*level)));
                if *level == 1 && !toc_done {
                    out.push_str(&markdown_contents(blocks, &ids));
                    toc_done = true;
                }
            }
            Block::Para(text) => {
                let _ = writeln!(out, "{text}\n");
            }
            Block::List(items) => {
                for i in items {
                    let _ = writeln!(out, "- {i}");
                }
                out.push('\n');
            }
            Block::Table { header, rows } => {
                let cell = |s: &String| s.replace('|', "\\|");
                let _ = writeln!(
                    out,
                    "| {} |",
                    header.iter().map(cell).collect::<Vec<_>>().join(" | ")
                );
                let _ = writeln!(out, "|{}", "---|".repeat(header.len()));
                for r in rows {
                    let _ = writeln!(
                        out,
                        "| {} |",
                        r.iter().map(cell).collect::<Vec<_>>().join(" | ")
                    );
                }
                out.push('\n');
            }
            Block::Image { path, alt } => {
                let _ = writeln!(out, "![{alt}]({path})\n");
            }
        }
    }
    out
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Inline Markdown (`code`, **bold**) to HTML, after escaping.
fn inline(s: &str) -> String {
    let s = escape(s);
    let mut out = String::new();
    let mut code = false;
    let mut bold = false;
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '`' {
            out.push_str(if code { "</code>" } else { "<code>" });
            code = !code;
        } else if c == '*' && chars.peek() == Some(&'*') && !code {
            chars.next();
            out.push_str(if bold { "</strong>" } else { "<strong>" });
            bold = !bold;
        } else {
            out.push(c);
        }
    }
    out
}

/// The anchor of a heading: lower-case letters and digits, every other run of characters one
/// hyphen ("Fig. 4: the drive" -> "fig-4-the-drive"); case keys such as `fig9-torsion-stiff-rub`
/// keep their name.
pub fn anchor(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.is_empty() && !out.ends_with('-') {
            out.push('-');
        }
    }
    while out.ends_with('-') {
        out.pop();
    }
    if out.is_empty() {
        out.push_str("section");
    }
    out
}

/// Unique anchors for the headings of `blocks`, in order (a repeated heading gets `-2`, `-3`).
fn anchors(blocks: &[Block]) -> Vec<Option<String>> {
    let mut seen: Vec<String> = Vec::new();
    blocks
        .iter()
        .map(|b| match b {
            Block::Heading(_, text) => {
                let base = anchor(text);
                let mut id = base.clone();
                let mut k = 1;
                while seen.contains(&id) {
                    k += 1;
                    id = format!("{base}-{k}");
                }
                seen.push(id.clone());
                Some(id)
            }
            _ => None,
        })
        .collect()
}

/// The entries of the table of contents: (level, heading text, anchor) of the level-2 and
/// level-3 headings, in order.
fn contents<'a>(blocks: &'a [Block], ids: &'a [Option<String>]) -> Vec<(u8, &'a str, &'a str)> {
    blocks
        .iter()
        .zip(ids)
        .filter_map(|(b, id)| match (b, id) {
            (Block::Heading(level @ 2..=3, text), Some(id)) => {
                Some((*level, text.as_str(), id.as_str()))
            }
            _ => None,
        })
        .collect()
}

/// The HTML table of contents, placed after the first level-1 heading.
fn table_of_contents(blocks: &[Block], ids: &[Option<String>]) -> String {
    let mut out = String::from("<nav id=\"contents\"><h2>Contents</h2>\n<ul>\n");
    let mut open_sub = false;
    for (level, text, id) in contents(blocks, ids) {
        if level == 3 && !open_sub {
            out.push_str("<ul>\n");
            open_sub = true;
        } else if level == 2 && open_sub {
            out.push_str("</ul>\n");
            open_sub = false;
        }
        let _ = writeln!(out, "<li><a href=\"#{id}\">{}</a></li>", inline(text));
    }
    if open_sub {
        out.push_str("</ul>\n");
    }
    out.push_str("</ul></nav>\n");
    out
}

/// The Markdown table of contents: the same entries as the HTML one, a nested list of links.
fn markdown_contents(blocks: &[Block], ids: &[Option<String>]) -> String {
    let mut out = String::from("<a id=\"contents\"></a>\n\n## Contents\n\n");
    for (level, text, id) in contents(blocks, ids) {
        let indent = if level == 3 { "  " } else { "" };
        let _ = writeln!(out, "{indent}- [{text}](#{id})");
    }
    out.push('\n');
    out
}

/// Self-contained HTML of the blocks: images are read from `base` and embedded as data URIs,
/// so the page needs no network and no neighbouring files. Every heading carries an anchor
/// ([`anchor`]) and a table of contents of the level-2 and level-3 headings follows the
/// title. A missing image becomes a `missing-image` paragraph (which
/// tools/check_report_browser.sh reports).
pub fn to_html(blocks: &[Block], title: &str, base: &Path) -> String {
    let ids = anchors(blocks);
    let mut toc_done = false;
    let mut out = String::new();
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>\n<style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.45}}table{{border-collapse:collapse;margin:1em 0;font-size:0.92em}}td,th{{border:1px solid #bbb;padding:4px 8px;vertical-align:top}}th{{background:#eee}}img{{max-width:100%;border:1px solid #ddd}}code{{background:#f3f3f3;padding:0 3px}}</style></head><body>\n",
        escape(title)
    );
    for (b, id) in blocks.iter().zip(&ids) {
        match b {
            Block::Heading(level, text) => {
                let id = id.as_deref().unwrap_or("section");
                let _ = writeln!(out, "<h{level} id=\"{id}\">{}</h{level}>", inline(text));
                if *level == 1 && !toc_done {
                    out.push_str(&table_of_contents(blocks, &ids));
                    toc_done = true;
                }
            }
            Block::Para(text) => {
                let _ = writeln!(out, "<p>{}</p>", inline(text));
            }
            Block::List(items) => {
                out.push_str("<ul>\n");
                for i in items {
                    let _ = writeln!(out, "<li>{}</li>", inline(i));
                }
                out.push_str("</ul>\n");
            }
            Block::Table { header, rows } => {
                out.push_str("<table><tr>");
                for h in header {
                    let _ = write!(out, "<th>{}</th>", inline(h));
                }
                out.push_str("</tr>\n");
                for r in rows {
                    out.push_str("<tr>");
                    for c in r {
                        let _ = write!(out, "<td>{}</td>", inline(c));
                    }
                    out.push_str("</tr>\n");
                }
                out.push_str("</table>\n");
            }
            Block::Image { path, alt } => match std::fs::read(base.join(path)) {
                Ok(bytes) => {
                    let _ = writeln!(
                        out,
                        "<figure><img alt=\"{}\" src=\"data:image/png;base64,{}\"><figcaption>{}</figcaption></figure>",
                        escape(alt),
                        crate::encode::base64(&bytes),
                        escape(alt)
                    );
                }
                Err(e) => {
                    let _ = writeln!(
                        out,
                        "<p class=\"missing-image\">(image {} missing: {})</p>",
                        escape(path),
                        escape(&e.to_string())
                    );
                }
            },
        }
    }
    out.push_str("</body></html>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::{anchor, to_html, to_markdown, Block};

    #[test]
    fn headings_get_unique_anchors_and_a_linked_table_of_contents() {
        assert_eq!(anchor("Fig. 4: the drive"), "fig-4-the-drive");
        assert_eq!(anchor("fig9-torsion-stiff-rub"), "fig9-torsion-stiff-rub");
        let blocks = vec![
            Block::Heading(1, "Report".into()),
            Block::Heading(2, "Figures".into()),
            Block::Heading(3, "fig5-lateral".into()),
            Block::Heading(3, "fig6-lateral-rub".into()),
            Block::Heading(2, "Figures".into()),
            Block::Image {
                path: "absent.png".into(),
                alt: "absent".into(),
            },
        ];
        let html = to_html(&blocks, "t", std::path::Path::new("/nonexistent"));
        for id in ["figures", "fig5-lateral", "fig6-lateral-rub", "figures-2"] {
            assert!(html.contains(&format!(" id=\"{id}\"")), "no anchor {id}");
            assert!(
                html.contains(&format!("href=\"#{id}\"")),
                "no contents link {id}"
            );
        }
        // The contents follow the title, before the first section.
        let (toc, h2) = (
            html.find("id=\"contents\""),
            html.find("<h2 id=\"figures\""),
        );
        assert!(toc.is_some_and(|t| h2.is_some_and(|h| t < h)));
        assert!(html.contains("class=\"missing-image\""));
    }

    #[test]
    fn markdown_has_the_html_anchors_and_table_of_contents() {
        let blocks = vec![
            Block::Heading(1, "Report".into()),
            Block::Para("intro".into()),
            Block::Heading(2, "Figures".into()),
            Block::Heading(3, "fig5-lateral".into()),
            Block::Heading(2, "Figures".into()),
            Block::Heading(2, "The `rotorsim` checks".into()),
        ];
        let md = to_markdown(&blocks);
        let html = to_html(&blocks, "t", std::path::Path::new("/nonexistent"));
        let links = |text: &str, open: &str| -> Vec<String> {
            text.match_indices(open)
                .map(|(i, _)| {
                    let rest = &text[i + open.len()..];
                    rest[..rest.find(['"', ')']).expect("present")].to_string()
                })
                .collect()
        };
        let md_links = links(&md, "](#");
        assert_eq!(
            md_links,
            [
                "figures",
                "fig5-lateral",
                "figures-2",
                "the-rotorsim-checks"
            ]
        );
        assert_eq!(md_links, links(&html, "href=\"#"), "the HTML's contents");
        for id in &md_links {
            // Every link lands on the anchor line just before its heading.
            let at = md.find(&format!("<a id=\"{id}\"></a>\n\n#")).expect(id);
            assert!(
                at > md.find("## Contents").expect("present"),
                "{id} after the contents"
            );
        }
        // The contents follow the title, nested one level for level-3 headings.
        let (title, toc, intro) = (
            md.find("# Report").expect("present"),
            md.find("## Contents").expect("present"),
            md.find("intro").expect("present"),
        );
        assert!(title < toc && toc < intro);
        assert!(md.contains("\n  - [fig5-lateral](#fig5-lateral)\n"));
        assert!(md.contains("\n- [The `rotorsim` checks](#the-rotorsim-checks)\n"));
    }
}
