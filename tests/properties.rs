//! Property tests: random scenario files, parameter sets, drags and live parameter changes.
//! Whatever the input, nothing panics, every run ends by its time limit, and no state or figure
//! is ever NaN or infinite. Files that parse write back to themselves.
//!
//! `PROPTEST_CASES=1000 cargo test --release --test properties` for a longer search.
#![cfg(not(target_arch = "wasm32"))]
// Test code: a panic is how a test fails.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use dffp::scenario::{DroneSpec, Scenario, SCENARIO_FORMAT};
use dffp::{Params, Protocol, RunReport, World};
use proptest::prelude::*;

/// A point in a 1.2 km box, 0 to 150 m up; often on a coarse lattice, so that drones share
/// starts, waypoints and whole routes (the degenerate cases: coincident drones, zero legs).
fn point() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        (-600.0..600.0f64, -600.0..600.0f64, 0.0..150.0f64).prop_map(|(x, y, z)| [x, y, z]),
        (-3i32..3, -3i32..3, 0i32..3).prop_map(|(x, y, z)| [
            f64::from(x) * 100.0,
            f64::from(y) * 100.0,
            f64::from(z) * 40.0
        ]),
    ]
}

fn drone(i: usize) -> impl Strategy<Value = DroneSpec> {
    (
        prop::collection::vec(point(), 2..5),
        any::<bool>(),
        prop_oneof![Just(0.0), 0.0..30.0f64],
        any::<bool>(),
        any::<u8>(),
    )
        .prop_map(move |(route, coop, depart_s, land, k)| DroneSpec {
            id: format!("d{i}"),
            route,
            // Mostly cooperating, as in the thesis's missions.
            avoids: coop || k % 4 != 0,
            depart_s,
            land,
        })
}

fn scenario() -> impl Strategy<Value = Scenario> {
    (1usize..7, 5.0..150.0f64)
        .prop_flat_map(|(n, limit)| {
            let drones: Vec<_> = (0..n).map(drone).collect();
            (drones, Just(limit))
        })
        .prop_map(|(drones, time_limit_s)| Scenario {
            format: SCENARIO_FORMAT.into(),
            name: "prop".into(),
            description: String::new(),
            drones,
            time_limit_s,
        })
}

/// A valid parameter set with physics step `dt`, every field in a wide range.
fn params_with_dt(dt: f64) -> impl Strategy<Value = Params> {
    (
        (1.0..150.0f64, 1.0..150.0f64, 1.0..150.0f64, 1.0..150.0f64),
        (0.1..12.0f64, 0.0..1.0f64, 0.0..60.0f64, 0.0..200.0f64),
        (0.5..25.0f64, 0.0..150.0f64, 0.0..5.0f64, 0.5..30.0f64),
        (1u32..20, 1u32..20),
        (
            0.2..8.0f64,
            0.2..5.0f64,
            0.2..5.0f64,
            0.2..4.0f64,
            5.0..240.0f64,
        ),
        (0.0..1.0f64, 0.0..2.0f64, 0.0..5.0f64, 0.5..10.0f64),
        (1.0..30.0f64, 1.0..60.0f64, 0.0..20.0f64),
    )
        .prop_map(move |(f, d, c, ticks, m, k, x)| {
            let mut p = Params::default();
            (p.ffp.fr_dist, p.ffp.alpha, p.dffp.fr_dist, p.dffp.alpha) = f;
            (p.dffp.dir_factor, p.dffp.dir_ratio, p.dffp.floor_min) = (d.0, d.1, d.2);
            p.dffp.ceiling_max = p.dffp.floor_min + 1.0 + d.3;
            (
                p.control.max_speed,
                p.control.t_dist,
                p.control.repulsion_gain,
            ) = (c.0, c.1, c.2);
            p.control.waypoint_radius = c.3;
            p.drone.physics_dt_s = dt;
            p.control.period_s = f64::from(ticks.0) * dt;
            p.comms.beacon_period_s = f64::from(ticks.1) * dt;
            (p.drone.accel_h, p.drone.climb_rate, p.drone.descent_rate) = (m.0, m.1, m.2);
            (p.drone.accel_z, p.drone.yaw_rate_deg_s) = (m.3, m.4);
            (p.comms.loss, p.comms.latency_s, p.comms.noise_sigma_m) = (k.0, k.1, k.2);
            p.comms.timeout_s = k.3;
            p.metrics.collision_distance_m = x.0;
            p.metrics.stall_s = x.1;
            (p.dffp.limit_margin, p.dffp.altitude_band) = (x.2, x.2 / 3.0);
            p.validate().unwrap();
            p
        })
}

fn params() -> impl Strategy<Value = Params> {
    prop_oneof![Just(0.01), Just(0.02), Just(0.05)].prop_flat_map(params_with_dt)
}

/// Something the lab does mid-run: a drag (hold, then release) or new parameters.
#[derive(Debug, Clone)]
enum Act {
    Hold(usize, [f64; 3]),
    Release(usize),
    SetParams(Params),
    /// Parameters with another physics step: refused, the run goes on unchanged.
    SetParamsNewDt(Params),
}

fn act() -> impl Strategy<Value = Act> {
    prop_oneof![
        (0usize..8, point()).prop_map(|(i, p)| Act::Hold(i, p)),
        (0usize..8).prop_map(Act::Release),
        params_with_dt(0.02).prop_map(Act::SetParams),
        params_with_dt(0.05).prop_map(Act::SetParamsNewDt),
    ]
}

fn all_finite(w: &World) {
    let mut state = Vec::new();
    w.write_state(&mut state);
    for (k, v) in state.iter().enumerate() {
        assert!(v.is_finite(), "state[{k}] = {v} at t = {}", w.time_s());
    }
}

fn report_finite(r: &RunReport) {
    let n = r.drones.len() as u64;
    assert!(r.possible_collisions <= n * n.saturating_sub(1) / 2);
    let opts = [
        r.mission_time_s,
        r.overhead_s,
        r.baseline_time_s,
        r.min_separation_m,
    ];
    for v in opts.iter().flatten() {
        assert!(v.is_finite(), "{r:?}");
    }
    assert!(r.min_separation_m.is_none_or(|m| m >= 0.0));
    for d in &r.drones {
        assert!(
            d.path_length_m.is_finite() && d.path_length_m >= 0.0,
            "{d:?}"
        );
        assert!(d.time_s.is_none_or(f64::is_finite));
    }
    for s in &r.stalls {
        assert!(
            s.since_s.is_finite() && s.pos.iter().all(|v| v.is_finite()),
            "{s:?}"
        );
    }
    assert!(r.ended.is_some());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn any_scenario_and_parameters_fly_to_their_limit(s in scenario(), p in params(), seed in any::<u32>()) {
        for protocol in Protocol::ALL {
            let mut w = World::new(&s, protocol, &p, u64::from(seed)).unwrap();
            let mut steps = 0u64;
            while !w.done() {
                w.step();
                steps += 1;
                if steps % 97 == 0 {
                    all_finite(&w);
                }
            }
            // Done by the time limit, at the latest on the step that reaches it.
            prop_assert!(w.time_s() < s.time_limit_s + p.drone.physics_dt_s + 1e-9);
            all_finite(&w);
            report_finite(&w.report(None));
        }
    }

    #[test]
    fn drags_and_live_parameters_never_break_a_run(
        s in scenario(),
        acts in prop::collection::vec((1u64..400, act()), 1..12),
        protocol in prop::sample::select(Protocol::ALL.to_vec()),
    ) {
        let mut w = World::new(&s, protocol, &Params::default(), 5).unwrap();
        for (ticks, a) in acts {
            w.advance(ticks);
            match a {
                Act::Hold(i, [x, y, z]) => {
                    // A drone that does not exist is an error, never a panic.
                    let r = w.hold_at(i, x, y, z);
                    prop_assert_eq!(r.is_ok(), i < s.drones.len());
                }
                Act::Release(i) => w.release(i),
                Act::SetParams(p) => w.set_params(&p).unwrap(),
                Act::SetParamsNewDt(p) => {
                    let before = w.params().clone();
                    prop_assert!(w.set_params(&p).is_err());
                    prop_assert_eq!(w.params(), &before);
                }
            }
            all_finite(&w);
        }
        for i in 0..s.drones.len() {
            w.release(i);
        }
        w.run_to_end();
        prop_assert!(w.done());
        all_finite(&w);
        report_finite(&w.report(None));
    }

    /// Numbers as a file holds them: to a micrometre, at most 15 significant digits here.
    /// (serde_json's fast parser, the same natively and in the page, may read a 17-digit
    /// number one unit in the last place off; its exact parser would cost the page 13 KB.)
    #[test]
    fn scenario_and_parameter_files_write_back_to_themselves(s in scenario(), p in params()) {
        let q = |v: f64| (v * 1e6).round() / 1e6;
        let mut s = s;
        for d in &mut s.drones {
            d.depart_s = q(d.depart_s);
            for c in d.route.iter_mut().flatten() {
                *c = q(*c);
            }
        }
        s.time_limit_s = q(s.time_limit_s);
        let mut text = serde_json::to_value(&p).unwrap();
        for section in text.as_object_mut().unwrap().values_mut() {
            for v in section.as_object_mut().into_iter().flat_map(|o| o.values_mut()) {
                // Numbers only: the ArduSim-like model's switches are booleans.
                if let Some(x) = v.as_f64() {
                    *v = serde_json::json!(q(x));
                }
            }
        }
        let p: Params = serde_json::from_value(text).unwrap();
        let back = Scenario::from_json(&s.to_json_pretty()).unwrap();
        prop_assert_eq!(back, s);
        let mut back = Params::from_json(&p.to_json_pretty()).unwrap();
        // The file says what it is (`"format": "dffp-params/1"`); every number must come back.
        back.format.clone_from(&p.format);
        prop_assert_eq!(back, p);
    }
}
