//! Scenario kinds for the closed-form formulas: jenkins, flat_geometry,
//! joint_geometry, wave_speeds (hertz is in `hertz_kind`).

use super::inputs;
use crate::error::{Error, Result};
use crate::formulas::{flat, jenkins, joint, waves};
use crate::input::Obj;
use crate::output::{Cell, Column, Output, Series, Table};
use crate::presets;
use crate::units::{Quantity as Q, System, GRAVITY};

/// Mass of a Table 4-2 weight, kg, with the report's g = 386.09 in/s².
pub fn mass_of_weight(w_n: f64) -> f64 {
    w_n / GRAVITY
}

/// Reads the Jenkins inputs; what a scenario leaves out comes from the `nominal_joint`
/// preset ([`presets::jenkins_nominal_joint`]: Table 4-2's joint column, Joint No. 50's
/// long dip, Eq 6's C2 = 2760 for the track stiffness).
pub fn jenkins_inputs(o: &mut Obj<'_>) -> Result<(jenkins::JointInputs, Vec<String>)> {
    use inputs::jenkins as f;
    let preset = o.get_choice(&f::PRESET)?;
    debug_assert_eq!(preset, "nominal_joint");
    let d = presets::jenkins_nominal_joint();
    let mut readings = Vec::new();
    let p0 = o.get_or(&f::STATIC_WHEEL_LOAD, d.static_wheel_load_n)?;
    let v = o.get(&f::SPEED)?;
    let angle = match o.get_opt(&f::DIP_ANGLE)? {
        Some(a) => {
            if o.has(f::DIP_DEPTH.key) || o.has(f::DIP_LENGTH.key) {
                return Err(Error::invalid(
                    o.path_of(f::DIP_ANGLE.key),
                    "give either dip_angle or dip_depth with dip_length, not both",
                ));
            }
            readings.push("dip angle entered directly as the total angle change 2α".to_string());
            a
        }
        None => {
            let h = o.get_or(&f::DIP_DEPTH, d.dip_depth_m)?;
            let l = o.get_or(&f::DIP_LENGTH, d.dip_length_m)?;
            let conv = match o.get_choice(&f::ANGLE_CONVENTION)? {
                "british_rail" => {
                    readings.push("angle from British Rail's α = 2πh/d (2α = 4πh/d)".into());
                    jenkins::AngleConvention::BritishRail
                }
                _ => {
                    readings.push("2α = 2πh/S: total angle of the report's cusped dip of depth h over span S (docs/MODEL.md)".into());
                    jenkins::AngleConvention::CuspedSpan
                }
            };
            conv.total_angle(h, l)
        }
    };
    let mu = o.get_or(&f::UNSPRUNG_MASS, d.unsprung_mass_kg)?;
    let me = o.get_or(&f::RAIL_MASS, d.rail_mass_kg)?;
    let mt = o.get_or(&f::TRACK_MASS, d.track_mass_kg)?;
    let kc = o.get_or(&f::CONTACT_STIFFNESS, d.contact_stiffness_n_m)?;
    let kc_ref = o.get_or(&f::CONTACT_REF_LOAD, d.contact_ref_load_n)?;
    let contact = match o.get_choice(&f::CONTACT_STIFFNESS_READING)? {
        "secant" => jenkins::ContactStiffness::Secant,
        _ => jenkins::ContactStiffness::Tangent,
    };
    let kt_ref = o.get_or(&f::TRACK_REF_LOAD, p0)?;
    let kt = o.get_or(&f::TRACK_STIFFNESS, d.track_c2 * kt_ref.sqrt())?;
    let ct = o.get_or(&f::TRACK_DAMPING, d.track_damping_n_s_m)?;
    let c1 = kc / kc_ref.cbrt();
    let c2 = kt / kt_ref.sqrt();
    let stiffness = stiffness_law(o, c1, c2, p0, contact, &mut readings)?;
    readings.push("K_H in Eq 1 is the tangent Hertz stiffness C1·P^(1/3) unless contact_stiffness_reading = secant".into());
    readings.push("M_e in Eq 1 is the rail effective mass (Table 2-1)".into());
    readings.push("Eq 5 damping bracket read as 1 − π·C_t/(4·√(K_t(M_u+M_t))) with last factor √(K_t·M_u) (Jenkins)".into());
    Ok((
        jenkins::JointInputs {
            p0_n: p0,
            speed_m_s: v,
            total_angle_rad: angle,
            unsprung_mass_kg: mu,
            rail_mass_kg: me,
            track_mass_kg: mt,
            c1,
            c2,
            track_damping_n_s_m: ct,
            contact,
            stiffness,
        },
        readings,
    ))
}

/// The `stiffness` switch: iterated (default) or K_H and K_t as given (N/m), by
/// default the contact law C1·P0^(1/3) (N^(2/3)/m, tangent or secant) and the track
/// law C2·P0^(1/2) (N^(1/2)/m) at the static load P0 (N).
fn stiffness_law(
    o: &mut Obj<'_>,
    c1: f64,
    c2: f64,
    p0: f64,
    contact: jenkins::ContactStiffness,
    readings: &mut Vec<String>,
) -> Result<jenkins::StiffnessLaw> {
    use inputs::jenkins as f;
    let constant = o.get_choice(&f::STIFFNESS)? == "constant";
    let kh = o.get_opt(&f::CONSTANT_CONTACT_STIFFNESS)?;
    let kt = o.get_opt(&f::CONSTANT_TRACK_STIFFNESS)?;
    if !constant {
        for (key, v) in [
            (f::CONSTANT_CONTACT_STIFFNESS.key, kh),
            (f::CONSTANT_TRACK_STIFFNESS.key, kt),
        ] {
            if v.is_some() {
                return Err(Error::invalid(
                    o.path_of(key),
                    "is used only with stiffness = \"constant\"; set that too, or remove it",
                ));
            }
        }
        return Ok(jenkins::StiffnessLaw::Iterated);
    }
    let law_kh = match contact {
        jenkins::ContactStiffness::Tangent => c1 * p0.cbrt(),
        jenkins::ContactStiffness::Secant => c1 * p0.cbrt() * 2.0 / 3.0,
    };
    readings.push("stiffness = constant: K_H and K_t held at the values given (or the stiffness laws at P0), not iterated with the force".into());
    Ok(jenkins::StiffnessLaw::Constant {
        k_h_n_m: kh.unwrap_or(law_kh),
        k_t_n_m: kt.unwrap_or(c2 * p0.sqrt()),
    })
}

pub(super) fn jenkins(mut o: Obj<'_>, sys: System) -> Result<Output> {
    let (inp, readings) = jenkins_inputs(&mut o)?;
    let want_sens = o.get_flag(&inputs::jenkins::SENSITIVITY)?;
    o.finish()?;
    let f = jenkins::forces(&inp).map_err(|e| e.within("inputs"))?;
    let mut out = Output::new("jenkins", sys);
    for r in &readings {
        out.reading(r);
    }
    jenkins_scalars(&mut out, &inp, &f);
    if want_sens {
        sensitivity_table(&mut out, &inp)?;
    }
    Ok(out)
}

/// The Jenkins scalars: the inputs echoed, then P1 (Eq 1-4) and P2 (Eq 5-6).
fn jenkins_scalars(out: &mut Output, inp: &jenkins::JointInputs, f: &jenkins::JointForces) {
    let constant = matches!(inp.stiffness, jenkins::StiffnessLaw::Constant { .. });
    out.scalar("p0", "Static wheel load P0", Q::Force, inp.p0_n);
    out.scalar("speed", "Speed V", Q::Speed, inp.speed_m_s);
    out.scalar(
        "total_angle",
        "Total dip angle 2α",
        Q::Angle,
        inp.total_angle_rad,
    );
    out.scalar("p1", "P1 (Eq 1)", Q::Force, f.p1.force_n);
    out.scalar(
        "p1_factor",
        "P1 / P0",
        Q::Dimensionless,
        f.p1.dynamic_factor,
    );
    out.scalar(
        "k_h",
        if constant {
            "K_H (constant, as given)"
        } else {
            "Converged K_H (Eq 4)"
        },
        Q::Stiffness,
        f.p1.stiffness_n_m,
    );
    out.scalar(
        "p1_iterations",
        "P1 iterations",
        Q::Dimensionless,
        f.p1.iterations as f64,
    );
    out.scalar("p2", "P2 (Eq 5)", Q::Force, f.p2.force_n);
    out.scalar(
        "p2_factor",
        "P2 / P0",
        Q::Dimensionless,
        f.p2.dynamic_factor,
    );
    out.scalar(
        "k_t",
        if constant {
            "K_t (constant, as given)"
        } else {
            "Converged K_t (Eq 6)"
        },
        Q::Stiffness,
        f.p2.stiffness_n_m,
    );
    out.scalar(
        "p2_iterations",
        "P2 iterations",
        Q::Dimensionless,
        f.p2.iterations as f64,
    );
}

/// The ±10 % sensitivity table (Table 2-1 as numbers), with a warning when a variation
/// leaves an equation's range.
fn sensitivity_table(out: &mut Output, inp: &jenkins::JointInputs) -> Result<()> {
    let rows = jenkins::sensitivity(inp).map_err(|e| e.within("inputs"))?;
    let pct = |x: Option<f64>| match x {
        Some(x) => Cell::Num(100.0 * x),
        None => Cell::Text("n/a".into()),
    };
    if rows.iter().any(|r| {
        [r.p1_plus, r.p1_minus, r.p2_plus, r.p2_minus]
            .iter()
            .any(Option::is_none)
    }) {
        out.warnings.push("sensitivity: a ±10 % variation leaves an equation's range (n/a in the table): Eq 5 needs sub-critical track damping".into());
    }
    out.tables.push(Table {
        key: "sensitivity".into(),
        title: "Sensitivity: % change of P1 and P2 for ±10 % of each input (Table 2-1 as numbers)"
            .into(),
        columns: vec![
            Column::new("input", "Input", Q::Dimensionless),
            Column::new("p1_plus_pct", "P1 change, +10 % (%)", Q::Dimensionless),
            Column::new("p1_minus_pct", "P1 change, −10 % (%)", Q::Dimensionless),
            Column::new("p2_plus_pct", "P2 change, +10 % (%)", Q::Dimensionless),
            Column::new("p2_minus_pct", "P2 change, −10 % (%)", Q::Dimensionless),
        ],
        rows: rows
            .iter()
            .map(|r| {
                vec![
                    Cell::Text(r.input.into()),
                    pct(r.p1_plus),
                    pct(r.p1_minus),
                    pct(r.p2_plus),
                    pct(r.p2_minus),
                ]
            })
            .collect(),
    });
    Ok(())
}

fn flat_shape(o: &mut Obj<'_>) -> Result<flat::FlatShape> {
    Ok(match o.get_choice(&inputs::flat_geometry::SHAPE)? {
        "fresh" => flat::FlatShape::Fresh,
        _ => flat::FlatShape::Rounded,
    })
}

/// Reads a flat given by `length` or `depth` on radius `r`, checking that it fits the
/// wheel. Returns (length m, depth m).
pub fn flat_size(o: &mut Obj<'_>, shape: flat::FlatShape, r: f64) -> Result<(f64, f64)> {
    let max_len = flat::max_length(r);
    let lpath = o.path_of("length");
    match (o.has("length"), o.has("depth")) {
        (true, true) => Err(Error::invalid(
            &lpath,
            "give either length or depth, not both",
        )),
        (false, true) => {
            let max_d = flat::max_depth(shape, r);
            // the declared range, capped at the depth of the longest flat
            let d = o.get_capped(&inputs::flat_geometry::DEPTH, max_d)?;
            Ok((flat::length(shape, d, r), d))
        }
        _ => {
            let l = o.get_capped(&inputs::flat_geometry::LENGTH, max_len)?;
            Ok((l, flat::depth(shape, l, r)))
        }
    }
}

pub(super) fn flat_geometry(mut o: Obj<'_>, sys: System) -> Result<Output> {
    let shape = flat_shape(&mut o)?;
    let r = o.get(&inputs::flat_geometry::WHEEL_RADIUS)?;
    let (l, d) = flat_size(&mut o, shape, r)?;
    o.finish()?;
    let mut out = Output::new("flat_geometry", sys);
    out.scalar("length", "Flat length L", Q::Length, l);
    out.scalar("depth", "Depth for the chosen shape", Q::Length, d);
    out.scalar(
        "rounded_depth",
        "Rounded depth L²/16R (BR, Eq 9 D_f)",
        Q::Length,
        flat::rounded_depth(l, r),
    );
    out.scalar(
        "fresh_depth",
        "Freshly slid depth R − √(R² − L²/4)",
        Q::Length,
        flat::fresh_depth(l, r),
    );
    out.scalar("wheel_radius", "Wheel radius", Q::Length, r);
    let n = 200;
    let xs: Vec<f64> = (0..=n).map(|i| l * i as f64 / n as f64).collect();
    let fresh: Vec<f64> = xs.iter().map(|&x| flat::fresh_error(x, l, r).0).collect();
    let dr = flat::rounded_depth(l, r);
    let rounded: Vec<f64> = xs
        .iter()
        .map(|&x| flat::rounded_error(x, l, dr).0)
        .collect();
    out.series.push(Series {
        key: "error".into(),
        title: "Wheel/rail geometry error along the flat (Eqs 8, 9)".into(),
        x: Column::new("position", "Position from first contact", Q::Length),
        x_data: xs,
        y: vec![
            (
                Column::new("fresh", "Freshly slid (Eq 8)", Q::Length),
                fresh,
            ),
            (Column::new("rounded", "Rounded (Eq 9)", Q::Length), rounded),
        ],
        log_y: false,
    });
    out.reading("Eq 8 velocity uses the exact derivative ∓V·tan ψ (the report prints the small-angle ∓V·sin ψ)");
    out.reading("Eq 9 velocity uses the exact derivative −(π·D_f·V/L)·sin(2πVt/L) (the printed form lacks π)");
    Ok(out)
}

/// Reads a joint (Joint No. 50 preset plus overrides of each row).
pub fn joint_geometry_inputs(o: &mut Obj<'_>) -> Result<joint::JointGeometry> {
    use inputs::joint_geometry as f;
    let j = match o.get_choice(&f::PRESET)? {
        "engine_burn" => presets::engine_burn(),
        _ => presets::joint50(),
    };
    let g = joint::JointGeometry {
        long_dip_m: o.get_or(&f::DELSM, j.long_dip_m)?,
        batter_m: o.get_or(&f::DELCSP, j.batter_m)?,
        beta_t_per_m: 5.0 / o.get_or(&f::TRACK_SPAN, j.track_span_m())?,
        beta_r_per_m: 5.0 / o.get_or(&f::RAIL_SPAN, j.rail_span_m())?,
        stiffness_ratio: o.get_or(&f::RJ, j.stiffness_ratio)?,
    };
    if g.beta_r_per_m < g.beta_t_per_m {
        return Err(Error::invalid(
            o.path_of("rail_span"),
            "the rail (batter) span must not exceed the track span",
        ));
    }
    Ok(g)
}

pub(super) fn joint_geometry(mut o: Obj<'_>, sys: System) -> Result<Output> {
    let g = joint_geometry_inputs(&mut o)?;
    o.finish()?;
    let mut out = Output::new("joint_geometry", sys);
    out.scalar(
        "gap_position",
        "Gap position from dip start",
        Q::Length,
        g.gap_m(),
    );
    out.scalar(
        "track_span",
        "Track span 5/β_T",
        Q::Length,
        g.track_span_m(),
    );
    out.scalar("rail_span", "Rail span 5/β_R", Q::Length, g.rail_span_m());
    out.scalar(
        "total_depth",
        "Total depth at the gap",
        Q::Length,
        -g.at(g.gap_m()).ez_m,
    );
    out.scalar(
        "total_angle",
        "Total angle change 2α at the gap",
        Q::Angle,
        g.total_angle_rad(),
    );
    let n = 600;
    let span = g.track_span_m();
    let xs: Vec<f64> = (0..=n).map(|i| span * i as f64 / n as f64).collect();
    let pts: Vec<_> = xs.iter().map(|&x| g.at(x)).collect();
    out.series.push(Series {
        key: "profile".into(),
        title: "Joint No. 50 geometry (Eqs 29-33) and stiffness (Eqs 34-35)".into(),
        x: Column::new("position", "Position along rail", Q::Length),
        x_data: xs,
        y: vec![
            (
                Column::new("ez", "Geometry error e_z", Q::Length),
                pts.iter().map(|p| p.ez_m).collect(),
            ),
            (
                Column::new("stiffness_factor", "K_jnt / K_R", Q::Dimensionless),
                pts.iter().map(|p| p.stiffness_factor).collect(),
            ),
        ],
        log_y: false,
    });
    out.reading("Eq 30's β_R/β_B read as β_R/β_T: both dips centred on the joint gap");
    Ok(out)
}

pub(super) fn wave_speeds(mut o: Obj<'_>, sys: System) -> Result<Output> {
    use inputs::wave_speeds as f;
    let e = o.get(&f::MODULUS)?;
    let rho = o.get(&f::DENSITY)?;
    let h = o.get(&f::HEAD_DEPTH)?;
    let omega = match (o.has("frequency"), o.has("pulse_period")) {
        (true, true) => {
            return Err(Error::invalid(
                o.path_of("frequency"),
                "give either frequency or pulse_period, not both",
            ))
        }
        (false, true) => waves::omega_of_period(o.get(&f::PULSE_PERIOD)?),
        _ => o.get(&f::FREQUENCY)?,
    };
    let area = match o.get_opt(&f::RAIL_WEIGHT)? {
        Some(w) => {
            if o.has("area") {
                return Err(Error::invalid(
                    o.path_of("area"),
                    "give either area or rail_weight, not both",
                ));
            }
            w / rho
        }
        None => o.get(&f::AREA)?,
    };
    let i = o.get(&f::SECOND_MOMENT)?;
    o.finish()?;
    let mut out = Output::new("wave_speeds", sys);
    out.scalar(
        "bar_wave_speed",
        "Bar wave speed √(E/ρ) (Eq 13)",
        Q::Speed,
        waves::bar_speed(e, rho),
    );
    out.scalar(
        "head_bending_wave_speed",
        "Rail-head bending wave speed (Eq 14)",
        Q::Speed,
        waves::head_bending_speed(omega, e, h, rho),
    );
    out.scalar(
        "rail_bending_wave_speed",
        "Whole-rail bending wave speed (Eq 15)",
        Q::Speed,
        waves::rail_bending_speed(omega, e, i, area, rho),
    );
    out.scalar("omega", "Forcing frequency ω", Q::AngularFrequency, omega);
    out.scalar("i_over_a", "I/A", Q::Area, i / area);
    out.reading(
        "Eq 13's 0.281 lb/in³ is a weight density, divided by g = 386 in/s² to give mass density",
    );
    Ok(out)
}

#[cfg(test)]
mod tests {
    use crate::scenario::run;
    use serde_json::json;

    fn jenkins(inputs: serde_json::Value) -> crate::Result<crate::output::Output> {
        run(&json!({"version": 1, "kind": "jenkins", "inputs": inputs}))
    }

    #[test]
    fn zero_speed_and_zero_angle_are_the_static_case_not_an_error() {
        for inputs in [
            json!({"speed": "0 mph"}),
            json!({"dip_angle": "0 rad"}),
            json!({"dip_depth": "0 in"}),
        ] {
            let out = jenkins(inputs.clone()).unwrap();
            assert_eq!(out.get("p1_factor"), Some(1.0), "{inputs}");
            assert_eq!(out.get("p2_factor"), Some(1.0), "{inputs}");
        }
    }

    #[test]
    fn constant_stiffness_takes_the_given_values() {
        let it = jenkins(json!({})).unwrap();
        let kh = it.get("k_h").unwrap_or(f64::NAN);
        let kt = it.get("k_t").unwrap_or(f64::NAN);
        // at the converged stiffnesses the constant law reproduces the iteration
        let c = jenkins(json!({"stiffness": "constant",
            "constant_contact_stiffness": format!("{kh} N/m"),
            "constant_track_stiffness": format!("{kt} N/m")}))
        .unwrap();
        for key in ["p1", "p2"] {
            let (a, b) = (c.get(key).unwrap_or(0.0), it.get(key).unwrap_or(1.0));
            assert!((a / b - 1.0).abs() < 1e-9, "{key}: {a} vs {b}");
        }
        // a stiffer contact raises P1 (Eq 1: P1 − P0 ∝ √K_H)
        let stiff = jenkins(json!({"stiffness": "constant",
            "constant_contact_stiffness": format!("{} N/m", 4.0 * kh),
            "constant_track_stiffness": format!("{kt} N/m")}))
        .unwrap();
        let rise =
            |o: &crate::output::Output| o.get("p1").unwrap_or(0.0) - o.get("p0").unwrap_or(0.0);
        assert!((rise(&stiff) / rise(&c) - 2.0).abs() < 1e-9);
        // a constant value without the switch is refused, naming the field
        let err = jenkins(json!({"constant_track_stiffness": "1e6 N/m"}))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("constant_track_stiffness") && err.contains("stiffness"),
            "{err}"
        );
    }
}
