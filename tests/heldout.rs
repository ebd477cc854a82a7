//! SD-FFP's properties on a subset of the held-out set: the hard-case families and random
//! missions at the held-out set's first ten seeds (101-110), which no parameter was tuned on
//! (`dffp compare --set heldout` flies the whole set, 100 seeds), on the default channel (white
//! beacon noise σ 0.5 m, no loss, no latency).
//!
//! Two properties: every pair keeps 10 m (no loss of separation) in every family and random
//! mission; and every cooperating drone reaches its end. Where drones share an end or a
//! waypoint (`pad`, `junction`) the second holds through SD-FFP's sequencing rule
//! (`protocol::sequencing`: first come, first served, the others waiting at a hold point), so
//! those two families fly thirty seeds (101-130), and the same runs with the rule switched off
//! (`sdffp.hold_m` 0) must leave drones short: the rule is what lets them finish.
#![cfg(not(target_arch = "wasm32"))]
// Test code: a panic is how a test fails.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use dffp::experiments::compare::{Case, Set, DESIGN_LAST_SEED};
use dffp::{Params, Protocol, World};

/// The held-out seeds this subset flies: the set's first ten (about 3 s in all here; the
/// whole set is `dffp compare --set heldout`).
fn seeds() -> Vec<u64> {
    Set::Heldout.seeds(None, Some(10)).unwrap()
}

/// What one run shows of the two properties.
struct Outcome {
    what: String,
    min_separation_m: f64,
    los_events: usize,
    unfinished: Vec<String>,
}

fn fly(case: &Case) -> Vec<Outcome> {
    fly_with(case, &Params::default(), seeds())
}

fn fly_with(case: &Case, params: &Params, seeds: Vec<u64>) -> Vec<Outcome> {
    seeds
        .into_iter()
        .map(|seed| {
            let s = case.scenario(seed).unwrap();
            let mut w = World::new(&s, Protocol::Sdffp, params, seed).unwrap();
            w.run_to_end();
            let r = w.report(None);
            Outcome {
                what: format!("{} seed {seed}", case.label()),
                min_separation_m: r.min_separation_m.unwrap_or(f64::INFINITY),
                los_events: r.los_events as usize,
                unfinished: r
                    .drones
                    .iter()
                    .zip(&s.drones)
                    .filter(|(d, spec)| spec.avoids && d.time_s.is_none())
                    .map(|(d, _)| d.id.clone())
                    .collect(),
            }
        })
        .collect()
}

/// Asserts separation in every run of `case`, and with `finishes` every drone at its end.
fn holds(case: Case, finishes: bool) {
    let runs = fly(&case);
    assert_eq!(runs.len(), 10);
    holds_in(&runs, finishes);
}

fn holds_in(runs: &[Outcome], finishes: bool) {
    let apart: Vec<String> = runs
        .iter()
        .filter(|o| o.los_events > 0 || o.min_separation_m < 10.0)
        .map(|o| {
            format!(
                "{}: min {:.2} m, {} LoS",
                o.what, o.min_separation_m, o.los_events
            )
        })
        .collect();
    assert!(
        apart.is_empty(),
        "SD-FFP lost separation:\n{}",
        apart.join("\n")
    );
    if finishes {
        let late: Vec<String> = runs
            .iter()
            .filter(|o| !o.unfinished.is_empty())
            .map(|o| format!("{}: unfinished {:?}", o.what, o.unfinished))
            .collect();
        assert!(
            late.is_empty(),
            "SD-FFP left drones short:\n{}",
            late.join("\n")
        );
    }
}

#[test]
fn the_subset_is_held_out() {
    let s = seeds();
    assert_eq!(s, (101..=110).collect::<Vec<_>>());
    assert!(s.iter().all(|&x| x > DESIGN_LAST_SEED));
}

#[test]
fn rings_keep_10_m_and_finish() {
    holds(Case::Family("ring"), true);
}

#[test]
fn crossing_streams_keep_10_m_and_finish() {
    holds(Case::Family("streams"), true);
}

#[test]
fn walls_keep_10_m_and_finish() {
    holds(Case::Family("wall"), true);
}

#[test]
fn hovering_obstacles_keep_10_m_and_finish() {
    holds(Case::Family("hover"), true);
}

#[test]
fn vertical_crossings_keep_10_m_and_finish() {
    holds(Case::Family("vertical"), true);
}

#[test]
fn overtaking_streams_keep_10_m_and_finish() {
    holds(Case::Family("overtaking"), true);
}

/// The shared-point families over seeds 101-130: with the sequencing rule every drone
/// finishes and every pair keeps 10 m; without it (`sdffp.hold_m` 0) some drones never reach
/// their ends in the same runs.
fn sequenced(family: &'static str) {
    let case = Case::Family(family);
    let thirty = Set::Heldout.seeds(None, Some(30)).unwrap();
    let runs = fly_with(&case, &Params::default(), thirty.clone());
    assert_eq!(runs.len(), 30);
    holds_in(&runs, true);
    let mut off = Params::default();
    off.sdffp.hold_m = 0.0;
    let short: usize = fly_with(&case, &off, thirty)
        .iter()
        .map(|o| o.unfinished.len())
        .sum();
    assert!(short > 0, "{family}: every drone finished without the rule");
}

#[test]
fn shared_pads_keep_10_m_and_finish_in_turn() {
    sequenced("pad");
}

#[test]
fn shared_junctions_keep_10_m_and_finish_in_turn() {
    sequenced("junction");
}

#[test]
fn random_missions_keep_10_m_and_finish() {
    for n in [10, 25, 50] {
        holds(Case::Random(n), true);
    }
}
