//! Validation: a [`CaseFile`] becomes a [`Case`] (checked, in SI) or a [`CaseError`] naming
//! the field, the value and what is allowed.

use super::error::CaseError;
use super::schema::{
    CaseFile, CrossCouplingSetting, DriveProfile, FormulationName, FrictionLawName,
    InitialOrbitName, MethodName, ModelName, ReferenceProfile, TorsionalStiffness,
};
use super::shared_rules::{self, Schema};
use crate::model::{
    state, CrossCoupling, Drive, DriveTable, EquationsOfMotion, Formulation, InitialOrbit,
    LoadTorque, ModelKind, RotorParameters, SpeedProfile, TableKind,
};
use crate::units::rpm_to_rad_s;

/// Integration settings, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverSettings {
    /// Method.
    pub method: ode::Method,
    /// Relative tolerance.
    pub rtol: f64,
    /// Recording interval (s).
    pub output_step_s: f64,
    /// Simulated time (s).
    pub end_time_s: f64,
    /// Largest internal step (s).
    pub max_step_s: Option<f64>,
    /// Fixed step (s), for RK4.
    pub fixed_step_s: Option<f64>,
    /// Samples per step in the event search.
    pub event_samples: usize,
    /// Largest number of internal steps.
    pub max_steps: u64,
}

/// Stop rules, checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StopRules {
    /// Runaway radius as a multiple of the clearance.
    pub runaway_clearance_multiple: f64,
    /// Duration of closed contact with backward whirl that ends the run (s).
    pub dry_whip_contact_s: f64,
}

/// A case ready to run.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Case name.
    pub name: String,
    /// Where it came from (file name or `built-in case`).
    pub source: String,
    /// Equations of motion: rotor and drive.
    pub eom: EquationsOfMotion,
    /// Integration settings.
    pub solver: SolverSettings,
    /// Stop rules.
    pub stop: StopRules,
    /// Legal but suspicious choices, in words.
    pub warnings: Vec<String>,
    /// The case file it was built from (written back with the results).
    pub file: CaseFile,
}

pub(super) struct Check<'a> {
    pub(super) file: &'a str,
}

impl Check<'_> {
    pub(super) fn fail<T>(
        &self,
        field: &str,
        value: impl std::fmt::Display,
        allowed: &str,
    ) -> Result<T, CaseError> {
        Err(CaseError::Invalid {
            file: self.file.into(),
            field: field.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        })
    }
    pub(super) fn positive(&self, field: &str, v: f64, unit: &str) -> Result<f64, CaseError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            self.fail(field, v, &format!("must be a finite number > 0 ({unit})"))
        }
    }
    pub(super) fn non_negative(&self, field: &str, v: f64, unit: &str) -> Result<f64, CaseError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            self.fail(field, v, &format!("must be a finite number >= 0 ({unit})"))
        }
    }
    pub(super) fn within(
        &self,
        field: &str,
        v: f64,
        lo: f64,
        hi: f64,
        lo_open: bool,
        hi_open: bool,
    ) -> Result<f64, CaseError> {
        let lo_ok = if lo_open { v > lo } else { v >= lo };
        let hi_ok = if hi_open { v < hi } else { v <= hi };
        if v.is_finite() && lo_ok && hi_ok {
            Ok(v)
        } else {
            let (l, r) = (
                if lo_open { "(" } else { "[" },
                if hi_open { ")" } else { "]" },
            );
            self.fail(field, v, &format!("must lie in {l}{lo}, {hi}{r}"))
        }
    }
    /// The value of an optional field that `profile` needs.
    fn given(&self, field: &str, v: Option<f64>, profile: &str) -> Result<f64, CaseError> {
        match v {
            Some(v) => Ok(v),
            None => self.fail(
                field,
                "none",
                &format!("must be given for profile = \"{profile}\""),
            ),
        }
    }

    /// Reads the drive table `name` (relative to the case file's folder).
    fn table(&self, name: &str, rigid_inertia: f64) -> Result<DriveTable, CaseError> {
        let field = "drive.table_file";
        let shown = format!("{name:?}");
        let path = std::path::Path::new(self.file)
            .parent()
            .map_or_else(|| name.into(), |dir| dir.join(name));
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) => {
                return self.fail(
                    field,
                    &shown,
                    &format!("cannot be read ({}): {e}", path.display()),
                )
            }
        };
        let mut lines = text
            .lines()
            .map(str::trim)
            .enumerate()
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let header: Vec<&str> = lines
            .next()
            .map(|(_, l)| l.split(',').map(str::trim).collect())
            .unwrap_or_default();
        let kind = match header.as_slice() {
            ["t_s", "torque_nm"] => TableKind::Torque,
            ["t_s", "speed_rpm"] => TableKind::Speed,
            _ => {
                return self.fail(
                    field,
                    &shown,
                    &format!(
                        "needs the header `t_s,torque_nm` or `t_s,speed_rpm`, found `{}`",
                        header.join(",")
                    ),
                )
            }
        };
        let (mut times, mut values) = (Vec::new(), Vec::new());
        for (i, line) in lines {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let parsed: Vec<f64> = cells.iter().filter_map(|x| x.parse().ok()).collect();
            if cells.len() != 2 || parsed.len() != 2 || !parsed.iter().all(|v| v.is_finite()) {
                return self.fail(
                    field,
                    &shown,
                    &format!("line {}: needs two finite numbers, found `{line}`", i + 1),
                );
            }
            if times.last().is_some_and(|&t: &f64| parsed[0] <= t) {
                return self.fail(
                    field,
                    &shown,
                    &format!(
                        "line {}: times must be strictly ascending, found {} after {}",
                        i + 1,
                        parsed[0],
                        times.last().copied().unwrap_or_default()
                    ),
                );
            }
            if times.is_empty() && parsed[0] != 0.0 {
                return self.fail(
                    field,
                    &shown,
                    &format!(
                        "line {}: the first time must be 0, found {}",
                        i + 1,
                        parsed[0]
                    ),
                );
            }
            times.push(parsed[0]);
            values.push(match kind {
                TableKind::Torque => parsed[1],
                TableKind::Speed => rpm_to_rad_s(parsed[1]),
            });
        }
        if times.len() < 2 {
            return self.fail(field, &shown, "needs at least two rows");
        }
        Ok(DriveTable {
            times_s: times,
            values,
            kind,
            rigid_inertia_kg_m2: rigid_inertia,
        })
    }

    pub(super) fn finite(&self, field: &str, v: f64, unit: &str) -> Result<f64, CaseError> {
        if v.is_finite() {
            Ok(v)
        } else {
            self.fail(field, v, &format!("must be a finite number ({unit})"))
        }
    }
}

/// One warning for each field the user wrote (`CaseFile::written`, never a default) that the
/// options chosen ignore: its key, its value and why it has no effect.
fn ignored_fields(cf: &CaseFile) -> Vec<String> {
    let (d, s) = (&cf.drive, &cf.solver);
    let profile = match d.profile {
        DriveProfile::Ramp => "ramp",
        DriveProfile::Cycloid => "cycloid",
        DriveProfile::ConstantTorque => "constant-torque",
        DriveProfile::PrescribedSpeed => "prescribed-speed",
        DriveProfile::LinearTorqueSpeed => "linear-torque-speed",
        DriveProfile::InductionMotor => "induction-motor",
        DriveProfile::PiSpeedControl => "pi-speed-control",
        DriveProfile::Table => "table",
    };
    // (key, its value, whether the chosen options ignore it, why)
    let mut rules: Vec<(&str, String, bool, String)> = vec![
        (
            "drive.target_speed_rpm",
            d.target_speed_rpm.to_string(),
            d.profile == DriveProfile::ConstantTorque,
            "profile = \"constant-torque\" applies drive.torque_nm; the speed follows from the dynamics".into(),
        ),
        (
            "drive.ramp_time_s",
            d.ramp_time_s.to_string(),
            d.profile == DriveProfile::ConstantTorque,
            "profile = \"constant-torque\" has no speed ramp".into(),
        ),
        (
            "drive.torque_nm",
            d.torque_nm.unwrap_or_default().to_string(),
            d.profile != DriveProfile::ConstantTorque,
            format!("profile = \"{profile}\" sets the motor torque from its speed profile; only \"constant-torque\" reads drive.torque_nm"),
        ),
        (
            "drive.initial_speed_rpm",
            d.initial_speed_rpm.to_string(),
            d.profile == DriveProfile::PrescribedSpeed && d.ramp_time_s == 0.0,
            "with profile = \"prescribed-speed\" and drive.ramp_time_s = 0 the rotor turns at drive.target_speed_rpm from t = 0".into(),
        ),
        (
            "solver.max_step_s",
            s.max_step_s.unwrap_or_default().to_string(),
            s.method == MethodName::Rk4,
            "method = \"rk4\" steps at solver.fixed_step_s".into(),
        ),
    ];
    match &cf.stator {
        Some(st) => rules.push((
            "stator.sliding_velocity_scale_m_s",
            st.sliding_velocity_scale_m_s.to_string(),
            st.friction_law == FrictionLawName::Paper,
            "it is the width of friction_law = \"sliding\"; friction_law = \"paper\" (eq 24 as printed) has none".into(),
        )),
        None => {
            let why = "both stop rules concern the contact, and there is no [stator] table";
            rules.push((
                "stop.runaway_clearance_multiple",
                cf.stop.runaway_clearance_multiple.to_string(),
                true,
                why.into(),
            ));
            rules.push((
                "stop.dry_whip_contact_s",
                cf.stop.dry_whip_contact_s.to_string(),
                true,
                why.into(),
            ));
        }
    }
    rules
        .into_iter()
        .filter(|(key, _, ignored, _)| *ignored && cf.written.contains(*key))
        .map(|(key, value, _, why)| format!("{key} = {value} is ignored: {why}"))
        .collect()
}

impl Case {
    /// Checks `file` (read from `source`) and converts it to SI.
    pub fn from_file(cf: &CaseFile, source: &str) -> Result<Self, CaseError> {
        let c = Check { file: source };
        let mut warnings = Vec::new();
        let name_ok = !cf.name.is_empty()
            && cf.name.len() <= 100
            && cf
                .name
                .chars()
                .all(|ch| ch.is_ascii_alphanumeric() || "-_.".contains(ch))
            && !cf.name.starts_with('.');
        if !name_ok {
            return c.fail("name", format!("{:?}", cf.name), "must be 1-100 characters of letters, digits, '-', '_' or '.', not starting with '.'");
        }
        let r = &cf.rotor;
        let disk_mass = c.positive("rotor.disk_mass_kg", r.disk_mass_kg, "kg")?;
        let j_d = c.positive("rotor.disk_inertia_kg_m2", r.disk_inertia_kg_m2, "kg m^2")?;
        let j_m = c.positive("rotor.motor_inertia_kg_m2", r.motor_inertia_kg_m2, "kg m^2")?;
        let r_d = c.positive("rotor.disk_radius_m", r.disk_radius_m, "m")?;
        let m_u = c.non_negative("rotor.unbalance_mass_kg", r.unbalance_mass_kg, "kg")?;
        let ex = c.finite(
            "rotor.unbalance_eccentricity_m[0]",
            r.unbalance_eccentricity_m[0],
            "m",
        )?;
        let ey = c.finite(
            "rotor.unbalance_eccentricity_m[1]",
            r.unbalance_eccentricity_m[1],
            "m",
        )?;
        let k = c.positive(
            "rotor.lateral_stiffness_n_per_m",
            r.lateral_stiffness_n_per_m,
            "N/m",
        )?;
        let zeta_l = c.within(
            "rotor.lateral_damping_ratio",
            r.lateral_damping_ratio,
            0.0,
            1.0,
            false,
            true,
        )?;
        let zeta_t = c.within(
            "rotor.torsional_damping_ratio",
            r.torsional_damping_ratio,
            0.0,
            1.0,
            false,
            true,
        )?;
        let lateral_mass = disk_mass + m_u;
        let e2 = ex * ex + ey * ey;
        let j_red = crate::model::reduced_inertia(j_m, j_d + m_u * e2);
        let k_t = match r.torsional_stiffness_nm_per_rad {
            TorsionalStiffness::Value(v) => {
                c.positive("rotor.torsional_stiffness_nm_per_rad", v, "N m/rad")?
            }
            TorsionalStiffness::Tuned(_) => k / lateral_mass * j_red,
        };
        let stator = match &cf.stator {
            None => None,
            Some(s) => Some(shared_rules::stator(
                &c,
                "stator",
                &shared_rules::StatorFields {
                    clearance_m: s.clearance_m,
                    stiffness_n_per_m: s.stiffness_n_per_m,
                    friction_coefficient: s.friction_coefficient,
                    friction_law: s.friction_law,
                    sliding_velocity_scale_m_s: s.sliding_velocity_scale_m_s,
                    contact_damping: &s.contact_damping,
                    centre_offset_m: s.centre_offset_m,
                },
                Schema::FourDof,
                &mut warnings,
            )?),
        };
        let cross_coupling = match &cf.bearing.cross_coupling {
            CrossCouplingSetting::Switch(false) => None,
            CrossCouplingSetting::Switch(true) => Some(CrossCoupling {
                lambda: 0.125,
                fluid_mass_kg: 4.6,
            }),
            CrossCouplingSetting::Values(v) => Some(CrossCoupling {
                lambda: c.within(
                    "bearing.cross_coupling.lambda",
                    v.lambda,
                    0.0,
                    1.0,
                    false,
                    false,
                )?,
                fluid_mass_kg: c.non_negative(
                    "bearing.cross_coupling.fluid_mass_kg",
                    v.fluid_mass_kg,
                    "kg",
                )?,
            }),
        };
        let supports = super::validate_options::supports(&c, cf, k, zeta_l, lateral_mass)?;
        let (gravity_m_s2, side_load_n) = super::validate_options::external_loads(&c, cf)?;
        let fluid_inertia = super::validate_options::fluid_inertia(&c, cf)?;
        let params = RotorParameters {
            kind: match cf.model {
                ModelName::LateralTorsional => ModelKind::LateralTorsional,
                ModelName::Lateral => ModelKind::Lateral,
            },
            formulation: match cf.formulation {
                FormulationName::Paper => Formulation::Paper,
                FormulationName::ExactRotation => Formulation::ExactRotation,
            },
            disk_mass_kg: disk_mass,
            disk_inertia_kg_m2: j_d,
            motor_inertia_kg_m2: j_m,
            disk_radius_m: r_d,
            unbalance_mass_kg: m_u,
            eccentricity_m: [ex, ey],
            lateral_stiffness_n_per_m: k,
            lateral_damping_n_s_per_m: crate::model::lateral_damping(zeta_l, k, lateral_mass),
            torsional_stiffness_nm_per_rad: k_t,
            torsional_damping_nm_s_per_rad: crate::model::torsional_damping(zeta_t, k_t, j_red),
            stator,
            cross_coupling,
            fluid_inertia,
            supports,
            gravity_m_s2,
            side_load_n,
            stator_support: match &cf.stator {
                Some(s) => super::validate_options::stator_support(&c, s)?,
                None => None,
            },
        };
        let drive = Self::drive(&c, cf, params.rigid_inertia_kg_m2())?;
        let load = Self::load(&c, cf)?;
        let initial_orbit = match cf.drive.initial_orbit {
            InitialOrbitName::Rest => InitialOrbit::Rest,
            InitialOrbitName::Steady => InitialOrbit::Steady,
        };
        let s = &cf.solver;
        let end = c.positive("solver.end_time_s", s.end_time_s, "s")?;
        if let Drive::Table { table, .. } = &drive {
            let last = table.times_s.last().copied().unwrap_or(0.0);
            if last < end {
                return c.fail(
                    "drive.table_file",
                    format!("{:?}", cf.drive.table_file.as_deref().unwrap_or("")),
                    &format!(
                        "ends at t = {last} s, before solver.end_time_s = {end} s: the table must cover the run"
                    ),
                );
            }
        }
        let common = shared_rules::solver(
            &c,
            &shared_rules::SolverFields {
                rtol: s.rtol,
                end_time_s: s.end_time_s,
                output_step_s: s.output_step_s,
                max_step_s: s.max_step_s,
                event_samples: s.event_samples,
                max_steps: s.max_steps,
            },
            Schema::FourDof,
            &mut warnings,
        )?;
        let (rtol, dt, max_step) = (common.rtol, common.output_step_s, common.max_step_s);
        let fixed_step = match s.fixed_step_s {
            Some(_) if s.method != MethodName::Rk4 => {
                return c.fail("solver.fixed_step_s", s.fixed_step_s.unwrap_or_default(), "is only for method = \"rk4\"; the adaptive methods choose their own steps (limit them with solver.max_step_s)");
            }
            Some(h) if h > end => {
                return c.fail(
                    "solver.fixed_step_s",
                    h,
                    &format!("must not exceed solver.end_time_s = {end} s"),
                );
            }
            Some(h) => Some(c.positive("solver.fixed_step_s", h, "s")?),
            None if s.method == MethodName::Rk4 => {
                return c.fail(
                    "solver.fixed_step_s",
                    "none",
                    "must be given (s > 0) for method = \"rk4\"",
                );
            }
            None => None,
        };
        let (runaway_clearance_multiple, dry_whip_contact_s) = shared_rules::stop_rules(
            &c,
            cf.stop.runaway_clearance_multiple,
            cf.stop.dry_whip_contact_s,
            Schema::FourDof,
            &mut warnings,
        )?;
        let stop = StopRules {
            runaway_clearance_multiple,
            dry_whip_contact_s,
        };

        if let Some(st) = &params.stator {
            if st.stiffness_n_per_m < k {
                warnings.push(format!(
                    "stator.stiffness_n_per_m = {} is below the shaft stiffness {k} N/m: the rotor will sink deep into the stator",
                    st.stiffness_n_per_m
                ));
            }
            let contact_period =
                2.0 * std::f64::consts::PI * (lateral_mass / (k + st.stiffness_n_per_m)).sqrt();
            if dt > contact_period {
                warnings.push(format!(
                    "solver.output_step_s = {dt} s is coarser than the contact period {contact_period:.3e} s: contacts fall between recorded points (the summary's extremes are still exact)"
                ));
            }
        }
        warnings.extend(ignored_fields(cf));
        Ok(Self {
            name: cf.name.clone(),
            source: source.into(),
            eom: EquationsOfMotion {
                params,
                drive,
                load,
                initial_orbit,
            },
            solver: SolverSettings {
                method: match s.method {
                    MethodName::Dop853 => ode::Method::Dop853,
                    MethodName::Dopri5 => ode::Method::Dopri5,
                    MethodName::Abm => ode::Method::AdamsPece,
                    MethodName::Rk4 => ode::Method::Rk4,
                },
                rtol,
                output_step_s: dt,
                end_time_s: end,
                max_step_s: max_step,
                fixed_step_s: fixed_step,
                event_samples: s.event_samples,
                max_steps: s.max_steps,
            },
            stop,
            warnings,
            file: cf.clone(),
        })
    }

    pub(super) fn drive(
        c: &Check<'_>,
        cf: &CaseFile,
        rigid_inertia: f64,
    ) -> Result<Drive, CaseError> {
        let d = &cf.drive;
        let target = c.non_negative("drive.target_speed_rpm", d.target_speed_rpm, "rpm")?;
        let initial = c.non_negative("drive.initial_speed_rpm", d.initial_speed_rpm, "rpm")?;
        let (w0, w1) = (rpm_to_rad_s(initial), rpm_to_rad_s(target));
        Ok(match d.profile {
            DriveProfile::Ramp | DriveProfile::Cycloid => {
                let ramp = c.positive("drive.ramp_time_s", d.ramp_time_s, "s")?;
                let profile = if d.profile == DriveProfile::Ramp {
                    SpeedProfile::Ramp {
                        initial_rad_s: w0,
                        target_rad_s: w1,
                        ramp_time_s: ramp,
                    }
                } else {
                    SpeedProfile::Cycloid {
                        initial_rad_s: w0,
                        target_rad_s: w1,
                        ramp_time_s: ramp,
                    }
                };
                Drive::InverseDynamics {
                    profile,
                    rigid_inertia_kg_m2: rigid_inertia,
                }
            }
            DriveProfile::PrescribedSpeed => {
                let ramp = c.non_negative("drive.ramp_time_s", d.ramp_time_s, "s")?;
                Drive::PrescribedSpeed {
                    profile: SpeedProfile::Ramp {
                        initial_rad_s: if ramp > 0.0 { w0 } else { w1 },
                        target_rad_s: w1,
                        ramp_time_s: ramp,
                    },
                }
            }
            DriveProfile::ConstantTorque => match d.torque_nm {
                Some(t) => Drive::ConstantTorque {
                    torque_nm: c.finite("drive.torque_nm", t, "N m")?,
                    initial_rad_s: w0,
                },
                None => {
                    return c.fail(
                        "drive.torque_nm",
                        "none",
                        "must be given (N m) for profile = \"constant-torque\"",
                    )
                }
            },
            DriveProfile::LinearTorqueSpeed => Drive::LinearTorqueSpeed {
                stall_torque_nm: c.positive(
                    "drive.stall_torque_nm",
                    c.given(
                        "drive.stall_torque_nm",
                        d.stall_torque_nm,
                        "linear-torque-speed",
                    )?,
                    "N m",
                )?,
                no_load_speed_rad_s: rpm_to_rad_s(c.positive(
                    "drive.no_load_speed_rpm",
                    c.given(
                        "drive.no_load_speed_rpm",
                        d.no_load_speed_rpm,
                        "linear-torque-speed",
                    )?,
                    "rpm",
                )?),
                initial_rad_s: w0,
            },
            DriveProfile::InductionMotor => Drive::InductionMotor {
                synchronous_rad_s: rpm_to_rad_s(c.positive(
                    "drive.synchronous_speed_rpm",
                    c.given(
                        "drive.synchronous_speed_rpm",
                        d.synchronous_speed_rpm,
                        "induction-motor",
                    )?,
                    "rpm",
                )?),
                breakdown_torque_nm: c.positive(
                    "drive.breakdown_torque_nm",
                    c.given(
                        "drive.breakdown_torque_nm",
                        d.breakdown_torque_nm,
                        "induction-motor",
                    )?,
                    "N m",
                )?,
                breakdown_slip: c.within(
                    "drive.breakdown_slip",
                    c.given("drive.breakdown_slip", d.breakdown_slip, "induction-motor")?,
                    0.0,
                    1.0,
                    true,
                    false,
                )?,
                initial_rad_s: w0,
            },
            DriveProfile::PiSpeedControl => {
                let ramp = c.non_negative("drive.ramp_time_s", d.ramp_time_s, "s")?;
                let profile = match (d.reference, ramp > 0.0) {
                    (_, false) => SpeedProfile::Ramp {
                        initial_rad_s: w1,
                        target_rad_s: w1,
                        ramp_time_s: 0.0,
                    },
                    (ReferenceProfile::Ramp, true) => SpeedProfile::Ramp {
                        initial_rad_s: w0,
                        target_rad_s: w1,
                        ramp_time_s: ramp,
                    },
                    (ReferenceProfile::Cycloid, true) => SpeedProfile::Cycloid {
                        initial_rad_s: w0,
                        target_rad_s: w1,
                        ramp_time_s: ramp,
                    },
                };
                let pi = "pi-speed-control";
                Drive::PiSpeedControl {
                    profile,
                    initial_rad_s: w0,
                    proportional_gain: c.non_negative(
                        "drive.proportional_gain_nm_s_per_rad",
                        c.given(
                            "drive.proportional_gain_nm_s_per_rad",
                            d.proportional_gain_nm_s_per_rad,
                            pi,
                        )?,
                        "N m s/rad",
                    )?,
                    integral_gain: c.non_negative(
                        "drive.integral_gain_nm_per_rad",
                        c.given(
                            "drive.integral_gain_nm_per_rad",
                            d.integral_gain_nm_per_rad,
                            pi,
                        )?,
                        "N m/rad",
                    )?,
                    torque_limit_nm: c.positive(
                        "drive.torque_limit_nm",
                        c.given("drive.torque_limit_nm", d.torque_limit_nm, pi)?,
                        "N m",
                    )?,
                }
            }
            DriveProfile::Table => {
                let name = match &d.table_file {
                    Some(n) => n,
                    None => {
                        return c.fail(
                            "drive.table_file",
                            "none",
                            "must be given (a CSV file) for profile = \"table\"",
                        )
                    }
                };
                let table = c.table(name, rigid_inertia)?;
                // A speed table starts the rotor at its first speed.
                let initial_rad_s = match table.kind {
                    TableKind::Speed => table.values[0],
                    TableKind::Torque => w0,
                };
                Drive::Table {
                    table,
                    initial_rad_s,
                }
            }
        })
    }

    pub(super) fn load(c: &Check<'_>, cf: &CaseFile) -> Result<Option<LoadTorque>, CaseError> {
        let Some(l) = &cf.drive.load else {
            return Ok(None);
        };
        Ok(Some(LoadTorque {
            constant_nm: c.non_negative(
                "drive.load.constant_torque_nm",
                l.constant_torque_nm,
                "N m",
            )?,
            zero_speed_band_rad_s: rpm_to_rad_s(c.positive(
                "drive.load.zero_speed_band_rpm",
                l.zero_speed_band_rpm,
                "rpm",
            )?),
            quadratic_nm_s2_per_rad2: c.non_negative(
                "drive.load.quadratic_coefficient_nm_s2",
                l.quadratic_coefficient_nm_s2,
                "N m s^2/rad^2",
            )?,
        }))
    }

    /// Integrator options: the case's tolerance, and absolute tolerances of rtol times the
    /// physical scale of each state component (1e-6 m for X and Y, 1e-6 rad for psi, their
    /// rates at the natural frequencies, 1 rad and 1 rad/s for the rotation, 1e-6 J for the
    /// energy audit).
    pub fn ode_options(&self) -> ode::Options {
        let p = &self.eom.params;
        let rtol = self.solver.rtol;
        let (length, angle, energy) = (1e-6, 1e-6, 1e-6);
        let w_l = p.lateral_natural_frequency_rad_s();
        let w_t = p.torsional_natural_frequency_rad_s().max(w_l);
        let mut atol = vec![0.0; crate::model::AuditSlots::of(&self.eom).len];
        atol[state::THETA] = 1.0;
        atol[state::PSI] = angle;
        atol[state::X] = length;
        atol[state::Y] = length;
        atol[state::THETA_DOT] = 1.0;
        atol[state::PSI_DOT] = angle * w_t;
        atol[state::X_DOT] = length * w_l;
        atol[state::Y_DOT] = length * w_l;
        for i in state::MOTOR_WORK..atol.len() {
            atol[i] = energy;
        }
        for a in &mut atol {
            *a *= rtol;
        }
        ode::Options {
            rtol,
            atol: ode::AbsTol::PerComponent(atol),
            max_step: self.solver.max_step_s.unwrap_or(f64::INFINITY),
            fixed_step: self.solver.fixed_step_s,
            event_samples: self.solver.event_samples,
            max_steps: self.solver.max_steps,
            ..ode::Options::default()
        }
    }
}
