//! Reading finite-element case files, and telling them from 4-DOF ones.
//!
//! A TOML key cannot be both a table (`[bearing]` of the 4-DOF schema) and an array of tables
//! (`[[bearing]]` here), so the `model` key is read first and decides which schema the whole
//! file is read with.

use super::error::CaseError;
use super::fe_schema::FeCaseFile;
use super::load::{one_line, parse_case_text, read_case_text, set_all};
use super::schema::CaseFile;
use serde::{Deserialize, Serialize};

/// The `model` value that selects the finite-element schema.
pub const FINITE_ELEMENT_MODEL: &str = "finite-element";

/// A case file of either schema (as data, `four-dof` or `finite-element` above the case's
/// own keys).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AnyCaseFile {
    /// The paper's 4-DOF rotor (`model` = `lateral-torsional` or `lateral`, or absent).
    FourDof(Box<CaseFile>),
    /// A finite-element rotor (`model = "finite-element"`).
    FiniteElement(Box<FeCaseFile>),
}

/// Whether case text selects the finite-element schema (text that is not TOML does not:
/// the 4-DOF reader then reports the syntax error as before).
pub fn is_finite_element_text(text: &str) -> bool {
    text.parse::<toml::Table>()
        .ok()
        .and_then(|t| t.get("model").and_then(|m| m.as_str().map(str::to_owned)))
        .is_some_and(|m| m == FINITE_ELEMENT_MODEL)
}

/// Parses finite-element case text; `file` names it in messages.
pub fn parse_fe_case_text(text: &str, file: &str) -> Result<FeCaseFile, CaseError> {
    toml::from_str(text).map_err(|e| CaseError::Parse {
        file: file.into(),
        message: one_line(&e.to_string()),
    })
}

/// Parses case text that must be a finite-element rotor: text of the 4-DOF schema is an
/// error naming `model`. `file` names the text in messages.
pub fn parse_finite_element_case_text(text: &str, file: &str) -> Result<FeCaseFile, CaseError> {
    if !is_finite_element_text(text) {
        return Err(CaseError::Invalid {
            file: file.into(),
            field: "model".into(),
            value: "not \"finite-element\"".into(),
            allowed: "this analysis needs a finite-element rotor (model = \"finite-element\"); see examples/rotors/".into(),
        });
    }
    parse_fe_case_text(text, file)
}

/// Reads a case file of either schema, choosing by its `model`.
pub fn load_any_case_file(path: &std::path::Path) -> Result<AnyCaseFile, CaseError> {
    let file = path.display().to_string();
    let text = read_case_text(path)?;
    if is_finite_element_text(&text) {
        parse_fe_case_text(&text, &file).map(|c| AnyCaseFile::FiniteElement(Box::new(c)))
    } else {
        parse_case_text(&text, &file).map(|c| AnyCaseFile::FourDof(Box::new(c)))
    }
}

/// Applies `--set key=value` overrides to a finite-element case; array entries are addressed
/// by index (`disk[1].unbalance_kg_m=1e-4`, `bearing[0].kxx_n_per_m=2e7`).
pub fn apply_fe_overrides(
    case: &FeCaseFile,
    sets: &[String],
    file: &str,
) -> Result<FeCaseFile, CaseError> {
    if sets.is_empty() {
        return Ok(case.clone());
    }
    let mut root = toml::Value::try_from(case).map_err(|e| CaseError::Parse {
        file: file.into(),
        message: e.to_string(),
    })?;
    set_all(&mut root, sets)?;
    FeCaseFile::deserialize(root).map_err(|e| CaseError::Parse {
        file: format!("{file} (with --set)"),
        message: one_line(&e.to_string()),
    })
}
