//! The linear studies of a case of either model as the CLI and Python ask for them: the
//! rotor ([`AnyLinearRotor`]: a finite-element rotor, or the paper's 4-DOF rotor linearised
//! about steady rotation) and the options checked once, with one message for a bad value
//! whichever front-end gave it ([`OptionError`]).

use super::{CampbellOptions, LinearRotor, PaperLinear, Spectrum, UnbalanceOptions};
use crate::fe::FeRotor;
use crate::units::rpm_to_rad_s;

/// The linear model of a case of either model.
#[derive(Debug, Clone)]
pub enum AnyLinearRotor {
    /// A finite-element rotor.
    FiniteElement(Box<FeRotor>),
    /// The paper's 4-DOF rotor linearised about steady rotation.
    FourDof(Box<PaperLinear>),
}

impl AnyLinearRotor {
    /// The linear model of a case file of either model, checked as far as a linear analysis
    /// reads it (a finite-element file's rotor; its start-up sections are not read), and the
    /// case's name.
    pub fn of_file(
        file: &crate::case::AnyCaseFile,
        source: &str,
    ) -> Result<(Self, String), crate::case::CaseError> {
        Ok(match file {
            crate::case::AnyCaseFile::FourDof(f) => {
                let c = crate::case::Case::from_file(f, source)?;
                (Self::FourDof(Box::new(PaperLinear::new(&c.eom))), c.name)
            }
            crate::case::AnyCaseFile::FiniteElement(f) => {
                let c = crate::case::FeCase::from_file(f, source)?;
                (Self::FiniteElement(Box::new(FeRotor::new(c.rotor))), c.name)
            }
        })
    }

    /// Its matrices.
    pub fn rotor(&self) -> &dyn LinearRotor {
        match self {
            Self::FiniteElement(r) => r.as_ref(),
            Self::FourDof(p) => p.as_ref(),
        }
    }

    /// The stations reported when none are asked for: the disks' nodes of a finite-element
    /// rotor, the 4-DOF rotor's one station 0.
    pub fn default_stations(&self) -> Vec<usize> {
        match self {
            Self::FiniteElement(r) => {
                let mut n: Vec<usize> = r.description().disks.iter().map(|d| d.node).collect();
                n.sort_unstable();
                n.dedup();
                n
            }
            Self::FourDof(_) => vec![0],
        }
    }
}

/// An option out of its range: its name (snake case: `to_rpm`; the CLI spells it
/// `--to-rpm`), the value given and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{option} = {value}: {allowed}")]
pub struct OptionError {
    /// The option's name, snake case.
    pub option: String,
    /// The value given, as written.
    pub value: String,
    /// What is allowed.
    pub allowed: String,
}

impl OptionError {
    fn new(option: &str, value: impl std::fmt::Display, allowed: impl Into<String>) -> Self {
        Self {
            option: option.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }

    /// The message with the option spelt as a command-line flag (`--to-rpm = -1: ...`).
    pub fn as_flag(&self) -> String {
        format!(
            "--{} = {}: {}",
            self.option.replace('_', "-"),
            self.value,
            self.allowed
        )
    }
}

fn top_speed(to_rpm: f64) -> Result<f64, OptionError> {
    if to_rpm.is_finite() && to_rpm > 0.0 {
        Ok(rpm_to_rad_s(to_rpm))
    } else {
        Err(OptionError::new(
            "to_rpm",
            to_rpm,
            "must be a finite speed > 0 (rpm)",
        ))
    }
}

fn count(option: &str, value: i64, lo: usize, hi: usize) -> Result<usize, OptionError> {
    match usize::try_from(value) {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        _ => Err(OptionError::new(
            option,
            value,
            format!("must be {lo} to {hi}"),
        )),
    }
}

/// What a Campbell diagram is asked for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CampbellRequest {
    /// Highest speed (rpm).
    pub to_rpm: f64,
    /// Speed intervals from 0 (1 to 100 000).
    pub steps: i64,
    /// Modes to track (default 8, or every mode of a smaller rotor).
    pub modes: Option<i64>,
    /// Every mode densely at each speed.
    pub all_modes: bool,
    /// The rotor reduced to its N lowest undamped modes at rest first.
    pub modal_basis: Option<i64>,
    /// Stability over the tracked spectrum only.
    pub stability_over_spectrum: bool,
}

impl CampbellRequest {
    /// The request for `to_rpm` with the CLI's defaults.
    pub fn up_to(to_rpm: f64) -> Self {
        Self {
            to_rpm,
            steps: 50,
            modes: None,
            all_modes: false,
            modal_basis: None,
            stability_over_spectrum: false,
        }
    }

    /// The options for a rotor of `dofs` DOFs, or the first value out of range.
    pub fn options(&self, dofs: usize) -> Result<CampbellOptions, OptionError> {
        let top = top_speed(self.to_rpm)?;
        let steps = count("steps", self.steps, 1, 100_000)?;
        let mut opts = CampbellOptions::up_to(top, steps);
        opts.modes = count("modes", self.modes.unwrap_or(8.min(dofs as i64)), 1, dofs)?;
        match self.modal_basis {
            Some(n) => {
                if self.all_modes {
                    return Err(OptionError::new(
                        "modal_basis",
                        n,
                        "is not taken with all_modes (one or the other)",
                    ));
                }
                let n = count("modal_basis", n, 1, dofs).map_err(|mut e| {
                    e.allowed =
                        format!("must be 1 to the rotor's {dofs} DOFs (modes of the basis)");
                    e
                })?;
                opts.spectrum = Spectrum::ModalBasis(n);
            }
            None if self.all_modes => opts.spectrum = Spectrum::All,
            None => {}
        }
        opts.stability_over_every_mode = !self.stability_over_spectrum;
        Ok(opts)
    }
}

/// What an unbalance response is asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct UnbalanceRequest {
    /// Highest speed (rpm).
    pub to_rpm: f64,
    /// Speed intervals from 0 (2 to 1 000 000): speeds to_rpm / steps .. to_rpm.
    pub steps: i64,
    /// The operating speed range (rpm), for the separation margins: 0 < A <= B.
    pub operating_rpm: Option<(f64, f64)>,
    /// Stations reported (default: [`AnyLinearRotor::default_stations`]).
    pub nodes: Vec<usize>,
}

impl UnbalanceRequest {
    /// The options for `rotor`, or the first value out of range (a station it lacks, a rotor
    /// without unbalance).
    pub fn options(&self, rotor: &AnyLinearRotor) -> Result<UnbalanceOptions, OptionError> {
        let top = top_speed(self.to_rpm)?;
        let steps = count("steps", self.steps, 2, 1_000_000)?;
        if let Some((a, b)) = self.operating_rpm {
            if !(a.is_finite() && b.is_finite() && 0.0 < a && a <= b) {
                return Err(OptionError::new(
                    "operating_rpm",
                    format!("{a}..{b}"),
                    "must be A..B with 0 < A <= B (rpm)",
                ));
            }
        }
        let stations = rotor.rotor().stations().len();
        let probes = if self.nodes.is_empty() {
            rotor.default_stations()
        } else {
            self.nodes.clone()
        };
        if let Some(&p) = probes.iter().find(|&&p| p >= stations) {
            return Err(OptionError::new(
                "nodes",
                p,
                format!("node {p} does not exist (the rotor has {stations})"),
            ));
        }
        if rotor
            .rotor()
            .unbalance_force(1.0)
            .iter()
            .all(|f| f.norm() == 0.0)
        {
            return Err(OptionError::new(
                "case",
                "a rotor without unbalance",
                "needs one: a disk's unbalance_kg_m, or the 4-DOF rotor's unbalance_mass_kg",
            ));
        }
        Ok(UnbalanceOptions {
            speeds_rad_s: (1..=steps).map(|i| top * i as f64 / steps as f64).collect(),
            probes,
            operating_rad_s: self
                .operating_rpm
                .map(|(a, b)| (rpm_to_rad_s(a), rpm_to_rad_s(b))),
            stability_speeds: super::STABILITY_SPEEDS,
        })
    }
}
