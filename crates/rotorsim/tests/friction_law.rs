//! The two friction laws: eq (24) as printed, which opposes forward sliding always, and the
//! sliding law, which opposes the actual sliding velocity at the contact point.

use rotorsim::case::{paper_case, Case, CaseFile, FrictionLawName};
use rotorsim::simulate::{self, MemorySink, RunControl, Sample, Summary};
use rotorsim::units::rpm_to_rad_s;

fn run(f: &CaseFile) -> (Summary, MemorySink) {
    let case = Case::from_file(f, "test").expect("valid");
    let mut sink = MemorySink::default();
    let s = simulate::run(&case, &mut sink, RunControl::default())
        .expect("run")
        .summary;
    (s, sink)
}

fn fig9_with(law: FrictionLawName) -> CaseFile {
    let mut f = paper_case("fig9-torsion-stiff-rub").expect("case");
    let st = f.stator.as_mut().expect("stator");
    st.friction_law = law;
    st.sliding_velocity_scale_m_s = 1e-2;
    f
}

/// Friction force on the rim along -(forward tangent) times the sliding velocity, from a
/// recorded row: F_t = -T_F / R_D, v_rel = R_D (theta' + psi') + (X Y' - Y X') / R.
fn friction_times_sliding(r: &Sample, disk_radius_m: f64) -> f64 {
    let f_t = -r.friction_torque_nm / disk_radius_m;
    let v_rel = disk_radius_m * (rpm_to_rad_s(r.speed_rpm) + r.psi_dot_rad_s)
        + (r.x_m * r.y_dot_m_s - r.y_m * r.x_dot_m_s) / r.r_m;
    f_t * v_rel
}

#[test]
fn sliding_law_equals_the_paper_law_while_the_rim_slides_forward() {
    let (paper, paper_rows) = run(&fig9_with(FrictionLawName::Paper));
    let (sliding, sliding_rows) = run(&fig9_with(FrictionLawName::Sliding));
    assert!(
        paper.contact_count > 100,
        "{} contacts",
        paper.contact_count
    );
    assert_eq!(paper.outcome, sliding.outcome);
    assert_eq!(paper.contact_count, sliding.contact_count);
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    assert!(rel(sliding.r_max_m, paper.r_max_m) < 1e-12);
    assert!(
        rel(
            sliding.energy.term("friction_work_j"),
            paper.energy.term("friction_work_j")
        ) < 1e-12
    );
    assert_eq!(paper_rows.samples().len(), sliding_rows.samples().len());
    assert!(paper.warnings.iter().all(|w| !w.contains("v_rel < 0")));
}

#[test]
fn sliding_law_never_does_positive_work_when_the_sliding_reverses() {
    // Past the dry-whip stop the rim's sliding reverses (about 5.2 s): eq (24) as printed then
    // drives the rotor, the sliding law still brakes the sliding.
    let raised = |law| {
        let mut f = fig9_with(law);
        f.stop.dry_whip_contact_s = 100.0;
        f.stop.runaway_clearance_multiple = 1000.0;
        f.solver.end_time_s = 5.3;
        f
    };
    let disk_radius = paper_case("fig9-torsion-stiff-rub")
        .expect("case")
        .rotor
        .disk_radius_m;
    let (paper, paper_rows) = run(&raised(FrictionLawName::Paper));
    let (sliding, sliding_rows) = run(&raised(FrictionLawName::Sliding));
    let reversed = |rows: &MemorySink| {
        rows.samples()
            .iter()
            .filter(|r| r.in_contact && friction_times_sliding(r, disk_radius) < 0.0)
            .count()
    };
    assert!(
        reversed(&paper_rows) > 0,
        "the paper's law must push the rim along"
    );
    assert!(
        paper.warnings.iter().any(|w| w.contains("v_rel < 0")),
        "{:?}",
        paper.warnings
    );
    assert_eq!(reversed(&sliding_rows), 0, "sliding law did positive work");
    assert!(sliding.warnings.iter().all(|w| !w.contains("v_rel < 0")));
    // Both balances close; the sliding law's friction only ever removes energy.
    for s in [&paper, &sliding] {
        let smallest = s.energy.smallest_audited_term_j().expect("terms");
        assert!(
            s.energy.residual_j.abs() < 1e-2 * smallest,
            "{}",
            s.energy.residual_j
        );
    }
    assert!(sliding.energy.term("friction_work_j") < 0.0);
}

#[test]
fn a_stator_table_without_a_friction_law_gets_the_sliding_law() {
    let text = "name = \"x\"\n[stator]\nclearance_m = 2e-5\n";
    let f = rotorsim::case::parse_case_text(text, "x.toml").expect("parses");
    assert_eq!(
        f.stator.expect("stator").friction_law,
        FrictionLawName::Sliding
    );
    for (name, _) in rotorsim::case::PAPER_CASES {
        if let Some(st) = paper_case(name).expect("case").stator {
            assert_eq!(st.friction_law, FrictionLawName::Paper, "{name}");
        }
    }
}
