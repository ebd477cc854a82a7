//! Shared by the fuzz targets: how close a number read back must be, and a scenario's.
// Each target uses part of it.
#![allow(dead_code)]

/// Equal to within a few units in the last place: serde_json's fast float parser (the same in
/// both builds; its exact one would cost the page 13 KB) may read a 17-digit number back one
/// unit off.
pub fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-15 * a.abs().max(b.abs())
}

/// Panics unless `s` written out and read back is `s`, numbers to a few ulps.
pub fn writes_back(s: &dffp::Scenario) {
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
