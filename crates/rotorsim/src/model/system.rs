//! The rotor as a first-order system for the integrators, with the energy audit integrated
//! alongside the state.

use super::drive::{DrivePhase, InitialOrbit};
use super::equations::{EquationsOfMotion, GeneralizedForces, Invariants};
use super::parameters::ContactDamping;
use super::rub::ContactForce;
use crate::interface::{ProbeInfo, StatorInfo};
use ode::OdeSystem;

/// Layout of the state vector.
pub mod state {
    /// Rigid-body rotation theta (rad).
    pub const THETA: usize = 0;
    /// Torsional deformation psi (rad).
    pub const PSI: usize = 1;
    /// Lateral deflection X (m).
    pub const X: usize = 2;
    /// Lateral deflection Y (m).
    pub const Y: usize = 3;
    /// Rotor speed theta' (rad/s).
    pub const THETA_DOT: usize = 4;
    /// Torsional rate psi' (rad/s).
    pub const PSI_DOT: usize = 5;
    /// Lateral velocity X' (m/s).
    pub const X_DOT: usize = 6;
    /// Lateral velocity Y' (m/s).
    pub const Y_DOT: usize = 7;
    /// Work done by the motor (J).
    pub const MOTOR_WORK: usize = 8;
    /// Energy dissipated by the direct bearing damping (J, >= 0).
    pub const BEARING_DISSIPATION: usize = 9;
    /// Energy dissipated by the torsional damping (J, >= 0).
    pub const TORSIONAL_DISSIPATION: usize = 10;
    /// Work done on the rotor by the bearing cross-coupled stiffness (J).
    pub const CROSS_COUPLING_WORK: usize = 11;
    /// Work done on the rotor by rub friction (J, <= 0 while the rim slides forward).
    pub const FRICTION_WORK: usize = 12;
    /// Work done on the rotor by the load torque (J, <= 0): present only when the case has a
    /// load, so that a run without one keeps the 13-component layout bit for bit.
    pub const LOAD_WORK: usize = 13;
    /// Length of the state vector without a load torque (with one, `LEN + 1`).
    pub const LEN: usize = 13;
}

/// Where the optional energy-audit integrals sit: after the 13 slots (and the load's work)
/// in this order, each present only when the case has the option, so that a run without
/// them keeps the 13-component layout bit for bit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AuditSlots {
    /// Energy dissipated by the contact damping (J, >= 0), with a damped contact.
    pub contact_dissipation: Option<usize>,
    /// Work done on the rotor by the full Tam model's fluid stiffness m_f lambda^2 Omega^2 (J).
    pub fluid_stiffness_work: Option<usize>,
    /// Length of the state vector.
    pub len: usize,
}

impl AuditSlots {
    /// The slots the equations `eom` need.
    pub fn of(eom: &EquationsOfMotion) -> Self {
        let mut len = state::LEN + usize::from(eom.load.is_some());
        let mut next = |on: bool| {
            on.then(|| {
                len += 1;
                len - 1
            })
        };
        let damped = eom
            .params
            .stator
            .is_some_and(|s| s.contact_damping != ContactDamping::None);
        let contact_dissipation = next(damped);
        let fluid = eom.params.cross_coupling.is_some() && eom.params.fluid_inertia;
        let fluid_stiffness_work = next(fluid);
        Self {
            contact_dissipation,
            fluid_stiffness_work,
            len,
        }
    }
}

/// The switching functions whose sign changes the driver watches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SwitchingFunction {
    /// R - Delta: contact onset (rising) and release (falling).
    Contact = 0,
    /// X X' + Y Y' = R R': a local maximum of R where it falls through zero.
    RadiusRate = 1,
    /// psi': a local extremum of the torsional deflection.
    TorsionRate = 2,
    /// R - (runaway multiple) Delta: the elastic contact model is no longer credible.
    Runaway = 3,
    /// sin(theta - theta_section): the rotor passes the Poincare section angle (rising with
    /// cos(theta - theta_section) > 0); constant -1 when no section is set.
    PoincareSection = 4,
}

impl SwitchingFunction {
    /// The function with index `i`.
    pub fn from_index(i: usize) -> Option<Self> {
        [
            Self::Contact,
            Self::RadiusRate,
            Self::TorsionRate,
            Self::Runaway,
            Self::PoincareSection,
        ]
        .get(i)
        .copied()
    }
}

/// The rotor as an [`OdeSystem`]. `contact_closed` is the contact mode, switched by the driver
/// at every located onset and release, and `drive_phase` the side of the ramp's end, so that no
/// step straddles a change of the force law.
#[derive(Debug, Clone)]
pub struct RotorSystem {
    /// Equations of motion.
    pub eom: EquationsOfMotion,
    /// Whether the rub contact is closed.
    pub contact_closed: bool,
    /// Runaway radius as a multiple of the clearance.
    pub runaway_clearance_multiple: f64,
    /// Drive phase, switched by the driver at the end of the speed ramp.
    pub drive_phase: DrivePhase,
    /// Rotor angle of the Poincare section (rad), if one is wanted.
    pub poincare_section_rad: Option<f64>,
    /// The one probe, the disk centre.
    pub(crate) probes: Vec<ProbeInfo>,
    /// The stator, if any, as the driver sees it.
    pub(crate) stators: Vec<StatorInfo>,
    /// What the model watches while running (see [`crate::interface::Model::observe`]).
    pub(crate) watch: Watch,
    /// Where the optional audit integrals sit.
    pub slots: AuditSlots,
    /// `eom`'s invariants, formed once at construction: build a new system rather than
    /// change `eom` afterwards.
    invariants: Invariants,
}

/// The 4-DOF model's own watch over a run: where its equations stop holding.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Watch {
    /// The first time the rim slid backward in contact under eq (24) as printed.
    pub(crate) reverse_sliding_at: Option<f64>,
    /// Largest |psi| seen at accepted steps and events (rad).
    pub(crate) psi_max_rad: f64,
}

/// Splits a state vector into q and q' (one length check; inlined, as the right-hand side
/// calls it twice per evaluation).
#[inline(always)]
pub(crate) fn coordinates(y: &[f64]) -> ([f64; 4], [f64; 4]) {
    let [a, b, c, d, e, f, g, h, ..] = *y else {
        panic!("a rotor state has at least 8 components, got {}", y.len());
    };
    ([a, b, c, d], [e, f, g, h])
}

impl RotorSystem {
    /// The system at t = 0: contact open, drive in its initial phase.
    pub fn new(eom: EquationsOfMotion, runaway_clearance_multiple: f64) -> Self {
        let slots = AuditSlots::of(&eom);
        let drive_phase = eom.drive.phase_at(0.0);
        let stators = eom
            .params
            .stator
            .iter()
            .map(|s| StatorInfo {
                label: String::new(),
                probe: 0,
                clearance_m: s.clearance_m,
                stiffness_n_per_m: s.stiffness_n_per_m,
            })
            .collect();
        Self {
            invariants: eom.invariants(),
            eom,
            contact_closed: false,
            runaway_clearance_multiple,
            drive_phase,
            poincare_section_rad: None,
            probes: vec![ProbeInfo {
                label: "disk".into(),
            }],
            stators,
            watch: Watch::default(),
            slots,
        }
    }

    /// Forces and accelerations at (t, y) in the current contact mode.
    #[inline]
    pub fn forces(&self, t: f64, y: &[f64]) -> GeneralizedForces {
        let (q, qd) = coordinates(y);
        let inv = &self.invariants;
        self.eom
            .evaluate_with(inv, t, &q, &qd, self.contact_closed, self.drive_phase)
    }

    /// The mass matrix at state `y`, from the invariants formed at construction.
    #[inline]
    pub(crate) fn mass_matrix(&self, y: &[f64]) -> [[f64; 4]; 4] {
        self.eom
            .mass_matrix_of(&self.invariants, y[state::THETA], y[state::PSI])
    }

    /// The right-hand side with `PLAIN` = `self.invariants.plain` known at compile time.
    #[inline(always)]
    fn rhs_sized<const PLAIN: bool>(&self, t: f64, y: &[f64], d: &mut [f64]) {
        let (q, qd) = coordinates(y);
        let f = self.eom.evaluate_sized::<PLAIN>(
            &self.invariants,
            t,
            &q,
            &qd,
            self.contact_closed,
            self.drive_phase,
        );
        let p = &self.eom.params;
        let [w, psid, xd, yd] = qd;
        let [_, _, x, yy] = q;
        {
            // The 13 components every configuration has, checked once: the constant indices
            // below then need no check of their own.
            let base: &mut [f64; state::LEN] = d
                .first_chunk_mut()
                .expect("the state has the 13 base components");
            base[..4].copy_from_slice(&qd);
            base[4..8].copy_from_slice(&f.accelerations);
            base[state::MOTOR_WORK] = f.motor_torque_nm * w;
            let supports = if PLAIN { None } else { p.supports.as_ref() };
            base[state::BEARING_DISSIPATION] = match supports {
                None => p.lateral_damping_n_s_per_m * (xd * xd + yd * yd),
                Some(s) => s.cxx_n_s_per_m * xd * xd + s.cyy_n_s_per_m * yd * yd,
            };
            base[state::TORSIONAL_DISSIPATION] = p.torsional_damping_nm_s_per_rad * psid * psid;
            base[state::CROSS_COUPLING_WORK] = f.cross_stiffness_n_per_m * (x * yd - yy * xd);
            // Friction part of the contact force, F_t (Y, -X) / R, and the torque on the disk.
            base[state::FRICTION_WORK] = if self.contact_closed && p.stator.is_some() {
                f.contact
                    .friction_power_w(&self.eom.contact_kinematics(&q, &qd))
            } else {
                0.0
            };
        }
        if !PLAIN && self.has_load() {
            d[state::LOAD_WORK] = -f.load_torque_nm * w;
        }
        if let Some(i) = self.slots.contact_dissipation {
            d[i] = if self.contact_closed {
                f.contact.damping_dissipation_w()
            } else {
                0.0
            };
        }
        if let (false, Some(i)) = (PLAIN, self.slots.fluid_stiffness_work) {
            d[i] = f.fluid_stiffness_n_per_m * (x * xd + yy * yd);
        }
    }

    /// Sets the contact mode from the state: closed when the deflection reaches the clearance
    /// (for a run that starts from a state other than rest).
    pub fn set_contact_from_state(&mut self, y: &[f64]) {
        let plain = self.eom.params.stator.is_some_and(|s| {
            s.centre_offset_m.is_none() && s.contact_damping == ContactDamping::None
        });
        if plain || self.eom.params.stator.is_none() {
            let r = y[state::X].hypot(y[state::Y]);
            self.contact_closed = self.eom.params.stator.is_some_and(|s| r >= s.clearance_m);
        } else {
            self.contact_closed = self.contact_switching(y) >= 0.0;
        }
    }

    /// Distance of the disk centre from the stator's centre (m).
    #[inline]
    pub fn stator_radius_m(&self, y: &[f64]) -> f64 {
        match self.eom.params.stator.and_then(|s| s.centre_offset_m) {
            Some([x0, y0]) => (y[state::X] - x0).hypot(y[state::Y] - y0),
            None => y[state::X].hypot(y[state::Y]),
        }
    }

    /// The contact's switching function: the penetration delta = R_rel - Delta, or for a
    /// Kelvin-Voigt contact delta + min(0, (c / k_s) delta'), which is F_N / k_s while
    /// delta' < 0: positive exactly when delta > 0 and k_s delta + c delta' > 0, so it falls
    /// through zero where the force does (the release before delta = 0) and rises where the
    /// penetration does. -1 without a stator.
    #[inline]
    pub fn contact_switching(&self, y: &[f64]) -> f64 {
        let Some(s) = &self.eom.params.stator else {
            return -1.0;
        };
        if s.centre_offset_m.is_none() && s.contact_damping == ContactDamping::None {
            let r = (y[state::X] * y[state::X] + y[state::Y] * y[state::Y]).sqrt();
            return r - s.clearance_m;
        }
        let (q, qd) = coordinates(y);
        let k = self.eom.contact_kinematics(&q, &qd);
        let delta = k.r - s.clearance_m;
        match s.contact_damping {
            ContactDamping::KelvinVoigt { damping_n_s_per_m } => {
                delta + (damping_n_s_per_m / s.stiffness_n_per_m * k.radius_rate_m_s()).min(0.0)
            }
            _ => delta,
        }
    }

    /// Mechanical energy T + V (+ contact strain energy when closed, + the potential of
    /// gravity and a side load) at state `y` (J).
    pub fn mechanical_energy_j(&self, y: &[f64]) -> f64 {
        let (q, qd) = coordinates(y);
        let mut e = self.eom.kinetic_energy_j(&q, &qd) + self.eom.strain_energy_j(&q);
        if let (Some(stator), true) = (&self.eom.params.stator, self.contact_closed) {
            e += ContactForce::strain_energy_j(stator, self.stator_radius_m(y));
        }
        if self.has_external_loads() {
            e += self.eom.external_potential_j(&q);
        }
        e
    }

    /// Whether gravity or a side load acts.
    pub fn has_external_loads(&self) -> bool {
        self.eom.params.gravity_m_s2.is_some() || self.eom.params.side_load_n.is_some()
    }

    /// Initial state (the first 13 components; a load's work slot starts at 0): spinning at
    /// the drive's initial speed, at rest torsionally, and laterally at rest or on the steady
    /// orbit as the case says.
    pub fn initial_state(&self) -> [f64; state::LEN] {
        let mut y = [0.0; state::LEN];
        let w = self.eom.drive.initial_speed_rad_s();
        y[state::THETA_DOT] = w;
        if self.eom.initial_orbit == InitialOrbit::Steady {
            let [x, yy, xd, yd] = self.steady_orbit(w);
            y[state::X] = x;
            y[state::Y] = yy;
            y[state::X_DOT] = xd;
            y[state::Y_DOT] = yd;
        }
        y
    }

    /// Whether the state carries the load's work slot.
    pub fn has_load(&self) -> bool {
        self.eom.load.is_some()
    }

    /// The linear steady unbalance orbit at constant speed `w` and theta = 0, as
    /// [X, Y, X', Y']: with z = X + iY = A e^{i w t}, eq (10)'s lateral rows at psi = 0 give
    /// (k - m_l w^2 + i c w + c_xy w - i k_xy) A = m_u w^2 (e_x + i e_y).
    pub fn steady_orbit(&self, w: f64) -> [f64; 4] {
        let p = &self.eom.params;
        let (k_xy, c_xy) = match &p.cross_coupling {
            Some(cc) => (
                cc.stiffness_n_per_m(p.lateral_damping_n_s_per_m, w),
                cc.damping_n_s_per_m(w),
            ),
            None => (0.0, 0.0),
        };
        let mut re = p.lateral_stiffness_n_per_m - p.lateral_mass_kg() * w * w + c_xy * w;
        if let (Some(cc), true) = (&p.cross_coupling, p.fluid_inertia) {
            // The fluid's inertia m_f and its stiffness -m_f lambda^2 Omega^2.
            re -= cc.fluid_mass_kg * w * w * (1.0 + cc.lambda * cc.lambda);
        }
        let im = p.lateral_damping_n_s_per_m * w - k_xy;
        let f = p.unbalance_mass_kg * w * w;
        let [ex, ey] = p.eccentricity_m;
        // A = f (ex + i ey) / (re + i im)
        let d = re * re + im * im;
        let (ar, ai) = (f * (ex * re + ey * im) / d, f * (ey * re - ex * im) / d);
        [ar, ai, -w * ai, w * ar]
    }
}

/// The right-hand side as an [`ode::cpu::Kernel`], compiled for AVX2 where the processor has
/// it (the same arithmetic, so the same bits; fewer instructions).
struct Rhs<'a>(std::marker::PhantomData<&'a ()>);

impl<'a> ode::cpu::Kernel for Rhs<'a> {
    type Args = (&'a RotorSystem, f64, &'a [f64], &'a mut [f64]);
    type Output = ();
    #[inline(always)]
    fn run((sys, t, y, d): Self::Args) {
        if sys.invariants.plain {
            sys.rhs_sized::<true>(t, y, d);
        } else {
            sys.rhs_sized::<false>(t, y, d);
        }
    }
}

impl OdeSystem for RotorSystem {
    fn dimension(&self) -> usize {
        self.slots.len
    }

    /// Inlined into the stage kernels, which then call the AVX2 (or baseline) copy directly.
    #[inline(always)]
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        ode::cpu::vectorised::<Rhs>((self, t, y, d));
    }

    fn event_count(&self) -> usize {
        5
    }

    /// The energy-audit integrals are quadratures: the equations of motion never read them.
    fn coupled_dimension(&self) -> usize {
        state::MOTOR_WORK
    }

    /// theta only for the Poincare section: without one, no function reads it, and the event
    /// search interpolates one component fewer at every sample.
    fn switching_reads(&self) -> Option<&[usize]> {
        const WITH_SECTION: [usize; 6] = [
            state::THETA,
            state::X,
            state::Y,
            state::X_DOT,
            state::Y_DOT,
            state::PSI_DOT,
        ];
        Some(match self.poincare_section_rad {
            Some(_) => &WITH_SECTION,
            None => &WITH_SECTION[1..],
        })
    }

    /// Without a stator the contact and runaway functions are -1 throughout, and so is the
    /// section's without a section angle ([`OdeSystem::switching`] below).
    fn switching_is_constant(&self, index: usize) -> bool {
        match SwitchingFunction::from_index(index) {
            Some(SwitchingFunction::Contact | SwitchingFunction::Runaway) => {
                self.eom.params.stator.is_none()
            }
            Some(SwitchingFunction::PoincareSection) => self.poincare_section_rad.is_none(),
            _ => false,
        }
    }

    /// By the function's role ([`EventRole::hidden_pairs_matter`]).
    fn search_hidden_crossings(&self, index: usize) -> bool {
        crate::interface::Model::event_role(self, index).hidden_pairs_matter()
    }

    #[inline]
    fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        // The coordinates and velocities, and the five functions, each checked once.
        let y: &[f64; 8] = y.first_chunk().expect("the state has its coordinates");
        let g: &mut [f64; 5] = g.first_chunk_mut().expect("five switching functions");
        let (contact, runaway) = match &self.eom.params.stator {
            Some(s) if s.centre_offset_m.is_none() && s.contact_damping == ContactDamping::None => {
                // The radius only where a function reads it (a square root in every sample).
                let r = (y[state::X] * y[state::X] + y[state::Y] * y[state::Y]).sqrt();
                (
                    r - s.clearance_m,
                    r - self.runaway_clearance_multiple * s.clearance_m,
                )
            }
            Some(s) => (
                self.contact_switching(y),
                self.stator_radius_m(y) - self.runaway_clearance_multiple * s.clearance_m,
            ),
            None => (-1.0, -1.0),
        };
        g[SwitchingFunction::Contact as usize] = contact;
        g[SwitchingFunction::RadiusRate as usize] =
            y[state::X] * y[state::X_DOT] + y[state::Y] * y[state::Y_DOT];
        g[SwitchingFunction::TorsionRate as usize] = y[state::PSI_DOT];
        g[SwitchingFunction::Runaway as usize] = runaway;
        g[SwitchingFunction::PoincareSection as usize] = match self.poincare_section_rad {
            Some(phase) => (y[state::THETA] - phase).sin(),
            None => -1.0,
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::{paper_case, Case};

    /// Bitwise equality: an unread component must leave the values exactly as they were.
    fn same_bits(a: &[f64], b: &[f64]) -> bool {
        a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    }

    #[test]
    fn switching_functions_read_only_the_declared_components() {
        let case = Case::from_file(&paper_case("fig9-torsion-stiff-rub").expect("case"), "test")
            .expect("valid");
        for section in [Some(0.3), None] {
            let mut sys = RotorSystem::new(case.eom.clone(), 3.0);
            sys.poincare_section_rad = section;
            reads_are_exact(&sys);
        }
    }

    /// The functions declared constant are the unused ones, and keep one value of one sign
    /// at any state (seen red with the section declared constant while an angle is set).
    #[test]
    fn switching_functions_declared_constant_are_constant() {
        let cases = [
            ("fig8-torsion-stiff", None, vec![0, 3, 4]),
            ("fig8-torsion-stiff", Some(0.3), vec![0, 3]),
            ("fig9-torsion-stiff-rub", None, vec![4]),
            ("fig9-torsion-stiff-rub", Some(0.3), vec![]),
        ];
        let mut random = crate::model::test_random::Xorshift::new(0x2545_f491_4f6c_dd1du64);
        let mut uniform = |lo: f64, hi: f64| random.uniform(lo, hi);
        for (name, section, expected) in cases {
            let case = Case::from_file(&paper_case(name).expect("case"), "test").expect("valid");
            let mut sys = RotorSystem::new(case.eom.clone(), 3.0);
            sys.poincare_section_rad = section;
            let constant: Vec<usize> = (0..5).filter(|&i| sys.switching_is_constant(i)).collect();
            assert_eq!(constant, expected, "{name}, section {section:?}");
            let mut g0 = [0.0; 5];
            sys.switching(0.0, &[0.0; state::LEN], &mut g0);
            for _ in 0..500 {
                let y: Vec<f64> = (0..state::LEN).map(|_| uniform(-2e-3, 2e-3)).collect();
                let y: Vec<f64> = y
                    .iter()
                    .enumerate()
                    .map(|(i, v)| if i == state::THETA { 1e6 * v } else { *v })
                    .collect();
                let mut g = [0.0; 5];
                sys.switching(uniform(0.0, 20.0), &y, &mut g);
                for &i in &constant {
                    assert!(
                        same_bits(&g[i..=i], &g0[i..=i]) && g[i] != 0.0,
                        "{name}: g{i} = {}",
                        g[i]
                    );
                }
            }
        }
    }

    /// Every component a switching function reads is declared, and every declared one is read.
    fn reads_are_exact(sys: &RotorSystem) {
        let reads = sys.switching_reads().expect("declared").to_vec();
        let y: Vec<f64> = (0..state::LEN).map(|i| 1e-5 * (1.0 + i as f64)).collect();
        let mut g0 = [0.0; 5];
        sys.switching(0.1, &y, &mut g0);
        for i in (0..state::LEN).filter(|i| !reads.contains(i)) {
            let mut z = y.clone();
            z[i] += 1.0;
            let mut g = [0.0; 5];
            sys.switching(0.1, &z, &mut g);
            assert!(
                same_bits(&g, &g0),
                "component {i} changes a switching function but is not declared"
            );
        }
        for &i in &reads {
            let mut z = y.clone();
            z[i] += 1.0;
            let mut g = [0.0; 5];
            sys.switching(0.1, &z, &mut g);
            assert!(
                !same_bits(&g, &g0),
                "component {i} is declared but read by no switching function"
            );
        }
    }
}
