//! The element kinds a case file may name in `[[element]] kind = "..."`: each a builder from
//! the entry's TOML table, registered once per process.

use super::{Element, ForceElement};
use std::sync::{Arc, RwLock};

/// Why an entry could not be built: the field (inside the entry), the value and what is
/// allowed, as every case error says them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct KindError {
    /// The field inside the entry (`stiffness_n_per_m`), empty for the entry as a whole.
    pub field: String,
    /// The value found.
    pub value: String,
    /// What is allowed.
    pub allowed: String,
}

impl KindError {
    /// The error of a field.
    pub fn new(field: &str, value: impl ToString, allowed: &str) -> Self {
        Self {
            field: field.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }

    /// A deserialisation error of the whole entry (an unknown or missing key, a wrong type),
    /// in serde's words.
    pub fn entry(message: impl ToString) -> Self {
        Self::new("", "", &message.to_string())
    }
}

/// A kind of force element: its name in case files and its builder.
#[derive(Debug, Clone, Copy)]
pub struct ElementKind {
    /// The `kind` value that selects it.
    pub name: &'static str,
    /// Builds the element from its entry (the table with `kind` removed).
    pub build: fn(&toml::Table) -> Result<Arc<dyn ForceElement>, KindError>,
}

static KINDS: RwLock<Vec<ElementKind>> = RwLock::new(Vec::new());

/// Registers `kind` for this process (a later kind of the same name replaces it).
pub fn register_kind(kind: ElementKind) {
    let mut kinds = KINDS
        .write()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    kinds.retain(|k| k.name != kind.name);
    kinds.push(kind);
}

/// The registered kinds' names, in order of registration.
pub fn kind_names() -> Vec<&'static str> {
    let kinds = KINDS
        .read()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    kinds.iter().map(|k| k.name).collect()
}

/// Builds the element of `entry` by its `kind`; an unknown kind names the registered ones.
pub fn build_element(entry: &toml::Table) -> Result<Element, KindError> {
    let Some(kind) = entry.get("kind") else {
        return Err(KindError::new("kind", "(missing)", &kinds_allowed()));
    };
    let Some(name) = kind.as_str() else {
        return Err(KindError::new("kind", kind, &kinds_allowed()));
    };
    let found = {
        let kinds = KINDS
            .read()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        kinds.iter().find(|k| k.name == name).copied()
    };
    let Some(found) = found else {
        return Err(KindError::new(
            "kind",
            format!("{name:?}"),
            &kinds_allowed(),
        ));
    };
    let mut fields = entry.clone();
    fields.remove("kind");
    (found.build)(&fields).map(Element)
}

fn kinds_allowed() -> String {
    let names = kind_names();
    if names.is_empty() {
        "must name a registered element kind; none is registered in this program".into()
    } else {
        let quoted: Vec<String> = names.iter().map(|n| format!("{n:?}")).collect();
        format!("must be one of {}", quoted.join(", "))
    }
}
