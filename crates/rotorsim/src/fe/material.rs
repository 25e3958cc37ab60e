//! Isotropic elastic materials.

/// An isotropic, linear-elastic material.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Name, as the case file refers to it.
    pub name: String,
    /// Density rho (kg/m^3).
    pub density_kg_m3: f64,
    /// Young's modulus E (Pa).
    pub youngs_modulus_pa: f64,
    /// Shear modulus G (Pa).
    pub shear_modulus_pa: f64,
}

impl Material {
    /// Poisson's ratio nu = E / (2 G) - 1, which the shear coefficient needs.
    pub fn poisson_ratio(&self) -> f64 {
        self.youngs_modulus_pa / (2.0 * self.shear_modulus_pa) - 1.0
    }

    /// A structural steel (rho 7810 kg/m^3, E 211 GPa, G 81.2 GPa), ROSS's `steel`.
    pub fn steel() -> Self {
        Self {
            name: "steel".into(),
            density_kg_m3: 7810.0,
            youngs_modulus_pa: 2.11e11,
            shear_modulus_pa: 8.12e10,
        }
    }
}
