//! The paper's claims, each turned into a measurable criterion and evaluated on the runs.

use super::runs::RunOutput;
use rotorsim::simulate::Sample;
use std::collections::HashMap;

/// One evaluated qualitative claim.
pub(crate) struct ClaimRow {
    pub figure: &'static str,
    pub claim: &'static str,
    pub criterion: String,
    pub shows: String,
    pub verdict: String,
}

/// Separate humps of the envelope of |value| (its maximum over `window_s` windows): a local
/// maximum above 30% of the largest counts as a new hump when the envelope between it and the
/// previous hump falls below both by a factor 1.25; otherwise it is the same hump. Returns
/// (time, value) of each hump's top.
pub(crate) fn envelope_peaks(
    samples: &[Sample],
    value: impl Fn(&Sample) -> f64,
    window_s: f64,
) -> Vec<(f64, f64)> {
    let (rise, min_rel) = (1.25, 0.3);
    let mut env: Vec<(f64, f64)> = Vec::new();
    let mut start = 0;
    while start < samples.len() {
        let t0 = samples[start].t_s;
        let mut end = start;
        let mut m: f64 = 0.0;
        while end < samples.len() && samples[end].t_s < t0 + window_s {
            m = m.max(value(&samples[end]).abs());
            end += 1;
        }
        env.push((t0, m));
        start = end.max(start + 1);
    }
    let global = env.iter().fold(0.0f64, |a, e| a.max(e.1));
    let mut peaks: Vec<usize> = Vec::new();
    for i in 0..env.len() {
        let v = env[i].1;
        let left = if i > 0 {
            env[i - 1].1
        } else {
            f64::NEG_INFINITY
        };
        let right = env.get(i + 1).map_or(f64::NEG_INFINITY, |e| e.1);
        if !(v > left && v >= right && v > min_rel * global) {
            continue;
        }
        match peaks.last().copied() {
            None => peaks.push(i),
            Some(prev) => {
                let valley = env[prev..=i].iter().fold(f64::INFINITY, |a, e| a.min(e.1));
                if valley * rise <= v && valley * rise <= env[prev].1 {
                    peaks.push(i);
                } else if v > env[prev].1 {
                    if let Some(last) = peaks.last_mut() {
                        *last = i;
                    }
                }
            }
        }
    }
    peaks.into_iter().map(|i| env[i]).collect()
}

fn yes_no(ok: bool) -> String {
    if ok {
        "agrees".into()
    } else {
        "disagrees".into()
    }
}

fn count(r: &RunOutput) -> u64 {
    r.summary.contact_count
}

/// Coefficient of variation of the intervals between contact onsets.
fn interval_cv(r: &RunOutput) -> Option<f64> {
    let t: Vec<f64> = r.contacts.iter().map(|c| c.start_s).collect();
    if t.len() < 3 {
        return None;
    }
    let d: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let mean = d.iter().sum::<f64>() / d.len() as f64;
    let var = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / d.len() as f64;
    Some(var.sqrt() / mean)
}

/// Largest |value| over samples with t in [a, b).
fn max_abs_in(samples: &[Sample], a: f64, b: f64, value: impl Fn(&Sample) -> f64) -> f64 {
    samples
        .iter()
        .filter(|s| s.t_s >= a && s.t_s < b)
        .fold(0.0, |m, s| m.max(value(s).abs()))
}

/// Evaluates every qualitative claim of the paper's section 4.
pub(crate) fn qualitative(runs: &HashMap<String, RunOutput>) -> Vec<ClaimRow> {
    let r = |k: &str| &runs[k];
    let (fig5, fig6, fig6s) = (
        r("fig5-lateral"),
        r("fig6-lateral-rub"),
        r("fig6-lateral-rub-scaled"),
    );
    let (fig7, fig8, fig9, fig9s) = (
        r("fig7-torsion-tuned"),
        r("fig8-torsion-stiff"),
        r("fig9-torsion-stiff-rub"),
        r("fig9-torsion-stiff-rub-scaled"),
    );
    let (fig10, fig11, fig11s) = (
        r("fig10-cross-coupled"),
        r("fig11-cross-coupled-rub"),
        r("fig11-cross-coupled-rub-scaled"),
    );
    let mut rows = Vec::new();

    let clearance = |run: &RunOutput| {
        run.case
            .eom
            .params
            .stator
            .map_or(f64::NAN, |s| s.clearance_m)
    };
    let limited = |run: &RunOutput| count(run) > 0 && run.summary.r_max_m <= 1.05 * clearance(run);
    rows.push(ClaimRow {
        figure: "6",
        claim: "the deflection is limited by the clearance",
        criterion: "contacts occur and R_max <= 1.05 clearance".into(),
        shows: format!(
            "paper clearance {:.3e} m: {} contacts, R_max {:.3e} m; scaled clearance {:.3e} m: {} contacts, R_max / clearance = {:.3}",
            clearance(fig6), count(fig6), fig6.summary.r_max_m, clearance(fig6s), count(fig6s), fig6s.summary.r_max_m / clearance(fig6s)
        ),
        verdict: if limited(fig6s) && count(fig6) == 0 {
            "agrees in the scaled variant; the paper's clearance is never reached".into()
        } else {
            yes_no(limited(fig6) || limited(fig6s))
        },
    });

    let near_x = |run: &RunOutput| {
        let pts: Vec<f64> = run
            .contacts
            .iter()
            .filter_map(|c| {
                let i = run.samples.partition_point(|s| s.t_s < c.start_s);
                run.samples.get(i).map(|s| s.y_m.atan2(s.x_m))
            })
            .collect();
        if pts.is_empty() {
            return None;
        }
        let within = pts
            .iter()
            .filter(|a| a.sin().abs() <= 20f64.to_radians().sin())
            .count();
        Some(within as f64 / pts.len() as f64)
    };
    let frac = near_x(fig6s);
    rows.push(ClaimRow {
        figure: "6",
        claim: "a regular elliptical orbit that touches the stator along a line parallel to x",
        criterion:
            "in the scaled variant, at least 80% of contact onsets within 20 degrees of the x axis"
                .into(),
        shows: match frac {
            Some(f) => format!(
                "{:.0}% of {} onsets within 20 degrees of the x axis",
                100.0 * f,
                count(fig6s)
            ),
            None => "no contacts".into(),
        },
        verdict: frac.map_or("not testable".into(), |f| yes_no(f >= 0.8)),
    });

    let radius = |s: &Sample| s.r_m;
    let p7 = envelope_peaks(&fig7.samples, radius, 0.1);
    let p8 = envelope_peaks(&fig8.samples, radius, 0.1);
    rows.push(ClaimRow {
        figure: "7",
        claim: "two resonances when omega_T = omega_L (parametric torsional-lateral coupling)",
        criterion: "separate humps of the R envelope (100 ms windows; a hump is above 30% of the largest, with a valley 1.25 times below its neighbours): 2 or more in fig7, 1 in fig8".into(),
        shows: format!(
            "fig7: {} hump(s) at t = {}; fig8: {} hump(s)",
            p7.len(),
            p7.iter().map(|p| format!("{:.2} s", p.0)).collect::<Vec<_>>().join(", "),
            p8.len()
        ),
        verdict: yes_no(p7.len() >= 2 && p8.len() == 1),
    });

    // Quasi-static torsion: the shaft torque that accelerates the disk, k_T psi = -J_D' alpha.
    let p = &fig8.case.eom.params;
    let t_end = fig8.summary.stop_time_s;
    let alpha = match fig8.case.eom.drive {
        rotorsim::model::Drive::InverseDynamics { profile, .. } => {
            profile.acceleration_rad_s2(0.5 * t_end.min(profile.ramp_time_s()))
        }
        _ => f64::NAN,
    };
    let j_dp = p.disk_inertia_kg_m2 + p.unbalance_mass_kg * p.eccentricity_sq();
    let psi_qs = -j_dp * alpha / p.torsional_stiffness_nm_per_rad;
    let window: Vec<f64> = fig8
        .samples
        .iter()
        .filter(|s| s.t_s >= 0.25 * t_end && s.t_s < 0.75 * t_end)
        .map(|s| s.psi_rad)
        .collect();
    let mean = window.iter().sum::<f64>() / window.len().max(1) as f64;
    rows.push(ClaimRow {
        figure: "7, 8",
        claim: "a quasi-static torsional deflection under the acceleration torque",
        criterion: "mean psi over the middle half of the run within 10% of -J_D' alpha / k_T"
            .into(),
        shows: format!("fig8: mean psi {mean:.4e} rad, quasi-static {psi_qs:.4e} rad"),
        verdict: yes_no((mean - psi_qs).abs() <= 0.1 * psi_qs.abs()),
    });

    let ratio = fig8.summary.r_max_m / fig5.summary.r_max_m;
    rows.push(ClaimRow {
        figure: "8",
        claim: "torsional flexibility reduces the maximum deflection at resonance",
        criterion: "R_max(fig8) < 0.99 R_max(fig5)".into(),
        shows: format!(
            "R_max fig8 / fig5 = {ratio:.5} ({:.4e} / {:.4e} m)",
            fig8.summary.r_max_m, fig5.summary.r_max_m
        ),
        verdict: yes_no(ratio < 0.99),
    });

    let p9 = envelope_peaks(&fig9.samples, radius, 0.1);
    let p9s = envelope_peaks(&fig9s.samples, radius, 0.1);
    rows.push(ClaimRow {
        figure: "9",
        claim: "a split in the resonance with rub",
        criterion: "2 or more humps of the R envelope (as for Fig. 7) where fig8 has 1".into(),
        shows: format!(
            "fig9: {} hump(s); scaled fig9: {} hump(s); fig8: {}",
            p9.len(),
            p9s.len(),
            p8.len()
        ),
        verdict: yes_no((p9.len() >= 2 || p9s.len() >= 2) && p8.len() == 1),
    });

    let cv = |run: &RunOutput| interval_cv(run).map_or("n/a".into(), |c| format!("{c:.2}"));
    let irregular = count(fig9) > count(fig6s)
        && interval_cv(fig9).unwrap_or(0.0) > interval_cv(fig6s).unwrap_or(f64::INFINITY);
    rows.push(ClaimRow {
        figure: "9",
        claim: "many contacts in an irregular pattern, unlike the regular lateral-model rub",
        criterion: "more contacts than the scaled fig6 and a larger coefficient of variation of the intervals between onsets".into(),
        shows: format!(
            "fig9: {} contacts (interval CV {}); scaled fig6: {} contacts (CV {})",
            count(fig9), cv(fig9), count(fig6s), cv(fig6s)
        ),
        verdict: yes_no(irregular),
    });

    let dr = (fig10.summary.r_max_m - fig8.summary.r_max_m) / fig8.summary.r_max_m;
    rows.push(ClaimRow {
        figure: "10",
        claim: "cross-coupling changes only the maximum lateral deflection",
        criterion: "R_max differs from fig8 by more than 1%".into(),
        shows: format!(
            "R_max fig10 {:.4e} m vs fig8 {:.4e} m ({:+.1}%)",
            fig10.summary.r_max_m,
            fig8.summary.r_max_m,
            100.0 * dr
        ),
        verdict: yes_no(dr.abs() > 0.01),
    });

    rows.push(ClaimRow {
        figure: "11",
        claim: "fewer contacts with bearing cross-coupling",
        criterion: "contact count fig11 < fig9, at the paper's and at the scaled clearance".into(),
        shows: format!(
            "paper clearance: fig11 {} vs fig9 {}; scaled: fig11 {} vs fig9 {}",
            count(fig11),
            count(fig9),
            count(fig11s),
            count(fig9s)
        ),
        verdict: yes_no(count(fig11) < count(fig9) && count(fig11s) < count(fig9s)),
    });

    let psidot = |s: &Sample| s.psi_dot_rad_s;
    let (excited, damped) = match fig9.contacts.first() {
        Some(c) => {
            let end = fig9.summary.stop_time_s;
            let before = max_abs_in(&fig9.samples, c.start_s - 0.5, c.start_s, psidot);
            let during = max_abs_in(&fig9.samples, c.start_s, end + 1.0, psidot);
            let last = fig9.contacts.last().map_or(c.end_s, |l| l.end_s);
            let damped = if end - last >= 0.5 {
                let tail = max_abs_in(&fig9.samples, end - 0.1, end + 1.0, psidot);
                Some(tail < 0.5 * during)
            } else {
                None
            };
            (Some((before, during)), damped)
        }
        None => (None, None),
    };
    rows.push(ClaimRow {
        figure: "9",
        claim: "torsional vibration excited by the friction torque at contact, then damped",
        criterion: "max |psi'| from the first contact on > 2 x its maximum in the 0.5 s before (the residue of the start-up torque step); after the last contact it decays below half".into(),
        shows: match excited {
            Some((b, a)) => format!(
                "max |psi'| {b:.3e} rad/s before the first contact, {a:.3e} rad/s from it on; {}",
                match damped {
                    Some(true) => "decays after the last contact",
                    Some(false) => "does not decay after the last contact",
                    None => "the run stops in contact (no rub-free tail to see the damping)",
                }
            ),
            None => "no contacts".into(),
        },
        verdict: match excited {
            Some((b, a)) => {
                let ex = a > 2.0 * b;
                match damped {
                    Some(d) => yes_no(ex && d),
                    None if ex => "excitation agrees; damping not observable".into(),
                    None => "disagrees".into(),
                }
            }
            None => "not testable".into(),
        },
    });
    rows
}
