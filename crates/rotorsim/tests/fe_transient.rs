//! The finite-element start-up transient against independent numbers: the paper's rotor as a
//! finite-element case (examples/rotors/jeffcott-fe.toml) against the 4-DOF model in its
//! exact-rotation formulation (fig8 without rub, fig9 with the stator), the energy balance,
//! and the modal reduction against the full-order model.

use crate::support::rotors;
use rotors::example_rotor as example;
use rotorsim::case::{paper_case, Case, FeCase, FormulationName};
use rotorsim::fe::transient::{FeStator, FeTransient, Reduction, TransientSpec};
use rotorsim::fe::RotorDescription;
use rotorsim::model::{Drive, FrictionLaw, SpeedProfile, Stator};
use rotorsim::simulate::{run_model, MemorySink, RunControl, RunResult};
use rotorsim::units::rpm_to_rad_s;
use std::path::PathBuf;

/// The two-disk example on 6 elements (disks at nodes 2 and 4, bearings at 0 and 6), so that
/// its full-order run stays a test's length.
fn two_disk_6_elements() -> RotorDescription {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/rotors/two-disk.toml");
    let text = std::fs::read_to_string(path)
        .expect("reads")
        .replace("elements = 12", "elements = 6")
        .replace("node = 4\n", "node = 2\n")
        .replace("node = 8\n", "node = 4\n")
        .replace("node = 12\n", "node = 6\n");
    let cf = rotorsim::case::parse_fe_case_text(&text, "two-disk-6").expect("parses");
    FeCase::from_file(&cf, "two-disk-6").expect("valid").rotor
}

fn ramp(j: f64) -> Drive {
    Drive::InverseDynamics {
        profile: SpeedProfile::Ramp {
            initial_rad_s: 0.0,
            target_rad_s: rpm_to_rad_s(10_000.0),
            ramp_time_s: 20.0,
        },
        rigid_inertia_kg_m2: j,
    }
}

fn paper_stator(clearance_m: f64) -> FeStator {
    FeStator {
        node: 4,
        contact_radius_m: 0.15,
        stator: Stator {
            clearance_m,
            stiffness_n_per_m: 5e8,
            friction_coefficient: 0.2,
            friction_law: FrictionLaw::Paper,
            contact_damping: rotorsim::model::ContactDamping::None,
            centre_offset_m: None,
        },
        support: None,
    }
}

fn run_fe(
    rotor: RotorDescription,
    stators: Vec<FeStator>,
    reduction: Reduction,
    end_time_s: f64,
    rtol: f64,
) -> (RunResult, MemorySink, usize) {
    let probe = FeTransient::new(TransientSpec {
        rotor: rotor.clone(),
        stators: Vec::new(),
        probe_nodes: vec![4],
        drive: ramp(1.0),
        reduction,
        load: None,
        runaway_clearance_multiple: 3.0,
        gravity_m_s2: 0.0,
    })
    .expect("model");
    let j = probe.rigid_inertia_kg_m2();
    let mut model = FeTransient::new(TransientSpec {
        rotor,
        stators,
        probe_nodes: vec![4],
        drive: ramp(j),
        reduction,
        load: None,
        runaway_clearance_multiple: 3.0,
        gravity_m_s2: 0.0,
    })
    .expect("model");
    let settings = rotors::settings(&model, "jeffcott-fe", rtol, end_time_s);
    let mut sink = MemorySink::default();
    let m = model.coordinates();
    let r = run_model(&mut model, &settings, &mut sink, RunControl::default()).expect("run");
    (r, sink, m)
}

fn run_4dof(name: &str) -> RunResult {
    let mut cf = paper_case(name).expect("paper case");
    cf.formulation = FormulationName::ExactRotation;
    let case = Case::from_file(&cf, "built-in").expect("valid");
    let mut sink = MemorySink::default();
    rotorsim::simulate::run(&case, &mut sink, RunControl::default()).expect("run")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn jeffcott_fe_startup_reproduces_the_4dof_fig8_exact_rotation() {
    let reference = run_4dof("fig8-torsion-stiff").summary;
    let (r, _, m) = run_fe(
        example("jeffcott-fe.toml"),
        Vec::new(),
        Reduction::Modal {
            cutoff_rad_s: 10_000.0,
            static_correction: true,
            gyroscopic_correction: true,
        },
        20.0,
        1e-9,
    );
    let s = &r.summary;
    println!(
        "FE ({m} coords): R_max {:e} at {} rpm, psi_max {:e}; 4-DOF: {:e} at {} rpm, psi_max {:e}; steps {} wall {} s",
        s.r_max_m,
        s.speed_at_r_max_rpm,
        s.psi_max_abs_rad,
        reference.r_max_m,
        reference.speed_at_r_max_rpm,
        reference.psi_max_abs_rad,
        s.solver.steps,
        s.wall_time_s
    );
    assert_eq!(s.outcome, "completed", "{}", s.outcome_description);
    assert!(rel(s.r_max_m, reference.r_max_m) < 5e-3, "R_max");
    assert!(
        rel(s.speed_at_r_max_rpm, reference.speed_at_r_max_rpm) < 5e-3,
        "speed at R_max"
    );
    assert!(
        rel(s.psi_max_abs_rad, reference.psi_max_abs_rad) < 1e-2,
        "psi_max"
    );
    let e = &s.energy;
    println!(
        "energy: residual {:e} J, vibration scale {:e} J, bearing {:e}, torsional {:e}",
        e.residual_j,
        e.vibration_scale_j,
        e.term("bearing_dissipated_j"),
        e.term("torsional_dissipated_j")
    );
    assert!(
        e.residual_j.abs() < 1e-6 * e.vibration_scale_j,
        "energy residual {:e} of {:e}",
        e.residual_j,
        e.vibration_scale_j
    );
}

#[test]
fn jeffcott_fe_with_the_fig9_stator_first_touches_when_the_4dof_does() {
    let reference = run_4dof("fig9-torsion-stiff-rub").summary;
    let (r, sink, _) = run_fe(
        example("jeffcott-fe.toml"),
        vec![paper_stator(1.7e-5)],
        Reduction::Modal {
            cutoff_rad_s: 10_000.0,
            static_correction: true,
            gyroscopic_correction: true,
        },
        20.0,
        1e-9,
    );
    let s = &r.summary;
    let (t_fe, t_ref) = (
        s.first_contact_time_s.expect("FE contact"),
        reference.first_contact_time_s.expect("4-DOF contact"),
    );
    println!(
        "first contact FE {t_fe} s, 4-DOF {t_ref} s ({:e} rel); contacts {} vs {}; outcome {} vs {}; residual {:e} of {:e}",
        rel(t_fe, t_ref),
        s.contact_count,
        reference.contact_count,
        s.outcome,
        reference.outcome,
        s.energy.residual_j,
        s.energy.vibration_scale_j
    );
    assert!(rel(t_fe, t_ref) < 1e-3, "first contact {t_fe} vs {t_ref}");
    assert!(s.contact_count > 1);
    // The friction slows the rotor: its work is negative and enters the balance.
    assert!(s.energy.term("friction_work_j") < 0.0);
    assert!(
        s.energy.residual_j.abs() < 1e-6 * s.energy.vibration_scale_j,
        "energy residual {:e} of {:e}",
        s.energy.residual_j,
        s.energy.vibration_scale_j
    );
    assert!(sink.contacts.iter().all(|c| c.stator == 0));
}

/// The two-disk example with a light rub at disk 2 and a 4 s ramp, to just past the first
/// contacts: the modal reduction converges on the full-order model as the cutoff rises.
#[test]
fn modal_reduction_converges_on_the_full_order_model_with_rub() {
    let stator = FeStator {
        node: 2,
        contact_radius_m: 0.14,
        stator: Stator {
            clearance_m: 3e-6,
            stiffness_n_per_m: 1e8,
            friction_coefficient: 0.1,
            friction_law: FrictionLaw::Sliding {
                velocity_scale_m_s: 1e-3,
            },
            contact_damping: rotorsim::model::ContactDamping::None,
            centre_offset_m: None,
        },
        support: None,
    };
    let run = |reduction: Reduction| {
        let rotor = two_disk_6_elements();
        let j = FeTransient::new(TransientSpec {
            rotor: rotor.clone(),
            stators: Vec::new(),
            probe_nodes: vec![2, 4],
            drive: ramp(1.0),
            reduction: Reduction::None,
            load: None,
            runaway_clearance_multiple: 3.0,
            gravity_m_s2: 0.0,
        })
        .expect("model")
        .rigid_inertia_kg_m2();
        let drive = Drive::InverseDynamics {
            profile: SpeedProfile::Ramp {
                initial_rad_s: 0.0,
                target_rad_s: rpm_to_rad_s(10_000.0),
                ramp_time_s: 4.0,
            },
            rigid_inertia_kg_m2: j,
        };
        let mut model = FeTransient::new(TransientSpec {
            rotor,
            stators: vec![stator.clone()],
            probe_nodes: vec![2, 4],
            drive,
            reduction,
            load: None,
            runaway_clearance_multiple: 3.0,
            gravity_m_s2: 0.0,
        })
        .expect("model");
        let settings = rotors::settings(&model, "two-disk-rub", 1e-9, 0.93);
        let mut sink = MemorySink::default();
        let r = run_model(&mut model, &settings, &mut sink, RunControl::default()).expect("run");
        (r.summary, model.coordinates())
    };
    let (full, n) = run(Reduction::None);
    // The top-level R_max is the largest over the probes (here the second, node 4: the
    // stator at node 2 holds the first back), with that probe's time.
    assert!(
        full.probes[1].r_max_m > full.probes[0].r_max_m,
        "{:?}",
        full.probes
    );
    assert_eq!(full.r_max_m.to_bits(), full.probes[1].r_max_m.to_bits());
    assert_eq!(
        full.t_at_r_max_s.to_bits(),
        full.probes[1].t_at_r_max_s.to_bits()
    );
    let t_full = full.first_contact_time_s.expect("contact");
    let mut errors = Vec::new();
    let mut corrected = Vec::new();
    for cutoff in [1_000.0, 3_000.0, 10_000.0] {
        for static_correction in [false, true] {
            let (s, m) = run(Reduction::Modal {
                cutoff_rad_s: cutoff,
                static_correction,
                gyroscopic_correction: static_correction,
            });
            let e_t = rel(s.first_contact_time_s.expect("contact"), t_full);
            let e_r = rel(s.probes[1].r_max_m, full.probes[1].r_max_m);
            println!(
                "cutoff {cutoff} rad/s, correction {static_correction}: {m} of {n} coordinates, first contact error {e_t:e}, R_max(node4) error {e_r:e}, contacts {} vs {}, energy residual {:e} of {:e}, steps {}",
                s.contact_count, full.contact_count, s.energy.residual_j, s.energy.vibration_scale_j, s.solver.steps
            );
            assert!(
                s.energy.residual_j.abs() < 1e-6 * s.energy.vibration_scale_j,
                "energy"
            );
            if static_correction {
                corrected.push((e_t, e_r, s.contact_count));
            } else {
                errors.push((e_t, e_r, s.contact_count));
            }
        }
    }
    println!("full order: {} steps", full.solver.steps);
    // The static correction (the dropped modes' flexibility under the unbalance loads, the
    // dampers and the contact force) cuts the error at every cutoff; at 10 000 rad/s below
    // 1e-6 in both (8.2e-6 and 4.6e-6 without it). Seen red with the damping term's sign
    // flipped and with the unbalance loads' shift left out at the stator node.
    for (c, p) in corrected.iter().zip(&errors) {
        assert!(c.0 < p.0 && c.1 < p.1, "{corrected:?} vs {errors:?}");
        assert_eq!(c.2, full.contact_count);
    }
    assert!(
        corrected[2].0 < 1e-6 && corrected[2].1 < 1e-6,
        "{corrected:?}"
    );
    // 1000 rad/s drops the 2nd bending pair's neighbours: an error of order 1e-3 in the
    // contact time; from 3000 rad/s on it is below 1e-4 and shrinks.
    assert!(
        errors[0].0 > errors[1].0 && errors[1].0 > errors[2].0,
        "{errors:?}"
    );
    assert!(errors[2].0 < 2e-5 && errors[2].1 < 2e-4, "{errors:?}");
    assert_eq!(errors[2].2, full.contact_count);
    assert!(
        full.energy.residual_j.abs() < 1e-6 * full.energy.vibration_scale_j,
        "full-order energy"
    );
}
