//! Reading case files and applying `--set key=value` overrides.

use super::error::CaseError;
use super::schema::CaseFile;
use serde::Deserialize;
use std::collections::BTreeSet;

/// Parses case-file text; `file` names it in messages.
pub fn parse_case_text(text: &str, file: &str) -> Result<CaseFile, CaseError> {
    if text.trim().is_empty() {
        return Err(CaseError::Parse {
            file: file.into(),
            message: "the file is empty; a case needs at least `name = \"...\"`".into(),
        });
    }
    let mut case: CaseFile = toml::from_str(text).map_err(|e| CaseError::Parse {
        file: file.into(),
        message: one_line(&e.to_string()),
    })?;
    if let Ok(table) = text.parse::<toml::Table>() {
        for (key, value) in &table {
            note_written(&mut case.written, key, value);
        }
    }
    Ok(case)
}

/// Adds `key` and, when `value` is a table, every dotted key inside it to `written`.
fn note_written(written: &mut BTreeSet<String>, key: &str, value: &toml::Value) {
    if let toml::Value::Table(table) = value {
        for (k, v) in table {
            note_written(written, &format!("{key}.{k}"), v);
        }
    }
    written.insert(key.to_string());
}

/// Reads and parses a case file.
pub fn load_case_file(path: &std::path::Path) -> Result<CaseFile, CaseError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| CaseError::Read {
        file: file.clone(),
        reason: e.to_string(),
    })?;
    let text = String::from_utf8(bytes).map_err(|e| CaseError::Read {
        file: file.clone(),
        reason: format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ),
    })?;
    parse_case_text(&text, &file)
}

/// Applies `key=value` overrides (dotted keys into the schema, values in TOML syntax, bare
/// words taken as strings) to `case`; `file` names the case in messages.
pub fn apply_overrides(
    case: &CaseFile,
    sets: &[String],
    file: &str,
) -> Result<CaseFile, CaseError> {
    if sets.is_empty() {
        return Ok(case.clone());
    }
    let mut written = case.written.clone();
    let mut root = toml::Value::try_from(case).map_err(|e| CaseError::Parse {
        file: file.into(),
        message: e.to_string(),
    })?;
    for assignment in sets {
        let refuse = |reason: String| CaseError::Override {
            assignment: assignment.clone(),
            reason,
        };
        let (key, raw) = assignment
            .split_once('=')
            .ok_or_else(|| refuse("expected key=value, for example solver.rtol=1e-10".into()))?;
        let key = key.trim();
        if key.is_empty() || key.split('.').any(str::is_empty) {
            return Err(refuse("the key is empty or has an empty part".into()));
        }
        let value = parse_value(raw.trim());
        note_written(&mut written, key, &value);
        let mut node = &mut root;
        let parts: Vec<&str> = key.split('.').collect();
        for n in 1..parts.len() {
            written.insert(parts[..n].join("."));
        }
        for (n, part) in parts.iter().enumerate() {
            let table = node
                .as_table_mut()
                .ok_or_else(|| refuse(format!("`{}` is not a table", parts[..n].join("."))))?;
            if n + 1 == parts.len() {
                table.insert((*part).to_string(), value.clone());
                break;
            }
            node = table
                .entry((*part).to_string())
                .or_insert_with(|| toml::Value::Table(toml::map::Map::new()));
        }
    }
    let mut overridden = CaseFile::deserialize(root).map_err(|e| CaseError::Parse {
        file: format!("{file} (with --set)"),
        message: one_line(&e.to_string()),
    })?;
    overridden.written = written;
    Ok(overridden)
}

/// A TOML value from its text; a bare word that is not TOML becomes a string.
fn parse_value(raw: &str) -> toml::Value {
    let wrapped = format!("v = {raw}");
    match wrapped.parse::<toml::Table>() {
        Ok(mut t) => t
            .remove("v")
            .unwrap_or_else(|| toml::Value::String(raw.into())),
        Err(_) => toml::Value::String(raw.into()),
    }
}

/// Folds a multi-line parser message into one line.
fn one_line(s: &str) -> String {
    s.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.chars().all(|c| c == '|' || c == '^' || c == ' '))
        .collect::<Vec<_>>()
        .join("; ")
}
