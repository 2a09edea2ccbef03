//! Reading the excitation of a time-domain run: flats, a joint, measured profiles
//! (points or CSV), the speed, duration and model — into an [`ImpactScenario`].

use serde_json::Value;

use super::closed_form::{flat_size, joint_geometry_inputs};
use super::csv::parse_csv;
use super::vehicle::{solver_inputs, vehicle_for_model};
use crate::error::{Error, Result};
use crate::formulas::flat::FlatShape;
use crate::impact::Model;
use crate::input::{quantity_value, Obj};
use crate::model::excitation::{Excitation, Source};
use crate::model::four_dof::DefectSite;
use crate::model::profile::{Interp, Profile, MAX_POINTS};
use crate::sim::RunSettings;
use crate::sweep::{self};
use crate::units::{parse_quantity, Quantity as Q};

/// A parsed impact scenario.
pub struct ImpactScenario {
    pub rwhl: f64,
    pub model: Model,
    pub exc: Excitation,
    pub duration_s: f64,
    pub gap_s: Option<f64>,
    pub run: RunSettings,
    /// When the last flat or profile has passed the contact, s (0 without one).
    pub defect_end_s: f64,
}

/// A warning when the run window ends before the flats/profiles have passed the
/// contact (the peak would be cut off silently; issue 16 item 5), else `None`.
pub fn short_window_warning(sc: &ImpactScenario) -> Option<String> {
    (sc.duration_s < sc.defect_end_s).then(|| {
        format!(
            "the run ends at {} ms, before the flat or profile has passed the contact ({} ms): the peak may be cut off; lengthen inputs.duration",
            crate::format::g(sc.duration_s * 1e3),
            crate::format::g(sc.defect_end_s * 1e3)
        )
    })
}

/// A flat excitation ([`super::inputs::excitation_flat`]) and where it ends, m.
fn flat_source(e: &mut Obj<'_>, rwhl: f64, speed: f64) -> Result<(Source, f64)> {
    use super::inputs::excitation_flat as f;
    let shape = match e.get_choice(&super::inputs::time_domain::SHAPE)? {
        "fresh" => FlatShape::Fresh,
        _ => FlatShape::Rounded,
    };
    let (l, d) = flat_size(e, shape, rwhl)?;
    let start = e.get_or(&f::START, speed * sweep::FLAT_LEAD_S)?;
    let circ = std::f64::consts::TAU * rwhl;
    let period = if e.get_flag(&f::REPEAT)? {
        Some(circ)
    } else {
        None
    };
    Ok((
        Source::Flat {
            shape,
            length_m: l,
            depth_m: d,
            radius_m: rwhl,
            start_m: start,
            period_m: period,
        },
        start + l,
    ))
}

/// Reads profile points from `points` ([[x, y], ...]) or `csv` text, with `x_unit` and
/// `y_unit` for bare numbers (default SI).
pub fn profile_points(e: &mut Obj<'_>) -> Result<Vec<(f64, f64)>> {
    use super::inputs::excitation_profile as f;
    let xu = e.get_text(&f::X_UNIT)?.unwrap_or("m");
    let yu = e.get_text(&f::Y_UNIT)?.unwrap_or("m");
    let xf = factor(xu, Q::Length, &e.path_of(f::X_UNIT.key))?;
    let yf = factor(yu, Q::Length, &e.path_of(f::Y_UNIT.key))?;
    let ppath = e.path_of(f::POINTS.key);
    let cpath = e.path_of(f::CSV.key);
    match (e.array_opt(f::POINTS.key)?, e.get_text(&f::CSV)?) {
        (Some(_), Some(_)) => Err(Error::invalid(ppath, "give either points or csv, not both")),
        (None, None) => Err(Error::Missing { field: ppath }),
        (Some(arr), None) => {
            if arr.len() > MAX_POINTS {
                return Err(Error::invalid(
                    ppath,
                    format!("at most {MAX_POINTS} points"),
                ));
            }
            arr.iter()
                .enumerate()
                .map(|(i, row)| {
                    let f = format!("{ppath}[{i}]");
                    match row {
                        Value::Array(a) if a.len() == 2 => Ok((
                            coord(&a[0], xf, &format!("{f}[0]"))?,
                            coord(&a[1], yf, &format!("{f}[1]"))?,
                        )),
                        _ => Err(Error::invalid(f, "expected [distance, deviation]")),
                    }
                })
                .collect()
        }
        (None, Some(text)) => parse_csv(text, xf, yf, &cpath),
    }
}

fn factor(unit: &str, q: Q, field: &str) -> Result<f64> {
    parse_quantity(&format!("1 {unit}"), q, field)
}

fn coord(v: &Value, f: f64, field: &str) -> Result<f64> {
    let x = match v {
        Value::Number(_) => quantity_value(v, Q::Length, field)? * f,
        _ => quantity_value(v, Q::Length, field)?,
    };
    super::inputs::excitation_profile::COORDINATE_RANGE.check(field, x, Q::Length)
}

/// The narrowest profile feature accepted, m: a thousandth of the wheel/rail contact
/// patch (about 10-15 mm long under the Table 4-2 loads). The models take the profile
/// as the path of a point contact, so a narrower step is a slope the patch would
/// bridge; followed literally it gives unphysical forces (1e-9 in gave 3.7e10 kip).
pub const MIN_FEATURE_M: f64 = 1e-5;

/// Refuses profile points closer together than [`MIN_FEATURE_M`], naming the point.
fn check_feature_width(pts: &[(f64, f64)], field: &str) -> Result<()> {
    for (i, w) in pts.windows(2).enumerate() {
        let dx = w[1].0 - w[0].0;
        if dx < MIN_FEATURE_M {
            return Err(Error::invalid(
                format!("{field}[{}]", i + 1),
                format!(
                    "point {} is {} m after point {}: features narrower than {} m (a thousandth of the contact patch) are not resolved by a point-contact model; resample the profile",
                    i + 1,
                    crate::format::g(dx),
                    i,
                    MIN_FEATURE_M
                ),
            ));
        }
    }
    Ok(())
}

/// The interpolation between profile points.
pub(super) fn interpolation(e: &mut Obj<'_>) -> Result<Interp> {
    Ok(
        match e.get_choice(&super::inputs::excitation_profile::INTERPOLATION)? {
            "spline" => Interp::Spline,
            _ => Interp::Linear,
        },
    )
}

/// A profile excitation ([`super::inputs::excitation_profile`]) and its span, m.
fn profile_source(e: &mut Obj<'_>, rwhl: f64) -> Result<(Source, f64)> {
    use super::inputs::excitation_profile as f;
    let src = e.get_choice(&f::SOURCE)?;
    let interp = interpolation(e)?;
    let pts = profile_points(e)?;
    let field = e.path_of(f::POINTS.key);
    let (period, default_offset) = if src == "wheel" {
        let c = e.get_or(&f::CIRCUMFERENCE, std::f64::consts::TAU * rwhl)?;
        (Some(c), pts.first().map(|p| p.0).unwrap_or(0.0))
    } else {
        (None, pts.first().map(|p| p.0).unwrap_or(0.0))
    };
    let offset = e.get_or(&f::OFFSET, default_offset)?;
    let prof = Profile::new(&pts, interp, period, &field)?;
    check_feature_width(&pts, &field)?;
    let span = match period {
        Some(c) => c,
        None => pts.last().map(|p| p.0).unwrap_or(0.0) - offset,
    };
    Ok((
        Source::Profile {
            profile: prof,
            offset_m: offset,
        },
        span.max(0.0),
    ))
}

/// The excitations as read: the sources, where the last ends (m), when the first
/// joint's gap passes (s) and where the last flat or profile ends (m).
struct Sources {
    sources: Vec<Source>,
    extent_m: f64,
    gap_s: Option<f64>,
    defect_end_m: f64,
}

/// Reads the `excitations` list (1 to 50), each through its own declarations
/// ([`super::inputs::excitation_joint`], `excitation_flat`, `excitation_profile`).
fn read_excitations(arr: &[Value], path: &str, rwhl: f64, speed: f64) -> Result<Sources> {
    let mut s = Sources {
        sources: Vec::new(),
        extent_m: 0.0,
        gap_s: None,
        defect_end_m: 0.0,
    };
    for (i, ev) in arr.iter().enumerate() {
        let p = format!("{path}[{i}]");
        let mut e = Obj::new(ev, &p)?;
        let ty = e.get_choice(&super::inputs::EXCITATION_TYPE)?;
        let (src, end) = match ty {
            "joint" => {
                let g = joint_geometry_inputs(&mut e)?;
                let start = e.get(&super::inputs::excitation_joint::START)?;
                if s.gap_s.is_none() {
                    s.gap_s = Some((start + g.gap_m()) / speed);
                }
                (
                    Source::Joint {
                        geom: g,
                        start_m: start,
                    },
                    start + g.gap_m() + 40e-3 * speed,
                )
            }
            "profile" => profile_source(&mut e, rwhl)?,
            _ => flat_source(&mut e, rwhl, speed)?,
        };
        e.finish()?;
        if ty != "joint" {
            s.defect_end_m = s.defect_end_m.max(end);
        }
        s.extent_m = s.extent_m.max(end);
        s.sources.push(src);
    }
    Ok(s)
}

/// The `excitations` array (required, 1 to 50 entries) and its path.
fn excitation_list<'a>(o: &mut Obj<'a>) -> Result<(&'a Vec<Value>, String)> {
    let key = super::inputs::impact::EXCITATIONS.key;
    let path = o.path_of(key);
    let arr = o.array_opt(key)?.ok_or(Error::Missing {
        field: path.clone(),
    })?;
    if arr.is_empty() || arr.len() > 50 {
        return Err(Error::invalid(
            &path,
            format!("expected 1 to 50 excitations, found {}", arr.len()),
        ));
    }
    Ok((arr, path))
}

/// Reads an impact scenario (also used by the sweeps for their common inputs).
pub fn parse_impact(o: &mut Obj<'_>) -> Result<ImpactScenario> {
    let speed = o.get(&super::inputs::impact::SPEED)?;
    let (arr, path) = excitation_list(o)?;
    let is_joint = arr
        .iter()
        .any(|e| e.get("type").and_then(Value::as_str) == Some("joint"));
    let table = vehicle_for_model(
        o,
        if is_joint {
            "table4_2_joint"
        } else {
            "table4_2_flat"
        },
    )?;
    let rwhl = table.rwhl();
    let solver = solver_inputs(o, 1e-6)?;
    let read = read_excitations(arr, &path, rwhl, speed)?;
    let exc = Excitation::new(speed, read.sources);
    let default_dur = (read.extent_m / speed
        + if read.gap_s.is_some() {
            0.0
        } else {
            sweep::FLAT_POST_S
        })
    .max(5e-3);
    let duration = &super::inputs::impact::DURATION;
    if !o.has(duration.key) && default_dur > 60.0 {
        return Err(Error::invalid(
            o.path_of(super::inputs::impact::SPEED.key),
            format!(
                "at this speed the run would last {} s (to the end of the excitations); at most 60 s: raise the speed or give inputs.duration",
                crate::format::g(default_dur)
            ),
        ));
    }
    let duration = o.get_or(duration, default_dur)?;
    let site = if exc.has_joint() {
        DefectSite::RailJoint
    } else {
        DefectSite::Wheel
    };
    let model = table.build(site, &solver.model)?;
    Ok(ImpactScenario {
        rwhl,
        model,
        exc,
        duration_s: duration,
        gap_s: read.gap_s,
        run: solver.run,
        defect_end_s: read.defect_end_m / speed,
    })
}

#[cfg(test)]
mod tests {
    use crate::scenario;
    use serde_json::json;

    fn cheap() -> serde_json::Value {
        json!({"rtol": 1e-4, "max_steps": 200000})
    }

    /// Issue 16 item 5: a window shorter than the flat impact warns (before: a silently
    /// lower peak, impact factor 1.00 at 1.5 ms).
    #[test]
    fn a_window_ending_before_the_flat_has_passed_warns() {
        let doc = |dur: Option<f64>| {
            let mut i = json!({"speed": "40 mph", "excitations": [{"type": "flat", "length": "2 in"}], "solver": cheap()});
            if let Some(d) = dur {
                i["duration"] = json!(d);
            }
            json!({"version": 1, "kind": "impact", "inputs": i})
        };
        let short = scenario::run(&doc(Some(1.5e-3))).expect("runs");
        assert!(
            short.warnings.iter().any(|w| w.contains("before the flat")),
            "{:?}",
            short.warnings
        );
        let full = scenario::run(&doc(None)).expect("runs");
        // the result lists the rows that entered it: a flat run has no LBA/G (R_c = 1/2)
        let used = full
            .readings
            .iter()
            .find(|r| r.starts_with("vehicle/track rows used"))
            .expect("rows-used reading");
        assert!(used.contains("wcar") && used.contains("rwhl"), "{used}");
        assert!(!used.contains("lba") && !used.contains("eirail"), "{used}");
        assert!(
            !full.warnings.iter().any(|w| w.contains("before the flat")),
            "{:?}",
            full.warnings
        );
    }

    /// Issue 16 item 5: a profile feature far narrower than the contact patch is refused
    /// with a message (before: 1e-9 in wide gave 3.7e10 kip).
    #[test]
    fn a_feature_narrower_than_the_minimum_is_refused() {
        let doc = json!({"version": 1, "kind": "impact", "inputs": {
            "speed": "40 mph", "solver": cheap(),
            "excitations": [{"type": "profile", "source": "rail", "x_unit": "in", "y_unit": "in",
                "points": [[0, 0], [10, 0], [10.000000001, -0.05], [20, 0]]}]}});
        let e = scenario::run(&doc).expect_err("refused");
        assert!(e.to_string().contains("narrower than"), "{e}");
    }
}
