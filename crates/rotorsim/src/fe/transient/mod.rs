//! The start-up transient of a finite-element rotor: the rotor angle theta driven by the motor,
//! the shaft's lateral, tilt and torsional DOFs (modally reduced or in full), the exact
//! rotation of each disk's unbalance at theta + psi_node, gyroscopic moments at each node's
//! spin theta' + psi_node', speed-dependent bearings and elastic rub with friction at any
//! node. The derivation is in docs/fe_transient.md; [`FeTransient`] implements
//! [`crate::interface::Model`] in `model.rs`, so the generic driver runs it.
//!
//! State: [theta, eta (m), theta', eta' (m), motor work, bearing dissipation, torsional
//! dissipation, bearing (cross-coupling) work, friction work], with q = Phi eta the physical
//! DOFs (see [`basis`]); a moving stator's ring adds its four coordinates before the audit
//! slots and the support dampers one last slot (`moving_stator.rs`).

pub mod basis;
mod blocks;
mod contact;
mod elements;
mod equations;
mod equilibrium;
mod gyro_residual;
mod gyroscopic;
mod mass;
mod model;
mod moving_stator;
mod operator;
mod reduction_error;
mod residual;
mod residual_feedback;
mod runs;

pub use basis::{Basis, BasisError, Reduction};
pub use reduction_error::{
    estimate as estimate_reduction_error, linear_model, reduction_error, ReductionError,
    DEFAULT_REDUCTION_TOLERANCE,
};

use super::dof;
use super::rotor::{FeRotor, RotorDescription};
use crate::interface::{ProbeInfo, StatorInfo};
use crate::model::{ContactDamping, Drive, DrivePhase, LoadTorque, Stator, StatorSupport};
use mass::{MassScratch, MassSolver};
use operator::Operator;
use residual::StaticCorrection;
use std::cell::{Cell, RefCell};

/// A stator at a node.
#[derive(Debug, Clone, PartialEq)]
pub struct FeStator {
    /// Node it surrounds.
    pub node: usize,
    /// Contact radius R_D: the lever arm of the friction (m).
    pub contact_radius_m: f64,
    /// Clearance, stiffness, friction coefficient and law.
    pub stator: Stator,
    /// The ring's mass and support for a moving stator (docs/contacts.md); `None`: fixed.
    pub support: Option<StatorSupport>,
}

/// What the transient model is built from.
#[derive(Debug, Clone, PartialEq)]
pub struct TransientSpec {
    /// The rotor.
    pub rotor: RotorDescription,
    /// Stators.
    pub stators: Vec<FeStator>,
    /// Nodes whose motion is recorded (empty: every disk and stator node).
    pub probe_nodes: Vec<usize>,
    /// The motor's drive: a torque on theta, or theta(t) prescribed (the torque it takes is
    /// reported as the motor torque).
    pub drive: Drive,
    /// A load torque opposing the rotation, on theta with the motor.
    pub load: Option<LoadTorque>,
    /// The reduction of the shaft's coordinates.
    pub reduction: Reduction,
    /// Runaway radius as a multiple of the clearance.
    pub runaway_clearance_multiple: f64,
    /// Gravity along -y on every mass (m/s^2), 0 for none.
    pub gravity_m_s2: f64,
}

impl TransientSpec {
    /// The nodes the model records: `probe_nodes`, or when it is empty every disk's and
    /// stator's node (the middle node when there are none), each once.
    pub fn resolved_probe_nodes(&self) -> Vec<usize> {
        let mut probe_nodes = self.probe_nodes.clone();
        if probe_nodes.is_empty() {
            probe_nodes.extend(self.rotor.disks.iter().map(|d| d.node));
            probe_nodes.extend(self.stators.iter().map(|s| s.node));
            if probe_nodes.is_empty() {
                probe_nodes.push(self.rotor.shaft.len().div_ceil(2));
            }
        }
        let mut seen = Vec::new();
        probe_nodes.retain(|n| {
            let fresh = !seen.contains(n);
            seen.push(*n);
            fresh
        });
        probe_nodes
    }
}

/// Why a transient model could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TransientError {
    /// The basis failed.
    #[error(transparent)]
    Basis(#[from] BasisError),
    /// The mass matrix of the accelerations is not positive definite.
    #[error("the mass matrix of the start-up equations is not positive definite (a DOF without inertia)")]
    MassNotDefinite,
    /// The static correction's damping term leaves the reduced mass indefinite.
    #[error("the static correction's damping term (the dropped modes' flexibility under the bearing dampers) leaves the reduced mass not positive definite: raise solver.modal_cutoff_rad_s or set solver.static_correction = false")]
    CorrectedMassNotDefinite,
}

/// The physical DOFs (positions in q) of a node's lateral motion and torsion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Site {
    pub(crate) node: usize,
    pub(crate) ix: usize,
    pub(crate) iy: usize,
    /// None when the node's torsion is the reference (node 0 of a rotor without motor).
    pub(crate) ipsi: Option<usize>,
}

#[derive(Debug, Clone)]
pub(crate) struct Unbalance {
    pub(crate) site: Site,
    pub(crate) u_kg_m: f64,
    pub(crate) phase_rad: f64,
}

#[derive(Debug, Clone)]
pub(crate) struct SpeedBearing {
    pub(crate) site: Site,
    pub(crate) bearing: crate::elements::Element,
    /// Its stiffness and damping at rest, which are in the constant matrices.
    pub(crate) rest: residual_feedback::BearingCoefficients,
}

impl SpeedBearing {
    /// Its stiffness and damping at `w` beyond those at rest (the constant matrices carry
    /// those): what it adds at the rotor's speed.
    #[inline]
    pub(crate) fn excess(&self, w: f64) -> residual_feedback::BearingCoefficients {
        let c = self.bearing.coefficients(w);
        let (k, d) = (c.stiffness(), c.damping());
        let (k0, d0) = &self.rest;
        let sub = |a: [[f64; 2]; 2], b: &[[f64; 2]; 2]| {
            [
                [a[0][0] - b[0][0], a[0][1] - b[0][1]],
                [a[1][0] - b[1][0], a[1][1] - b[1][1]],
            ]
        };
        (sub(k, k0), sub(d, d0))
    }
}

/// The finite-element start-up model.
#[derive(Debug, Clone)]
pub struct FeTransient {
    pub(crate) basis: Basis,
    /// Total polar inertia J = s^T M s (rad-rigid rotation of everything) (kg m^2).
    pub(crate) j_total: f64,
    /// Phi^T M_q Phi (m x m).
    pub(crate) mass_r: Vec<f64>,
    /// Phi^T M_q s: inertial coupling of theta with the torsional DOFs.
    pub(crate) coupling_r: Vec<f64>,
    /// Phi^T K_sym Phi of the constant stiffness.
    pub(crate) stiff_r: Operator,
    /// Phi^T K_skew Phi of the constant stiffness (bearing cross-coupling).
    pub(crate) skew_r: Operator,
    /// Phi^T C Phi restricted to lateral (and tilt) DOFs, constant part.
    pub(crate) damp_lat_r: Operator,
    /// The skew stiffness and lateral damping without the feedback's constant terms (for
    /// [`FeTransient::without_residual_feedback`]); `None` without the feedback.
    unfolded: Option<(Operator, Operator)>,
    /// Phi^T f_g: gravity's generalized force on the reduced coordinates, f_g = -g M e_y
    /// (consistent mass); `None` without gravity.
    pub(crate) gravity_r: Option<Vec<f64>>,
    /// Where the start-up begins in the reduced coordinates: the static equilibrium under
    /// gravity (`equilibrium.rs`); `None`: at rest, undeflected.
    pub(crate) initial_eta: Option<Vec<f64>>,
    /// Phi^T C Phi restricted to torsional DOFs.
    pub(crate) damp_tor_r: Operator,
    /// The solve with the mass matrix of the accelerations (theta'' and eta'', or eta''
    /// alone under a prescribed rotation).
    pub(crate) mass: MassSolver,
    /// Per-call scratch vectors.
    pub(crate) scratch: RefCell<Scratch>,
    pub(crate) load: Option<LoadTorque>,
    /// The gyroscopic moments at each node's spin.
    pub(crate) gyro: gyroscopic::Gyroscopic,
    pub(crate) unbalances: Vec<Unbalance>,
    /// Per unbalance the last angle asked for and its (sin, cos) (`unbalance_sin_cos`).
    pub(crate) unbalance_trig: Vec<Cell<(f64, f64, f64)>>,
    pub(crate) speed_bearings: Vec<SpeedBearing>,
    /// The force elements evaluated on each call (`elements.rs`): the nonlinear ones and
    /// those with ledger terms of their own.
    pub(crate) called_elements: Vec<elements::CalledElement>,
    pub(crate) stator_sites: Vec<Site>,
    /// Per stator, the state index of its ring's x_s if it moves (`moving_stator.rs`).
    pub(crate) ring_slots: Vec<Option<usize>>,
    /// The stators, each with its contact stiffness in series with its node's residual
    /// compliance when the static correction is on (`stators` keeps the physical one).
    pub(crate) fe_stators: Vec<FeStator>,
    /// The static correction's residual flexibilities, when it is on.
    pub(crate) correction: Option<StaticCorrection>,
    /// The dropped modes' quasi-static feedback through the gyroscopic moments and the
    /// dampers (a speed-dependent added mass), with the static correction
    /// (`gyro_residual.rs`); `None` without it or without gyroscopic coupling.
    pub(crate) gyro_residual: Option<gyro_residual::GyroResidual>,
    /// The dropped modes' feedback on the kept ones through the skew stiffness, the dampers
    /// and the gyroscopic moments, with the static correction (`residual_feedback.rs`).
    pub(crate) feedback: Option<residual_feedback::ResidualFeedback>,
    /// Where the rings and the optional audit slots sit in the state.
    pub(crate) layout: model::StateLayout,
    /// The state components the switching functions read: all but the audit integrals.
    pub(crate) switching_reads: Vec<usize>,
    pub(crate) probe_sites: Vec<Site>,
    /// Per probe and per stator, the unbalanced disk at its node, whose motion it shares.
    pub(crate) probe_disk: Vec<Option<usize>>,
    pub(crate) stator_disk: Vec<Option<usize>>,
    pub(crate) drive: Drive,
    pub(crate) drive_phase: DrivePhase,
    pub(crate) closed: Vec<bool>,
    pub(crate) runaway_clearance_multiple: f64,
    pub(crate) probes: Vec<ProbeInfo>,
    pub(crate) stators: Vec<StatorInfo>,
    pub(crate) psi_max_rad: f64,
    pub(crate) poincare_section_rad: Option<f64>,
    /// Whether each probe's velocities are columns too (`with_probe_velocities`).
    pub(crate) probe_velocities: bool,
}

/// Scratch vectors of one right-hand side evaluation.
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    /// Generalized forces, then accelerations (m + 1).
    pub(crate) r: Vec<f64>,
    /// A product with a reduced matrix (m).
    pub(crate) tmp: Vec<f64>,
    /// Per unbalance (-u sin a, u cos a).
    pub(crate) coef: Vec<(f64, f64)>,
    pub(crate) gyro: gyroscopic::GyroScratch,
    /// Per unbalance (S, sin a, cos a), and per stator (elastic normal force, n_x, n_y), for
    /// the static correction's audit slot.
    pub(crate) spins: Vec<(f64, f64, f64)>,
    pub(crate) contact_el: Vec<(f64, f64, f64)>,
    pub(crate) mass: MassScratch,
    /// The dropped modes' feedback's scratch.
    pub(crate) feedback: FeedbackScratch,
    /// The called elements' ledger terms' powers (W).
    pub(crate) element_powers: Vec<f64>,
}

/// The scratch of the dropped modes' feedback (residual_feedback.rs).
#[derive(Debug, Clone)]
pub(crate) struct FeedbackScratch {
    /// Its forces on the kept rows (m), and its acceleration terms' solve (m + 1).
    pub(crate) forces: Vec<f64>,
    pub(crate) solve: Vec<f64>,
    /// The speed-dependent bearings' coefficients at the current speed beyond those at rest,
    /// and per bearing its load on the kept motion and that load's rate.
    pub(crate) bearing_coefficients: Vec<residual_feedback::BearingCoefficients>,
    pub(crate) per_bearing: Vec<[[f64; 2]; 2]>,
    /// Per speed-dependent bearing its node's kept motion: (x, y) and its rate.
    pub(crate) bearing_motions: Vec<[[f64; 2]; 2]>,
}

/// The name of the probe at `node` in outputs (`node4`: its columns `x_node4_m`, ...).
pub fn probe_label(node: usize) -> String {
    format!("node{node}")
}

/// Total polar inertia of a rotor turning rigidly (motor included) (kg m^2): the J_rb of the
/// inverse-dynamics drive.
pub fn rigid_inertia_kg_m2(rotor: &FeRotor) -> f64 {
    let tors: Vec<usize> = (0..rotor.dofs())
        .filter(|&i| rotor.is_torsional(i))
        .collect();
    let m = rotor.mass();
    tors.iter()
        .map(|&i| tors.iter().map(|&j| m[(i, j)]).sum::<f64>())
        .sum()
}

impl FeTransient {
    /// Assembles the model.
    pub fn new(spec: TransientSpec) -> Result<Self, TransientError> {
        let rotor = FeRotor::new(spec.rotor.clone());
        let n_fe = rotor.dofs();
        // Every force element: the linear ones with no ledger terms of their own as
        // bearings (constant, or their excess at the rotor's speed on each call), the others
        // called on each call (elements.rs).
        let all: Vec<crate::elements::Element> = spec
            .rotor
            .bearings
            .iter()
            .map(|b| crate::elements::Element::new(b.clone()))
            .chain(spec.rotor.elements.iter().cloned())
            .collect();
        let called = |e: &crate::elements::Element| !e.is_linear() || !e.ledger_terms().is_empty();
        let speed_dep: Vec<&crate::elements::Element> = all
            .iter()
            .filter(|e| !called(e) && e.depends_on_speed())
            .collect();
        // Constant parts: every bearing at rest, the speed-dependent ones' coefficients at rest
        // included (their excess at the rotor's speed is evaluated on each call), and each
        // called element's basis coefficients (elements.rs).
        let (k_rest, c_const) = rotor.basis_stiffness_damping();
        let mut basis = basis::build(&rotor, &k_rest, spec.reduction)?;
        let k_const = k_rest;
        let keep = basis.keep.clone();
        let n = keep.len();
        let kq = basis::restrict(&k_const, &keep);
        let (mut ksym, mut kskew) = (vec![0.0; n * n], vec![0.0; n * n]);
        for i in 0..n {
            for j in 0..n {
                ksym[i * n + j] = 0.5 * (kq[i * n + j] + kq[j * n + i]);
                kskew[i * n + j] = 0.5 * (kq[i * n + j] - kq[j * n + i]);
            }
        }
        let cq = basis::restrict(&c_const, &keep);
        residual::rediagonalise(&mut basis, &cq)?;
        let nodes = rotor.nodes();
        let tors_q: Vec<bool> = keep.iter().map(|&k| dof::is_torsional(k, nodes)).collect();
        let (mut clat, mut ctor) = (vec![0.0; n * n], vec![0.0; n * n]);
        for i in 0..n {
            for j in 0..n {
                match (tors_q[i], tors_q[j]) {
                    (false, false) => clat[i * n + j] = cq[i * n + j],
                    (true, true) => ctor[i * n + j] = cq[i * n + j],
                    // No FE element couples lateral with torsional damping; such a term
                    // would be counted with the torsional damping.
                    _ => ctor[i * n + j] = cq[i * n + j],
                }
            }
        }
        let mq = basis::restrict(rotor.mass(), &keep);
        // s: 1 on every torsional FE DOF (the reference included); coupling b = P^T M s.
        let s: Vec<f64> = (0..n_fe)
            .map(|i| f64::from(u8::from(rotor.is_torsional(i))))
            .collect();
        let m = rotor.mass();
        let b: Vec<f64> = keep
            .iter()
            .map(|&k| (0..n_fe).map(|j| m[(k, j)] * s[j]).sum())
            .collect();
        let j_total = rigid_inertia_kg_m2(&rotor);
        let gravity_r = (spec.gravity_m_s2 > 0.0).then(|| {
            let is_y = |j: usize| {
                j < dof::DOFS_PER_NODE * rotor.nodes() && j % dof::DOFS_PER_NODE == dof::Y
            };
            let f: Vec<f64> = keep
                .iter()
                .map(|&k| {
                    -spec.gravity_m_s2
                        * (0..n_fe)
                            .filter(|&j| is_y(j))
                            .map(|j| m[(k, j)])
                            .sum::<f64>()
                })
                .collect();
            basis.project_vector(&f)
        });
        let site = |node: usize| Site {
            node,
            ix: basis.q_index(dof::index(node, dof::X)).unwrap_or(0),
            iy: basis.q_index(dof::index(node, dof::Y)).unwrap_or(0),
            ipsi: basis.q_index(dof::index(node, dof::TORSION)),
        };
        let gq = basis::restrict(rotor.gyroscopic(), &keep);
        let (gyro, gyro_scratch) =
            gyroscopic::Gyroscopic::new(&basis, &gq, &|i| site(keep[i] / dof::DOFS_PER_NODE).ipsi);
        let unbalances: Vec<Unbalance> = spec
            .rotor
            .disks
            .iter()
            .filter(|d| d.unbalance_kg_m != 0.0)
            .map(|d| Unbalance {
                site: site(d.node),
                u_kg_m: d.unbalance_kg_m,
                phase_rad: d.unbalance_phase_rad,
            })
            .collect();
        let speed_bearings: Vec<SpeedBearing> = speed_dep
            .iter()
            .map(|b| {
                let c = b.coefficients(0.0);
                SpeedBearing {
                    site: site(b.node()),
                    bearing: (*b).clone(),
                    rest: (c.stiffness(), c.damping()),
                }
            })
            .collect();
        let mut first_term = 0;
        let called_elements: Vec<elements::CalledElement> = all
            .iter()
            .filter(|e| called(e))
            .map(|e| {
                let el = elements::CalledElement::new(site(e.node()), e.clone(), first_term);
                first_term += el.terms.len();
                el
            })
            .collect();
        let stator_sites: Vec<Site> = spec.stators.iter().map(|s| site(s.node)).collect();
        let probe_nodes = spec.resolved_probe_nodes();
        let probe_sites: Vec<Site> = probe_nodes.iter().map(|&n| site(n)).collect();
        let probes = probe_nodes
            .iter()
            .map(|n| ProbeInfo {
                label: probe_label(*n),
            })
            .collect();
        let stators = spec
            .stators
            .iter()
            .enumerate()
            .map(|(i, s)| StatorInfo {
                label: format!("stator{i}_node{}", s.node),
                probe: probe_nodes.iter().position(|&n| n == s.node).unwrap_or(0),
                clearance_m: s.stator.clearance_m,
                stiffness_n_per_m: s.stator.stiffness_n_per_m,
            })
            .collect();
        let drive_phase = spec.drive.phase_at(0.0);
        let m = basis.m;
        let mut mass_r = basis.project(&mq);
        residual::damping_mass_correction(&basis, &cq, &mut mass_r);
        let coupling_r = basis.project_vector(&b);
        let parts = mass_parts(
            &basis,
            &mass_r,
            &coupling_r,
            j_total,
            &unbalances,
            matches!(spec.drive, Drive::PrescribedSpeed { .. }),
        );
        let gyro_residual = if spec.reduction.gyroscopic_correction() {
            gyro_residual::GyroResidual::new(
                &basis,
                &cq,
                &gq,
                &unbalances
                    .iter()
                    .map(|u| (u.site.ix, u.site.iy, u.u_kg_m))
                    .collect::<Vec<_>>(),
                parts.clone(),
            )
        } else {
            None
        };
        let unbalance_loads: Vec<(Site, f64)> =
            unbalances.iter().map(|u| (u.site, u.u_kg_m)).collect();
        let bearing_sites: Vec<Site> = speed_bearings.iter().map(|b| b.site).collect();
        let feedback = residual_feedback::ResidualFeedback::new(
            &basis,
            &kskew,
            &cq,
            &gq,
            &unbalance_loads,
            &bearing_sites,
            gyro_residual.is_some(),
        );
        // The feedback's constant terms join the skew stiffness and the lateral damping.
        let (skew_plain, damp_plain) = (basis.project(&kskew), basis.project(&clat));
        let (skew_r, damp_lat_r, unfolded) = match &feedback {
            Some(fb) => {
                let (s, d) = fb.folded(&skew_plain, &damp_plain);
                let plain = (Operator::new(skew_plain, m), Operator::new(damp_plain, m));
                (s, d, Some(plain))
            }
            None => (
                Operator::new(skew_plain, m),
                Operator::new(damp_plain, m),
                None,
            ),
        };
        let (b_mass, n_mass, [e, x, y]) = parts;
        let mass = MassSolver::new(&b_mass, n_mass, e, x, y)
            .map_err(|_| TransientError::MassNotDefinite)?;
        let unbalance_sites: Vec<Site> = unbalances.iter().map(|u| u.site).collect();
        let correction = StaticCorrection::new(
            &basis,
            &unbalance_sites,
            &stator_sites,
            &probe_sites,
            &bearing_sites,
            &residual::LinearForces {
                skew: &kskew,
                damping: &cq,
                gyroscopic: &gq,
            },
        );
        let mut fe_stators = spec.stators;
        if let Some(c) = &correction {
            for (st, rho) in fe_stators.iter_mut().zip(&c.compliance_m_per_n) {
                let k = st.stator.stiffness_n_per_m;
                st.stator.stiffness_n_per_m = k / (1.0 + rho * k);
            }
        }
        let disk_at = |s: &Site| unbalances.iter().position(|u| u.site == *s);
        let probe_disk = probe_sites.iter().map(disk_at).collect();
        let stator_disk = stator_sites.iter().map(disk_at).collect();
        let layout = model::StateLayout::new(
            m,
            fe_stators.iter().filter(|s| s.support.is_some()).count(),
            fe_stators
                .iter()
                .any(|s| s.stator.contact_damping != ContactDamping::None),
            correction.is_some()
                && (!fe_stators.is_empty() || gyro_residual.is_some() || feedback.is_some()),
            first_term,
        );
        let scratch = RefCell::new(Scratch {
            r: vec![0.0; m + 1],
            tmp: vec![0.0; m],
            coef: vec![(0.0, 0.0); unbalances.len()],
            gyro: gyro_scratch,
            spins: vec![(0.0, 0.0, 0.0); unbalances.len()],
            contact_el: vec![(0.0, 0.0, 0.0); fe_stators.len()],
            mass: MassScratch::new(unbalances.len()),
            feedback: FeedbackScratch {
                forces: vec![0.0; m],
                solve: vec![0.0; m + 1],
                bearing_coefficients: vec![([[0.0; 2]; 2], [[0.0; 2]; 2]); speed_bearings.len()],
                per_bearing: vec![[[0.0; 2]; 2]; speed_bearings.len()],
                bearing_motions: vec![[[0.0; 2]; 2]; speed_bearings.len()],
            },
            element_powers: vec![0.0; first_term],
        });
        let mut model = Self {
            mass_r,
            coupling_r,
            stiff_r: Operator::new(clean_off_diagonal(basis.project(&ksym), m), m),
            skew_r,
            damp_lat_r,
            unfolded,
            damp_tor_r: Operator::new(basis.project(&ctor), m),
            gravity_r,
            initial_eta: None,
            mass,
            scratch,
            load: spec.load,
            basis,
            j_total,
            gyro,
            unbalance_trig: vec![Cell::new((f64::NAN, 0.0, 0.0)); unbalances.len()],
            unbalances,
            speed_bearings,
            called_elements,
            stator_sites,
            ring_slots: moving_stator::ring_slots(&fe_stators, 2 * m + 2),
            closed: vec![false; fe_stators.len()],
            layout,
            switching_reads: (0..layout.audit).collect(),
            fe_stators,
            correction,
            gyro_residual,
            feedback,
            probe_disk,
            stator_disk,
            probe_sites,
            drive: spec.drive,
            drive_phase,
            runaway_clearance_multiple: spec.runaway_clearance_multiple,
            probes,
            stators,
            psi_max_rad: 0.0,
            poincare_section_rad: None,
            probe_velocities: false,
        };
        model.initial_eta = model.static_equilibrium();
        Ok(model)
    }

    /// The model recording each probe's velocities too, after every other column:
    /// `x_dot_<probe>_m_s`, `y_dot_<probe>_m_s`, `psi_dot_<probe>_rad_s` (what a steady
    /// run's whirl direction and torsional rate need).
    pub fn with_probe_velocities(mut self) -> Self {
        self.probe_velocities = true;
        self
    }

    /// The model without the dropped modes' feedback on the kept modes (`residual_feedback.rs`):
    /// the static correction as it was before that feedback, for comparison.
    pub fn without_residual_feedback(mut self) -> Self {
        self.feedback = None;
        if let Some((skew, damping)) = self.unfolded.take() {
            self.skew_r = skew;
            self.damp_lat_r = damping;
        }
        self
    }

    /// Whether the dropped modes' feedback on the kept modes is in the equations.
    pub fn has_residual_feedback(&self) -> bool {
        self.feedback.is_some()
    }

    /// Number of reduced coordinates m.
    pub fn coordinates(&self) -> usize {
        self.basis.m
    }

    /// The basis (its modes' frequencies, the full model's highest frequency).
    pub fn basis(&self) -> &Basis {
        &self.basis
    }

    /// Total polar inertia (kg m^2).
    pub fn rigid_inertia_kg_m2(&self) -> f64 {
        self.j_total
    }

    /// Integrator options for this state layout: rtol, and absolute tolerances of rtol times
    /// 1 rad (theta), 1 rad/s (theta'), for each reduced coordinate the value giving 1e-6 m
    /// or 1e-6 rad at its largest physical component (its rate that times its frequency),
    /// 1e-6 J for the audit.
    pub fn ode_options(&self, rtol: f64) -> ode::Options {
        let m = self.basis.m;
        let mut atol = vec![1e-6; ode::OdeSystem::dimension(self)];
        atol[0] = 1.0;
        atol[m + 1] = 1.0;
        for j in 0..m {
            let biggest = (0..self.basis.nq())
                .map(|i| self.basis.row(i)[j].abs())
                .fold(0.0, f64::max)
                .max(1e-300);
            atol[1 + j] = 1e-6 / biggest;
            atol[m + 2 + j] = 1e-6 / biggest * self.basis.frequencies_rad_s[j].max(1.0);
        }
        self.ring_tolerances(&mut atol);
        for a in &mut atol {
            *a *= rtol;
        }
        ode::Options {
            rtol,
            atol: ode::AbsTol::PerComponent(atol),
            ..ode::Options::default()
        }
    }
}

/// The constant mass of the accelerations, its dimension and the unbalances' vectors:
/// B = [[J, b^T], [b, M_r]] with E_i = (1, p_i) when theta is free, B = M_r with E_i = p_i
/// when it is prescribed; X_i, Y_i the rows of Phi at disk i's x and y.
pub(crate) type MassParts = (Vec<f64>, usize, [Vec<Vec<f64>>; 3]);

/// The [`MassParts`] of the model's basis and drive.
fn mass_parts(
    basis: &Basis,
    mass_r: &[f64],
    coupling_r: &[f64],
    j_total: f64,
    unbalances: &[Unbalance],
    prescribed: bool,
) -> MassParts {
    let m = basis.m;
    let off = usize::from(!prescribed);
    let n = m + off;
    let mut b = vec![0.0; n * n];
    if !prescribed {
        b[0] = j_total;
        for i in 0..m {
            b[1 + i] = coupling_r[i];
            b[(1 + i) * n] = coupling_r[i];
        }
    }
    for i in 0..m {
        for j in 0..m {
            b[(off + i) * n + off + j] = mass_r[i * m + j];
        }
    }
    let embed = |row: Option<&[f64]>, theta: f64| -> Vec<f64> {
        let mut v = vec![0.0; n];
        if !prescribed {
            v[0] = theta;
        }
        if let Some(row) = row {
            v[off..].copy_from_slice(row);
        }
        v
    };
    let e: Vec<Vec<f64>> = unbalances
        .iter()
        .map(|u| embed(u.site.ipsi.map(|i| basis.row(i)), 1.0))
        .collect();
    let x: Vec<Vec<f64>> = unbalances
        .iter()
        .map(|u| embed(Some(basis.row(u.site.ix)), 0.0))
        .collect();
    let y: Vec<Vec<f64>> = unbalances
        .iter()
        .map(|u| embed(Some(basis.row(u.site.iy)), 0.0))
        .collect();
    (b, n, [e, x, y])
}

/// Zeroes the off-diagonal entries below 1e-12 sqrt(a_ii a_jj): the roundoff of a projection
/// that is diagonal by construction (the stiffness in its own modes), so that products with it
/// take its diagonal alone.
fn clean_off_diagonal(mut a: Vec<f64>, n: usize) -> Vec<f64> {
    for i in 0..n {
        for j in 0..n {
            if i != j {
                let scale = (a[i * n + i] * a[j * n + j]).abs().sqrt();
                if a[i * n + j].abs() < 1e-12 * scale {
                    a[i * n + j] = 0.0;
                }
            }
        }
    }
    a
}
