//! Degradation curves (`dffp degrade`): how each protocol's safety falls off as the channel
//! worsens, one figure at a time. For every axis (a channel parameter and the values it takes)
//! and every value, every case is flown under every protocol at every seed with that one
//! parameter changed from the run's parameters; each point is the runs' worst and mean minimum
//! separation, the share of runs with a loss of separation and the share of unfinished drones.
//! Native only (threads); each run is the one `dffp run` gives for that scenario, protocol,
//! seed and parameter.
//!
//! An axis is a parameter path and its values, so a new channel figure is one line of
//! [`AXES`]; `all` flies every axis there (a path the parameters lack fails before anything
//! flies, naming the parameter).

pub mod svg;

use super::compare::Case;
use super::Progress;
use crate::error::{Error, Result};
use crate::params::Params;
use crate::protocol::Protocol;
use crate::sim::{round6, World};
use serde::Serialize;

/// One axis: a channel parameter and the values it is flown at, from the clean end.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Axis {
    /// The name `--axes` takes and the plots are named after (`noise`).
    pub name: &'static str,
    /// The parameter it moves (`comms.noise_sigma_m`).
    pub param: &'static str,
    /// What the value is, with its unit, for the plots' x axis.
    pub label: &'static str,
    /// The values flown, in order.
    pub values: &'static [f64],
}

/// The axes, in the order `all` flies them. Noise, GNSS error and latency from nothing to past
/// what a field channel gives (σ 1.5-3 m, 0.2 s); loss from none to 90 % (nine beacons in ten
/// lost); the range from past the widest case's extent down to 50 m, under the 70-100 m at
/// which the fields start to push.
pub const AXES: [Axis; 5] = [
    Axis {
        name: "noise",
        param: "comms.noise_sigma_m",
        label: "white beacon noise σ, m",
        values: &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
    },
    Axis {
        name: "loss",
        param: "comms.loss",
        label: "beacon loss, share",
        values: &[0.0, 0.2, 0.4, 0.6, 0.8, 0.9],
    },
    Axis {
        name: "latency",
        param: "comms.latency_s",
        label: "beacon latency, s",
        values: &[0.0, 0.2, 0.4, 0.6, 0.8, 1.0],
    },
    Axis {
        name: "gnss",
        param: "comms.gnss_sigma_m",
        label: "GNSS error σ (Gauss-Markov), m",
        values: &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
    },
    Axis {
        name: "range",
        param: "comms.range_m",
        label: "radio range, m",
        values: &[800.0, 400.0, 200.0, 150.0, 100.0, 50.0],
    },
];

/// The cases `dffp degrade` flies by default: the five canonical conflicts (two drones each,
/// the thesis's geometry) and three families with several drones that fail differently (a
/// ring's symmetry, a vertical pass, a shared pad). With seeds 101-103, four protocols and the
/// five axes that is 2,880 runs, a couple of minutes on two busy cores.
pub const DEFAULT_CASES: &str = "thesis,family:ring,family:vertical,family:pad";

/// Parses `--axes`: names, comma-separated, or `all` (every axis of [`AXES`], in order).
pub fn parse_axes(list: &str) -> Result<Vec<Axis>> {
    if list.trim().eq_ignore_ascii_case("all") {
        return Ok(AXES.to_vec());
    }
    let mut out = Vec::new();
    for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let axis = AXES
            .into_iter()
            .find(|a| a.name.eq_ignore_ascii_case(item))
            .ok_or_else(|| {
                Error::field(
                    "axes",
                    format!(
                        "unknown axis \"{item}\" (expected all or some of {})",
                        AXES.map(|a| a.name).join(", ")
                    ),
                )
            })?;
        out.push(axis);
    }
    if out.is_empty() {
        return Err(Error::field("axes", "needs at least one axis"));
    }
    Ok(out)
}

/// What to fly: every case under every protocol at every seed, at every value of every axis.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The protocols, in legend order.
    pub protocols: Vec<Protocol>,
    /// The axes.
    pub axes: Vec<Axis>,
    /// The cases.
    pub cases: Vec<Case>,
    /// The seeds.
    pub seeds: Vec<u64>,
}

impl Plan {
    /// The points: (axis, value) pairs in order.
    fn points(&self) -> Vec<(Axis, f64)> {
        self.axes
            .iter()
            .flat_map(|a| a.values.iter().map(move |&v| (*a, v)))
            .collect()
    }

    /// Runs flown in all (no baseline: nothing here needs the overhead).
    pub fn runs(&self) -> usize {
        self.points().len() * self.cases.len() * self.seeds.len() * self.protocols.len()
    }
}

/// One protocol at one value of one axis, over every case and seed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Point {
    /// The protocol.
    pub protocol: Protocol,
    /// The axis's name.
    pub axis: &'static str,
    /// The axis's value.
    pub value: f64,
    /// Runs (cases x seeds).
    pub runs: usize,
    /// Smallest minimum separation of any run, m (`null` when no run had two drones airborne).
    pub min_separation_worst_m: Option<f64>,
    /// Mean of the runs' minimum separations, m.
    pub min_separation_mean_m: Option<f64>,
    /// Runs with at least one loss of separation.
    pub runs_with_los: usize,
    /// runs_with_los / runs.
    pub los_share: f64,
    /// Drones of the missions (the cooperating ones; all where none cooperates), all runs.
    pub drones: u64,
    /// Of them, those that never reached their last waypoint.
    pub unfinished: u64,
    /// unfinished / drones.
    pub unfinished_share: f64,
}

/// The curves, as `dffp degrade --json` prints them.
#[derive(Debug, Clone, Serialize)]
pub struct Degradation {
    /// The protocols, in legend order.
    pub protocols: Vec<Protocol>,
    /// The axes flown, with their values.
    pub axes: Vec<Axis>,
    /// The cases' labels.
    pub cases: Vec<String>,
    /// The seeds.
    pub seeds: Vec<u64>,
    /// One point per axis, value and protocol, in that order.
    pub points: Vec<Point>,
    /// Runs flown.
    pub runs: usize,
    /// Wall time, s.
    pub wall_time_s: f64,
}

/// What one run adds to its point.
#[derive(Debug, Clone, Copy)]
struct Tally {
    min_separation_m: Option<f64>,
    los: bool,
    drones: u64,
    unfinished: u64,
}

fn fly(case: &Case, seed: u64, protocol: Protocol, params: &Params) -> Result<Tally> {
    let s = case.scenario(seed)?;
    let mut w = World::new(&s, protocol, params, seed)?;
    w.run_to_end();
    let r = w.report(None);
    // The mission's drones, as the report counts them: the cooperating ones, or all.
    let any_coop = s.drones.iter().any(|d| d.avoids);
    let mission: Vec<bool> = r
        .drones
        .iter()
        .zip(&s.drones)
        .filter(|(_, spec)| !any_coop || spec.avoids)
        .map(|(d, _)| d.time_s.is_some())
        .collect();
    Ok(Tally {
        min_separation_m: r.min_separation_m,
        los: r.los_events > 0,
        drones: mission.len() as u64,
        unfinished: mission.iter().filter(|done| !**done).count() as u64,
    })
}

/// Flies `plan` on `threads` threads with `base` as every run's parameters but the axis's,
/// counting each run in `progress` as it lands (of [`Plan::runs`]).
pub fn degrade(
    plan: &Plan,
    base: &Params,
    threads: usize,
    progress: &Progress,
) -> Result<Degradation> {
    let t0 = std::time::Instant::now();
    let points = plan.points();
    // Each point's parameters, checked before anything flies.
    let params: Vec<Params> = points
        .iter()
        .map(|(a, v)| {
            let mut p = base.clone();
            p.set(a.param, *v).map(|_| p)
        })
        .collect::<Result<_>>()?;
    // One job per point, case and seed, flying every protocol; the heavy cases first would
    // balance better, but the order keeps the code simple and the runs are independent.
    let jobs: Vec<(usize, usize, u64)> = (0..points.len())
        .flat_map(|p| {
            (0..plan.cases.len()).flat_map(move |c| plan.seeds.iter().map(move |&s| (p, c, s)))
        })
        .collect();
    let flown: Vec<Vec<Tally>> = super::queue(jobs.len(), threads, "degradation", |k| {
        let &(p, c, seed) = jobs.get(k).ok_or_else(|| Error::new("no such job"))?;
        let one = || -> Result<Vec<Tally>> {
            let case = plan
                .cases
                .get(c)
                .ok_or_else(|| Error::new("no such case"))?;
            let params = params.get(p).ok_or_else(|| Error::new("no such point"))?;
            plan.protocols
                .iter()
                .map(|&pr| fly(case, seed, pr, params))
                .collect()
        };
        let r = one();
        progress.add(plan.protocols.len());
        r
    })?;
    let mut out = Vec::new();
    for (pi, (axis, value)) in points.iter().enumerate() {
        for (k, &protocol) in plan.protocols.iter().enumerate() {
            let tallies: Vec<Tally> = jobs
                .iter()
                .zip(&flown)
                .filter(|((p, _, _), _)| *p == pi)
                .filter_map(|(_, t)| t.get(k).copied())
                .collect();
            out.push(point(protocol, axis.name, *value, &tallies));
        }
    }
    Ok(Degradation {
        protocols: plan.protocols.clone(),
        axes: plan.axes.clone(),
        cases: plan.cases.iter().map(Case::label).collect(),
        seeds: plan.seeds.clone(),
        points: out,
        runs: plan.runs(),
        wall_time_s: t0.elapsed().as_secs_f64(),
    })
}

fn point(protocol: Protocol, axis: &'static str, value: f64, t: &[Tally]) -> Point {
    let mins: Vec<f64> = t.iter().filter_map(|x| x.min_separation_m).collect();
    let runs_with_los = t.iter().filter(|x| x.los).count();
    let drones: u64 = t.iter().map(|x| x.drones).sum();
    let unfinished: u64 = t.iter().map(|x| x.unfinished).sum();
    let share = |a: f64, b: f64| if b > 0.0 { round6(a / b) } else { 0.0 };
    Point {
        protocol,
        axis,
        value,
        runs: t.len(),
        min_separation_worst_m: mins.iter().copied().reduce(f64::min),
        min_separation_mean_m: (!mins.is_empty())
            .then(|| round6(mins.iter().sum::<f64>() / mins.len() as f64)),
        runs_with_los,
        los_share: share(runs_with_los as f64, t.len() as f64),
        drones,
        unfinished,
        unfinished_share: share(unfinished as f64, drones as f64),
    }
}

/// The curves as text: one table per axis, a row per value, a column group per protocol.
pub fn text(d: &Degradation) -> String {
    let seeds = match (d.seeds.first(), d.seeds.last()) {
        (Some(a), Some(b)) if d.seeds.len() > 1 => format!("seeds {a}-{b}"),
        (Some(a), _) => format!("seed {a}"),
        _ => "no seed".into(),
    };
    let mut lines = vec![format!(
        "Degradation: {} over {} ({seeds}; {} runs, {:.1} s wall time), one channel figure changed at a time. Per protocol: min sep worst / mean m, share of runs with a LoS, share of unfinished drones.",
        d.cases.join(", "),
        d.protocols
            .iter()
            .map(|p| p.name())
            .collect::<Vec<_>>()
            .join(", "),
        d.runs,
        d.wall_time_s
    )];
    let cell = |v: Option<f64>| v.map_or("    -".to_string(), |x| format!("{x:>5.1}"));
    for axis in &d.axes {
        lines.push(String::new());
        lines.push(format!("{} ({}, {}):", axis.name, axis.param, axis.label));
        let mut head = format!("{:>7}", "value");
        for p in &d.protocols {
            head.push_str(&format!("  {:<26}", p.name()));
        }
        lines.push(head.trim_end().to_string());
        for &v in axis.values {
            let mut row = format!("{v:>7}");
            for p in &d.protocols {
                if let Some(pt) = d
                    .points
                    .iter()
                    .find(|x| x.axis == axis.name && x.value == v && x.protocol == *p)
                {
                    row.push_str(&format!(
                        "  {} /{} {:>4.0}% {:>4.0}%   ",
                        cell(pt.min_separation_worst_m),
                        cell(pt.min_separation_mean_m),
                        pt.los_share * 100.0,
                        pt.unfinished_share * 100.0
                    ));
                }
            }
            lines.push(row.trim_end().to_string());
        }
    }
    lines.join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiments::compare::parse_cases;

    #[test]
    fn axes_parse_and_every_value_is_a_parameter() {
        let all = parse_axes("all").unwrap();
        assert_eq!(
            all.iter().map(|a| a.name).collect::<Vec<_>>(),
            ["noise", "loss", "latency", "gnss", "range"]
        );
        assert_eq!(parse_axes("Loss").unwrap()[0].param, "comms.loss");
        assert_eq!(
            parse_axes("gnss, range")
                .unwrap()
                .iter()
                .map(|a| a.param)
                .collect::<Vec<_>>(),
            ["comms.gnss_sigma_m", "comms.range_m"]
        );
        assert!(parse_axes("sun")
            .unwrap_err()
            .message()
            .starts_with("axes: unknown axis \"sun\""));
        assert!(parse_axes(" , ").is_err());
        // Every value of every axis is a valid parameter.
        let p = Params::default();
        for a in &all {
            for &v in a.values {
                p.clone().set(a.param, v).unwrap();
            }
        }
    }

    #[test]
    fn a_point_sums_its_runs() {
        let plan = Plan {
            protocols: vec![Protocol::Dffp, Protocol::Sdffp],
            axes: vec![AXES[1]],
            cases: parse_cases("HO").unwrap(),
            seeds: vec![1, 2],
        };
        let plan = Plan {
            axes: vec![Axis {
                values: &[0.0, 0.9],
                ..plan.axes[0]
            }],
            ..plan
        };
        let progress = Progress::default();
        let d = degrade(&plan, &Params::default(), 2, &progress).unwrap();
        assert_eq!(progress.done(), plan.runs());
        assert_eq!(d.points.len(), 4);
        // The clean point is the runs `dffp run` gives with the loss at 0.
        let mut p = Params::default();
        p.set("comms.loss", 0.0).unwrap();
        let runs = [1, 2].map(|s| {
            crate::sim::run(
                &crate::scenario::builtin("HO").unwrap(),
                Protocol::Dffp,
                &p,
                s,
            )
            .unwrap()
        });
        let pt = &d.points[0];
        assert_eq!((pt.protocol, pt.value), (Protocol::Dffp, 0.0));
        let worst = runs
            .iter()
            .filter_map(|r| r.min_separation_m)
            .reduce(f64::min);
        assert_eq!(pt.min_separation_worst_m, worst);
        let los = runs.iter().filter(|r| r.los_events > 0).count();
        assert_eq!(pt.runs_with_los, los);
        assert_eq!((pt.runs, pt.drones), (2, 4));
        assert!(text(&d).contains("loss (comms.loss"));
    }
}
