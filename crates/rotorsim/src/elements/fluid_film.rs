//! The short plain journal bearing (Ocvirk's short-bearing theory, the pi-film): its film
//! force from the journal's position and velocity, its static equilibrium under a load, and
//! its eight linear coefficients about that equilibrium (docs/fluid-film.md).
//!
//! Axes as ROSS's: x horizontal, y vertical up, the static load in -y, the journal spinning
//! from x to y. The short-bearing Reynolds equation d/dz (h^3 dp/dz) = 6 mu Omega dh/dtheta +
//! 12 mu dh/dt with h = c - x cos(theta) - y sin(theta), integrated over the length, gives the
//! pressure per unit angle -(mu L^3 / (2 h^3)) (Omega h_theta + 2 h_t); the pi-film keeps it
//! over the half of the circumference where the wedge term (Omega - 2 phi') e sin makes it
//! positive. In the frame of the line of centres (eccentricity ratio e, attitude phi), with
//! k = mu R L^3 / c^2 and s = Omega - 2 phi':
//!
//! ```text
//! F_r = -k [ |s| e^2 / (1 - e^2)^2 + pi e' (1 + 2 e^2) / (2 (1 - e^2)^(5/2)) ]
//! F_t =  k [ pi s e / (4 (1 - e^2)^(3/2)) + sign(s) 2 e e' / (1 - e^2)^2 ]
//! ```
//!
//! At rest (e' = phi' = 0) the load it carries is W = mu Omega R L^3 / (4 c^2) e / (1 - e^2)^2
//! sqrt(pi^2 (1 - e^2) + 16 e^2) at the attitude tan(phi) = pi sqrt(1 - e^2) / (4 e).

use super::{ElementTerm, ForceElement, Station};
use crate::energy_ledger::TermRole;
use crate::fe::Coefficients;
use std::f64::consts::PI;

/// Four coefficients of one kind, by their subscripts.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Tensor2 {
    /// xx.
    pub xx: f64,
    /// xy: x force per y motion.
    pub xy: f64,
    /// yx.
    pub yx: f64,
    /// yy.
    pub yy: f64,
}

/// The bearing at one speed, as `rotorsim bearing` writes it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct BearingPoint {
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Sommerfeld number S = mu N L D / W (R / c)^2, N in rev/s.
    pub sommerfeld_number: f64,
    /// Eccentricity ratio.
    pub eccentricity_ratio: f64,
    /// Attitude angle from the load line (-y) towards +x (rad).
    pub attitude_angle_rad: f64,
    /// Minimum film thickness (m).
    pub min_film_m: f64,
    /// The static load, in -y (N).
    pub load_n: f64,
    /// The journal centre's offset from the bearing's (m).
    pub x_m: f64,
    /// The same in y (m).
    pub y_m: f64,
    /// Whether the film carries the load at this speed (false below the lift-off speed: the
    /// values are those at lift-off).
    pub lifted: bool,
    /// Stiffness (N/m), force -K q.
    pub k_n_per_m: Tensor2,
    /// Damping (N s/m), force -C q'.
    pub c_n_s_per_m: Tensor2,
}

/// A short plain journal bearing.
#[derive(Debug, Clone, PartialEq)]
pub struct ShortJournalBearing {
    /// Node of the journal.
    pub node: usize,
    /// Journal diameter D (m).
    pub diameter_m: f64,
    /// Bearing length L (m).
    pub length_m: f64,
    /// Radial clearance c (m).
    pub radial_clearance_m: f64,
    /// Dynamic viscosity of the lubricant mu (Pa s).
    pub viscosity_pa_s: f64,
    /// The static load W the bearing carries, in -y (N).
    pub static_load_n: f64,
    /// The eccentricity ratio beyond which the journal touches the bush: the film force
    /// there is the one at this ratio along the same line, and the bush pushes back with
    /// `bush_stiffness_n_per_m` times the penetration.
    pub contact_eccentricity: f64,
    /// The speed whose stiffness the start-up's constant matrices (and its modal basis) carry
    /// (rad/s); the film force beyond it is evaluated on each call.
    pub reference_speed_rad_s: f64,
    /// Radial stiffness of the bush the journal meets beyond the contact eccentricity (N/m).
    pub bush_stiffness_n_per_m: f64,
}

/// The journal's static equilibrium at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// Speed (rad/s).
    pub speed_rad_s: f64,
    /// Eccentricity ratio e = |journal offset| / c.
    pub eccentricity_ratio: f64,
    /// Attitude angle between the load line (-y) and the line of centres (rad), towards +x
    /// for a journal spinning from x to y.
    pub attitude_angle_rad: f64,
    /// The journal's offset from the bearing centre (m).
    pub x_m: f64,
    /// The journal's offset from the bearing centre (m), negative under the load.
    pub y_m: f64,
    /// Minimum film thickness c (1 - e) (m).
    pub min_film_m: f64,
    /// Sommerfeld number S = mu N L D / W (R / c)^2, N in rev/s.
    pub sommerfeld_number: f64,
}

impl ShortJournalBearing {
    fn radius_m(&self) -> f64 {
        0.5 * self.diameter_m
    }

    /// mu R L^3 / c^2 (N s).
    fn film_constant(&self) -> f64 {
        self.viscosity_pa_s * self.radius_m() * self.length_m.powi(3)
            / self.radial_clearance_m.powi(2)
    }

    /// The load the film carries at rest at eccentricity ratio `e` and speed `w` (N).
    pub fn load_capacity_n(&self, e: f64, w: f64) -> f64 {
        let one = 1.0 - e * e;
        0.25 * self.film_constant() * w * e / (one * one) * (PI * PI * one + 16.0 * e * e).sqrt()
    }

    /// The speed at which the equilibrium eccentricity is the contact eccentricity (rad/s):
    /// below it the journal rests on the bush.
    pub fn lift_off_speed_rad_s(&self) -> f64 {
        self.static_load_n / self.load_capacity_n(self.contact_eccentricity, 1.0)
    }

    /// The equilibrium under the static load at speed `w` (rad/s), at least the lift-off
    /// speed (below it, the equilibrium at lift-off).
    pub fn equilibrium(&self, w: f64) -> Equilibrium {
        let w = w.max(self.lift_off_speed_rad_s());
        // W(e) rises monotonically from 0 at e = 0 to infinity at e = 1.
        let target = self.static_load_n;
        let f = |e: f64| Ok::<f64, ()>(self.load_capacity_n(e, w) - target);
        let e = crate::linear::brent(f, 0.0, self.contact_eccentricity, 1e-15)
            .ok()
            .flatten()
            .unwrap_or(self.contact_eccentricity);
        let attitude = (PI * (1.0 - e * e).sqrt()).atan2(4.0 * e);
        let c = self.radial_clearance_m;
        let n_rev_s = w / (2.0 * PI);
        Equilibrium {
            speed_rad_s: w,
            eccentricity_ratio: e,
            attitude_angle_rad: attitude,
            x_m: c * e * attitude.sin(),
            y_m: -c * e * attitude.cos(),
            min_film_m: c * (1.0 - e),
            sommerfeld_number: self.viscosity_pa_s * n_rev_s * self.length_m * self.diameter_m
                / self.static_load_n
                * (self.radius_m() / c).powi(2),
        }
    }

    /// The film force on the journal (N) at motion `s` and spin `w` (the bush's push apart).
    pub fn film_force_n(&self, s: &Station, w: f64) -> [f64; 2] {
        let c = self.radial_clearance_m;
        let r = s.x_m.hypot(s.y_m);
        if r <= 0.0 {
            // Centred: only the squeeze term of the radial velocity acts, -k pi/2 v / c.
            let k = self.film_constant() * PI / (2.0 * c);
            return [-k * s.x_dot_m_s, -k * s.y_dot_m_s];
        }
        let (cos, sin) = (s.x_m / r, s.y_m / r);
        let e = (r / c).min(self.contact_eccentricity);
        let e_dot = (s.x_dot_m_s * cos + s.y_dot_m_s * sin) / c;
        let phi_dot = (-s.x_dot_m_s * sin + s.y_dot_m_s * cos) / r;
        let slip = w - 2.0 * phi_dot;
        let sign = if slip < 0.0 { -1.0 } else { 1.0 };
        let one = 1.0 - e * e;
        let k = self.film_constant();
        let f_r = -k
            * (slip.abs() * e * e / (one * one)
                + PI * e_dot * (1.0 + 2.0 * e * e) / (2.0 * one * one * one.sqrt()));
        let f_t =
            k * (PI * slip * e / (4.0 * one * one.sqrt()) + sign * 2.0 * e * e_dot / (one * one));
        [f_r * cos - f_t * sin, f_r * sin + f_t * cos]
    }

    /// The eight coefficients about the equilibrium at `w` (rad/s), at least the lift-off
    /// speed: K = (W / c) a(e), C = (W / (c Omega)) b(e), the short bearing's closed forms
    /// (Friswell et al. 2010, section 5.5), in x, y.
    pub fn coefficients_at(&self, w: f64) -> Coefficients {
        let eq = self.equilibrium(w);
        let (e, w) = (eq.eccentricity_ratio, eq.speed_rad_s);
        let (e2, one) = (e * e, 1.0 - e * e);
        let pi2 = PI * PI;
        let h0 = 1.0 / (pi2 * one + 16.0 * e2).powf(1.5);
        let root = one.sqrt();
        let a_uu = h0 * 4.0 * (pi2 * (2.0 - e2) + 16.0 * e2);
        let a_uv = h0 * PI * (pi2 * one * one - 16.0 * e2 * e2) / (e * root);
        let a_vu = -h0 * PI * (pi2 * one * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2)) / (e * root);
        let a_vv = h0 * 4.0 * (pi2 * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2) / one);
        let b_uu = h0 * 2.0 * PI * root * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2) / e;
        let b_uv = -h0 * 8.0 * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2);
        let b_vv = h0 * 2.0 * PI * (pi2 * one * one + 48.0 * e2) / (e * root);
        let ks = self.static_load_n / self.radial_clearance_m;
        let cs = ks / w;
        Coefficients {
            kxx: ks * a_uu,
            kxy: ks * a_uv,
            kyx: ks * a_vu,
            kyy: ks * a_vv,
            cxx: cs * b_uu,
            cxy: cs * b_uv,
            cyx: cs * b_uv,
            cyy: cs * b_vv,
        }
    }

    /// The bush's push on a journal beyond the contact eccentricity (N), and its spring's
    /// energy (J).
    fn bush(&self, s: &Station) -> ([f64; 2], f64) {
        let r = s.x_m.hypot(s.y_m);
        let depth = r - self.contact_eccentricity * self.radial_clearance_m;
        if depth <= 0.0 {
            return ([0.0; 2], 0.0);
        }
        let k = self.bush_stiffness_n_per_m;
        let f = -k * depth / r;
        ([f * s.x_m, f * s.y_m], 0.5 * k * depth * depth)
    }

    /// Its equilibrium and coefficients at `w` (rad/s).
    pub fn point(&self, w: f64) -> BearingPoint {
        let eq = self.equilibrium(w);
        let c = self.coefficients_at(w);
        BearingPoint {
            speed_rpm: crate::units::rad_s_to_rpm(w),
            sommerfeld_number: eq.sommerfeld_number,
            eccentricity_ratio: eq.eccentricity_ratio,
            attitude_angle_rad: eq.attitude_angle_rad,
            min_film_m: eq.min_film_m,
            load_n: self.static_load_n,
            x_m: eq.x_m,
            y_m: eq.y_m,
            lifted: w >= self.lift_off_speed_rad_s(),
            k_n_per_m: Tensor2 {
                xx: c.kxx,
                xy: c.kxy,
                yx: c.kyx,
                yy: c.kyy,
            },
            c_n_s_per_m: Tensor2 {
                xx: c.cxx,
                xy: c.cxy,
                yx: c.cyx,
                yy: c.cyy,
            },
        }
    }

    /// The viscous drag on the journal (N m, against its spin): the Couette shear over the
    /// full circumference, Petroff's law with the eccentricity correction,
    /// T = 2 pi mu R^3 L spin / (c sqrt(1 - e^2)) (the pressure's share of the shear, of the
    /// order of e c / R of it, left out).
    pub fn drag_torque_at_nm(&self, s: &Station) -> f64 {
        let e = (s.x_m.hypot(s.y_m) / self.radial_clearance_m).min(self.contact_eccentricity);
        2.0 * PI * self.viscosity_pa_s * self.radius_m().powi(3) * self.length_m * s.spin_rad_s
            / (self.radial_clearance_m * (1.0 - e * e).sqrt())
    }

    /// The key of its ledger term.
    fn work_key(&self) -> String {
        format!("fluid_film_node{}_work_j", self.node)
    }
}

impl ForceElement for ShortJournalBearing {
    fn node(&self) -> usize {
        self.node
    }
    fn coefficients(&self, speed_rad_s: f64) -> Coefficients {
        self.coefficients_at(speed_rad_s)
    }
    fn depends_on_speed(&self) -> bool {
        true
    }
    fn is_linear(&self) -> bool {
        false
    }
    /// The stiffness at the reference speed, without damping: the modal basis needs a
    /// support, and the film's damping (large at low speed) is better evaluated on each call
    /// than folded into the reduced model's static correction.
    fn basis_coefficients(&self) -> Coefficients {
        Coefficients {
            cxx: 0.0,
            cxy: 0.0,
            cyx: 0.0,
            cyy: 0.0,
            ..self.coefficients_at(self.reference_speed_rad_s)
        }
    }
    fn force_n(&self, s: &Station, speed_rad_s: f64) -> [f64; 2] {
        let film = self.film_force_n(s, speed_rad_s);
        let (bush, _) = self.bush(s);
        [film[0] + bush[0], film[1] + bush[1]]
    }
    fn potential_energy_j(&self, s: &Station) -> f64 {
        self.bush(s).1
    }
    fn drag_torque_nm(&self, s: &Station) -> f64 {
        self.drag_torque_at_nm(s)
    }
    fn ledger_terms(&self) -> Vec<ElementTerm> {
        vec![
            ElementTerm {
                key: self.work_key(),
                role: TermRole::Work,
            },
            ElementTerm {
                key: format!("fluid_film_node{}_drag_dissipated_j", self.node),
                role: TermRole::Dissipated,
            },
        ]
    }
    fn term_powers_w(&self, s: &Station, speed_rad_s: f64, out: &mut [f64]) {
        let f = self.film_force_n(s, speed_rad_s);
        out[0] = f[0] * s.x_dot_m_s + f[1] * s.y_dot_m_s;
        out[1] = self.drag_torque_at_nm(s) * s.spin_rad_s;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ROSS's `CylindricalBearing` docstring case: W = 525 N, L = 30 mm, D = 100 mm,
    /// c = 0.1 mm, mu = 0.1 Pa s.
    fn docstring_case() -> ShortJournalBearing {
        ShortJournalBearing {
            node: 0,
            diameter_m: 0.1,
            length_m: 0.03,
            radial_clearance_m: 1e-4,
            viscosity_pa_s: 0.1,
            static_load_n: 525.0,
            contact_eccentricity: 0.98,
            reference_speed_rad_s: 100.0,
            bush_stiffness_n_per_m: 1e9,
        }
    }

    fn rad_s(rpm: f64) -> f64 {
        rpm * PI / 30.0
    }

    /// Against ROSS 2.3's `CylindricalBearing` (Friswell et al. 2010), whose axes are these
    /// (x horizontal, y up, the load along -y, spin from x to y, force -K q - C q'): its
    /// `K(w)`, `C(w)` and `eccentricity` at 1500, 3000 and 6000 rpm, printed by ROSS to full
    /// precision.
    #[test]
    fn coefficients_equal_ross_cylindrical_bearing() {
        let ross = [
            (
                1500.0,
                0.26629750900547683,
                [
                    12807959.577408731,
                    16393593.248674387,
                    -25060393.276449237,
                    8815302.741168605,
                ],
                [232896.92986658082, -81924.37052422494, 294911.61944047885],
            ),
            (
                3000.0,
                0.14959887320304638,
                [
                    13186034.912592798,
                    33198907.05297301,
                    -38088177.764655225,
                    7337423.025112639,
                ],
                [218207.49318265164, -42036.15869006619, 235620.1839108178],
            ),
            (
                6000.0,
                0.07771082050207073,
                [
                    13319078.244211724,
                    66568204.24205515,
                    -69112938.36688249,
                    6859086.697449002,
                ],
                [213681.09616451937, -21206.697310683132, 218205.39423330626],
            ),
        ];
        let b = docstring_case();
        let rel = |a: f64, r: f64| (a - r).abs() / r.abs();
        for (rpm, e, k, c) in ross {
            let w = rad_s(rpm);
            let eq = b.equilibrium(w);
            assert!(
                rel(eq.eccentricity_ratio, e) < 1e-10,
                "{rpm}: e {}",
                eq.eccentricity_ratio
            );
            let co = b.coefficients_at(w);
            let ours = [co.kxx, co.kxy, co.kyx, co.kyy, co.cxx, co.cxy, co.cyy];
            let theirs = [k[0], k[1], k[2], k[3], c[0], c[1], c[2]];
            for (a, r) in ours.iter().zip(theirs) {
                assert!(rel(*a, r) < 1e-8, "{rpm} rpm: {a} against ROSS {r}");
            }
            assert_eq!(co.cxy.to_bits(), co.cyx.to_bits());
        }
        // The attitude angle's closed form at 1500 rpm, tan(phi) = pi sqrt(1 - e^2) / (4 e).
        let phi = b.equilibrium(rad_s(1500.0)).attitude_angle_rad;
        assert!(rel(phi, 1.2325523518744943) < 1e-12, "{phi}");
    }

    /// The film force at the equilibrium carries the load: (0, +W), to roundoff; the
    /// equilibrium comes from the load capacity's and the attitude's closed forms, the force
    /// from the dynamic pi-film law in the frame of the line of centres.
    #[test]
    fn the_film_carries_the_load_at_the_equilibrium() {
        let b = docstring_case();
        for rpm in [300.0, 1500.0, 6000.0, 30000.0] {
            let eq = b.equilibrium(rad_s(rpm));
            let s = Station {
                x_m: eq.x_m,
                y_m: eq.y_m,
                ..Station::default()
            };
            let f = b.film_force_n(&s, rad_s(rpm));
            assert!(f[0].abs() < 1e-11 * b.static_load_n, "{rpm}: fx {}", f[0]);
            assert!(
                (f[1] - b.static_load_n).abs() < 1e-11 * b.static_load_n,
                "{rpm}: fy {}",
                f[1]
            );
            assert!(eq.y_m < 0.0 && eq.x_m > 0.0);
        }
        // Sommerfeld number S = mu N L D / W (R / c)^2 = 0.1 25 0.03 0.1 / 525 500^2; ROSS's
        // modified number is pi (L / D)^2 S (1.009797638653862 in ROSS).
        let s = b.equilibrium(rad_s(1500.0)).sommerfeld_number;
        assert!(
            (s - 0.1 * 25.0 * 0.03 * 0.1 / 525.0 * 250_000.0).abs() < 1e-14 * s,
            "{s}"
        );
        let modified = PI * 0.09 * s;
        assert!((modified - 1.009797638653862).abs() < 1e-12, "{modified}");
    }

    /// The closed-form coefficients are the derivatives of the nonlinear film force about the
    /// equilibrium: central differences of `film_force_n` in x, y, x', y'.
    #[test]
    fn coefficients_are_the_film_forces_derivatives() {
        let b = docstring_case();
        for rpm in [800.0, 1500.0, 6000.0] {
            let w = rad_s(rpm);
            let eq = b.equilibrium(w);
            let co = b.coefficients_at(w);
            let (k, c) = (co.stiffness(), co.damping());
            let at = |d: [f64; 4]| {
                b.film_force_n(
                    &Station {
                        x_m: eq.x_m + d[0],
                        y_m: eq.y_m + d[1],
                        x_dot_m_s: d[2],
                        y_dot_m_s: d[3],
                        spin_rad_s: w,
                    },
                    w,
                )
            };
            let (hq, hv) = (1e-6 * b.radial_clearance_m, 1e-6 * b.radial_clearance_m * w);
            let knorm = k.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            let cnorm = c.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            for j in 0..2 {
                let mut d = [0.0; 4];
                d[j] = hq;
                let (p, m) = (at(d), at([-d[0], -d[1], 0.0, 0.0]));
                let mut v = [0.0; 4];
                v[2 + j] = hv;
                let (pv, mv) = (at(v), at([0.0, 0.0, -v[2], -v[3]]));
                for i in 0..2 {
                    let kn = -(p[i] - m[i]) / (2.0 * hq);
                    let cn = -(pv[i] - mv[i]) / (2.0 * hv);
                    assert!(
                        (kn - k[i][j]).abs() < 1e-6 * knorm,
                        "{rpm}: k{i}{j} {kn} vs {}",
                        k[i][j]
                    );
                    assert!(
                        (cn - c[i][j]).abs() < 1e-6 * cnorm,
                        "{rpm}: c{i}{j} {cn} vs {}",
                        c[i][j]
                    );
                }
            }
        }
    }

    /// Past the contact eccentricity the bush pushes the journal back radially and stores
    /// the penetration's energy; inside it, nothing.
    #[test]
    fn the_bush_acts_beyond_the_contact_eccentricity_only() {
        let b = docstring_case();
        let inside = Station {
            x_m: 0.0,
            y_m: -0.97e-4,
            ..Station::default()
        };
        assert_eq!(b.bush(&inside), ([0.0; 2], 0.0));
        let beyond = Station {
            y_m: -0.99e-4,
            ..inside
        };
        let (f, v) = b.bush(&beyond);
        let depth = 0.99e-4 - 0.98e-4;
        assert!(
            (f[1] - 1e9 * depth).abs() < 1e-6 * 1e9 * depth && f[0] == 0.0,
            "{f:?}"
        );
        assert!((v - 0.5 * 1e9 * depth * depth).abs() < 1e-9 * v);
    }
}
