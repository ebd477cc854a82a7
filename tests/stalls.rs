//! Stalls, on the three cases the README explains: eight drones swapping places on a circle, the
//! exact head-on with no noise, and the random 50-drone mission of seed 1.
#![cfg(not(target_arch = "wasm32"))]
// Test code: a panic is how a test fails.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use dffp::metrics::stalls::Ended;
use dffp::scenario::{builtin, random, Scenario};
use dffp::sim::frame;
use dffp::{run, Params, Protocol, RunReport, World};

fn circle() -> Scenario {
    dffp::scenario::from_file(
        "tests/fixtures/circle8.json",
        include_str!("fixtures/circle8.json"),
    )
    .unwrap()
}

fn quiet() -> Params {
    let mut p = Params::default();
    p.comms.noise_sigma_m = 0.0;
    p
}

/// Every stall ended, each within the run, and the run completed.
fn all_recovered(r: &RunReport) {
    assert_eq!(r.ended, Some(Ended::Completed), "{}", r.protocol);
    let end = r.mission_time_s.unwrap();
    for s in &r.stalls {
        let until = s.until_s.unwrap();
        assert!(s.since_s + 30.0 <= until && until <= end, "{s:?}");
    }
}

#[test]
fn the_circle_jams_in_the_middle_and_unjams() {
    // Eight drones meet in the middle at once. Under both protocols some of them are held
    // still for more than 30 s by the crowd pushing from every side, then slip out as the
    // others pass; nobody stays stuck, nobody comes within 10 m.
    let s = circle();
    assert_eq!(s.drones.len(), 8);
    for (protocol, params) in [
        (Protocol::Ffp, Params::default()),
        (Protocol::Dffp, Params::default()),
        (Protocol::Ffp, quiet()),
        (Protocol::Dffp, quiet()),
    ] {
        let r = run(&s, protocol, &params, 5).unwrap();
        assert!(r.stalls.len() >= 4, "{protocol:?}: {:?}", r.stalls);
        all_recovered(&r);
        assert_eq!(r.possible_collisions, 0);
    }
}

#[test]
fn the_exact_head_on_stalls_under_ffp_only() {
    let ho = builtin("HO").unwrap();
    // FFP: the two hover face to face about 77 m apart from about 20 s; only round-off,
    // growing through the unstable sideways mode, lets them by some 220 s later.
    let ffp = run(&ho, Protocol::Ffp, &quiet(), 5).unwrap();
    all_recovered(&ffp);
    let ids: Vec<&str> = ffp.stalls.iter().map(|s| s.id.as_str()).collect();
    assert_eq!(ids, ["uav1", "uav2"]);
    for s in &ffp.stalls {
        assert!((19.0..21.0).contains(&s.since_s), "{s:?}");
        assert!(s.until_s.unwrap() > 230.0, "{s:?}");
        // Stuck on the line between their starts: x within centimetres of it.
        assert!(s.pos[0].abs() < 0.2, "{s:?}");
    }
    // D-FFP: no stand-off at all; the lobes swing off each other and the drones creep into
    // each other instead (the collision the README describes).
    let dffp = run(&ho, Protocol::Dffp, &quiet(), 5).unwrap();
    assert_eq!(dffp.stalls, []);
    assert_eq!(dffp.ended, Some(Ended::Completed));
    assert!(dffp.min_separation_m.unwrap() < 1.0);
}

#[test]
fn random_50_seed_1_ends_stalled() {
    // Six drones end in knots near the middle of the area, each held still by its neighbours'
    // fields for the last minutes; every other drone lands.
    let s = random::generate(50, 1).unwrap();
    let p = Params::default();
    let mut w = World::new(&s, Protocol::Dffp, &p, 1).unwrap();
    w.run_to_end();
    let r = w.report(None);
    assert_eq!(r.ended, Some(Ended::Stalled));
    let unfinished: Vec<&str> = r
        .drones
        .iter()
        .filter(|d| d.time_s.is_none())
        .map(|d| d.id.as_str())
        .collect();
    assert_eq!(unfinished.len(), 6, "{unfinished:?}");
    let mut stuck: Vec<&str> = r
        .stalls
        .iter()
        .filter(|s| s.until_s.is_none())
        .map(|s| s.id.as_str())
        .collect();
    stuck.sort_by_key(|id| s.index_of(id));
    assert_eq!(stuck, unfinished);
    // The frame marks exactly those drones.
    let mut state = Vec::new();
    w.write_state(&mut state);
    for (i, d) in s.drones.iter().enumerate() {
        let flag = state[i * frame::STRIDE + frame::STALLED];
        assert_eq!(flag == 1.0, stuck.contains(&d.id.as_str()), "{}", d.id);
    }
    // A longer stall threshold sees fewer stalls; past the run's length, none.
    let mut long = p.clone();
    long.metrics.stall_s = 600.0;
    let r = run(&s, Protocol::Dffp, &long, 1).unwrap();
    assert_eq!((r.stalls.len(), r.ended), (0, Some(Ended::TimeLimit)));
}

#[test]
fn a_held_drone_is_not_stalled() {
    // Held for a minute, then dropped: no stall, and it starts afresh from where it is dropped.
    let mut w = World::new(
        &builtin("CR90").unwrap(),
        Protocol::Dffp,
        &Params::default(),
        5,
    )
    .unwrap();
    w.advance(100);
    for _ in 0..3000 {
        w.hold(0, 500.0, 500.0).unwrap();
        w.step();
    }
    assert!(!w.stalls().stalled(0));
    w.release(0);
    w.run_to_end();
    let r = w.report(None);
    assert_eq!((r.stalls.len(), r.ended), (0, Some(Ended::Completed)));
}
