//! The WebAssembly adapter: the only module that touches wasm-bindgen, js-sys,
//! web-sys and plotters-canvas. It holds no physics: it parses text, calls the same
//! core the native tests use, and converts results — bulk series as `Float64Array`,
//! errors as a list of `{ field, message }`.

use js_sys::{Array, Float64Array, Object, Reflect};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::output::{suffix, Output};

/// Installs a panic hook that reports panics on the console with their message. No
/// user input should reach a panic; this is the safety net that keeps one readable.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        web_sys::console::error_1(&JsValue::from_str(&format!("railimpact panic: {info}")));
    }));
}

/// The crate version, for the page footer.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

fn errors_to_js(e: &Error) -> JsValue {
    let arr = Array::new();
    arr.push(&to_js(&e.to_field_message()));
    arr.into()
}

fn to_js<T: Serialize + ?Sized>(v: &T) -> JsValue {
    let ser = serde_wasm_bindgen::Serializer::json_compatible();
    v.serialize(&ser).unwrap_or(JsValue::NULL)
}

/// The result object: the JSON result with every series and grid array replaced by a
/// `Float64Array`.
fn output_to_js(out: &Output) -> JsValue {
    let mut json = out.to_json();
    // series and grids go across as typed arrays, not JSON arrays of numbers
    if let Some(m) = json.as_object_mut() {
        m.remove("series");
        m.remove("grids");
    }
    let obj = to_js(&json);
    let series = Object::new();
    for s in &out.series {
        let so = Object::new();
        set(&so, "title", &JsValue::from_str(&s.title));
        set(&so, "log_y", &JsValue::from_bool(s.log_y));
        set(&so, &format!("{}{}", s.x.key, suffix(s.x.quantity)), &f64s(&s.x_data));
        for (c, d) in &s.y {
            set(&so, &format!("{}{}", c.key, suffix(c.quantity)), &f64s(d));
        }
        set(&series, &s.key, &so);
    }
    let grids = Object::new();
    for g in &out.grids {
        let go = Object::new();
        set(&go, "title", &JsValue::from_str(&g.title));
        set(&go, "nx", &JsValue::from_f64(g.x_data.len() as f64));
        set(&go, "ny", &JsValue::from_f64(g.y_data.len() as f64));
        set(&go, &format!("{}{}", g.x.key, suffix(g.x.quantity)), &f64s(&g.x_data));
        set(&go, &format!("{}{}", g.y.key, suffix(g.y.quantity)), &f64s(&g.y_data));
        set(&go, &format!("{}{}", g.z.key, suffix(g.z.quantity)), &f64s(&g.z_data));
        set(&grids, &g.key, &go);
    }
    if obj.is_object() {
        set(&obj, "series", &series);
        set(&obj, "grids", &grids);
    }
    obj
}

fn set(o: &JsValue, k: &str, v: &JsValue) {
    // Reflect::set only fails on frozen objects or non-objects; ours are fresh objects
    if Reflect::set(o, &JsValue::from_str(k), v).is_err() {
        web_sys::console::warn_1(&JsValue::from_str("railimpact: could not set a result field"));
    }
}

fn f64s(v: &[f64]) -> JsValue {
    Float64Array::from(v).into()
}

/// Runs a scenario document (JSON text). Resolves to the result object, or rejects
/// with an array of `{ field, message }`.
#[wasm_bindgen(js_name = runScenario)]
pub fn run_scenario(text: &str) -> Result<JsValue, JsValue> {
    crate::scenario::run_text(text)
        .map(|o| output_to_js(&o))
        .map_err(|e| errors_to_js(&e))
}

/// Runs a scenario with a progress callback `(fraction) => boolean`; returning false
/// cancels the run (it then rejects with field "" and message "cancelled").
#[wasm_bindgen(js_name = runScenarioWithProgress)]
pub fn run_scenario_with_progress(text: &str, progress: &js_sys::Function) -> Result<JsValue, JsValue> {
    let doc = crate::scenario::parse_text(text).map_err(|e| errors_to_js(&e))?;
    let mut cb = |f: f64| {
        progress
            .call1(&JsValue::NULL, &JsValue::from_f64(f))
            .map(|v| v.as_bool().unwrap_or(true))
            .unwrap_or(true)
    };
    crate::scenario::run_with_progress(&doc, &mut cb)
        .map(|o| output_to_js(&o))
        .map_err(|e| errors_to_js(&e))
}

/// Plain-text report of a scenario (as `railimpact run --format table`).
#[wasm_bindgen(js_name = runScenarioText)]
pub fn run_scenario_text(text: &str, format: &str) -> Result<String, JsValue> {
    let out = crate::scenario::run_text(text).map_err(|e| errors_to_js(&e))?;
    Ok(match format {
        "csv" => out.to_csv(),
        "json" => out.to_json().to_string(),
        _ => out.to_text(),
    })
}

/// The validation table (as `railimpact validate --json`), computed in the browser.
#[wasm_bindgen(js_name = validationRows)]
pub fn validation_rows() -> JsValue {
    to_js(&crate::validate::rows())
}

/// The list of scenario kinds with descriptions.
#[wasm_bindgen(js_name = scenarioKinds)]
pub fn scenario_kinds() -> JsValue {
    to_js(&crate::scenario::KINDS)
}
