//! The case-file schema of `model = "finite-element"`: materials, shaft sections, disks,
//! bearings, point masses and the motor, in ROSS's vocabulary with units in the field names.

use serde::{Deserialize, Serialize};

/// A finite-element case file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeCaseFile {
    /// Case name, used for the output directory.
    pub name: String,
    /// Always `finite-element`.
    pub model: FiniteElementModel,
    /// Materials the sections and disks name.
    #[serde(default)]
    pub material: Vec<MaterialEntry>,
    /// Shaft sections laid end to end from node 0.
    #[serde(default)]
    pub shaft: Vec<ShaftSection>,
    /// Rigid disks at nodes.
    #[serde(default)]
    pub disk: Vec<DiskEntry>,
    /// Linear bearings (and dampers) at nodes.
    #[serde(default)]
    pub bearing: Vec<BearingEntry>,
    /// Point masses at nodes.
    #[serde(default)]
    pub point_mass: Vec<PointMassEntry>,
    /// Force elements at nodes beyond the linear bearings, each selected by its `kind`
    /// (`crate::elements`): the table is read by that kind's builder.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub element: Vec<toml::Table>,
    /// The drive motor and its coupling; omit for none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motor: Option<MotorEntry>,
    /// Gravity along -y on every mass in the start-up (m/s^2); default 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub gravity_m_s2: f64,
    /// Stators the rotor can rub (start-up transient, `rotorsim run`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub stator: Vec<FeStatorEntry>,
    /// Nodes whose motion is recorded; default every disk and stator node.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub probe: Vec<ProbeEntry>,
    /// The drive of the start-up (the 4-DOF schema's `[drive]`); default the paper's ramp.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drive: Option<Box<super::schema::DriveSection>>,
    /// Integration and reduction settings of the start-up.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solver: Option<Box<FeSolverSection>>,
    /// The stop rules (the 4-DOF schema's `[stop]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop: Option<super::schema::StopSection>,
}

/// A stator around a node: elastic contact with Coulomb friction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeStatorEntry {
    /// Node the stator surrounds.
    pub node: usize,
    /// Radius of the rotor at the contact: the friction's lever arm (m).
    pub contact_radius_m: f64,
    /// Radial clearance (m); default 1.7e-5.
    #[serde(default = "default_clearance")]
    pub clearance_m: f64,
    /// Radial contact stiffness (N/m); default 5e8.
    #[serde(default = "default_contact_stiffness")]
    pub stiffness_n_per_m: f64,
    /// Friction coefficient (-); default 0.2.
    #[serde(default = "default_friction")]
    pub friction_coefficient: f64,
    /// `sliding` (default) or `paper`, as for the 4-DOF `[stator]`.
    #[serde(default)]
    pub friction_law: super::schema::FrictionLawName,
    /// Width v_eps of the sliding law (m/s); default 1e-3.
    #[serde(default = "default_sliding_scale")]
    pub sliding_velocity_scale_m_s: f64,
    /// Dissipation in the normal force, as the 4-DOF `stator.contact_damping`; default none.
    #[serde(default, skip_serializing_if = "super::schema::is_default")]
    pub contact_damping: super::schema::ContactDampingTable,
    /// Centre of the stator ring off the bearing axis (x, y) (m), |offset| < clearance;
    /// default centred.
    #[serde(default, skip_serializing_if = "super::schema::is_default")]
    pub centre_offset_m: [f64; 2],
    /// A moving stator's ring mass m_s (kg), > 0, as the 4-DOF `stator.mass_kg`: the ring
    /// on a spring and damper, the contact on the node's motion relative to it
    /// (docs/contacts.md); default none, a fixed stator.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Its support stiffness, both directions (N/m), > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support_stiffness_n_per_m: Option<f64>,
    /// Its support stiffness along x (N/m), instead of the isotropic value.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support_stiffness_x_n_per_m: Option<f64>,
    /// Its support stiffness along y (N/m), instead of the isotropic value.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support_stiffness_y_n_per_m: Option<f64>,
    /// Its support damping, both directions (N s/m), >= 0; default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support_damping_n_s_per_m: Option<f64>,
    /// Its support damping along x (N s/m), instead of the isotropic value.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support_damping_x_n_s_per_m: Option<f64>,
    /// Its support damping along y (N s/m), instead of the isotropic value.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub support_damping_y_n_s_per_m: Option<f64>,
}

fn default_clearance() -> f64 {
    1.7e-5
}
fn default_contact_stiffness() -> f64 {
    5e8
}
fn default_friction() -> f64 {
    0.2
}
fn default_sliding_scale() -> f64 {
    1e-3
}

/// A recorded node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProbeEntry {
    /// The node.
    pub node: usize,
}

/// How the shaft's coordinates are reduced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReductionName {
    /// The modes (rotor angle held) below `modal_cutoff_rad_s`.
    #[default]
    Modal,
    /// Every finite-element DOF (the reference; slow for stiff shafts).
    None,
}

/// Integration settings of a finite-element start-up.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FeSolverSection {
    /// `dop853` (default), `dopri5` or `abm`.
    pub method: super::schema::MethodName,
    /// Relative tolerance (-); default 1e-9.
    pub rtol: f64,
    /// Recording interval (s); default 1e-3.
    pub output_step_s: f64,
    /// Simulated time (s); default 20.
    pub end_time_s: f64,
    /// Largest internal step (s); unlimited when absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_step_s: Option<f64>,
    /// Samples of each switching function inside every step; default 4.
    pub event_samples: usize,
    /// Largest number of internal steps; default 1e8.
    pub max_steps: u64,
    /// `modal` (default) or `none`.
    pub reduction: ReductionName,
    /// Highest natural frequency (rotor angle held) kept by the modal reduction (rad/s);
    /// default 10 000.
    pub modal_cutoff_rad_s: f64,
    /// Whether the modal reduction adds the dropped modes' static (residual) flexibility at
    /// the disks' unbalance and the stators; default true.
    pub static_correction: bool,
    /// Whether the static correction also carries the dropped modes' quasi-static response
    /// to the kept modes' gyroscopic moments and the dampers (a speed-dependent added mass);
    /// default false (it pays at a cutoff near the forcing, docs/fe_transient.md).
    pub gyroscopic_correction: bool,
    /// The largest estimated error of the modal reduction (the reduced model's steady
    /// unbalance response against the full model's, relative, over the run's speeds) that
    /// passes without a warning (-); default 1e-4.
    pub reduction_tolerance: f64,
}

impl Default for FeSolverSection {
    fn default() -> Self {
        Self {
            method: super::schema::MethodName::Dop853,
            rtol: 1e-9,
            output_step_s: 1e-3,
            end_time_s: 20.0,
            max_step_s: None,
            event_samples: 4,
            max_steps: 100_000_000,
            reduction: ReductionName::Modal,
            modal_cutoff_rad_s: 10_000.0,
            static_correction: true,
            gyroscopic_correction: false,
            reduction_tolerance: crate::fe::transient::DEFAULT_REDUCTION_TOLERANCE,
        }
    }
}

/// The keyword `finite-element`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FiniteElementModel {
    /// The only value.
    FiniteElement,
}

/// An isotropic material.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialEntry {
    /// Name the sections and disks use.
    pub name: String,
    /// Density (kg/m^3).
    pub density_kg_m3: f64,
    /// Young's modulus E (Pa).
    pub youngs_modulus_pa: f64,
    /// Shear modulus G (Pa); Poisson's ratio is E / (2 G) - 1.
    pub shear_modulus_pa: f64,
}

fn one() -> usize {
    1
}

fn is_zero(v: &f64) -> bool {
    v.abs() <= 0.0
}

/// A uniform shaft section, divided into `elements` equal Timoshenko elements.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftSection {
    /// Length of the section (m).
    pub length_m: f64,
    /// Outer diameter (m).
    pub outer_diameter_m: f64,
    /// Inner diameter (m); default 0 (solid).
    #[serde(default)]
    pub inner_diameter_m: f64,
    /// Material name.
    pub material: String,
    /// Equal elements in this section; default 1.
    #[serde(default = "one")]
    pub elements: usize,
    /// Mass-proportional (Rayleigh) damping alpha (1/s); default 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub rayleigh_alpha_per_s: f64,
    /// Stiffness-proportional (Rayleigh) damping beta (s); default 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub rayleigh_beta_s: f64,
}

/// A rigid disk: either by inertias (`mass_kg`, `polar_inertia_kg_m2`,
/// `diametral_inertia_kg_m2`) or by geometry (`width_m`, `outer_diameter_m`,
/// `inner_diameter_m`, `material`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiskEntry {
    /// Node it sits on.
    pub node: usize,
    /// Mass (kg).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Polar moment of inertia (kg m^2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polar_inertia_kg_m2: Option<f64>,
    /// Diametral moment of inertia (kg m^2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diametral_inertia_kg_m2: Option<f64>,
    /// Axial width (m), for a disk by geometry.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width_m: Option<f64>,
    /// Outer diameter (m), for a disk by geometry.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer_diameter_m: Option<f64>,
    /// Bore (m), for a disk by geometry; default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inner_diameter_m: Option<f64>,
    /// Material name, for a disk by geometry.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
    /// Unbalance m_u e (kg m); default 0.
    #[serde(default)]
    pub unbalance_kg_m: f64,
    /// Angular position of the unbalance (rad); default 0.
    #[serde(default)]
    pub unbalance_phase_rad: f64,
}

/// A coefficient: one number, or one per entry of the bearing's `speed_rpm` table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum CoefficientValue {
    /// The same at every speed.
    Value(f64),
    /// One value per `speed_rpm` entry.
    Table(Vec<f64>),
}

/// The cross-coupling of Tam et al. (the paper's eq 25).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TamEntry {
    /// Average circumferential fluid velocity ratio lambda (-).
    pub lambda: f64,
    /// Fluid inertia m_f (kg).
    pub fluid_mass_kg: f64,
}

/// A linear bearing at a node; force on the shaft -K q - C q', K = [[kxx, kxy], [kyx, kyy]].
/// Every coefficient defaults to 0, so a bearing with damping only is a damper.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingEntry {
    /// Node.
    pub node: usize,
    /// Speeds of a coefficient table (rpm, increasing); coefficients given as arrays have one
    /// value per speed and are interpolated linearly (held constant beyond the ends).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_rpm: Option<Vec<f64>>,
    /// k_xx (N/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kxx_n_per_m: Option<CoefficientValue>,
    /// k_xy (N/m): x force per y displacement.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kxy_n_per_m: Option<CoefficientValue>,
    /// k_yx (N/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kyx_n_per_m: Option<CoefficientValue>,
    /// k_yy (N/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kyy_n_per_m: Option<CoefficientValue>,
    /// c_xx (N s/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cxx_n_s_per_m: Option<CoefficientValue>,
    /// c_xy (N s/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cxy_n_s_per_m: Option<CoefficientValue>,
    /// c_yx (N s/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cyx_n_s_per_m: Option<CoefficientValue>,
    /// c_yy (N s/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cyy_n_s_per_m: Option<CoefficientValue>,
    /// Speed-dependent cross-coupling k_xy = -k_yx = D lambda Omega, c_xy = -c_yx =
    /// 2 m_f lambda Omega, D = c_xx = c_yy (added to any kxy, ... given).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tam: Option<TamEntry>,
    /// A fluid-film journal bearing from its geometry and lubricant, in place of typed
    /// coefficients (docs/fluid-film.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fluid_film: Option<FluidFilmEntry>,
}

/// A point mass at a node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMassEntry {
    /// Node.
    pub node: usize,
    /// Mass (kg).
    pub mass_kg: f64,
}

/// The drive motor: its inertia and its coupling to a node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorEntry {
    /// Node the coupling attaches to.
    pub node: usize,
    /// Motor inertia J_M (kg m^2).
    pub inertia_kg_m2: f64,
    /// Coupling torsional stiffness (N m/rad).
    pub coupling_stiffness_nm_per_rad: f64,
    /// Coupling torsional damping (N m s/rad); default 0.
    #[serde(default)]
    pub coupling_damping_nm_s_per_rad: f64,
}

/// Which film theory a fluid-film bearing uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FilmTheory {
    /// Ocvirk's short bearing with the pi-film (half-Sommerfeld) cavitation.
    #[default]
    Short,
    /// The Reynolds equation by finite differences (not yet available).
    Finite,
}

/// A plain journal bearing's geometry and lubricant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidFilmEntry {
    /// `short` (default).
    #[serde(default)]
    pub theory: FilmTheory,
    /// Journal diameter (m).
    pub diameter_m: f64,
    /// Bearing length (m).
    pub length_m: f64,
    /// Radial clearance (m).
    pub radial_clearance_m: f64,
    /// Dynamic viscosity of the lubricant (Pa s).
    pub viscosity_pa_s: f64,
    /// The static load in -y (N); default the bearing's share of the rotor's weight (its
    /// reaction with the fluid-film bearings as rigid supports) under the case's
    /// `gravity_m_s2`, or standard gravity 9.80665 m/s^2 when that is 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub static_load_n: Option<f64>,
    /// Eccentricity ratio beyond which the journal touches the bush; default 0.98.
    #[serde(default = "default_contact_eccentricity")]
    pub contact_eccentricity: f64,
    /// The speed whose coefficients the start-up's constant matrices carry (rpm); default the
    /// speed at which the equilibrium eccentricity ratio is 0.5.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference_speed_rpm: Option<f64>,
    /// Radial stiffness of the bush beyond the contact eccentricity (N/m); default 1e9.
    #[serde(default = "default_bush_stiffness")]
    pub bush_stiffness_n_per_m: f64,
}

fn default_bush_stiffness() -> f64 {
    1e9
}

fn default_contact_eccentricity() -> f64 {
    0.98
}
