//! Every command the README and docs/ show (`cargo run --release -- ...`) is one the CLI
//! accepts: its subcommand, flags and values parse, and the example files it names exist. A
//! renamed flag or a moved example breaks this test, not a newcomer's first try.

use clap::Parser;
use std::path::{Path, PathBuf};

const MARKER: &str = "cargo run --release -- ";

/// The arguments of one documented command: after the marker, up to a closing backtick (an
/// inline command), a shell comment or a redirection; single- and double-quoted words kept
/// whole.
fn arguments(after: &str) -> Vec<String> {
    let text = after.split('`').next().unwrap_or("");
    let (mut words, mut word, mut quote) = (Vec::new(), String::new(), None);
    for c in text.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => word.push(c),
            (None, '\'' | '"') => quote = Some(c),
            (None, c) if c.is_whitespace() => {
                if !word.is_empty() {
                    words.push(std::mem::take(&mut word));
                }
            }
            (None, '#' | '>' | '|') if word.is_empty() => break,
            (None, c) => word.push(c),
        }
    }
    if !word.is_empty() {
        words.push(word);
    }
    words
}

fn documents(root: &Path) -> Vec<PathBuf> {
    let mut files = vec![root.join("README.md")];
    if let Ok(dir) = std::fs::read_dir(root.join("docs")) {
        let mut docs: Vec<PathBuf> = dir
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "md"))
            .collect();
        docs.sort();
        files.extend(docs);
    }
    files
}

#[test]
fn every_documented_command_parses_and_its_example_files_exist() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut checked = 0;
    for doc in documents(&root) {
        let text = std::fs::read_to_string(&doc).expect("a document");
        for (n, line) in text.lines().enumerate() {
            let Some(at) = line.find(MARKER) else {
                continue;
            };
            let args = arguments(&line[at + MARKER.len()..]);
            let place = format!("{}:{}", doc.display(), n + 1);
            let parsed = super::Cli::try_parse_from(
                std::iter::once("rotorsim".to_string()).chain(args.iter().cloned()),
            );
            if let Err(e) = parsed {
                panic!(
                    "{place}: `rotorsim {}` does not parse:\n{e}",
                    args.join(" ")
                );
            }
            for a in args.iter().filter(|a| a.starts_with("examples/")) {
                assert!(root.join(a).exists(), "{place}: {a} does not exist");
            }
            checked += 1;
        }
    }
    assert!(checked >= 30, "only {checked} documented commands found");
}

#[test]
fn a_wrong_flag_in_a_documented_command_is_caught() {
    let args = arguments("campbell examples/rotors/two-disk.toml --to-rmp 6000   # a typo");
    assert_eq!(args.last().map(String::as_str), Some("6000"));
    assert!(
        super::Cli::try_parse_from(std::iter::once("rotorsim".to_string()).chain(args)).is_err()
    );
}

/// The targets of a document's Markdown links `[text](target)` that are files of the
/// repository (not web addresses or anchors), without their `#anchor`.
fn local_links(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(at) = rest.find("](") {
        rest = &rest[at + 2..];
        let Some(end) = rest.find(')') else { break };
        let target = rest[..end].split('#').next().unwrap_or("").trim();
        if !(target.is_empty() || target.contains("://") || target.starts_with("mailto:")) {
            out.push(target.to_string());
        }
        rest = &rest[end..];
    }
    out
}

#[test]
fn every_link_of_the_readme_and_docs_resolves() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut checked = 0;
    for doc in documents(&root)
        .into_iter()
        .chain([root.join("ARCHITECTURE.md")])
    {
        let text = std::fs::read_to_string(&doc).expect("a document");
        let dir = doc.parent().expect("a folder");
        for target in local_links(&text) {
            assert!(
                dir.join(&target).exists(),
                "{}: the link to {target} leads nowhere",
                doc.display()
            );
            checked += 1;
        }
    }
    assert!(checked >= 20, "only {checked} links found");
    assert_eq!(
        local_links("see [a](docs/x.md#y) and [b](https://z)"),
        ["docs/x.md"]
    );
}
