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
    check_model(text, file)?;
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

/// The models a case file may name: the paper's 4-DOF rotor (two variants) and the
/// finite-element rotor.
pub const MODEL_NAMES: [&str; 3] = ["lateral-torsional", "lateral", super::FINITE_ELEMENT_MODEL];

/// Refuses a `model` that names no model, in words (with the nearest valid name), instead of
/// the schema's variant list, which does not include `finite-element`; and a finite-element
/// file handed to a reader of 4-DOF cases, saying which commands take one.
fn check_model(text: &str, file: &str) -> Result<(), CaseError> {
    let Some(model) = text
        .parse::<toml::Table>()
        .ok()
        .and_then(|t| t.get("model").and_then(|m| m.as_str().map(str::to_owned)))
    else {
        return Ok(());
    };
    let invalid = |allowed: String| CaseError::Invalid {
        file: file.into(),
        field: "model".into(),
        value: format!("\"{model}\""),
        allowed,
    };
    if model == super::FINITE_ELEMENT_MODEL {
        return Err(invalid(
            "must be a model of the paper's 4-DOF rotor here (\"lateral-torsional\" or \"lateral\"): this reads 4-DOF cases only; finite-element rotors are read by run, modes, static, campbell, unbalance-response and critical-speeds".into(),
        ));
    }
    if MODEL_NAMES.contains(&model.as_str()) {
        return Ok(());
    }
    let hint = super::nearest(&model, &MODEL_NAMES)
        .map_or(String::new(), |n| format!(" (did you mean \"{n}\"?)"));
    Err(invalid(format!(
        "must be one of \"lateral-torsional\", \"lateral\" (the paper's 4-DOF rotor) or \"finite-element\"{hint}"
    )))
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
    parse_case_text(&read_case_text(path)?, &file)
}

/// Reads a case file's text (UTF-8), with errors naming the file.
pub fn read_case_text(path: &std::path::Path) -> Result<String, CaseError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| CaseError::Read {
        file: file.clone(),
        reason: e.to_string(),
    })?;
    String::from_utf8(bytes).map_err(|e| CaseError::Read {
        file: file.clone(),
        reason: format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ),
    })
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
    let mut root = toml::Value::try_from(case).map_err(|e| CaseError::Parse {
        file: file.into(),
        message: e.to_string(),
    })?;
    set_all(&mut root, sets)?;
    let mut written = case.written.clone();
    for assignment in sets {
        if let Some((key, raw)) = assignment.split_once('=') {
            let key = key.trim();
            let parts: Vec<&str> = key.split('.').collect();
            for n in 1..parts.len() {
                written.insert(parts[..n].join("."));
            }
            note_written(&mut written, key, &parse_value(raw.trim()));
        }
    }
    let mut overridden = CaseFile::deserialize(root).map_err(|e| CaseError::Parse {
        file: format!("{file} (with --set)"),
        message: one_line(&e.to_string()),
    })?;
    overridden.written = written;
    Ok(overridden)
}

/// Applies every `key=value` of `sets` to the TOML tree `root`. A key is dotted (`solver.rtol`);
/// a part may index an array (`disk[1].unbalance_kg_m`, `rotor.unbalance_eccentricity_m[0]`).
pub(super) fn set_all(root: &mut toml::Value, sets: &[String]) -> Result<(), CaseError> {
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
        set_one(root, key, parse_value(raw.trim())).map_err(refuse)?;
    }
    Ok(())
}

/// One key part: a name and any indices, `disk[1]` -> ("disk", [1]).
fn split_indices(part: &str) -> Result<(&str, Vec<usize>), String> {
    let Some(open) = part.find('[') else {
        return Ok((part, Vec::new()));
    };
    let (name, mut rest) = part.split_at(open);
    let mut idx = Vec::new();
    while !rest.is_empty() {
        let close = rest
            .find(']')
            .filter(|_| rest.starts_with('['))
            .ok_or_else(|| format!("`{part}`: an index is written name[0]"))?;
        let n = rest[1..close]
            .trim()
            .parse::<usize>()
            .map_err(|_| format!("`{part}`: the index must be a whole number >= 0"))?;
        idx.push(n);
        rest = &rest[close + 1..];
    }
    if name.is_empty() {
        return Err(format!("`{part}`: an index needs a name before it"));
    }
    Ok((name, idx))
}

fn set_one(root: &mut toml::Value, key: &str, value: toml::Value) -> Result<(), String> {
    let parts: Vec<&str> = key.split('.').collect();
    let mut node = root;
    for (n, part) in parts.iter().enumerate() {
        let (name, indices) = split_indices(part)?;
        let last = n + 1 == parts.len();
        let table = node
            .as_table_mut()
            .ok_or_else(|| format!("`{}` is not a table", parts[..n].join(".")))?;
        if last && indices.is_empty() {
            table.insert(name.to_string(), value);
            return Ok(());
        }
        node = if indices.is_empty() {
            table
                .entry(name.to_string())
                .or_insert_with(|| toml::Value::Table(toml::map::Map::new()))
        } else {
            table
                .get_mut(name)
                .ok_or_else(|| format!("`{name}` is not in the case, so it cannot be indexed"))?
        };
        for (k, &i) in indices.iter().enumerate() {
            let array = node
                .as_array_mut()
                .ok_or_else(|| format!("`{name}` is not an array, so it cannot be indexed"))?;
            let len = array.len();
            let entry = array.get_mut(i).ok_or_else(|| {
                format!(
                    "`{name}` has {len} entries (indices 0 to {}); index {i} is out of range",
                    len.saturating_sub(1)
                )
            })?;
            if last && k + 1 == indices.len() {
                *entry = value;
                return Ok(());
            }
            node = entry;
        }
    }
    Ok(())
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
pub(super) fn one_line(s: &str) -> String {
    s.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.chars().all(|c| c == '|' || c == '^' || c == ' '))
        .collect::<Vec<_>>()
        .join("; ")
}
