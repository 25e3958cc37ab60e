//! The case-file schema: what a user writes, with every field's unit in its name and its
//! default (Table 1 of the paper, the fig9 case) in `Default`.

use serde::{Deserialize, Serialize};

/// A whole case file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// Case name, used for the output directory.
    pub name: String,
    /// Which degrees of freedom: `lateral-torsional` (theta, psi, X, Y) or `lateral` (theta, X, Y).
    #[serde(default)]
    pub model: ModelName,
    /// `paper` (linearised A(psi), the default) or `exact-rotation` (erratum 6).
    #[serde(default)]
    pub formulation: FormulationName,
    /// Rotor data (Table 1).
    #[serde(default)]
    pub rotor: RotorSection,
    /// The stator; omit the table for a run without rub.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stator: Option<StatorSection>,
    /// Bearing cross-coupling.
    #[serde(default)]
    pub bearing: BearingSection,
    /// The motor drive.
    #[serde(default)]
    pub drive: DriveSection,
    /// Integration settings.
    #[serde(default)]
    pub solver: SolverSection,
    /// Rules that end a run early.
    #[serde(default)]
    pub stop: StopSection,
    /// The dotted keys the user wrote, tables included (`drive`, `drive.ramp_time_s`), in the
    /// file and in `--set` overrides; empty for a built-in case. Not part of
    /// the schema: filled by [`super::parse_case_text`] and [`super::apply_overrides`], read by
    /// validation to warn about a written field that the chosen options ignore.
    #[serde(skip)]
    pub written: std::collections::BTreeSet<String>,
}

/// Model choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModelName {
    /// theta, psi, X, Y.
    #[default]
    LateralTorsional,
    /// theta, X, Y.
    Lateral,
}

/// Formulation of the unbalance rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FormulationName {
    /// The paper's eq (10)-(21).
    #[default]
    Paper,
    /// Exact rotation A(theta + psi).
    ExactRotation,
}

/// Rotor data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RotorSection {
    /// Modal disk mass M (kg).
    pub disk_mass_kg: f64,
    /// Disk polar moment of inertia J_D (kg m^2).
    pub disk_inertia_kg_m2: f64,
    /// Motor polar moment of inertia J_M (kg m^2).
    pub motor_inertia_kg_m2: f64,
    /// Disk outer radius R_D (m).
    pub disk_radius_m: f64,
    /// Unbalance mass m_u (kg).
    pub unbalance_mass_kg: f64,
    /// Unbalance position (e_x, e_y) in the disk frame (m).
    pub unbalance_eccentricity_m: [f64; 2],
    /// Lateral shaft stiffness k = k_XX = k_YY (N/m).
    pub lateral_stiffness_n_per_m: f64,
    /// Lateral modal damping ratio zeta_l (-).
    pub lateral_damping_ratio: f64,
    /// Torsional stiffness k_T (N m/rad), or `"tuned-to-lateral"` for omega_T = omega_L.
    pub torsional_stiffness_nm_per_rad: TorsionalStiffness,
    /// Torsional modal damping ratio zeta_T (-).
    pub torsional_damping_ratio: f64,
    /// Gravity g along -Y (m/s^2), on the disk and the unbalance (its m_u g e torque on the
    /// rotation too); 0: none, as in the paper. A horizontal rotor has 9.81.
    #[serde(skip_serializing_if = "is_default")]
    pub gravity_m_s2: f64,
    /// A constant force (F_x, F_y) on the disk centre (N); default none.
    #[serde(skip_serializing_if = "is_default")]
    pub side_load_n: [f64; 2],
    /// Anisotropic support stiffness k_XX (N/m); default `lateral_stiffness_n_per_m`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stiffness_xx_n_per_m: Option<f64>,
    /// Anisotropic support stiffness k_YY (N/m); default `lateral_stiffness_n_per_m`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stiffness_yy_n_per_m: Option<f64>,
    /// Support damping C_XX (N s/m); default 2 zeta_l sqrt(k_XX (M + m_u)).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_xx_n_s_per_m: Option<f64>,
    /// Support damping C_YY (N s/m); default 2 zeta_l sqrt(k_YY (M + m_u)).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_yy_n_s_per_m: Option<f64>,
}

impl Default for RotorSection {
    fn default() -> Self {
        Self {
            disk_mass_kg: 16.47,
            disk_inertia_kg_m2: 0.1861,
            motor_inertia_kg_m2: 0.36,
            disk_radius_m: 0.15,
            unbalance_mass_kg: 1e-4,
            unbalance_eccentricity_m: [0.15, 0.0],
            lateral_stiffness_n_per_m: 5e5,
            lateral_damping_ratio: 0.0175,
            torsional_stiffness_nm_per_rad: TorsionalStiffness::Value(25e3),
            torsional_damping_ratio: 1.23e-3,
            gravity_m_s2: 0.0,
            side_load_n: [0.0, 0.0],
            stiffness_xx_n_per_m: None,
            stiffness_yy_n_per_m: None,
            damping_xx_n_s_per_m: None,
            damping_yy_n_s_per_m: None,
        }
    }
}

/// Torsional stiffness: a number (N m/rad) or the tuning omega_T = omega_L.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged, try_from = "toml::Value")]
pub enum TorsionalStiffness {
    /// k_T in N m/rad.
    Value(f64),
    /// k_T = omega_L^2 J_red.
    Tuned(TunedToLateral),
}

/// The keyword `"tuned-to-lateral"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TunedToLateral {
    /// omega_T = omega_L.
    TunedToLateral,
}

/// The stator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StatorSection {
    /// Radial clearance Delta (m).
    pub clearance_m: f64,
    /// Radial contact stiffness k_s (N/m).
    pub stiffness_n_per_m: f64,
    /// Sliding friction coefficient (-).
    pub friction_coefficient: f64,
    /// `sliding` (default: the friction opposes the actual sliding velocity at the contact
    /// point) or `paper` (eq 24 as printed: it opposes forward sliding always).
    pub friction_law: FrictionLawName,
    /// Regularisation width v_eps of the sliding law (m/s): F_t = mu F_N tanh(v_rel / v_eps).
    pub sliding_velocity_scale_m_s: f64,
    /// Dissipation in the normal force: `{ model = "none" }` (the paper's elastic contact),
    /// `{ model = "kelvin-voigt", damping_n_s_per_m = c }` or
    /// `{ model = "hunt-crossley", damping_s_per_m = chi }` (docs/contacts.md).
    #[serde(skip_serializing_if = "is_default")]
    pub contact_damping: ContactDampingTable,
    /// Centre of the stator ring relative to the bearing axis (x, y) (m); default centred.
    #[serde(skip_serializing_if = "is_default")]
    pub centre_offset_m: [f64; 2],
    /// A moving stator's mass m_s (kg), > 0: the stator becomes a 2-DOF mass on a spring and
    /// damper (docs/contacts.md); default none, the paper's rigid, fixed stator.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// A moving stator's support stiffness, both directions (N/m), > 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub support_stiffness_n_per_m: Option<f64>,
    /// Its support stiffness along x (N/m), instead of the isotropic value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub support_stiffness_x_n_per_m: Option<f64>,
    /// Its support stiffness along y (N/m), instead of the isotropic value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub support_stiffness_y_n_per_m: Option<f64>,
    /// A moving stator's support damping, both directions (N s/m), >= 0; default 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub support_damping_n_s_per_m: Option<f64>,
    /// Its support damping along x (N s/m), instead of the isotropic value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub support_damping_x_n_s_per_m: Option<f64>,
    /// Its support damping along y (N s/m), instead of the isotropic value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub support_damping_y_n_s_per_m: Option<f64>,
}

/// The contact damping model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactDampingModel {
    /// Elastic: F_N = k_s delta (the paper).
    #[default]
    None,
    /// F_N = max(0, k_s delta + c delta').
    KelvinVoigt,
    /// F_N = max(0, k_s delta (1 + chi delta')).
    HuntCrossley,
}

/// `stator.contact_damping`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactDampingTable {
    /// `none`, `kelvin-voigt` or `hunt-crossley`.
    pub model: ContactDampingModel,
    /// Kelvin-Voigt damping c (N s/m), > 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_n_s_per_m: Option<f64>,
    /// Hunt-Crossley chi (s/m), > 0: F_N = k_s delta (1 + chi delta').
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_s_per_m: Option<f64>,
}

impl Default for StatorSection {
    /// Table 1's stator with the sliding friction law (what a `[stator]` table without a
    /// `friction_law` gets); the paper's cases set `paper` explicitly.
    fn default() -> Self {
        Self {
            clearance_m: 1.7e-5,
            stiffness_n_per_m: 5e8,
            friction_coefficient: 0.2,
            friction_law: FrictionLawName::Sliding,
            sliding_velocity_scale_m_s: 1e-3,
            contact_damping: ContactDampingTable::default(),
            centre_offset_m: [0.0, 0.0],
            mass_kg: None,
            support_stiffness_n_per_m: None,
            support_stiffness_x_n_per_m: None,
            support_stiffness_y_n_per_m: None,
            support_damping_n_s_per_m: None,
            support_damping_x_n_s_per_m: None,
            support_damping_y_n_s_per_m: None,
        }
    }
}

impl StatorSection {
    /// The paper's stator of clearance `clearance_m`, with eq (24) as printed.
    pub fn paper(clearance_m: f64) -> Self {
        Self {
            clearance_m,
            friction_law: FrictionLawName::Paper,
            ..Self::default()
        }
    }
}

/// The direction law of the rub friction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FrictionLawName {
    /// Opposes the sliding velocity v_rel, regularised by tanh(v_rel / v_eps).
    #[default]
    Sliding,
    /// Eq (24) as printed: opposes forward sliding, whatever v_rel.
    Paper,
}

/// Bearing settings.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BearingSection {
    /// `false`, `true` (Tam et al.: lambda 0.125, m_f 4.6 kg) or `{ lambda, fluid_mass_kg }`.
    pub cross_coupling: CrossCouplingSetting,
    /// With cross-coupling: `false` (eq 25 as the paper, no fluid inertia) or `true`, the
    /// full Tam/Muszynska film adding m_f Z'' and the stiffness -m_f lambda^2 Omega^2.
    #[serde(skip_serializing_if = "is_default")]
    pub fluid_inertia: bool,
}

/// Cross-coupling: off, Tam's values, or given values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged, try_from = "toml::Value")]
pub enum CrossCouplingSetting {
    /// `false`: none; `true`: lambda 0.125, m_f 4.6 kg.
    Switch(bool),
    /// Given values.
    Values(CrossCouplingTable),
}

impl Default for CrossCouplingSetting {
    fn default() -> Self {
        Self::Switch(false)
    }
}

/// Tam et al. coefficients.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrossCouplingTable {
    /// Average circumferential fluid velocity ratio lambda (-).
    pub lambda: f64,
    /// Fluid inertia m_f (kg).
    pub fluid_mass_kg: f64,
}

/// Drive profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DriveProfile {
    /// Torque by inverse dynamics of a constant-acceleration speed ramp.
    #[default]
    Ramp,
    /// Torque by inverse dynamics of a cycloidal speed ramp.
    Cycloid,
    /// A constant torque `torque_nm`.
    ConstantTorque,
    /// theta(t) prescribed: a linear speed ramp from `initial_speed_rpm` to `target_speed_rpm`.
    PrescribedSpeed,
    /// T = stall_torque_nm (1 - speed / no_load_speed_rpm).
    LinearTorqueSpeed,
    /// Kloss curve of an induction motor.
    InductionMotor,
    /// PI speed control tracking the ramp or cycloid `reference`, with a torque limit.
    PiSpeedControl,
    /// Torque or speed against time from the CSV file `table_file`.
    Table,
}

/// The speed reference a PI controller tracks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReferenceProfile {
    /// Linear ramp (a step when `ramp_time_s` = 0).
    #[default]
    Ramp,
    /// Cycloidal ramp.
    Cycloid,
}

/// Where the lateral motion starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum InitialOrbitName {
    /// At rest.
    #[default]
    Rest,
    /// On the linear steady unbalance orbit at `initial_speed_rpm`.
    Steady,
}

/// The motor drive.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DriveSection {
    /// `ramp`, `cycloid`, `constant-torque`, `prescribed-speed`, `linear-torque-speed`,
    /// `induction-motor`, `pi-speed-control` or `table`.
    pub profile: DriveProfile,
    /// Speed at the end of the ramp (rpm).
    pub target_speed_rpm: f64,
    /// Speed at t = 0 (rpm).
    pub initial_speed_rpm: f64,
    /// Duration of the speed ramp (s).
    pub ramp_time_s: f64,
    /// Motor torque for `constant-torque` (N m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub torque_nm: Option<f64>,
    /// `rest` (default) or `steady`: the lateral motion starts on the linear steady unbalance
    /// orbit at `initial_speed_rpm` (for run-downs).
    #[serde(skip_serializing_if = "is_default")]
    pub initial_orbit: InitialOrbitName,
    /// Torque at rest for `linear-torque-speed` (N m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stall_torque_nm: Option<f64>,
    /// Speed of zero torque for `linear-torque-speed` (rpm).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub no_load_speed_rpm: Option<f64>,
    /// Synchronous speed for `induction-motor` (rpm).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub synchronous_speed_rpm: Option<f64>,
    /// Breakdown torque for `induction-motor` (N m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub breakdown_torque_nm: Option<f64>,
    /// Slip at the breakdown torque for `induction-motor` (-).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub breakdown_slip: Option<f64>,
    /// What `pi-speed-control` tracks: `ramp` (default) or `cycloid`.
    #[serde(skip_serializing_if = "is_default")]
    pub reference: ReferenceProfile,
    /// K_p for `pi-speed-control` (N m s/rad).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub proportional_gain_nm_s_per_rad: Option<f64>,
    /// K_i for `pi-speed-control` (N m/rad).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub integral_gain_nm_per_rad: Option<f64>,
    /// Torque limit for `pi-speed-control` (N m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub torque_limit_nm: Option<f64>,
    /// CSV file for `table` (relative to the case file): a header `t_s,torque_nm` or
    /// `t_s,speed_rpm`, then rows with strictly ascending times from 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub table_file: Option<String>,
    /// A load torque opposing the rotation; none when omitted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub load: Option<LoadSection>,
}

pub(super) fn is_default<T: Default + PartialEq>(v: &T) -> bool {
    *v == T::default()
}

/// A load torque T_L = constant_torque_nm tanh(speed / zero_speed_band) +
/// quadratic_coefficient speed |speed|, opposing the rotation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LoadSection {
    /// Constant part (N m), >= 0: friction, a brake.
    pub constant_torque_nm: f64,
    /// Speed band over which the constant part fades to zero at rest (rpm), > 0.
    pub zero_speed_band_rpm: f64,
    /// Quadratic part k_q (N m per (rad/s)^2), >= 0: fans, pumps.
    pub quadratic_coefficient_nm_s2: f64,
}

impl Default for LoadSection {
    fn default() -> Self {
        Self {
            constant_torque_nm: 0.0,
            zero_speed_band_rpm: 10.0,
            quadratic_coefficient_nm_s2: 0.0,
        }
    }
}

impl Default for DriveSection {
    fn default() -> Self {
        Self {
            profile: DriveProfile::Ramp,
            target_speed_rpm: 10_000.0,
            initial_speed_rpm: 0.0,
            ramp_time_s: 20.0,
            torque_nm: None,
            initial_orbit: InitialOrbitName::Rest,
            stall_torque_nm: None,
            no_load_speed_rpm: None,
            synchronous_speed_rpm: None,
            breakdown_torque_nm: None,
            breakdown_slip: None,
            reference: ReferenceProfile::Ramp,
            proportional_gain_nm_s_per_rad: None,
            integral_gain_nm_per_rad: None,
            torque_limit_nm: None,
            table_file: None,
            load: None,
        }
    }
}

/// Integration method names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MethodName {
    /// Dormand-Prince 8(5,3).
    #[default]
    Dop853,
    /// Dormand-Prince 5(4).
    Dopri5,
    /// Adams-Bashforth-Moulton PECE.
    Abm,
    /// Classical RK4 at `fixed_step_s`.
    Rk4,
}

/// Integration settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SolverSection {
    /// `dop853`, `dopri5`, `abm` or `rk4`.
    pub method: MethodName,
    /// Relative tolerance (-).
    pub rtol: f64,
    /// Recording interval of the time series (s).
    pub output_step_s: f64,
    /// Simulated time (s).
    pub end_time_s: f64,
    /// Largest internal step (s); unlimited when absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_step_s: Option<f64>,
    /// Fixed step for `rk4` (s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fixed_step_s: Option<f64>,
    /// Samples of each switching function inside every step (event search).
    pub event_samples: usize,
    /// Largest number of internal steps before the run stops as a solver failure.
    pub max_steps: u64,
}

impl Default for SolverSection {
    fn default() -> Self {
        Self {
            method: MethodName::Dop853,
            rtol: 1e-9,
            output_step_s: 1e-3,
            end_time_s: 20.0,
            max_step_s: None,
            fixed_step_s: None,
            event_samples: 4,
            max_steps: 100_000_000,
        }
    }
}

/// Rules that end a run before its end time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StopSection {
    /// Stop when R exceeds this multiple of the clearance (-).
    pub runaway_clearance_multiple: f64,
    /// Stop when the contact stays closed with backward whirl for this long (s).
    pub dry_whip_contact_s: f64,
}

impl Default for StopSection {
    fn default() -> Self {
        Self {
            runaway_clearance_multiple: 3.0,
            dry_whip_contact_s: 0.02,
        }
    }
}

impl Default for CaseFile {
    /// The paper's fig9 case: lateral-torsional, k_T = 25 kN m/rad, clearance 1.7e-5 m.
    fn default() -> Self {
        Self {
            name: "fig9-torsion-stiff-rub".into(),
            model: ModelName::LateralTorsional,
            formulation: FormulationName::Paper,
            rotor: RotorSection::default(),
            stator: Some(StatorSection::paper(1.7e-5)),
            bearing: BearingSection::default(),
            drive: DriveSection::default(),
            solver: SolverSection::default(),
            stop: StopSection::default(),
            written: std::collections::BTreeSet::new(),
        }
    }
}

impl TryFrom<toml::Value> for TorsionalStiffness {
    type Error = String;
    fn try_from(v: toml::Value) -> Result<Self, String> {
        match v {
            toml::Value::Float(x) => Ok(Self::Value(x)),
            toml::Value::Integer(i) => Ok(Self::Value(i as f64)),
            toml::Value::String(s) if s == "tuned-to-lateral" => {
                Ok(Self::Tuned(TunedToLateral::TunedToLateral))
            }
            other => Err(format!(
                "expected a number (N m/rad) or \"tuned-to-lateral\", found {other}"
            )),
        }
    }
}

impl TryFrom<toml::Value> for CrossCouplingSetting {
    type Error = String;
    fn try_from(v: toml::Value) -> Result<Self, String> {
        match v {
            toml::Value::Boolean(b) => Ok(Self::Switch(b)),
            toml::Value::Table(t) => CrossCouplingTable::deserialize(toml::Value::Table(t))
                .map(Self::Values)
                .map_err(|e| e.to_string()),
            other => Err(format!(
                "expected false, true or {{ lambda = 0.125, fluid_mass_kg = 4.6 }}, found {other}"
            )),
        }
    }
}
