//! The same reference tests in headless Chromium (wasm-bindgen-test).
#![cfg(target_arch = "wasm32")]
use wasm_bindgen_test::*;
wasm_bindgen_test_configure!(run_in_browser);
railimpact_reference_tests::reference_tests!(wasm_bindgen_test);
