//! Real drives (issue 18), each against an independent number: the Sommerfeld capture against
//! the steady whirl drag c Omega |A|^2, an induction motor on a quadratic load against the
//! Kloss balance and the start-up integral, a PI speed step against the second-order closed
//! form, a run-down against the Duhamel integral of the linear rotor at constant deceleration.

use rotorsim::case::{paper_case, Case, CaseFile, DriveProfile, InitialOrbitName, LoadSection};
use rotorsim::model::{kloss_torque_nm, RotorParameters};
use rotorsim::simulate::{self, MemorySink, RunControl, Summary};
use rotorsim::units::rpm_to_rad_s;

/// The paper's rotor without a stator, `unbalance_mass_kg` at 0.15 m, run for `end_s`.
fn rotor(unbalance_mass_kg: f64, end_s: f64) -> CaseFile {
    let mut f = paper_case("fig8-torsion-stiff").expect("case");
    f.name = "drive-test".into();
    f.stator = None;
    f.rotor.unbalance_mass_kg = unbalance_mass_kg;
    f.solver.end_time_s = end_s;
    f.solver.output_step_s = 1e-3;
    f
}

/// (t_s, speed rad/s, r_m) rows, and the summary. The speed is the rigid-body speed, the
/// inertia-weighted mean theta' + (J_D + m_u e^2) psi' / J_rb of motor and disk, which a
/// closed form of the rigid rotor describes; theta' alone also carries the torsional ringing
/// that a torque step excites.
fn run(f: &CaseFile) -> (Vec<(f64, f64, f64)>, Summary, Case) {
    let case = Case::from_file(f, "test").expect("valid");
    let mut sink = MemorySink::default();
    let res = simulate::run(&case, &mut sink, RunControl::default()).expect("run");
    let p = &case.eom.params;
    let disk_share = (p.disk_inertia_kg_m2 + p.unbalance_mass_kg * p.eccentricity_sq())
        / p.rigid_inertia_kg_m2();
    let rows = sink
        .samples()
        .iter()
        .map(|s| {
            let w = rpm_to_rad_s(s.speed_rpm) + disk_share * s.psi_dot_rad_s;
            (s.t_s, w, s.r_m)
        })
        .collect();
    (rows, res.summary, case)
}

/// Steady drag torque of the synchronous whirl, c Omega |A(Omega)|^2, with
/// A = m_u e Omega^2 / (k - m_l Omega^2 + i c Omega) (N m).
fn whirl_drag_nm(p: &RotorParameters, w: f64) -> f64 {
    let (k, m, c) = (
        p.lateral_stiffness_n_per_m,
        p.lateral_mass_kg(),
        p.lateral_damping_n_s_per_m,
    );
    let f = p.unbalance_mass_kg * p.eccentricity_sq().sqrt() * w * w;
    let a2 = f * f / ((k - m * w * w).powi(2) + (c * w).powi(2));
    c * w * a2
}

/// The lowest root of `g` in (lo, hi) found by scanning at `step` and bisecting.
fn lowest_root(g: impl Fn(f64) -> f64, lo: f64, hi: f64, step: f64) -> Option<f64> {
    let mut a = lo;
    while a + step <= hi {
        let b = a + step;
        if g(a) * g(b) <= 0.0 {
            let (mut l, mut r) = (a, b);
            for _ in 0..100 {
                let mid = 0.5 * (l + r);
                if g(l) * g(mid) <= 0.0 {
                    r = mid;
                } else {
                    l = mid;
                }
            }
            return Some(0.5 * (l + r));
        }
        a = b;
    }
    None
}

fn mean_speed_after(rows: &[(f64, f64, f64)], t0: f64) -> f64 {
    let tail: Vec<f64> = rows.iter().filter(|r| r.0 >= t0).map(|r| r.1).collect();
    tail.iter().sum::<f64>() / tail.len() as f64
}

fn linear_motor(stall_nm: f64, no_load_rpm: f64, start_rpm: f64, end_s: f64) -> CaseFile {
    let mut f = rotor(0.05, end_s);
    f.drive.profile = DriveProfile::LinearTorqueSpeed;
    f.drive.stall_torque_nm = Some(stall_nm);
    f.drive.no_load_speed_rpm = Some(no_load_rpm);
    f.drive.initial_speed_rpm = start_rpm;
    f.drive.initial_orbit = InitialOrbitName::Steady;
    f
}

#[test]
fn weak_linear_motor_is_captured_where_its_torque_equals_the_whirl_drag() {
    // m_u e = 7.5e-3 kg m: the whirl drag peaks at 2.94 N m at the critical speed; a motor
    // with 4 N m at rest and no torque at 300 rad/s gives 1.68 N m there: captured.
    let no_load = 300.0;
    let f = linear_motor(4.0, no_load * 30.0 / std::f64::consts::PI, 1400.0, 30.0);
    let (rows, s, case) = run(&f);
    let p = &case.eom.params;
    let w_n = p.lateral_natural_frequency_rad_s();
    let captured = lowest_root(
        |w| 4.0 * (1.0 - w / no_load) - whirl_drag_nm(p, w),
        100.0,
        no_load,
        0.05,
    )
    .expect("the line crosses the drag");
    let simulated = mean_speed_after(&rows, 25.0);
    let rel = (simulated - captured).abs() / captured;
    println!(
        "Sommerfeld capture: closed form {captured:.4} rad/s, simulated {simulated:.4} rad/s, \
         rel {rel:.2e}, critical {w_n:.3} rad/s"
    );
    assert!(captured < w_n, "the capture lies below the critical speed");
    assert!(
        rel < 1e-3,
        "captured at {simulated} rad/s, closed form {captured}"
    );
    let drift = rows.last().expect("rows").1 - rows[rows.len() - 2001].1;
    assert!(
        drift.abs() < 0.05,
        "settled: {drift} rad/s over the last 2 s"
    );
    assert!(s.energy.residual_j.abs() < 1e-6 * s.energy.term("motor_work_j").abs());
}

#[test]
fn stronger_linear_motor_passes_through_and_jumps_in_speed() {
    // 20 N m at rest: 8.4 N m at the critical speed, above the 2.94 N m peak drag, so no
    // equilibrium below it: the rotor passes and heads for the one equilibrium, near the
    // no-load speed. Past the resonance the orbit follows the speed quasi-statically, so from
    // t1 the speed obeys the one-degree-of-freedom J w' = T(w) - c w |A(w)|^2 (RK4 here).
    let no_load = 300.0;
    let stall = 20.0;
    let f = linear_motor(stall, no_load * 30.0 / std::f64::consts::PI, 1400.0, 12.0);
    let (rows, _, case) = run(&f);
    let p = &case.eom.params;
    let line = |t0: f64| move |w: f64| t0 * (1.0 - w / no_load) - whirl_drag_nm(p, w);
    let strong = lowest_root(line(stall), 100.0, no_load, 0.05).expect("one equilibrium");
    let weak = lowest_root(line(4.0), 100.0, no_load, 0.05).expect("weak equilibrium");
    let w_n = p.lateral_natural_frequency_rad_s();
    let at = |t: f64| rows.iter().find(|r| r.0 >= t - 1e-9).expect("row").1;
    let (t1, t2) = (6.0, 12.0);
    let j = p.rigid_inertia_kg_m2();
    let accel = |w: f64| line(stall)(w) / j;
    let (mut predicted, h) = (at(t1), 1e-3);
    for _ in 0..((t2 - t1) / h).round() as usize {
        let k1 = accel(predicted);
        let k2 = accel(predicted + 0.5 * h * k1);
        let k3 = accel(predicted + 0.5 * h * k2);
        let k4 = accel(predicted + h * k3);
        predicted += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    let simulated = at(t2);
    println!(
        "passage: equilibrium {strong:.3} rad/s against the weak motor's {weak:.3} below the \
         critical {w_n:.3}: a jump of {:.1} rad/s; at t = {t2} s simulated {simulated:.4}, \
         quasi-steady 1-DOF from t = {t1} s {predicted:.4} (rel {:.1e})",
        strong - weak,
        (simulated - predicted).abs() / predicted
    );
    assert!(
        at(t1) > 1.2 * w_n,
        "through the critical speed by t = {t1} s"
    );
    assert!(strong > 1.5 * w_n);
    assert!(
        (simulated - predicted).abs() / predicted < 2e-5,
        "{simulated} vs {predicted}"
    );
}

#[test]
fn induction_motor_on_a_quadratic_load_reaches_the_kloss_balance_in_the_integral_time() {
    let (sync_rpm, t_b, s_b, k_q) = (3000.0, 50.0, 0.2, 2e-4);
    let mut f = rotor(1e-4, 14.0);
    f.drive.profile = DriveProfile::InductionMotor;
    f.drive.synchronous_speed_rpm = Some(sync_rpm);
    f.drive.breakdown_torque_nm = Some(t_b);
    f.drive.breakdown_slip = Some(s_b);
    f.drive.load = Some(LoadSection {
        quadratic_coefficient_nm_s2: k_q,
        ..LoadSection::default()
    });
    let (rows, s, case) = run(&f);
    let w_s = rpm_to_rad_s(sync_rpm);
    let net = |w: f64| kloss_torque_nm(1.0 - w / w_s, t_b, s_b) - k_q * w * w;
    let steady = lowest_root(net, 1.0, w_s, 0.01).expect("balance");
    let simulated = mean_speed_after(&rows, 13.5);
    let rel = (simulated - steady).abs() / steady;
    // Start-up time to 90% of the steady speed: t = integral of J / (T_motor - T_load) dOmega
    // (Simpson, 20000 intervals), J the rigid-rotor inertia.
    let j = case.eom.params.rigid_inertia_kg_m2();
    let w_end = 0.9 * steady;
    let n = 20_000;
    let h = w_end / n as f64;
    let t_cf: f64 = (0..=n)
        .map(|i| {
            let wgt = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            wgt * j / net(i as f64 * h)
        })
        .sum::<f64>()
        * h
        / 3.0;
    let k = rows.iter().position(|r| r.1 >= w_end).expect("reaches 90%");
    let (a, b) = (rows[k - 1], rows[k]);
    let t_sim = a.0 + (w_end - a.1) / (b.1 - a.1) * (b.0 - a.0);
    let rel_t = (t_sim - t_cf).abs() / t_cf;
    println!(
        "induction: steady {steady:.5} rad/s vs {simulated:.5} (rel {rel:.2e}); \
         start-up to 90%: integral {t_cf:.5} s vs {t_sim:.5} s (rel {rel_t:.2e})"
    );
    assert!(rel < 1e-5, "steady speed {simulated} vs {steady}");
    assert!(rel_t < 1e-3, "start-up time {t_sim} vs {t_cf}");
    let load = s.energy.get("load_work_j").expect("a load is audited");
    assert!(load < 0.0);
    assert!(
        s.energy.residual_j.abs() < 1e-7 * s.energy.term("motor_work_j"),
        "energy balance with the load: {:?}",
        s.energy
    );
}

#[test]
fn pi_speed_step_follows_the_second_order_closed_form() {
    // omega_n = sqrt(K_i / J) = 10 rad/s, zeta = K_p / (2 sqrt(K_i J)) = 0.7 on the rigid
    // rotor, far below the torsional mode (~450 rad/s).
    let mut f = rotor(1e-4, 1.5);
    let j = Case::from_file(&f, "test")
        .expect("valid")
        .eom
        .params
        .rigid_inertia_kg_m2();
    let (w_n, zeta): (f64, f64) = (10.0, 0.7);
    let (k_i, k_p) = (w_n * w_n * j, 2.0 * zeta * w_n * j);
    f.drive.profile = DriveProfile::PiSpeedControl;
    f.drive.initial_speed_rpm = 500.0;
    f.drive.target_speed_rpm = 600.0;
    f.drive.ramp_time_s = 0.0;
    f.drive.proportional_gain_nm_s_per_rad = Some(k_p);
    f.drive.integral_gain_nm_per_rad = Some(k_i);
    f.drive.torque_limit_nm = Some(1e3);
    let (rows, s, _) = run(&f);
    let (w0, w1) = (rpm_to_rad_s(500.0), rpm_to_rad_s(600.0));
    let (sigma, w_d) = (zeta * w_n, w_n * (1.0 - zeta * zeta).sqrt());
    let worst = rows
        .iter()
        .map(|&(t, w, _)| {
            let e =
                (w1 - w0) * (-sigma * t).exp() * ((w_d * t).cos() - sigma / w_d * (w_d * t).sin());
            ((w1 - e) - w).abs() / (w1 - w0)
        })
        .fold(0.0, f64::max);
    println!("PI step: largest |speed - closed form| = {worst:.2e} of the step");
    assert!(worst < 2e-3, "{worst}");
    assert!(s.energy.residual_j.abs() < 1e-6 * s.energy.term("motor_work_j").abs());
}

/// |z(t)| of the linear Jeffcott rotor z'' + 2 zeta w z' + w^2 z = (m_u/m_l) (theta'^2 -
/// i theta'') E e^{i theta} at theta' = w0 - a t, from (z0, z0'), by the exact exponential
/// (Duhamel) integral over modes e^{lambda t}, lambda = -zeta w +- i w_d, Simpson on each step.
fn run_down_closed_form(
    p: &RotorParameters,
    w0: f64,
    decel: f64,
    z0: (f64, f64),
    zd0: (f64, f64),
    end: f64,
    dt: f64,
) -> Vec<(f64, f64)> {
    type C = (f64, f64);
    let mul = |a: C, b: C| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let add = |a: C, b: C| (a.0 + b.0, a.1 + b.1);
    let sub = |a: C, b: C| (a.0 - b.0, a.1 - b.1);
    let scale = |a: C, s: f64| (a.0 * s, a.1 * s);
    let exp = |a: C| {
        let m = a.0.exp();
        (m * a.1.cos(), m * a.1.sin())
    };
    let div = |a: C, b: C| {
        let d = b.0 * b.0 + b.1 * b.1;
        ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
    };
    let m = p.lateral_mass_kg();
    let w = p.lateral_natural_frequency_rad_s();
    let zeta = p.lateral_damping_n_s_per_m / (2.0 * m * w);
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let (l1, l2) = ((-zeta * w, wd), (-zeta * w, -wd));
    let e = (p.eccentricity_m[0], p.eccentricity_m[1]);
    let force = |t: f64| {
        let (th, thd) = (w0 * t - 0.5 * decel * t * t, w0 - decel * t);
        let coef = (thd * thd, decel); // theta'^2 - i theta'' with theta'' = -decel
        scale(mul(mul(coef, e), exp((0.0, th))), p.unbalance_mass_kg / m)
    };
    // z = q1 + q2, q_k' = l_k q_k + (+-) f / (l1 - l2)
    let dl = sub(l1, l2);
    let mut q1 = div(sub(zd0, mul(l2, z0)), dl);
    let mut q2 = sub(z0, q1);
    let (e1, e2) = (exp(scale(l1, dt)), exp(scale(l2, dt)));
    let (e1h, e2h) = (exp(scale(l1, 0.5 * dt)), exp(scale(l2, 0.5 * dt)));
    let mut out = Vec::new();
    let mut t = 0.0;
    while t < end {
        let (fa, fm, fb) = (force(t), force(t + 0.5 * dt), force(t + dt));
        let g1 = scale(
            add(add(mul(e1, fa), scale(mul(e1h, fm), 4.0)), fb),
            dt / 6.0,
        );
        let g2 = scale(
            add(add(mul(e2, fa), scale(mul(e2h, fm), 4.0)), fb),
            dt / 6.0,
        );
        q1 = add(mul(e1, q1), div(g1, dl));
        q2 = sub(mul(e2, q2), div(g2, dl));
        t += dt;
        let z = add(q1, q2);
        out.push((t, z.0.hypot(z.1)));
    }
    out
}

#[test]
fn run_down_peak_lags_below_the_critical_speed_as_the_constant_deceleration_solution_says() {
    // From 3000 rpm on the steady orbit, braked by a constant 16.4 N m load (tanh band 10 rpm:
    // 1 to 1e-12 above 20 rad/s): theta'' = -30 rad/s^2 on J = 0.5462 kg m^2.
    let mut f = rotor(1e-4, 7.0);
    let j = Case::from_file(&f, "test")
        .expect("valid")
        .eom
        .params
        .rigid_inertia_kg_m2();
    let decel = 30.0;
    f.drive.profile = DriveProfile::ConstantTorque;
    f.drive.torque_nm = Some(0.0);
    f.drive.initial_speed_rpm = 3000.0;
    f.drive.initial_orbit = InitialOrbitName::Steady;
    f.drive.load = Some(LoadSection {
        constant_torque_nm: decel * j,
        ..LoadSection::default()
    });
    let (_, s, case) = run(&f);
    let p = &case.eom.params;
    let w0 = rpm_to_rad_s(3000.0);
    let sys = rotorsim::model::RotorSystem::new(case.eom.clone(), 3.0);
    let [x, y, xd, yd] = sys.steady_orbit(w0);
    let cf = run_down_closed_form(p, w0, decel, (x, y), (xd, yd), 7.0, 2e-5);
    let (t_pk, r_pk) = cf
        .iter()
        .copied()
        .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    let w_pk = w0 - decel * t_pk;
    let w_sim = rpm_to_rad_s(s.speed_at_r_max_rpm);
    let w_n = p.lateral_natural_frequency_rad_s();
    println!(
        "run-down: closed-form peak {r_pk:.4e} m at {w_pk:.3} rad/s ({:.2}% below the critical {w_n:.3}); \
         simulated {:.4e} m at {w_sim:.3} rad/s",
        100.0 * (w_n - w_pk) / w_n,
        s.r_max_m
    );
    assert!(w_pk < w_n, "the peak lags below the critical speed");
    assert!((w_sim - w_pk).abs() / w_pk < 1e-3, "{w_sim} vs {w_pk}");
    assert!(
        (s.r_max_m - r_pk).abs() / r_pk < 2e-3,
        "{} vs {r_pk}",
        s.r_max_m
    );
    let load = s.energy.get("load_work_j").expect("audited");
    assert!(
        s.energy.residual_j.abs() < 1e-7 * load.abs(),
        "{:?}",
        s.energy
    );
}

fn table_case(csv: &str, end_s: f64) -> (CaseFile, std::path::PathBuf) {
    let dir = std::env::temp_dir().join(format!("rotorsim-drive-table-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let name = format!("t{}.csv", csv.len());
    std::fs::write(dir.join(&name), csv).expect("write");
    let mut f = rotor(1e-4, end_s);
    f.drive.profile = DriveProfile::Table;
    f.drive.table_file = Some(name);
    (f, dir.join("case.toml"))
}

#[test]
fn torque_table_gives_the_speed_of_its_integral() {
    // T = 2 t N m for 1 s, then 2 N m: J w(2) = 1 + 2 = 3 N m s on the rigid rotor.
    let (f, source) = table_case("t_s,torque_nm\n0,0\n1,2\n3,2\n", 2.0);
    let case = Case::from_file(&f, &source.to_string_lossy()).expect("valid");
    let mut sink = MemorySink::default();
    let res = simulate::run(&case, &mut sink, RunControl::default()).expect("run");
    let j = case.eom.params.rigid_inertia_kg_m2();
    let w = rpm_to_rad_s(res.summary.final_speed_rpm);
    assert!((w * j - 3.0).abs() < 1e-4, "J w = {}", w * j);
    assert!(res.summary.solver.restarts >= 1, "restarts at the knot");
}

#[test]
fn bad_drive_fields_are_refused_naming_field_value_and_allowed() {
    let src = std::env::temp_dir().join("case.toml");
    let src = src.to_string_lossy();
    let err = |f: &CaseFile, s: &str| Case::from_file(f, s).expect_err("refused").to_string();
    let mut f = rotor(1e-4, 1.0);
    f.drive.profile = DriveProfile::LinearTorqueSpeed;
    f.drive.stall_torque_nm = Some(1.0);
    assert!(err(&f, "t").contains("`drive.no_load_speed_rpm` = none: must be given"));
    f.drive.no_load_speed_rpm = Some(-5.0);
    assert!(err(&f, "t").contains("`drive.no_load_speed_rpm` = -5: must be a finite number > 0"));
    let mut f = rotor(1e-4, 1.0);
    f.drive.profile = DriveProfile::InductionMotor;
    f.drive.synchronous_speed_rpm = Some(3000.0);
    f.drive.breakdown_torque_nm = Some(10.0);
    f.drive.breakdown_slip = Some(1.5);
    assert!(err(&f, "t").contains("`drive.breakdown_slip` = 1.5: must lie in (0, 1]"));
    let mut f = rotor(1e-4, 1.0);
    f.drive.profile = DriveProfile::PiSpeedControl;
    f.drive.proportional_gain_nm_s_per_rad = Some(1.0);
    f.drive.integral_gain_nm_per_rad = Some(1.0);
    assert!(err(&f, "t").contains("`drive.torque_limit_nm` = none"));
    let mut f = rotor(1e-4, 1.0);
    f.drive.load = Some(LoadSection {
        constant_torque_nm: -1.0,
        ..LoadSection::default()
    });
    assert!(err(&f, "t").contains("`drive.load.constant_torque_nm` = -1"));
    for (csv, why) in [
        (
            "t_s,torque_nm\n0,1\n0.5,1\n0.4,1\n2,1\n",
            "strictly ascending",
        ),
        ("t_s\n0\n2\n", "needs the header"),
        ("t_s,torque_nm\n0,1\n0.5\n", "needs two finite numbers"),
        ("t_s,torque_nm\n0,1\n0.5,1\n", "before solver.end_time_s"),
        ("t_s,speed_rpm\n0.1,1\n2,1\n", "the first time must be 0"),
    ] {
        let (f, source) = table_case(csv, 1.0);
        let msg = err(&f, &source.to_string_lossy());
        assert!(
            msg.contains("`drive.table_file`") && msg.contains(why),
            "{msg}"
        );
    }
    let _ = src;
}

#[test]
fn pi_control_with_rub_keeps_the_speed_error_within_the_friction_band() {
    // The paper's fig9 rotor and stator, PI-controlled along a ramp 0 -> 3000 rpm in 10 s, so
    // it rubs near the critical speed. The rigid loop's speed error is e = g * (J a - d): the
    // reference acceleration a and the friction torque d act as torque inputs on the impulse
    // response from torque to speed g(t) = e^{-s t} (cos w_d t - s/w_d sin w_d t) / J. So
    // |e| <= ||g||_1 (J a + D), D the largest friction torque mu F_N R_D of the run.
    let mut f = paper_case("fig9-torsion-stiff-rub").expect("case");
    f.solver.end_time_s = 12.0;
    let j = Case::from_file(&f, "t")
        .expect("valid")
        .eom
        .params
        .rigid_inertia_kg_m2();
    let (w_n, zeta): (f64, f64) = (10.0, 0.7);
    let ramp = 10.0;
    f.drive.profile = DriveProfile::PiSpeedControl;
    f.drive.target_speed_rpm = 3000.0;
    f.drive.ramp_time_s = ramp;
    f.drive.proportional_gain_nm_s_per_rad = Some(2.0 * zeta * w_n * j);
    f.drive.integral_gain_nm_per_rad = Some(w_n * w_n * j);
    f.drive.torque_limit_nm = Some(1e3);
    let (rows, s, case) = run(&f);
    let p = &case.eom.params;
    let friction =
        p.stator.expect("stator").friction_coefficient * s.max_normal_force_n * p.disk_radius_m;
    let (sg, w_d) = (zeta * w_n, w_n * (1.0 - zeta * zeta).sqrt());
    let h = 1e-4;
    let l1: f64 = (0..200_000)
        .map(|i| {
            let t = i as f64 * h;
            ((-sg * t).exp() * ((w_d * t).cos() - sg / w_d * (w_d * t).sin())).abs() * h / j
        })
        .sum();
    let a = rpm_to_rad_s(3000.0) / ramp;
    let band = l1 * (j * a + friction);
    let ramp_only = l1 * j * a;
    let reference = |t: f64| rpm_to_rad_s(3000.0) * (t / ramp).min(1.0);
    let worst = rows
        .iter()
        .map(|r| (r.1 - reference(r.0)).abs())
        .fold(0.0, f64::max);
    println!(
        "PI with rub: {} contacts, friction torque up to {friction:.3} N m; speed error at most \
         {worst:.4} rad/s, band {band:.4} rad/s (of which the ramp alone {ramp_only:.4})",
        s.contact_count
    );
    assert!(s.contact_count > 0, "the run must rub");
    assert!(worst <= band, "{worst} > {band}");
}
