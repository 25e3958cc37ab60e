//! Rigid disks and point masses at nodes.

use super::material::Material;

/// A rigid disk at a node: mass, diametral and polar inertia, and its gyroscopic terms
/// (ROSS's `DiskElement`).
#[derive(Debug, Clone, PartialEq)]
pub struct Disk {
    /// Node it sits on.
    pub node: usize,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Polar moment of inertia I_p (kg m^2).
    pub polar_inertia_kg_m2: f64,
    /// Diametral moment of inertia I_d (kg m^2).
    pub diametral_inertia_kg_m2: f64,
    /// Unbalance m_u e (kg m), for forced responses and the transient.
    pub unbalance_kg_m: f64,
    /// Angular position of the unbalance in the rotor frame (rad).
    pub unbalance_phase_rad: f64,
}

/// A disk's shape, from which its inertias follow.
#[derive(Debug, Clone, PartialEq)]
pub struct DiskGeometry {
    /// Axial width (m).
    pub width_m: f64,
    /// Outer diameter (m).
    pub outer_diameter_m: f64,
    /// Bore (m).
    pub inner_diameter_m: f64,
    /// Material.
    pub material: Material,
}

impl DiskGeometry {
    /// Mass, polar and diametral inertia of the annular cylinder (as ROSS's
    /// `DiskElement.from_geometry`): m = rho pi w (D^2 - d^2) / 4, I_p = m (D^2 + d^2) / 8,
    /// I_d = I_p / 2 + m w^2 / 12.
    pub fn inertias(&self) -> (f64, f64, f64) {
        let (o, i, w) = (self.outer_diameter_m, self.inner_diameter_m, self.width_m);
        let m = self.material.density_kg_m3 * std::f64::consts::PI * w * (o * o - i * i) / 4.0;
        let ip = m * (o * o + i * i) / 8.0;
        let id = ip / 2.0 + m * w * w / 12.0;
        (m, ip, id)
    }
}

/// A point mass at a node (translation only).
#[derive(Debug, Clone, PartialEq)]
pub struct PointMass {
    /// Node.
    pub node: usize,
    /// Mass (kg), the same in x and y.
    pub mass_kg: f64,
}

/// The drive motor: a rigid inertia joined to a node's torsion by a coupling (a torsional
/// spring and damper). Its rotation is the rotor's last DOF.
#[derive(Debug, Clone, PartialEq)]
pub struct Motor {
    /// Node the coupling attaches to.
    pub node: usize,
    /// Rotor inertia of the motor J_M (kg m^2).
    pub inertia_kg_m2: f64,
    /// Coupling stiffness (N m/rad).
    pub coupling_stiffness_nm_per_rad: f64,
    /// Coupling damping (N m s/rad).
    pub coupling_damping_nm_s_per_rad: f64,
}
