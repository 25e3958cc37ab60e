//! Elastic impact-contact rub forces (eq 22-24, erratum 2 of CONVENTIONS.md).

use super::parameters::Stator;

/// Contact forces on the disk centre and the friction torque on the disk.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactForce {
    /// Normal force F_N = k_s (R - Delta) (N), positive pushing the disk inwards.
    pub normal_n: f64,
    /// Force on the disk centre along X (N).
    pub fx_n: f64,
    /// Force on the disk centre along Y (N).
    pub fy_n: f64,
    /// Friction torque T_F = -R_D mu F_N (N m), on the disk.
    pub friction_torque_nm: f64,
}

impl ContactForce {
    /// Forces while the contact is closed, for disk centre (x, y) at radius `r` (> 0).
    ///
    /// The friction law assumes the rim slides forward (theta' > 0), as eq (24) does: the
    /// friction force on the rotor points against forward rotation.
    #[inline]
    pub fn closed(stator: &Stator, disk_radius_m: f64, x: f64, y: f64, r: f64) -> Self {
        let normal = stator.stiffness_n_per_m * (r - stator.clearance_m);
        let mu = stator.friction_coefficient;
        let s = normal / r;
        Self {
            normal_n: normal,
            fx_n: s * (-x + mu * y),
            fy_n: s * (-mu * x - y),
            friction_torque_nm: -disk_radius_m * mu * normal,
        }
    }

    /// Strain energy of the contact spring, 0.5 k_s (R - Delta)^2 (J).
    #[inline]
    pub fn strain_energy_j(stator: &Stator, r: f64) -> f64 {
        0.5 * stator.stiffness_n_per_m * (r - stator.clearance_m).powi(2)
    }
}
