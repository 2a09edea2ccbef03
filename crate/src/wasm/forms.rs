//! The wasm exports the page's forms and tables use instead of parsing or converting
//! anything themselves: a typed value to SI and to what the document stores, a
//! document value to SI, the quantity of a unit, a report figure in the other unit
//! system, the page's number format, the docs' quantity format, the CSV profile as the
//! core reads it, and the flat sweep split over workers and merged again. Thin
//! adapters over the core (units, format, scenario, sweep); no physics.

use js_sys::{Array, Float64Array, Object};
use wasm_bindgen::prelude::*;

use super::{errors_to_js, set, to_js};
use crate::error::Error;
use crate::formulas::flat::{self, FlatShape};
use crate::units::{self, Quantity, Stored, System};

/// A value typed into a field: `{ si, doc }`, `doc` what the document stores (a bare
/// number gets the display unit: "65" with US units on is "65 mph"). Rejects with
/// `[{ field, message }]`.
#[wasm_bindgen(js_name = parseTyped)]
pub fn parse_typed(
    text: &str,
    quantity_name: &str,
    system_name: &str,
    percent: bool,
    field: &str,
) -> Result<JsValue, JsValue> {
    let q = quantity(quantity_name, field)?;
    let sys = system(system_name)?;
    let (si, stored) = units::parse_typed(text, q, sys, percent, field).map_err(|e| err(&e))?;
    let o = Object::new();
    put(&o, "si", &JsValue::from_f64(si));
    let doc = match stored {
        Stored::Number(x) => JsValue::from_f64(x),
        Stored::Text(t) => JsValue::from_str(&t),
    };
    put(&o, "doc", &doc);
    Ok(o.into())
}

/// A value as a scenario document holds it (an SI number, or text with a unit; bare
/// text is SI, as the reader takes it) in SI; NaN when it is neither or unreadable.
#[wasm_bindgen(js_name = docToSi)]
pub fn doc_to_si(value: JsValue, quantity_name: &str) -> f64 {
    if let Some(x) = value.as_f64() {
        return x;
    }
    let (Some(text), Ok(q)) = (value.as_string(), quantity(quantity_name, "")) else {
        return f64::NAN;
    };
    units::parse_quantity(&text, q, "").unwrap_or(f64::NAN)
}

/// The quantity a unit string belongs to ("kip" -> "force"), or undefined.
#[wasm_bindgen(js_name = quantityOfUnit)]
pub fn quantity_of_unit(unit: &str) -> Option<String> {
    let q = Quantity::of_unit(unit)?;
    serde_json::to_value(q).ok()?.as_str().map(str::to_string)
}

/// A report figure printed in its quantity's US unit, in `system`: `{ v, unit }` (as
/// given for any other unit, e.g. "days").
#[wasm_bindgen(js_name = redisplay)]
pub fn redisplay(value: f64, unit: &str, system_name: &str) -> Result<JsValue, JsValue> {
    let sys = system(system_name)?;
    let (v, u) = units::redisplay(value, unit, sys).unwrap_or((value, ""));
    let o = Object::new();
    put(&o, "v", &JsValue::from_f64(v));
    let shown = if u.is_empty() { unit } else { u };
    put(&o, "unit", &JsValue::from_str(shown));
    Ok(o.into())
}

/// The deepest flat of `shape` ("rounded" or "fresh") on a wheel of radius `radius_m`
/// (m), m: the cap the core checks a flat's depth against (`flat::max_depth`), for the
/// page's range hint. NaN for another shape or a radius that is not positive and finite.
#[wasm_bindgen(js_name = flatDepthCap)]
pub fn flat_depth_cap(shape: &str, radius_m: f64) -> f64 {
    let shape = match shape {
        "rounded" => FlatShape::Rounded,
        "fresh" => FlatShape::Fresh,
        _ => return f64::NAN,
    };
    if !(radius_m > 0.0 && radius_m.is_finite()) {
        return f64::NAN;
    }
    flat::max_depth(shape, radius_m)
}

/// `x` with `sig` significant figures as the page shows numbers ("—" when not finite).
#[wasm_bindgen(js_name = formatNumber)]
pub fn format_number(x: f64, sig: usize) -> String {
    crate::format::sig(x, sig)
}

/// The profile CSV as the core reads it, columns in `x_unit` and `y_unit` (length
/// units): `{ x, y }` in m (`Float64Array`), at most `max_points` of them spread over
/// the whole profile (for a preview), and `n`, the number read. Rejects with the
/// core's `[{ field, message }]` (a line it cannot read, an unknown unit).
#[wasm_bindgen(js_name = csvProfile)]
pub fn csv_profile(
    text: &str,
    x_unit: &str,
    y_unit: &str,
    max_points: usize,
    field: &str,
) -> Result<JsValue, JsValue> {
    let factor = |u: &str, which: &str| {
        Quantity::Length.factor_of(u).ok_or_else(|| {
            err(&Error::invalid(
                format!("{field}.{which}"),
                format!(
                    "unit '{u}' is not a length unit; use one of: {}",
                    Quantity::Length.unit_list()
                ),
            ))
        })
    };
    let xf = factor(x_unit, "x_unit")?;
    let yf = factor(y_unit, "y_unit")?;
    let pts = crate::scenario::parse_csv(text, xf, yf, field).map_err(|e| err(&e))?;
    let step = pts.len().div_ceil(max_points.max(2)).max(1);
    let (x, y): (Vec<f64>, Vec<f64>) = pts.iter().step_by(step).copied().unzip();
    let o = Object::new();
    put(&o, "x", &Float64Array::from(x.as_slice()).into());
    put(&o, "y", &Float64Array::from(y.as_slice()).into());
    put(&o, "n", &JsValue::from_f64(pts.len() as f64));
    Ok(o.into())
}

/// A `flat_sweep` document (JSON text) split over `workers` by flat lengths (interleaved:
/// equal work): `{ docs, rows, lengths, speeds }`, each of `docs` the same scenario with
/// its own explicit `lengths` (SI) and all `speeds`; `rows[k]` the grid rows `docs[k]`
/// computes. Rejects with `[{ field, message }]` as the run would (the axes, the cell cap).
#[wasm_bindgen(js_name = flatSweepSplit)]
pub fn flat_sweep_split(text: &str, workers: usize) -> Result<JsValue, JsValue> {
    let doc = crate::scenario::parse_text(text).map_err(|e| err(&e))?;
    let (lengths, speeds) = crate::scenario::flat_sweep_axes(&doc).map_err(|e| err(&e))?;
    let rows = crate::sweep::interleave(lengths.len(), workers);
    let docs = Array::new();
    for ids in &rows {
        let mut d = doc.clone();
        if let Some(inp) = d.get_mut("inputs").and_then(|v| v.as_object_mut()) {
            for k in [
                "length_min",
                "length_max",
                "length_count",
                "speed_min",
                "speed_max",
                "speed_count",
            ] {
                inp.remove(k);
            }
            inp.insert(
                "lengths".into(),
                ids.iter().map(|&i| lengths[i]).collect::<Vec<_>>().into(),
            );
            inp.insert("speeds".into(), speeds.clone().into());
        }
        docs.push(&to_js(&d));
    }
    let o = Object::new();
    put(&o, "docs", &docs.into());
    put(&o, "rows", &to_js(&rows));
    put(
        &o,
        "lengths",
        &Float64Array::from(lengths.as_slice()).into(),
    );
    put(&o, "speeds", &Float64Array::from(speeds.as_slice()).into());
    Ok(o.into())
}

/// The grid values of the parts of a split sweep (`parts[k]`: the `Float64Array` of
/// `docs[k]`'s grid, `rows[k]` as `flatSweepSplit` gave) merged into one grid of
/// `nx` speeds per length.
#[wasm_bindgen(js_name = flatSweepMerge)]
pub fn flat_sweep_merge(rows: JsValue, parts: Array, nx: usize) -> Result<Float64Array, JsValue> {
    let rows: Vec<Vec<usize>> = serde_wasm_bindgen::from_value(rows).map_err(|e| {
        err(&Error::invalid(
            "rows",
            format!("not a list of row lists: {e}"),
        ))
    })?;
    let parts: Vec<Vec<f64>> = parts
        .iter()
        .map(|p| Float64Array::from(p).to_vec())
        .collect();
    let refs: Vec<&[f64]> = parts.iter().map(Vec::as_slice).collect();
    Ok(Float64Array::from(
        crate::sweep::merge_rows(&rows, &refs, nx).as_slice(),
    ))
}

/// An SI value in `system`'s display unit as the docs and the messages print it
/// (`"65 mph"`; four significant figures).
#[wasm_bindgen(js_name = formatQuantity)]
pub fn format_quantity(si: f64, quantity_name: &str, system_name: &str) -> Result<String, JsValue> {
    Ok(units::format_quantity(
        si,
        quantity(quantity_name, "quantity")?,
        system(system_name)?,
    ))
}

/// The human name of a quantity ("pressure" -> "pressure/modulus"), as the docs name it.
#[wasm_bindgen(js_name = quantityName)]
pub fn quantity_name(quantity_name: &str) -> Result<String, JsValue> {
    Ok(quantity(quantity_name, "quantity")?.name().to_string())
}

// --- helpers ---

fn err(e: &Error) -> JsValue {
    errors_to_js(e)
}

fn put(o: &Object, k: &str, v: &JsValue) {
    set(o, k, v);
}

fn quantity(name: &str, field: &str) -> Result<Quantity, JsValue> {
    serde_json::from_value(serde_json::Value::String(name.into()))
        .map_err(|_| err(&Error::invalid(field, format!("unknown quantity '{name}'"))))
}

fn system(name: &str) -> Result<System, JsValue> {
    System::parse(name, "units").map_err(|e| err(&e))
}
