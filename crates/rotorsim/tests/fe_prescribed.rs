//! The finite-element start-up under a prescribed rotation (theta(t) imposed, the torque it
//! takes reported as the motor torque): the linear limit against the frequency-domain
//! unbalance response (itself matched to ROSS), and the energy balance of a prescribed run-up
//! with the torque it reports.

use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase};
use rotorsim::fe::transient::{FeTransient, Reduction, TransientSpec};
use rotorsim::fe::{BearingLaw, FeRotor, RotorDescription};
use rotorsim::linear::{unbalance_response, UnbalanceOptions};
use rotorsim::model::{Drive, SpeedProfile};
use rotorsim::simulate::{run_model, MemorySink, RunControl, RunResult, RunSettings};
use std::path::PathBuf;

/// The two-disk example with its bearings' damping raised tenfold (5000 N s/m), so that the
/// start transient of a run at constant speed dies out within a second.
fn damped_two_disk() -> RotorDescription {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/rotors/two-disk.toml");
    let mut rotor = match load_any_case_file(&path).expect("reads") {
        AnyCaseFile::FiniteElement(f) => FeCase::from_file(&f, "two-disk").expect("valid").rotor,
        AnyCaseFile::FourDof(_) => panic!("not a finite-element case"),
    };
    for b in &mut rotor.bearings {
        if let BearingLaw::Constant(c) = &mut b.law {
            c.cxx *= 10.0;
            c.cyy *= 10.0;
        }
    }
    rotor
}

fn run_prescribed(
    rotor: RotorDescription,
    profile: SpeedProfile,
    reduction: Reduction,
    end_time_s: f64,
    probes: Vec<usize>,
) -> (RunResult, MemorySink) {
    let mut model = FeTransient::new(TransientSpec {
        rotor,
        stators: Vec::new(),
        probe_nodes: probes,
        drive: Drive::PrescribedSpeed { profile },
        load: None,
        reduction,
        runaway_clearance_multiple: 3.0,
    })
    .expect("model");
    let settings = RunSettings {
        name: "two-disk-prescribed".into(),
        method: ode::Method::Dop853,
        options: model.ode_options(1e-10),
        end_time_s,
        output_step_s: 1e-3,
        runaway_clearance_multiple: 3.0,
        dry_whip_contact_s: 0.02,
        warnings: Vec::new(),
    };
    let mut sink = MemorySink::default();
    let r = run_model(&mut model, &settings, &mut sink, RunControl::default()).expect("run");
    (r, sink)
}

/// At a constant prescribed speed the orbit settles on the linear unbalance response
/// (K - w^2 M + i w (C + w G)) Q = F: x(t) = Re(Q_x e^{i w t}), theta = w t. Compared over
/// the last 0.2 s of 2 s at both disks and at node 2, at 4000 rpm (above the second critical
/// speed, where the gyroscopic moments matter), on the full-order model: 1.2e-6 of the
/// amplitude. (The modal reduction at its 10 000 rad/s default differs by 6.3e-3 here, at
/// 1e5 rad/s by 8.8e-5: the static flexibility of the dropped modes, docs/fe_transient.md.)
#[test]
fn steady_orbit_at_constant_prescribed_speed_matches_the_unbalance_response() {
    let rotor = damped_two_disk();
    let nodes = [2, 4, 8];
    for rpm in [4000.0] {
        let w = rotorsim::units::rpm_to_rad_s(rpm);
        let linear = unbalance_response(
            &FeRotor::new(rotor.clone()),
            &UnbalanceOptions {
                speeds_rad_s: vec![w],
                probes: nodes.to_vec(),
                operating_rad_s: None,
            },
        )
        .expect("linear response");
        let (r, sink) = run_prescribed(
            rotor.clone(),
            SpeedProfile::Ramp {
                initial_rad_s: w,
                target_rad_s: w,
                ramp_time_s: 0.0,
            },
            Reduction::None,
            2.0,
            nodes.to_vec(),
        );
        assert_eq!(r.summary.outcome, "completed");
        let t = sink.column("t_s").expect("t");
        for (p, &node) in nodes.iter().enumerate() {
            let lr = &linear.probes[p];
            let (ax, px, ay, py) = (
                lr.x_amplitude_m[0],
                lr.x_phase_rad[0],
                lr.y_amplitude_m[0],
                lr.y_phase_rad[0],
            );
            let xs = sink.column(&format!("x_node{node}_m")).expect("x");
            let ys = sink.column(&format!("y_node{node}_m")).expect("y");
            let mut worst: f64 = 0.0;
            for k in 0..t.len() {
                if t[k] < 1.8 {
                    continue;
                }
                let (xl, yl) = (ax * (w * t[k] + px).cos(), ay * (w * t[k] + py).cos());
                worst = worst.max((xs[k] - xl).abs().max((ys[k] - yl).abs()));
            }
            let scale = ax.max(ay);
            println!(
                "{rpm} rpm node {node}: |Q_x| {ax:e} m, worst difference {:e} of it",
                worst / scale
            );
            assert!(
                worst < 1e-4 * scale,
                "{rpm} rpm node {node}: {:e}",
                worst / scale
            );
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
        },
        2.5,
        vec![4, 8],
    );
    let s = &r.summary;
    assert_eq!(s.outcome, "completed");
    let speed = sink.column("speed_rpm").expect("speed");
    let last = *speed.last().expect("rows");
    assert!((last - 3000.0).abs() < 1e-9 * 3000.0, "speed {last} rpm");
    let e = &s.energy;
    println!(
        "motor work {:e} J (rigid 1/2 J w^2 {:e}), residual {:e} of {:e}, bearing {:e}",
        e.motor_work_j,
        0.5 * j * w1 * w1,
        e.residual_j,
        e.vibration_scale_j,
        e.bearing_dissipated_j
    );
    assert!(e.residual_j.abs() < 1e-6 * e.vibration_scale_j);
    // The work beyond the rigid spin energy is what the vibration took.
    let extra = e.motor_work_j - 0.5 * j * w1 * w1;
    let vib = e.kinetic_j - 0.5 * j * w1 * w1 + e.strain_j + e.dissipated_j;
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
