//! A sweep's parameters checked before any point runs: every grid value, and the ends of
//! each random parameter's range, applied alone to the base case and validated as a case.
//! A typo in a key (`stator.clearence_m`) or a value out of range is one error naming the
//! parameter, the key and the nearest valid key, instead of a table of "invalid-case" rows.

use super::expand::Sweep;
use super::SweepError;
use crate::case::{nearest, CaseError};

/// Most values of one grid parameter the check tries (its ends among them), so that a grid of
/// millions of steps is checked in milliseconds (each value is a case validation, ~40 us).
pub const CHECKED_GRID_VALUES: usize = 64;

/// A normal or lognormal draw falls outside mean +- this many standard deviations (of the
/// underlying normal) with probability 1e-9: the ends of the range checked for them.
pub const CHECKED_SIGMAS: f64 = 6.1;

impl Sweep {
    /// Checks every parameter's values against the base case: an unknown key, a value of the
    /// wrong type or out of range is refused, naming the parameter and (for an unknown key)
    /// the nearest valid key. A value is refused when it is invalid both alone on the base
    /// case and in the first run that has it (with its zipped partners, the other axes at
    /// their first values): so a value that needs a partner (`drive.profile =
    /// "constant-torque"` zipped with `drive.torque_nm`) passes, and a point invalid only in
    /// some combination stays the points' own business (an invalid-case row).
    pub fn check_parameters(&self, file: &str) -> Result<(), SweepError> {
        let valid = |sets: &[String]| {
            self.base
                .with_overrides(sets, &self.base_source)
                .and_then(|c| c.validate(&self.base_source).map(|_| ()))
        };
        for (n, p) in self.parameters.iter().enumerate() {
            for (index, value) in p.checked_values(CHECKED_SIGMAS, CHECKED_GRID_VALUES) {
                let assignment = format!("{}={}", p.key, value);
                let mut alone = self.base_sets.clone();
                alone.push(assignment.clone());
                let checked = valid(&alone).or_else(|e| {
                    let mut in_run = self.sets(self.run_with(n, index.unwrap_or(0)));
                    in_run[self.base_sets.len() + n] = assignment.clone();
                    valid(&in_run).map_err(|_| e)
                });
                if let Err(e) = checked {
                    return Err(SweepError::Invalid {
                        file: file.to_string(),
                        field: format!("parameter[{n}] (key = \"{}\")", p.key),
                        value: value.to_string(),
                        allowed: explain(&p.key, &e),
                    });
                }
            }
        }
        Ok(())
    }
}

/// What the case loader said of the value, with the nearest valid key for an unknown one.
fn explain(key: &str, e: &CaseError) -> String {
    let message = e.to_string();
    match unknown_field(&message) {
        Some((wrong, expected)) => {
            let parts: Vec<&str> = key.split('.').collect();
            let nearest = nearest(&wrong, &expected);
            let suggestion = match (nearest, parts.iter().position(|p| base_name(p) == wrong)) {
                (Some(best), Some(at)) => {
                    let mut fixed: Vec<String> = parts.iter().map(|s| s.to_string()).collect();
                    fixed[at] = fixed[at].replacen(&wrong, best, 1);
                    format!("; the nearest valid key is `{}`", fixed.join("."))
                }
                _ => String::new(),
            };
            format!(
                "a key of the case: `{wrong}` is not one (valid there: {}){suggestion}",
                expected.join(", ")
            )
        }
        None => format!("a value the case accepts: {message}"),
    }
}

/// A key part without its indices: `disk[1]` -> `disk`.
fn base_name(part: &str) -> &str {
    part.split('[').next().unwrap_or(part)
}

/// (the unknown field, the expected ones) from serde's "unknown field `x`, expected one of
/// `a`, `b`" (or "expected `a` or `b`").
fn unknown_field(message: &str) -> Option<(String, Vec<String>)> {
    let rest = &message[message.find("unknown field `")? + "unknown field `".len()..];
    let end = rest.find('`')?;
    let wrong = rest[..end].to_string();
    let expected_text = rest[end..].split_once("expected")?.1;
    let expected: Vec<String> = expected_text
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect();
    Some((wrong, expected))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn serde_s_unknown_field_message_is_read() {
        let msg = "unknown field `clearence_m`, expected one of `clearance_m`, `stiffness_n_per_m`";
        let (wrong, list) = unknown_field(msg).expect("parsed");
        assert_eq!(wrong, "clearence_m");
        assert_eq!(list, vec!["clearance_m", "stiffness_n_per_m"]);
    }
}
