//! The assembled finite-element rotor: M, K(Omega), C(Omega) and G, element by element.

use super::bearing::Bearing;
use super::disk::{Disk, Motor, PointMass};
use super::dof::{self, DOFS_PER_NODE};
use super::shaft::{ElementMatrix, ShaftElement, ELEMENT_DOFS};
use crate::elements::{Element, ForceElement};
use faer::Mat;

/// A rotor as described: shaft elements end to end from node 0, and what sits on the nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorDescription {
    /// Name.
    pub name: String,
    /// Shaft elements; element `e` joins nodes `e` and `e + 1`.
    pub shaft: Vec<ShaftElement>,
    /// Rigid disks.
    pub disks: Vec<Disk>,
    /// Point masses.
    pub point_masses: Vec<PointMass>,
    /// Bearings and dampers.
    pub bearings: Vec<Bearing>,
    /// The motor and its coupling, if any.
    pub motor: Option<Motor>,
    /// Force elements beyond the linear bearings (`[[element]]` in a case file).
    pub elements: Vec<Element>,
}

impl RotorDescription {
    /// Every force element: the bearings, then the other elements.
    pub fn force_elements(&self) -> impl Iterator<Item = &dyn ForceElement> {
        self.bearings
            .iter()
            .map(|b| b as &dyn ForceElement)
            .chain(self.elements.iter().map(|e| &**e))
    }
}

/// The governing equations M q'' + (C(Omega) + Omega G) q' + K(Omega) q = f, assembled.
///
/// The speed-independent parts (shaft, disks, point masses, motor and coupling, bearings whose
/// coefficients are constant) are assembled once in [`FeRotor::new`]; [`FeRotor::stiffness`]
/// and [`FeRotor::damping`] add only the speed-dependent bearings at each call. DOF order:
/// [`super::dof`].
#[derive(Debug, Clone)]
pub struct FeRotor {
    description: RotorDescription,
    node_positions_m: Vec<f64>,
    mass: Mat<f64>,
    stiffness0: Mat<f64>,
    damping0: Mat<f64>,
    gyroscopic: Mat<f64>,
}

impl FeRotor {
    /// Assembles `description`, which must be valid (every node in range, at least one
    /// element): the case layer checks that with messages naming the field.
    pub fn new(description: RotorDescription) -> Self {
        let nodes = description.shaft.len() + 1;
        let n = DOFS_PER_NODE * nodes + usize::from(description.motor.is_some());
        let mut mass = Mat::<f64>::zeros(n, n);
        let mut stiffness0 = Mat::<f64>::zeros(n, n);
        let mut damping0 = Mat::<f64>::zeros(n, n);
        let mut gyroscopic = Mat::<f64>::zeros(n, n);
        let mut node_positions_m = Vec::with_capacity(nodes);
        let mut z = 0.0;
        node_positions_m.push(z);
        for (e, el) in description.shaft.iter().enumerate() {
            z += el.length_m;
            node_positions_m.push(z);
            let first = DOFS_PER_NODE * e;
            add_element(&mut mass, first, &el.mass());
            add_element(&mut stiffness0, first, &el.stiffness());
            add_element(&mut gyroscopic, first, &el.gyroscopic());
            if el.is_damped() {
                add_element(&mut damping0, first, &el.damping());
            }
        }
        for d in &description.disks {
            let (a, b) = (
                dof::index(d.node, dof::ALPHA),
                dof::index(d.node, dof::BETA),
            );
            mass[(dof::index(d.node, dof::X), dof::index(d.node, dof::X))] += d.mass_kg;
            mass[(dof::index(d.node, dof::Y), dof::index(d.node, dof::Y))] += d.mass_kg;
            mass[(a, a)] += d.diametral_inertia_kg_m2;
            mass[(b, b)] += d.diametral_inertia_kg_m2;
            let t = dof::index(d.node, dof::TORSION);
            mass[(t, t)] += d.polar_inertia_kg_m2;
            gyroscopic[(a, b)] += d.polar_inertia_kg_m2;
            gyroscopic[(b, a)] -= d.polar_inertia_kg_m2;
        }
        for p in &description.point_masses {
            for off in [dof::X, dof::Y] {
                let i = dof::index(p.node, off);
                mass[(i, i)] += p.mass_kg;
            }
        }
        if let Some(m) = &description.motor {
            let im = n - 1;
            let it = dof::index(m.node, dof::TORSION);
            mass[(im, im)] += m.inertia_kg_m2;
            for (mat, v) in [
                (&mut stiffness0, m.coupling_stiffness_nm_per_rad),
                (&mut damping0, m.coupling_damping_nm_s_per_rad),
            ] {
                mat[(im, im)] += v;
                mat[(it, it)] += v;
                mat[(im, it)] -= v;
                mat[(it, im)] -= v;
            }
        }
        for e in description
            .force_elements()
            .filter(|e| !e.depends_on_speed())
        {
            let c = e.coefficients(0.0);
            add_bearing(&mut stiffness0, e.node(), c.stiffness());
            add_bearing(&mut damping0, e.node(), c.damping());
        }
        Self {
            description,
            node_positions_m,
            mass,
            stiffness0,
            damping0,
            gyroscopic,
        }
    }

    /// What was assembled.
    pub fn description(&self) -> &RotorDescription {
        &self.description
    }

    /// Number of nodes.
    pub fn nodes(&self) -> usize {
        self.node_positions_m.len()
    }

    /// Number of DOFs (5 per node, plus 1 for the motor).
    pub fn dofs(&self) -> usize {
        self.mass.nrows()
    }

    /// Axial position of each node (m), node 0 at 0.
    pub fn node_positions_m(&self) -> &[f64] {
        &self.node_positions_m
    }

    /// Index of the motor's rotation, if there is a motor.
    pub fn motor_dof(&self) -> Option<usize> {
        self.description.motor.as_ref().map(|_| self.dofs() - 1)
    }

    /// Whether DOF `i` is torsional (a node's torsion or the motor).
    pub fn is_torsional(&self, i: usize) -> bool {
        dof::is_torsional(i, self.nodes())
    }

    /// The mass matrix M (symmetric, positive definite when every DOF carries inertia).
    pub fn mass(&self) -> &Mat<f64> {
        &self.mass
    }

    /// The gyroscopic matrix G (skew): the gyroscopic force is -Omega G q'.
    pub fn gyroscopic(&self) -> &Mat<f64> {
        &self.gyroscopic
    }

    /// The stiffness matrix K at rotor speed `omega_rad_s` (bearings may be speed-dependent).
    pub fn stiffness(&self, omega_rad_s: f64) -> Mat<f64> {
        let mut k = self.stiffness0.clone();
        for e in self.speed_dependent_elements() {
            add_bearing(&mut k, e.node(), e.coefficients(omega_rad_s).stiffness());
        }
        k
    }

    /// The damping matrix C at rotor speed `omega_rad_s` (bearings, coupling, shaft Rayleigh
    /// damping; the gyroscopic term is separate).
    pub fn damping(&self, omega_rad_s: f64) -> Mat<f64> {
        let mut c = self.damping0.clone();
        for e in self.speed_dependent_elements() {
            add_bearing(&mut c, e.node(), e.coefficients(omega_rad_s).damping());
        }
        c
    }

    /// The stiffness and damping a start-up's constant matrices carry: every force element's
    /// [`ForceElement::basis_coefficients`] (for a bearing, its coefficients at rest).
    pub fn basis_stiffness_damping(&self) -> (Mat<f64>, Mat<f64>) {
        let (mut k, mut c) = (self.stiffness0.clone(), self.damping0.clone());
        for e in self.speed_dependent_elements() {
            let b = e.basis_coefficients();
            add_bearing(&mut k, e.node(), b.stiffness());
            add_bearing(&mut c, e.node(), b.damping());
        }
        (k, c)
    }

    fn speed_dependent_elements(&self) -> impl Iterator<Item = &dyn ForceElement> {
        self.description
            .force_elements()
            .filter(|e| e.depends_on_speed())
    }
}

fn add_element(global: &mut Mat<f64>, first: usize, local: &ElementMatrix) {
    for i in 0..ELEMENT_DOFS {
        for j in 0..ELEMENT_DOFS {
            global[(first + i, first + j)] += local[i][j];
        }
    }
}

fn add_bearing(global: &mut Mat<f64>, node: usize, m: [[f64; 2]; 2]) {
    let idx = [dof::index(node, dof::X), dof::index(node, dof::Y)];
    for i in 0..2 {
        for j in 0..2 {
            global[(idx[i], idx[j])] += m[i][j];
        }
    }
}
