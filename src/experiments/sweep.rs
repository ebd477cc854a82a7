//! The table 4.1 tuning sweep: a grid of D-FFP settings, each flown on the four two-drone
//! missions, ranked safe-first by total overhead. Runs on every core natively; in the browser
//! each worker runs its share serially ([`run_settings`] with one thread never spawns).

use super::canonical;
use crate::error::{Error, Result};
use crate::params::{DffpParams, Params};
use crate::protocol::Protocol;
use crate::scenario::Scenario;
use crate::sim::{baseline, round6, run_with_baseline, Baseline, RunReport};
use serde::{Deserialize, Serialize};
use ts_rs::TS;

/// The four missions of the sweep (the thesis's script leaves out TO).
pub const SWEEP_MISSIONS: [&str; 4] = ["CR90", "SD45", "OD45", "HO"];

/// One D-FFP setting of the sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, TS)]
#[serde(deny_unknown_fields)]
pub struct Setting {
    /// Full-repulsion radius, m.
    pub fr_dist: f64,
    /// Falloff length, m.
    pub alpha: f64,
    /// Lobe sharpness, dimensionless.
    pub dir_factor: f64,
    /// Omnidirectional floor, dimensionless.
    pub dir_ratio: f64,
}

impl Setting {
    /// The setting a parameter set flies (the thesis's own: `DffpParams::default()`).
    pub fn of(p: &DffpParams) -> Setting {
        Setting {
            fr_dist: p.fr_dist,
            alpha: p.alpha,
            dir_factor: p.dir_factor,
            dir_ratio: p.dir_ratio,
        }
    }

    /// `params` with this setting's four D-FFP values.
    pub fn apply(&self, params: &Params) -> Params {
        let mut p = params.clone();
        p.dffp.fr_dist = self.fr_dist;
        p.dffp.alpha = self.alpha;
        p.dffp.dir_factor = self.dir_factor;
        p.dffp.dir_ratio = self.dir_ratio;
        p
    }
}

/// The values each of the four parameters takes; the sweep flies every combination.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct SweepGrid {
    /// m
    pub fr_dist: Vec<f64>,
    /// m
    pub alpha: Vec<f64>,
    /// dimensionless
    pub dir_factor: Vec<f64>,
    /// dimensionless
    pub dir_ratio: Vec<f64>,
}

impl Default for SweepGrid {
    /// Table 4.1: fr_dist {50, 60, 70} x alpha {10, 20, 30} x dir_factor {2, 4, 6} x
    /// dir_ratio {0.2, 0.3, 0.4}.
    fn default() -> Self {
        SweepGrid {
            fr_dist: vec![50.0, 60.0, 70.0],
            alpha: vec![10.0, 20.0, 30.0],
            dir_factor: vec![2.0, 4.0, 6.0],
            dir_ratio: vec![0.2, 0.3, 0.4],
        }
    }
}

/// Most settings one sweep may hold; a larger grid is a sign of a typo in a step.
pub const MAX_SETTINGS: usize = 1_000_000;

impl SweepGrid {
    /// Every setting, in the thesis script's loop order (fr_dist outermost, dir_ratio innermost).
    pub fn settings(&self) -> Vec<Setting> {
        let mut v = Vec::new();
        for &fr_dist in &self.fr_dist {
            for &alpha in &self.alpha {
                for &dir_factor in &self.dir_factor {
                    for &dir_ratio in &self.dir_ratio {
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

    /// Checks that every combination is a valid D-FFP setting and the grid is not empty or huge.
    pub fn validate(&self, params: &Params) -> Result<()> {
        let axes = [
            ("fr_dist", &self.fr_dist),
            ("alpha", &self.alpha),
            ("dir_factor", &self.dir_factor),
            ("dir_ratio", &self.dir_ratio),
        ];
        let mut count: usize = 1;
        for (name, values) in axes {
            if values.is_empty() {
                return Err(Error::field(name, "needs at least one value"));
            }
            count = count.saturating_mul(values.len());
            for (k, v) in values.iter().enumerate() {
                let mut p = params.clone();
                p.set(&format!("dffp.{name}"), *v)
                    .map_err(|e| Error::field(&format!("{name}[{k}]"), e.message()))?;
            }
        }
        if count > MAX_SETTINGS {
            return Err(Error::new(format!(
                "the grid has {count} settings, more than {MAX_SETTINGS}"
            )));
        }
        Ok(())
    }
}

/// The sweep's missions with their baselines, computed once for the whole grid.
pub fn missions(params: &Params, seed: u64) -> Result<Vec<(Scenario, Baseline)>> {
    SWEEP_MISSIONS
        .iter()
        .map(|n| {
            let s = canonical(n)?;
            let b = baseline(&s, params, seed)?;
            Ok((s, b))
        })
        .collect()
}

/// One setting's missions.
#[derive(Debug, Clone, PartialEq, Serialize, TS)]
pub struct SweepRow {
    /// The setting.
    pub setting: Setting,
    /// Sum of the overheads, s (null if a mission did not complete).
    pub total_overhead_s: Option<f64>,
    /// Smallest separation over the missions, m.
    pub min_separation_m: Option<f64>,
    /// Every mission completed and stayed at or above the collision distance.
    pub safe: bool,
    /// Losses of separation over the missions (see `RunReport::los_events`).
    pub los_events: u64,
    /// The runs, in [`SWEEP_MISSIONS`] order.
    pub runs: Vec<RunReport>,
}

/// Flies one setting on the sweep's missions.
pub fn run_setting(
    setting: Setting,
    missions: &[(Scenario, Baseline)],
    params: &Params,
    seed: u64,
) -> Result<SweepRow> {
    let p = setting.apply(params);
    let mut runs = Vec::new();
    for (s, base) in missions {
        runs.push(run_with_baseline(s, Protocol::Dffp, &p, seed, base)?);
    }
    let total = runs
        .iter()
        .map(|r| r.overhead_s)
        .sum::<Option<f64>>()
        .map(round6);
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
        los_events: runs.iter().map(|r| r.los_events).sum(),
        runs,
    })
}

/// What a row is ranked by: (not safe, total overhead), incomplete settings last.
pub fn rank_key(safe: bool, total_overhead_s: Option<f64>) -> (bool, f64) {
    (!safe, total_overhead_s.unwrap_or(f64::INFINITY))
}

/// The ranking's order on [`rank_key`]s: safe first, then by least total overhead.
pub fn rank_order(a: (bool, f64), b: (bool, f64)) -> std::cmp::Ordering {
    a.0.cmp(&b.0).then(a.1.total_cmp(&b.1))
}

/// Orders sweep rows: safe settings first by least total overhead, then the rest likewise.
/// Stable, so equal rows keep grid order and the ranking is the same however it was computed.
pub fn rank(rows: &mut [SweepRow]) {
    rows.sort_by(|a, b| {
        rank_order(
            rank_key(a.safe, a.total_overhead_s),
            rank_key(b.safe, b.total_overhead_s),
        )
    });
}

/// The cores to use: all that the machine offers.
pub fn default_threads() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}

/// Flies `settings` on `threads` threads; the rows come back in the order of `settings`,
/// whatever the thread count (one thread runs here, without spawning: the browser's case).
pub fn run_settings(
    settings: &[Setting],
    missions: &[(Scenario, Baseline)],
    params: &Params,
    seed: u64,
    threads: usize,
) -> Result<Vec<SweepRow>> {
    let threads = threads.clamp(1, settings.len().max(1));
    let one = |part: &[Setting]| -> Result<Vec<SweepRow>> {
        part.iter()
            .map(|&st| run_setting(st, missions, params, seed))
            .collect()
    };
    if threads == 1 {
        return one(settings);
    }
    let chunk = settings.len().div_ceil(threads);
    let parts: Vec<Result<Vec<SweepRow>>> = std::thread::scope(|s| {
        let handles: Vec<_> = settings
            .chunks(chunk)
            .map(|part| s.spawn(move || one(part)))
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err(Error::new("a sweep thread failed")))
            })
            .collect()
    });
    let mut rows = Vec::with_capacity(settings.len());
    for p in parts {
        rows.extend(p?);
    }
    Ok(rows)
}

/// A whole sweep's result, as `dffp sweep --json` prints it.
#[derive(Debug, Clone, Serialize, TS)]
pub struct SweepResult {
    /// Missions flown (settings x missions).
    pub missions: usize,
    /// Wall time, s (0 where it is not measured).
    pub wall_time_s: f64,
    /// Settings that keep every mission at or above the collision distance.
    pub safe_settings: usize,
    /// Every setting, ranked.
    pub ranked: Vec<SweepRow>,
}

impl SweepResult {
    /// Ranks `rows` and counts the safe ones.
    pub fn from_rows(mut rows: Vec<SweepRow>, wall_time_s: f64) -> SweepResult {
        rank(&mut rows);
        SweepResult {
            missions: rows.iter().map(|r| r.runs.len()).sum(),
            wall_time_s,
            safe_settings: rows.iter().filter(|r| r.safe).count(),
            ranked: rows,
        }
    }

    /// Where the thesis's own setting (the default parameters) ranks, 1-based, and its row.
    pub fn thesis_rank(&self) -> Option<(usize, &SweepRow)> {
        let own = Setting::of(&DffpParams::default());
        self.ranked
            .iter()
            .enumerate()
            .find(|(_, r)| r.setting == own)
            .map(|(k, r)| (k + 1, r))
    }
}

/// The whole sweep of `grid` on `threads` threads, ranked.
pub fn sweep(
    grid: &SweepGrid,
    params: &Params,
    seed: u64,
    threads: usize,
) -> Result<Vec<SweepRow>> {
    grid.validate(params)?;
    let missions = missions(params, seed)?;
    run_settings(&grid.settings(), &missions, params, seed, threads)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_4_1_grid() {
        let g = SweepGrid::default();
        let s = g.settings();
        assert_eq!(s.len(), 81);
        assert_eq!(
            s[0],
            Setting {
                fr_dist: 50.0,
                alpha: 10.0,
                dir_factor: 2.0,
                dir_ratio: 0.2
            }
        );
        assert_eq!(s[1].dir_ratio, 0.3);
        assert!(s.contains(&Setting::of(&DffpParams::default())));
        g.validate(&Params::default()).unwrap();
    }

    #[test]
    fn bad_grids_are_named() {
        let p = Params::default();
        let mut g = SweepGrid {
            dir_ratio: vec![0.2, 1.5],
            ..SweepGrid::default()
        };
        assert_eq!(
            g.validate(&p).unwrap_err().message(),
            "dir_ratio[1]: dffp.dir_ratio: must be between 0 and 1 (got 1.5)"
        );
        g.dir_ratio.clear();
        assert_eq!(
            g.validate(&p).unwrap_err().message(),
            "dir_ratio: needs at least one value"
        );
    }

    #[test]
    fn threads_do_not_change_the_rows() {
        let p = Params::default();
        let m = missions(&p, 5).unwrap();
        let g = SweepGrid {
            fr_dist: vec![50.0, 70.0],
            alpha: vec![30.0],
            dir_factor: vec![4.0, 6.0],
            dir_ratio: vec![0.2],
        };
        let one = run_settings(&g.settings(), &m, &p, 5, 1).unwrap();
        let three = run_settings(&g.settings(), &m, &p, 5, 3).unwrap();
        assert_eq!(one, three);
        assert_eq!(one.len(), 4);
    }
}
