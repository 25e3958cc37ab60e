"""An independent model of the paper, for checking rotorsim.

Derived from the paper's energies, eq (8) (kinetic) and eq (9) (strain), and its generalised
forces, with the conventions of rotorsim's docs/conventions.md (damping from the modal ratios,
inverse-dynamics ramp torque, Tam cross-coupling with the skew-symmetric erratum). Lagrange's
equations d/dt(dT/dq') - dT/dq + dV/dq = F_nc give M(q) q'' = F_nc - dV/dq - (dM/dt q' - dT/dq),
and here the velocity-dependent inertial terms are formed from the partial derivatives of the
mass matrix (a Christoffel-symbol form, derivatives taken by hand), not from the paper's printed Q vector, so the check is
independent of eq (18)-(21) as printed.

Usage: python paper_model.py OUT_DIR   (OUT_DIR holds rotorsim's runs of fig5, fig8, fig10)
Writes OUT_DIR/python_comparison.json and prints one line per case.
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

# Table 1 and the conventions.
M_DISK, J_D, J_M = 16.47, 0.1861, 0.36
M_U, E = 1e-4, np.array([0.15, 0.0])
K_LAT, ZETA_L = 5e5, 0.0175
K_T, ZETA_T = 25e3, 1.23e-3
OMEGA_MAX, T_RAMP = 10_000 * np.pi / 30, 20.0
LAMBDA, M_F = 0.125, 4.6


def mass_matrix(q, lateral_only):
    """M(q) from eq (8): T = 1/2 q'^T M q' with q = (theta, psi, X, Y)."""
    th, ps = q[0], q[1]
    ex, ey = E
    e2 = ex * ex + ey * ey
    s, c = np.sin(th), np.cos(th)
    # Coefficients of the cross terms X' theta', Y' theta', X' psi', Y' psi' in eq (8).
    a_xt = -M_U * ((ex - ps * ey) * s + (ex * ps + ey) * c)
    a_yt = M_U * ((ex - ps * ey) * c - (ex * ps + ey) * s)
    a_xp = -M_U * (ex * s + ey * c)
    a_yp = M_U * (ex * c - ey * s)
    m = np.zeros((4, 4))
    m[0, 0] = J_M + J_D + M_U * e2 * (1 + ps * ps)
    m[1, 1] = J_D + M_U * e2
    m[0, 1] = m[1, 0] = J_D + M_U * e2
    m[2, 2] = m[3, 3] = M_DISK + M_U
    m[0, 2] = m[2, 0] = a_xt
    m[0, 3] = m[3, 0] = a_yt
    m[1, 2] = m[2, 1] = a_xp
    m[1, 3] = m[3, 1] = a_yp
    if lateral_only:
        m[1, :] = 0.0
        m[:, 1] = 0.0
        m[1, 1] = 1.0
    return m


def dmass(q, lateral_only):
    """dM/dq_k for k = theta, psi (M depends on no other coordinate), differentiated by hand
    from the entries above."""
    th, ps = q[0], q[1]
    ex, ey = E
    s, c = np.sin(th), np.cos(th)
    out = np.zeros((4, 4, 4))
    d = out[0]  # d/dtheta
    d[0, 2] = d[2, 0] = -M_U * ((ex - ps * ey) * c - (ex * ps + ey) * s)
    d[0, 3] = d[3, 0] = -M_U * ((ex - ps * ey) * s + (ex * ps + ey) * c)
    d[1, 2] = d[2, 1] = -M_U * (ex * c - ey * s)
    d[1, 3] = d[3, 1] = -M_U * (ex * s + ey * c)
    d = out[1]  # d/dpsi
    d[0, 0] = 2 * M_U * (E @ E) * ps
    d[0, 2] = d[2, 0] = -M_U * (ex * c - ey * s)
    d[0, 3] = d[3, 0] = -M_U * (ex * s + ey * c)
    if lateral_only:
        out[:, 1, :] = 0.0
        out[:, :, 1] = 0.0
        out[1] = 0.0
    return out


def make_rhs(lateral_only, cross_coupled, stator=None):
    """Right-hand side f(t, y, closed) of the first-order system y = (q, q').

    `stator` = (clearance, contact stiffness, friction coefficient, disk radius) adds the rub
    forces of eq (24) while `closed` is true (the caller switches it at located events)."""
    m_lat = M_DISK + M_U
    c_lat = 2 * ZETA_L * np.sqrt(K_LAT * m_lat)
    j_dp = J_D + M_U * E @ E
    j_red = J_M * j_dp / (J_M + j_dp)
    c_tor = 2 * ZETA_T * np.sqrt(K_T * j_red)
    j_rb = J_M + J_D + M_U * E @ E
    torque = j_rb * OMEGA_MAX / T_RAMP

    def rhs(t, y, closed=False):
        q, qd = y[:4], y[4:]
        m = mass_matrix(q, lateral_only)
        dm = dmass(q, lateral_only)
        # Lagrange: sum_j M_ij q''_j = F_i - dV/dq_i - sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) q'_j q'_k
        gyro = np.einsum("kij,j,k->i", dm, qd, qd) - 0.5 * np.einsum("ijk,j,k->i", dm, qd, qd)
        w = qd[0]
        k_xy = c_lat * LAMBDA * w if cross_coupled else 0.0
        c_xy = 2 * M_F * LAMBDA * w if cross_coupled else 0.0
        f = np.array([
            torque if t < T_RAMP else 0.0,
            -c_tor * qd[1] - K_T * q[1],
            -c_lat * qd[2] - c_xy * qd[3] - K_LAT * q[2] - k_xy * q[3],
            +c_xy * qd[2] - c_lat * qd[3] + k_xy * q[2] - K_LAT * q[3],
        ])
        if stator is not None and closed:
            clearance, k_s, mu, r_d = stator
            r = np.hypot(q[2], q[3])
            normal = k_s * (r - clearance)
            f[2] += normal / r * (-q[2] + mu * q[3])
            f[3] += normal / r * (-mu * q[2] - q[3])
            # Friction torque on the disk (angle theta + psi): both rotational rows.
            f[0] += -r_d * mu * normal
            f[1] += -r_d * mu * normal
        if lateral_only:
            f[1] = 0.0
            gyro[1] = 0.0
        qdd = np.linalg.solve(m, f - gyro)
        if lateral_only:
            qdd[1] = 0.0
        return np.concatenate([qd, qdd])

    return rhs


CASES = {
    "fig5-lateral": dict(lateral_only=True, cross_coupled=False),
    "fig8-torsion-stiff": dict(lateral_only=False, cross_coupled=False),
    "fig10-cross-coupled": dict(lateral_only=False, cross_coupled=True),
}


def main():
    out = Path(sys.argv[1])
    results = {}
    for name, opts in CASES.items():
        data = np.genfromtxt(out / name / "timeseries.csv", delimiter=",", names=True)
        t_grid = data["t_s"]
        start = time.perf_counter()
        sol = solve_ivp(make_rhs(**opts), (0.0, T_RAMP), np.zeros(8), method="DOP853",
                        rtol=1e-10, atol=1e-16, t_eval=t_grid)
        wall = time.perf_counter() - start
        r_py = np.hypot(sol.y[2], sol.y[3])
        r_rs = data["r_m"]
        n = min(len(r_py), len(r_rs))
        diff = float(np.max(np.abs(r_py[:n] - r_rs[:n])))
        r_max = float(np.max(r_rs))
        results[name] = dict(max_abs_diff_m=diff, r_max_m=r_max, relative=diff / r_max,
                             python_r_max_m=float(np.max(r_py)), python_wall_s=wall,
                             python_rhs_calls=int(sol.nfev), status=int(sol.status))
        print(f"{name}: max |R_python - R_rotorsim| = {diff:.3e} m = {diff / r_max:.2e} of R_max "
              f"({r_max:.6e} m); scipy {wall:.1f} s, {sol.nfev} rhs calls")
    (out / "python_comparison.json").write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
