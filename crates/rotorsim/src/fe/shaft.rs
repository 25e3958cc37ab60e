//! The Timoshenko shaft element: two nodes, five degrees of freedom per node.
//!
//! The formulation is the one of ROSS 2.3's `ShaftElement` (after Nelson, "A finite rotating
//! shaft element using Timoshenko beam theory", J. Mech. Des. 102, 1980, with shear
//! deformation, rotary inertia and the gyroscopic matrix), restricted to uniform (untapered)
//! sections and without the axial degree of freedom:
//!
//! - shear: phi = 12 E I / (G kappa A L^2), with Cowper's shear coefficient for a hollow
//!   circular section, kappa = 6 (1 + r^2)^2 (1 + nu) / ((1 + r^2)^2 (7 + 6 nu) + r^2 (20 + 12 nu)),
//!   r = inner / outer diameter, nu = E / (2 G) - 1 (ROSS's default `shear_method_calc="cowper"`);
//! - bending stiffness EI / (L^3 (1 + phi)) [12, 6L, (4 + phi) L^2, (2 - phi) L^2] pattern;
//! - consistent translational mass rho A L / (840 (1 + phi)^2) and rotary inertia
//!   rho I / (30 L (1 + phi)^2), each a polynomial in phi;
//! - gyroscopic matrix twice the rotary-inertia matrix, coupling the two bending planes;
//! - torsion: consistent mass rho J L / 6 [[2, 1], [1, 2]], stiffness G J / L [[1, -1], [-1, 1]],
//!   J = 2 I the polar second moment of area;
//! - optional proportional damping C = alpha M + beta K (ROSS's `alpha`, `beta`).
//!
//! Each bending plane is written once in plane coordinates (w0, t0, w1, t1) with t = dw/dz:
//! in the x-z plane w = x, t = beta; in the y-z plane w = y, t = -alpha (a right-handed
//! rotation alpha about x tilts the shaft towards -y). The element matrices in the rotor's
//! DOF order ([`super::dof`]) follow by scattering the plane matrices with those signs.

use super::dof::{self, DOFS_PER_NODE};
use super::material::Material;

/// Size of an element matrix: two nodes.
pub const ELEMENT_DOFS: usize = 2 * DOFS_PER_NODE;

/// A 10 x 10 element matrix in the local order (node 0 DOFs, then node 1 DOFs).
pub type ElementMatrix = [[f64; ELEMENT_DOFS]; ELEMENT_DOFS];

/// A uniform hollow (or solid) circular shaft element.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftElement {
    /// Length L (m).
    pub length_m: f64,
    /// Outer diameter (m).
    pub outer_diameter_m: f64,
    /// Inner diameter (m), 0 for a solid shaft.
    pub inner_diameter_m: f64,
    /// Its material.
    pub material: Material,
    /// Mass-proportional damping coefficient alpha (1/s).
    pub rayleigh_alpha_per_s: f64,
    /// Stiffness-proportional damping coefficient beta (s).
    pub rayleigh_beta_s: f64,
    /// Include shear deformation (Timoshenko); `false` gives Euler-Bernoulli bending.
    pub shear_effects: bool,
    /// Include the rotary inertia of the sections.
    pub rotary_inertia: bool,
    /// Include the gyroscopic matrix.
    pub gyroscopic: bool,
}

type Plane = [[f64; 4]; 4];

impl ShaftElement {
    /// Cross-section area A (m^2).
    pub fn area_m2(&self) -> f64 {
        let (o, i) = (self.outer_diameter_m, self.inner_diameter_m);
        std::f64::consts::PI * (o * o - i * i) / 4.0
    }

    /// Diametral second moment of area I (m^4).
    pub fn second_moment_m4(&self) -> f64 {
        let (o, i) = (self.outer_diameter_m, self.inner_diameter_m);
        std::f64::consts::PI * (o.powi(4) - i.powi(4)) / 64.0
    }

    /// A Timoshenko element with shear, rotary inertia and gyroscopic terms, undamped (ROSS's
    /// defaults).
    pub fn new(
        length_m: f64,
        outer_diameter_m: f64,
        inner_diameter_m: f64,
        material: Material,
    ) -> Self {
        Self {
            length_m,
            outer_diameter_m,
            inner_diameter_m,
            material,
            rayleigh_alpha_per_s: 0.0,
            rayleigh_beta_s: 0.0,
            shear_effects: true,
            rotary_inertia: true,
            gyroscopic: true,
        }
    }

    /// Mass of the element (kg).
    pub fn mass_kg(&self) -> f64 {
        self.material.density_kg_m3 * self.area_m2() * self.length_m
    }

    /// Cowper's shear coefficient kappa of the hollow circular section.
    pub fn shear_coefficient(&self) -> f64 {
        let nu = self.material.poisson_ratio();
        let r = self.inner_diameter_m / self.outer_diameter_m;
        let r2 = r * r;
        let r12 = (1.0 + r2) * (1.0 + r2);
        6.0 * r12 * (1.0 + nu) / (r12 * (7.0 + 6.0 * nu) + r2 * (20.0 + 12.0 * nu))
    }

    /// The shear-deformation parameter phi = 12 E I / (G kappa A L^2) (0 for Euler-Bernoulli).
    pub fn shear_parameter(&self) -> f64 {
        if !self.shear_effects {
            return 0.0;
        }
        let m = &self.material;
        12.0 * m.youngs_modulus_pa * self.second_moment_m4()
            / (m.shear_modulus_pa
                * self.shear_coefficient()
                * self.area_m2()
                * self.length_m.powi(2))
    }

    /// Translational (consistent) mass of one bending plane.
    fn plane_translational_mass(&self) -> Plane {
        let (p, l) = (self.shear_parameter(), self.length_m);
        let m1 = 468.0 + 882.0 * p + 420.0 * p * p;
        let m2 = (66.0 + 115.5 * p + 52.5 * p * p) * l;
        let m3 = 162.0 + 378.0 * p + 210.0 * p * p;
        let m4 = (39.0 + 94.5 * p + 52.5 * p * p) * l;
        let m5 = (12.0 + 21.0 * p + 10.5 * p * p) * l * l;
        let m7 = (9.0 + 21.0 * p + 10.5 * p * p) * l * l;
        let s = self.material.density_kg_m3 * self.area_m2() * l / (1260.0 * (1.0 + p).powi(2));
        scale(
            [
                [m1, m2, m3, -m4],
                [m2, m5, m4, -m7],
                [m3, m4, m1, -m2],
                [-m4, -m7, -m2, m5],
            ],
            s,
        )
    }

    /// Rotary-inertia mass of one bending plane (the gyroscopic matrix is twice it).
    fn plane_rotary_mass(&self) -> Plane {
        let (p, l) = (self.shear_parameter(), self.length_m);
        let m11 = 252.0;
        let m12 = (21.0 - 105.0 * p) * l;
        let m14 = (28.0 + 35.0 * p + 70.0 * p * p) * l * l;
        let m15 = (7.0 + 35.0 * p - 35.0 * p * p) * l * l;
        let s =
            self.material.density_kg_m3 * self.second_moment_m4() / (210.0 * l * (1.0 + p).powi(2));
        scale(
            [
                [m11, m12, -m11, m12],
                [m12, m14, -m12, -m15],
                [-m11, -m12, m11, -m12],
                [m12, -m15, -m12, m14],
            ],
            s,
        )
    }

    /// Bending stiffness of one plane.
    fn plane_stiffness(&self) -> Plane {
        let (p, l) = (self.shear_parameter(), self.length_m);
        let s = self.material.youngs_modulus_pa * self.second_moment_m4() / (l.powi(3) * (1.0 + p));
        let (a, b) = ((4.0 + p) * l * l, (2.0 - p) * l * l);
        scale(
            [
                [12.0, 6.0 * l, -12.0, 6.0 * l],
                [6.0 * l, a, -6.0 * l, b],
                [-12.0, -6.0 * l, 12.0, -6.0 * l],
                [6.0 * l, b, -6.0 * l, a],
            ],
            s,
        )
    }

    /// Element mass matrix (translational and rotary inertia, torsion).
    pub fn mass(&self) -> ElementMatrix {
        let mut plane = self.plane_translational_mass();
        if self.rotary_inertia {
            let rot = self.plane_rotary_mass();
            for i in 0..4 {
                for j in 0..4 {
                    plane[i][j] += rot[i][j];
                }
            }
        }
        let mut m = bending(&plane);
        let polar = 2.0 * self.second_moment_m4();
        let mt = self.material.density_kg_m3 * polar * self.length_m / 6.0;
        torsion(&mut m, [[2.0 * mt, mt], [mt, 2.0 * mt]]);
        m
    }

    /// Element stiffness matrix (bending with shear, torsion).
    pub fn stiffness(&self) -> ElementMatrix {
        let mut k = bending(&self.plane_stiffness());
        let polar = 2.0 * self.second_moment_m4();
        let kt = self.material.shear_modulus_pa * polar / self.length_m;
        torsion(&mut k, [[kt, -kt], [-kt, kt]]);
        k
    }

    /// Element gyroscopic matrix G: the element's gyroscopic force is -Omega G q'.
    pub fn gyroscopic(&self) -> ElementMatrix {
        let mut g = [[0.0; ELEMENT_DOFS]; ELEMENT_DOFS];
        if !self.gyroscopic {
            return g;
        }
        let r = self.plane_rotary_mass();
        let (u, v) = (x_plane(), y_plane());
        for i in 0..4 {
            for j in 0..4 {
                let gij = 2.0 * r[i][j];
                // Rows of the x-z plane against velocities of the y-z plane, and the skew
                // transpose: G = [[0, 2R], [-2R, 0]] in plane coordinates.
                g[u[i].0][v[j].0] += u[i].1 * v[j].1 * gij;
                g[v[j].0][u[i].0] -= u[i].1 * v[j].1 * gij;
            }
        }
        g
    }

    /// Element damping matrix alpha M + beta K.
    pub fn damping(&self) -> ElementMatrix {
        let (m, k) = (self.mass(), self.stiffness());
        let mut c = [[0.0; ELEMENT_DOFS]; ELEMENT_DOFS];
        for i in 0..ELEMENT_DOFS {
            for j in 0..ELEMENT_DOFS {
                c[i][j] = self.rayleigh_alpha_per_s * m[i][j] + self.rayleigh_beta_s * k[i][j];
            }
        }
        c
    }

    /// Whether the element has proportional damping.
    pub fn is_damped(&self) -> bool {
        self.rayleigh_alpha_per_s.abs() > 0.0 || self.rayleigh_beta_s.abs() > 0.0
    }
}

fn scale(mut p: Plane, s: f64) -> Plane {
    for row in &mut p {
        for v in row {
            *v *= s;
        }
    }
    p
}

/// The x-z plane's coordinates (w0, t0, w1, t1) = (x0, beta0, x1, beta1): local index, sign.
fn x_plane() -> [(usize, f64); 4] {
    let n = DOFS_PER_NODE;
    [
        (dof::X, 1.0),
        (dof::BETA, 1.0),
        (n + dof::X, 1.0),
        (n + dof::BETA, 1.0),
    ]
}

/// The y-z plane's coordinates (w0, t0, w1, t1) = (y0, -alpha0, y1, -alpha1).
fn y_plane() -> [(usize, f64); 4] {
    let n = DOFS_PER_NODE;
    [
        (dof::Y, 1.0),
        (dof::ALPHA, -1.0),
        (n + dof::Y, 1.0),
        (n + dof::ALPHA, -1.0),
    ]
}

/// The same plane matrix in both bending planes.
fn bending(p: &Plane) -> ElementMatrix {
    let mut m = [[0.0; ELEMENT_DOFS]; ELEMENT_DOFS];
    for plane in [x_plane(), y_plane()] {
        for i in 0..4 {
            for j in 0..4 {
                m[plane[i].0][plane[j].0] += plane[i].1 * plane[j].1 * p[i][j];
            }
        }
    }
    m
}

fn torsion(m: &mut ElementMatrix, t: [[f64; 2]; 2]) {
    let idx = [dof::TORSION, DOFS_PER_NODE + dof::TORSION];
    for i in 0..2 {
        for j in 0..2 {
            m[idx[i]][idx[j]] += t[i][j];
        }
    }
}
