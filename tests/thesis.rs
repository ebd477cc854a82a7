//! The thesis's experiments on this model: what must hold, and what is pinned.
#![cfg(not(target_arch = "wasm32"))]

use dffp::experiments::{self, THESIS_TABLE_5_1};
use dffp::scenario::builtin;
use dffp::sim::{run, RunReport};
use dffp::{Params, Protocol};

const SEED: u64 = 5;

fn flown(name: &str, p: Protocol, params: &Params) -> RunReport {
    run(&builtin(name).unwrap(), p, params, SEED).unwrap()
}

#[test]
fn baseline_times_match_the_thesis() {
    let params = Params::default();
    for row in THESIS_TABLE_5_1 {
        let r = flown(row.scenario, Protocol::None, &params);
        let t = r.mission_time_s.expect("baseline completes");
        let tol = if row.scenario == "TO" { 0.05 } else { 0.03 };
        let err = (t - row.min_time_s).abs() / row.min_time_s;
        assert!(
            err <= tol,
            "{}: {t} s vs thesis {} s ({:.1} %)",
            row.scenario,
            row.min_time_s,
            err * 100.0
        );
    }
}

#[test]
fn every_scenario_completes_and_dffp_halves_ffp_overhead() {
    let runs = experiments::table(&Params::default(), SEED).unwrap();
    assert_eq!(runs.len(), 15);
    let (mut ffp, mut dffp) = (0.0, 0.0);
    for r in &runs {
        assert!(
            r.completed,
            "{} under {} did not complete",
            r.scenario, r.protocol
        );
        let o = r.overhead_s.unwrap();
        match r.protocol.as_str() {
            "ffp" => ffp += o / 5.0,
            "dffp" => dffp += o / 5.0,
            _ => assert_eq!(o, 0.0),
        }
    }
    assert!(
        ffp > 0.0 && dffp <= ffp / 2.0,
        "mean overhead FFP {ffp} s, D-FFP {dffp} s"
    );
}

#[test]
fn exact_head_on_without_noise_is_pinned() {
    // With no noise the two drones stay on one line, where no force pushes sideways.
    let mut params = Params::default();
    params.comms.noise_sigma_m = 0.0;
    // D-FFP: each drone's command reverses, it yaws round toward it, its lobe leaves the other
    // drone, only the 4 m/s floor is left against 10 m/s attraction: they creep into each other.
    let d = flown("HO", Protocol::Dffp, &params);
    assert!(
        d.min_separation_m.unwrap() < 1.0,
        "{:?}",
        d.min_separation_m
    );
    assert_eq!(d.possible_collisions, 1);
    // FFP: a stall about 77 m apart, broken only by floating-point round-off after minutes.
    let f = flown("HO", Protocol::Ffp, &params);
    assert_eq!(f.possible_collisions, 0);
    assert!(f.overhead_s.is_none_or(|o| o > 100.0), "{:?}", f.overhead_s);
    assert!(f.min_separation_m.unwrap() > 70.0);
    // With the default 0.5 m noise the symmetry breaks at once.
    let n = flown("HO", Protocol::Ffp, &Params::default());
    assert!(n.overhead_s.unwrap() < 60.0);
}

#[test]
fn sweep_finds_a_safe_setting() {
    let params = Params::default();
    let missions = experiments::sweep_missions(&params, SEED).unwrap();
    let settings = experiments::sweep_settings();
    assert_eq!(settings.len() * missions.len(), 324);
    let mut rows: Vec<_> = settings
        .iter()
        .map(|&s| experiments::sweep_setting(s, &missions, &params, SEED).unwrap())
        .collect();
    experiments::rank(&mut rows);
    let best = &rows[0];
    assert!(
        best.safe,
        "no setting keeps all four missions at 10 m or more"
    );
    for r in &best.runs {
        assert!(r.completed && r.min_separation_m.unwrap() >= 10.0);
    }
    // Ranked: safe rows come first, by total overhead.
    let safe: Vec<f64> = rows
        .iter()
        .filter(|r| r.safe)
        .map(|r| r.total_overhead_s.unwrap())
        .collect();
    assert!(safe.windows(2).all(|w| w[0] <= w[1]));
    assert!(rows.iter().skip(safe.len()).all(|r| !r.safe));
}

#[test]
fn identical_input_identical_output() {
    let params = Params::default();
    let s = dffp::scenario::random::generate(25, 11).unwrap();
    let a = serde_json::to_string(&run(&s, Protocol::Dffp, &params, 11).unwrap()).unwrap();
    let b = serde_json::to_string(&run(&s, Protocol::Dffp, &params, 11).unwrap()).unwrap();
    assert_eq!(a, b);
    let c = serde_json::to_string(&run(&s, Protocol::Dffp, &params, 12).unwrap()).unwrap();
    assert_ne!(a, c, "the seed must change the noise");
}

#[test]
fn three_d_test_weaves_between_limits() {
    let s = builtin("3D").unwrap();
    let params = Params::default();
    let mut w = dffp::World::new(&s, Protocol::Dffp, &params, SEED).unwrap();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    while !w.done() {
        w.step();
        let d = &w.drones()[0];
        if d.status == dffp::sim::Status::Flying {
            lo = lo.min(d.craft.pos.z);
            hi = hi.max(d.craft.pos.z);
        }
    }
    let r = w.report(None);
    assert!(r.completed);
    assert_eq!(r.possible_collisions, 0);
    // It climbs toward the 40 m ceiling and dips toward the 20 m floor, never through them.
    assert!(hi > 36.0 && hi <= 40.5, "highest {hi}");
    assert!((19.5..24.0).contains(&lo), "lowest {lo}");
}

#[test]
fn loss_and_latency_run_clean() {
    let mut params = Params::default();
    params.comms.loss = 0.5;
    params.comms.latency_s = 0.4;
    for name in ["CR90", "HO"] {
        let r = flown(name, Protocol::Dffp, &params);
        assert!(r.completed, "{name}");
        let v = serde_json::to_value(&r).unwrap();
        assert!(!v.to_string().contains("NaN"));
    }
}

#[test]
fn landed_drones_are_not_obstacles() {
    // TO: uav2 ends 16 m short of uav1's landing spot and must wait while uav1 descends;
    // once uav1 is down it goes on. With landed drones still counted it would never finish.
    let r = flown("TO", Protocol::Dffp, &Params::default());
    assert!(r.completed);
    assert!(r.overhead_s.unwrap() > 5.0);
}
