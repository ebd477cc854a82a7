//! KML files (any bytes, read as the command line reads them): never a panic, an error is one
//! line starting with the file name, and a scenario that imports is valid and writes back.
#![no_main]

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
    match dffp::scenario::from_file("fuzz.kml", text) {
        Err(e) => {
            let m = e.message();
            assert!(m.starts_with("fuzz.kml: ") && !m.contains('\n'), "{m}");
        }
        Ok(s) => {
            s.validate().expect("an imported scenario is valid");
            let back = dffp::Scenario::from_json(&s.to_json_pretty()).expect("it reads back");
            assert_eq!(back.drones.len(), s.drones.len());
            for (a, b) in back.drones.iter().zip(&s.drones) {
                assert_eq!((&a.id, a.avoids, a.land), (&b.id, b.avoids, b.land));
                assert!(close(a.depart_s, b.depart_s));
                let (pa, pb) = (a.route.iter().flatten(), b.route.iter().flatten());
                assert!(pa.zip(pb).all(|(x, y)| close(*x, *y)), "{a:?} {b:?}");
            }
            assert!(close(back.time_limit_s, s.time_limit_s));
        }
    }
});
