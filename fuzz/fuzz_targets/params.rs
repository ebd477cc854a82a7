//! Parameter files (`dffp-params/1` JSON, any bytes): parsing never panics, an error is one
//! line, and a parameter set that parses writes back to itself and flies the head-on a little
//! with every state finite.
#![no_main]

use dffp::{Params, Protocol, World};
use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

/// Every numeric parameter.
const PATHS: [&str; 28] = [
    "ffp.fr_dist",
    "ffp.alpha",
    "dffp.fr_dist",
    "dffp.alpha",
    "dffp.dir_factor",
    "dffp.dir_ratio",
    "dffp.floor_min",
    "dffp.ceiling_max",
    "dffp.limit_margin",
    "dffp.altitude_band",
    "control.max_speed",
    "control.t_dist",
    "control.repulsion_gain",
    "control.waypoint_radius",
    "control.period_s",
    "drone.accel_h",
    "drone.climb_rate",
    "drone.descent_rate",
    "drone.accel_z",
    "drone.yaw_rate_deg_s",
    "drone.physics_dt_s",
    "comms.beacon_period_s",
    "comms.timeout_s",
    "comms.loss",
    "comms.latency_s",
    "comms.noise_sigma_m",
    "metrics.collision_distance_m",
    "metrics.stall_s",
];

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
            for protocol in [Protocol::Ffp, Protocol::Dffp] {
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
