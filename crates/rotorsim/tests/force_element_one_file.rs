//! A new force element is one file: this one, defined outside the library. A linear
//! spring-damper to ground with its own ledger term, registered as the case-file kind
//! `test-ground-spring` (its schema entry), run through `run`, `modes` and `campbell` on a
//! finite-element rotor and compared with the same spring typed as `[[bearing]]`
//! coefficients. Nothing in the library names it.

use rotorsim::case::{AnyCase, AnyCaseFile};
use rotorsim::elements::{
    register_kind, ElementKind, ElementTerm, ForceElement, KindError, Station,
};
use rotorsim::fe::Coefficients;
use rotorsim::interface::TermRole;
use rotorsim::linear::{campbell, modes_at, CampbellOptions};
use rotorsim::simulate::{run_case, MemorySink, RunControl, RunResult};
use serde::Deserialize;
use std::sync::Arc;

/// An isotropic spring and damper from a node to the ground.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct GroundSpring {
    node: usize,
    stiffness_n_per_m: f64,
    damping_n_s_per_m: f64,
}

impl ForceElement for GroundSpring {
    fn node(&self) -> usize {
        self.node
    }
    fn coefficients(&self, _speed_rad_s: f64) -> Coefficients {
        Coefficients {
            kxx: self.stiffness_n_per_m,
            kyy: self.stiffness_n_per_m,
            cxx: self.damping_n_s_per_m,
            cyy: self.damping_n_s_per_m,
            ..Coefficients::default()
        }
    }
    fn depends_on_speed(&self) -> bool {
        false
    }
    fn force_n(&self, s: &Station, _speed_rad_s: f64) -> [f64; 2] {
        let (k, c) = (self.stiffness_n_per_m, self.damping_n_s_per_m);
        [-k * s.x_m - c * s.x_dot_m_s, -k * s.y_m - c * s.y_dot_m_s]
    }
    fn ledger_terms(&self) -> Vec<ElementTerm> {
        vec![ElementTerm {
            key: format!("ground_spring{}_dissipated_j", self.node),
            role: TermRole::Dissipated,
        }]
    }
    fn term_powers_w(&self, s: &Station, _speed_rad_s: f64, out: &mut [f64]) {
        out[0] = self.damping_n_s_per_m * (s.x_dot_m_s.powi(2) + s.y_dot_m_s.powi(2));
    }
    fn potential_energy_j(&self, s: &Station) -> f64 {
        0.5 * self.stiffness_n_per_m * (s.x_m.powi(2) + s.y_m.powi(2))
    }
}

/// Its schema entry: the kind's name and its builder from the `[[element]]` table.
fn register() {
    register_kind(ElementKind {
        name: "test-ground-spring",
        build: |table| {
            let e: GroundSpring = toml::Value::Table(table.clone())
                .try_into()
                .map_err(KindError::entry)?;
            if !(e.stiffness_n_per_m >= 0.0 && e.stiffness_n_per_m.is_finite()) {
                return Err(KindError::new(
                    "stiffness_n_per_m",
                    e.stiffness_n_per_m,
                    "must be a finite number >= 0 (N/m)",
                ));
            }
            Ok(Arc::new(e))
        },
    });
}

const K: f64 = 2.0e5;
const C: f64 = 60.0;

/// jeffcott-fe with a probe at node 2 and a start-up through its first critical speed
/// (1800 rpm with the spring) in 1.2 s, plus `extra`.
fn case_text(extra: &str) -> String {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/rotors/jeffcott-fe.toml"
    ))
    .expect("example");
    format!(
        "{base}\n[[probe]]\nnode = 2\n\n[[probe]]\nnode = 4\n\n[solver]\nend_time_s = 1.2\nrtol = 1e-12\n\n[drive]\nprofile = \"constant-torque\"\ntorque_nm = 150.0\n\n{extra}"
    )
}

fn as_element() -> String {
    case_text(&format!(
        "[[element]]\nkind = \"test-ground-spring\"\nnode = 2\nstiffness_n_per_m = {K:e}\ndamping_n_s_per_m = {C:e}\n"
    ))
}

fn as_bearing() -> String {
    case_text(&format!(
        "[[bearing]]\nnode = 2\nkxx_n_per_m = {K:e}\nkyy_n_per_m = {K:e}\ncxx_n_s_per_m = {C:e}\ncyy_n_s_per_m = {C:e}\n"
    ))
}

fn file(text: &str) -> AnyCaseFile {
    register();
    AnyCaseFile::parse_text(text, "test.toml").expect("parses")
}

fn run(text: &str) -> (RunResult, MemorySink) {
    let case: AnyCase = file(text).validate("test.toml").expect("valid");
    let mut sink = MemorySink::default();
    let res = run_case(&case, &mut sink, RunControl::default()).expect("runs");
    (res, sink)
}

fn linear(text: &str) -> rotorsim::linear::AnyLinearRotor {
    rotorsim::linear::AnyLinearRotor::of_file(&file(text), "test.toml")
        .expect("linear")
        .0
}

#[test]
fn the_element_is_read_from_its_schema_entry_and_refused_by_field() {
    register();
    let bad = as_element().replace(
        &format!("stiffness_n_per_m = {K:e}"),
        "stiffness_n_per_m = -1.0",
    );
    let e = file(&bad).validate("test.toml").expect_err("refused");
    let msg = e.to_string();
    assert!(
        msg.contains("element[0].stiffness_n_per_m") && msg.contains("-1"),
        "{msg}"
    );
    let typo = as_element().replace("damping_n_s_per_m", "damping_ns_per_m");
    let msg = file(&typo)
        .validate("test.toml")
        .expect_err("refused")
        .to_string();
    assert!(
        msg.contains("element[0]") && msg.contains("damping_ns_per_m"),
        "{msg}"
    );
    let unknown = as_element().replace("test-ground-spring", "test-ground-sprung");
    let msg = file(&unknown)
        .validate("test.toml")
        .expect_err("refused")
        .to_string();
    assert!(
        msg.contains("element[0].kind") && msg.contains("\"test-ground-spring\""),
        "{msg}"
    );
    let off = as_element().replace("node = 2\nstiffness", "node = 99\nstiffness");
    let msg = file(&off)
        .validate("test.toml")
        .expect_err("refused")
        .to_string();
    assert!(
        msg.contains("element[0].node") && msg.contains("99"),
        "{msg}"
    );
}

#[test]
fn modes_and_campbell_equal_the_spring_typed_as_bearing_coefficients() {
    let (a, b) = (linear(&as_element()), linear(&as_bearing()));
    let w = 300.0;
    let (ma, mb) = (
        modes_at(a.rotor(), w).expect("modes"),
        modes_at(b.rotor(), w).expect("modes"),
    );
    assert_eq!(ma.len(), mb.len());
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs().max(1e-300);
    let mut worst: f64 = 0.0;
    for (x, y) in ma.iter().zip(&mb).take(12) {
        worst = worst
            .max(rel(x.eigenvalue.re, y.eigenvalue.re))
            .max(rel(x.eigenvalue.im, y.eigenvalue.im));
    }
    // The spring is seen at all: without it the first bending frequency moves by far more.
    let plain = linear(&case_text(""));
    let mp = modes_at(plain.rotor(), w).expect("modes");
    let lateral = |m: &[rotorsim::linear::LinearMode]| {
        m.iter()
            .find(|m| m.natural_frequency_rad_s > 10.0)
            .map(|m| m.natural_frequency_rad_s)
            .expect("a mode")
    };
    println!(
        "modes: worst relative difference {worst:e}; first frequency {} with the spring, {} without",
        lateral(&ma),
        lateral(&mp)
    );
    assert!(worst < 1e-12, "{worst:e}");
    assert!(rel(lateral(&ma), lateral(&mp)) > 1e-3);
    let opts = CampbellOptions {
        modes: 6,
        ..CampbellOptions::up_to(1000.0, 20)
    };
    let (ca, cb) = (
        campbell(a.rotor(), &opts).expect("campbell"),
        campbell(b.rotor(), &opts).expect("campbell"),
    );
    assert_eq!(ca.critical_speeds.len(), cb.critical_speeds.len());
    let mut worst: f64 = 0.0;
    for (x, y) in ca.critical_speeds.iter().zip(&cb.critical_speeds) {
        worst = worst.max(rel(x.speed_rad_s, y.speed_rad_s));
    }
    for (x, y) in ca.tracks.iter().zip(&cb.tracks) {
        for (p, q) in x.points.iter().zip(&y.points) {
            worst = worst.max(rel(p.damped_frequency_rad_s, q.damped_frequency_rad_s));
        }
    }
    println!(
        "campbell: {} critical speeds, worst relative difference {worst:e}",
        ca.critical_speeds.len()
    );
    assert!(!ca.critical_speeds.is_empty());
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn the_start_up_equals_the_spring_as_a_bearing_and_books_its_own_dissipation() {
    let ((ra, sa), (rb, sb)) = (run(&as_element()), run(&as_bearing()));
    let (ea, eb) = (&ra.summary.energy, &rb.summary.energy);
    // The orbits: the two runs integrate the same equations (the element's coefficients at
    // rest are in the constant matrices, its force adds nothing beyond them), but the element's
    // audit slot enters the step-size control's error norm, so their steps differ: they agree
    // to the integration's accuracy at rtol 1e-12, not to the bit (measured: 1.6e-12 of the
    // largest deflection).
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for col in ["x_node2_m", "y_node2_m", "x_node4_m", "y_node4_m"] {
        let (a, b) = (sa.column(col).expect(col), sb.column(col).expect(col));
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            worst = worst.max((x - y).abs());
            scale = scale.max(y.abs());
        }
    }
    let spin = |s: &MemorySink| *s.column("speed_rpm").expect("speed").last().expect("rows");
    println!(
        "orbits: worst difference {worst:e} m of {scale:e} m; final speed {} vs {} rpm",
        spin(&sa),
        spin(&sb)
    );
    assert!(worst < 1e-10 * scale, "{worst:e} of {scale:e}");
    assert!((spin(&sa) - spin(&sb)).abs() < 1e-9 * spin(&sb));
    // The ledger: the element's own term is the dissipation the bearing-typed run books as
    // bearing dissipation beyond the rotor's other damper, and both balances close.
    let own = ea.get("ground_spring2_dissipated_j").expect("its own term");
    let moved = eb.term("bearing_dissipated_j") - ea.term("bearing_dissipated_j");
    println!(
        "ledger: own term {own:e} J, moved from the bearings' {moved:e} J; residuals {:e}, {:e} of {:e} J",
        ea.residual_j, eb.residual_j, eb.vibration_scale_j
    );
    assert!(own > 0.1 * eb.term("bearing_dissipated_j"), "{own:e}");
    assert!((own - moved).abs() < 1e-9 * own, "{own:e} vs {moved:e}");
    assert!(eb.get("ground_spring2_dissipated_j").is_none());
    let total = eb.dissipated_j();
    assert!((ea.dissipated_j() - total).abs() < 1e-6 * total);
    for e in [ea, eb] {
        assert!(
            e.residual_j.abs() < 1e-6 * own,
            "residual {:e}",
            e.residual_j
        );
    }
    let json = serde_json::to_value(ea).expect("json");
    assert_eq!(json["ground_spring2_dissipated_j"].as_f64(), Some(own));
}
