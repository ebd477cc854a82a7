//! The figures of a run, exactly what `dffp run --json` and `dffp.run()` print, and the
//! one-call runs that produce them (the baseline included).

use super::World;
use crate::error::Result;
use crate::params::Params;
use crate::protocol::Protocol;
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};
use ts_rs::TS;

impl World {
    /// The run's figures so far (final once [`World::done`]); `baseline_time_s` comes from a
    /// separate run with protocol `none`, see [`run`].
    pub fn report(&self, baseline_time_s: Option<f64>) -> RunReport {
        let dt = self.params.drone.physics_dt_s;
        // The mission is the cooperating drones' (all of them when none cooperates).
        let any_coop = self.scenario.drones.iter().any(|d| d.avoids);
        let timed = || {
            self.drones
                .iter()
                .zip(&self.scenario.drones)
                .filter(move |(_, s)| !any_coop || s.avoids)
                .map(|(d, _)| d.finished_tick)
        };
        let completed = timed().all(|t| t.is_some());
        let mission_time_s =
            completed.then(|| round6(timed().flatten().max().unwrap_or(0) as f64 * dt));
        let overhead_s = match (mission_time_s, baseline_time_s) {
            (Some(m), Some(b)) => Some(round6(m - b)),
            _ => None,
        };
        RunReport {
            scenario: self.scenario.name.clone(),
            protocol: self.protocol.name().to_string(),
            seed: self.seed,
            completed,
            mission_time_s,
            baseline_time_s,
            overhead_s,
            min_separation_m: self.separation.min().map(round6),
            possible_collisions: self.separation.collisions() as u64,
            drones: self
                .drones
                .iter()
                .zip(&self.scenario.drones)
                .enumerate()
                .map(|(i, (d, spec))| DroneReport {
                    id: spec.id.clone(),
                    time_s: d.finished_tick.map(|t| round6(t as f64 * dt)),
                    path_length_m: round6(d.path_length),
                    min_separation_m: self.separation.of(i).map(round6),
                })
                .collect(),
        }
    }
}

/// Rounds to 1e-6, so that reports print as 45.66 and not 45.660000000000004 (and JSON
/// readers see the same decimal on every platform).
pub fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// The figures of one run, exactly what `dffp run --json` and `dffp.run()` print (read back
/// when the page hands a worker's runs to the core to assemble or export).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, TS)]
pub struct RunReport {
    /// Scenario name.
    pub scenario: String,
    /// `none`, `ffp` or `dffp`.
    pub protocol: String,
    /// Seed of the noise and loss draws.
    pub seed: u64,
    /// Every cooperating drone reached its last waypoint within the time limit.
    pub completed: bool,
    /// Until the last cooperating drone reached its last waypoint, s; null if not completed.
    pub mission_time_s: Option<f64>,
    /// The same scenario flown with protocol `none`, s.
    pub baseline_time_s: Option<f64>,
    /// mission_time_s - baseline_time_s (the thesis's "ST"), s.
    pub overhead_s: Option<f64>,
    /// Smallest 3-D distance between two airborne drones, m; null with fewer than two.
    pub min_separation_m: Option<f64>,
    /// Distinct pairs of airborne drones that came closer than 10 m.
    pub possible_collisions: u64,
    /// Per drone, in scenario order.
    pub drones: Vec<DroneReport>,
}

/// One drone's figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
pub struct DroneReport {
    /// Drone id.
    pub id: String,
    /// When it reached its last waypoint, s; null if it did not.
    pub time_s: Option<f64>,
    /// Distance flown until then (or until the end), m.
    pub path_length_m: f64,
    /// Its smallest distance to another airborne drone, m.
    pub min_separation_m: Option<f64>,
}

/// Flies `scenario` to the end under `protocol` and returns the report, the baseline included
/// (a second, protocol-`none` run with the same parameters and seed).
pub fn run(
    scenario: &Scenario,
    protocol: Protocol,
    params: &Params,
    seed: u64,
) -> Result<RunReport> {
    let baseline = baseline_time(scenario, params, seed)?;
    run_with_baseline(scenario, protocol, params, seed, baseline)
}

/// The no-avoidance mission time of `scenario`, s (None if even that does not complete).
// Not inlined: the experiments call it from several places, and each inlined copy of a whole
// run would add kilobytes to the page's WebAssembly.
#[inline(never)]
pub fn baseline_time(scenario: &Scenario, params: &Params, seed: u64) -> Result<Option<f64>> {
    let mut w = World::new(scenario, Protocol::None, params, seed)?;
    w.run_to_end();
    Ok(w.report(None).mission_time_s)
}

/// As [`run`], with the baseline already known.
#[inline(never)]
pub fn run_with_baseline(
    scenario: &Scenario,
    protocol: Protocol,
    params: &Params,
    seed: u64,
    baseline: Option<f64>,
) -> Result<RunReport> {
    let mut w = World::new(scenario, protocol, params, seed)?;
    w.run_to_end();
    Ok(w.report(baseline))
}
