//! Scenario files (`dffp-scenario/1` JSON, any bytes): parsing never panics, an error is one
//! line naming where, and a scenario that parses writes back to itself and flies a few steps
//! with every state finite.
#![no_main]

use dffp::{Params, Protocol, World};
use libfuzzer_sys::fuzz_target;

/// Equal to within a few units in the last place: serde_json's fast float parser (the same in
/// both builds; its exact one would cost the page 13 KB) may read a 17-digit number back one
/// unit off.
fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-15 * a.abs().max(b.abs())
}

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
            let back = dffp::Scenario::from_json(&s.to_json_pretty()).expect("it reads back");
            assert_eq!(back.drones.len(), s.drones.len());
            for (a, b) in back.drones.iter().zip(&s.drones) {
                assert_eq!((&a.id, a.avoids, a.land), (&b.id, b.avoids, b.land));
                assert!(close(a.depart_s, b.depart_s));
                let (pa, pb) = (a.route.iter().flatten(), b.route.iter().flatten());
                assert!(pa.zip(pb).all(|(x, y)| close(*x, *y)), "{a:?} {b:?}");
            }
            assert!(close(back.time_limit_s, s.time_limit_s));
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
