//! Fuzz target `scenario`: bytes → UTF-8 → `railimpact::scenario::run_text`.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        railimpact_fuzz::check_scenario_text(text);
    }
});
