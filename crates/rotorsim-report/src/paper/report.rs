//! The report's content: outcomes, the paper's numbers against rotorsim's, the qualitative
//! claims, the scaled-clearance variant, convergence, figures and errata.

use super::claims;
use super::runs::RunOutput;
use super::PaperOptions;
use crate::doc::Block;
use rotorsim::model::ModelKind;
use rotorsim::units::rad_s_to_rpm;
use std::collections::HashMap;

/// The errata section of the project's conventions page.
const CONVENTIONS: &str = include_str!("../../../../docs/conventions.md");

fn e(x: f64) -> String {
    rotorsim::units::sci(x, 4)
}

fn pct(ours: f64, paper: f64) -> String {
    format!("{:+.1}%", 100.0 * (ours - paper) / paper)
}

fn errata() -> Vec<String> {
    let section = CONVENTIONS
        .split("## Errata applied")
        .nth(1)
        .and_then(|s| s.split("\n## ").next())
        .unwrap_or("");
    let mut items: Vec<String> = Vec::new();
    for line in section.lines() {
        let t = line.trim();
        if t.is_empty() {
            continue;
        }
        let numbered = t
            .split_once(". ")
            .filter(|(n, _)| n.chars().all(|c| c.is_ascii_digit()));
        match (numbered, items.last_mut()) {
            (Some((_, rest)), _) => items.push(rest.to_string()),
            (None, Some(last)) => {
                last.push(' ');
                last.push_str(t);
            }
            (None, None) => items.push(t.to_string()),
        }
    }
    items
}

/// Builds the report.
pub(crate) fn build(
    runs: &HashMap<String, RunOutput>,
    friction_runs: &[RunOutput],
    drive: &[(String, String)],
    per_case: &[(String, Vec<(String, String)>)],
    opts: &PaperOptions,
) -> Vec<Block> {
    let r = |k: &str| &runs[k];
    let fig5 = r("fig5-lateral");
    let fig8 = r("fig8-torsion-stiff");
    let p = &fig5.case.eom.params;
    let rtol = fig5.case.solver.rtol;
    let mut b = vec![Block::Heading(
        1,
        "rotorsim and the paper's figures 4-11".into(),
    )];
    b.push(Block::Para(format!(
        "rotorsim ran the seven cases of the paper (Table 1 data, CONVENTIONS of `docs/conventions.md`) with DOP853 at rtol {rtol:e}, recording every 1 ms, and located every contact onset and release as an event. {} Each case directory holds `timeseries.csv`, `contacts.csv`, `summary.json`, `case.toml` and the figures as PNG and SVG: (a) vertical deflection Y against time with red ticks at contact onsets, (b) the orbit on equal axes with the clearance circle and red dots at contact onsets, (c) the torsional deflection psi where the model has torsion.",
        match opts.end_time_s {
            Some(t) => format!("**Every run was shortened to {t} s** (a test run): the comparisons below then say little."),
            None => "Each run covers the paper's 20 s start-up to 10 000 rpm unless a stop rule ended it.".into(),
        }
    )));

    b.push(Block::Heading(2, "Outcomes".into()));
    let mut keys: Vec<&String> = runs.keys().filter(|k| !k.ends_with("-tight")).collect();
    keys.sort_by_key(|k| super::order_key(k));
    let rows = keys
        .iter()
        .map(|k| {
            let run = &runs[*k];
            let s = &run.summary;
            vec![
                (*k).clone(),
                match run.case.eom.params.kind {
                    ModelKind::Lateral => "lateral".into(),
                    ModelKind::LateralTorsional => "lateral-torsional".into(),
                },
                run.case
                    .eom
                    .params
                    .stator
                    .map_or("none".into(), |st| e(st.clearance_m)),
                s.outcome_description.clone(),
                e(s.r_max_m),
                format!("{:.3} s, {:.0} rpm", s.t_at_r_max_s, s.speed_at_r_max_rpm),
                s.contact_count.to_string(),
                match run.case.eom.params.kind {
                    ModelKind::Lateral => "none".into(),
                    ModelKind::LateralTorsional => e(s.psi_max_abs_rad),
                },
                format!("{:.0}", s.final_speed_rpm),
                rotorsim::units::sci(
                    s.energy.residual_j
                        / s.energy.term("motor_work_j").abs().max(f64::MIN_POSITIVE),
                    1,
                ),
            ]
        })
        .collect();
    b.push(Block::Table {
        header: [
            "case",
            "model",
            "clearance (m)",
            "outcome",
            "R_max (m)",
            "at",
            "contacts",
            "max abs psi (rad)",
            "final speed (rpm)",
            "energy residual / motor work",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    });

    let whipped: Vec<String> = keys
        .iter()
        .filter(|k| runs[**k].summary.outcome == "dry-whip")
        .map(|k| {
            let s = &runs[*k].summary;
            format!(
                "{k} at {:.2} s ({:.0} rpm, after {} contacts)",
                s.stop_time_s, s.final_speed_rpm, s.contact_count
            )
        })
        .collect();
    if !whipped.is_empty() {
        b.push(Block::Para(format!(
            "**Dry whip.** These rub runs end when the contact has stayed closed with backward whirl for `stop.dry_whip_contact_s`: {}. With eq (24) the friction force always opposes forward sliding of the rim, so once the contact stays closed it drives the disk centre backwards around the stator and feeds that whirl; the deflection then grows past any credible elastic contact. The paper's figures show the rub continuing to 20 s; rotorsim, integrating the same equations with every contact located, finds the rotor falling into this friction-driven backward whirl soon after the first contacts. Raise `stop.dry_whip_contact_s` (and `stop.runaway_clearance_multiple`) to follow it further.",
            whipped.join("; ")
        )));
    }

    b.push(Block::Heading(2, "The paper's numbers".into()));
    let m = p.lateral_mass_kg();
    let zeta = p.lateral_damping_n_s_per_m / (2.0 * (p.lateral_stiffness_n_per_m * m).sqrt());
    let steady_peak = p.unbalance_mass_kg * p.eccentricity_sq().sqrt()
        / m
        / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
    let w_l_rpm = rad_s_to_rpm(p.lateral_natural_frequency_rad_s());
    let bound = format!("The closed-form steady-state peak for Table 1 damping, m_u e / (M + m_u) / (2 zeta sqrt(1 - zeta^2)) = {} m, bounds any monotone run-up.", e(steady_peak));
    let rows = vec![
        vec![
            "critical speed".into(),
            "1663.8 rpm".into(),
            format!("omega_L = {w_l_rpm:.1} rpm; fig5 peak at {:.1} rpm", fig5.summary.speed_at_r_max_rpm),
            pct(w_l_rpm, 1663.8),
            "omega_L = sqrt(k / (M + m_u)) agrees; during the 52 rad/s^2 run-up the peak response lags to a higher speed, as a run-up through resonance does.".into(),
        ],
        vec![
            "fig5 R_max (lateral, no rub)".into(),
            "2.88e-5 m".into(),
            format!("{} m", e(fig5.summary.r_max_m)),
            pct(fig5.summary.r_max_m, 2.88e-5),
            format!("{bound} The paper's value exceeds it, so it cannot follow from Table 1 with this damping; rotorsim's transient peak lies below the bound, as it must."),
        ],
        vec![
            "fig8 R_max (lateral-torsional, no rub)".into(),
            "1.88e-5 m".into(),
            format!("{} m", e(fig8.summary.r_max_m)),
            pct(fig8.summary.r_max_m, 1.88e-5),
            format!(
                "With k_T = 25 kN m/rad, omega_T = {:.2} omega_L, and the torsion barely changes the lateral response: rotorsim's fig8 peak is {} of its fig5 peak. The paper's drop from 2.88e-5 to 1.88e-5 m is not reproduced.",
                fig8.case.eom.params.torsional_natural_frequency_rad_s() / fig8.case.eom.params.lateral_natural_frequency_rad_s(),
                format!("{:.4}", fig8.summary.r_max_m / fig5.summary.r_max_m)
            ),
        ],
        vec![
            "fig6 clearance".into(),
            "2.65e-5 m = 0.920 of the paper's peak".into(),
            format!("{:.3} of rotorsim's fig5 peak", 2.65e-5 / fig5.summary.r_max_m),
            "-".into(),
            format!("rotorsim's rotor never reaches 2.65e-5 m, so fig6 has {} contacts; the scaled variant restores the ratio.", r("fig6-lateral-rub").summary.contact_count),
        ],
        vec![
            "fig9 / fig11 clearance".into(),
            "1.7e-5 m = 0.904 of the paper's peak".into(),
            format!("{:.3} of rotorsim's fig8 peak", 1.7e-5 / fig8.summary.r_max_m),
            "-".into(),
            "The rotor does reach 1.7e-5 m, but only just: the rub is lighter than the paper intended until the scaled variant.".into(),
        ],
    ];
    b.push(Block::Table {
        header: ["quantity", "paper", "rotorsim", "difference", "explanation"]
            .map(String::from)
            .to_vec(),
        rows,
    });
    b.push(Block::Para(
        "No parameter was tuned to approach the paper's numbers.".into(),
    ));

    // The linearised cases: critical speeds and stability thresholds (`linear.json` too).
    b.extend(super::linear::section(runs));

    b.push(Block::Heading(2, "The paper's qualitative claims".into()));
    let rows = claims::qualitative(runs)
        .into_iter()
        .map(|c| {
            vec![
                c.figure.to_string(),
                c.claim.to_string(),
                c.criterion,
                c.shows,
                c.verdict,
            ]
        })
        .collect();
    b.push(Block::Table {
        header: ["figure", "claim", "criterion", "rotorsim shows", "verdict"]
            .map(String::from)
            .to_vec(),
        rows,
    });
    b.push(Block::Para("A faithful model integrated accurately need not reproduce a paper's figures; where the verdict is \"disagrees\", this is what rotorsim computes from the paper's equations and Table 1, not a tuning target.".into()));

    b.push(Block::Heading(
        2,
        "Second variant: clearance in the paper's ratio to the no-rub peak".into(),
    ));
    b.push(Block::Para(format!(
        "The paper chose its clearances below its own no-rub peaks: 2.65/2.88 of the lateral peak, 1.7/1.88 of the lateral-torsional one. The cases marked `-scaled` apply the same ratios to rotorsim's computed peaks: fig6 at {} m (from fig5's {} m), fig9 and fig11 at {} m (from fig8's {} m). Nothing else changes; damping and every other parameter stay at Table 1.",
        e(2.65 / 2.88 * fig5.summary.r_max_m),
        e(fig5.summary.r_max_m),
        e(1.7 / 1.88 * fig8.summary.r_max_m),
        e(fig8.summary.r_max_m)
    )));

    b.extend(friction_laws(friction_runs));

    b.push(Block::Heading(2, "Convergence".into()));
    b.push(Block::Para(format!(
        "Every case rerun at rtol {:.0e} ({} times tighter). Rub contact sequences are sensitive to small differences (the paper calls the fig9 rub chaotic), so contact counts may differ while R_max agrees; a changed outcome time in a dry-whip stop is the same physics reached by a slightly different path. In a run stopped by dry whip, R_max is the radius when the stop rule fired, in a whirl that grows by the millisecond, so its change measures the stop time more than the accuracy.",
        rtol / opts.tighten, opts.tighten
    )));
    let rows = keys
        .iter()
        .map(|k| {
            let a = &runs[*k].summary;
            let t = &runs[&format!("{k}-tight")].summary;
            let note = if a.contact_count == t.contact_count && a.outcome == t.outcome {
                "converged".to_string()
            } else if a.outcome == t.outcome {
                "contact count sensitive (rub pattern), outcome unchanged".into()
            } else {
                "outcome changed: sensitive".into()
            };
            vec![
                (*k).clone(),
                e(a.r_max_m),
                e(t.r_max_m),
                rotorsim::units::sci(
                    (t.r_max_m - a.r_max_m).abs() / t.r_max_m.max(f64::MIN_POSITIVE),
                    1,
                ),
                format!("{} / {}", a.contact_count, t.contact_count),
                format!(
                    "{} at {:.4} s / {} at {:.4} s",
                    a.outcome, a.stop_time_s, t.outcome, t.stop_time_s
                ),
                note,
            ]
        })
        .collect();
    b.push(Block::Table {
        header: [
            "case",
            "R_max (m)",
            "R_max tight (m)",
            "relative change",
            "contacts / tight",
            "outcome / tight",
            "note",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    });

    b.push(Block::Heading(2, "Figures".into()));
    b.push(Block::Heading(3, "Fig. 4: the drive".into()));
    for (path, alt) in drive {
        b.push(Block::Image {
            path: path.clone(),
            alt: alt.clone(),
        });
    }
    for (key, figs) in per_case {
        b.push(Block::Heading(3, key.clone()));
        for (path, alt) in figs {
            b.push(Block::Image {
                path: path.clone(),
                alt: alt.clone(),
            });
        }
    }

    b.push(Block::Heading(
        2,
        "Errata of the paper, as rotorsim applies them".into(),
    ));
    b.push(Block::List(errata()));
    b
}

/// Both friction laws on the paper's rub cases, with the paper's stop rules and raised ones.
fn friction_laws(runs: &[RunOutput]) -> Vec<Block> {
    let mut b = vec![Block::Heading(
        2,
        "Friction law: eq (24) as printed against the sliding law".into(),
    )];
    b.push(Block::Para(format!(
        "Eq (24) makes the friction oppose forward sliding of the rim always (`stator.friction_law = \"paper\"`, the built-in cases' law). The sliding law (`\"sliding\"`, the default for a user's `[stator]`) makes it oppose the sliding velocity v_rel = R_D (theta' + psi') + (X Y' - Y X') / R, as F_t = mu F_N tanh(v_rel / v_eps). While the rim slides forward (v_rel much larger than v_eps) the two are the same to the last bit. With the dry-whip and runaway rules raised and the runs continued to {} s, the sliding reverses in the whip: eq (24) then feeds energy into the rotor (positive friction work), the sliding law never does.",
        super::RAISED_END_S
    )));
    let rows = runs
        .iter()
        .map(|r| {
            let s = &r.summary;
            let mut parts = r.key.split('.');
            let case = parts.next().unwrap_or_default().to_string();
            let law = parts.next().unwrap_or_default().to_string();
            let stops = if parts.next().is_some() {
                "raised"
            } else {
                "paper's"
            };
            let reversed = s.warnings.iter().any(|w| w.contains("v_rel < 0"));
            vec![
                case,
                law,
                stops.into(),
                format!("{} at {:.4} s", s.outcome, s.stop_time_s),
                e(s.r_max_m),
                s.contact_count.to_string(),
                e(s.energy.term("friction_work_j")),
                format!("{:.0}", s.final_speed_rpm),
                if reversed {
                    "yes (warned)".into()
                } else {
                    "no".into()
                },
            ]
        })
        .collect();
    b.push(Block::Table {
        header: [
            "case",
            "friction law",
            "stop rules",
            "outcome",
            "R_max (m)",
            "contacts",
            "friction work (J)",
            "final speed (rpm)",
            "paper's law pushed the rim",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    });
    b
}
