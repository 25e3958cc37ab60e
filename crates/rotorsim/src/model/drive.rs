//! Motor drives: torque by inverse dynamics of a speed profile (the paper's), constant torque,
//! a prescribed (kinematic) rotation, and real motors that see the state: a linear
//! torque-speed curve, an induction motor (Kloss), a PI speed controller, a torque table;
//! and a load torque that opposes the rotation.
//!
//! A drive is evaluated on a [`DriveInput`] (time, rotor angle and speed theta'), so the same
//! drive serves any model whose state has a rotor angle and speed. None of the drives here
//! needs a state of its own: the PI controller's integral of the speed error is the angle
//! error theta_ref(t) - theta, read from the state exactly.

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
            (DrivePhase::Hold | DrivePhase::Segment(_), _) => 0.0,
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
            Self::Ramp { .. } if ramp <= 0.0 => 0.0,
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
    /// In segment `i` of a table (between its knots i and i + 1).
    Segment(usize),
}

/// What a drive sees of the state at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriveInput {
    /// Time (s).
    pub t_s: f64,
    /// Rotor angle theta (rad), 0 at t = 0.
    pub angle_rad: f64,
    /// Rotor speed theta' (rad/s).
    pub speed_rad_s: f64,
}

/// A motor torque against time or speed from a table, interpolated linearly between knots.
#[derive(Debug, Clone, PartialEq)]
pub struct DriveTable {
    /// Knot times (s), strictly ascending, the first 0.
    pub times_s: Vec<f64>,
    /// Values at the knots: torque (N m) or speed (rad/s), as `kind` says.
    pub values: Vec<f64>,
    /// What the values are.
    pub kind: TableKind,
    /// Rigid-rotor inertia (kg m^2), for the inverse dynamics of a speed table.
    pub rigid_inertia_kg_m2: f64,
}

/// What a [`DriveTable`] tabulates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableKind {
    /// Motor torque (N m), linear between knots.
    Torque,
    /// Reference speed (rad/s), linear between knots: the torque is J_rb dOmega/dt, constant
    /// on each segment (open loop, like the paper's ramp).
    Speed,
}

impl DriveTable {
    /// The segment holding `t`: the last knot at or before it (the knot itself starts a
    /// segment); the last segment beyond the final knot is never asked for (validation
    /// refuses a case that outlasts the table).
    pub fn segment_at(&self, t: f64) -> usize {
        let n = self.times_s.len();
        let i = self.times_s.partition_point(|&k| k <= t);
        i.saturating_sub(1).min(n.saturating_sub(2))
    }

    /// The table's torque (N m) at `t` on segment `seg`.
    pub fn torque_nm(&self, t: f64, seg: usize) -> f64 {
        let (t0, t1) = (self.times_s[seg], self.times_s[seg + 1]);
        let (v0, v1) = (self.values[seg], self.values[seg + 1]);
        match self.kind {
            TableKind::Torque => v0 + (v1 - v0) * (t - t0) / (t1 - t0),
            TableKind::Speed => self.rigid_inertia_kg_m2 * (v1 - v0) / (t1 - t0),
        }
    }
}

/// How the rotor is driven.
#[derive(Debug, Clone, PartialEq)]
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
    /// A DC-motor-like line T = T_stall (1 - theta' / Omega_0): limited power, so a weak motor
    /// can stay captured at a resonance (the Sommerfeld effect; Kononenko 1969, ch. 1).
    LinearTorqueSpeed {
        /// Torque at rest T_stall (N m).
        stall_torque_nm: f64,
        /// Speed where the torque vanishes Omega_0 (rad/s).
        no_load_speed_rad_s: f64,
        /// Speed at t = 0 (rad/s).
        initial_rad_s: f64,
    },
    /// Induction motor, steady-state Kloss curve T = 2 T_b s s_b / (s^2 + s_b^2) with the slip
    /// s = 1 - theta' / Omega_s (Kloss 1904; e.g. Fitzgerald & Kingsley, Electric Machinery,
    /// ch. 6). Written this way it is smooth through s = 0 and brakes above Omega_s.
    InductionMotor {
        /// Synchronous speed Omega_s (rad/s).
        synchronous_rad_s: f64,
        /// Breakdown (pull-out) torque T_b (N m).
        breakdown_torque_nm: f64,
        /// Slip at the breakdown torque s_b (-).
        breakdown_slip: f64,
        /// Speed at t = 0 (rad/s).
        initial_rad_s: f64,
    },
    /// PI control of theta' tracking `profile`: the torque is
    /// clamp(K_p (Omega_ref - theta') plus K_i (theta_ref - theta), -T_max, T_max), where
    /// theta_ref(t) is the integral of Omega_ref from 0, so K_i (theta_ref - theta) is K_i
    /// times the integral of the speed error (theta(0) = 0). No anti-windup: saturation winds
    /// the integral up, as a plain PI does. On the rigid rotor J the loop is
    /// J e'' + K_p e' + K_i e = 0 for the error e = Omega_ref - theta' after a speed step:
    /// omega_n = sqrt(K_i / J), zeta = K_p / (2 sqrt(K_i J)).
    PiSpeedControl {
        /// The reference speed profile (a step when its ramp time is 0).
        profile: SpeedProfile,
        /// Speed at t = 0 (rad/s).
        initial_rad_s: f64,
        /// K_p (N m s/rad).
        proportional_gain: f64,
        /// K_i (N m/rad).
        integral_gain: f64,
        /// T_max (N m).
        torque_limit_nm: f64,
    },
    /// Torque from a table against time, or the inverse dynamics of a speed table.
    Table {
        /// The table.
        table: DriveTable,
        /// Speed at t = 0 (rad/s).
        initial_rad_s: f64,
    },
}

impl Drive {
    /// Motor torque for the torque-driven drives (N m) at `input` in `phase`; `None` for a
    /// prescribed rotation.
    #[inline(always)]
    pub fn motor_torque_nm(&self, input: DriveInput, phase: DrivePhase) -> Option<f64> {
        let t = input.t_s;
        match self {
            Self::InverseDynamics {
                profile,
                rigid_inertia_kg_m2,
            } => Some(rigid_inertia_kg_m2 * profile.acceleration_in(t, phase)),
            Self::ConstantTorque { torque_nm, .. } => Some(*torque_nm),
            Self::PrescribedSpeed { .. } => None,
            Self::LinearTorqueSpeed {
                stall_torque_nm,
                no_load_speed_rad_s,
                ..
            } => Some(stall_torque_nm * (1.0 - input.speed_rad_s / no_load_speed_rad_s)),
            Self::InductionMotor {
                synchronous_rad_s,
                breakdown_torque_nm,
                breakdown_slip,
                ..
            } => Some(kloss_torque_nm(
                1.0 - input.speed_rad_s / synchronous_rad_s,
                *breakdown_torque_nm,
                *breakdown_slip,
            )),
            Self::PiSpeedControl {
                profile,
                proportional_gain,
                integral_gain,
                torque_limit_nm,
                ..
            } => {
                let speed_error = profile.speed_rad_s(t) - input.speed_rad_s;
                let angle_error = profile.angle_rad(t) - input.angle_rad;
                let torque = proportional_gain * speed_error + integral_gain * angle_error;
                Some(torque.clamp(-torque_limit_nm, *torque_limit_nm))
            }
            Self::Table { table, .. } => {
                let seg = match phase {
                    DrivePhase::Segment(i) => i,
                    _ => table.segment_at(t),
                };
                Some(table.torque_nm(t, seg))
            }
        }
    }

    /// Times where the drive's torque or acceleration jumps or kinks: the integration
    /// restarts there.
    pub fn breakpoints_s(&self) -> Vec<f64> {
        match self {
            Self::InverseDynamics {
                profile: p @ SpeedProfile::Ramp { .. },
                ..
            }
            | Self::PrescribedSpeed {
                profile: p @ SpeedProfile::Ramp { .. },
            }
            | Self::PiSpeedControl {
                profile: p @ SpeedProfile::Ramp { .. },
                ..
            } if p.ramp_time_s() > 0.0 => vec![p.ramp_time_s()],
            Self::Table { table, .. } => table.times_s[1..table.times_s.len() - 1].to_vec(),
            _ => Vec::new(),
        }
    }

    /// The phase at `t` (constant torque and the motor curves are always in `Hold`).
    pub fn phase_at(&self, t: f64) -> DrivePhase {
        match self {
            Self::InverseDynamics { profile, .. }
            | Self::PrescribedSpeed { profile }
            | Self::PiSpeedControl { profile, .. } => profile.phase_at(t),
            Self::Table { table, .. } => DrivePhase::Segment(table.segment_at(t)),
            Self::ConstantTorque { .. }
            | Self::LinearTorqueSpeed { .. }
            | Self::InductionMotor { .. } => DrivePhase::Hold,
        }
    }

    /// The phase that follows the breakpoint at `t_s`.
    pub fn phase_after(&self, t_s: f64) -> DrivePhase {
        match self {
            Self::Table { table, .. } => DrivePhase::Segment(table.segment_at(t_s)),
            _ => DrivePhase::Hold,
        }
    }

    /// Initial rotor speed (rad/s).
    pub fn initial_speed_rad_s(&self) -> f64 {
        match self {
            Self::InverseDynamics { profile, .. } | Self::PrescribedSpeed { profile } => {
                profile.speed_rad_s(0.0)
            }
            Self::ConstantTorque { initial_rad_s, .. }
            | Self::LinearTorqueSpeed { initial_rad_s, .. }
            | Self::InductionMotor { initial_rad_s, .. }
            | Self::PiSpeedControl { initial_rad_s, .. }
            | Self::Table { initial_rad_s, .. } => *initial_rad_s,
        }
    }
}

/// The Kloss curve T = 2 T_b s s_b / (s^2 + s_b^2) at slip `s` (N m).
#[inline]
pub fn kloss_torque_nm(s: f64, breakdown_torque_nm: f64, breakdown_slip: f64) -> f64 {
    2.0 * breakdown_torque_nm * s * breakdown_slip / (s * s + breakdown_slip * breakdown_slip)
}

/// A load torque opposing the rotation, T_L = T_c tanh(theta' / Omega_band) + k_q theta'
/// |theta'|: a constant (friction, a brake, a generator at fixed torque) that fades to zero
/// at rest over the band Omega_band, so that it stops the rotor without driving it backwards,
/// plus a quadratic part (fans, pumps: T ~ Omega^2, e.g. Kononenko 1969 sec. 1.1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LoadTorque {
    /// T_c (N m), >= 0.
    pub constant_nm: f64,
    /// Omega_band (rad/s), > 0.
    pub zero_speed_band_rad_s: f64,
    /// k_q (N m s^2/rad^2), >= 0.
    pub quadratic_nm_s2_per_rad2: f64,
}

impl LoadTorque {
    /// The load torque at speed `speed_rad_s` (N m), positive opposing positive rotation.
    #[inline]
    pub fn torque_nm(&self, speed_rad_s: f64) -> f64 {
        let constant = if self.constant_nm > 0.0 {
            self.constant_nm * (speed_rad_s / self.zero_speed_band_rad_s).tanh()
        } else {
            0.0
        };
        constant + self.quadratic_nm_s2_per_rad2 * speed_rad_s * speed_rad_s.abs()
    }
}

/// Where the lateral motion starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InitialOrbit {
    /// At rest (the paper's start-up).
    #[default]
    Rest,
    /// On the linear steady unbalance orbit at the initial speed (for a run-down, so that it
    /// does not begin with a start-up transient).
    Steady,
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
