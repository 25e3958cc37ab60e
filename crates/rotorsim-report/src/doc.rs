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

/// Markdown text of the blocks.
pub fn to_markdown(blocks: &[Block]) -> String {
    let mut out = String::new();
    for b in blocks {
        match b {
            Block::Heading(level, text) => {
                let _ = writeln!(out, "{} {text}\n", "#".repeat(usize::from(*level)));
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

/// Self-contained HTML of the blocks: images are read from `base` and embedded as data URIs,
/// so the page needs no network and no neighbouring files.
pub fn to_html(blocks: &[Block], title: &str, base: &Path) -> String {
    let mut out = String::new();
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>\n<style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.45}}table{{border-collapse:collapse;margin:1em 0;font-size:0.92em}}td,th{{border:1px solid #bbb;padding:4px 8px;vertical-align:top}}th{{background:#eee}}img{{max-width:100%;border:1px solid #ddd}}code{{background:#f3f3f3;padding:0 3px}}</style></head><body>\n",
        escape(title)
    );
    for b in blocks {
        match b {
            Block::Heading(level, text) => {
                let _ = writeln!(out, "<h{level}>{}</h{level}>", inline(text));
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
                        "<p>(image {} missing: {})</p>",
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
