//! Scenario files (`dffp-scenario/1` JSON, any bytes): parsing never panics, an error is one
//! line naming where, and a scenario that parses writes back to itself and flies a few steps
//! with every state finite.
#![no_main]

use dffp::{Params, Protocol, World};
use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match dffp::scenario::source::from_json_file("fuzz.json", text) {
        Err(e) => {
            let m = e.message();
            assert!(m.starts_with("fuzz.json: ") && !m.contains('\n'), "{m}");
        }
        Ok(s) => {
            s.validate().expect("a parsed scenario is valid");
            common::writes_back(&s);
            // A few steps of flight under each protocol: nothing NaN, nothing panics.
            if s.drones.len() <= 64 {
                for protocol in [Protocol::Ffp, Protocol::Dffp] {
                    let mut w = World::new(&s, protocol, &Params::default(), 1).expect("it flies");
                    w.advance(30);
                    let mut state = Vec::new();
                    w.write_state(&mut state);
                    assert!(state.iter().all(|v| v.is_finite()), "{state:?}");
                }
            }
        }
    }
});
