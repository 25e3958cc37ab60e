//! Validation of finite-element cases: an [`FeCaseFile`] becomes an [`FeCase`] (a checked
//! [`RotorDescription`] in SI) or a [`CaseError`] naming the field, the value and what is
//! allowed.

use super::error::CaseError;
use super::fe_schema::{
    BearingEntry, CoefficientValue, DiskEntry, FeCaseFile, FilmTheory, FluidFilmEntry,
};
use super::validate::Check;
use crate::fe::{
    Bearing, BearingLaw, Coefficients, Disk, DiskGeometry, Material, Motor, PointMass,
    RotorDescription, ShaftElement,
};
use crate::model::CrossCoupling;
use crate::units::rpm_to_rad_s;

/// A finite-element case ready for analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct FeCase {
    /// Case name.
    pub name: String,
    /// Where it came from.
    pub source: String,
    /// The rotor, checked.
    pub rotor: RotorDescription,
    /// The case file it was built from.
    pub file: FeCaseFile,
}

/// Most elements a case may have (a dense eigenproblem of 10 per element).
const MAX_ELEMENTS: usize = 2000;

impl FeCase {
    /// Checks `cf` (read from `source`) and converts it to SI.
    pub fn from_file(cf: &FeCaseFile, source: &str) -> Result<Self, CaseError> {
        let c = Check { file: source };
        check_name(&c, &cf.name)?;
        let mut materials: Vec<Material> = Vec::new();
        for (i, m) in cf.material.iter().enumerate() {
            let f = |k: &str| format!("material[{i}].{k}");
            if m.name.is_empty() || materials.iter().any(|o| o.name == m.name) {
                return c.fail(
                    &f("name"),
                    format!("{:?}", m.name),
                    "must be a non-empty name used by no other material",
                );
            }
            let density = c.positive(&f("density_kg_m3"), m.density_kg_m3, "kg/m^3")?;
            let e = c.positive(&f("youngs_modulus_pa"), m.youngs_modulus_pa, "Pa")?;
            let g = c.positive(&f("shear_modulus_pa"), m.shear_modulus_pa, "Pa")?;
            if !(g >= e / 3.0 && g < e / 2.0) {
                return c.fail(&f("shear_modulus_pa"), g, &format!("must lie in [E/3, E/2) = [{}, {}) so that Poisson's ratio E/(2G) - 1 lies in (0, 0.5]", e / 3.0, e / 2.0));
            }
            materials.push(Material {
                name: m.name.clone(),
                density_kg_m3: density,
                youngs_modulus_pa: e,
                shear_modulus_pa: g,
            });
        }
        let material = |field: &str, name: &str| -> Result<Material, CaseError> {
            match materials.iter().find(|m| m.name == name) {
                Some(m) => Ok(m.clone()),
                None => {
                    let names: Vec<&str> = materials.iter().map(|m| m.name.as_str()).collect();
                    c.fail(
                        field,
                        format!("{name:?}"),
                        &if names.is_empty() {
                            "must name a [[material]]; the case defines none".to_string()
                        } else {
                            format!("must name a [[material]]: one of {}", names.join(", "))
                        },
                    )
                }
            }
        };
        if cf.shaft.is_empty() {
            return c.fail(
                "shaft",
                "[]",
                "a finite-element rotor needs at least one [[shaft]] section",
            );
        }
        let mut shaft = Vec::new();
        for (i, s) in cf.shaft.iter().enumerate() {
            let f = |k: &str| format!("shaft[{i}].{k}");
            let length = c.positive(&f("length_m"), s.length_m, "m")?;
            let outer = c.positive(&f("outer_diameter_m"), s.outer_diameter_m, "m")?;
            let inner = c.non_negative(&f("inner_diameter_m"), s.inner_diameter_m, "m")?;
            if inner >= outer {
                return c.fail(
                    &f("inner_diameter_m"),
                    inner,
                    &format!("must be less than outer_diameter_m = {outer}"),
                );
            }
            let mat = material(&f("material"), &s.material)?;
            if s.elements == 0 || shaft.len() + s.elements > MAX_ELEMENTS {
                return c.fail(
                    &f("elements"),
                    s.elements,
                    &format!(
                        "must be at least 1, and all sections together at most {MAX_ELEMENTS}"
                    ),
                );
            }
            let alpha =
                c.non_negative(&f("rayleigh_alpha_per_s"), s.rayleigh_alpha_per_s, "1/s")?;
            let beta = c.non_negative(&f("rayleigh_beta_s"), s.rayleigh_beta_s, "s")?;
            for _ in 0..s.elements {
                let mut el =
                    ShaftElement::new(length / s.elements as f64, outer, inner, mat.clone());
                el.rayleigh_alpha_per_s = alpha;
                el.rayleigh_beta_s = beta;
                shaft.push(el);
            }
        }
        let nodes = shaft.len() + 1;
        let node = |field: &str, n: usize| -> Result<usize, CaseError> {
            if n < nodes {
                Ok(n)
            } else {
                c.fail(
                    field,
                    n,
                    &format!(
                        "must be a node of the shaft: 0 to {} (the sections give {} elements)",
                        nodes - 1,
                        nodes - 1
                    ),
                )
            }
        };
        let mut disks = Vec::new();
        for (i, d) in cf.disk.iter().enumerate() {
            disks.push(disk(&c, i, d, &node, &material)?);
        }
        let mut bearings = Vec::new();
        for (i, b) in cf.bearing.iter().enumerate() {
            bearings.push(bearing(&c, i, b, &node)?);
        }
        let mut elements = Vec::new();
        for (i, entry) in cf.element.iter().enumerate() {
            elements.push(element(&c, i, entry, &node)?);
        }
        let mut point_masses = Vec::new();
        for (i, p) in cf.point_mass.iter().enumerate() {
            point_masses.push(PointMass {
                node: node(&format!("point_mass[{i}].node"), p.node)?,
                mass_kg: c.positive(&format!("point_mass[{i}].mass_kg"), p.mass_kg, "kg")?,
            });
        }
        let motor = match &cf.motor {
            None => None,
            Some(m) => Some(Motor {
                node: node("motor.node", m.node)?,
                inertia_kg_m2: c.positive("motor.inertia_kg_m2", m.inertia_kg_m2, "kg m^2")?,
                coupling_stiffness_nm_per_rad: c.positive(
                    "motor.coupling_stiffness_nm_per_rad",
                    m.coupling_stiffness_nm_per_rad,
                    "N m/rad",
                )?,
                coupling_damping_nm_s_per_rad: c.non_negative(
                    "motor.coupling_damping_nm_s_per_rad",
                    m.coupling_damping_nm_s_per_rad,
                    "N m s/rad",
                )?,
            }),
        };
        let mut rotor = RotorDescription {
            name: cf.name.clone(),
            shaft,
            disks,
            point_masses,
            bearings,
            motor,
            elements,
        };
        resolve_film_loads(&c, cf, &mut rotor)?;
        Ok(Self {
            name: cf.name.clone(),
            source: source.into(),
            rotor,
            file: cf.clone(),
        })
    }
}

fn check_name(c: &Check<'_>, name: &str) -> Result<(), CaseError> {
    let ok = !name.is_empty()
        && name.len() <= 100
        && name
            .chars()
            .all(|ch| ch.is_ascii_alphanumeric() || "-_.".contains(ch))
        && !name.starts_with('.');
    if ok {
        Ok(())
    } else {
        c.fail(
            "name",
            format!("{name:?}"),
            "must be 1-100 characters of letters, digits, '-', '_' or '.', not starting with '.'",
        )
    }
}

fn disk(
    c: &Check<'_>,
    i: usize,
    d: &DiskEntry,
    node: &dyn Fn(&str, usize) -> Result<usize, CaseError>,
    material: &dyn Fn(&str, &str) -> Result<Material, CaseError>,
) -> Result<Disk, CaseError> {
    let f = |k: &str| format!("disk[{i}].{k}");
    let n = node(&f("node"), d.node)?;
    let by_inertia = [d.mass_kg, d.polar_inertia_kg_m2, d.diametral_inertia_kg_m2];
    let by_geometry = [d.width_m, d.outer_diameter_m, d.inner_diameter_m];
    let any_inertia = by_inertia.iter().any(Option::is_some);
    let any_geometry = by_geometry.iter().any(Option::is_some) || d.material.is_some();
    let (mass, ip, id) = match (any_inertia, any_geometry) {
        (true, true) => {
            return c.fail(&f("mass_kg"), "given with geometry", "give either mass_kg, polar_inertia_kg_m2 and diametral_inertia_kg_m2, or width_m, outer_diameter_m, inner_diameter_m and material, not both");
        }
        (false, false) => {
            return c.fail(&f("mass_kg"), "missing", "give either mass_kg, polar_inertia_kg_m2 and diametral_inertia_kg_m2, or width_m, outer_diameter_m, inner_diameter_m and material");
        }
        (true, false) => {
            let need = |k: &str, v: Option<f64>| {
                v.ok_or(()).or_else(|()| c.fail(&f(k), "missing", "a disk by inertias needs mass_kg, polar_inertia_kg_m2 and diametral_inertia_kg_m2"))
            };
            (
                c.positive(&f("mass_kg"), need("mass_kg", d.mass_kg)?, "kg")?,
                c.non_negative(
                    &f("polar_inertia_kg_m2"),
                    need("polar_inertia_kg_m2", d.polar_inertia_kg_m2)?,
                    "kg m^2",
                )?,
                c.non_negative(
                    &f("diametral_inertia_kg_m2"),
                    need("diametral_inertia_kg_m2", d.diametral_inertia_kg_m2)?,
                    "kg m^2",
                )?,
            )
        }
        (false, true) => {
            let need = |k: &str, v: Option<f64>| {
                v.ok_or(()).or_else(|()| c.fail(&f(k), "missing", "a disk by geometry needs width_m, outer_diameter_m and material (inner_diameter_m defaults to 0)"))
            };
            let width = c.positive(&f("width_m"), need("width_m", d.width_m)?, "m")?;
            let outer = c.positive(
                &f("outer_diameter_m"),
                need("outer_diameter_m", d.outer_diameter_m)?,
                "m",
            )?;
            let inner = c.non_negative(
                &f("inner_diameter_m"),
                d.inner_diameter_m.unwrap_or(0.0),
                "m",
            )?;
            if inner >= outer {
                return c.fail(
                    &f("inner_diameter_m"),
                    inner,
                    &format!("must be less than outer_diameter_m = {outer}"),
                );
            }
            let Some(name) = d.material.as_deref() else {
                return c.fail(&f("material"), "missing", "a disk by geometry needs width_m, outer_diameter_m and material (inner_diameter_m defaults to 0)");
            };
            let material = material(&f("material"), name)?;
            DiskGeometry {
                width_m: width,
                outer_diameter_m: outer,
                inner_diameter_m: inner,
                material,
            }
            .inertias()
        }
    };
    Ok(Disk {
        node: n,
        mass_kg: mass,
        polar_inertia_kg_m2: ip,
        diametral_inertia_kg_m2: id,
        unbalance_kg_m: c.non_negative(&f("unbalance_kg_m"), d.unbalance_kg_m, "kg m")?,
        unbalance_phase_rad: c.finite(&f("unbalance_phase_rad"), d.unbalance_phase_rad, "rad")?,
    })
}

/// Bearing `i` as a fluid film: its geometry and lubricant checked, its static load left at
/// 0 when not given ([`resolve_film_loads`] sets it from the rotor's weight).
fn fluid_film_bearing(
    c: &Check<'_>,
    i: usize,
    b: &BearingEntry,
    ff: &FluidFilmEntry,
    node: usize,
) -> Result<Bearing, CaseError> {
    let f = |k: &str| format!("bearing[{i}].{k}");
    let typed = [
        ("speed_rpm", b.speed_rpm.is_some()),
        ("kxx_n_per_m", b.kxx_n_per_m.is_some()),
        ("kxy_n_per_m", b.kxy_n_per_m.is_some()),
        ("kyx_n_per_m", b.kyx_n_per_m.is_some()),
        ("kyy_n_per_m", b.kyy_n_per_m.is_some()),
        ("cxx_n_s_per_m", b.cxx_n_s_per_m.is_some()),
        ("cxy_n_s_per_m", b.cxy_n_s_per_m.is_some()),
        ("cyx_n_s_per_m", b.cyx_n_s_per_m.is_some()),
        ("cyy_n_s_per_m", b.cyy_n_s_per_m.is_some()),
        ("tam", b.tam.is_some()),
    ];
    if let Some((name, _)) = typed.iter().find(|(_, given)| *given) {
        return c.fail(
            &f(name),
            "given with fluid_film",
            "a fluid-film bearing's coefficients come from its film: give either fluid_film or typed coefficients",
        );
    }
    let g = |k: &str| f(&format!("fluid_film.{k}"));
    if ff.theory == FilmTheory::Finite {
        return c.fail(
            &g("theory"),
            "\"finite\"",
            "must be \"short\" (Ocvirk's short bearing); the finite-length Reynolds solver is not available yet",
        );
    }
    let diameter = c.positive(&g("diameter_m"), ff.diameter_m, "m")?;
    let length = c.positive(&g("length_m"), ff.length_m, "m")?;
    if length > 4.0 * diameter {
        return c.fail(
            &g("length_m"),
            length,
            &format!("must be at most 4 diameters ({}) for a journal bearing; the short theory is meant for L/D up to about 0.5", 4.0 * diameter),
        );
    }
    let clearance = c.positive(&g("radial_clearance_m"), ff.radial_clearance_m, "m")?;
    if clearance >= 0.05 * diameter {
        return c.fail(
            &g("radial_clearance_m"),
            clearance,
            &format!(
                "must be below 5% of the diameter ({}): a film clearance is of the order of 1e-3 D",
                0.05 * diameter
            ),
        );
    }
    let viscosity = c.positive(&g("viscosity_pa_s"), ff.viscosity_pa_s, "Pa s")?;
    let load = match ff.static_load_n {
        Some(w) => c.positive(&g("static_load_n"), w, "N")?,
        None => 0.0,
    };
    let contact = c.within(
        &g("contact_eccentricity"),
        ff.contact_eccentricity,
        0.0,
        1.0,
        false,
        false,
    )?;
    let reference = match ff.reference_speed_rpm {
        Some(r) => rpm_to_rad_s(c.positive(&g("reference_speed_rpm"), r, "rpm")?),
        None => 0.0,
    };
    let film = crate::elements::fluid_film::ShortJournalBearing {
        node,
        diameter_m: diameter,
        length_m: length,
        radial_clearance_m: clearance,
        viscosity_pa_s: viscosity,
        static_load_n: load,
        contact_eccentricity: contact,
        reference_speed_rad_s: reference,
        bush_stiffness_n_per_m: c.positive(
            &g("bush_stiffness_n_per_m"),
            ff.bush_stiffness_n_per_m,
            "N/m",
        )?,
    };
    Ok(Bearing {
        node,
        law: BearingLaw::FluidFilm(Box::new(film)),
    })
}

/// Sets each fluid-film bearing's static load where the file gave none: its reaction under the
/// rotor's weight (at the case's `gravity_m_s2`, or standard gravity 9.80665 m/s^2 without)
/// with every fluid-film bearing a rigid support; and its
/// reference speed where none was given: where its equilibrium eccentricity ratio is 0.5.
fn resolve_film_loads(
    c: &Check<'_>,
    cf: &FeCaseFile,
    rotor: &mut RotorDescription,
) -> Result<(), CaseError> {
    let unloaded: Vec<usize> = rotor
        .bearings
        .iter()
        .enumerate()
        .filter(|(_, b)| b.film().is_some_and(|f| f.static_load_n == 0.0))
        .map(|(i, _)| i)
        .collect();
    if !unloaded.is_empty() {
        let mut rigid = rotor.clone();
        for b in &mut rigid.bearings {
            if b.film().is_some() {
                b.law = BearingLaw::Constant(Coefficients {
                    kxx: 1e12,
                    kyy: 1e12,
                    ..Coefficients::default()
                });
            }
        }
        let field = |i: usize| format!("bearing[{i}].fluid_film.static_load_n");
        let st = match crate::fe::static_deflection(&crate::fe::FeRotor::new(rigid)) {
            Ok(st) => st,
            Err(_) => {
                return c.fail(
                    &field(unloaded[0]),
                    "(not given)",
                    "must be given: the rotor's static deflection, which would give it, has no solution (the rotor is not supported)",
                )
            }
        };
        // The reactions are linear in g: at the case's gravity, or standard gravity without.
        let g = if cf.gravity_m_s2 > 0.0 {
            cf.gravity_m_s2
        } else {
            crate::fe::static_deflection::GRAVITY_M_S2
        };
        for i in unloaded {
            let w = st.reactions[i].fy_n * g / crate::fe::static_deflection::GRAVITY_M_S2;
            if w.is_nan() || w <= 0.0 {
                return c.fail(
                    &field(i),
                    format!("(not given; the weight's reaction here is {w} N)"),
                    "must be given: the rotor's weight puts no downward load on this bearing",
                );
            }
            if let BearingLaw::FluidFilm(f) = &mut rotor.bearings[i].law {
                f.static_load_n = w;
            }
        }
    }
    for (i, b) in rotor.bearings.iter_mut().enumerate() {
        if let BearingLaw::FluidFilm(f) = &mut b.law {
            if cf.bearing[i]
                .fluid_film
                .as_ref()
                .is_some_and(|e| e.reference_speed_rpm.is_none())
            {
                f.reference_speed_rad_s = f.static_load_n / f.load_capacity_n(0.5, 1.0);
            }
        }
    }
    Ok(())
}

/// Entry `i` of `[[element]]`, built by its kind's builder; its node checked here.
fn element(
    c: &Check<'_>,
    i: usize,
    entry: &toml::Table,
    node: &dyn Fn(&str, usize) -> Result<usize, CaseError>,
) -> Result<crate::elements::Element, CaseError> {
    let e = match crate::elements::build_element(entry) {
        Ok(e) => e,
        Err(k) => {
            let field = if k.field.is_empty() {
                format!("element[{i}]")
            } else {
                format!("element[{i}].{}", k.field)
            };
            return c.fail(&field, k.value, &k.allowed);
        }
    };
    node(&format!("element[{i}].node"), e.node())?;
    Ok(e)
}

fn bearing(
    c: &Check<'_>,
    i: usize,
    b: &BearingEntry,
    node: &dyn Fn(&str, usize) -> Result<usize, CaseError>,
) -> Result<Bearing, CaseError> {
    let f = |k: &str| format!("bearing[{i}].{k}");
    let n = node(&f("node"), b.node)?;
    if let Some(ff) = &b.fluid_film {
        return fluid_film_bearing(c, i, b, ff, n);
    }
    let fields = [
        ("kxx_n_per_m", &b.kxx_n_per_m, true),
        ("kxy_n_per_m", &b.kxy_n_per_m, false),
        ("kyx_n_per_m", &b.kyx_n_per_m, false),
        ("kyy_n_per_m", &b.kyy_n_per_m, true),
        ("cxx_n_s_per_m", &b.cxx_n_s_per_m, true),
        ("cxy_n_s_per_m", &b.cxy_n_s_per_m, false),
        ("cyx_n_s_per_m", &b.cyx_n_s_per_m, false),
        ("cyy_n_s_per_m", &b.cyy_n_s_per_m, true),
    ];
    let speeds = match &b.speed_rpm {
        None => None,
        Some(s) => {
            if s.is_empty() {
                return c.fail(
                    &f("speed_rpm"),
                    "[]",
                    "a coefficient table needs at least one speed",
                );
            }
            for (k, v) in s.iter().enumerate() {
                c.non_negative(&format!("{}[{k}]", f("speed_rpm")), *v, "rpm")?;
                if k > 0 && *v <= s[k - 1] {
                    return c.fail(
                        &f("speed_rpm"),
                        format!("{s:?}"),
                        "must be strictly increasing",
                    );
                }
            }
            Some(s.clone())
        }
    };
    let rows = speeds.as_ref().map_or(1, Vec::len);
    let mut table = vec![Coefficients::default(); rows];
    for (name, value, direct) in fields {
        let field = f(name);
        let unit = if name.starts_with('k') {
            "N/m"
        } else {
            "N s/m"
        };
        let values: Vec<f64> = match value {
            None => vec![0.0; rows],
            Some(CoefficientValue::Value(v)) => vec![*v; rows],
            Some(CoefficientValue::Table(vs)) => {
                if speeds.is_none() {
                    return c.fail(
                        &field,
                        format!("{vs:?}"),
                        "an array of coefficients needs the bearing's speed_rpm table",
                    );
                }
                if vs.len() != rows {
                    return c.fail(
                        &field,
                        format!("{vs:?}"),
                        &format!("must have one value per speed_rpm entry ({rows})"),
                    );
                }
                vs.clone()
            }
        };
        for (k, v) in values.iter().enumerate() {
            let v = if direct {
                c.non_negative(&field, *v, unit)?
            } else {
                c.finite(&field, *v, unit)?
            };
            let row = &mut table[k];
            match name {
                "kxx_n_per_m" => row.kxx = v,
                "kxy_n_per_m" => row.kxy = v,
                "kyx_n_per_m" => row.kyx = v,
                "kyy_n_per_m" => row.kyy = v,
                "cxx_n_s_per_m" => row.cxx = v,
                "cxy_n_s_per_m" => row.cxy = v,
                "cyx_n_s_per_m" => row.cyx = v,
                _ => row.cyy = v,
            }
        }
    }
    let law = match (&b.tam, speeds) {
        (Some(_), Some(_)) => {
            return c.fail(&f("tam"), "given with speed_rpm", "the Tam cross-coupling is its own speed law: give constant coefficients with it, not a table");
        }
        (Some(t), None) => {
            let direct = table[0];
            if (direct.cxx - direct.cyy).abs() > 1e-12 * direct.cxx.abs().max(direct.cyy.abs()) {
                return c.fail(
                    &f("cyy_n_s_per_m"),
                    direct.cyy,
                    &format!(
                        "with `tam` the direct damping D = cxx = cyy (eq 25); cxx = {}",
                        direct.cxx
                    ),
                );
            }
            BearingLaw::Tam {
                direct,
                coupling: CrossCoupling {
                    lambda: c.within(&f("tam.lambda"), t.lambda, 0.0, 1.0, false, false)?,
                    fluid_mass_kg: c.non_negative(
                        &f("tam.fluid_mass_kg"),
                        t.fluid_mass_kg,
                        "kg",
                    )?,
                },
            }
        }
        (None, None) => BearingLaw::Constant(table[0]),
        (None, Some(s)) => BearingLaw::Table {
            speeds_rad_s: s.iter().map(|&v| rpm_to_rad_s(v)).collect(),
            coefficients: table,
        },
    };
    Ok(Bearing { node: n, law })
}
