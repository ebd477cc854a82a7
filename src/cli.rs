//! The `dffp` command line: the thesis's experiments. A thin shell over the core: every
//! number it prints comes from `dffp::sim` and `dffp::experiments`.

use clap::{Parser, Subcommand};
use dffp::experiments::grid::{Axis, GridSpec};
use dffp::experiments::plan::{self, Kind, Options, Output, Plan};
use dffp::experiments::stats::seed_list;
use dffp::experiments::sweep::{self, SweepGrid};
use dffp::experiments::text;
use dffp::export;
use dffp::request::resolve_run;
use dffp::scenario::source::{is_file_name, parse_seed, ScenarioSource};
use dffp::scenario::{self, random};
use dffp::sim;
use dffp::{Error, Params, Protocol, Result, Scenario, World};
use std::io::{self, BufRead, Write};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "dffp",
    version,
    about = "FFP and D-FFP drone conflict resolution: the thesis's experiments in seconds"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(clap::Args)]
struct Common {
    /// Parameters file (JSON, see `dffp params`); absent fields keep their defaults.
    #[arg(long, value_name = "FILE")]
    params: Option<String>,
    /// Seed of the beacon noise, packet loss and random missions (0 to 2^53 - 1).
    #[arg(long, default_value = "5")]
    seed: String,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Fly each cell with N seeds (--seed, --seed + 1, ...) and report mean, spread, 95 %
    /// interval, worst case and share below the collision distance.
    #[arg(long, value_name = "N")]
    seeds: Option<usize>,
    /// Also write the runs to FILE as CSV, one row per drone per run.
    #[arg(long, value_name = "FILE")]
    csv: Option<String>,
}

#[derive(Subcommand)]
enum Cmd {
    /// List the built-in scenarios.
    Scenarios {
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Print a scenario as a `dffp-scenario/1` file, to edit and run with --scenario FILE.json.
    Show {
        /// A built-in name, `random`, or a .kml file.
        scenario: String,
        /// Drones, for `random`.
        #[arg(long)]
        drones: Option<usize>,
        /// Seed, for `random` (0 to 2^53 - 1).
        #[arg(long, default_value = "5")]
        seed: String,
    },
    /// Print every parameter with its default, as a parameters file.
    Params,
    /// Fly one scenario under one protocol.
    Run {
        /// A built-in name (CR90, SD45, OD45, HO, TO, 3D), `random`, or a .json / .kml file.
        #[arg(long)]
        scenario: String,
        /// none, ffp or dffp.
        #[arg(long, default_value = "dffp")]
        protocol: String,
        /// Drones, for `--scenario random`.
        #[arg(long)]
        drones: Option<usize>,
        /// Also write the trajectory to FILE as CSV (protocol, t_s, id, x_m, y_m, z_m,
        /// heading_deg, speed_m_s).
        #[arg(long, value_name = "FILE")]
        trajectory: Option<String>,
        /// Seconds between two trajectory rows.
        #[arg(long, value_name = "S", default_value_t = export::TRAJECTORY_EVERY_S)]
        every: f64,
        #[command(flatten)]
        common: Common,
    },
    /// Table 5.1: the five conflicts under none, FFP and D-FFP, beside the thesis's figures.
    Table {
        #[command(flatten)]
        common: Common,
    },
    /// Table 5.2: D-FFP random missions of 10, 25 and 50 drones (or --drones 10,25,80).
    Random {
        #[command(flatten)]
        common: Common,
        /// Drone counts, comma-separated.
        #[arg(long, value_name = "N,N,...", value_delimiter = ',')]
        drones: Option<Vec<usize>>,
    },
    /// Table 4.1's sweep (81 D-FFP settings x 4 missions), or your own grid; ranked.
    Sweep {
        #[command(flatten)]
        common: Common,
        /// A grid file (`dffp-grid/1`, see the README); axes it leaves out keep table 4.1's.
        #[arg(long, value_name = "FILE")]
        grid: Option<String>,
        /// fr_dist values: 50,60,70 or from:to:step (50:70:10); overrides the grid file's.
        #[arg(long, value_name = "VALUES")]
        fr_dist: Option<String>,
        /// alpha values, as --fr-dist.
        #[arg(long, value_name = "VALUES")]
        alpha: Option<String>,
        /// dir_factor values, as --fr-dist.
        #[arg(long, value_name = "VALUES")]
        dir_factor: Option<String>,
        /// dir_ratio values, as --fr-dist.
        #[arg(long, value_name = "VALUES")]
        dir_ratio: Option<String>,
        /// Rows to print (text mode).
        #[arg(long, default_value_t = 10)]
        top: usize,
    },
    /// One control step per JSON line on stdin, one JSON line out (see the README).
    Step,
    /// Speed: steps per second and real-time factor for 2 to 1000 drones, and the sweep's time.
    Bench {
        /// Print JSON.
        #[arg(long)]
        json: bool,
        /// Simulated seconds per size.
        #[arg(long, default_value_t = 60.0)]
        seconds: f64,
    },
}

fn out(text: &str) {
    let mut o = io::stdout().lock();
    if writeln!(o, "{text}").and_then(|_| o.flush()).is_err() {
        // A closed pipe (`dffp table | head`) is not an error of ours.
        std::process::exit(0);
    }
}

fn read_file(path: &str) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::new(format!("{path}: cannot read ({e})")))
}

fn load_params(path: &Option<String>) -> Result<Params> {
    match path {
        None => Ok(Params::default()),
        Some(p) => Params::from_json(&read_file(p)?).map_err(|e| e.context(p)),
    }
}

/// `--scenario`: a file is read and parsed here (the only thing the CLI adds); a name is
/// resolved by the core like the browser's.
fn source(spec: &str) -> Result<ScenarioSource> {
    if is_file_name(spec) {
        let s = scenario::from_file(spec, &read_file(spec)?)?;
        Ok(ScenarioSource::Inline(Box::new(s)))
    } else {
        Ok(ScenarioSource::Name(spec.to_string()))
    }
}

fn load_scenario(spec: &str, drones: Option<usize>, seed: u64) -> Result<Scenario> {
    scenario::resolve(&source(spec)?, drones, seed)
}

fn json<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_string(v).unwrap_or_default()
}

fn write_file(path: &str, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| Error::new(format!("{path}: cannot write ({e})")))
}

/// `--csv FILE`: the runs of `out` (flown with `params`).
fn write_csv(c: &Common, out: &Output, params: &Params) -> Result<()> {
    match &c.csv {
        Some(path) => write_file(path, &export::output_csv(out, params)?),
        None => Ok(()),
    }
}

fn cmd_run(
    spec: &str,
    protocol: &str,
    drones: Option<usize>,
    trajectory: &Option<String>,
    every: f64,
    c: &Common,
) -> Result<()> {
    let seed = parse_seed(&c.seed)?;
    let source = source(spec)?;
    let r = resolve_run(
        &source,
        protocol,
        Some(load_params(&c.params)?),
        Some(seed),
        drones,
    )?;
    if let Some(path) = trajectory {
        let t = export::trajectory_csv(&r.scenario, &[r.protocol], &r.params, r.seed, every)?;
        write_file(path, &t)?;
    }
    let (result, printed) = match c.seeds {
        Some(n) => {
            let res = plan::run_seeds(&source, protocol, &r.params, &seed_list(seed, n)?, drones)?;
            let printed = if c.json {
                json(&res)
            } else {
                text::seeded(&format!("{spec} under {protocol}"), &res, false)
            };
            (Output::Seeded(res), printed)
        }
        None => {
            let report = sim::run(&r.scenario, r.protocol, &r.params, r.seed)?;
            let printed = if c.json {
                json(&report)
            } else {
                text::run_summary(&report)
            };
            (Output::Runs(vec![report]), printed)
        }
    };
    write_csv(c, &result, &r.params)?;
    out(&printed);
    Ok(())
}

/// Table 5.1, table 5.2 or a sweep: the core's plan on every core.
fn cmd_experiment(
    kind: Kind,
    c: &Common,
    drones: Option<Vec<usize>>,
    grid: Option<GridSpec>,
    top: usize,
) -> Result<()> {
    let seed = parse_seed(&c.seed)?;
    let params = load_params(&c.params)?;
    let opts = Options {
        params: Some(params.clone()),
        seed: Some(seed as f64),
        seeds: c.seeds,
        drones,
        grid,
    };
    let t0 = Instant::now();
    let result =
        Plan::new(kind, &opts)?.run_all(sweep::default_threads(), || t0.elapsed().as_secs_f64())?;
    write_csv(c, &result, &params)?;
    let cd = params.metrics.collision_distance_m;
    out(&if c.json {
        json(&result)
    } else {
        match (&result, kind) {
            (Output::Runs(runs), Kind::Table) => text::table_5_1(runs, seed, cd),
            (Output::Runs(runs), _) => text::table_5_2(runs, seed),
            (Output::Seeded(s), Kind::Table) => text::seeded("Table 5.1 on this model", s, true),
            (Output::Seeded(s), _) => text::seeded("Table 5.2 on this model (D-FFP)", s, false),
            (Output::Sweep(s), _) => text::sweep(s, top, cd),
        }
    });
    Ok(())
}

/// `--grid FILE` and the four axis options (which override the file's).
fn sweep_grid(
    file: &Option<String>,
    axes: [(&str, &Option<String>); 4],
) -> Result<Option<GridSpec>> {
    let mut g = match file {
        Some(path) => {
            let spec = GridSpec::from_json(&read_file(path)?).map_err(|e| e.context(path))?;
            // Checked here too, so that a bad range names the file (the core checks again
            // against the run's parameters).
            spec.resolve(&Params::default())
                .map_err(|e| e.context(path))?;
            Some(spec)
        }
        None => None,
    };
    for (name, text) in axes {
        let Some(text) = text else { continue };
        let axis = Some(Axis::parse(&format!("--{}", name.replace('_', "-")), text)?);
        let spec = g.get_or_insert_with(GridSpec::default);
        match name {
            "fr_dist" => spec.fr_dist = axis,
            "alpha" => spec.alpha = axis,
            "dir_factor" => spec.dir_factor = axis,
            _ => spec.dir_ratio = axis,
        }
    }
    Ok(g)
}

fn cmd_step() -> Result<()> {
    let stdin = io::stdin();
    let mut failed = false;
    for (k, line) in stdin.lock().lines().enumerate() {
        let n = k + 1;
        let line = match line {
            Ok(l) => l,
            Err(e) => {
                eprintln!("error: stdin line {n}: cannot read ({e})");
                return Err(Error::new("stdin could not be read").context("step"));
            }
        };
        if line.trim().is_empty() {
            continue;
        }
        match dffp::step::step_json(&line) {
            Ok(o) => out(&json(&o)),
            Err(e) => {
                let e = e.context(format!("stdin line {n}"));
                eprintln!("error: {e}");
                out(&json(&serde_json::json!({ "error": e.message() })));
                failed = true;
            }
        }
    }
    if failed {
        std::process::exit(2);
    }
    Ok(())
}

#[derive(serde::Serialize)]
struct BenchRow {
    drones: usize,
    simulated_s: f64,
    wall_s: f64,
    steps_per_s: f64,
    drone_steps_per_s: f64,
    real_time_factor: f64,
}

fn cmd_bench(as_json: bool, seconds: f64) -> Result<()> {
    if !(seconds.is_finite() && seconds > 0.0 && seconds <= 3600.0) {
        return Err(Error::field(
            "--seconds",
            format!("must be in (0, 3600] (got {seconds})"),
        ));
    }
    let params = Params::default();
    let mut bench = Vec::new();
    for n in [2usize, 10, 50, 200, 1000] {
        let s = random::generate(n, random::DEFAULT_SEED)?;
        let mut w = World::new(&s, Protocol::Dffp, &params, random::DEFAULT_SEED)?;
        let ticks = (seconds / params.drone.physics_dt_s).round() as u64;
        let t0 = Instant::now();
        let mut done = 0;
        while done < ticks {
            w.step();
            done += 1;
        }
        let wall = t0.elapsed().as_secs_f64().max(1e-9);
        let sim_s = w.time_s();
        bench.push(BenchRow {
            drones: n,
            simulated_s: sim_s,
            wall_s: wall,
            steps_per_s: done as f64 / wall,
            drone_steps_per_s: (done as f64 * n as f64) / wall,
            real_time_factor: sim_s / wall,
        });
    }
    let t0 = Instant::now();
    let rows = sweep::sweep(
        &SweepGrid::default(),
        &params,
        random::DEFAULT_SEED,
        sweep::default_threads(),
    )?;
    let sweep_wall = t0.elapsed().as_secs_f64();
    let sweep_missions: usize = rows.iter().map(|r| r.runs.len()).sum();
    if as_json {
        out(&json(
            &serde_json::json!({ "random_dffp": bench, "sweep_missions": sweep_missions, "sweep_wall_s": sweep_wall }),
        ));
        return Ok(());
    }
    out(&format!(
        "D-FFP random missions, {seconds} simulated s each, physics step {} s:",
        params.drone.physics_dt_s
    ));
    out("drones   wall s   steps/s   drone-steps/s   real-time factor");
    for r in &bench {
        out(&format!(
            "{:>6} {:>8.3} {:>9.0} {:>15.0} {:>17.1}x",
            r.drones, r.wall_s, r.steps_per_s, r.drone_steps_per_s, r.real_time_factor
        ));
    }
    out(&format!(
        "Sweep ({sweep_missions} missions): {sweep_wall:.2} s wall time."
    ));
    Ok(())
}

fn cmd_scenarios(as_json: bool) -> Result<()> {
    let list = scenario::builtin::catalog();
    if as_json {
        out(&json(&list));
        return Ok(());
    }
    for s in &list {
        out(&format!(
            "{:<5} {} drone(s)  {}",
            s.name, s.drones, s.description
        ));
    }
    out("random  N drones (--drones N --seed S), ArduSim's random area; or any .json / .kml file");
    Ok(())
}

pub fn main() -> ExitCode {
    std::panic::set_hook(Box::new(|info| {
        let msg = info.to_string().replace('\n', " ");
        eprintln!("error: internal error, please report it: {msg}");
        std::process::exit(70);
    }));
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                    ExitCode::from(2)
                } else {
                    ExitCode::SUCCESS
                };
            }
            // clap explains over several lines; an error here is one line.
            let text = e.to_string();
            let head = text.split("\n\n").next().unwrap_or("error: bad arguments");
            let line = head.split_whitespace().collect::<Vec<_>>().join(" ");
            eprintln!("{line} (see dffp --help)");
            return ExitCode::from(2);
        }
    };
    let r = match &cli.cmd {
        Cmd::Scenarios { json } => cmd_scenarios(*json),
        Cmd::Show {
            scenario,
            drones,
            seed,
        } => parse_seed(seed)
            .and_then(|seed| load_scenario(scenario, *drones, seed))
            .map(|s| out(&s.to_json_pretty())),
        Cmd::Params => {
            out(&Params::default().to_json_pretty());
            Ok(())
        }
        Cmd::Run {
            scenario,
            protocol,
            drones,
            trajectory,
            every,
            common,
        } => cmd_run(scenario, protocol, *drones, trajectory, *every, common),
        Cmd::Table { common } => cmd_experiment(Kind::Table, common, None, None, 0),
        Cmd::Random { common, drones } => {
            cmd_experiment(Kind::Random, common, drones.clone(), None, 0)
        }
        Cmd::Sweep {
            common,
            grid,
            fr_dist,
            alpha,
            dir_factor,
            dir_ratio,
            top,
        } => sweep_grid(
            grid,
            [
                ("fr_dist", fr_dist),
                ("alpha", alpha),
                ("dir_factor", dir_factor),
                ("dir_ratio", dir_ratio),
            ],
        )
        .and_then(|g| cmd_experiment(Kind::Sweep, common, None, g, *top)),
        Cmd::Step => cmd_step(),
        Cmd::Bench { json, seconds } => cmd_bench(*json, *seconds),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
