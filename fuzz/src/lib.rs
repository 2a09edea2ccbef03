//! What the fuzz targets check, shared by both: the project's rule that every input
//! gets `Ok` with finite numbers or an `Err` that names its field (with a message),
//! never a panic. A violation panics, which libFuzzer records as a crash.

use std::time::{Duration, Instant};

use railimpact::output::{Cell, Output};
use railimpact::{scenario, Error};
use serde_json::Value;

/// Step budget given to every fuzzed time-domain run (a larger one is lowered to this,
/// so one input costs milliseconds, not the default 2,000,000 steps).
pub const FUZZ_MAX_STEPS: u64 = 20_000;
/// Sweeps still running after this are cancelled (`Error::Cancelled`, a valid outcome).
pub const FUZZ_SWEEP_CAP: Duration = Duration::from_millis(500);

/// Open bugs outside the fuzzed files, tolerated unless RAILIMPACT_STRICT=1 (see
/// tests/tests/robustness.rs, KNOWN_NON_FINITE): a joint run that ends before its
/// P1/P2 windows reports -inf/NaN P1 and P2.
fn known_non_finite(kind: &str, key: &str) -> bool {
    kind == "impact"
        && [
            "p1",
            "t_p1_after_gap",
            "p1_tie_plate",
            "p2",
            "p2_unfiltered",
            "t_p2_after_p1",
        ]
        .contains(&key)
        && std::env::var("RAILIMPACT_STRICT").map_or(true, |v| v != "1")
}

const TIME_DOMAIN: [&str; 7] = [
    "impact",
    "modes",
    "flat_sweep",
    "liftoff",
    "joint_speed_sweep",
    "speed_limit",
    "flat_from_reading",
];

/// Lowers `inputs.solver.max_steps` of a time-domain document to [`FUZZ_MAX_STEPS`]
/// (inserting it when absent). Anything malformed is left for the reader to refuse.
fn bound_cost(doc: &mut Value) {
    let time_domain = doc
        .get("kind")
        .and_then(Value::as_str)
        .is_some_and(|k| TIME_DOMAIN.contains(&k));
    if !time_domain {
        return;
    }
    let Some(inputs) = doc.get_mut("inputs").and_then(Value::as_object_mut) else {
        return;
    };
    let solver = inputs
        .entry("solver")
        .or_insert_with(|| Value::Object(Default::default()));
    let Some(solver) = solver.as_object_mut() else {
        return;
    };
    let steps = solver
        .entry("max_steps")
        .or_insert_with(|| FUZZ_MAX_STEPS.into());
    if steps.as_f64().is_some_and(|n| n > FUZZ_MAX_STEPS as f64) {
        *steps = FUZZ_MAX_STEPS.into();
    }
}

/// The `scenario` target: UTF-8 text through `scenario::run_text`. Closed-form kinds
/// go through `run_text` itself; time-domain ones through its two halves
/// (`parse_text`, then `run_with_progress`) with the step budget bounded in between.
pub fn check_scenario_text(text: &str) {
    let mut doc = match scenario::parse_text(text) {
        Ok(doc) => doc,
        Err(e) => return check_error(&e, text),
    };
    let kind = doc
        .get("kind")
        .and_then(Value::as_str)
        .unwrap_or("")
        .to_string();
    let res = if TIME_DOMAIN.contains(&kind.as_str()) {
        bound_cost(&mut doc);
        let t0 = Instant::now();
        scenario::run_with_progress(&doc, &mut |_| t0.elapsed() < FUZZ_SWEEP_CAP)
    } else {
        scenario::run_text(text)
    };
    match res {
        Ok(out) => check_output(&kind, &out, text),
        Err(e) => check_error(&e, text),
    }
}

/// The `fragment` target: the share-link decoder. Errors name "fragment"; accepted
/// links agree with an independent base64url decoder and parse as the same JSON.
pub fn check_fragment(text: &str) {
    use base64::Engine as _;
    let res = scenario::decode_fragment(text);
    let payload = text.strip_prefix('#').unwrap_or(text);
    let payload = payload.strip_prefix("s=").unwrap_or(payload);
    let payload = payload.trim_end_matches('=');
    let reference = base64::engine::general_purpose::URL_SAFE_NO_PAD
        .decode(payload)
        .ok()
        .and_then(|b| String::from_utf8(b).ok())
        .and_then(|s| serde_json::from_str::<Value>(&s).ok());
    match (&res, reference) {
        (Ok(v), Some(r)) => assert_eq!(*v, r, "decoders disagree on {text:?}"),
        (Ok(v), None) => panic!("accepted {text:?} as {v} but base64url/JSON refuse it"),
        (Err(e), Some(_)) if !payload.is_empty() && payload.len() <= 1_398_104 => {
            panic!("refused {text:?} ({e}) but it is valid base64url of JSON")
        }
        (Err(e), _) => {
            assert_eq!(e.field(), scenario::FRAGMENT_FIELD, "{e} for {text:?}");
            assert!(!e.to_string().trim().is_empty());
        }
    }
    if let Ok(doc) = res {
        // what the page does next: read the envelope
        if let Err(e) = scenario::envelope(&doc) {
            check_error(&e, text);
        }
    }
}

fn check_error(e: &Error, input: &str) {
    let msg = e.to_string();
    assert!(!msg.trim().is_empty(), "empty message for {input:?}");
    if matches!(e, Error::Cancelled) {
        return;
    }
    let field = e.field();
    assert!(
        !field.trim().is_empty(),
        "error with no field: {e:?} for {input:?}"
    );
    assert!(msg.contains(field), "'{msg}' does not name '{field}'");
}

fn check_output(kind: &str, out: &Output, input: &str) {
    for s in &out.scalars {
        assert!(
            s.si.is_finite() || known_non_finite(kind, &s.key),
            "scalar {} = {} for {input:?}",
            s.key,
            s.si
        );
    }
    for t in &out.tables {
        for r in &t.rows {
            assert_eq!(r.len(), t.columns.len(), "table {}", t.key);
            for c in r {
                if let Cell::Num(x) = c {
                    assert!(x.is_finite(), "table {} holds {x} for {input:?}", t.key);
                }
            }
        }
    }
    for s in &out.series {
        for (_, y) in &s.y {
            assert_eq!(y.len(), s.x_data.len(), "series {}", s.key);
        }
        for v in s.x_data.iter().chain(s.y.iter().flat_map(|y| y.1.iter())) {
            assert!(v.is_finite(), "series {} holds {v} for {input:?}", s.key);
        }
    }
    for g in &out.grids {
        assert_eq!(g.z_data.len(), g.x_data.len() * g.y_data.len());
        for v in g.x_data.iter().chain(&g.y_data).chain(&g.z_data) {
            assert!(v.is_finite(), "grid {} holds {v} for {input:?}", g.key);
        }
    }
    // the adapters' formats must not panic either
    std::hint::black_box((out.to_json(), out.to_text(), out.to_csv()));
}
