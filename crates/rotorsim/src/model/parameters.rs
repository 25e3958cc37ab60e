//! Physical parameters of the rotor, in SI units, and the quantities derived from them.

use super::bearing::CrossCoupling;
use super::equations::Formulation;
use super::rub::FrictionLaw;

/// Which degrees of freedom the model keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    /// theta, psi, X, Y: the full model of eq (10).
    LateralTorsional,
    /// theta, X, Y: psi eliminated (the paper's section 4.1).
    Lateral,
}

/// The stator: a rigid ring of radial clearance `clearance_m` with contact stiffness and
/// Coulomb friction (eq 22-24).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stator {
    /// Radial clearance Delta (m).
    pub clearance_m: f64,
    /// Radial contact stiffness k_s (N/m).
    pub stiffness_n_per_m: f64,
    /// Sliding friction coefficient (called mu in eq 22-24).
    pub friction_coefficient: f64,
    /// Which way the friction acts.
    pub friction_law: FrictionLaw,
}

/// Everything the equations of motion need, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorParameters {
    /// Which degrees of freedom are kept.
    pub kind: ModelKind,
    /// How the torsional rotation of the unbalance is written.
    pub formulation: Formulation,
    /// Modal disk mass M (kg).
    pub disk_mass_kg: f64,
    /// Disk polar moment of inertia J_D (kg m^2).
    pub disk_inertia_kg_m2: f64,
    /// Motor polar moment of inertia J_M (kg m^2).
    pub motor_inertia_kg_m2: f64,
    /// Disk radius R_D, the lever arm of the friction torque (m).
    pub disk_radius_m: f64,
    /// Unbalance mass m_u (kg).
    pub unbalance_mass_kg: f64,
    /// Unbalance position e = (e_x, e_y) in the disk frame (m).
    pub eccentricity_m: [f64; 2],
    /// Isotropic lateral stiffness k = k_XX = k_YY (N/m).
    pub lateral_stiffness_n_per_m: f64,
    /// Lateral viscous damping C_XX = C_YY (N s/m).
    pub lateral_damping_n_s_per_m: f64,
    /// Torsional stiffness k_T (N m/rad).
    pub torsional_stiffness_nm_per_rad: f64,
    /// Torsional viscous damping C_psipsi (N m s/rad).
    pub torsional_damping_nm_s_per_rad: f64,
    /// The stator, if there is one.
    pub stator: Option<Stator>,
    /// Tam et al. bearing cross-coupling (eq 25), if any.
    pub cross_coupling: Option<CrossCoupling>,
}

impl RotorParameters {
    /// Square of the unbalance eccentricity |e|^2 (m^2).
    pub fn eccentricity_sq(&self) -> f64 {
        let [ex, ey] = self.eccentricity_m;
        ex * ex + ey * ey
    }

    /// Lateral mass M + m_u (kg).
    pub fn lateral_mass_kg(&self) -> f64 {
        self.disk_mass_kg + self.unbalance_mass_kg
    }

    /// Rigid-rotor inertia J_M + J_D + m_u e^2 (kg m^2), used by the inverse-dynamics drive.
    pub fn rigid_inertia_kg_m2(&self) -> f64 {
        self.motor_inertia_kg_m2
            + self.disk_inertia_kg_m2
            + self.unbalance_mass_kg * self.eccentricity_sq()
    }

    /// Lateral natural frequency omega_L = sqrt(k / (M + m_u)) (rad/s).
    pub fn lateral_natural_frequency_rad_s(&self) -> f64 {
        (self.lateral_stiffness_n_per_m / self.lateral_mass_kg()).sqrt()
    }

    /// Torsional natural frequency omega_T = sqrt(k_T / J_red) (rad/s).
    pub fn torsional_natural_frequency_rad_s(&self) -> f64 {
        (self.torsional_stiffness_nm_per_rad / self.reduced_inertia_kg_m2()).sqrt()
    }

    /// Reduced torsional inertia J_M J_D' / (J_M + J_D'), J_D' = J_D + m_u e^2 (kg m^2).
    pub fn reduced_inertia_kg_m2(&self) -> f64 {
        reduced_inertia(
            self.motor_inertia_kg_m2,
            self.disk_inertia_kg_m2 + self.unbalance_mass_kg * self.eccentricity_sq(),
        )
    }
}

/// J_a J_b / (J_a + J_b).
pub(crate) fn reduced_inertia(j_a: f64, j_b: f64) -> f64 {
    j_a * j_b / (j_a + j_b)
}

/// Lateral damping coefficient 2 zeta sqrt(k m) (N s/m).
pub(crate) fn lateral_damping(zeta: f64, k: f64, mass: f64) -> f64 {
    2.0 * zeta * (k * mass).sqrt()
}

/// Torsional damping coefficient 2 zeta sqrt(k_T J_red) (N m s/rad).
pub(crate) fn torsional_damping(zeta: f64, k_t: f64, j_red: f64) -> f64 {
    2.0 * zeta * (k_t * j_red).sqrt()
}
