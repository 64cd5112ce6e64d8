//! A `.ssm` parameter mapping (master/src/ssp/ssm.rs): entries or an error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = cosim::ssp::parse_ssm(text, "mapping.ssm");
    }
});
