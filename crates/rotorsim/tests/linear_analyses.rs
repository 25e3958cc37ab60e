//! The linear analyses (Campbell diagram, onset of instability, unbalance response) against
//! closed forms on the paper's 4-DOF rotor, and the 4-DOF linearisation against the
//! Jacobian of the model's own right-hand side.

use rotorsim::case::{paper_case, Case};
use rotorsim::fe::{ModeKind, Whirl};
use rotorsim::linear::{self, CampbellOptions, LinearRotor, PaperLinear};
use rotorsim::model::{state, RotorSystem};
use rotorsim::units::{rad_s_to_rpm, rpm_to_rad_s};
use rotorsim::verify::cross_coupled_onset_rad_s;

fn case(name: &str, edit: impl FnOnce(&mut rotorsim::case::CaseFile)) -> Case {
    let mut f = paper_case(name).expect("built-in case");
    edit(&mut f);
    Case::from_file(&f, "test").expect("valid case")
}

#[test]
fn fig10_onset_of_instability_matches_the_closed_form() {
    let c = case("fig10-cross-coupled", |_| {});
    let p = &c.eom.params;
    let cc = p.cross_coupling.expect("fig10 is cross-coupled");
    let expected = cross_coupled_onset_rad_s(
        p.lateral_stiffness_n_per_m,
        p.lateral_mass_kg(),
        cc.lambda,
        cc.fluid_mass_kg,
    );
    let lin = PaperLinear::new(&c.eom);
    let res = linear::campbell(&lin, &CampbellOptions::up_to(rpm_to_rad_s(30_000.0), 30))
        .expect("campbell");
    let onset = res
        .onset_of_instability_rad_s
        .expect("an onset below 30 000 rpm");
    let rel = (onset - expected).abs() / expected;
    eprintln!("fig10 onset {onset:.9} rad/s, closed form {expected:.9} rad/s, relative {rel:.2e}");
    assert!(rel < 1e-6, "onset {onset} vs {expected}");
    assert!(!res.unstable_at_first_speed);
    // The mode that goes unstable whirls forward at lambda Omega.
    let k = res.least_stable_real_part.len() - 1;
    assert!(res.least_stable_real_part[k] > 0.0);
}

#[test]
fn isotropic_jeffcott_has_omega_l_at_every_speed_and_no_instability() {
    let c = case("fig8-torsion-stiff", |_| {});
    let p = &c.eom.params;
    let w_l = p.lateral_natural_frequency_rad_s();
    let zeta = p.lateral_damping_n_s_per_m
        / (2.0 * (p.lateral_stiffness_n_per_m * p.lateral_mass_kg()).sqrt());
    let lin = PaperLinear::new(&c.eom);
    let res = linear::campbell(&lin, &CampbellOptions::up_to(rpm_to_rad_s(10_000.0), 20))
        .expect("campbell");
    assert!(res.onset_of_instability_rad_s.is_none());
    assert!(res.least_stable_real_part.iter().all(|&l| l < 0.0));
    let lateral: Vec<_> = res
        .tracks
        .iter()
        .filter(|t| t.points[0].kind == ModeKind::Lateral)
        .collect();
    assert_eq!(lateral.len(), 2, "the x and y (forward and backward) whirl");
    let mut whirls = Vec::new();
    for t in &lateral {
        whirls.push(t.points[0].whirl);
        for pt in &t.points {
            assert!((pt.natural_frequency_rad_s - w_l).abs() / w_l < 1e-12);
            assert!((pt.damping_ratio - zeta).abs() < 1e-12);
            assert_eq!(pt.whirl, t.points[0].whirl, "the tracking keeps each whirl");
        }
    }
    whirls.sort_by_key(|w| format!("{w:?}"));
    assert_eq!(whirls, vec![Whirl::Backward, Whirl::Forward]);
    // Both cross 1X at the damped frequency (the Jeffcott has no gyroscopic split).
    let wd = w_l * (1.0 - zeta * zeta).sqrt();
    let ones: Vec<_> = res
        .critical_speeds
        .iter()
        .filter(|c| c.harmonic == 1 && c.kind == ModeKind::Lateral)
        .collect();
    assert_eq!(ones.len(), 2);
    for cs in ones {
        assert!(
            (cs.speed_rad_s - wd).abs() / wd < 1e-9,
            "{} vs {wd}",
            cs.speed_rad_s
        );
    }
}

#[test]
fn torsional_frequency_is_omega_t_softened_by_the_unbalance() {
    let c = case("fig8-torsion-stiff", |_| {});
    let p = c.eom.params.clone();
    let lin = PaperLinear::new(&c.eom);
    let res = linear::campbell(&lin, &CampbellOptions::up_to(rpm_to_rad_s(10_000.0), 10))
        .expect("campbell");
    let t = res
        .tracks
        .iter()
        .find(|t| t.points[0].kind == ModeKind::Torsional)
        .expect("a torsional mode");
    let j_red = p.reduced_inertia_kg_m2();
    for pt in &t.points {
        let w = pt.speed_rad_s;
        let k_eff =
            p.torsional_stiffness_nm_per_rad - p.unbalance_mass_kg * p.eccentricity_sq() * w * w;
        let expected = (k_eff / j_red).sqrt();
        assert!((pt.natural_frequency_rad_s - expected).abs() / expected < 1e-12);
    }
    let w_t = p.torsional_natural_frequency_rad_s();
    assert!((t.points[0].natural_frequency_rad_s - w_t).abs() / w_t < 1e-12);
}

/// d(state')/d(state) by central differences of the model's rhs at steady rotation.
fn fd_jacobian(sys: &RotorSystem, omega: f64, idx: &[usize]) -> Vec<Vec<f64>> {
    let mut y0 = sys.initial_state();
    for v in y0.iter_mut().take(8) {
        *v = 0.0;
    }
    y0[state::THETA_DOT] = omega;
    let f = |y: &[f64]| {
        let mut d = vec![0.0; y.len()];
        ode::OdeSystem::rhs(sys, 0.0, y, &mut d);
        d
    };
    let step = |i: usize| match i % 4 {
        0 | 1 => 1e-6,
        _ => 1e-7,
    } * if i >= 4 { 100.0 } else { 1.0 };
    idx.iter()
        .map(|&i| {
            idx.iter()
                .map(|&j| {
                    let h = step(j);
                    let (mut up, mut down) = (y0, y0);
                    up[j] += h;
                    down[j] -= h;
                    (f(&up)[i] - f(&down)[i]) / (2.0 * h)
                })
                .collect()
        })
        .collect()
}

#[test]
fn analytic_state_matrix_equals_the_finite_difference_jacobian() {
    for (name, lateral) in [
        ("fig10-cross-coupled", false),
        ("fig10-cross-coupled", true),
        ("fig8-torsion-stiff", false),
    ] {
        let c = case(name, |f| {
            // Without the unbalance the linearisation is exact (no theta-dependent terms).
            f.rotor.unbalance_mass_kg = 0.0;
            if lateral {
                f.model = rotorsim::case::ModelName::Lateral;
            }
        });
        let lin = PaperLinear::new(&c.eom);
        let sys = RotorSystem::new(c.eom.clone(), 3.0);
        let q: Vec<usize> = lin.active().iter().map(|&d| d as usize).collect();
        let idx: Vec<usize> = q.iter().copied().chain(q.iter().map(|&i| i + 4)).collect();
        for rpm in [0.0, 5_000.0, 15_000.0] {
            let omega = rpm_to_rad_s(rpm);
            let a = lin.state_matrix(omega);
            let j = fd_jacobian(&sys, omega, &idx);
            let n = idx.len();
            let mut worst: f64 = 0.0;
            for r in 0..n {
                let scale = (0..n)
                    .map(|s| a[(r, s)].abs())
                    .fold(0.0, f64::max)
                    .max(1e-300);
                for s in 0..n {
                    worst = worst.max((a[(r, s)] - j[r][s]).abs() / scale);
                }
            }
            eprintln!(
                "{name} (lateral {lateral}) at {rpm} rpm: state matrix vs FD Jacobian {worst:.2e}"
            );
            assert!(worst < 1e-7, "{name} at {rpm} rpm: {worst:e}");
        }
        assert_eq!(lin.dofs(), if lateral { 3 } else { 4 });
    }
}

#[test]
fn jeffcott_unbalance_response_peaks_at_the_closed_form() {
    let c = case("fig8-torsion-stiff", |_| {});
    let p = c.eom.params.clone();
    let lin = PaperLinear::new(&c.eom);
    let speeds: Vec<f64> = (1..=2000).map(|i| rpm_to_rad_s(5.0 * i as f64)).collect();
    let res = linear::unbalance_response(
        &lin,
        &linear::UnbalanceOptions {
            speeds_rad_s: speeds.clone(),
            probes: vec![0],
            operating_rad_s: Some((rpm_to_rad_s(3000.0), rpm_to_rad_s(3600.0))),
            stability_speeds: linear::STABILITY_SPEEDS,
        },
    )
    .expect("response");
    let (m, k, cd) = (
        p.lateral_mass_kg(),
        p.lateral_stiffness_n_per_m,
        p.lateral_damping_n_s_per_m,
    );
    let ue = p.unbalance_mass_kg * p.eccentricity_sq().sqrt();
    for (i, &w) in speeds.iter().enumerate() {
        let exact = ue * w * w / ((k - m * w * w).powi(2) + (cd * w).powi(2)).sqrt();
        let got = res.probes[0].major_m[i];
        assert!((got - exact).abs() / exact < 1e-10, "{got} vs {exact}");
    }
    let pk = &res.probes[0].peaks;
    assert_eq!(pk.len(), 1);
    let zeta = cd / (2.0 * (k * m).sqrt());
    let af = pk[0]
        .amplification_factor
        .expect("half-power points on the grid");
    // Half-power: AF = 1 / (2 zeta) to first order in zeta.
    assert!(
        (af - 1.0 / (2.0 * zeta)).abs() / af < 0.02,
        "AF {af} vs {}",
        1.0 / (2.0 * zeta)
    );
    assert!(pk[0].separation_margin_percent.expect("margin") > 0.0);
}

#[test]
fn jeffcott_peak_and_half_power_points_are_exact_on_any_grid() {
    // |Q|^2 = u^2 W^2 / ((k - m W)^2 + c^2 W), W = Omega^2, is largest at
    // W = 2 k^2 / (2 k m - c^2), and equals L = peak^2 / 2 at the roots of
    // (u^2 - L m^2) W^2 + L (2 k m - c^2) W - L k^2 = 0.
    let c = case("fig8-torsion-stiff", |_| {});
    let p = c.eom.params.clone();
    let (m, k, cd) = (
        p.lateral_mass_kg(),
        p.lateral_stiffness_n_per_m,
        p.lateral_damping_n_s_per_m,
    );
    let u = p.unbalance_mass_kg * p.eccentricity_sq().sqrt();
    let w_peak = (2.0 * k * k / (2.0 * k * m - cd * cd)).sqrt();
    let amp = |w: f64| u * w * w / ((k - m * w * w).powi(2) + (cd * w).powi(2)).sqrt();
    let level = 0.5 * amp(w_peak).powi(2);
    let (qa, qb, qc) = (
        u * u - level * m * m,
        level * (2.0 * k * m - cd * cd),
        -level * k * k,
    );
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    let (w1, w2) = (
        ((-qb + disc) / (2.0 * qa)).sqrt(),
        ((-qb - disc) / (2.0 * qa)).sqrt(),
    );
    let (w1, w2) = (w1.min(w2), w1.max(w2));
    let af_exact = w_peak / (w2 - w1);
    let lin = PaperLinear::new(&c.eom);
    let peak_on = |steps: usize| {
        let mut opts = linear::UnbalanceOptions::up_to(rpm_to_rad_s(10_000.0), steps, vec![0]);
        opts.operating_rad_s = Some((rpm_to_rad_s(3000.0), rpm_to_rad_s(3600.0)));
        let res = linear::unbalance_response(&lin, &opts).expect("response");
        assert_eq!(res.probes[0].peaks.len(), 1);
        res.probes[0].peaks[0].clone()
    };
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let mut afs = Vec::new();
    for steps in [400, 271] {
        let pk = peak_on(steps);
        let grid_rpm = 10_000.0 / steps as f64;
        let (n1, n2) = pk.half_power_rpm.expect("half-power points");
        eprintln!(
            "{grid_rpm:.1} rpm grid: peak {:.10} rpm (exact {:.10}), band {:.1} grid intervals, AF {:.12} (exact {af_exact:.12})",
            pk.speed_rpm,
            rad_s_to_rpm(w_peak),
            (n2 - n1) / grid_rpm,
            pk.amplification_factor.unwrap_or(f64::NAN),
        );
        assert!(
            rel(pk.speed_rpm, rad_s_to_rpm(w_peak)) < 1e-10,
            "peak speed"
        );
        assert!(rel(pk.amplitude_m, amp(w_peak)) < 1e-10, "peak amplitude");
        assert!(rel(n1, rad_s_to_rpm(w1)) < 1e-10, "N1 {n1}");
        assert!(rel(n2, rad_s_to_rpm(w2)) < 1e-10, "N2 {n2}");
        let af = pk.amplification_factor.expect("AF");
        assert!(rel(af, af_exact) < 1e-8, "AF {af} vs {af_exact}");
        assert!(pk.exact && !pk.beyond_onset);
        afs.push((af, pk.separation_margin_percent.expect("margin")));
    }
    assert!(rel(afs[0].0, afs[1].0) < 1e-8 && rel(afs[0].1, afs[1].1) < 1e-8);
}
