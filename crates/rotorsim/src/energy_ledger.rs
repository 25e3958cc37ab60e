//! The energy balance every model reports: one ledger of named terms, each contributed by
//! the part of the model that does that work (the motor, the bearings, a contact, a force
//! element), summed once.
//!
//! The balance: held energy now - initial energy = work done on the rotor - energy
//! dissipated + residual, the residual being the integration's error. A term may be
//! reported in full while part of it is balanced apart analytically (the finite-element
//! rotor's rigid spin energy 1/2 J theta'^2 and the motor work that gave it, many orders
//! larger than the vibration, so that the residual is not their roundoff).

use serde::ser::{Serialize, SerializeMap, Serializer};
use std::borrow::Cow;

/// Which side of the balance a term is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TermRole {
    /// Energy the system holds now: kinetic, strain, potential.
    Held,
    /// Work done on the rotor (negative when the rotor does the work).
    Work,
    /// Energy dissipated (positive); every such term is part of `dissipated_j`.
    Dissipated,
}

/// One named term.
#[derive(Debug, Clone, PartialEq)]
pub struct EnergyTerm {
    /// Its key in `summary.json`'s `energy` (a dotted key, `moving_stator.kinetic_j`, is
    /// written nested).
    pub key: Cow<'static, str>,
    /// Its side of the balance.
    pub role: TermRole,
    /// Its value as reported (J).
    pub value_j: f64,
    /// The part of it that enters the summed balance (J): `value_j` less what is balanced
    /// apart analytically.
    pub balance_j: f64,
    /// Whether the balance must resolve it: the terms [`EnergyLedger::smallest_audited_term_j`]
    /// looks at (not the motor's and the load's supply, not a correction's work).
    pub audited: bool,
}

/// The energy audit of a run at its stop time (J).
#[derive(Debug, Clone, PartialEq)]
pub struct EnergyLedger {
    /// Mechanical energy when the audit began (J): at t = 0, or where counting began.
    pub initial_j: f64,
    initial_balance_j: f64,
    terms: Vec<EnergyTerm>,
    /// What the balance leaves over: a measure of integration error (J).
    pub residual_j: f64,
    /// The vibration energy scale the residual is to be judged against (J): the largest of
    /// the lateral and torsional kinetic energy, the strain energy and each dissipated or
    /// worked term. The rigid-body spin energy is left out: it is many orders larger and
    /// would hide the vibration terms.
    pub vibration_scale_j: f64,
}

impl EnergyLedger {
    /// An empty ledger that began with `initial_j`.
    pub fn new(initial_j: f64) -> Self {
        Self {
            initial_j,
            initial_balance_j: initial_j,
            terms: Vec::new(),
            residual_j: 0.0,
            vibration_scale_j: 0.0,
        }
    }

    /// The initial energy as reported, with `balance_j` of it in the summed balance.
    pub fn with_initial_apart(mut self, initial_j: f64, balance_j: f64) -> Self {
        self.initial_j = initial_j;
        self.initial_balance_j = balance_j;
        self
    }

    /// Adds a term: reported and balanced in full, audited unless it is held energy.
    pub fn add(&mut self, key: impl Into<Cow<'static, str>>, role: TermRole, value_j: f64) {
        self.add_apart(key, role, value_j, value_j);
    }

    /// Adds a term reported as `value_j` with `balance_j` of it in the summed balance.
    pub fn add_apart(
        &mut self,
        key: impl Into<Cow<'static, str>>,
        role: TermRole,
        value_j: f64,
        balance_j: f64,
    ) {
        self.terms.push(EnergyTerm {
            key: key.into(),
            role,
            value_j,
            balance_j,
            audited: role != TermRole::Held,
        });
    }

    /// Adds a term the balance need not resolve (a supply such as the motor's work, or a
    /// correction's work): not among [`smallest_audited_term_j`](Self::smallest_audited_term_j).
    pub fn add_unaudited(
        &mut self,
        key: impl Into<Cow<'static, str>>,
        role: TermRole,
        value_j: f64,
        balance_j: f64,
    ) {
        self.add_apart(key, role, value_j, balance_j);
        if let Some(t) = self.terms.last_mut() {
            t.audited = false;
        }
    }

    /// Adds `delta_j` to term `key`'s value and balance (nothing if it is absent).
    pub fn add_to(&mut self, key: &str, delta_j: f64) {
        if let Some(t) = self.terms.iter_mut().find(|t| t.key == key) {
            t.value_j += delta_j;
            t.balance_j += delta_j;
        }
    }

    /// Sums the balance once, in the order the terms were added: held - initial -
    /// (work - dissipated); sets the residual and the vibration scale.
    pub fn close(mut self, vibration_scale_j: f64) -> Self {
        let mut held: Option<f64> = None;
        let mut worked: Option<f64> = None;
        for t in &self.terms {
            let (sum, v) = match t.role {
                TermRole::Held => (&mut held, t.balance_j),
                TermRole::Work => (&mut worked, t.balance_j),
                TermRole::Dissipated => (&mut worked, -t.balance_j),
            };
            *sum = Some(sum.map_or(v, |s| s + v));
        }
        self.residual_j = held.unwrap_or(0.0) - self.initial_balance_j - worked.unwrap_or(0.0);
        self.vibration_scale_j = vibration_scale_j;
        self
    }

    /// The terms, in order.
    pub fn terms(&self) -> &[EnergyTerm] {
        &self.terms
    }

    /// Term `key`'s value, if the ledger has it.
    pub fn get(&self, key: &str) -> Option<f64> {
        self.terms.iter().find(|t| t.key == key).map(|t| t.value_j)
    }

    /// Term `key`'s value, 0 when the ledger has no such term.
    pub fn term(&self, key: &str) -> f64 {
        self.get(key).unwrap_or(0.0)
    }

    /// The energy dissipated: the sum of every dissipated term (J).
    pub fn dissipated_j(&self) -> f64 {
        self.terms
            .iter()
            .filter(|t| t.role == TermRole::Dissipated)
            .map(|t| t.value_j)
            .reduce(|a, b| a + b)
            .unwrap_or(0.0)
    }

    /// The smallest audited term that is not zero (J): a residual must stay well below it for
    /// the balance to see that term at all.
    pub fn smallest_audited_term_j(&self) -> Option<f64> {
        self.terms
            .iter()
            .filter(|t| t.audited)
            .map(|t| t.value_j.abs())
            .filter(|&v| v > 0.0)
            .min_by(f64::total_cmp)
    }
}

impl Serialize for EnergyLedger {
    /// `initial_j`, every term by its key (dotted keys as nested objects, in the order their
    /// first term came), `dissipated_j`, `residual_j`, `vibration_scale_j`.
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        struct Group<'a>(&'a [&'a EnergyTerm], &'a str);
        impl Serialize for Group<'_> {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                let mut map = serializer.serialize_map(Some(self.0.len()))?;
                for t in self.0 {
                    map.serialize_entry(&t.key[self.1.len() + 1..], &t.value_j)?;
                }
                map.end()
            }
        }
        let mut map = serializer.serialize_map(None)?;
        map.serialize_entry("initial_j", &self.initial_j)?;
        let mut done: Vec<&str> = Vec::new();
        for t in &self.terms {
            match t.key.split_once('.') {
                None => map.serialize_entry(&*t.key, &t.value_j)?,
                Some((group, _)) if !done.contains(&group) => {
                    done.push(group);
                    let members: Vec<&EnergyTerm> = self
                        .terms
                        .iter()
                        .filter(|o| o.key.split_once('.').is_some_and(|(g, _)| g == group))
                        .collect();
                    map.serialize_entry(group, &Group(&members, group))?;
                }
                Some(_) => {}
            }
        }
        map.serialize_entry("dissipated_j", &self.dissipated_j())?;
        map.serialize_entry("residual_j", &self.residual_j)?;
        map.serialize_entry("vibration_scale_j", &self.vibration_scale_j)?;
        map.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_balance_is_held_less_initial_less_work_plus_dissipation() {
        let mut l = EnergyLedger::new(1.0);
        l.add("kinetic_j", TermRole::Held, 3.0);
        l.add("motor_work_j", TermRole::Work, 2.5);
        l.add("bearing_dissipated_j", TermRole::Dissipated, 0.75);
        l.add("ring.dissipated_j", TermRole::Dissipated, 0.125);
        let l = l.close(3.0);
        // 3 - 1 - (2.5 - 0.75 - 0.125) = 0.375
        assert_eq!(l.residual_j.to_bits(), 0.375f64.to_bits());
        assert_eq!(l.dissipated_j().to_bits(), 0.875f64.to_bits());
        let json = serde_json::to_value(&l).expect("json");
        assert_eq!(json["ring"]["dissipated_j"], 0.125);
        assert_eq!(json["dissipated_j"], 0.875);
        assert_eq!(l.smallest_audited_term_j(), Some(0.125));
    }
}
