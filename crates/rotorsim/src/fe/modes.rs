//! Damped modes at a speed: the eigenvalues of M q'' + (C + Omega G) q' + K q = 0 in
//! first-order form, A z = lambda B z with z = (q, q'), B = diag(I, M),
//! A = [[0, I], [-K, -(C + Omega G)]], solved as a dense generalised eigenproblem by faer's QZ
//! algorithm (so a massless DOF gives an infinite eigenvalue, dropped, rather than a singular
//! M to invert).

use super::dof;
use super::rotor::FeRotor;
use faer::{c64, Mat};
use serde::Serialize;

/// Modes whose |lambda| is below this (rad/s), or below [`RIGID_BODY_RELATIVE`] times the
/// highest natural frequency of the model, are rigid-body modes (free torsion, a free rotor),
/// listed apart.
pub const RIGID_BODY_RAD_S: f64 = 1e-2;

/// A rigid-body mode is a double zero eigenvalue (a Jordan block); in double precision it
/// comes out as a pair about sqrt(eps) = 1.5e-8 times the highest frequency |lambda|_max from
/// zero, so anything below 1e-6 |lambda|_max is taken for zero.
pub const RIGID_BODY_RELATIVE: f64 = 1e-6;

/// Precession of a lateral mode, from the orbits of its nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Whirl {
    /// Every node whirls with the rotation (x towards y).
    Forward,
    /// Every node whirls against it.
    Backward,
    /// Some nodes forward, some backward.
    Mixed,
    /// No whirl: a torsional mode, or every orbit a straight line.
    None,
}

/// What moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ModeKind {
    /// Bending (x, y, tilts).
    Lateral,
    /// Twisting (torsion, motor).
    Torsional,
}

/// A complex amplitude, [re, im].
pub type Amplitude = [f64; 2];

/// A mode's motion at one node, normalised so that the mode's largest component is 1.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NodeShape {
    /// Node.
    pub node: usize,
    /// Axial position (m).
    pub position_m: f64,
    /// x.
    pub x: Amplitude,
    /// y.
    pub y: Amplitude,
    /// Tilt about x.
    pub alpha: Amplitude,
    /// Tilt about y.
    pub beta: Amplitude,
    /// Torsion.
    pub torsion: Amplitude,
}

/// One damped mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// The eigenvalue lambda, [re, im] (1/s).
    pub eigenvalue: Amplitude,
    /// |lambda| (rad/s).
    pub natural_frequency_rad_s: f64,
    /// Im lambda (rad/s), >= 0.
    pub damped_frequency_rad_s: f64,
    /// -Re lambda / |lambda|.
    pub damping_ratio: f64,
    /// 2 pi zeta / sqrt(1 - zeta^2); absent for an overdamped (real) mode.
    pub log_decrement: Option<f64>,
    /// Precession.
    pub whirl: Whirl,
    /// Lateral or torsional.
    pub kind: ModeKind,
    /// Shape at the nodes.
    pub shape: Vec<NodeShape>,
    /// The motor's rotation in this mode, when there is a motor.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub motor: Option<Amplitude>,
}

/// All modes at one speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalResults {
    /// Rotor speed (rad/s).
    pub speed_rad_s: f64,
    /// Modes that are not rigid-body ones ([`RIGID_BODY_RAD_S`]), one per complex-conjugate
    /// pair, sorted by natural frequency.
    pub modes: Vec<Mode>,
    /// Rigid-body (zero-frequency) modes.
    pub rigid_body_modes: Vec<Mode>,
}

/// An eigensolver failure.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the eigenvalue solver did not converge at {speed_rad_s} rad/s")]
pub struct EigenError {
    /// Speed.
    pub speed_rad_s: f64,
}

/// Eigenpairs (lambda, q) of M q'' + D q' + K q = 0 with Im lambda >= 0. `q` is the
/// displacement part of the state eigenvector.
///
/// When M is positive definite the standard eigenproblem is solved by faer's real Schur form,
/// on a scaled state so that its matrix is balanced: each DOF is scaled by 1 / sqrt(M_ii)
/// (q = S q~, M~ = S M S, ...), and the velocities by a frequency c (the square root of the
/// largest row sum of M~^-1 K~): A = [[0, c I], [-M~^-1 K~ / c, -M~^-1 D~]], whose norm is
/// then about the highest frequency instead of its square, so the low modes keep their
/// accuracy on fine meshes. Otherwise (a massless DOF) the generalised problem A z = lambda B z,
/// B = diag(I, M), is solved by QZ and its infinite eigenvalues are dropped.
pub fn eigenpairs(
    m: &Mat<f64>,
    d: &Mat<f64>,
    k: &Mat<f64>,
) -> Result<Vec<(c64, Vec<c64>)>, EigenFailure> {
    let n = m.nrows();
    match balanced_state_matrix(m, d, k) {
        Some((a, scale)) => {
            let evd = a.eigen().map_err(|_| EigenFailure)?;
            let (s, u) = (evd.S(), evd.U());
            Ok((0..2 * n)
                .filter(|&j| upper_finite(s[j]))
                .map(|j| (s[j], (0..n).map(|i| u[(i, j)] * scale[i]).collect()))
                .collect())
        }
        None => generalised_eigenpairs(m, d, k),
    }
}

/// The eigenvalues of M q'' + D q' + K q = 0 with Im lambda >= 0, as [`eigenpairs`] gives
/// them, without the eigenvectors (the Schur form only: about a third of the work when M is
/// definite).
pub fn eigenvalues(m: &Mat<f64>, d: &Mat<f64>, k: &Mat<f64>) -> Result<Vec<c64>, EigenFailure> {
    match balanced_state_matrix(m, d, k) {
        Some((a, _)) => Ok(a
            .eigenvalues()
            .map_err(|_| EigenFailure)?
            .into_iter()
            .filter(|&l| upper_finite(l))
            .collect()),
        None => Ok(generalised_eigenpairs(m, d, k)?
            .into_iter()
            .map(|p| p.0)
            .collect()),
    }
}

fn upper_finite(l: c64) -> bool {
    l.im >= 0.0 && l.re.is_finite() && l.im.is_finite()
}

/// The balanced first-order matrix of [`eigenpairs`] and the DOFs' scale 1 / sqrt(M_ii), or
/// `None` when M is not positive definite.
fn balanced_state_matrix(m: &Mat<f64>, d: &Mat<f64>, k: &Mat<f64>) -> Option<(Mat<f64>, Vec<f64>)> {
    use faer::linalg::solvers::Solve;
    let n = m.nrows();
    let scale: Vec<f64> = (0..n)
        .map(|i| 1.0 / m[(i, i)].max(f64::MIN_POSITIVE).sqrt())
        .collect();
    let scaled = |x: &Mat<f64>| Mat::from_fn(n, n, |i, j| scale[i] * x[(i, j)] * scale[j]);
    let llt = scaled(m).llt(faer::Side::Lower).ok()?;
    let (mk, md) = (llt.solve(scaled(k)), llt.solve(scaled(d)));
    let row_sum = (0..n)
        .map(|i| (0..n).map(|j| mk[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let c = if row_sum > 0.0 { row_sum.sqrt() } else { 1.0 };
    let mut a = Mat::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = c;
        for j in 0..n {
            a[(n + i, j)] = -mk[(i, j)] / c;
            a[(n + i, n + j)] = -md[(i, j)];
        }
    }
    Some((a, scale))
}

/// [`eigenpairs`] by QZ on A z = lambda B z, B = diag(I, M), its infinite eigenvalues dropped.
fn generalised_eigenpairs(
    m: &Mat<f64>,
    d: &Mat<f64>,
    k: &Mat<f64>,
) -> Result<Vec<(c64, Vec<c64>)>, EigenFailure> {
    let n = m.nrows();
    let mut a = Mat::<f64>::zeros(2 * n, 2 * n);
    let mut b = Mat::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        b[(i, i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = -k[(i, j)];
            a[(n + i, n + j)] = -d[(i, j)];
            b[(n + i, n + j)] = m[(i, j)];
        }
    }
    let gevd = faer::linalg::solvers::GeneralizedEigen::new_from_real(a.as_ref(), b.as_ref())
        .map_err(|_| EigenFailure)?;
    let (sa, sb, u) = (gevd.S_a(), gevd.S_b(), gevd.U());
    let beta_max = (0..2 * n).map(|j| sb[j].norm()).fold(0.0, f64::max);
    let mut out = Vec::new();
    for j in 0..2 * n {
        if sb[j].norm() <= 1e-12 * beta_max {
            continue;
        }
        let lambda = sa[j] / sb[j];
        if !upper_finite(lambda) {
            continue;
        }
        out.push((lambda, (0..n).map(|i| u[(i, j)]).collect()));
    }
    Ok(out)
}

/// The eigenvalue iteration did not converge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("the eigenvalue iteration did not converge")]
pub struct EigenFailure;

/// The damped modes of `rotor` at speed `omega_rad_s`.
pub fn modes(rotor: &FeRotor, omega_rad_s: f64) -> Result<ModalResults, EigenError> {
    let mut d = rotor.damping(omega_rad_s);
    let g = rotor.gyroscopic();
    for i in 0..d.nrows() {
        for j in 0..d.ncols() {
            d[(i, j)] += omega_rad_s * g[(i, j)];
        }
    }
    let k = rotor.stiffness(omega_rad_s);
    let pairs = eigenpairs(rotor.mass(), &d, &k).map_err(|_| EigenError {
        speed_rad_s: omega_rad_s,
    })?;
    let (mut modes, mut rigid_body_modes) = (Vec::new(), Vec::new());
    let highest = pairs.iter().map(|p| p.0.norm()).fold(0.0, f64::max);
    let rigid = RIGID_BODY_RAD_S.max(RIGID_BODY_RELATIVE * highest);
    for (lambda, q) in pairs {
        let mode = describe(rotor, lambda, q);
        if mode.natural_frequency_rad_s < rigid {
            rigid_body_modes.push(mode);
        } else {
            modes.push(mode);
        }
    }
    let key = |m: &Mode| (m.natural_frequency_rad_s, m.damped_frequency_rad_s);
    modes.sort_by(|a, b| {
        key(a)
            .partial_cmp(&key(b))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok(ModalResults {
        speed_rad_s: omega_rad_s,
        modes,
        rigid_body_modes,
    })
}

/// Natural frequency |lambda|, damping ratio, log decrement and kind of the mode (lambda, q).
pub(crate) struct ModalProperties {
    pub(crate) natural_frequency_rad_s: f64,
    pub(crate) damping_ratio: f64,
    pub(crate) log_decrement: Option<f64>,
    pub(crate) kind: ModeKind,
}

/// The properties of mode (lambda, q) of a rotor with mass matrix `m`; the kind from the
/// kinetic-energy split q^H M q (lateral and torsional DOFs never share an entry of M).
pub(crate) fn modal_properties(
    m: &Mat<f64>,
    is_torsional: impl Fn(usize) -> bool,
    lambda: c64,
    q: &[c64],
) -> ModalProperties {
    let wn = lambda.norm();
    let zeta = if wn > 0.0 { -lambda.re / wn } else { 0.0 };
    let log_decrement = (zeta.abs() < 1.0 && lambda.im > 0.0)
        .then(|| 2.0 * std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt());
    let (mut lateral, mut torsional) = (0.0, 0.0);
    for i in 0..q.len() {
        let mut mq = c64::new(0.0, 0.0);
        for j in 0..q.len() {
            mq += q[j] * m[(i, j)];
        }
        let e = (q[i].conj() * mq).re;
        if is_torsional(i) {
            torsional += e;
        } else {
            lateral += e;
        }
    }
    ModalProperties {
        natural_frequency_rad_s: wn,
        damping_ratio: zeta,
        log_decrement,
        kind: if torsional > lateral {
            ModeKind::Torsional
        } else {
            ModeKind::Lateral
        },
    }
}

fn describe(rotor: &FeRotor, lambda: c64, mut q: Vec<c64>) -> Mode {
    let ModalProperties {
        natural_frequency_rad_s: wn,
        damping_ratio: zeta,
        log_decrement,
        kind,
    } = modal_properties(rotor.mass(), |i| rotor.is_torsional(i), lambda, &q);
    normalise(rotor, &mut q, kind);
    let nodes = rotor.nodes();
    let amp = |c: c64| [c.re, c.im];
    let shape: Vec<NodeShape> = (0..nodes)
        .map(|n| NodeShape {
            node: n,
            position_m: rotor.node_positions_m()[n],
            x: amp(q[dof::index(n, dof::X)]),
            y: amp(q[dof::index(n, dof::Y)]),
            alpha: amp(q[dof::index(n, dof::ALPHA)]),
            beta: amp(q[dof::index(n, dof::BETA)]),
            torsion: amp(q[dof::index(n, dof::TORSION)]),
        })
        .collect();
    let whirl = match kind {
        ModeKind::Torsional => Whirl::None,
        ModeKind::Lateral => {
            let stations: Vec<(usize, usize)> = (0..nodes)
                .map(|n| (dof::index(n, dof::X), dof::index(n, dof::Y)))
                .collect();
            whirl_of(&q, &stations)
        }
    };
    Mode {
        eigenvalue: amp(lambda),
        natural_frequency_rad_s: wn,
        damped_frequency_rad_s: lambda.im,
        damping_ratio: zeta,
        log_decrement,
        whirl,
        kind,
        shape,
        motor: rotor.motor_dof().map(|i| amp(q[i])),
    }
}

/// Scales `q` so that its largest translation (lateral mode) or rotation (torsional mode) is 1.
fn normalise(rotor: &FeRotor, q: &mut [c64], kind: ModeKind) {
    let relevant = |i: usize| match kind {
        ModeKind::Torsional => rotor.is_torsional(i),
        ModeKind::Lateral => {
            matches!(i % dof::DOFS_PER_NODE, dof::X | dof::Y) && !rotor.is_torsional(i)
        }
    };
    let pivot = (0..q.len())
        .filter(|&i| relevant(i))
        .max_by(|&a, &b| q[a].norm().total_cmp(&q[b].norm()));
    if let Some(p) = pivot {
        let s = q[p];
        if s.norm() > 0.0 {
            for v in q.iter_mut() {
                *v /= s;
            }
        }
    }
}

/// Whirl of a lateral mode: at each node whose orbit is not negligible, the orbit
/// x = Re(a e^{i w t}), y = Re(b e^{i w t}) turns from x towards y (forward) when
/// Im(conj(a) b) < 0; orbits that are straight lines (|Im| tiny against |a|^2 + |b|^2) do not
/// count. The same rule as ROSS's `Orbit` (phase of y minus phase of x in (0, pi): backward).
/// `stations` are the (x, y) DOF index pairs of the orbits to judge.
pub(crate) fn whirl_of(q: &[c64], stations: &[(usize, usize)]) -> Whirl {
    let orbits: Vec<(f64, f64)> = stations
        .iter()
        .map(|&(ix, iy)| {
            let (a, b) = (q[ix], q[iy]);
            ((a.conj() * b).im, a.norm_sqr() + b.norm_sqr())
        })
        .collect();
    let biggest = orbits.iter().map(|o| o.1).fold(0.0, f64::max);
    let (mut forward, mut backward) = (false, false);
    for (s, size) in orbits {
        if size <= 1e-8 * biggest || s.abs() <= 1e-6 * size {
            continue;
        }
        if s < 0.0 {
            forward = true;
        } else {
            backward = true;
        }
    }
    match (forward, backward) {
        (true, false) => Whirl::Forward,
        (false, true) => Whirl::Backward,
        (true, true) => Whirl::Mixed,
        (false, false) => Whirl::None,
    }
}
