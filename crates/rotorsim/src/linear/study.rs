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

/// The lowest speed (rad/s): finite, >= 0 and below the highest.
fn bottom_speed(from_rpm: f64, to_rpm: f64) -> Result<f64, OptionError> {
    if from_rpm.is_finite() && from_rpm >= 0.0 && from_rpm < to_rpm {
        Ok(rpm_to_rad_s(from_rpm))
    } else {
        Err(OptionError::new(
            "from_rpm",
            from_rpm,
            format!("must be a finite speed >= 0 below to_rpm = {to_rpm} (rpm)"),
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
    /// Lowest speed (rpm), default 0.
    pub from_rpm: f64,
    /// Highest speed (rpm).
    pub to_rpm: f64,
    /// Speed intervals from `from_rpm` to `to_rpm` (1 to 100 000; N + 1 speeds).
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
            from_rpm: 0.0,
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
        let bottom = bottom_speed(self.from_rpm, self.to_rpm)?;
        let steps = count("steps", self.steps, 1, 100_000)?;
        let mut opts = CampbellOptions::up_to(top, steps);
        opts.speeds_rad_s = (0..=steps)
            .map(|i| bottom + (top - bottom) * i as f64 / steps as f64)
            .collect();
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
    /// Lowest speed (rpm), default 0.
    pub from_rpm: f64,
    /// Highest speed (rpm).
    pub to_rpm: f64,
    /// Speed intervals from `from_rpm` to `to_rpm` (2 to 1 000 000): N + 1 speeds, both ends,
    /// the speed 0 left out (the unbalance force vanishes there).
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
        let bottom = bottom_speed(self.from_rpm, self.to_rpm)?;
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
            speeds_rad_s: (0..=steps)
                .map(|i| bottom + (top - bottom) * i as f64 / steps as f64)
                .filter(|&w| w > 0.0)
                .collect(),
            probes,
            operating_rad_s: self
                .operating_rpm
                .map(|(a, b)| (rpm_to_rad_s(a), rpm_to_rad_s(b))),
            stability_speeds: super::STABILITY_SPEEDS,
        })
    }
}

/// The damped modes of `rotor` at `omega_rad_s`: every eigenvalue of
/// M q'' + (C + Omega G) q' + K q = 0 with Im lambda >= 0, sorted by natural frequency, each
/// degenerate pair split into its forward and backward whirl (the 4-DOF rotor's `modes`; a
/// finite-element rotor's `fe::modes` adds the node shapes and the rigid-body split).
pub fn modes_at(
    rotor: &dyn LinearRotor,
    omega_rad_s: f64,
) -> Result<Vec<super::LinearMode>, super::SpeedError> {
    let mass = rotor.mass();
    let mut d = rotor.damping(omega_rad_s);
    let g = rotor.gyroscopic();
    for i in 0..d.nrows() {
        for j in 0..d.ncols() {
            d[(i, j)] += omega_rad_s * g[(i, j)];
        }
    }
    let mut pairs = crate::fe::modes::eigenpairs(&mass, &d, &rotor.stiffness(omega_rad_s))
        .map_err(|_| super::SpeedError {
            speed_rad_s: omega_rad_s,
        })?;
    pairs.sort_by(|a, b| {
        a.0.norm()
            .total_cmp(&b.0.norm())
            .then(a.0.im.total_cmp(&b.0.im))
    });
    super::system::split_degenerate(rotor, &mut pairs);
    Ok(pairs
        .into_iter()
        .map(|(lambda, q)| super::system::describe_with_mass(rotor, &mass, lambda, q))
        .collect())
}

/// The static deflection of the lateral DOFs of any linear rotor under gravity,
/// K q = -g M e_y (e_y: one at each station's y), with the stiffness at rest: the 4-DOF
/// rotor's sag (M + m_u) g / k. No bearing reactions (the 4-DOF rotor's support is its shaft
/// stiffness); a finite-element rotor's `fe::static_deflection` adds them.
pub fn static_sag(
    rotor: &dyn LinearRotor,
) -> Result<crate::fe::StaticResults, crate::fe::StaticError> {
    use faer::linalg::solvers::Solve;
    use faer::Mat;
    let g = crate::fe::static_deflection::GRAVITY_M_S2;
    let lat: Vec<usize> = (0..rotor.dofs())
        .filter(|&i| !rotor.is_torsional(i))
        .collect();
    let stations = rotor.stations();
    let is_y = |i: usize| stations.iter().any(|&(_, y)| y == i);
    let (m, k) = (rotor.mass(), rotor.stiffness(0.0));
    let n = lat.len();
    let mut kr = Mat::<f64>::zeros(n, n);
    let mut f = Mat::<f64>::zeros(n, 1);
    let mut weight = 0.0;
    for (a, &i) in lat.iter().enumerate() {
        for (b, &j) in lat.iter().enumerate() {
            kr[(a, b)] = k[(i, j)];
            if is_y(j) {
                f[(a, 0)] -= g * m[(i, j)];
                if is_y(i) {
                    weight += g * m[(i, j)];
                }
            }
        }
    }
    let q = kr.partial_piv_lu().solve(&f);
    let residual = (0..n)
        .map(|a| ((0..n).map(|b| kr[(a, b)] * q[(b, 0)]).sum::<f64>() - f[(a, 0)]).abs())
        .fold(0.0, f64::max);
    let scale = (0..n).map(|a| f[(a, 0)].abs()).fold(0.0, f64::max);
    if !q.col(0).iter().all(|v| v.is_finite()) || residual > 1e-6 * scale.max(f64::MIN_POSITIVE) {
        return Err(crate::fe::StaticError);
    }
    let at = |i: usize| lat.iter().position(|&l| l == i).map_or(0.0, |a| q[(a, 0)]);
    Ok(crate::fe::StaticResults {
        position_m: rotor.station_positions_m(),
        x_m: stations.iter().map(|&(x, _)| at(x)).collect(),
        y_m: stations.iter().map(|&(_, y)| at(y)).collect(),
        reactions: Vec::new(),
        weight_n: weight,
    })
}

/// Which fluid-film bearing `rotorsim bearing` (and Python's `bearing`) reads, at which
/// speeds: its index in `rotor.bearings` and the speeds (rpm), each checked (> 0: a film carries
/// no load at rest; the node one of a fluid-film bearing's).
pub fn fluid_film_request(
    rotor: &crate::fe::RotorDescription,
    node: i64,
    speeds_rpm: &[f64],
) -> Result<usize, OptionError> {
    if speeds_rpm.is_empty() {
        return Err(OptionError::new(
            "speed_rpm",
            "(none)",
            "give at least one speed (rpm)",
        ));
    }
    if let Some(s) = speeds_rpm.iter().find(|s| !(s.is_finite() && **s > 0.0)) {
        return Err(OptionError::new(
            "speed_rpm",
            s,
            "must be a finite speed > 0 (rpm): a fluid film carries no load at rest",
        ));
    }
    let films: Vec<usize> = rotor
        .bearings
        .iter()
        .filter_map(|b| b.film().map(|f| f.node))
        .collect();
    rotor
        .bearings
        .iter()
        .position(|b| b.film().is_some_and(|f| i64::try_from(f.node) == Ok(node)))
        .ok_or_else(|| {
            OptionError::new(
                "node",
                node,
                if films.is_empty() {
                    "the case has no fluid-film bearing ([bearing.fluid_film])".to_string()
                } else {
                    format!("must be the node of a fluid-film bearing: one of {films:?}")
                },
            )
        })
}
