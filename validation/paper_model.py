"""An independent model of the paper, for checking rotorsim.

Derived from the paper's energies, eq (8) (kinetic) and eq (9) (strain), and its generalised
forces, with the conventions of rotorsim's docs/conventions.md (damping from the modal ratios,
inverse-dynamics ramp torque, Tam cross-coupling with the skew-symmetric erratum). Lagrange's
equations d/dt(dT/dq') - dT/dq + dV/dq = F_nc give M(q) q'' = F_nc - dV/dq - (dM/dt q' - dT/dq),
and here the velocity-dependent inertial terms are formed from the partial derivatives of the
mass matrix (a Christoffel-symbol form, derivatives taken by hand), not from the paper's printed Q vector, so the check is
independent of eq (18)-(21) as printed.

The rub cases add eq (24) while R >= clearance (normal force k_s (R - clearance), friction
mu F_N against forward sliding, friction torque -R_D mu F_N in the theta and psi rows). Every
contact onset and release is a terminal event of solve_ivp: the integration stops at the
located root and restarts with the switched force law, so no step straddles a contact change.

Usage: python paper_model.py OUT_DIR [CASE ...]   (OUT_DIR/CASE holds rotorsim's run of CASE;
all six cases of CASES by default). Writes OUT_DIR/python_comparison.json,
{"rows": [{"check", "against", "tolerance", "measured"}, ...], "details": {case: {...}}},
and prints one line per case. A measurement that cannot be made is null (a failed row); if
solve_ivp fails or stops short of the requested end, the script exits non-zero.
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

    def rhs(t, y, closed=False, ramp=None):
        """`ramp`: whether the ramp torque acts; by default on the closed interval [0, T] (the
        integrator must restart at T, where the torque jumps to 0, rather than step across it)."""
        q, qd = y[:4], y[4:]
        m = mass_matrix(q, lateral_only)
        dm = dmass(q, lateral_only)
        # Lagrange: sum_j M_ij q''_j = F_i - dV/dq_i - sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) q'_j q'_k
        gyro = np.einsum("kij,j,k->i", dm, qd, qd) - 0.5 * np.einsum("ijk,j,k->i", dm, qd, qd)
        w = qd[0]
        k_xy = c_lat * LAMBDA * w if cross_coupled else 0.0
        c_xy = 2 * M_F * LAMBDA * w if cross_coupled else 0.0
        f = np.array([
            torque if (t <= T_RAMP if ramp is None else ramp) else 0.0,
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


# The stator of the rub cases (Table 1 and CONVENTIONS.md): contact stiffness, friction
# coefficient, disk radius.
K_S, MU_FRICTION, R_DISK = 5e8, 0.2, 0.15
# Absolute-tolerance scale per component of y = (theta, psi, X, Y, theta', psi', X', Y'):
# atol = rtol * scale, so the error control is relative down to these magnitudes.
ATOL_SCALE = np.array([1.0, 1e-6, 1e-6, 1e-6, 1.0, 1e-4, 1e-4, 1e-4])
# Contacts compared on the rub cases: the stretch before the sequence becomes sensitive.
N_CONTACTS = 10


class IntegrationError(RuntimeError):
    """solve_ivp did not reach the requested end: never hand back a truncated solution."""


def integrate(rhs, clearance, t_end, rtol, max_releases=None):
    """Integrates from rest to t_end (or to the `max_releases`-th contact release).

    The end of the speed ramp (t = T, where the torque jumps to 0) is a restart. With a stator,
    every contact onset (R - clearance rising through 0 while open) and release (falling
    through 0 while closed) is a terminal event of solve_ivp, located by its root finder on the
    step's dense output; the integration restarts there with the switched force law, so no
    step straddles a contact change. Returns (segments, onsets, releases, t_reached,
    rhs_calls), segments being (t0, t1, dense output) pieces that cover [0, t_reached]. Raises
    IntegrationError if solve_ivp fails or stops short."""
    atol = rtol * ATOL_SCALE
    t0, y0, closed = 0.0, np.zeros(8), False
    segments, onsets, releases, nfev = [], [], [], 0
    phases = [(T_RAMP, True), (t_end, False)] if T_RAMP < t_end else [(t_end, True)]
    for t_phase, ramp in phases:
        while t0 < t_phase:
            events = None
            if clearance is not None:
                def contact(t, y):
                    return np.hypot(y[2], y[3]) - clearance
                contact.terminal = True
                # Only the crossing that switches the current law: a root found a hair before
                # or after the true crossing cannot then be reported again at the restart.
                contact.direction = -1.0 if closed else 1.0
                events = [contact]
            sol = solve_ivp(lambda t, y, c=closed, d=ramp: rhs(t, y, c, d), (t0, t_phase), y0,
                            method="DOP853", rtol=rtol, atol=atol, events=events,
                            dense_output=True)
            nfev += sol.nfev
            if sol.status < 0 or not sol.success:
                raise IntegrationError(f"solve_ivp failed at t = {sol.t[-1]:.9g} s "
                                       f"(status {sol.status}): {sol.message}")
            t1 = float(sol.t[-1])
            if not np.all(np.isfinite(sol.y[:, -1])):
                raise IntegrationError(f"the solution became non-finite near t = {t1:.9g} s")
            segments.append((t0, t1, sol.sol))
            y0 = sol.y[:, -1].copy()
            if sol.status == 0:
                if t1 != t_phase:
                    raise IntegrationError(f"solve_ivp stopped at t = {t1!r} s, "
                                           f"not at {t_phase!r} s")
                t0 = t1
                continue
            # status 1: the contact event, terminal.
            if len(sol.t_events[0]) != 1 or sol.t_events[0][0] != t1:
                raise IntegrationError(f"solve_ivp stopped at t = {t1!r} s without a located "
                                       "event")
            (onsets if not closed else releases).append(t1)
            closed = not closed
            t0, y0 = t1, sol.y_events[0][0].copy()
            if max_releases is not None and len(releases) >= max_releases:
                return segments, onsets, releases, t1, nfev
    if t0 != t_end:
        raise IntegrationError(f"the integration ended at t = {t0!r} s, not at {t_end!r} s")
    return segments, onsets, releases, t0, nfev


def sample(segments, t_grid):
    """The state on t_grid from the dense outputs; every grid time must be covered."""
    out = np.full((8, len(t_grid)), np.nan)
    for t0, t1, dense in segments:
        sel = (t_grid >= t0) & (t_grid <= t1)
        if np.any(sel):
            out[:, sel] = dense(t_grid[sel])
    if not np.all(np.isfinite(out)):
        missing = t_grid[~np.all(np.isfinite(out), axis=0)]
        raise IntegrationError(f"{len(missing)} grid times not covered by the solution, "
                               f"first {missing[0]!r} s")
    return out


def read_contacts(path):
    """(start_s, end_s) of every contact in rotorsim's contacts.csv."""
    lines = path.read_text().splitlines()[1:]
    return [(float(f[0]), float(f[1])) for f in (line.split(",") for line in lines if line)]


AGAINST = "independent Python model (Lagrange's equations of eq (8)-(9), scipy DOP853)"
RUB_AGAINST = AGAINST[:-1] + ", contact changes as terminal events)"

# name: model options, clearance (None: no stator), rtol of both codes.
CASES = {
    "fig5-lateral": (dict(lateral_only=True, cross_coupled=False), None, 1e-10),
    "fig8-torsion-stiff": (dict(lateral_only=False, cross_coupled=False), None, 1e-10),
    "fig10-cross-coupled": (dict(lateral_only=False, cross_coupled=True), None, 1e-10),
    "fig6-lateral-rub": (dict(lateral_only=True, cross_coupled=False), 2.65e-5, 1e-12),
    "fig9-torsion-stiff-rub": (dict(lateral_only=False, cross_coupled=False), 1.7e-5, 1e-12),
    "fig11-cross-coupled-rub": (dict(lateral_only=False, cross_coupled=True), 1.7e-5, 1e-12),
}
# Tolerances of the rows.
TOL_R_OVER_RMAX = 1e-6       # no-rub cases: max |R difference| / R_max
TOL_FIRST_CONTACT = 1e-7     # relative difference of the first contact time
TOL_CONTACT_TIMES_S = 1e-6   # onsets and releases of the first N_CONTACTS contacts
TOL_R_OVER_CLEARANCE = 1e-6  # R difference up to the N_CONTACTS-th release / clearance


def finite_or_none(x):
    """JSON has no NaN: a measurement that could not be made is null (a failed row)."""
    return float(x) if x is not None and np.isfinite(x) else None


def compare_no_rub(name, opts, rtol, data):
    t_grid = data["t_s"]
    start = time.perf_counter()
    segments, _, _, _, nfev = integrate(make_rhs(**opts), None, float(t_grid[-1]), rtol)
    wall = time.perf_counter() - start
    y = sample(segments, t_grid)
    r_py, r_rs = np.hypot(y[2], y[3]), data["r_m"]
    diff = float(np.max(np.abs(r_py - r_rs)))
    r_max = float(np.max(r_rs))
    print(f"{name}: max |R_python - R_rotorsim| = {diff:.3e} m = {diff / r_max:.2e} of R_max "
          f"({r_max:.6e} m); scipy {wall:.1f} s, {nfev} rhs calls")
    rows = [dict(check=f"{name}: max |R(t)| difference on the 1 ms grid / R_max, both rtol {rtol:g}",
                 against=AGAINST, tolerance=TOL_R_OVER_RMAX, measured=finite_or_none(diff / r_max))]
    detail = dict(max_abs_diff_m=diff, r_max_m=r_max, python_r_max_m=float(np.max(r_py)),
                  python_wall_s=wall, python_rhs_calls=nfev)
    return rows, detail


def compare_rub(name, opts, clearance, rtol, data, run_dir):
    t_grid = data["t_s"]
    rs_contacts = read_contacts(run_dir / "contacts.csv")
    summary = json.loads((run_dir / "summary.json").read_text())
    rs_first = summary["first_contact_time_s"]
    stator = (clearance, K_S, MU_FRICTION, R_DISK)
    start = time.perf_counter()
    # Independently of rotorsim's answer: to the N-th release, or the whole run.
    segments, onsets, releases, t_reached, nfev = integrate(
        make_rhs(**opts, stator=stator), clearance, float(t_grid[-1]), rtol,
        max_releases=N_CONTACTS)
    wall = time.perf_counter() - start
    py_contacts = list(zip(onsets, releases))
    n_rs = min(len(rs_contacts), N_CONTACTS)
    n_py = len(py_contacts)
    rows = []
    # First contact time.
    py_first = onsets[0] if onsets else None
    if rs_first is None and py_first is None:
        first_check = f"{name}: first contact time (neither code finds a contact in the run)"
        first_rel = 0.0
    else:
        first_check = f"{name}: first contact time, relative difference, both rtol {rtol:g}"
        first_rel = (abs(py_first - rs_first) / rs_first
                     if rs_first is not None and py_first is not None else None)
    rows.append(dict(check=first_check, against=RUB_AGAINST, tolerance=TOL_FIRST_CONTACT,
                     measured=finite_or_none(first_rel)))
    # Onsets and releases of the first N contacts (the count must match too).
    if n_rs != n_py:
        times_diff = None
    elif n_rs == 0:
        times_diff = 0.0
    else:
        times_diff = max(max(abs(a[0] - b[0]), abs(a[1] - b[1]))
                         for a, b in zip(rs_contacts[:n_rs], py_contacts))
    rows.append(dict(check=f"{name}: max onset/release time difference over the first "
                           f"{N_CONTACTS} contacts (s; rotorsim {n_rs}, Python {n_py})",
                     against=RUB_AGAINST, tolerance=TOL_CONTACT_TIMES_S,
                     measured=finite_or_none(times_diff)))
    # R(t) on the 1 ms grid up to the N-th release (the whole run when there are fewer).
    t_window = min(rs_contacts[n_rs - 1][1] if n_rs == N_CONTACTS else float(t_grid[-1]),
                   t_reached)
    sel = t_grid <= t_window
    y = sample(segments, t_grid[sel])
    r_diff = float(np.max(np.abs(np.hypot(y[2], y[3]) - data["r_m"][sel])))
    window = (f"up to the {N_CONTACTS}th release ({t_window:.4f} s)" if n_rs == N_CONTACTS
              else f"over the run ({t_window:g} s)")
    rows.append(dict(check=f"{name}: max |R(t)| difference on the 1 ms grid {window} / clearance",
                     against=RUB_AGAINST, tolerance=TOL_R_OVER_CLEARANCE,
                     measured=finite_or_none(r_diff / clearance)))
    print(f"{name}: first contact rotorsim {rs_first} s, Python {py_first} s "
          f"(rel {first_rel if first_rel is None else f'{first_rel:.2e}'}); "
          f"contacts {n_rs}/{n_py}, max onset/release diff "
          f"{times_diff if times_diff is None else f'{times_diff:.2e}'} s; "
          f"max |dR| {r_diff:.3e} m = {r_diff / clearance:.2e} of the clearance; "
          f"scipy {wall:.1f} s, {nfev} rhs calls")
    detail = dict(rotorsim_first_contact_s=rs_first, python_first_contact_s=py_first,
                  rotorsim_contacts=rs_contacts[:n_rs], python_contacts=py_contacts,
                  max_abs_r_diff_m=r_diff, window_end_s=t_window, python_wall_s=wall,
                  python_rhs_calls=nfev)
    return rows, detail


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: paper_model.py OUT_DIR [CASE ...]")
    out = Path(sys.argv[1])
    names = sys.argv[2:] or list(CASES)
    rows, details = [], {}
    for name in names:
        opts, clearance, rtol = CASES[name]
        run_dir = out / name
        data = np.genfromtxt(run_dir / "timeseries.csv", delimiter=",", names=True)
        try:
            if clearance is None:
                case_rows, detail = compare_no_rub(name, opts, rtol, data)
            else:
                case_rows, detail = compare_rub(name, opts, clearance, rtol, data, run_dir)
        except IntegrationError as e:
            sys.exit(f"paper_model.py: {name}: {e}")
        rows += case_rows
        details[name] = detail
    (out / "python_comparison.json").write_text(
        json.dumps(dict(rows=rows, details=details), indent=2, allow_nan=False))


if __name__ == "__main__":
    main()
