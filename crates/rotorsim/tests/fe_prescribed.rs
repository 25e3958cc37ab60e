//! The finite-element start-up under a prescribed rotation (theta(t) imposed, the torque it
//! takes reported as the motor torque): the linear limit against the frequency-domain
//! unbalance response (itself matched to ROSS), and the energy balance of a prescribed run-up
//! with the torque it reports.

use crate::support::rotors;
use crate::support::steady;
use rotors::damped_two_disk;
use rotorsim::fe::transient::{FeTransient, Reduction, TransientSpec};
use rotorsim::fe::{FeRotor, RotorDescription};
use rotorsim::model::{Drive, SpeedProfile};
use rotorsim::simulate::{run_model, MemorySink, RunControl, RunResult};

fn run_prescribed(
    rotor: RotorDescription,
    profile: SpeedProfile,
    reduction: Reduction,
    end_time_s: f64,
    probes: Vec<usize>,
    gyroscopic_residual: bool,
) -> (RunResult, MemorySink) {
    let mut model = FeTransient::new(TransientSpec {
        rotor,
        stators: Vec::new(),
        probe_nodes: probes,
        drive: Drive::PrescribedSpeed { profile },
        load: None,
        reduction: reduction.with_gyroscopic_correction(gyroscopic_residual),
        runaway_clearance_multiple: 3.0,
        gravity_m_s2: 0.0,
    })
    .expect("model");
    let settings = rotors::settings(&model, "two-disk-prescribed", 1e-10, end_time_s);
    let mut sink = MemorySink::default();
    let r = run_model(&mut model, &settings, &mut sink, RunControl::default()).expect("run");
    (r, sink)
}

/// The worst difference, over the last 0.2 s of 2 s at a constant prescribed `rpm`, between
/// the damped two-disk rotor's orbit at `nodes` and the linear unbalance response, relative
/// to each node's amplitude (support/steady.rs); and the run's steps.
fn steady_orbit_error(rpm: f64, reduction: Reduction, nodes: &[usize]) -> (f64, u64) {
    let rotor = damped_two_disk();
    let run = steady::SteadyRun {
        rotor: &rotor,
        rpm,
        nodes,
        end_time_s: 2.0,
        window_s: 0.2,
    };
    steady::steady_orbit_error(&run, reduction, |m| m)
}

/// At a constant prescribed speed the orbit settles on the linear unbalance response. On the
/// full-order model at 4000 rpm (above the second critical speed, where the gyroscopic
/// moments matter), at both disks and at node 2: 1.2e-6 of the amplitude. Slow (about a
/// minute): the reduced-order test below is the one CI runs; `cargo test -- --ignored`.
#[test]
#[ignore]
fn steady_orbit_at_constant_prescribed_speed_matches_the_unbalance_response() {
    let (e, _) = steady_orbit_error(4000.0, Reduction::None, &[2, 4, 8]);
    println!("full order, 4000 rpm: worst difference {e:e} of the amplitude");
    assert!(e < 1e-4, "{e:e}");
}

/// The same at the default reduction (10 000 rad/s, 20 of 65 coordinates, static correction
/// on with the dropped modes' feedback, gyroscopic residual off): within 3.9e-5 of the
/// unbalance response (tolerance 1e-4, the target), 6.3e-3 without the static
/// correction (the dropped modes' flexibility under the bearing dampers, which this rotor's
/// raised damping makes large; docs/fe_transient.md). Seen red with the feedback off (2.0e-4:
/// the gyroscopic moments and the loads' rate acting on the residual), with the damping
/// term's sign flipped (1.2e-2) and with the correction's damping term left out (6.2e-3).
#[test]
fn static_correction_brings_the_reduced_steady_orbit_onto_the_unbalance_response() {
    let reduction = |static_correction| Reduction::Modal {
        cutoff_rad_s: 10_000.0,
        static_correction,
        gyroscopic_correction: false,
    };
    let (corrected, _) = steady_orbit_error(4000.0, reduction(true), &[2, 4, 8]);
    let (plain, _) = steady_orbit_error(4000.0, reduction(false), &[2, 4, 8]);
    println!("4000 rpm, cutoff 10 000 rad/s: worst difference {corrected:e} corrected, {plain:e} without");
    assert!(corrected < 1e-4, "corrected {corrected:e}");
    assert!(plain > 10.0 * corrected, "{plain:e} vs {corrected:e}");
}

/// The error against the cutoff, with and without the correction, for the docs' table
/// (`cargo test --release --test integration fe_prescribed -- --ignored --nocapture cutoff_table`).
#[test]
#[ignore]
fn steady_orbit_error_against_the_cutoff_table() {
    for rpm in [4000.0, 9000.0] {
        for cutoff in [2_000.0, 3_000.0, 10_000.0, 30_000.0] {
            for (static_correction, gyroscopic, feedback) in [
                (false, false, false),
                (true, false, false),
                (true, false, true),
                (true, true, true),
            ] {
                let reduction = Reduction::Modal {
                    cutoff_rad_s: cutoff,
                    static_correction,
                    gyroscopic_correction: gyroscopic,
                };
                let rotor = damped_two_disk();
                let run = steady::SteadyRun {
                    rotor: &rotor,
                    rpm,
                    nodes: &[2, 4, 8],
                    end_time_s: 2.0,
                    window_s: 0.2,
                };
                let (e, steps) = steady::steady_orbit_error(&run, reduction, |m| {
                    if feedback {
                        m
                    } else {
                        m.without_residual_feedback()
                    }
                });
                println!("{rpm} rpm cutoff {cutoff} correction {static_correction} gyroscopic residual {gyroscopic} feedback {feedback}: {e:e} ({steps} steps)");
            }
        }
    }
}

/// A prescribed run-up through the first critical speed: the motor torque it reports is the
/// torque the rotation takes, and its work closes the energy balance (kinetic and strain
/// energy from the state, dissipation by quadrature) to 1e-6 of the vibration; the torque
/// exceeds the rigid rotor's J a by the vibration's reaction.
#[test]
fn prescribed_run_up_reports_the_torque_that_closes_the_energy_balance() {
    let rotor = damped_two_disk();
    let j = rotorsim::fe::transient::rigid_inertia_kg_m2(&FeRotor::new(rotor.clone()));
    let (w1, ramp) = (rotorsim::units::rpm_to_rad_s(3000.0), 2.0);
    let (r, sink) = run_prescribed(
        rotor,
        SpeedProfile::Ramp {
            initial_rad_s: 0.0,
            target_rad_s: w1,
            ramp_time_s: ramp,
        },
        Reduction::Modal {
            cutoff_rad_s: 10_000.0,
            static_correction: true,
            gyroscopic_correction: false,
        },
        2.5,
        vec![4, 8],
        true,
    );
    let s = &r.summary;
    assert_eq!(s.outcome, "completed");
    let speed = sink.column("speed_rpm").expect("speed");
    let last = *speed.last().expect("rows");
    assert!((last - 3000.0).abs() < 1e-9 * 3000.0, "speed {last} rpm");
    let e = &s.energy;
    println!(
        "motor work {:e} J (rigid 1/2 J w^2 {:e}), residual {:e} of {:e}, bearing {:e}",
        e.term("motor_work_j"),
        0.5 * j * w1 * w1,
        e.residual_j,
        e.vibration_scale_j,
        e.term("bearing_dissipated_j")
    );
    assert!(e.residual_j.abs() < 1e-6 * e.vibration_scale_j);
    // The work beyond the rigid spin energy is what the vibration took.
    let extra = e.term("motor_work_j") - 0.5 * j * w1 * w1;
    let vib = e.term("kinetic_j") - 0.5 * j * w1 * w1 + e.term("strain_j") + e.dissipated_j();
    assert!(
        extra > 0.0 && (extra - vib).abs() < 1e-3 * vib,
        "{extra:e} vs {vib:e}"
    );
    let torque = sink.column("motor_torque_nm").expect("torque");
    let t = sink.column("t_s").expect("t");
    let on_ramp: Vec<f64> = t
        .iter()
        .zip(&torque)
        .filter(|(t, _)| **t > 0.1 && **t < ramp - 0.1)
        .map(|(_, q)| *q)
        .collect();
    let rigid = j * w1 / ramp;
    let mean = on_ramp.iter().sum::<f64>() / on_ramp.len() as f64;
    println!("mean torque on the ramp {mean} N m, J a = {rigid} N m");
    assert!((mean - rigid).abs() < 1e-2 * rigid);
}

/// The residual flexibility the static correction adds is what the dropped modes carry: the
/// kept modes' sum phi^2 / omega^2 plus it is the static compliance, here (K^-1)_ii from the
/// full stiffness at rest solved directly (faer's LU of the lateral block, no eigenvectors:
/// bending does not couple with torsion at rest), at a disk's x and tilt, for two cutoffs.
/// At the 2000 rad/s cutoff the residual is 1.3e-4 of the compliance at x and 0.21 at the
/// tilt. Measured within 7.3e-12 of K^-1 (tolerance 1e-10), and within 1e-12 of the same
/// eigen-decomposition's sum over every mode. Seen red against K^-1 with the lowest dropped
/// mode left out of the residual (1.4e-8 at x), and with every frequency 1e-6 high (2e-6):
/// an error of the eigen-decomposition itself, which the check against its own full modal
/// sum cannot see.
#[test]
fn residual_flexibility_completes_the_kept_modes_to_the_static_compliance() {
    let basis = |cutoff_rad_s: f64| two_disk_basis(cutoff_rad_s, true);
    // Kept and residual compliance at FE DOF `dof` of node 4. The kept sum is taken from the
    // uncorrected basis: the corrected one re-diagonalises its modes against the damping's
    // mass correction, so its frequencies are no longer the stiffness's alone.
    let compliance = |b: &rotorsim::fe::transient::Basis, dof: usize| {
        let i = b.q_index(rotorsim::fe::dof::index(4, dof)).expect("q");
        let kept: f64 = (0..b.m)
            .map(|j| b.row(i)[j].powi(2) / b.frequencies_rad_s[j].powi(2))
            .sum();
        (kept, b.residual_flexibility(i, i))
    };
    let all = basis(1e12);
    assert_eq!(all.n_dropped, 0);
    let static_compliance = static_compliance_from_k(&damped_two_disk(), 4);
    for (dof, direct) in [
        (rotorsim::fe::dof::X, static_compliance[0]),
        (rotorsim::fe::dof::ALPHA, static_compliance[1]),
    ] {
        let (modal_sum, _) = compliance(&all, dof);
        for cutoff in [2_000.0, 10_000.0] {
            let (_, res) = compliance(&basis(cutoff), dof);
            let (kept, res0) = compliance(&two_disk_basis(cutoff, false), dof);
            assert!(res0.abs() < f64::MIN_POSITIVE, "{res0:e}");
            let error = (kept + res - direct).abs() / direct;
            println!(
                "cutoff {cutoff}, dof {dof}: kept {kept:e} + residual {res:e} vs K^-1 {direct:e} \
                 ({error:e}), vs every mode's sum {modal_sum:e}"
            );
            assert!(res > 0.0);
            // Against the direct solve (independent of the eigenvectors)...
            assert!(error < 1e-10, "{kept:e} + {res:e} vs {direct:e}: {error:e}");
            // ...and, tighter, against the same decomposition's sum over every mode.
            assert!(
                (kept + res - modal_sum).abs() < 1e-12 * modal_sum,
                "{kept:e} + {res:e} vs {modal_sum:e}"
            );
        }
    }
}

/// (K^-1)_ii at `node`'s x and tilt alpha (m/N, rad/(N m)): the lateral block of the full
/// stiffness at rest, factored and solved for unit loads there.
fn static_compliance_from_k(rotor: &RotorDescription, node: usize) -> [f64; 2] {
    use faer::linalg::solvers::Solve;
    use rotorsim::fe::dof;
    let fe = FeRotor::new(rotor.clone());
    let k = fe.stiffness(0.0);
    let lat: Vec<usize> = (0..fe.dofs()).filter(|&i| !fe.is_torsional(i)).collect();
    let n = lat.len();
    let kr = faer::Mat::<f64>::from_fn(n, n, |a, b| k[(lat[a], lat[b])]);
    let lu = kr.partial_piv_lu();
    [dof::X, dof::ALPHA].map(|d| {
        let at = lat
            .iter()
            .position(|&j| j == dof::index(node, d))
            .expect("lateral");
        let f = faer::Mat::<f64>::from_fn(n, 1, |a, _| f64::from(u8::from(a == at)));
        lu.solve(&f)[(at, 0)]
    })
}

/// The damped two-disk rotor's basis at `cutoff_rad_s`, with or without the static correction.
fn two_disk_basis(cutoff_rad_s: f64, static_correction: bool) -> rotorsim::fe::transient::Basis {
    FeTransient::new(TransientSpec {
        rotor: damped_two_disk(),
        stators: Vec::new(),
        probe_nodes: vec![4],
        drive: Drive::PrescribedSpeed {
            profile: SpeedProfile::Ramp {
                initial_rad_s: 100.0,
                target_rad_s: 100.0,
                ramp_time_s: 0.0,
            },
        },
        load: None,
        reduction: Reduction::Modal {
            cutoff_rad_s,
            static_correction,
            gyroscopic_correction: false,
        },
        runaway_clearance_multiple: 3.0,
        gravity_m_s2: 0.0,
    })
    .expect("model")
    .basis()
    .clone()
}
