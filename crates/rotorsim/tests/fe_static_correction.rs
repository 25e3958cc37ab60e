//! The modal reduction's static (residual-flexibility) correction against independent numbers:
//! the static deflection of the two-disk rotor pressed by a stator, against the full
//! stiffness matrix solved directly (K^-1 f with faer, no eigenvectors); and the contact
//! force's work on the unbalance's residual shift (`residual_flexibility_work_j`), made large
//! enough on a spinning pressed rotor that the energy balance cannot close without it.

use crate::support::rotors;
use faer::linalg::solvers::Solve;
use faer::Mat;
use rotorsim::fe::transient::{FeStator, FeTransient, Reduction, TransientSpec};
use rotorsim::fe::{dof, FeRotor, RotorDescription};
use rotorsim::model::{ContactDamping, Drive, FrictionLaw, SpeedProfile, Stator};
use rotorsim::simulate::{run_model, MemorySink, RunControl, RunResult, RunSettings};

/// The stator's node (the first disk), the other probed node (the second disk).
const NODE: usize = 4;
const OTHER: usize = 8;
/// The stator: clearance (m), contact stiffness (N/m), and how far its offset centre presses
/// into the node at rest (m).
const CLEARANCE: f64 = 1e-5;
const KS: f64 = 1e8;
const PRELOAD: f64 = 2e-5;
/// A cutoff low enough that the dropped modes carry a visible share of the disk's static
/// compliance (rad/s).
const CUTOFF: f64 = 2_000.0;

/// The damped two-disk rotor (tests/support/rotors.rs), unbalance scaled by `unbalance_scale`.
fn damped_two_disk(unbalance_scale: f64) -> RotorDescription {
    let mut rotor = rotors::damped_two_disk();
    for d in &mut rotor.disks {
        d.unbalance_kg_m *= unbalance_scale;
    }
    rotor
}

/// A frictionless stator at `NODE` whose centre sits at x = -(CLEARANCE + PRELOAD): at rest
/// the node is PRELOAD inside the contact, which pushes it towards -x.
fn pressing_stator() -> FeStator {
    FeStator {
        node: NODE,
        contact_radius_m: 0.14,
        stator: Stator {
            clearance_m: CLEARANCE,
            stiffness_n_per_m: KS,
            friction_coefficient: 0.0,
            friction_law: FrictionLaw::Paper,
            contact_damping: ContactDamping::None,
            centre_offset_m: Some([-(CLEARANCE + PRELOAD), 0.0]),
        },
        support: None,
    }
}

fn run_pressed(
    rotor: RotorDescription,
    speed_rad_s: f64,
    reduction: Reduction,
    end_time_s: f64,
) -> (RunResult, MemorySink) {
    let mut model = FeTransient::new(TransientSpec {
        rotor,
        stators: vec![pressing_stator()],
        probe_nodes: vec![NODE, OTHER],
        drive: Drive::PrescribedSpeed {
            profile: SpeedProfile::Ramp {
                initial_rad_s: speed_rad_s,
                target_rad_s: speed_rad_s,
                ramp_time_s: 0.0,
            },
        },
        load: None,
        reduction,
        runaway_clearance_multiple: 1e3,
        gravity_m_s2: 0.0,
    })
    .expect("model");
    let settings = RunSettings {
        // The contact stays closed by design: neither stop rule may end the run.
        runaway_clearance_multiple: 1e3,
        dry_whip_contact_s: 1e3,
        ..rotors::settings(&model, "two-disk-pressed", 1e-10, end_time_s)
    };
    let mut sink = MemorySink::default();
    // Started from rest as a given state, so that the driver closes the contact it starts in.
    let control = RunControl {
        initial_state: Some(rotorsim::interface::Model::initial_state(&model)),
        ..RunControl::default()
    };
    let r = run_model(&mut model, &settings, &mut sink, control).expect("run");
    (r, sink)
}

/// The static compliance of the lateral x DOF of `node` to a force at NODE's x (m/N), from the
/// full stiffness at rest solved directly: the lateral block of K (torsion does not couple
/// with bending at rest), K u = e_NODE,x.
fn compliance_from_k_m_per_n(rotor: &RotorDescription, nodes: &[usize]) -> Vec<f64> {
    let fe = FeRotor::new(rotor.clone());
    let k = fe.stiffness(0.0);
    let lat: Vec<usize> = (0..fe.dofs()).filter(|&i| !fe.is_torsional(i)).collect();
    let n = lat.len();
    let kr = Mat::<f64>::from_fn(n, n, |a, b| k[(lat[a], lat[b])]);
    let at = |node: usize| {
        let i = dof::index(node, dof::X);
        lat.iter().position(|&j| j == i).expect("lateral")
    };
    let f = Mat::<f64>::from_fn(n, 1, |a, _| f64::from(u8::from(a == at(NODE))));
    let u = kr.partial_piv_lu().solve(&f);
    nodes.iter().map(|&node| u[(at(node), 0)]).collect()
}

/// What a reduced run's pressed equilibrium gives: x at NODE and OTHER (m) and the normal
/// force (N), the last row's; and the largest change of NODE's x over the last 0.2 s (m).
fn pressed_equilibrium(static_correction: bool) -> ([f64; 3], f64) {
    let (r, sink) = run_pressed(
        damped_two_disk(0.0),
        0.0,
        Reduction::Modal {
            cutoff_rad_s: CUTOFF,
            static_correction,
            gyroscopic_correction: static_correction,
        },
        1.5,
    );
    assert_eq!(r.summary.outcome, "completed");
    let last = |name: &str| *sink.column(name).expect(name).last().expect("rows");
    let t = sink.column("t_s").expect("t");
    let x4 = sink.column(&format!("x_node{NODE}_m")).expect("x");
    let end = *t.last().expect("rows");
    let window: Vec<f64> = t
        .iter()
        .zip(&x4)
        .filter(|(t, _)| **t > end - 0.2)
        .map(|(_, x)| *x)
        .collect();
    let spread = window.iter().copied().fold(f64::MIN, f64::max)
        - window.iter().copied().fold(f64::MAX, f64::min);
    (
        [
            last(&format!("x_node{NODE}_m")),
            last(&format!("x_node{OTHER}_m")),
            last(&format!("normal_force_stator0_node{NODE}_n")),
        ],
        spread,
    )
}

/// The two-disk rotor at rest, pressed at its first disk by a stiff (1e8 N/m) frictionless
/// stator 2e-5 m deep: its static equilibrium is that of one spring k_s in series with the
/// shaft's compliance c = (K^-1)_44 at the disk, F = k_s d / (1 + k_s c), x_4 = -c F and, at
/// the other disk, x_8 = -(K^-1)_84 F, K the full stiffness at rest solved directly. The
/// reduced model at a 2000 rad/s cutoff (10 of 65 coordinates; the dropped modes carry
/// 1.3e-4 of c) settles on it to 7.6e-13 with the static correction (the contact in series
/// with the residual compliance rho, the probes shifted by rho F and R_84 F), 1.3e-4 without
/// (tolerance 1e-9).
#[test]
fn pressed_rotor_settles_on_the_static_deflection_of_the_full_stiffness() {
    let c = compliance_from_k_m_per_n(&damped_two_disk(0.0), &[NODE, OTHER]);
    let force = KS * PRELOAD / (1.0 + KS * c[0]);
    let expected = [-c[0] * force, -c[1] * force, force];
    println!(
        "K^-1: c44 {:e}, c84 {:e} m/N; F {force:e} N, x4 {:e}, x8 {:e} m",
        c[0], c[1], expected[0], expected[1]
    );
    let error = |got: [f64; 3]| {
        (0..3)
            .map(|i| (got[i] - expected[i]).abs() / expected[i].abs())
            .fold(0.0, f64::max)
    };
    let (corrected, spread) = pressed_equilibrium(true);
    let (plain, _) = pressed_equilibrium(false);
    println!("corrected {corrected:?} (settled to {spread:e} m), plain {plain:?}");
    let (ec, ep) = (error(corrected), error(plain));
    println!("worst relative error: corrected {ec:e}, plain {ep:e}");
    assert!(
        spread < 1e-9 * expected[0].abs(),
        "still moving: {spread:e} m"
    );
    assert!(ec < 1e-9, "corrected {ec:e}");
    // The premise: without the correction the same check fails by far.
    assert!(ep > 1e3 * 1e-9, "plain {ep:e}");
}

/// The pressed rotor of the test above, spinning at a prescribed 200 rad/s with the example's
/// unbalance, at a 1000 rad/s cutoff (the dropped modes carry 2.4e-3 of the disk's
/// compliance). Released from rest undeflected, the node bounces on the stiff stator (forces
/// up to 1.5 kN) while the unbalance's load moves it by R f_u, turning with the rotor, and the
/// bearings' damping force by its own residual: the normal force works on that shift, W =
/// integral F_N n . d/dt(shift) dt. The energy audit (the independent number: kinetic and
/// strain energy from the state against the audited works) closes only with W booked: W is
/// 0.64 of the vibration scale, the residual 2.4e-11 of it. So dropping the slot's power (or
/// flipping its sign) leaves a residual 1e5 times the audit's tolerance of 1e-6.
#[test]
fn residual_flexibility_work_closes_the_audit_of_a_spinning_pressed_rotor() {
    let speed = 200.0;
    // 7.5 turns: the unbalance's shift at the end opposite to the start's.
    let end = 15.0 * std::f64::consts::PI / speed;
    let (r, sink) = run_pressed(
        damped_two_disk(1.0),
        speed,
        Reduction::Modal {
            cutoff_rad_s: 1000.0,
            static_correction: true,
            gyroscopic_correction: true,
        },
        end,
    );
    let s = &r.summary;
    assert_eq!(s.outcome, "completed");
    let force = sink
        .column(&format!("normal_force_stator0_node{NODE}_n"))
        .expect("force");
    let fmax = force.iter().copied().fold(0.0, f64::max);
    let e = &s.energy;
    let w = e
        .get("residual_flexibility_work_j")
        .expect("a residual-work slot");
    let scale = e.vibration_scale_j;
    println!(
        "normal force up to {fmax} N, {} contacts; residual {:e} J of a {scale:e} J scale; \
         residual-flexibility work {w:e} J ({:e} of the scale)",
        s.contact_count,
        e.residual_j,
        w.abs() / scale
    );
    assert!(fmax > 0.0, "no contact");
    assert!(
        e.residual_j.abs() < 1e-6 * scale,
        "residual {:e} J",
        e.residual_j
    );
    // Dropping the term would leave a residual a thousand times the tolerance at least.
    assert!(w.abs() > 1e-3 * scale, "the term is only {w:e} J");
}
