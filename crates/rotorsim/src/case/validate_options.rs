//! Validation of the options of issue 19 (real contacts and supports): contact damping, the
//! stator's offset, anisotropic supports, gravity and a side load, the full Tam model. Each
//! defaults to the paper's choice, which maps to `None` so that its arithmetic is untouched.

use super::error::CaseError;
use super::schema::{
    CaseFile, ContactDampingModel, ContactDampingTable, InitialOrbitName, StatorSection,
};
use super::validate::Check;
use crate::model::{ContactDamping, StatorSupport, Supports};

/// `<stator>.contact_damping` (`stator` names the table: `stator`, `stator[0]`): the model
/// and the one coefficient it reads.
pub(super) fn contact_damping(
    c: &Check<'_>,
    stator: &str,
    t: &ContactDampingTable,
) -> Result<ContactDamping, CaseError> {
    let field = &format!("{stator}.contact_damping");
    let needs = |name: &str, v: Option<f64>, unit: &str, model: &str| match v {
        Some(v) => c.positive(&format!("{field}.{name}"), v, unit),
        None => c.fail(
            &format!("{field}.{name}"),
            "missing",
            &format!("model = \"{model}\" needs {name} ({unit}, > 0)"),
        ),
    };
    let refuse = |name: &str, v: Option<f64>, model: &str| match v {
        Some(v) => c.fail(
            &format!("{field}.{name}"),
            v,
            &format!("is not a coefficient of model = \"{model}\""),
        ),
        None => Ok(()),
    };
    Ok(match t.model {
        ContactDampingModel::None => {
            refuse("damping_n_s_per_m", t.damping_n_s_per_m, "none")?;
            refuse("damping_s_per_m", t.damping_s_per_m, "none")?;
            ContactDamping::None
        }
        ContactDampingModel::KelvinVoigt => {
            refuse("damping_s_per_m", t.damping_s_per_m, "kelvin-voigt")?;
            ContactDamping::KelvinVoigt {
                damping_n_s_per_m: needs(
                    "damping_n_s_per_m",
                    t.damping_n_s_per_m,
                    "N s/m",
                    "kelvin-voigt",
                )?,
            }
        }
        ContactDampingModel::HuntCrossley => {
            refuse("damping_n_s_per_m", t.damping_n_s_per_m, "hunt-crossley")?;
            ContactDamping::HuntCrossley {
                damping_s_per_m: needs(
                    "damping_s_per_m",
                    t.damping_s_per_m,
                    "s/m",
                    "hunt-crossley",
                )?,
            }
        }
    })
}

/// `<stator>.centre_offset_m`: finite, and smaller than the clearance (else the rotor at
/// rest would already press into the stator). `None` for a centred stator.
pub(super) fn centre_offset(
    c: &Check<'_>,
    stator: &str,
    offset: [f64; 2],
    clearance_m: f64,
) -> Result<Option<[f64; 2]>, CaseError> {
    let field = format!("{stator}.centre_offset_m");
    let x = c.finite(&format!("{field}[0]"), offset[0], "m")?;
    let y = c.finite(&format!("{field}[1]"), offset[1], "m")?;
    if x == 0.0 && y == 0.0 {
        return Ok(None);
    }
    if x.hypot(y) >= clearance_m {
        return c.fail(
            &field,
            format!("[{x}, {y}]"),
            &format!(
                "its length {} m must stay below the clearance {clearance_m} m (the centred rotor would start in contact)",
                x.hypot(y)
            ),
        );
    }
    Ok(Some([x, y]))
}

/// The anisotropic supports, if any of the four fields is written; missing stiffnesses are
/// `k`, missing dampings 2 zeta_l sqrt(k_ii (M + m_u)).
pub(super) fn supports(
    c: &Check<'_>,
    cf: &CaseFile,
    k: f64,
    zeta_l: f64,
    lateral_mass: f64,
) -> Result<Option<Supports>, CaseError> {
    let r = &cf.rotor;
    if r.stiffness_xx_n_per_m.is_none()
        && r.stiffness_yy_n_per_m.is_none()
        && r.damping_xx_n_s_per_m.is_none()
        && r.damping_yy_n_s_per_m.is_none()
    {
        return Ok(None);
    }
    let stiffness = |name: &str, v: Option<f64>| match v {
        Some(v) => c.positive(name, v, "N/m"),
        None => Ok(k),
    };
    let kxx = stiffness("rotor.stiffness_xx_n_per_m", r.stiffness_xx_n_per_m)?;
    let kyy = stiffness("rotor.stiffness_yy_n_per_m", r.stiffness_yy_n_per_m)?;
    let damping = |name: &str, v: Option<f64>, kii: f64| match v {
        Some(v) => c.non_negative(name, v, "N s/m"),
        None => Ok(crate::model::lateral_damping(zeta_l, kii, lateral_mass)),
    };
    let supports = Supports {
        kxx_n_per_m: kxx,
        kyy_n_per_m: kyy,
        cxx_n_s_per_m: damping("rotor.damping_xx_n_s_per_m", r.damping_xx_n_s_per_m, kxx)?,
        cyy_n_s_per_m: damping("rotor.damping_yy_n_s_per_m", r.damping_yy_n_s_per_m, kyy)?,
    };
    if !matches!(
        cf.bearing.cross_coupling,
        super::schema::CrossCouplingSetting::Switch(false)
    ) {
        return c.fail(
            "rotor.stiffness_xx_n_per_m",
            kxx,
            "anisotropic supports cannot be combined with bearing.cross_coupling: eq (25) takes D = C_XX = C_YY of an isotropic bearing",
        );
    }
    if cf.drive.initial_orbit == InitialOrbitName::Steady {
        return c.fail(
            "drive.initial_orbit",
            "\"steady\"",
            "the steady unbalance orbit is the isotropic circle: use \"rest\" with anisotropic supports",
        );
    }
    Ok(Some(supports))
}

/// Gravity and the side load: `None` when zero.
pub(super) fn external_loads(
    c: &Check<'_>,
    cf: &CaseFile,
) -> Result<(Option<f64>, Option<[f64; 2]>), CaseError> {
    let r = &cf.rotor;
    let g = c.within(
        "rotor.gravity_m_s2",
        r.gravity_m_s2,
        0.0,
        100.0,
        false,
        false,
    )?;
    let fx = c.finite("rotor.side_load_n[0]", r.side_load_n[0], "N")?;
    let fy = c.finite("rotor.side_load_n[1]", r.side_load_n[1], "N")?;
    let gravity = (g > 0.0).then_some(g);
    let side = (fx != 0.0 || fy != 0.0).then_some([fx, fy]);
    if (gravity.is_some() || side.is_some()) && cf.drive.initial_orbit == InitialOrbitName::Steady {
        return c.fail(
            "drive.initial_orbit",
            "\"steady\"",
            "the steady unbalance orbit is about the centre: use \"rest\" with gravity or a side load",
        );
    }
    Ok((gravity, side))
}

/// `bearing.fluid_inertia`: only with cross-coupling.
pub(super) fn fluid_inertia(c: &Check<'_>, cf: &CaseFile) -> Result<bool, CaseError> {
    let on = cf.bearing.fluid_inertia;
    let coupled = !matches!(
        cf.bearing.cross_coupling,
        super::schema::CrossCouplingSetting::Switch(false)
    );
    if on && !coupled {
        return c.fail(
            "bearing.fluid_inertia",
            true,
            "the fluid inertia belongs to the Tam film: set bearing.cross_coupling too",
        );
    }
    Ok(on)
}

/// The written fields of a moving stator's support, as in a `[stator]` or `[[stator]]` table.
pub(super) struct SupportFields {
    pub(super) mass_kg: Option<f64>,
    pub(super) stiffness: Option<f64>,
    pub(super) stiffness_x: Option<f64>,
    pub(super) stiffness_y: Option<f64>,
    pub(super) damping: Option<f64>,
    pub(super) damping_x: Option<f64>,
    pub(super) damping_y: Option<f64>,
}

/// A moving stator (`stator.mass_kg` and its support): `None` without a mass, and then no
/// support field may be written. The stiffness is the isotropic field or the x/y pair, not
/// both; the damping likewise, default 0.
pub(super) fn stator_support(
    c: &Check<'_>,
    s: &StatorSection,
) -> Result<Option<StatorSupport>, CaseError> {
    support_of(
        c,
        "stator",
        &SupportFields {
            mass_kg: s.mass_kg,
            stiffness: s.support_stiffness_n_per_m,
            stiffness_x: s.support_stiffness_x_n_per_m,
            stiffness_y: s.support_stiffness_y_n_per_m,
            damping: s.support_damping_n_s_per_m,
            damping_x: s.support_damping_x_n_s_per_m,
            damping_y: s.support_damping_y_n_s_per_m,
        },
    )
}

/// The support of the stator table `stator` (`stator`, `stator[0]`), checked as
/// [`stator_support`] says; errors name `<stator>.<field>`.
pub(super) fn support_of(
    c: &Check<'_>,
    stator: &str,
    s: &SupportFields,
) -> Result<Option<StatorSupport>, CaseError> {
    let name = |field: &str| format!("{stator}.{field}");
    let fields = [
        (name("support_stiffness_n_per_m"), s.stiffness),
        (name("support_stiffness_x_n_per_m"), s.stiffness_x),
        (name("support_stiffness_y_n_per_m"), s.stiffness_y),
        (name("support_damping_n_s_per_m"), s.damping),
        (name("support_damping_x_n_s_per_m"), s.damping_x),
        (name("support_damping_y_n_s_per_m"), s.damping_y),
    ];
    let Some(mass) = s.mass_kg else {
        if let Some((field, Some(v))) = fields.iter().find(|(_, v)| v.is_some()) {
            return c.fail(
                field,
                v,
                &format!("belongs to a moving stator: set {} (kg, > 0) too, or remove it for the fixed stator", name("mass_kg")),
            );
        }
        return Ok(None);
    };
    let mass_kg = c.positive(&name("mass_kg"), mass, "kg")?;
    // One direction: its named field, else the isotropic one, else `default`.
    let axis = |both: &(String, Option<f64>),
                named: &(String, Option<f64>),
                default: Option<f64>,
                unit: &str,
                positive: bool|
     -> Result<f64, CaseError> {
        if let (Some(v), Some(_)) = (named.1, both.1) {
            return c.fail(
                &named.0,
                v,
                &format!(
                    "give either {} (both directions) or the x/y pair, not both",
                    both.0
                ),
            );
        }
        match named.1.or(both.1).or(default) {
            Some(v) if positive => c.positive(&named.0, v, unit),
            Some(v) => c.non_negative(&named.0, v, unit),
            None => c.fail(
                &both.0,
                "missing",
                &format!("a moving stator needs its support stiffness ({unit}, > 0): this field, or both the _x_ and _y_ fields"),
            ),
        }
    };
    let (k_both, c_both) = (&fields[0], &fields[3]);
    let kx = axis(k_both, &fields[1], None, "N/m", true)?;
    let ky = axis(k_both, &fields[2], None, "N/m", true)?;
    let cx = axis(c_both, &fields[4], Some(0.0), "N s/m", false)?;
    let cy = axis(c_both, &fields[5], Some(0.0), "N s/m", false)?;
    Ok(Some(StatorSupport {
        mass_kg,
        stiffness_x_n_per_m: kx,
        stiffness_y_n_per_m: ky,
        damping_x_n_s_per_m: cx,
        damping_y_n_s_per_m: cy,
    }))
}
