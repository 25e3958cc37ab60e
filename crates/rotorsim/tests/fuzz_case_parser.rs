//! Property test of the case boundary: arbitrary mutations of a case file and arbitrary
//! `--set` values never panic; they give either a valid case (with physical values) or an
//! error. A sample of the valid ones is run briefly and must record only finite numbers.
//!
//! Iterations default to 3000; run longer with
//! `ROTORSIM_FUZZ_ITERS=1000000 cargo test --release -p rotorsim --test integration fuzz_case_parser`.

use rotorsim::case::{apply_overrides, default_case_template, parse_case_text, Case};
use rotorsim::simulate::{self, MemorySink, RunControl};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<'a>(&mut self, xs: &[&'a str]) -> &'a str {
        xs[self.below(xs.len())]
    }
}

const VALUES: &[&str] = &[
    "0",
    "-0.0",
    "1",
    "-1",
    "1e308",
    "-1e308",
    "1e-320",
    "nan",
    "inf",
    "-inf",
    "3",
    "0.5",
    "2",
    "1e9",
    "\"x\"",
    "\"dop853\"",
    "\"rk4\"",
    "\"lateral\"",
    "true",
    "false",
    "[1, 2]",
    "[0.1, nan]",
    "{ lambda = 0.1, fluid_mass_kg = 4 }",
    "{}",
    "[]",
    "9223372036854775807",
    "-9223372036854775808",
    "\"tuned-to-lateral\"",
    "1e-12",
    "20",
    "0.001",
    "",
];

const KEYS: &[&str] = &[
    "name",
    "model",
    "formulation",
    "rotor.disk_mass_kg",
    "rotor.unbalance_eccentricity_m",
    "rotor.torsional_stiffness_nm_per_rad",
    "rotor.lateral_damping_ratio",
    "stator.clearance_m",
    "stator.friction_coefficient",
    "stator.stiffness_n_per_m",
    "bearing.cross_coupling",
    "drive.profile",
    "drive.target_speed_rpm",
    "drive.ramp_time_s",
    "drive.torque_nm",
    "solver.method",
    "solver.rtol",
    "solver.output_step_s",
    "solver.end_time_s",
    "solver.max_step_s",
    "solver.fixed_step_s",
    "solver.event_samples",
    "solver.max_steps",
    "stop.runaway_clearance_multiple",
    "stop.dry_whip_contact_s",
    "rotor",
    "solver.rtol.x",
    "a.b.c",
];

fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for _ in 0..=rng.below(4) {
        if lines.is_empty() {
            break;
        }
        let i = rng.below(lines.len());
        match rng.below(6) {
            0 => {
                lines.remove(i);
            }
            1 => {
                let l = lines[i].clone();
                lines.insert(i, l);
            }
            2 => {
                // Replace the value of an assignment.
                if let Some((k, _)) = lines[i].split_once('=') {
                    lines[i] = format!("{k}= {}", rng.pick(VALUES));
                }
            }
            3 => {
                // Cut the line at a random byte (on a char boundary).
                let l = &lines[i];
                let mut cut = rng.below(l.len() + 1);
                while !l.is_char_boundary(cut) {
                    cut -= 1;
                }
                lines[i] = l[..cut].to_string();
            }
            4 => lines.insert(i, format!("[{}]", rng.pick(KEYS))),
            _ => {
                let c = char::from_u32((rng.next() % 0x2FF) as u32).unwrap_or('?');
                lines[i].push(c);
            }
        }
    }
    lines.join("\n")
}

#[test]
fn arbitrary_case_text_and_overrides_never_panic() {
    let iters: usize = std::env::var("ROTORSIM_FUZZ_ITERS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3000);
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let template = default_case_template();
    let (mut valid, mut ran) = (0, 0);
    for _ in 0..iters {
        let text = mutate(&mut rng, template);
        let sets: Vec<String> = (0..rng.below(3))
            .map(|_| format!("{}={}", rng.pick(KEYS), rng.pick(VALUES)))
            .collect();
        let run_it = rng.below(40) == 0;
        let outcome = std::panic::catch_unwind(|| {
            let file = parse_case_text(&text, "fuzz.toml")?;
            let file = apply_overrides(&file, &sets, "fuzz.toml")?;
            Case::from_file(&file, "fuzz.toml")
        });
        let result = match outcome {
            Ok(r) => r,
            Err(_) => panic!("panic on case text:\n{text}\nwith --set {sets:?}"),
        };
        let Ok(mut case) = result else { continue };
        valid += 1;
        let p = &case.eom.params;
        assert!(
            p.disk_mass_kg > 0.0 && p.lateral_stiffness_n_per_m > 0.0 && case.solver.rtol > 0.0
        );
        assert!(p
            .stator
            .is_none_or(|s| s.clearance_m > 0.0 && s.stiffness_n_per_m > 0.0));
        if run_it {
            // A brief run: whatever the case, the recorded numbers are finite.
            case.solver.end_time_s = case.solver.end_time_s.min(0.05);
            case.solver.output_step_s = case.solver.output_step_s.min(case.solver.end_time_s);
            case.solver.max_steps = case.solver.max_steps.min(200_000);
            let mut sink = MemorySink::default();
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                simulate::run(&case, &mut sink, RunControl::default())
            }));
            let summary = match r {
                Ok(Ok(r)) => r.summary,
                Ok(Err(e)) => panic!("run failed to record: {e}"),
                Err(_) => panic!("panic running case:\n{text}\nwith --set {sets:?}"),
            };
            assert!(
                summary.r_max_m.is_finite(),
                "{}",
                summary.outcome_description
            );
            assert!(
                sink.samples()
                    .iter()
                    .all(|s| s.r_m.is_finite() && s.speed_rpm.is_finite() && s.psi_rad.is_finite()),
                "non-finite record ({}) for case text:\n{text}\nwith --set {sets:?}",
                summary.outcome_description
            );
            ran += 1;
        }
    }
    assert!(
        valid > iters / 20,
        "too few valid cases ({valid}) for the test to mean much"
    );
    assert!(ran > 0 || iters < 200);
}
