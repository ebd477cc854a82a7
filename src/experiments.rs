//! The thesis's experiments, reproduced on this model: table 5.1 (five conflicts under none,
//! FFP and D-FFP), table 5.2 (random missions) and the table 4.1 tuning sweep (324 missions).
//! The published figures are here too, to print beside ours; nothing is fitted to them.

use crate::error::Result;
use crate::params::Params;
use crate::protocol::Protocol;
use crate::scenario::{builtin, random, Scenario};
use crate::sim::{baseline_time, run_with_baseline, RunReport};
use serde::Serialize;

/// One row of the thesis's table 5.1 (ArduSim, 2 drones).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ThesisRow {
    /// Scenario name.
    pub scenario: &'static str,
    /// Time with no avoidance, s.
    pub min_time_s: f64,
    /// FFP time overhead, s.
    pub ffp_overhead_s: f64,
    /// FFP minimum distance, m.
    pub ffp_min_m: f64,
    /// D-FFP time overhead, s.
    pub dffp_overhead_s: f64,
    /// D-FFP minimum distance, m.
    pub dffp_min_m: f64,
}

/// Table 5.1 of the thesis.
pub const THESIS_TABLE_5_1: [ThesisRow; 5] = [
    ThesisRow {
        scenario: "CR90",
        min_time_s: 46.45,
        ffp_overhead_s: 27.07,
        ffp_min_m: 62.62,
        dffp_overhead_s: 5.80,
        dffp_min_m: 20.79,
    },
    ThesisRow {
        scenario: "SD45",
        min_time_s: 45.05,
        ffp_overhead_s: 34.07,
        ffp_min_m: 92.52,
        dffp_overhead_s: 10.21,
        dffp_min_m: 22.13,
    },
    ThesisRow {
        scenario: "OD45",
        min_time_s: 44.85,
        ffp_overhead_s: 24.87,
        ffp_min_m: 26.57,
        dffp_overhead_s: 4.21,
        dffp_min_m: 12.08,
    },
    ThesisRow {
        scenario: "HO",
        min_time_s: 45.09,
        ffp_overhead_s: 16.02,
        ffp_min_m: 20.68,
        dffp_overhead_s: 3.57,
        dffp_min_m: 13.87,
    },
    ThesisRow {
        scenario: "TO",
        min_time_s: 155.77,
        ffp_overhead_s: 23.27,
        ffp_min_m: 11.02,
        dffp_overhead_s: 14.91,
        dffp_min_m: 64.31,
    },
];

/// Table 5.2 of the thesis: (drones, total time s, mean minimum distance m, possible collisions).
pub const THESIS_TABLE_5_2: [(usize, f64, f64, u64); 3] = [
    (10, 137.72, 112.7, 0),
    (25, 152.71, 33.62, 4),
    (50, 176.53, 18.11, 18),
];

/// The five canonical scenarios, in the thesis's order.
pub const CANONICAL: [&str; 5] = ["CR90", "SD45", "OD45", "HO", "TO"];

/// The four missions of the sweep (the thesis's script leaves out TO).
pub const SWEEP_MISSIONS: [&str; 4] = ["CR90", "SD45", "OD45", "HO"];

fn canonical(name: &str) -> Scenario {
    // CANONICAL only names built-ins, which always import.
    builtin(name).unwrap_or_else(|| unreachable!("built-in {name}"))
}

/// Table 5.1 on this model: for each canonical scenario, runs under none, FFP and D-FFP.
pub fn table(params: &Params, seed: u64) -> Result<Vec<RunReport>> {
    let mut out = Vec::new();
    for name in CANONICAL {
        let s = canonical(name);
        let base = baseline_time(&s, params, seed)?;
        for p in Protocol::ALL {
            out.push(run_with_baseline(&s, p, params, seed, base)?);
        }
    }
    Ok(out)
}

/// Table 5.2 on this model: D-FFP random missions of 10, 25 and 50 drones from one seed.
pub fn random_table(params: &Params, seed: u64) -> Result<Vec<RunReport>> {
    let mut out = Vec::new();
    for (n, ..) in THESIS_TABLE_5_2 {
        let s = random::generate(n, seed)?;
        let base = baseline_time(&s, params, seed)?;
        out.push(run_with_baseline(&s, Protocol::Dffp, params, seed, base)?);
    }
    Ok(out)
}

/// The mean over drones of each drone's minimum separation, m (the thesis's "promedio dist. min.").
pub fn mean_min_separation(r: &RunReport) -> Option<f64> {
    let v: Vec<f64> = r.drones.iter().filter_map(|d| d.min_separation_m).collect();
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

/// One D-FFP setting of the sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Setting {
    /// m
    pub fr_dist: f64,
    /// m
    pub alpha: f64,
    /// dimensionless
    pub dir_factor: f64,
    /// dimensionless
    pub dir_ratio: f64,
}

/// Table 4.1's grid: fr_dist {50, 60, 70} x alpha {10, 20, 30} x dir_factor {2, 4, 6} x
/// dir_ratio {0.2, 0.3, 0.4}, in the thesis script's loop order.
pub fn sweep_settings() -> Vec<Setting> {
    let mut v = Vec::new();
    for fr_dist in [50.0, 60.0, 70.0] {
        for alpha in [10.0, 20.0, 30.0] {
            for dir_factor in [2.0, 4.0, 6.0] {
                for dir_ratio in [0.2, 0.3, 0.4] {
                    v.push(Setting {
                        fr_dist,
                        alpha,
                        dir_factor,
                        dir_ratio,
                    });
                }
            }
        }
    }
    v
}

/// The sweep's missions with their baselines, computed once for the whole grid.
pub fn sweep_missions(params: &Params, seed: u64) -> Result<Vec<(Scenario, Option<f64>)>> {
    SWEEP_MISSIONS
        .iter()
        .map(|n| {
            let s = canonical(n);
            let b = baseline_time(&s, params, seed)?;
            Ok((s, b))
        })
        .collect()
}

/// One setting's four missions.
#[derive(Debug, Clone, Serialize)]
pub struct SweepRow {
    /// The setting.
    pub setting: Setting,
    /// Sum of the four overheads, s (null if a mission did not complete).
    pub total_overhead_s: Option<f64>,
    /// Smallest separation over the four, m.
    pub min_separation_m: Option<f64>,
    /// Every mission completed and stayed at or above the collision distance.
    pub safe: bool,
    /// The four runs.
    pub runs: Vec<RunReport>,
}

/// Runs one setting on the sweep's missions.
pub fn sweep_setting(
    setting: Setting,
    missions: &[(Scenario, Option<f64>)],
    params: &Params,
    seed: u64,
) -> Result<SweepRow> {
    let mut p = params.clone();
    p.dffp.fr_dist = setting.fr_dist;
    p.dffp.alpha = setting.alpha;
    p.dffp.dir_factor = setting.dir_factor;
    p.dffp.dir_ratio = setting.dir_ratio;
    let mut runs = Vec::new();
    for (s, base) in missions {
        runs.push(run_with_baseline(s, Protocol::Dffp, &p, seed, *base)?);
    }
    let total = runs
        .iter()
        .map(|r| r.overhead_s)
        .sum::<Option<f64>>()
        .map(crate::sim::round6);
    let min = runs
        .iter()
        .filter_map(|r| r.min_separation_m)
        .reduce(f64::min);
    let cd = params.metrics.collision_distance_m;
    let safe = runs
        .iter()
        .all(|r| r.completed && r.min_separation_m.is_none_or(|m| m >= cd));
    Ok(SweepRow {
        setting,
        total_overhead_s: total,
        min_separation_m: min,
        safe,
        runs,
    })
}

/// Orders sweep rows: safe settings first by least total overhead, then the rest likewise.
pub fn rank(rows: &mut [SweepRow]) {
    rows.sort_by(|a, b| {
        let key = |r: &SweepRow| (!r.safe, r.total_overhead_s.unwrap_or(f64::INFINITY));
        let (ka, kb) = (key(a), key(b));
        ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
    });
}
