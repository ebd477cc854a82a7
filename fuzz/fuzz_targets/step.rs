//! `dffp step` lines (any bytes): never a panic, an error is one line, and an answer is finite
//! with a command no faster than the speed cap.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(line) = std::str::from_utf8(data) else {
        return;
    };
    match dffp::step::step_json(line) {
        Err(e) => assert!(!e.message().contains('\n'), "{}", e.message()),
        Ok(o) => {
            let all = o.attraction.iter().chain(&o.repulsion).chain(&o.command);
            assert!(all.clone().all(|v| v.is_finite()));
            assert!(o.yaw.is_finite() && (0.0..std::f64::consts::TAU).contains(&o.yaw));
            // The speed cap is the line's `params.max_speed`, 10 m/s by default.
            let v: serde_json::Value =
                serde_json::from_str(line).expect("a line that steps is JSON");
            let cap = v["params"]["max_speed"].as_f64().unwrap_or(10.0);
            let speed = o.command.iter().map(|v| v * v).sum::<f64>().sqrt();
            assert!(speed <= cap * (1.0 + 1e-12), "{speed} > {cap}");
        }
    }
});
