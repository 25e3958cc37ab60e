//! Elastic impact-contact rub forces (eq 22-24, erratum 2 of CONVENTIONS.md), with the
//! direction of the friction set by the friction law.

use super::parameters::{ContactDamping, Stator};

/// Which way the Coulomb friction at the contact point acts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionLaw {
    /// Eq (24) as printed: the friction opposes forward sliding always, whatever the actual
    /// sliding velocity. Right while v_rel > 0; it injects energy once v_rel < 0.
    Paper,
    /// The friction opposes the actual sliding velocity v_rel at the contact point, with the
    /// sign regularised near zero slip: F_t = mu F_N tanh(v_rel / v_eps). Friction power
    /// -mu F_N tanh(v_rel / v_eps) v_rel is never positive.
    Sliding {
        /// Regularisation width v_eps (m/s), > 0.
        velocity_scale_m_s: f64,
    },
}

/// Relative kinematics of the disk rim at the contact point: the disk centre relative to
/// the stator's centre (the bearing axis for a centred stator).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactKinematics {
    /// Disk centre X relative to the stator centre (m).
    pub x: f64,
    /// Disk centre Y relative to the stator centre (m).
    pub y: f64,
    /// Radius R = |(X, Y)| (m), > 0.
    pub r: f64,
    /// Disk centre velocity X' relative to the stator (m/s).
    pub x_dot: f64,
    /// Disk centre velocity Y' relative to the stator (m/s).
    pub y_dot: f64,
    /// Disk spin theta' + psi' (rad/s).
    pub spin_rad_s: f64,
}

impl ContactKinematics {
    /// Whirl speed of the disk centre along the forward tangent, (X Y' - Y X') / R (m/s).
    #[inline]
    pub fn whirl_speed_m_s(&self) -> f64 {
        (self.x * self.y_dot - self.y * self.x_dot) / self.r
    }

    /// Penetration rate R' = (X X' + Y Y') / R (m/s).
    #[inline]
    pub fn radius_rate_m_s(&self) -> f64 {
        (self.x * self.x_dot + self.y * self.y_dot) / self.r
    }

    /// Sliding velocity of the rim over the stator along the forward tangent,
    /// v_rel = R_D (theta' + psi') + (X Y' - Y X') / R (m/s).
    #[inline]
    pub fn sliding_velocity_m_s(&self, disk_radius_m: f64) -> f64 {
        disk_radius_m * self.spin_rad_s + self.whirl_speed_m_s()
    }
}

impl Stator {
    /// The kinematics of a rotor section at (x, y), moving at (x', y') and spinning at `spin`,
    /// relative to this stator's centre (its offset, if any), with R = hypot(x, y).
    #[inline]
    pub fn relative_kinematics(
        &self,
        [x, y]: [f64; 2],
        [x_dot, y_dot]: [f64; 2],
        spin_rad_s: f64,
    ) -> ContactKinematics {
        let (x, y) = match self.centre_offset_m {
            Some([x0, y0]) => (x - x0, y - y0),
            None => (x, y),
        };
        ContactKinematics {
            x,
            y,
            r: x.hypot(y),
            x_dot,
            y_dot,
            spin_rad_s,
        }
    }

    /// The contact's switching function at kinematics `k`: the penetration delta = R - Delta,
    /// or for a Kelvin-Voigt contact delta + min(0, (c / k_s) delta'), which falls through
    /// zero where the force does (docs/contacts.md).
    #[inline]
    pub fn contact_switching(&self, k: &ContactKinematics) -> f64 {
        let delta = k.r - self.clearance_m;
        match self.contact_damping {
            ContactDamping::KelvinVoigt { damping_n_s_per_m } => {
                delta + (damping_n_s_per_m / self.stiffness_n_per_m * k.radius_rate_m_s()).min(0.0)
            }
            _ => delta,
        }
    }
}

/// Contact forces on the disk centre and the friction torque on the disk.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactForce {
    /// Normal force F_N = k_s (R - Delta) (N), positive pushing the disk inwards.
    pub normal_n: f64,
    /// Friction force F_t (N) on the rim, against the forward tangent (-sin phi, cos phi):
    /// mu F_N for the paper's law, mu F_N tanh(v_rel / v_eps) for the sliding law.
    pub friction_n: f64,
    /// Force on the disk centre along X (N).
    pub fx_n: f64,
    /// Force on the disk centre along Y (N).
    pub fy_n: f64,
    /// Friction torque T_F = -R_D F_t (N m), on the disk.
    pub friction_torque_nm: f64,
    /// Sliding velocity v_rel at the contact point (m/s); 0 when the contact is open.
    pub sliding_velocity_m_s: f64,
    /// The dissipative part of the normal force, F_N - k_s delta (N); 0 for an elastic
    /// contact. Its power on the rotor is -(F_N - k_s delta) delta'.
    pub damping_n: f64,
    /// Penetration rate delta' = R' (m/s); 0 when the contact is open.
    pub penetration_rate_m_s: f64,
}

impl ContactForce {
    /// Forces while the contact is closed.
    #[inline]
    pub fn closed(stator: &Stator, disk_radius_m: f64, k: &ContactKinematics) -> Self {
        let normal = stator.stiffness_n_per_m * (k.r - stator.clearance_m);
        let (normal, damping_n, penetration_rate_m_s) = match stator.contact_damping {
            ContactDamping::None => (normal, 0.0, 0.0),
            ContactDamping::KelvinVoigt { damping_n_s_per_m } => {
                let rate = k.radius_rate_m_s();
                let f = (normal + damping_n_s_per_m * rate).max(0.0);
                (f, f - normal, rate)
            }
            ContactDamping::HuntCrossley { damping_s_per_m } => {
                let rate = k.radius_rate_m_s();
                let f = (normal * (1.0 + damping_s_per_m * rate)).max(0.0);
                (f, f - normal, rate)
            }
        };
        let v_rel = k.sliding_velocity_m_s(disk_radius_m);
        let direction = match stator.friction_law {
            FrictionLaw::Paper => 1.0,
            FrictionLaw::Sliding { velocity_scale_m_s } => (v_rel / velocity_scale_m_s).tanh(),
        };
        let friction = stator.friction_coefficient * normal * direction;
        let (cos_phi, sin_phi) = (k.x / k.r, k.y / k.r);
        Self {
            normal_n: normal,
            friction_n: friction,
            fx_n: -normal * cos_phi + friction * sin_phi,
            fy_n: -normal * sin_phi - friction * cos_phi,
            friction_torque_nm: -disk_radius_m * friction,
            sliding_velocity_m_s: v_rel,
            damping_n,
            penetration_rate_m_s,
        }
    }

    /// Power dissipated by the contact damping, (F_N - k_s delta) delta' (W): >= 0 while
    /// the force is not clamped (docs/contacts.md).
    #[inline]
    pub fn damping_dissipation_w(&self) -> f64 {
        self.damping_n * self.penetration_rate_m_s
    }

    /// Power of the friction on the rotor, -F_t v_rel (W): the friction force against the
    /// forward tangent times the centre's whirl speed, plus the friction torque times the spin.
    #[inline]
    pub fn friction_power_w(&self, k: &ContactKinematics) -> f64 {
        -self.friction_n * k.whirl_speed_m_s() + self.friction_torque_nm * k.spin_rad_s
    }

    /// Strain energy of the contact spring, 0.5 k_s (R - Delta)^2 (J).
    #[inline]
    pub fn strain_energy_j(stator: &Stator, r: f64) -> f64 {
        0.5 * stator.stiffness_n_per_m * (r - stator.clearance_m).powi(2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stator(law: FrictionLaw) -> Stator {
        Stator {
            clearance_m: 1e-5,
            stiffness_n_per_m: 5e8,
            friction_coefficient: 0.2,
            friction_law: law,
            contact_damping: ContactDamping::None,
            centre_offset_m: None,
        }
    }

    /// A contact at 30 degrees, penetration 2e-6 m, whirling backward.
    fn kinematics(spin_rad_s: f64) -> ContactKinematics {
        let (s, c) = 30f64.to_radians().sin_cos();
        let r = 1.2e-5;
        ContactKinematics {
            x: r * c,
            y: r * s,
            r,
            x_dot: 0.3 * s,
            y_dot: -0.3 * c,
            spin_rad_s,
        }
    }

    #[test]
    fn paper_law_matches_eq24_term_by_term() {
        let k = kinematics(100.0);
        let f = ContactForce::closed(&stator(FrictionLaw::Paper), 0.15, &k);
        let (s, c) = 30f64.to_radians().sin_cos();
        let f_n = 5e8 * 2e-6;
        let tol = 1e-12 * f_n;
        assert!((f.normal_n - f_n).abs() < tol);
        assert!((f.fx_n - (-f_n * c + 0.2 * f_n * s)).abs() < tol);
        assert!((f.fy_n - (-f_n * s - 0.2 * f_n * c)).abs() < tol);
        assert!((f.friction_torque_nm - (-0.15 * 0.2 * f_n)).abs() < tol);
        // v_rel = R_D spin + whirl speed (-0.3 m/s here).
        assert!((f.sliding_velocity_m_s - (0.15 * 100.0 - 0.3)).abs() < 1e-12);
    }

    #[test]
    fn sliding_law_reverses_with_the_sliding_and_never_does_positive_work() {
        let law = FrictionLaw::Sliding {
            velocity_scale_m_s: 1e-3,
        };
        for spin in [-300.0, -1.0, 0.0, 1.0, 1.99, 2.0, 2.01, 300.0] {
            let k = kinematics(spin);
            let f = ContactForce::closed(&stator(law), 0.15, &k);
            let v = k.sliding_velocity_m_s(0.15);
            let expected = 0.2 * f.normal_n * (v / 1e-3).tanh();
            assert!(
                (f.friction_n - expected).abs() <= 1e-12 * f.normal_n,
                "spin {spin}"
            );
            let power = f.friction_power_w(&k);
            assert!(power <= 0.0, "spin {spin}: friction power {power} W");
            assert!(
                (power + expected * v).abs() <= 1e-9 * f.normal_n,
                "spin {spin}"
            );
        }
        // The paper's law at negative sliding does positive work.
        let k = kinematics(-300.0);
        let f = ContactForce::closed(&stator(FrictionLaw::Paper), 0.15, &k);
        assert!(f.friction_power_w(&k) > 0.0);
    }
}
