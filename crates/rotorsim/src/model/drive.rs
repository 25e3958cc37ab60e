//! Motor drives: torque by inverse dynamics of a speed profile, constant torque, or a
//! prescribed (kinematic) rotation.

use std::f64::consts::PI;

/// A reference speed Omega_ref(t) that goes from `initial_rad_s` to `target_rad_s` over
/// `ramp_time_s` and stays there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpeedProfile {
    /// Constant acceleration.
    Ramp {
        /// Speed at t = 0 (rad/s).
        initial_rad_s: f64,
        /// Speed reached at the end of the ramp (rad/s).
        target_rad_s: f64,
        /// Duration of the ramp (s); 0 means the target speed from the start.
        ramp_time_s: f64,
    },
    /// Omega = Omega_0 + dOmega (t/T - sin(2 pi t/T) / (2 pi)): zero acceleration at both ends.
    Cycloid {
        /// Speed at t = 0 (rad/s).
        initial_rad_s: f64,
        /// Speed reached at the end of the ramp (rad/s).
        target_rad_s: f64,
        /// Duration of the ramp (s), > 0.
        ramp_time_s: f64,
    },
}

impl SpeedProfile {
    fn parts(&self) -> (f64, f64, f64) {
        match *self {
            Self::Ramp {
                initial_rad_s,
                target_rad_s,
                ramp_time_s,
            }
            | Self::Cycloid {
                initial_rad_s,
                target_rad_s,
                ramp_time_s,
            } => (initial_rad_s, target_rad_s, ramp_time_s),
        }
    }

    /// Duration of the ramp (s).
    pub fn ramp_time_s(&self) -> f64 {
        self.parts().2
    }

    /// Reference speed (rad/s).
    pub fn speed_rad_s(&self, t: f64) -> f64 {
        let (w0, w1, ramp) = self.parts();
        if t >= ramp {
            return w1;
        }
        let s = t / ramp;
        match self {
            Self::Ramp { .. } => w0 + (w1 - w0) * s,
            Self::Cycloid { .. } => w0 + (w1 - w0) * (s - (2.0 * PI * s).sin() / (2.0 * PI)),
        }
    }

    /// Reference acceleration (rad/s^2); on the ramp's end point, the value after it.
    pub fn acceleration_rad_s2(&self, t: f64) -> f64 {
        let (w0, w1, ramp) = self.parts();
        if t >= ramp {
            return 0.0;
        }
        match self {
            Self::Ramp { .. } => (w1 - w0) / ramp,
            Self::Cycloid { .. } => (w1 - w0) / ramp * (1.0 - (2.0 * PI * t / ramp).cos()),
        }
    }

    /// Acceleration on one side of the ramp's end: on the ramp the ramp's value even at its end
    /// point (the left limit), after it zero. A step that ends at the ramp's end thus sees one
    /// smooth right-hand side.
    pub fn acceleration_in(&self, t: f64, phase: DrivePhase) -> f64 {
        let (w0, w1, ramp) = self.parts();
        match (phase, self) {
            (DrivePhase::Hold, _) => 0.0,
            (DrivePhase::Ramp, Self::Ramp { .. }) => (w1 - w0) / ramp,
            (DrivePhase::Ramp, Self::Cycloid { .. }) => {
                (w1 - w0) / ramp * (1.0 - (2.0 * PI * t.min(ramp) / ramp).cos())
            }
        }
    }

    /// The phase the profile is in at `t` (the ramp includes its start, not its end).
    pub fn phase_at(&self, t: f64) -> DrivePhase {
        if t < self.ramp_time_s() {
            DrivePhase::Ramp
        } else {
            DrivePhase::Hold
        }
    }

    /// Reference angle, the integral of the speed from 0 (rad).
    pub fn angle_rad(&self, t: f64) -> f64 {
        let (w0, w1, ramp) = self.parts();
        let on_ramp = |t: f64| match self {
            Self::Ramp { .. } => w0 * t + (w1 - w0) * t * t / (2.0 * ramp),
            Self::Cycloid { .. } => {
                w0 * t
                    + (w1 - w0)
                        * (t * t / (2.0 * ramp)
                            + ramp / (4.0 * PI * PI) * ((2.0 * PI * t / ramp).cos() - 1.0))
            }
        };
        if t >= ramp {
            on_ramp(ramp) + w1 * (t - ramp)
        } else {
            on_ramp(t)
        }
    }
}

/// Which side of the ramp's end an evaluation belongs to; the driver switches it at the end
/// of the ramp, where the acceleration jumps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DrivePhase {
    /// On the speed ramp.
    #[default]
    Ramp,
    /// After it, at constant reference speed.
    Hold,
}

/// How the rotor is driven.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Drive {
    /// Motor torque J_rb dOmega_ref/dt for the rigid rotor, applied open-loop: rub torque and
    /// unbalance reaction are not compensated, so the speed can sag in a rub.
    InverseDynamics {
        /// The reference speed profile.
        profile: SpeedProfile,
        /// Rigid-rotor inertia J_M + J_D + m_u e^2 (kg m^2).
        rigid_inertia_kg_m2: f64,
    },
    /// A constant motor torque (N m), from an initial speed.
    ConstantTorque {
        /// The torque (N m).
        torque_nm: f64,
        /// Speed at t = 0 (rad/s).
        initial_rad_s: f64,
    },
    /// theta(t) prescribed (theta is not a degree of freedom); the motor supplies whatever
    /// torque that takes.
    PrescribedSpeed {
        /// The prescribed speed profile.
        profile: SpeedProfile,
    },
}

impl Drive {
    /// Motor torque for the torque-driven drives (N m) in `phase`; `None` for a prescribed
    /// rotation.
    #[inline]
    pub fn motor_torque_nm(&self, t: f64, phase: DrivePhase) -> Option<f64> {
        match self {
            Self::InverseDynamics {
                profile,
                rigid_inertia_kg_m2,
            } => Some(rigid_inertia_kg_m2 * profile.acceleration_in(t, phase)),
            Self::ConstantTorque { torque_nm, .. } => Some(*torque_nm),
            Self::PrescribedSpeed { .. } => None,
        }
    }

    /// Times where the drive's torque or acceleration jumps: the integration restarts there.
    pub fn breakpoints_s(&self) -> Vec<f64> {
        match self {
            Self::InverseDynamics {
                profile: p @ SpeedProfile::Ramp { .. },
                ..
            }
            | Self::PrescribedSpeed {
                profile: p @ SpeedProfile::Ramp { .. },
            } if p.ramp_time_s() > 0.0 => vec![p.ramp_time_s()],
            _ => Vec::new(),
        }
    }

    /// The phase at `t` (constant torque is always in `Hold`).
    pub fn phase_at(&self, t: f64) -> DrivePhase {
        match self {
            Self::InverseDynamics { profile, .. } | Self::PrescribedSpeed { profile } => {
                profile.phase_at(t)
            }
            Self::ConstantTorque { .. } => DrivePhase::Hold,
        }
    }

    /// Initial rotor speed (rad/s).
    pub fn initial_speed_rad_s(&self) -> f64 {
        match self {
            Self::InverseDynamics { profile, .. } | Self::PrescribedSpeed { profile } => {
                profile.speed_rad_s(0.0)
            }
            Self::ConstantTorque { initial_rad_s, .. } => *initial_rad_s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profile_angle_speed_and_acceleration_are_consistent() {
        for p in [
            SpeedProfile::Ramp {
                initial_rad_s: 10.0,
                target_rad_s: 1000.0,
                ramp_time_s: 20.0,
            },
            SpeedProfile::Cycloid {
                initial_rad_s: 0.0,
                target_rad_s: 1000.0,
                ramp_time_s: 20.0,
            },
        ] {
            for t in [0.3, 5.0, 12.7, 19.9, 25.0] {
                let h = 1e-5;
                let dtheta = (p.angle_rad(t + h) - p.angle_rad(t - h)) / (2.0 * h);
                let domega = (p.speed_rad_s(t + h) - p.speed_rad_s(t - h)) / (2.0 * h);
                assert!((dtheta - p.speed_rad_s(t)).abs() < 1e-5, "{p:?} t={t}");
                assert!(
                    (domega - p.acceleration_rad_s2(t)).abs() < 1e-5,
                    "{p:?} t={t}"
                );
            }
        }
    }
}
