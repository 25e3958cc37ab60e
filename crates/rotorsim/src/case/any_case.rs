//! A case of either model, for the analyses that take both (`run`, sweeps): read by its
//! `model` key, overridden with `--set`, and checked into a [`AnyCase`] that a transient
//! run takes whole.

use super::error::CaseError;
use super::fe_load::{apply_fe_overrides, is_finite_element_text, parse_fe_case_text};
use super::fe_run::FeRun;
use super::fe_validate::FeCase;
use super::load::{apply_overrides, parse_case_text};
use super::schema::CaseFile;
use super::validate::Case;

pub use super::fe_load::AnyCaseFile;

/// A checked case of either model, ready for a transient run.
#[derive(Debug, Clone)]
pub enum AnyCase {
    /// The paper's 4-DOF rotor.
    FourDof(Box<Case>),
    /// A finite-element rotor with its start-up sections checked.
    FiniteElement(Box<FeRun>),
}

impl AnyCaseFile {
    /// Parses case text of either schema, choosing by its `model`; `source` names it in
    /// messages.
    pub fn parse_text(text: &str, source: &str) -> Result<Self, CaseError> {
        if is_finite_element_text(text) {
            parse_fe_case_text(text, source).map(|c| Self::FiniteElement(Box::new(c)))
        } else {
            parse_case_text(text, source).map(|c| Self::FourDof(Box::new(c)))
        }
    }

    /// The case with `--set key=value` overrides applied (array entries of a
    /// finite-element case by index: `stator[0].clearance_m=2e-4`).
    pub fn with_overrides(&self, sets: &[String], source: &str) -> Result<Self, CaseError> {
        Ok(match self {
            Self::FourDof(c) => Self::FourDof(Box::new(apply_overrides(c, sets, source)?)),
            Self::FiniteElement(c) => {
                Self::FiniteElement(Box::new(apply_fe_overrides(c, sets, source)?))
            }
        })
    }

    /// Checks the case, its transient sections included, into SI.
    pub fn validate(&self, source: &str) -> Result<AnyCase, CaseError> {
        Ok(match self {
            Self::FourDof(c) => AnyCase::FourDof(Box::new(Case::from_file(c, source)?)),
            Self::FiniteElement(c) => {
                let case = FeCase::from_file(c, source)?;
                AnyCase::FiniteElement(Box::new(FeRun::from_case(&case)?))
            }
        })
    }

    /// The case's name.
    pub fn name(&self) -> &str {
        match self {
            Self::FourDof(c) => &c.name,
            Self::FiniteElement(c) => &c.name,
        }
    }

    /// The 4-DOF case, if it is one.
    pub fn four_dof(&self) -> Option<&CaseFile> {
        match self {
            Self::FourDof(c) => Some(c),
            Self::FiniteElement(_) => None,
        }
    }

    /// The case file as TOML text.
    pub fn to_toml(&self) -> Result<String, toml::ser::Error> {
        match self {
            Self::FourDof(c) => toml::to_string(c.as_ref()),
            Self::FiniteElement(c) => toml::to_string(c.as_ref()),
        }
    }
}

impl AnyCase {
    /// The case's name (the output folder's default name).
    pub fn name(&self) -> &str {
        match self {
            Self::FourDof(c) => &c.name,
            Self::FiniteElement(r) => &r.case.name,
        }
    }

    /// The case file it was checked from, as TOML (written back with a run's results).
    pub fn case_toml(&self) -> Result<String, toml::ser::Error> {
        match self {
            Self::FourDof(c) => toml::to_string(&c.file),
            Self::FiniteElement(r) => toml::to_string(&r.case.file),
        }
    }

    /// What the checks found likely unmeant (a run reports these in its summary).
    pub fn warnings(&self) -> &[String] {
        match self {
            Self::FourDof(c) => &c.warnings,
            Self::FiniteElement(r) => &r.settings.warnings,
        }
    }
}

/// A `--probe-node` asked of the 4-DOF rotor, refused: its one station is its disk.
pub(crate) fn no_probe_node_on_four_dof(source: &str, node: usize) -> CaseError {
    CaseError::Invalid {
        file: source.into(),
        field: "--probe-node".into(),
        value: node.to_string(),
        allowed: "only for a finite-element rotor (the 4-DOF rotor has one station, its disk)"
            .into(),
    }
}
