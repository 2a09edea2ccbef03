//! Fuzz target `fragment`: bytes → UTF-8 → `railimpact::scenario::decode_fragment`
//! (the share link's `#s=<base64url of the scenario JSON>`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        railimpact_fuzz::check_fragment(text);
    }
});
