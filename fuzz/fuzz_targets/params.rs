//! Parameter files (`dffp-params/1` JSON, any bytes): parsing never panics, an error is one
//! line, and a parameter set that parses writes back to itself and flies the head-on a little
//! with every state finite.
#![no_main]

use dffp::params::PATHS;
use dffp::{Params, Protocol, World};
use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Params::from_json(text) {
        Err(e) => assert!(!e.message().contains('\n'), "{}", e.message()),
        Ok(p) => {
            let back = Params::from_json(&p.to_json_pretty()).expect("it reads back");
            for path in PATHS {
                let (a, b) = (
                    back.get(path).expect("a path"),
                    p.get(path).expect("a path"),
                );
                assert!(common::close(a, b), "{path}: {a} {b}");
            }
            let ho = dffp::scenario::builtin("HO").expect("HO is built in");
            for protocol in Protocol::ALL {
                let mut w = World::new(&ho, protocol, &p, 3).expect("valid parameters fly");
                w.advance(40);
                let mut state = Vec::new();
                w.write_state(&mut state);
                assert!(state.iter().all(|v| v.is_finite()), "{state:?}");
                let r = w.report(None);
                assert!(r.drones.iter().all(|d| d.path_length_m.is_finite()));
            }
        }
    }
});
