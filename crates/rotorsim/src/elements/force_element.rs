//! The force-element trait and the station kinematics it reads.

use crate::energy_ledger::TermRole;
use crate::fe::Coefficients;
use std::fmt;
use std::sync::Arc;

/// A 2 x 2 matrix over (x, y), row-major: [[a_xx, a_xy], [a_yx, a_yy]].
pub type Matrix2 = [[f64; 2]; 2];

/// The rotor's lateral motion at an element's node, in the fixed frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Station {
    /// Deflection x (m).
    pub x_m: f64,
    /// Deflection y (m).
    pub y_m: f64,
    /// Velocity x' (m/s).
    pub x_dot_m_s: f64,
    /// Velocity y' (m/s).
    pub y_dot_m_s: f64,
    /// Spin of the rotor section there, theta' + psi' (rad/s).
    pub spin_rad_s: f64,
}

/// The force -(K q + C q') of linear coefficients on the station's motion (N).
pub fn linear_force_n(c: &Coefficients, s: &Station) -> [f64; 2] {
    let (k, d) = (c.stiffness(), c.damping());
    let (q, v) = ([s.x_m, s.y_m], [s.x_dot_m_s, s.y_dot_m_s]);
    let row = |i: usize| -(k[i][0] * q[0] + k[i][1] * q[1] + d[i][0] * v[0] + d[i][1] * v[1]);
    [row(0), row(1)]
}

/// A term an element adds to the energy ledger: its key in `summary.json`'s `energy`
/// (ending in `_j`) and whether it is work done on the rotor or energy dissipated.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ElementTerm {
    /// The key, unique in the case (for example `element0_dissipated_j`).
    pub key: String,
    /// Work done on the rotor, or energy dissipated.
    pub role: TermRole,
}

/// Something that acts on the rotor at one node through the node's lateral motion and the
/// rotor's speed.
///
/// The balance an element keeps: its force's power on the node's velocity is minus the rate
/// of its [`potential_energy_j`](Self::potential_energy_j), plus its work terms' powers, less
/// its dissipated terms' powers ([`term_powers_w`](Self::term_powers_w)). An element with no
/// terms of its own is booked as a bearing: the work of its damping as bearing dissipation,
/// the rest as bearing (cross-coupling) work.
pub trait ForceElement: fmt::Debug + Send + Sync {
    /// The node it acts at.
    fn node(&self) -> usize;

    /// Its linearisation about the centred station at rotor speed `speed_rad_s`: stiffness
    /// (N/m) and damping (N s/m). The linear analyses (modes, Campbell, unbalance response,
    /// critical speeds, static deflection) see the element through these alone.
    fn coefficients(&self, speed_rad_s: f64) -> Coefficients;

    /// The coefficients a start-up's constant matrices (and its modal basis) carry for this
    /// element; the transient adds the rest of its force on each call. The coefficients at
    /// rest unless the element has none worth the name (a fluid film carries no load at rest).
    fn basis_coefficients(&self) -> Coefficients {
        self.coefficients(0.0)
    }

    /// Whether [`coefficients`](Self::coefficients) change with speed.
    fn depends_on_speed(&self) -> bool;

    /// Whether the force is exactly the linear law of its coefficients, -(K q + C q'): the
    /// transient then carries it in its linear operators (and the reduced model's feedback of
    /// the dropped modes), never calling [`force_n`](Self::force_n).
    fn is_linear(&self) -> bool {
        true
    }

    /// The force on the rotor (N) at motion `s` and rotor speed `speed_rad_s`.
    fn force_n(&self, s: &Station, speed_rad_s: f64) -> [f64; 2] {
        linear_force_n(&self.coefficients(speed_rad_s), s)
    }

    /// The torque it puts on the node against its spin (N m, positive against a positive
    /// spin): a film's viscous drag. Its power belongs in the element's ledger terms.
    fn drag_torque_nm(&self, _s: &Station) -> f64 {
        0.0
    }

    /// Its own terms of the energy ledger, in the order of
    /// [`term_powers_w`](Self::term_powers_w); empty for an element booked as a bearing.
    fn ledger_terms(&self) -> Vec<ElementTerm> {
        Vec::new()
    }

    /// The power (W) into each of its [`ledger_terms`](Self::ledger_terms) at motion `s`:
    /// for a work term the power the element does on the rotor, for a dissipated term the
    /// power it dissipates (positive).
    fn term_powers_w(&self, _s: &Station, _speed_rad_s: f64, _out: &mut [f64]) {}

    /// The energy its conservative part stores at motion `s` (J), 0 at the centre.
    fn potential_energy_j(&self, _s: &Station) -> f64 {
        0.0
    }
}

/// A force element of a rotor description: shared, so that a description clones cheaply;
/// two are equal when they are the same element or print alike.
#[derive(Clone)]
pub struct Element(pub Arc<dyn ForceElement>);

impl Element {
    /// Wraps `element`.
    pub fn new(element: impl ForceElement + 'static) -> Self {
        Self(Arc::new(element))
    }
}

impl std::ops::Deref for Element {
    type Target = dyn ForceElement;
    fn deref(&self) -> &Self::Target {
        &*self.0
    }
}

impl fmt::Debug for Element {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

impl PartialEq for Element {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0) || format!("{:?}", self.0) == format!("{:?}", other.0)
    }
}
