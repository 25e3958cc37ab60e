//! Fluid-film bearing cross-coupling of Tam et al. (eq 25, with erratum 4 of CONVENTIONS.md).

/// Speed-dependent cross-coupling: k_XY = -k_YX = D lambda Omega and
/// C_XY = -C_YX = 2 m_f lambda Omega, with D the direct damping and Omega = theta'.
/// Fluid-inertia terms are left out, as in the paper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossCoupling {
    /// Average circumferential fluid velocity ratio lambda (-).
    pub lambda: f64,
    /// Fluid inertia m_f (kg).
    pub fluid_mass_kg: f64,
}

impl CrossCoupling {
    /// Cross-coupled stiffness k_XY (N/m) at speed `omega_rad_s` with direct damping `damping`.
    #[inline]
    pub fn stiffness_n_per_m(&self, damping_n_s_per_m: f64, omega_rad_s: f64) -> f64 {
        damping_n_s_per_m * self.lambda * omega_rad_s
    }

    /// Cross-coupled damping C_XY (N s/m) at speed `omega_rad_s`.
    #[inline]
    pub fn damping_n_s_per_m(&self, omega_rad_s: f64) -> f64 {
        2.0 * self.fluid_mass_kg * self.lambda * omega_rad_s
    }
}
