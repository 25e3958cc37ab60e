//! The interface the linear analyses need from a rotor, its finite-element implementation, and
//! the modes at one speed in the form the analyses track.

use crate::fe::{self, dof, FeRotor, ModeKind, Whirl};
use faer::{c64, Mat};

/// A rotor as the linear analyses see it: M q'' + (C(Omega) + Omega G) q' + K(Omega) q = f.
pub trait LinearRotor {
    /// Number of DOFs.
    fn dofs(&self) -> usize;
    /// The mass matrix M.
    fn mass(&self) -> Mat<f64>;
    /// The gyroscopic matrix G (skew; the gyroscopic force is -Omega G q').
    fn gyroscopic(&self) -> Mat<f64>;
    /// K at speed `omega_rad_s`.
    fn stiffness(&self, omega_rad_s: f64) -> Mat<f64>;
    /// C at speed `omega_rad_s` (without the gyroscopic term).
    fn damping(&self, omega_rad_s: f64) -> Mat<f64>;
    /// Whether DOF `i` is torsional (or the rigid rotation).
    fn is_torsional(&self, i: usize) -> bool;
    /// The lateral stations, (index of x, index of y) each: whirl, probes, shapes.
    fn stations(&self) -> Vec<(usize, usize)>;
    /// Pairs (u, v, s) whose (q_u, s q_v) turn like (x, y) under a rotation about the axis:
    /// the stations with s = 1 and, for beams, the tilts (beta, alpha) with s = -1. Used to
    /// split a degenerate pair into its forward and backward whirl.
    fn whirl_pairs(&self) -> Vec<(usize, usize, f64)>;
    /// Complex amplitude F of the unbalance force f = Re(F e^{i Omega t}) at speed
    /// `omega_rad_s`: m_u e Omega^2 e^{i phi} in x and -i times that in y at each unbalance.
    fn unbalance_force(&self, omega_rad_s: f64) -> Vec<c64>;
    /// Axial position of each station (m), for deflected shapes.
    fn station_positions_m(&self) -> Vec<f64>;
}

impl LinearRotor for FeRotor {
    fn dofs(&self) -> usize {
        FeRotor::dofs(self)
    }
    fn mass(&self) -> Mat<f64> {
        FeRotor::mass(self).clone()
    }
    fn gyroscopic(&self) -> Mat<f64> {
        FeRotor::gyroscopic(self).clone()
    }
    fn stiffness(&self, omega_rad_s: f64) -> Mat<f64> {
        FeRotor::stiffness(self, omega_rad_s)
    }
    fn damping(&self, omega_rad_s: f64) -> Mat<f64> {
        FeRotor::damping(self, omega_rad_s)
    }
    fn is_torsional(&self, i: usize) -> bool {
        FeRotor::is_torsional(self, i)
    }
    fn stations(&self) -> Vec<(usize, usize)> {
        (0..self.nodes())
            .map(|n| (dof::index(n, dof::X), dof::index(n, dof::Y)))
            .collect()
    }
    fn whirl_pairs(&self) -> Vec<(usize, usize, f64)> {
        (0..self.nodes())
            .flat_map(|n| {
                [
                    (dof::index(n, dof::X), dof::index(n, dof::Y), 1.0),
                    (dof::index(n, dof::BETA), dof::index(n, dof::ALPHA), -1.0),
                ]
            })
            .collect()
    }
    fn unbalance_force(&self, omega_rad_s: f64) -> Vec<c64> {
        let mut f = vec![c64::new(0.0, 0.0); FeRotor::dofs(self)];
        for d in &self.description().disks {
            let a = c64::from_polar(
                d.unbalance_kg_m * omega_rad_s * omega_rad_s,
                d.unbalance_phase_rad,
            );
            f[dof::index(d.node, dof::X)] += a;
            f[dof::index(d.node, dof::Y)] += c64::new(a.im, -a.re);
        }
        f
    }
    fn station_positions_m(&self) -> Vec<f64> {
        self.node_positions_m().to_vec()
    }
}

/// An eigensolver failure at a speed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the eigenvalue solver did not converge at {speed_rad_s} rad/s")]
pub struct SpeedError {
    /// Speed (rad/s).
    pub speed_rad_s: f64,
}

/// One damped mode at one speed, with its eigenvector for tracking.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearMode {
    /// lambda (1/s).
    pub eigenvalue: c64,
    /// |lambda| (rad/s).
    pub natural_frequency_rad_s: f64,
    /// Im lambda (rad/s).
    pub damped_frequency_rad_s: f64,
    /// -Re lambda / |lambda|.
    pub damping_ratio: f64,
    /// 2 pi zeta / sqrt(1 - zeta^2), absent for a real eigenvalue.
    pub log_decrement: Option<f64>,
    /// Precession.
    pub whirl: Whirl,
    /// Lateral or torsional.
    pub kind: ModeKind,
    /// Displacement part of the eigenvector.
    pub vector: Vec<c64>,
}

/// The modal assurance criterion |a^H b|^2 / (|a|^2 |b|^2) of two complex vectors, in [0, 1].
pub fn mac(a: &[c64], b: &[c64]) -> f64 {
    let (mut ab, mut aa, mut bb) = (c64::new(0.0, 0.0), 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += x.conj() * y;
        aa += x.norm_sqr();
        bb += y.norm_sqr();
    }
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab.norm_sqr() / (aa * bb)
    }
}

/// Eigenvalues closer than this, relative to their size, are one degenerate pair.
const DEGENERATE_RELATIVE: f64 = 1e-7;

/// Replaces each degenerate pair (q1, q2) by its forward and backward parts P_f q, P_b q
/// (the pair's subspace is closed under them for an axisymmetric rotor); left alone when the
/// split does not give two independent whirls.
pub(crate) fn split_degenerate<R: LinearRotor + ?Sized>(rotor: &R, modes: &mut [(c64, Vec<c64>)]) {
    let pairs = rotor.whirl_pairs();
    let project = |q: &[c64], forward: bool| -> Vec<c64> {
        let mut out = q.to_vec();
        let i = c64::new(0.0, if forward { 1.0 } else { -1.0 });
        for &(u, v, s) in &pairs {
            let (a, w) = (q[u], q[v] * s);
            out[u] = (a + i * w) * 0.5;
            out[v] = (w - i * a) * 0.5 * s;
        }
        out
    };
    let mut k = 0;
    while k + 1 < modes.len() {
        let (l1, l2) = (modes[k].0, modes[k + 1].0);
        if (l1 - l2).norm() > DEGENERATE_RELATIVE * l1.norm() {
            k += 1;
            continue;
        }
        let norm = |q: &[c64]| q.iter().map(|c| c.norm_sqr()).sum::<f64>();
        let base = if norm(&modes[k].1) >= norm(&modes[k + 1].1) {
            k
        } else {
            k + 1
        };
        let total = norm(&modes[base].1);
        let (f, b) = (
            project(&modes[base].1, true),
            project(&modes[base].1, false),
        );
        // Use the other vector when one projection of this one vanishes.
        let (f, b) = if norm(&f) < 1e-6 * total || norm(&b) < 1e-6 * total {
            let other = &modes[2 * k + 1 - base].1;
            let (f2, b2) = (project(other, true), project(other, false));
            (
                if norm(&f) >= norm(&f2) { f } else { f2 },
                if norm(&b) >= norm(&b2) { b } else { b2 },
            )
        } else {
            (f, b)
        };
        if norm(&f) > 1e-6 * total && norm(&b) > 1e-6 * total && mac(&f, &b) < 1e-6 {
            // Backward first: the lower of the pair once the gyroscopic term splits it.
            modes[k].1 = b;
            modes[k + 1].1 = f;
        }
        k += 2;
    }
}

/// Frequencies, damping, whirl and kind of the mode (lambda, q).
pub fn describe_mode<R: LinearRotor + ?Sized>(rotor: &R, lambda: c64, q: Vec<c64>) -> LinearMode {
    describe_with_mass(rotor, &rotor.mass(), lambda, q)
}

/// [`describe_mode`] with the rotor's mass matrix `mass` given (not rebuilt per mode).
pub(crate) fn describe_with_mass<R: LinearRotor + ?Sized>(
    rotor: &R,
    mass: &Mat<f64>,
    lambda: c64,
    q: Vec<c64>,
) -> LinearMode {
    let fe::modes::ModalProperties {
        natural_frequency_rad_s: wn,
        damping_ratio: zeta,
        log_decrement,
        kind,
    } = fe::modes::modal_properties(mass, |i| rotor.is_torsional(i), lambda, &q);
    let whirl = match kind {
        ModeKind::Torsional => Whirl::None,
        ModeKind::Lateral => whirl_of(&q, &rotor.stations()),
    };
    LinearMode {
        eigenvalue: lambda,
        natural_frequency_rad_s: wn,
        damped_frequency_rad_s: lambda.im,
        damping_ratio: zeta,
        log_decrement,
        whirl,
        kind,
        vector: q,
    }
}

pub(crate) use crate::fe::modes::whirl_of;
