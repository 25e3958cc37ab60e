//! Finite-element rotors against closed forms: element properties, Euler-Bernoulli and
//! Timoshenko beam frequencies, torsion of a shaft with two disks, gyroscopic splitting.

use faer::Mat;
use rotorsim::fe::{
    self, dof, Bearing, BearingLaw, Coefficients, Disk, FeRotor, Material, ModeKind,
    RotorDescription, ShaftElement, Whirl,
};
use std::f64::consts::PI;

fn uniform(length: f64, diameter: f64, elements: usize, material: &Material) -> Vec<ShaftElement> {
    (0..elements)
        .map(|_| ShaftElement::new(length / elements as f64, diameter, 0.0, material.clone()))
        .collect()
}

fn rotor(shaft: Vec<ShaftElement>, disks: Vec<Disk>, bearings: Vec<Bearing>) -> FeRotor {
    FeRotor::new(RotorDescription {
        name: "test".into(),
        shaft,
        disks,
        point_masses: vec![],
        bearings,
        motor: None,
        elements: vec![],
    })
}

/// The sub-matrix of `m` on the DOFs `keep`.
fn restrict(m: &Mat<f64>, keep: &[usize]) -> Mat<f64> {
    Mat::from_fn(keep.len(), keep.len(), |i, j| m[(keep[i], keep[j])])
}

/// Undamped frequencies (rad/s, ascending) of the DOFs `keep` of `r` at rest.
fn frequencies(r: &FeRotor, keep: &[usize]) -> Vec<f64> {
    let m = restrict(r.mass(), keep);
    let k = restrict(&r.stiffness(0.0), keep);
    let d = Mat::<f64>::zeros(keep.len(), keep.len());
    let mut w: Vec<f64> = fe::eigenpairs(&m, &d, &k)
        .expect("eigen")
        .iter()
        .map(|(l, _)| l.norm())
        .filter(|w| *w > 1e-3)
        .collect();
    w.sort_by(f64::total_cmp);
    w
}

/// The x-z bending DOFs of a beam pinned at both ends (x removed at the end nodes).
fn pinned_x_plane(nodes: usize) -> Vec<usize> {
    let mut keep = Vec::new();
    for n in 0..nodes {
        if n != 0 && n != nodes - 1 {
            keep.push(dof::index(n, dof::X));
        }
        keep.push(dof::index(n, dof::BETA));
    }
    keep
}

fn steel() -> Material {
    Material::steel()
}

#[test]
fn element_matrices_symmetric_mass_positive_definite_gyroscopic_skew() {
    let el = ShaftElement::new(0.2, 0.12, 0.05, steel());
    let (m, k, g) = (el.mass(), el.stiffness(), el.gyroscopic());
    let n = m.len();
    for i in 0..n {
        for j in 0..n {
            assert!(
                (m[i][j] - m[j][i]).abs() <= 1e-12 * m[i][i].abs().max(1.0),
                "M symmetric"
            );
            assert!(
                (k[i][j] - k[j][i]).abs() <= 1e-9 * k[i][i].abs().max(1.0),
                "K symmetric"
            );
            assert!((g[i][j] + g[j][i]).abs() <= 1e-15, "G skew at {i},{j}");
        }
    }
    let mm = Mat::from_fn(n, n, |i, j| m[i][j]);
    assert!(
        mm.llt(faer::Side::Lower).is_ok(),
        "element mass is positive definite"
    );
    // The translational mass of each plane sums to the element mass rho A L.
    let mx = [dof::X, dof::X + dof::DOFS_PER_NODE];
    let total: f64 = mx
        .iter()
        .flat_map(|&i| mx.iter().map(move |&j| m[i][j]))
        .sum();
    assert!(
        (total / el.mass_kg() - 1.0).abs() < 1e-12,
        "{total} vs {}",
        el.mass_kg()
    );
}

#[test]
fn timoshenko_cantilever_tip_deflection_includes_shear() {
    // Clamped at node 0, a tip force F: delta = F L^3 / (3 E I) + F L / (kappa G A), exact for
    // the Timoshenko element at any mesh.
    let mat = steel();
    let (l, d, ne) = (0.3, 0.1, 3);
    let r = rotor(uniform(l, d, ne, &mat), vec![], vec![]);
    let keep: Vec<usize> = (1..=ne)
        .flat_map(|n| [dof::index(n, dof::X), dof::index(n, dof::BETA)])
        .collect();
    let k = restrict(&r.stiffness(0.0), &keep);
    let mut f = Mat::<f64>::zeros(keep.len(), 1);
    let force = 1000.0;
    f[(keep.len() - 2, 0)] = force;
    use faer::linalg::solvers::Solve;
    let q = k.partial_piv_lu().solve(&f);
    let el = &r.description().shaft[0];
    let (e, i, a) = (mat.youngs_modulus_pa, el.second_moment_m4(), el.area_m2());
    let exact = force * l.powi(3) / (3.0 * e * i)
        + force * l / (el.shear_coefficient() * mat.shear_modulus_pa * a);
    let tip = q[(keep.len() - 2, 0)];
    assert!((tip / exact - 1.0).abs() < 1e-10, "tip {tip} vs {exact}");
    // Cowper's coefficient for a solid circle: 6 (1 + nu) / (7 + 6 nu).
    let nu = mat.poisson_ratio();
    assert!((el.shear_coefficient() - 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu)).abs() < 1e-15);
}

#[test]
fn euler_bernoulli_pinned_pinned_frequencies_converge_at_fourth_order() {
    let mat = steel();
    let (l, d) = (1.0, 0.05);
    let mut errors = Vec::new();
    for ne in [4, 8, 16, 32] {
        let mut shaft = uniform(l, d, ne, &mat);
        for el in &mut shaft {
            el.shear_effects = false;
            el.rotary_inertia = false;
        }
        let (ei, rho_a) = (
            mat.youngs_modulus_pa * shaft[0].second_moment_m4(),
            mat.density_kg_m3 * shaft[0].area_m2(),
        );
        let r = rotor(shaft, vec![], vec![]);
        let w = frequencies(&r, &pinned_x_plane(ne + 1));
        let err: Vec<f64> = (1..=3)
            .map(|n| {
                let exact = (n as f64 * PI / l).powi(2) * (ei / rho_a).sqrt();
                (w[n - 1] / exact - 1.0).abs()
            })
            .collect();
        errors.push(err);
    }
    for mode in 0..3 {
        for pair in errors.windows(2).skip(1) {
            let order = (pair[0][mode] / pair[1][mode]).log2();
            eprintln!(
                "mode {}: error {:.3e} -> {:.3e}, order {order:.3}",
                mode + 1,
                pair[0][mode],
                pair[1][mode]
            );
            assert!(
                (3.8..4.2).contains(&order),
                "mode {} order {order}",
                mode + 1
            );
        }
        assert!(
            errors[3][mode] < 1e-5,
            "mode {} error {}",
            mode + 1,
            errors[3][mode]
        );
    }
}

/// Lowest root of the Timoshenko frequency equation of a simply supported beam, wavenumber k:
/// rho^2 I / (kappa G) w^4 - (rho A + rho I k^2 (1 + E / (kappa G))) w^2 + E I k^4 = 0.
fn timoshenko_pinned(k: f64, mat: &Material, a: f64, i: f64, kappa: f64) -> f64 {
    let (rho, e, g) = (
        mat.density_kg_m3,
        mat.youngs_modulus_pa,
        mat.shear_modulus_pa,
    );
    let qa = rho * rho * i / (kappa * g);
    let qb = rho * a + rho * i * k * k * (1.0 + e / (kappa * g));
    let qc = e * i * k.powi(4);
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    // The smaller root, written to avoid cancellation.
    (2.0 * qc / (qb + disc)).sqrt()
}

#[test]
fn timoshenko_thick_beam_frequencies_match_closed_form() {
    // L / d = 5: shear and rotary inertia lower the first two frequencies by 4 % and 14 %.
    // The element converges to the Timoshenko beam at second order in h.
    let mat = steel();
    let (l, d) = (0.5, 0.1);
    let mut previous: Option<[f64; 2]> = None;
    for ne in [64, 128] {
        let r = rotor(uniform(l, d, ne, &mat), vec![], vec![]);
        let el = &r.description().shaft[0];
        let (a, i, kappa) = (el.area_m2(), el.second_moment_m4(), el.shear_coefficient());
        let w = frequencies(&r, &pinned_x_plane(ne + 1));
        let mut errs = [0.0; 2];
        for n in 1..=2 {
            let k = n as f64 * PI / l;
            let exact = timoshenko_pinned(k, &mat, a, i, kappa);
            let euler = k * k * (mat.youngs_modulus_pa * i / (mat.density_kg_m3 * a)).sqrt();
            let correction = 1.0 - exact / euler;
            errs[n - 1] = (w[n - 1] / exact - 1.0).abs();
            eprintln!("{ne} elements, mode {n}: FE {:.6} exact {exact:.6} EB {euler:.6} correction {correction:.4} err {:.2e}", w[n - 1], errs[n - 1]);
            assert!(
                correction > 0.03,
                "a thick beam: shear and rotary inertia matter"
            );
            assert!(
                errs[n - 1] < 1e-3 * correction,
                "mode {n}: {} vs {exact}",
                w[n - 1]
            );
        }
        if let Some(p) = previous {
            for n in 0..2 {
                let order = (p[n] / errs[n]).log2();
                eprintln!("mode {}: order {order:.3}", n + 1);
                assert!((1.8..2.3).contains(&order), "mode {} order {order}", n + 1);
            }
        }
        previous = Some(errs);
    }
}

#[test]
fn torsion_free_free_shaft_with_two_disks_matches_wave_solution() {
    let mat = steel();
    let (l, d, ne) = (1.0, 0.05, 24);
    let (j1, j2) = (0.5, 0.8);
    let disk = |node, ip| Disk {
        node,
        mass_kg: 20.0,
        polar_inertia_kg_m2: ip,
        diametral_inertia_kg_m2: ip / 2.0,
        unbalance_kg_m: 0.0,
        unbalance_phase_rad: 0.0,
    };
    let r = rotor(
        uniform(l, d, ne, &mat),
        vec![disk(0, j1), disk(ne, j2)],
        vec![],
    );
    let res = fe::modes(&r, 0.0).expect("modes");
    // Free-free: rigid translation and tilt in two planes, and the free rotation, all listed
    // apart (a defective zero eigenvalue may come out as a pair of tiny real ones).
    assert!(res.rigid_body_modes.len() >= 5);
    assert!(res.modes[0].natural_frequency_rad_s > 100.0);
    let w_fe = res
        .modes
        .iter()
        .find(|m| m.kind == ModeKind::Torsional)
        .expect("a torsional mode")
        .natural_frequency_rad_s;
    // Continuous shaft theta = A cos(b z) + B sin(b z), b = w sqrt(rho / G), the disks' inertia
    // torques at both ends: (p + q) cos(b L) + (1 - p q) sin(b L) = 0, p = J1 w^2 / (G J b).
    let (rho, g) = (mat.density_kg_m3, mat.shear_modulus_pa);
    let jp = PI * d.powi(4) / 32.0;
    let f = |w: f64| {
        let b = w * (rho / g).sqrt();
        let (p, q) = (j1 * w * w / (g * jp * b), j2 * w * w / (g * jp * b));
        (p + q) * (b * l).cos() + (1.0 - p * q) * (b * l).sin()
    };
    let w0 = (g * jp / l * (j1 + j2) / (j1 * j2)).sqrt();
    let (mut lo, mut hi) = (0.5 * w0, 0.5 * w0);
    while f(hi).signum() == f(lo).signum() {
        lo = hi;
        hi *= 1.001;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid).signum() == f(lo).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let exact = 0.5 * (lo + hi);
    eprintln!("torsion: FE {w_fe:.8} exact {exact:.8} two-inertia {w0:.8}");
    assert!((w_fe / exact - 1.0).abs() < 1e-6, "{w_fe} vs {exact}");
    assert!(exact < w0, "the shaft's own inertia lowers the frequency");
}

#[test]
fn gyroscopic_splitting_of_a_disk_on_a_massless_shaft_matches_closed_form() {
    let mut massless = steel();
    massless.density_kg_m3 = 0.0;
    let (l, d) = (1.0, 0.05);
    let mut shaft = uniform(l, d, 2, &massless);
    for el in &mut shaft {
        el.shear_effects = false;
    }
    let ei = massless.youngs_modulus_pa * shaft[0].second_moment_m4();
    let (m, id, ip) = (10.0, 0.1, 0.2);
    let disk = Disk {
        node: 1,
        mass_kg: m,
        polar_inertia_kg_m2: ip,
        diametral_inertia_kg_m2: id,
        unbalance_kg_m: 0.0,
        unbalance_phase_rad: 0.0,
    };
    let stiff = |node| Bearing {
        node,
        law: BearingLaw::Constant(Coefficients {
            kxx: 1e13,
            kyy: 1e13,
            ..Coefficients::default()
        }),
    };
    let r = rotor(shaft, vec![disk], vec![stiff(0), stiff(2)]);
    let omega = 800.0;
    let res = fe::modes(&r, omega).expect("modes");
    let lateral: Vec<_> = res
        .modes
        .iter()
        .filter(|m| m.kind == ModeKind::Lateral)
        .collect();
    // Tilt at midspan of a pinned-pinned shaft: k_r = 12 E I / L; translation 48 E I / L^3.
    let kr = 12.0 * ei / l;
    let root = ((ip * omega).powi(2) + 4.0 * id * kr).sqrt();
    let forward = (ip * omega + root) / (2.0 * id);
    let backward = (-ip * omega + root) / (2.0 * id);
    let translation = (48.0 * ei / (l.powi(3) * m)).sqrt();
    let find = |w: f64| {
        lateral
            .iter()
            .min_by(|a, b| {
                (a.natural_frequency_rad_s - w)
                    .abs()
                    .total_cmp(&(b.natural_frequency_rad_s - w).abs())
            })
            .expect("modes")
    };
    for (w, name) in [
        (forward, "forward"),
        (backward, "backward"),
        (translation, "translation"),
    ] {
        let got = find(w).natural_frequency_rad_s;
        eprintln!("{name}: FE {got:.6} closed form {w:.6}");
        assert!((got / w - 1.0).abs() < 1e-5, "{name}: {got} vs {w}");
    }
    assert_eq!(find(forward).whirl, Whirl::Forward);
    assert_eq!(find(backward).whirl, Whirl::Backward);
    assert!(forward > backward * 1.5, "the split is large at this speed");
}
