"""ROSS 2.3 reference numbers for rotorsim's finite-element rotors (issue 12).

Reads each case file of this folder (model = "finite-element") with tomllib, builds the same
rotor in ROSS (ShaftElement with ROSS's defaults: shear_effects, rotary_inertia and gyroscopic on,
Cowper's shear coefficient; DiskElement by inertias or DiskElement.from_geometry; BearingElement
with the given scalar coefficients), runs Rotor.run_modal at 0 rpm and at 10 000 rpm, and writes
ross_reference.json (modes, masses, a closed-form sanity check, the timing of run_modal on the
50-element rotor) and ross_element.json (one shaft element's M, K, G as ROSS gives them).

Usage (from the repository root): validation/fe_rotors/run_ross.sh
    or: bench/.venv-ross/bin/python validation/fe_rotors/ross_modes.py [--repeats N]
"""
import argparse
import json
import os
import platform
import statistics
import sys
import time
import tomllib
import warnings
from pathlib import Path

# One BLAS thread unless the caller says otherwise: on the shared 2-core machine a multi-threaded
# OpenBLAS eig of the 612 x 612 state matrix ran 5 to 30 times slower under load than one thread.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import numpy as np  # noqa: E402
import scipy  # noqa: E402
import scipy.linalg as sla  # noqa: E402

warnings.filterwarnings("ignore")
import ross as rs  # noqa: E402

HERE = Path(__file__).resolve().parent
CASES = ["two_disk_isotropic", "overhung_disk", "stepped_hollow_anisotropic"]
TIMING_CASE = "fifty_elements"
SPEEDS_RPM = [0.0, 10000.0]
N_LATERAL = 12
N_TORSIONAL = 4
RPM = 2 * np.pi / 60
# ROSS 2.3: 6 DOFs per node, in this order (ShaftElement.dof_mapping, DiskElement.dof_mapping)
DOF_NAMES = ["x", "y", "z", "alpha", "beta", "theta"]
FAMILY_OF_DOF = ["lateral", "lateral", "axial", "lateral", "lateral", "torsional"]
# |lambda| below this (rad/s) is a rigid-body mode: ROSS's own run_modal drops |lambda| <= 0.1
RIGID_TOL = 1e-1


def load_case(name):
    return tomllib.loads((HERE / f"{name}.toml").read_text())


def build_rotor(case):
    materials = {
        m["name"]: rs.Material(
            name=m["name"], rho=m["density_kg_m3"], E=m["youngs_modulus_pa"], G_s=m["shear_modulus_pa"]
        )
        for m in case["material"]
    }
    shaft = []
    for sec in case["shaft"]:
        n_el = int(sec.get("elements", 1))
        for _ in range(n_el):
            shaft.append(
                rs.ShaftElement(
                    L=sec["length_m"] / n_el,
                    idl=sec.get("inner_diameter_m", 0.0),
                    odl=sec["outer_diameter_m"],
                    material=materials[sec["material"]],
                    n=len(shaft),
                    shear_effects=True,
                    rotary_inertia=True,
                    gyroscopic=True,
                )
            )
    disks = []
    for d in case.get("disk", []):
        if "mass_kg" in d:
            disks.append(
                rs.DiskElement(n=d["node"], m=d["mass_kg"], Id=d["diametral_inertia_kg_m2"], Ip=d["polar_inertia_kg_m2"])
            )
        else:
            disks.append(
                rs.DiskElement.from_geometry(
                    n=d["node"], material=materials[d["material"]], width=d["width_m"],
                    i_d=d.get("inner_diameter_m", 0.0), o_d=d["outer_diameter_m"],
                )
            )
    bearings = []
    for b in case.get("bearing", []):
        bearings.append(
            rs.BearingElement(
                n=b["node"],
                kxx=b.get("kxx_n_per_m", 0.0), kyy=b.get("kyy_n_per_m", 0.0),
                kxy=b.get("kxy_n_per_m", 0.0), kyx=b.get("kyx_n_per_m", 0.0),
                cxx=b.get("cxx_n_s_per_m", 0.0), cyy=b.get("cyy_n_s_per_m", 0.0),
                cxy=b.get("cxy_n_s_per_m", 0.0), cyx=b.get("cyx_n_s_per_m", 0.0),
            )
        )
    return rs.Rotor(shaft, disks, bearings)


def family_fractions(vec, n_nodes):
    """Share of |q|^2 of a mode's displacement vector in each DOF family."""
    p = np.abs(vec[: 6 * n_nodes]) ** 2
    per_dof = p.reshape(n_nodes, 6).sum(axis=0)
    tot = per_dof.sum()
    out = {"lateral": 0.0, "axial": 0.0, "torsional": 0.0}
    for i, fam in enumerate(FAMILY_OF_DOF):
        out[fam] += float(per_dof[i] / tot)
    return out


def modes_at(rotor, speed_rpm):
    n_nodes = len(rotor.nodes)
    speed = speed_rpm * RPM
    # sparse=False: scipy.linalg.eig of the full state matrix, so nothing is missed; num_modes
    # then only truncates the output (wn = ...[:num_modes // 2]), so ask for all of them.
    rotor.run_modal.cache_clear()
    modal = rotor.run_modal(speed=speed, num_modes=4 * rotor.ndof, sparse=False)
    whirl = modal.whirl_direction()
    lateral, torsional, axial, real = [], [], [], []
    all_wn = np.sort(modal.wn[modal.wd > 0])
    for i, lam in enumerate(modal.evalues[: len(modal.wn)]):
        if modal.wd[i] < 0:
            continue  # the conjugate of a mode listed already
        fr = family_fractions(modal.evectors[:, i], n_nodes)
        family = max(fr, key=fr.get)
        kap = np.array(modal.kappa_mode(i)) if family == "lateral" else None
        m = {
            "wn_rad_s": float(modal.wn[i]),
            "wd_rad_s": float(modal.wd[i]),
            "log_dec": float(modal.log_dec[i]),
            "damping_ratio": float(modal.damping_ratio[i]),
            "eigenvalue_re": float(lam.real),
            "eigenvalue_im": float(lam.imag),
            "family": family,
            "family_fraction": round(fr[family], 12),
            "ross_mode_type": modal.shapes[i].mode_type,
            "whirl": None if whirl[i] is None else str(whirl[i]),
        }
        if kap is not None:
            m["kappa_min"] = float(kap.min())
            m["kappa_max"] = float(kap.max())
        if modal.wd[i] == 0:
            real.append(m)  # overdamped (real eigenvalue); none expected here
        else:
            {"lateral": lateral, "torsional": torsional, "axial": axial}[family].append(m)
    for lst in (lateral, torsional, axial):
        lst.sort(key=lambda m: m["wn_rad_s"])
    # rigid-body modes: ROSS's run_modal drops |lambda| <= 0.1; take them from the same dense
    # eigenproblem unfiltered (Rotor._eigen with sparse=None does no filtering)
    ev, evec = rotor._eigen(speed, sparse=None)
    rigid = []
    for j in np.where(np.abs(ev) <= RIGID_TOL)[0]:
        fr = family_fractions(evec[:, j], n_nodes)
        family = max(fr, key=fr.get)
        rigid.append({"abs_eigenvalue_rad_s": float(abs(ev[j])), "family": family,
                      "family_fractions": {k: round(v, 6) for k, v in fr.items()}})
    rigid.sort(key=lambda m: m["abs_eigenvalue_rad_s"])
    top = max(m["wn_rad_s"] for m in lateral[:N_LATERAL] + torsional[:N_TORSIONAL])
    n_below = int(np.sum(all_wn <= top * (1 + 1e-9)))
    return n_below, {
        "speed_rpm": speed_rpm,
        "speed_rad_s": speed,
        "lateral": lateral[:N_LATERAL],
        "torsional": torsional[:N_TORSIONAL],
        "rigid_body": rigid,
        "counts": {"lateral": len(lateral), "torsional": len(torsional), "axial_filtered_out": len(axial),
                   "real_eigenvalues_nonrigid": len(real)},
    }


def sparse_check(rotor, speed_rpm, dense, n_below):
    """ROSS's default path (ARPACK, shift 1) must find the same low frequencies. n_below: how many
    modes (any family, Im lambda > 0) have wn up to the highest one listed; run_modal returns the
    first num_modes // 2 by Im lambda, so num_modes must be at least twice that."""
    rotor.run_modal.cache_clear()
    sp = rotor.run_modal(speed=speed_rpm * RPM, num_modes=2 * n_below + 8, sparse=True)
    wn_sparse = np.sort(sp.wn[sp.wd > 0])
    worst = 0.0
    for m in dense["lateral"] + dense["torsional"]:
        worst = max(worst, float(np.min(np.abs(wn_sparse - m["wn_rad_s"]) / m["wn_rad_s"])))
    return worst


def pinned_pinned_check():
    """Uniform steel shaft, 1.5 m, OD 0.05, 40 elements, pinned at both ends (x, y removed at the
    end nodes from ROSS's assembled M and K at 0 rpm): first bending frequency against
    Euler-Bernoulli (pi / L)^2 sqrt(E I / rho A), with ROSS's Euler-Bernoulli element (shear and
    rotary inertia off) and with its default Timoshenko element."""
    L, d, n_el, E, G, rho = 1.5, 0.05, 40, 2.11e11, 8.12e10, 7810.0
    mat = rs.Material(name="steel_check", rho=rho, E=E, G_s=G)
    closed = (np.pi / L) ** 2 * np.sqrt(E * (np.pi * d**4 / 64) / (rho * np.pi * d**2 / 4))
    nu = E / (2 * G) - 1
    kappa = 6 * (1 + nu) / (7 + 6 * nu)  # Cowper, solid section
    r_g2 = d**2 / 16  # radius of gyration squared, I / A
    timo_est = 1 - 0.5 * (np.pi**2 * r_g2 / L**2) * (1 + E / (kappa * G))
    out = {"closed_form_euler_bernoulli_rad_s": float(closed), "length_m": L, "diameter_m": d, "elements": n_el,
           "timoshenko_first_order_ratio": float(timo_est),
           "timoshenko_first_order_ratio_formula": "1 - (1/2) (pi r_g / L)^2 (1 + E / (kappa G)), r_g^2 = I / A"}
    for label, timo in (("euler_bernoulli_element", False), ("timoshenko_element", True)):
        sh = [rs.ShaftElement(L=L / n_el, idl=0.0, odl=d, material=mat, n=i, shear_effects=timo,
                              rotary_inertia=timo, gyroscopic=True) for i in range(n_el)]
        brg = [rs.BearingElement(n=0, kxx=0.0, cxx=0.0), rs.BearingElement(n=n_el, kxx=0.0, cxx=0.0)]
        rotor = rs.Rotor(sh, [], brg)
        M, K = rotor.M(0), rotor.K(0)
        # the x-z plane (x and beta; it is uncoupled from y-alpha at 0 rpm), pinned: x = 0 at both ends
        keep = [i for i in range(rotor.ndof) if i % 6 in (0, 4) and i not in (0, 6 * n_el)]
        w2 = sla.eigh(K[np.ix_(keep, keep)], M[np.ix_(keep, keep)], eigvals_only=True)
        w1 = float(np.sqrt(w2[0]))
        out[label] = {"first_rad_s": w1, "relative_to_closed_form": w1 / closed - 1}
    return out


def element_matrices():
    mat = rs.Material(name="steel_sample", rho=7810.0, E=2.11e11, G_s=8.12e10)
    elems = []
    for L, od, i_d in ((0.25, 0.05, 0.01), (0.25, 0.05, 0.0)):
        el = rs.ShaftElement(L=L, idl=i_d, odl=od, material=mat, shear_effects=True, rotary_inertia=True,
                             gyroscopic=True)
        elems.append({
            "length_m": L, "outer_diameter_m": od, "inner_diameter_m": i_d,
            "density_kg_m3": 7810.0, "youngs_modulus_pa": 2.11e11, "shear_modulus_pa": 8.12e10,
            "poisson_ratio": el.material.Poisson,
            "area_m2": el.A, "second_moment_m4": el.Ie,
            "shear_coefficient_kappa": el.kappa, "phi": el.phi, "mass_kg": el.m,
            "M": el.M().tolist(), "K": el.K().tolist(), "G": el.G().tolist(),
        })
    disk = rs.DiskElement(n=0, m=32.58972765, Id=0.17808928, Ip=0.32956362)
    return {
        "ross_version": rs.__version__,
        "dof_order": ["x_0", "y_0", "z_0", "alpha_0", "beta_0", "theta_0",
                      "x_1", "y_1", "z_1", "alpha_1", "beta_1", "theta_1"],
        "dof_notes": (
            "ROSS 2.3 ShaftElement.dof_mapping(): x, y lateral translations, z axial, alpha the "
            "rotation about x (bending in the y-z plane; M[y0, alpha0] = -m2 < 0, so y' = -alpha), beta "
            "the rotation about y (bending in the x-z plane; M[x0, beta0] = +m2, so x' = +beta), theta "
            "torsion about z. Lateral + torsional DOFs (what rotorsim keeps): indices "
            "[0, 1, 3, 4, 5, 6, 7, 9, 10, 11]; axial: [2, 8]."
        ),
        "equation_of_motion": "M q'' + (C + Omega G) q' + K q = f, Omega the spin speed in rad/s (Rotor.A)",
        "shear_coefficient": (
            "Cowper (ShaftElement shear_method_calc='cowper', the default), ross/shaft_element.py: "
            "r = id / od (mean of the two ends), nu = E / (2 G) - 1, "
            "kappa = 6 (1 + r^2)^2 (1 + nu) / ((1 + r^2)^2 (7 + 6 nu) + r^2 (20 + 12 nu)); "
            "phi = 12 E I / (G kappa A L^2)"
        ),
        "shaft_elements": elems,
        "disk_element": {"m_kg": disk.m, "Id_kg_m2": disk.Id, "Ip_kg_m2": disk.Ip, "dof_order": DOF_NAMES,
                         "M": disk.M().tolist(), "G": disk.G().tolist()},
    }


def timing(repeats):
    rotor = build_rotor(load_case(TIMING_CASE))
    speed = 10000 * RPM
    rotor.run_modal(speed=speed, num_modes=2 * (N_LATERAL + N_TORSIONAL), sparse=False)  # warm-up (numba JIT)
    out = {"load_average_1min_before": os.getloadavg()[0]}
    for label, kwargs, reps in (
        ("dense", dict(num_modes=2 * (N_LATERAL + N_TORSIONAL), sparse=False), repeats),
        ("ross_default", dict(num_modes=12, sparse=True), repeats),
        ("dense_all_shapes", dict(num_modes=4 * rotor.ndof, sparse=False), min(repeats, 3)),
    ):
        times = []
        for _ in range(reps):
            rotor.run_modal.cache_clear()  # run_modal is lru_cached
            t0 = time.perf_counter()
            rotor.run_modal(speed=speed, **kwargs)
            times.append(time.perf_counter() - t0)
        out[f"load_average_1min_after_{label}"] = os.getloadavg()[0]
        out[label] = {"median_s": statistics.median(times), "min_s": min(times), "repeats": reps, **{k: v for k, v in kwargs.items()}}
    return rotor, out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=9)
    args = ap.parse_args()

    rotors = {}
    checks = {}
    for name in CASES:
        case = load_case(name)
        rotor = build_rotor(case)
        entry = {
            "file": f"{name}.toml", "name": case["name"],
            "nodes": len(rotor.nodes), "shaft_elements": len(rotor.shaft_elements),
            "total_mass_kg": float(rotor.m), "shaft_mass_kg": float(rotor.m_shaft),
            "disk_mass_kg": float(rotor.m_disks),
            "disks": [{"node": d.n, "mass_kg": d.m, "polar_inertia_kg_m2": d.Ip, "diametral_inertia_kg_m2": d.Id}
                      for d in rotor.disk_elements],
            "speeds": [],
        }
        for s in SPEEDS_RPM:
            n_below, res = modes_at(rotor, s)
            entry["speeds"].append(res)
            checks[f"{name}@{s:g}rpm_sparse_vs_dense_max_rel"] = sparse_check(rotor, s, res, n_below)
        rotors[name] = entry
        print(f"{name}: m = {rotor.m:.4f} kg")
        for res in entry["speeds"]:
            lat = ", ".join(f"{m['wn_rad_s']:.3f}" for m in res["lateral"][:6])
            tor = ", ".join(f"{m['wn_rad_s']:.3f}" for m in res["torsional"])
            print(f"  {res['speed_rpm']:>7g} rpm  lateral {lat} ...  torsional {tor}")

    # ROSS's own doctest number, to show this venv's ROSS is the one documented
    rotor_example_wd = rs.rotor_example().run_modal(speed=0, sparse=False).wd[:2].tolist()

    t_rotor, t = timing(args.repeats)
    ref = {
        "ross_version": rs.__version__,
        "numpy_version": np.__version__,
        "scipy_version": scipy.__version__,
        "python_version": platform.python_version(),
        "generated_by": "validation/fe_rotors/ross_modes.py",
        "speeds_rpm": SPEEDS_RPM,
        "definitions": {
            "eigenproblem": (
                "Rotor.run_modal(speed, num_modes=4*ndof, sparse=False): scipy.linalg.eig of the state "
                "matrix A = [[0, I], [-M^-1 K, -M^-1 (C + Omega G)]], Omega = speed in rad/s; eigenvalues "
                "lambda with Im lambda > 0 are listed (their conjugates are the same modes)"
            ),
            "wn_rad_s": "ModalResults.wn = |lambda|",
            "wd_rad_s": "ModalResults.wd = Im lambda",
            "damping_ratio": "ModalResults.damping_ratio = -Re lambda / |lambda|",
            "log_dec": "ModalResults.log_dec = 2 pi zeta / sqrt(1 - zeta^2) (= -2 pi Re lambda / Im lambda)",
            "family": (
                "dominant DOF family of the eigenvector's displacement part: share of sum |q_i|^2 over "
                "x, y, alpha, beta (lateral), z (axial), theta (torsional); family_fraction is that share "
                "(1.0 for these rotors, whose families are uncoupled). Axial modes are filtered out."
            ),
            "ross_mode_type": "ROSS's own Shape classification (Lateral / Axial / Torsional), for comparison",
            "whirl": (
                "ModalResults.whirl_direction(): per node, kappa = +-minor/major axis of the x-y orbit, "
                "negative when the phase of y minus the phase of x, wrapped to (-pi, pi], lies in (0, pi) "
                "(backward), zero for a straight line; the mode is Forward if kappa > 0 at every node, "
                "Backward if kappa <= 0 at every node, else Mixed; None for non-lateral modes. "
                "kappa_min/kappa_max are the extremes over the nodes (ModalResults.kappa_mode). Where "
                "|kappa| is about 0 (planar modes, e.g. at 0 rpm) or frequencies are degenerate (isotropic "
                "rotor at 0 rpm, where x and y modes may mix arbitrarily) ROSS's whirl label is not "
                "meaningful and should not be compared"
            ),
            "rigid_body": (
                "eigenvalues with |lambda| <= 0.1 rad/s, which run_modal drops, taken from the same dense "
                "eigenproblem (Rotor._eigen(speed, sparse=None)): the free torsion and the free axial "
                "motion (ROSS bearings have kzz = 0), each a double zero eigenvalue"
            ),
            "counts": "how many modes of each family the full eigenproblem has (lists are truncated)",
        },
        "dof_order_per_node": DOF_NAMES,
        "rotors": rotors,
        "checks": {
            "sparse_vs_dense": (
                "largest relative difference between the listed wn and the nearest wn found by ROSS's "
                "default ARPACK path (run_modal(sparse=True), num_modes large enough to reach them)"
            ),
            **checks,
            "rotor_example_wd_0rpm": rotor_example_wd,
            "rotor_example_wd_0rpm_ross_doctest": [91.79655318, 96.28899977],
            "pinned_pinned": pinned_pinned_check(),
        },
        "run_modal_50_elements_median_s": t["dense"]["median_s"],
        "timing": {
            "case": f"{TIMING_CASE}.toml",
            "nodes": len(t_rotor.nodes), "ndof": t_rotor.ndof,
            "speed_rpm": 10000.0,
            "what": (
                "wall time of Rotor.run_modal alone (rotor already built and its speed-independent "
                "matrices assembled by the Rotor constructor), lru_cache cleared before each call; "
                "'dense' (the headline run_modal_50_elements_median_s) = sparse=False, num_modes=32: the "
                "full dense eigendecomposition of the 2 ndof state matrix (scipy.linalg.eig), mode shapes "
                "and whirl built for the 16 lowest; 'ross_default' = run_modal's defaults sparse=True, "
                "num_modes=12 (ARPACK, 6 modes returned); 'dense_all_shapes' = sparse=False with every "
                "mode's shape built, as used for the references (ROSS's per-mode Shape/orbit "
                "post-processing then dominates)"
            ),
            **t,
            "machine_note": (
                "measured on the project's development machine (2 shared cores, "
                f"os.cpu_count() = {os.cpu_count()}); only meaningful as a side-by-side ratio with "
                "rotorsim's modes timed in the same bench run on the same machine; the 1-minute load averages "
                "recorded beside show how busy the machine was (above 2 the timings are inflated); one "
                "untimed warm-up call first (ROSS JIT-compiles its orbit helper with numba on first use); "
                f"OPENBLAS_NUM_THREADS = {os.environ.get('OPENBLAS_NUM_THREADS', 'unset')}"
            ),
        },
    }
    (HERE / "ross_reference.json").write_text(json.dumps(ref, indent=1) + "\n")
    (HERE / "ross_element.json").write_text(json.dumps(element_matrices(), indent=1) + "\n")
    print(f"run_modal on 50 elements at 10000 rpm: dense median {t['dense']['median_s']*1e3:.1f} ms, "
          f"ARPACK default median {t['ross_default']['median_s']*1e3:.1f} ms")
    print("wrote ross_reference.json, ross_element.json")


if __name__ == "__main__":
    sys.exit(main())
