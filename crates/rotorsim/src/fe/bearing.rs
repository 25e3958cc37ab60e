//! Linear bearings (and dampers) at nodes: force on the shaft -K q - C q' over (x, y), with
//! K = [[kxx, kxy], [kyx, kyy]] as in ROSS's `BearingElement`; or a fluid film's force.

use crate::elements::Station;

/// Eight coefficients at one speed: stiffness (N/m) and damping (N s/m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Coefficients {
    /// k_xx (N/m).
    pub kxx: f64,
    /// k_xy (N/m): x force per y displacement.
    pub kxy: f64,
    /// k_yx (N/m).
    pub kyx: f64,
    /// k_yy (N/m).
    pub kyy: f64,
    /// c_xx (N s/m).
    pub cxx: f64,
    /// c_xy (N s/m).
    pub cxy: f64,
    /// c_yx (N s/m).
    pub cyx: f64,
    /// c_yy (N s/m).
    pub cyy: f64,
}

impl Coefficients {
    /// The stiffness matrix [[kxx, kxy], [kyx, kyy]].
    pub fn stiffness(&self) -> [[f64; 2]; 2] {
        [[self.kxx, self.kxy], [self.kyx, self.kyy]]
    }
    /// The damping matrix [[cxx, cxy], [cyx, cyy]].
    pub fn damping(&self) -> [[f64; 2]; 2] {
        [[self.cxx, self.cxy], [self.cyx, self.cyy]]
    }
    fn lerp(a: &Self, b: &Self, t: f64) -> Self {
        let f = |x: f64, y: f64| x + t * (y - x);
        Self {
            kxx: f(a.kxx, b.kxx),
            kxy: f(a.kxy, b.kxy),
            kyx: f(a.kyx, b.kyx),
            kyy: f(a.kyy, b.kyy),
            cxx: f(a.cxx, b.cxx),
            cxy: f(a.cxy, b.cxy),
            cyx: f(a.cyx, b.cyx),
            cyy: f(a.cyy, b.cyy),
        }
    }
}

/// How a bearing's coefficients depend on speed.
#[derive(Debug, Clone, PartialEq)]
pub enum BearingLaw {
    /// The same at every speed.
    Constant(Coefficients),
    /// A table over speed (rad/s, strictly increasing), interpolated linearly and held
    /// constant beyond its ends.
    Table {
        /// Speeds (rad/s).
        speeds_rad_s: Vec<f64>,
        /// Coefficients at each speed.
        coefficients: Vec<Coefficients>,
    },
    /// Fixed direct coefficients plus the fluid-film cross-coupling of Tam et al. (the paper's
    /// eq 25 with erratum 4): k_xy = -k_yx = D lambda Omega, c_xy = -c_yx = 2 m_f lambda Omega,
    /// D the bearing's direct damping c_xx.
    Tam {
        /// The direct coefficients (the cross terms are added to them).
        direct: Coefficients,
        /// The cross-coupling law.
        coupling: crate::model::CrossCoupling,
    },
    /// A short plain journal bearing: coefficients about its equilibrium at each speed, and
    /// its nonlinear film force in the start-up.
    FluidFilm(Box<crate::elements::fluid_film::ShortJournalBearing>),
}

/// A linear bearing at a node.
#[derive(Debug, Clone, PartialEq)]
pub struct Bearing {
    /// Node.
    pub node: usize,
    /// Its coefficients.
    pub law: BearingLaw,
}

impl Bearing {
    /// The coefficients at rotor speed `omega_rad_s`.
    pub fn coefficients(&self, omega_rad_s: f64) -> Coefficients {
        match &self.law {
            BearingLaw::Constant(c) => *c,
            BearingLaw::Table {
                speeds_rad_s,
                coefficients,
            } => {
                let n = speeds_rad_s.len();
                if n == 1 || omega_rad_s <= speeds_rad_s[0] {
                    return coefficients[0];
                }
                if omega_rad_s >= speeds_rad_s[n - 1] {
                    return coefficients[n - 1];
                }
                let k = speeds_rad_s.partition_point(|&s| s <= omega_rad_s);
                let (s0, s1) = (speeds_rad_s[k - 1], speeds_rad_s[k]);
                Coefficients::lerp(
                    &coefficients[k - 1],
                    &coefficients[k],
                    (omega_rad_s - s0) / (s1 - s0),
                )
            }
            BearingLaw::FluidFilm(film) => film.coefficients_at(omega_rad_s),
            BearingLaw::Tam { direct, coupling } => {
                let kc = coupling.stiffness_n_per_m(direct.cxx, omega_rad_s);
                let cc = coupling.damping_n_s_per_m(omega_rad_s);
                Coefficients {
                    kxy: direct.kxy + kc,
                    kyx: direct.kyx - kc,
                    cxy: direct.cxy + cc,
                    cyx: direct.cyx - cc,
                    ..*direct
                }
            }
        }
    }

    /// Whether the coefficients change with speed.
    pub fn depends_on_speed(&self) -> bool {
        !matches!(self.law, BearingLaw::Constant(_))
    }
}

/// A bearing is a force element: linear coefficients, or a fluid film's force.
impl crate::elements::ForceElement for Bearing {
    fn node(&self) -> usize {
        self.node
    }
    fn coefficients(&self, speed_rad_s: f64) -> Coefficients {
        Bearing::coefficients(self, speed_rad_s)
    }
    fn depends_on_speed(&self) -> bool {
        Bearing::depends_on_speed(self)
    }
    fn is_linear(&self) -> bool {
        self.film().is_none_or(|f| f.is_linear())
    }
    fn basis_coefficients(&self) -> Coefficients {
        self.film().map_or_else(
            || Bearing::coefficients(self, 0.0),
            |f| f.basis_coefficients(),
        )
    }
    fn force_n(&self, s: &Station, speed_rad_s: f64) -> [f64; 2] {
        match self.film() {
            Some(f) => f.force_n(s, speed_rad_s),
            None => crate::elements::linear_force_n(&Bearing::coefficients(self, speed_rad_s), s),
        }
    }
    fn drag_torque_nm(&self, s: &Station) -> f64 {
        self.film().map_or(0.0, |f| f.drag_torque_nm(s))
    }
    fn ledger_terms(&self) -> Vec<crate::elements::ElementTerm> {
        self.film().map_or_else(Vec::new, |f| f.ledger_terms())
    }
    fn term_powers_w(&self, s: &Station, speed_rad_s: f64, out: &mut [f64]) {
        if let Some(f) = self.film() {
            f.term_powers_w(s, speed_rad_s, out);
        }
    }
}

impl Bearing {
    /// Its fluid film, if it is one.
    pub fn film(&self) -> Option<&crate::elements::fluid_film::ShortJournalBearing> {
        match &self.law {
            BearingLaw::FluidFilm(f) => Some(f),
            _ => None,
        }
    }
}
