//! Issue 11: a field the user wrote (in the file or with `--set`) that the chosen options
//! ignore is named in a warning with its value and the reason; a default never is.

use rotorsim::case::{
    apply_overrides, default_case_template, paper_case, parse_case_text, Case, PAPER_CASES,
};

/// The warnings of a case file text with `--set` overrides.
fn warnings(text: &str, sets: &[&str]) -> Vec<String> {
    let file = parse_case_text(text, "case.toml").expect("parses");
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let file = apply_overrides(&file, &sets, "case.toml").expect("overrides apply");
    Case::from_file(&file, "case.toml").expect("valid").warnings
}

fn ignored(warnings: &[String]) -> Vec<&String> {
    warnings
        .iter()
        .filter(|w| w.contains("is ignored"))
        .collect()
}

fn warns_about(warnings: &[String], field_and_value: &str) -> bool {
    warnings
        .iter()
        .any(|w| w.starts_with(field_and_value) && w.contains("is ignored"))
}

#[test]
fn constant_torque_warns_about_the_target_speed_and_ramp_time_the_user_wrote() {
    let text = "name = \"t\"\n[drive]\nprofile = \"constant-torque\"\ntorque_nm = 2.0\n\
                target_speed_rpm = 5000\nramp_time_s = 3.5\n";
    let w = warnings(text, &[]);
    assert!(warns_about(&w, "drive.target_speed_rpm = 5000"), "{w:?}");
    assert!(warns_about(&w, "drive.ramp_time_s = 3.5"), "{w:?}");
    assert!(w.iter().all(|x| !x.starts_with("drive.torque_nm")), "{w:?}");
}

#[test]
fn constant_torque_is_silent_about_speed_fields_left_at_their_defaults() {
    let text = "name = \"t\"\n[drive]\nprofile = \"constant-torque\"\ntorque_nm = 2.0\n";
    let w = warnings(text, &[]);
    assert!(ignored(&w).is_empty(), "{w:?}");
}

#[test]
fn speed_profiles_warn_about_a_written_torque() {
    for profile in ["ramp", "cycloid", "prescribed-speed"] {
        let text = format!("name = \"t\"\n[drive]\nprofile = \"{profile}\"\ntorque_nm = 7.5\n");
        let w = warnings(&text, &[]);
        assert!(warns_about(&w, "drive.torque_nm = 7.5"), "{profile}: {w:?}");
        assert!(
            w.iter().any(|x| x.contains(&format!("\"{profile}\""))),
            "{profile}: the reason names the profile: {w:?}"
        );
    }
}

#[test]
fn overrides_count_as_written_and_defaults_do_not() {
    let base = "name = \"t\"\n";
    let torque = ["drive.profile=constant-torque", "drive.torque_nm=1.5"];
    assert!(ignored(&warnings(base, &torque)).is_empty());
    let w = warnings(base, &[&torque[..], &["drive.ramp_time_s=4"]].concat());
    assert!(warns_about(&w, "drive.ramp_time_s = 4"), "{w:?}");
    // Written in the file for a ramp, then switched to constant torque on the command line.
    let file = "name = \"t\"\n[drive]\ntarget_speed_rpm = 3000\n";
    let w = warnings(file, &torque);
    assert!(warns_about(&w, "drive.target_speed_rpm = 3000"), "{w:?}");
}

#[test]
fn paper_friction_law_warns_about_a_written_sliding_width() {
    let text =
        "name = \"t\"\n[stator]\nfriction_law = \"paper\"\nsliding_velocity_scale_m_s = 2e-3\n";
    let w = warnings(text, &[]);
    assert!(
        warns_about(&w, "stator.sliding_velocity_scale_m_s = 0.002"),
        "{w:?}"
    );
    let sliding = "name = \"t\"\n[stator]\nsliding_velocity_scale_m_s = 2e-3\n";
    assert!(ignored(&warnings(sliding, &[])).is_empty());
}

#[test]
fn a_fixed_step_with_an_adaptive_method_is_refused_by_name() {
    // Stronger than a warning: an adaptive method given a fixed step is a case error.
    let file = parse_case_text("name = \"t\"\n[solver]\nfixed_step_s = 1e-6\n", "case.toml")
        .expect("parses");
    let err = Case::from_file(&file, "case.toml").expect_err("refused");
    assert!(err.to_string().contains("solver.fixed_step_s"), "{err}");
}

#[test]
fn rk4_warns_about_a_written_max_step() {
    let text = "name = \"t\"\n[solver]\nmethod = \"rk4\"\nfixed_step_s = 1e-5\nmax_step_s = 1e-4\n";
    let w = warnings(text, &[]);
    assert!(warns_about(&w, "solver.max_step_s = 0.0001"), "{w:?}");
}

#[test]
fn stop_rules_without_a_stator_warn_when_written() {
    let text = "name = \"t\"\n[stop]\ndry_whip_contact_s = 0.5\n";
    let w = warnings(text, &[]);
    assert!(warns_about(&w, "stop.dry_whip_contact_s = 0.5"), "{w:?}");
    assert!(
        w.iter()
            .all(|x| !x.starts_with("stop.runaway_clearance_multiple")),
        "{w:?}"
    );
}

#[test]
fn built_in_paper_cases_and_the_template_warn_about_no_ignored_field() {
    for (name, _) in PAPER_CASES {
        let case = Case::from_file(&paper_case(name).expect("case"), "built-in").expect("valid");
        assert!(
            ignored(&case.warnings).is_empty(),
            "{name}: {:?}",
            case.warnings
        );
    }
    assert!(ignored(&warnings(default_case_template(), &[])).is_empty());
}
