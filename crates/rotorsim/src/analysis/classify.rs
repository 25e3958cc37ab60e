//! Response classification from a Poincare set, the largest Lyapunov exponent, the whirl
//! direction and the contact pattern.

use serde::Serialize;

/// The kind of steady response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ResponseKind {
    /// The Poincare set repeats every `n` revolutions.
    Periodic {
        /// Period in revolutions.
        n: usize,
    },
    /// Not periodic within 12 revolutions: quasi-periodic, chaotic or noise. The largest
    /// Lyapunov exponent (`--lyapunov`) tells them apart; it is reported beside the kind and
    /// never changes it, so the kind is the same with and without the exponent.
    Aperiodic,
}

impl ResponseKind {
    /// A short label (period-1, period-3, aperiodic).
    pub fn label(&self) -> String {
        match self {
            Self::Periodic { n } => format!("period-{n}"),
            Self::Aperiodic => "aperiodic".into(),
        }
    }
}

/// The smallest n <= `max_period` such that every point of the set returns to within
/// `rel_tol` of the set's size after n revolutions; `None` if there is none (or too few points
/// to tell: at least 3 n + 1 are needed).
pub fn period(points: &[[f64; 2]], rel_tol: f64, max_period: usize) -> Option<usize> {
    let size = points
        .iter()
        .map(|p| p[0].hypot(p[1]))
        .fold(0.0f64, f64::max)
        .max(f64::MIN_POSITIVE);
    (1..=max_period).find(|&n| {
        points.len() > 3 * n
            && points.windows(n + 1).all(|w| {
                let (a, b) = (w[0], w[n]);
                (a[0] - b[0]).hypot(a[1] - b[1]) <= rel_tol * size
            })
    })
}

/// Classifies a Poincare set by its period alone: period-n when every point returns to
/// within 1e-4 of the set's size after n <= 12 revolutions (with at least 3 n + 1 points),
/// aperiodic otherwise. The largest Lyapunov exponent, when computed, is reported beside
/// this ([`super::lyapunov::LyapunovVerdict`]) and does not change it.
pub fn classify(points: &[[f64; 2]]) -> ResponseKind {
    match period(points, 1e-4, 12) {
        Some(n) => ResponseKind::Periodic { n },
        None => ResponseKind::Aperiodic,
    }
}

/// Contact pattern over a record.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactPattern {
    /// No contact.
    NoContact,
    /// Contacts that open again.
    PartialRub,
    /// In contact over (almost) the whole record.
    FullAnnularRub,
}

/// Contact pattern from the time in contact over a record of `duration_s`.
pub fn contact_pattern(contacts: usize, time_in_contact_s: f64, duration_s: f64) -> ContactPattern {
    if contacts == 0 && time_in_contact_s <= 0.0 {
        ContactPattern::NoContact
    } else if time_in_contact_s >= 0.99 * duration_s {
        ContactPattern::FullAnnularRub
    } else {
        ContactPattern::PartialRub
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn period_two_signal_is_period_two() {
        let pts: Vec<[f64; 2]> = (0..60)
            .map(|k| if k % 2 == 0 { [1.0, 0.5] } else { [-0.3, 0.8] })
            .collect();
        assert_eq!(classify(&pts), ResponseKind::Periodic { n: 2 });
    }

    #[test]
    fn white_noise_is_not_periodic() {
        let mut s = 0x9e37_79b9_u64;
        let mut u = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let pts: Vec<[f64; 2]> = (0..400).map(|_| [u(), u()]).collect();
        let kind = classify(&pts);
        assert_eq!(kind, ResponseKind::Aperiodic);
    }

    #[test]
    fn classification_is_the_same_with_and_without_the_exponent() {
        let pts: Vec<[f64; 2]> = (0..300)
            .map(|k| {
                let a = k as f64 * 2.0 * std::f64::consts::PI * 0.618_034;
                [a.cos(), a.sin()]
            })
            .collect();
        // A quasi-periodic set (an irrational rotation on a circle) is aperiodic by its
        // period; before, an exponent of -5 1/s made it quasi-periodic and none aperiodic.
        assert_eq!(classify(&pts), ResponseKind::Aperiodic);
    }

    #[test]
    fn fixed_point_is_period_one() {
        let pts = vec![[2e-5, -1e-5]; 50];
        assert_eq!(period(&pts, 1e-4, 12), Some(1));
    }
}
