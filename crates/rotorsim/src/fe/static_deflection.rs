//! Static deflection under gravity (along -y) and the bearing reactions.

use super::dof;
use super::rotor::FeRotor;
use faer::linalg::solvers::Solve;
use faer::Mat;
use serde::Serialize;

/// Standard gravity (m/s^2).
pub const GRAVITY_M_S2: f64 = 9.80665;

/// The force one bearing (or force element) exerts on the shaft.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BearingReaction {
    /// Index of the bearing in the description; the force elements follow the bearings.
    pub bearing: usize,
    /// Its node.
    pub node: usize,
    /// Force along x (N).
    pub fx_n: f64,
    /// Force along y (N); positive holds the rotor up.
    pub fy_n: f64,
}

/// Static results.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StaticResults {
    /// Node positions (m).
    pub position_m: Vec<f64>,
    /// x deflection at each node (m).
    pub x_m: Vec<f64>,
    /// y deflection at each node (m).
    pub y_m: Vec<f64>,
    /// Bearing reactions.
    pub reactions: Vec<BearingReaction>,
    /// Total weight of the rotor (N), which the reactions balance.
    pub weight_n: f64,
}

/// A rotor that cannot carry its weight.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the rotor is not supported laterally (its stiffness matrix is singular): add bearings")]
pub struct StaticError;

/// Deflection of the lateral DOFs under the consistent gravity load f = -g M e_y, with the
/// bearing coefficients at rest.
pub fn static_deflection(rotor: &FeRotor) -> Result<StaticResults, StaticError> {
    let lat: Vec<usize> = (0..rotor.dofs())
        .filter(|&i| !rotor.is_torsional(i))
        .collect();
    let n = lat.len();
    let (m, k) = (rotor.mass(), rotor.stiffness(0.0));
    let mut kr = Mat::<f64>::zeros(n, n);
    let mut f = Mat::<f64>::zeros(n, 1);
    let mut weight = 0.0;
    for (a, &i) in lat.iter().enumerate() {
        for (b, &j) in lat.iter().enumerate() {
            kr[(a, b)] = k[(i, j)];
            if j % dof::DOFS_PER_NODE == dof::Y {
                f[(a, 0)] -= GRAVITY_M_S2 * m[(i, j)];
                if i % dof::DOFS_PER_NODE == dof::Y {
                    weight += GRAVITY_M_S2 * m[(i, j)];
                }
            }
        }
    }
    let lu = kr.partial_piv_lu();
    let q = lu.solve(&f);
    // A singular K gives non-finite or residual-violating solutions.
    let mut residual: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for a in 0..n {
        let mut r = -f[(a, 0)];
        for b in 0..n {
            r += kr[(a, b)] * q[(b, 0)];
        }
        residual = residual.max(r.abs());
        scale = scale.max(f[(a, 0)].abs());
    }
    if !q.col(0).iter().all(|v| v.is_finite()) || residual > 1e-6 * scale.max(f64::MIN_POSITIVE) {
        return Err(StaticError);
    }
    let mut full = vec![0.0; rotor.dofs()];
    for (a, &i) in lat.iter().enumerate() {
        full[i] = q[(a, 0)];
    }
    let nodes = rotor.nodes();
    let reactions = rotor
        .description()
        .force_elements()
        .enumerate()
        .map(|(i, b)| {
            let kb = b.coefficients(0.0).stiffness();
            let (x, y) = (
                full[dof::index(b.node(), dof::X)],
                full[dof::index(b.node(), dof::Y)],
            );
            BearingReaction {
                bearing: i,
                node: b.node(),
                fx_n: -(kb[0][0] * x + kb[0][1] * y),
                fy_n: -(kb[1][0] * x + kb[1][1] * y),
            }
        })
        .collect();
    Ok(StaticResults {
        position_m: rotor.node_positions_m().to_vec(),
        x_m: (0..nodes).map(|n| full[dof::index(n, dof::X)]).collect(),
        y_m: (0..nodes).map(|n| full[dof::index(n, dof::Y)]).collect(),
        reactions,
        weight_n: weight,
    })
}
