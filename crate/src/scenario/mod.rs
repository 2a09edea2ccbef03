//! The scenario format (docs/SCENARIO.md): one versioned JSON document describes any
//! calculation — its kind and its inputs with units. It is the CLI's input, the web
//! page's share link, export and import.
//!
//! ```json
//! { "version": 1, "kind": "jenkins", "units": "us", "inputs": { "speed": "65 mph" } }
//! ```

mod closed_form;
mod dynamic;
mod traffic;

use serde_json::Value;

use crate::error::{Error, Result};
use crate::input::Obj;
use crate::output::Output;
use crate::units::System;

pub use closed_form::{flat_size, jenkins_inputs, joint_geometry_inputs, mass_of_weight};
pub use dynamic::{parse_impact, ImpactScenario};

/// The format version this build reads and writes.
pub const VERSION: u64 = 1;

/// Largest scenario document accepted, bytes (a 1e6-point profile fits).
pub const MAX_BYTES: usize = 64 * 1024 * 1024;

/// Every scenario kind, with a one-line description.
pub const KINDS: &[(&str, &str)] = &[
    ("hertz", "Hertz contact deflection and stiffness, Eqs 2-4"),
    (
        "jenkins",
        "British Rail P1/P2 at a dipped joint, Eqs 1, 4-6, with sensitivity",
    ),
    (
        "flat_geometry",
        "Wheel-flat depth and error shape, Eqs 8-9 and BR depths",
    ),
    (
        "joint_geometry",
        "Joint No. 50 dip and stiffness profile, Eqs 29-35",
    ),
    ("wave_speeds", "Rail stress-wave speeds, Eqs 13-15"),
    (
        "exceedance",
        "Traffic load exceedance and MGT, Eqs 11-12, Tables 3-1/3-3",
    ),
    (
        "exceedance_table",
        "Table 3-3 layout from a user's load-exceedance table",
    ),
    (
        "impact",
        "Time-domain 4-DOF impact (joint, flats, profiles), Tables 4-1/4-2",
    ),
    (
        "modes",
        "Linearised natural frequencies and mode shapes of the 4-DOF model",
    ),
    (
        "flat_sweep",
        "Flat length x speed grid of peak forces (Figs 4-10/4-11)",
    ),
    (
        "liftoff",
        "Zero-load (lift-off) critical speed for each flat length",
    ),
    ("joint_speed_sweep", "Joint P1/P2 versus speed (Fig 4-7)"),
    (
        "speed_limit",
        "Highest speed keeping the peak force below a limit, per flat",
    ),
    (
        "flat_from_reading",
        "Flat lengths that explain a detector reading at a speed",
    ),
];

/// A parsed envelope: kind, display system and the raw inputs.
pub struct Envelope<'a> {
    pub kind: &'a str,
    pub system: System,
    pub inputs: &'a Value,
}

static EMPTY: Value = Value::Null;

/// Parses the envelope of a scenario document.
pub fn envelope(doc: &Value) -> Result<Envelope<'_>> {
    let mut top = Obj::new(doc, "")?;
    let version = top.count_or("version", 0, u64::MAX, 0)?;
    if version != VERSION {
        return Err(Error::invalid(
            "version",
            if version == 0 {
                format!("required; this build reads \"version\": {VERSION}")
            } else {
                format!("version {version} is not supported; this build reads version {VERSION}")
            },
        ));
    }
    let kinds: Vec<&str> = KINDS.iter().map(|k| k.0).collect();
    let kind = match top.str_opt("kind")? {
        Some(k) if kinds.contains(&k) => k,
        Some(k) => {
            return Err(Error::invalid(
                "kind",
                format!(
                    "'{}' is not a scenario kind; use one of: {}",
                    k.chars().take(40).collect::<String>(),
                    kinds.join(", ")
                ),
            ))
        }
        None => {
            return Err(Error::Missing {
                field: "kind".into(),
            })
        }
    };
    let system = match top.str_opt("units")? {
        Some(s) => System::parse(s, "units")?,
        None => System::Us,
    };
    top.str_opt("title")?;
    top.str_opt("notes")?;
    let inputs = top.raw("inputs").unwrap_or(&EMPTY);
    top.finish()?;
    Ok(Envelope {
        kind,
        system,
        inputs,
    })
}

/// Parses JSON text (with a size guard) into a document.
pub fn parse_text(text: &str) -> Result<Value> {
    if text.len() > MAX_BYTES {
        return Err(Error::invalid(
            "",
            format!(
                "scenario is {} bytes; the limit is {} bytes",
                text.len(),
                MAX_BYTES
            ),
        ));
    }
    serde_json::from_str(text).map_err(|e| {
        Error::invalid(
            "",
            format!(
                "not valid JSON: {e} (line {}, column {})",
                e.line(),
                e.column()
            ),
        )
    })
}

/// Progress and cancellation for long runs: called with a fraction done; return
/// `false` to cancel.
pub type Progress<'a> = &'a mut dyn FnMut(f64) -> bool;

/// Runs a scenario document.
pub fn run(doc: &Value) -> Result<Output> {
    run_with_progress(doc, &mut |_| true)
}

/// Runs a scenario document, reporting progress.
pub fn run_with_progress(doc: &Value, progress: Progress<'_>) -> Result<Output> {
    let env = envelope(doc)?;
    let empty = serde_json::json!({});
    let inputs = if env.inputs.is_null() {
        &empty
    } else {
        env.inputs
    };
    let obj = Obj::new(inputs, "inputs")?;
    let out = match env.kind {
        "hertz" => closed_form::hertz(obj, env.system),
        "jenkins" => closed_form::jenkins(obj, env.system),
        "flat_geometry" => closed_form::flat_geometry(obj, env.system),
        "joint_geometry" => closed_form::joint_geometry(obj, env.system),
        "wave_speeds" => closed_form::wave_speeds(obj, env.system),
        "exceedance" => traffic::exceedance(obj, env.system),
        "exceedance_table" => traffic::exceedance_table(obj, env.system),
        "impact" => dynamic::impact(obj, env.system),
        "modes" => dynamic::modes(obj, env.system),
        "flat_sweep" => dynamic::flat_sweep(obj, env.system, progress),
        "liftoff" => dynamic::liftoff(obj, env.system, progress),
        "joint_speed_sweep" => dynamic::joint_speed_sweep(obj, env.system, progress),
        "speed_limit" => dynamic::speed_limit(obj, env.system, progress),
        "flat_from_reading" => dynamic::flat_from_reading(obj, env.system, progress),
        other => Err(Error::invalid(
            "kind",
            format!("'{other}' is not implemented"),
        )),
    }?;
    Ok(out)
}

/// Runs scenario JSON text.
pub fn run_text(text: &str) -> Result<Output> {
    run(&parse_text(text)?)
}
