//! Beyond the thesis (`dffp compare`): every protocol on the canonical conflicts, the hard cases
//! and random missions, over many seeds, with the thesis's figures and the field's. Native only
//! (threads); each run is the same as `dffp run` gives for that scenario, protocol and seed.
//!
//! Two sets keep design and report apart ([`Set`]): the **design** set is what SD-FFP's
//! parameters were chosen on (the five canonical conflicts, the hard cases, random 10, 25 and 50,
//! seeds 1-30); the **held-out** set is what no parameter was tuned on (the hard-case families of
//! `scenario::families`, random 10, 25 and 50, and the five canonical conflicts again for the
//! overhead criterion, at seeds 101 and up: new geometries, new random missions, new noise).
//! Design seeds stay at or below [`DESIGN_LAST_SEED`] and held-out ones above it.
//!
//! Stalls are the core's (`metrics::stalls`: no progress toward the current waypoint for
//! `metrics.stall_s`); `unfinished` counts the drones that never reached their last waypoint
//! within the time limit.

use super::columns::opt;
use super::{Progress, CANONICAL};
use crate::error::{Error, Result};
use crate::metrics::Zone;
use crate::params::Params;
use crate::protocol::Protocol;
use crate::scenario::families::{self, FAMILIES, FAMILY_PREFIX};
use crate::scenario::{builtin, hard::HARD_NAMES, random, Scenario};
use crate::sim::{baseline, round6, Baseline, RunReport, World};
use serde::Serialize;

/// One case of the comparison: a built-in scenario, or random missions of N drones (drawn
/// from each seed).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub enum Case {
    /// A built-in scenario by name.
    Builtin(String),
    /// A random mission of this many drones, one per seed.
    Random(usize),
    /// A hard-case family (`scenario::families`), one case drawn per seed.
    Family(&'static str),
}

impl Case {
    /// The name printed: the scenario's, `random10`, or the family's (`ring`).
    pub fn label(&self) -> String {
        match self {
            Case::Builtin(n) => n.clone(),
            Case::Random(n) => format!("random{n}"),
            Case::Family(f) => (*f).to_string(),
        }
    }

    /// The scenario flown at `seed` (drawn from it for a random mission or a family).
    pub fn scenario(&self, seed: u64) -> Result<Scenario> {
        match self {
            Case::Builtin(n) => {
                builtin(n).ok_or_else(|| Error::field("scenarios", format!("no built-in \"{n}\"")))
            }
            Case::Random(n) => random::generate(*n, seed),
            Case::Family(f) => families::generate(f, seed),
        }
    }
}

/// The last seed of the design set: held-out seeds are above it, so the two never share a run.
pub const DESIGN_LAST_SEED: u64 = 100;

/// A set of cases and seeds a comparison is reported on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Set {
    /// What SD-FFP was designed on: the five, the hard cases, random 10/25/50, seeds 1-30.
    Design,
    /// What it was not: the families, random 10/25/50 and the five (for the overhead), seeds
    /// 101-200.
    Heldout,
}

impl Set {
    /// `design`, `heldout` or `both` (any case), as `--set` takes it.
    pub fn parse(text: &str) -> Result<Vec<Set>> {
        match text.trim().to_ascii_lowercase().as_str() {
            "design" => Ok(vec![Set::Design]),
            "heldout" | "held-out" => Ok(vec![Set::Heldout]),
            "both" => Ok(vec![Set::Design, Set::Heldout]),
            _ => Err(Error::field(
                "set",
                format!("must be design, heldout or both (got \"{text}\")"),
            )),
        }
    }

    /// The name printed and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Set::Design => "design",
            Set::Heldout => "heldout",
        }
    }

    /// The cases, as a `--scenarios` list.
    pub fn cases(self) -> &'static str {
        match self {
            Set::Design => "thesis,hard,random10,random25,random50",
            Set::Heldout => "thesis,families,random10,random25,random50",
        }
    }

    /// The first seed: 1 for the design set (as every command's tables), 101 held out.
    pub fn first_seed(self) -> u64 {
        match self {
            Set::Design => 1,
            Set::Heldout => DESIGN_LAST_SEED + 1,
        }
    }

    /// Seeds by default: the 30 SD-FFP was designed on; 100 held out, enough that a failure in
    /// one run in a hundred shows.
    pub fn default_seeds(self) -> usize {
        match self {
            Set::Design => 30,
            Set::Heldout => 100,
        }
    }

    /// The seeds `first` and `count` give (the set's own when `None`), refused when they cross
    /// into the other set's.
    pub fn seeds(self, first: Option<u64>, count: Option<usize>) -> Result<Vec<u64>> {
        let list = super::stats::seed_list(
            first.unwrap_or(self.first_seed()),
            count.unwrap_or(self.default_seeds()),
        )?;
        let (a, b) = (
            list.first().copied().unwrap_or(0),
            list.last().copied().unwrap_or(0),
        );
        let apart = match self {
            Set::Design => b <= DESIGN_LAST_SEED,
            Set::Heldout => a > DESIGN_LAST_SEED,
        };
        if apart {
            Ok(list)
        } else {
            Err(Error::field(
                "seed",
                format!(
                    "the {} set's seeds are {} (got {a} to {b}): design and held-out runs never share a seed",
                    self.name(),
                    match self {
                        Set::Design => format!("0 to {DESIGN_LAST_SEED}"),
                        Set::Heldout => format!("{} and up", DESIGN_LAST_SEED + 1),
                    }
                ),
            ))
        }
    }
}

/// Parses a comma-separated case list: built-in names, `thesis` (the five), `hard` (the hard
/// cases), `randomN` (N drones), `families` (every hard-case family) or `family:NAME` (one).
pub fn parse_cases(list: &str) -> Result<Vec<Case>> {
    let mut out = Vec::new();
    for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let low = item.to_ascii_lowercase();
        if low == "thesis" {
            out.extend(CANONICAL.iter().map(|n| Case::Builtin((*n).into())));
        } else if low == "hard" {
            out.extend(HARD_NAMES.iter().map(|n| Case::Builtin((*n).into())));
        } else if low == "families" {
            out.extend(FAMILIES.iter().map(|f| Case::Family(f.name)));
        } else if let Some(f) = low.strip_prefix(FAMILY_PREFIX) {
            let f = families::family(f).ok_or_else(|| {
                Error::field(
                    "scenarios",
                    format!(
                        "\"{item}\": no such family (expected one of {})",
                        families::family_names()
                    ),
                )
            })?;
            out.push(Case::Family(f.name));
        } else if let Some(n) = low.strip_prefix("random") {
            let n: usize = n.parse().map_err(|_| {
                Error::field(
                    "scenarios",
                    format!("\"{item}\": random needs a drone count, e.g. random25"),
                )
            })?;
            random::generate(n, 1).map_err(|e| e.context("scenarios"))?;
            out.push(Case::Random(n));
        } else {
            let s = builtin(item).ok_or_else(|| {
                Error::field(
                    "scenarios",
                    format!("unknown scenario \"{item}\" (a built-in, thesis, hard, randomN, families or family:NAME)"),
                )
            })?;
            out.push(Case::Builtin(s.name));
        }
    }
    if out.is_empty() {
        return Err(Error::field("scenarios", "needs at least one scenario"));
    }
    Ok(out)
}

/// One run with the counts the comparison sums.
#[derive(Debug, Clone, Serialize)]
pub struct Outcome {
    /// The run's report, as `dffp run --json`.
    pub report: RunReport,
    /// Drones that stalled at least once (`metrics.stall_s`).
    pub stalled: u64,
    /// Drones that never reached their last waypoint.
    pub unfinished: u64,
}

/// Flies one run to its end: `dffp run`'s report, its stalled drones and its unfinished ones.
pub fn fly(
    scenario: &Scenario,
    protocol: Protocol,
    params: &Params,
    seed: u64,
    base: &Baseline,
) -> Result<Outcome> {
    let mut w = World::new(scenario, protocol, params, seed)?;
    w.run_to_end();
    let report = w.report(Some(base));
    let unfinished = report.drones.iter().filter(|d| d.time_s.is_none()).count() as u64;
    Ok(Outcome {
        stalled: report.stalled_drones() as u64,
        report,
        unfinished,
    })
}

/// One case under one protocol over every seed: means and worst cases.
#[derive(Debug, Clone, Serialize)]
pub struct Cell {
    /// The case's label (`CR90`, `random25`).
    pub case: String,
    /// The protocol.
    pub protocol: Protocol,
    /// Runs (seeds).
    pub runs: usize,
    /// Runs in which every mission drone finished.
    pub completed: usize,
    /// Mean time overhead over the completed runs, s.
    pub overhead_mean_s: Option<f64>,
    /// Largest time overhead of a completed run, s.
    pub overhead_worst_s: Option<f64>,
    /// Mean of the runs' minimum separations, m.
    pub min_separation_mean_m: Option<f64>,
    /// Smallest minimum separation of any run, m.
    pub min_separation_worst_m: Option<f64>,
    /// LoS events over all runs.
    pub los_events: u64,
    /// Most LoS events in one run.
    pub los_events_worst: u64,
    /// Runs with at least one LoS.
    pub runs_with_los: usize,
    /// Largest intrusion (R - d) / R of any run.
    pub max_intrusion: f64,
    /// Mean conflicts per run.
    pub conflicts_mean: f64,
    /// Mean intrusion prevention rate over the runs that had conflicts.
    pub ipr_mean: Option<f64>,
    /// Mean domino effect parameter over the runs where it is defined.
    pub dep_mean: Option<f64>,
    /// Mean route efficiency over the runs.
    pub route_efficiency_mean: Option<f64>,
    /// Drones that stalled, over all runs.
    pub stalled_drones: u64,
    /// Drones that never finished, over all runs.
    pub unfinished_drones: u64,
}

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| round6(v.iter().sum::<f64>() / v.len() as f64))
}

impl Cell {
    fn of(case: &str, protocol: Protocol, outcomes: &[&Outcome]) -> Cell {
        let reps: Vec<&RunReport> = outcomes.iter().map(|o| &o.report).collect();
        let over: Vec<f64> = reps.iter().filter_map(|r| r.overhead_s).collect();
        let mins: Vec<f64> = reps.iter().filter_map(|r| r.min_separation_m).collect();
        let ipr: Vec<f64> = reps.iter().filter_map(|r| r.ipr).collect();
        let dep: Vec<f64> = reps.iter().filter_map(|r| r.dep).collect();
        let eff: Vec<f64> = reps.iter().filter_map(|r| r.route_efficiency).collect();
        Cell {
            case: case.to_string(),
            protocol,
            runs: reps.len(),
            completed: reps.iter().filter(|r| r.completed).count(),
            overhead_mean_s: mean(&over),
            overhead_worst_s: over.iter().copied().reduce(f64::max),
            min_separation_mean_m: mean(&mins),
            min_separation_worst_m: mins.iter().copied().reduce(f64::min),
            los_events: reps.iter().map(|r| r.los_events).sum(),
            los_events_worst: reps.iter().map(|r| r.los_events).max().unwrap_or(0),
            runs_with_los: reps.iter().filter(|r| r.los_events > 0).count(),
            max_intrusion: reps.iter().map(|r| r.max_intrusion).fold(0.0, f64::max),
            conflicts_mean: mean(&reps.iter().map(|r| r.conflicts as f64).collect::<Vec<_>>())
                .unwrap_or(0.0),
            ipr_mean: mean(&ipr),
            dep_mean: mean(&dep),
            route_efficiency_mean: mean(&eff),
            stalled_drones: outcomes.iter().map(|o| o.stalled).sum(),
            unfinished_drones: outcomes.iter().map(|o| o.unfinished).sum(),
        }
    }
}

/// The whole comparison, as `dffp compare --json` prints it.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// The set it reports on, `null` for cases and seeds given outright.
    pub set: Option<Set>,
    /// The seeds flown.
    pub seeds: Vec<u64>,
    /// The protocols, in column order.
    pub protocols: Vec<Protocol>,
    /// One cell per case and protocol, case by case.
    pub cells: Vec<Cell>,
    /// Runs flown, the `none` baselines included.
    pub runs: usize,
    /// The protected zone the LoS and conflicts are counted in.
    pub los_zone: Zone,
    /// Wall time, s.
    pub wall_time_s: f64,
    /// With `--set both`, the held-out set's comparison beside the design set's (absent
    /// otherwise, so that one set's output keeps the shape it had before there were two).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub heldout: Option<Box<Comparison>>,
}

/// Runs [`compare`] flies: every case under every protocol, and its baseline, for every seed.
pub fn runs(cases: &[Case], protocols: &[Protocol], seeds: &[u64]) -> usize {
    cases.len() * seeds.len() * (protocols.len() + 1)
}

/// Flies every case under every protocol for every seed on `threads` threads, counting each
/// case's runs for a seed in `progress` as they land (of [`runs`] in all).
pub fn compare(
    cases: &[Case],
    protocols: &[Protocol],
    params: &Params,
    seeds: &[u64],
    threads: usize,
    progress: &Progress,
) -> Result<Comparison> {
    let t0 = std::time::Instant::now();
    let jobs: Vec<(usize, u64)> = (0..cases.len())
        .flat_map(|c| seeds.iter().map(move |&s| (c, s)))
        .collect();
    let flown: Vec<Vec<Outcome>> = super::queue(jobs.len(), threads, "comparison", |k| {
        let &(c, seed) = jobs.get(k).ok_or_else(|| Error::new("no such job"))?;
        let one = || -> Result<Vec<Outcome>> {
            let case = cases.get(c).ok_or_else(|| Error::new("no such case"))?;
            let s = case.scenario(seed)?;
            let base = baseline(&s, params, seed)?;
            protocols
                .iter()
                .map(|&p| fly(&s, p, params, seed, &base))
                .collect()
        };
        let r = one();
        progress.add(protocols.len() + 1);
        r
    })?;
    let mut cells = Vec::new();
    for (c, case) in cases.iter().enumerate() {
        for (k, &p) in protocols.iter().enumerate() {
            let outs: Vec<&Outcome> = jobs
                .iter()
                .zip(&flown)
                .filter(|((jc, _), _)| *jc == c)
                .filter_map(|(_, o)| o.get(k))
                .collect();
            cells.push(Cell::of(&case.label(), p, &outs));
        }
    }
    Ok(Comparison {
        set: None,
        seeds: seeds.to_vec(),
        protocols: protocols.to_vec(),
        cells,
        runs: runs(cases, protocols, seeds),
        los_zone: Zone::of(&params.metrics),
        wall_time_s: t0.elapsed().as_secs_f64(),
        heldout: None,
    })
}

/// The comparison as a text table (then the held-out set's, when it has one).
pub fn text(c: &Comparison) -> String {
    let seeds = match (c.seeds.first(), c.seeds.last()) {
        (Some(a), Some(b)) if c.seeds.len() > 1 => format!("seeds {a}-{b}"),
        (Some(a), _) => format!("seed {a}"),
        _ => "no seed".into(),
    };
    // The design set's table reads as it did before there were sets; the held-out one says
    // what it is, and with both the design set is named above its table.
    let (above, every) = match (c.set, &c.heldout) {
        (Some(Set::Heldout), _) => (
            None,
            "Held-out set (the hard-case families, random missions and the five canonical conflicts at seeds no parameter was tuned on): every",
        ),
        (Some(Set::Design), Some(_)) => (
            Some("Design set (the named cases and seeds SD-FFP was designed on):"),
            "Every",
        ),
        _ => (None, "Every"),
    };
    // Columns as wide as the longest case name and run count need (the design set's widths at
    // least, so that its table keeps its layout).
    let case_w = c
        .cells
        .iter()
        .map(|x| x.case.chars().count())
        .max()
        .unwrap_or(0)
        .max(9);
    let runs_w = c
        .cells
        .iter()
        .map(|x| x.runs.to_string().len())
        .max()
        .unwrap_or(0)
        .max(2);
    let mut lines: Vec<String> = above.map(str::to_string).into_iter().collect();
    lines.push(format!(
        "{every} protocol, {seeds} ({} runs with the baselines, {:.1} s wall time). Overhead and minimum separation: mean / worst over the runs; LoS (in the {}): events in all runs (runs with any); route eff: mean over the drones that finished; stalls and unfinished: drones, all runs.",
        c.runs, c.wall_time_s, c.los_zone.describe()
    ));
    lines.push(format!(
        "{:<case_w$} protocol  {:<done_w$}overhead s        min sep m        LoS{:pad$}       max intr  conflicts   IPR    DEP   route eff  stalls  unfinished",
        "case",
        "done",
        "",
        done_w = 2 * runs_w + 3,
        pad = runs_w - 2
    ));
    let mut last = String::new();
    for cell in &c.cells {
        let case = if cell.case == last {
            String::new()
        } else {
            cell.case.clone()
        };
        last = cell.case.clone();
        lines.push(format!(
            "{:<case_w$} {:<8} {:>runs_w$}/{:<runs_w$} {} /{} {} /{} {:>5} ({:>runs_w$}) {:>8.3} {:>10.1} {} {} {} {:>7} {:>10}",
            case,
            cell.protocol,
            cell.completed,
            cell.runs,
            opt(cell.overhead_mean_s, 7, 2),
            opt(cell.overhead_worst_s, 7, 2),
            opt(cell.min_separation_mean_m, 7, 2),
            opt(cell.min_separation_worst_m, 7, 2),
            cell.los_events,
            cell.runs_with_los,
            cell.max_intrusion,
            cell.conflicts_mean,
            opt(cell.ipr_mean, 6, 2),
            opt(cell.dep_mean, 6, 2),
            opt(cell.route_efficiency_mean, 10, 3),
            cell.stalled_drones,
            cell.unfinished_drones
        ));
    }
    // The variant's criterion: mean overhead over the five canonical conflicts, per protocol.
    let five: Vec<String> = c
        .protocols
        .iter()
        .filter_map(|p| {
            let v: Vec<f64> = c
                .cells
                .iter()
                .filter(|x| x.protocol == *p && CANONICAL.contains(&x.case.as_str()))
                .filter_map(|x| x.overhead_mean_s)
                .collect();
            (v.len() == CANONICAL.len())
                .then(|| format!("{p} {:.2} s", v.iter().sum::<f64>() / 5.0))
        })
        .collect();
    if !five.is_empty() {
        lines.push(format!(
            "Mean overhead over CR90, SD45, OD45, HO, TO: {}.",
            five.join(", ")
        ));
    }
    if let Some(h) = &c.heldout {
        lines.push(String::new());
        lines.push(text(h));
    }
    lines.join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cases_parse() {
        let c = parse_cases("thesis, ring8,random25").unwrap();
        assert_eq!(c.len(), 7);
        assert_eq!(c[5], Case::Builtin("RING8".into()));
        assert_eq!(c[6], Case::Random(25));
        assert_eq!(parse_cases("hard").unwrap().len(), HARD_NAMES.len());
        assert!(parse_cases("randomx")
            .unwrap_err()
            .message()
            .starts_with("scenarios: \"randomx\""));
        assert!(parse_cases("NOPE")
            .unwrap_err()
            .message()
            .contains("unknown scenario"));
        assert!(parse_cases(" , ").is_err());
        let f = parse_cases("families,family:Pad").unwrap();
        assert_eq!(f.len(), FAMILIES.len() + 1);
        assert_eq!(f[FAMILIES.len()], Case::Family("pad"));
        assert_eq!(f[0].label(), "ring");
        assert!(parse_cases("family:moon")
            .unwrap_err()
            .message()
            .starts_with("scenarios: \"family:moon\": no such family"));
    }

    #[test]
    fn the_design_sets_table_keeps_its_layout() {
        // Widths grow for a long case name or three-digit run counts, never below the design
        // set's: its header and rows read as they did before there were sets.
        let cell = |case: &str, runs: usize| Cell {
            case: case.into(),
            protocol: Protocol::Sdffp,
            runs,
            completed: runs,
            ..Cell::of(case, Protocol::Sdffp, &[])
        };
        let mut c = Comparison {
            set: Some(Set::Design),
            seeds: (1..=30).collect(),
            protocols: vec![Protocol::Sdffp],
            cells: vec![cell("CR90", 30)],
            runs: 60,
            los_zone: Zone::of(&Params::default().metrics),
            wall_time_s: 1.0,
            heldout: None,
        };
        let t = text(&c);
        let lines: Vec<&str> = t.lines().collect();
        assert!(lines[0].starts_with("Every protocol, seeds 1-30 (60 runs"));
        assert_eq!(
            lines[1],
            "case      protocol  done   overhead s        min sep m        LoS       max intr  conflicts   IPR    DEP   route eff  stalls  unfinished"
        );
        assert!(
            lines[2].starts_with("CR90      sdffp    30/30 "),
            "{}",
            lines[2]
        );
        let mut h = c.clone();
        h.set = Some(Set::Heldout);
        h.cells = vec![cell("overtaking", 100)];
        c.heldout = Some(Box::new(h));
        let t = text(&c);
        let lines: Vec<&str> = t.lines().collect();
        assert!(lines[0].starts_with("Design set"));
        let at = lines
            .iter()
            .position(|l| l.starts_with("Held-out set"))
            .unwrap();
        assert!(lines[at + 1].starts_with("case       protocol  done     overhead s"));
        assert!(
            lines[at + 2].starts_with("overtaking sdffp    100/100 "),
            "{}",
            lines[at + 2]
        );
    }

    #[test]
    fn the_sets_stay_apart() {
        assert_eq!(Set::parse("both").unwrap(), [Set::Design, Set::Heldout]);
        assert!(Set::parse("all").is_err());
        assert_eq!(
            Set::Design.seeds(None, None).unwrap(),
            (1..=30).collect::<Vec<_>>()
        );
        assert_eq!(
            Set::Heldout.seeds(None, None).unwrap(),
            (101..=200).collect::<Vec<_>>()
        );
        assert_eq!(
            Set::Heldout.seeds(Some(150), Some(3)).unwrap(),
            [150, 151, 152]
        );
        // No held-out seed at or below 100, no design seed above it.
        let e = Set::Heldout.seeds(Some(5), None).unwrap_err();
        assert!(
            e.message()
                .starts_with("seed: the heldout set's seeds are 101 and up (got 5 to 104)"),
            "{e}"
        );
        assert!(Set::Design.seeds(Some(90), Some(20)).is_err());
        assert!(Set::Design.seeds(Some(1), Some(100)).is_ok());
        // Held out: no hard case of the design; the families instead.
        let held = parse_cases(Set::Heldout.cases()).unwrap();
        let design = parse_cases(Set::Design.cases()).unwrap();
        assert!(held
            .iter()
            .all(|c| !matches!(c, Case::Builtin(n) if HARD_NAMES.contains(&n.as_str()))));
        assert!(design.iter().all(|c| !matches!(c, Case::Family(_))));
        assert_eq!(
            held.iter().filter(|c| matches!(c, Case::Family(_))).count(),
            FAMILIES.len()
        );
    }
}
