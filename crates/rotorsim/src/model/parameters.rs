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
    /// Dissipation in the normal contact force (none in the paper).
    pub contact_damping: ContactDamping,
    /// Centre of the stator ring (x, y) relative to the bearing axis (m); `None` for a
    /// centred stator (the paper's), whose arithmetic is then untouched.
    pub centre_offset_m: Option<[f64; 2]>,
}

/// Dissipation in the normal contact force, with penetration delta = R_rel - Delta and its
/// rate delta' (docs/contacts.md).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum ContactDamping {
    /// The paper's purely elastic contact F_N = k_s delta.
    #[default]
    None,
    /// Kelvin-Voigt: F_N = max(0, k_s delta + c delta'). The contact releases where the force
    /// falls to zero (before delta = 0), located as an event.
    KelvinVoigt {
        /// Contact damping c (N s/m), > 0.
        damping_n_s_per_m: f64,
    },
    /// Hunt-Crossley (1975): F_N = max(0, k_s delta (1 + chi delta')), chi = 3 alpha / 2; the
    /// force vanishes with delta, so the contact releases at delta = 0.
    HuntCrossley {
        /// chi (s/m), > 0.
        damping_s_per_m: f64,
    },
}

/// Anisotropic lateral supports: k_XX != k_YY, C_XX != C_YY (no cross terms).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Supports {
    /// k_XX (N/m).
    pub kxx_n_per_m: f64,
    /// k_YY (N/m).
    pub kyy_n_per_m: f64,
    /// C_XX (N s/m).
    pub cxx_n_s_per_m: f64,
    /// C_YY (N s/m).
    pub cyy_n_s_per_m: f64,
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
    /// With cross-coupling: the full Tam/Muszynska fluid film, which adds the fluid inertia
    /// m_f Z'' and the stiffness -m_f lambda^2 Omega^2 to eq (25) (off in the paper).
    pub fluid_inertia: bool,
    /// Anisotropic supports replacing k and C in the X and Y rows; `None`: isotropic.
    pub supports: Option<Supports>,
    /// Gravity g (m/s^2) along -Y, on the disk and the unbalance; `None`: none (the paper).
    pub gravity_m_s2: Option<f64>,
    /// A constant force (F_x, F_y) on the disk centre (N); `None`: none.
    pub side_load_n: Option<[f64; 2]>,
    /// The stator's mass, spring and damper if it moves; `None`: the paper's fixed stator.
    /// [`super::RotorSystem`] does not read it: a moving stator runs as
    /// [`super::MovingStatorSystem`], which wraps it.
    pub stator_support: Option<super::StatorSupport>,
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

    /// Mass in the lateral rows: M + m_u, plus the fluid's m_f in the full Tam model (kg).
    pub fn lateral_rows_mass_kg(&self) -> f64 {
        match (&self.cross_coupling, self.fluid_inertia) {
            (Some(cc), true) => self.lateral_mass_kg() + cc.fluid_mass_kg,
            _ => self.lateral_mass_kg(),
        }
    }

    /// Direct support stiffness and damping (k_XX, k_YY, C_XX, C_YY).
    #[inline]
    pub fn support_coefficients(&self) -> (f64, f64, f64, f64) {
        match &self.supports {
            Some(s) => (
                s.kxx_n_per_m,
                s.kyy_n_per_m,
                s.cxx_n_s_per_m,
                s.cyy_n_s_per_m,
            ),
            None => {
                let (k, c) = (
                    self.lateral_stiffness_n_per_m,
                    self.lateral_damping_n_s_per_m,
                );
                (k, k, c, c)
            }
        }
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
