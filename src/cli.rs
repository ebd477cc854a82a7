//! The `dffp` command line: the thesis's experiments. A thin shell over the core: every
//! number it prints comes from `dffp::sim` and `dffp::experiments`.

use clap::{Parser, Subcommand};
use dffp::experiments::{self, mean_min_separation, THESIS_TABLE_5_1, THESIS_TABLE_5_2};
use dffp::scenario::{self, builtin_names, kml, random};
use dffp::sim::{self, RunReport};
use dffp::{Error, Params, Protocol, Result, Scenario, World};
use std::io::{self, BufRead, Write};
use std::path::Path;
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
    /// Seed of the beacon noise, packet loss and random missions.
    #[arg(long, default_value_t = random::DEFAULT_SEED)]
    seed: u64,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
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
        /// Seed, for `random`.
        #[arg(long, default_value_t = random::DEFAULT_SEED)]
        seed: u64,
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
        #[command(flatten)]
        common: Common,
    },
    /// Table 5.1: the five conflicts under none, FFP and D-FFP, beside the thesis's figures.
    Table {
        #[command(flatten)]
        common: Common,
    },
    /// Table 5.2: D-FFP random missions of 10, 25 and 50 drones.
    Random {
        #[command(flatten)]
        common: Common,
    },
    /// Table 4.1's sweep: 81 D-FFP settings x 4 missions, ranked.
    Sweep {
        #[command(flatten)]
        common: Common,
        /// Also write every mission as a CSV row to FILE.
        #[arg(long, value_name = "FILE")]
        csv: Option<String>,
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

fn file_stem(path: &str) -> String {
    Path::new(path)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "custom".into())
}

fn load_scenario(spec: &str, drones: Option<usize>, seed: u64) -> Result<Scenario> {
    let lower = spec.to_ascii_lowercase();
    if lower.ends_with(".json") {
        let mut s = Scenario::from_json(&read_file(spec)?).map_err(|e| e.context(spec))?;
        if s.name == "custom" {
            s.name = file_stem(spec);
        }
        Ok(s)
    } else if lower.ends_with(".kml") {
        let stem = file_stem(spec);
        // ArduSim's own files import under their canonical names.
        let name = scenario::builtin::ARDUSIM_FILES
            .iter()
            .find(|f| f.1.eq_ignore_ascii_case(&format!("{stem}.kml")))
            .map(|f| f.0.to_string())
            .unwrap_or(stem);
        kml::import(&read_file(spec)?, &name).map_err(|e| e.context(spec))
    } else {
        if drones.is_some() && !lower.eq("random") {
            return Err(Error::field(
                "--drones",
                "only applies to --scenario random",
            ));
        }
        scenario::by_name(spec, drones, seed)
    }
}

fn json<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_string(v).unwrap_or_default()
}

fn opt(v: Option<f64>, width: usize, prec: usize) -> String {
    match v {
        Some(x) => format!("{x:>width$.prec$}"),
        None => format!("{:>width$}", "-"),
    }
}

fn summary(r: &RunReport) -> String {
    let mut s = format!(
        "{} under {} (seed {}): {}\n  mission time {} s, baseline {} s, overhead {} s\n  minimum separation {} m, possible collisions {}\n",
        r.scenario,
        r.protocol,
        r.seed,
        if r.completed { "completed" } else { "NOT completed within the time limit" },
        opt(r.mission_time_s, 0, 2),
        opt(r.baseline_time_s, 0, 2),
        opt(r.overhead_s, 0, 2),
        opt(r.min_separation_m, 0, 2),
        r.possible_collisions
    );
    if r.drones.len() <= 20 {
        s.push_str("  drone       time s   path m   min sep m\n");
        for d in &r.drones {
            s.push_str(&format!(
                "  {:<10} {} {:>8.1} {}\n",
                d.id,
                opt(d.time_s, 8, 2),
                d.path_length_m,
                opt(d.min_separation_m, 11, 2)
            ));
        }
    }
    s.trim_end().to_string()
}

fn cmd_run(spec: &str, protocol: &str, drones: Option<usize>, c: &Common) -> Result<()> {
    let protocol = Protocol::parse(protocol)?;
    let params = load_params(&c.params)?;
    let s = load_scenario(spec, drones, c.seed)?;
    let r = sim::run(&s, protocol, &params, c.seed)?;
    out(&if c.json { json(&r) } else { summary(&r) });
    Ok(())
}

fn cell(r: &RunReport) -> String {
    if r.completed {
        format!(
            "{} {}",
            opt(r.overhead_s, 7, 2),
            opt(r.min_separation_m, 7, 2)
        )
    } else {
        format!("{:>7} {}", "DNF", opt(r.min_separation_m, 7, 2))
    }
}

fn cmd_table(c: &Common) -> Result<()> {
    let params = load_params(&c.params)?;
    let runs = experiments::table(&params, c.seed)?;
    if c.json {
        out(&json(&runs));
        return Ok(());
    }
    out(&format!(
        "Table 5.1 on this model (seed {}) | the thesis (ArduSim)",
        c.seed
    ));
    out("          this model                                 | thesis");
    out("scenario  base s |  FFP ST   min d | D-FFP ST  min d | base s |  FFP ST   min d | D-FFP ST  min d");
    let mut sums = [0.0f64; 5];
    let mut all = true;
    for (k, row) in THESIS_TABLE_5_1.iter().enumerate() {
        let (none, ffp, dffp) = (&runs[3 * k], &runs[3 * k + 1], &runs[3 * k + 2]);
        out(&format!(
            "{:<8} {} | {} | {} | {:>6.2} | {:>7.2} {:>7.2} | {:>7.2} {:>7.2}",
            row.scenario,
            opt(none.mission_time_s, 7, 2),
            cell(ffp),
            cell(dffp),
            row.min_time_s,
            row.ffp_overhead_s,
            row.ffp_min_m,
            row.dffp_overhead_s,
            row.dffp_min_m
        ));
        match (
            none.mission_time_s,
            ffp.overhead_s,
            ffp.min_separation_m,
            dffp.overhead_s,
            dffp.min_separation_m,
        ) {
            (Some(a), Some(b), Some(c2), Some(d), Some(e)) => {
                for (s, v) in sums.iter_mut().zip([a, b, c2, d, e]) {
                    *s += v / 5.0;
                }
            }
            _ => all = false,
        }
    }
    let t =
        |f: fn(&experiments::ThesisRow) -> f64| THESIS_TABLE_5_1.iter().map(f).sum::<f64>() / 5.0;
    let tf = t(|r| r.ffp_overhead_s);
    let td = t(|r| r.dffp_overhead_s);
    if all {
        out(&format!(
            "{:<8} {:>7.2} | {:>7.2} {:>7.2} | {:>7.2} {:>7.2} | {:>6.2} | {:>7.2} {:>7.2} | {:>7.2} {:>7.2}",
            "mean",
            sums[0],
            sums[1],
            sums[2],
            sums[3],
            sums[4],
            t(|r| r.min_time_s),
            tf,
            t(|r| r.ffp_min_m),
            td,
            t(|r| r.dffp_min_m)
        ));
        out(&format!(
            "D-FFP cuts the mean overhead by {:.1} % here ({:.1} % in the thesis).",
            100.0 * (1.0 - sums[3] / sums[1]),
            100.0 * (1.0 - td / tf)
        ));
    } else {
        out("mean: not every run completed (DNF), so no mean row.");
    }
    let below: Vec<String> = runs
        .iter()
        .filter(|r| {
            r.protocol != "none"
                && r.min_separation_m
                    .is_some_and(|m| m < params.metrics.collision_distance_m)
        })
        .map(|r| format!("{} {}", r.scenario, r.protocol))
        .collect();
    if !below.is_empty() {
        out(&format!(
            "Below the {} m collision distance: {} (see `dffp sweep` for settings that are not).",
            params.metrics.collision_distance_m,
            below.join(", ")
        ));
    }
    Ok(())
}

fn cmd_random(c: &Common) -> Result<()> {
    let params = load_params(&c.params)?;
    let runs = experiments::random_table(&params, c.seed)?;
    if c.json {
        out(&json(&runs));
        return Ok(());
    }
    out(&format!(
        "Table 5.2 on this model (D-FFP, seed {}) | the thesis (ArduSim)",
        c.seed
    ));
    out("drones  total s  overhead s  mean min d  collisions | total s  mean min d  collisions");
    for (r, (n, tt, tm, tc)) in runs.iter().zip(THESIS_TABLE_5_2) {
        out(&format!(
            "{:>6} {} {} {} {:>11} | {:>7.2} {:>11.2} {:>11}{}",
            n,
            opt(r.mission_time_s, 8, 2),
            opt(r.overhead_s, 11, 2),
            opt(mean_min_separation(r), 11, 2),
            r.possible_collisions,
            tt,
            tm,
            tc,
            if r.completed {
                ""
            } else {
                "   (did not complete)"
            }
        ));
    }
    Ok(())
}

/// Runs the sweep on all cores; the rows come back in grid order whatever the thread count.
fn run_sweep(params: &Params, seed: u64) -> Result<(Vec<experiments::SweepRow>, f64)> {
    let t0 = Instant::now();
    let missions = experiments::sweep_missions(params, seed)?;
    let settings = experiments::sweep_settings();
    let threads = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
        .min(settings.len());
    let chunk = settings.len().div_ceil(threads);
    let results: Vec<Result<experiments::SweepRow>> = std::thread::scope(|s| {
        let handles: Vec<_> = settings
            .chunks(chunk)
            .map(|part| {
                let missions = &missions;
                s.spawn(move || {
                    part.iter()
                        .map(|&st| experiments::sweep_setting(st, missions, params, seed))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_default())
            .collect()
    });
    let rows = results.into_iter().collect::<Result<Vec<_>>>()?;
    if rows.len() != settings.len() {
        return Err(Error::new("a sweep worker failed"));
    }
    Ok((rows, t0.elapsed().as_secs_f64()))
}

fn cmd_sweep(c: &Common, csv: &Option<String>, top: usize) -> Result<()> {
    let params = load_params(&c.params)?;
    let (mut rows, wall) = run_sweep(&params, c.seed)?;
    if let Some(path) = csv {
        let mut text = String::from("fr_dist,alpha,dir_factor,dir_ratio,mission,completed,mission_time_s,baseline_time_s,overhead_s,min_separation_m,possible_collisions\n");
        for r in &rows {
            for m in &r.runs {
                let f = |v: Option<f64>| v.map(|x| x.to_string()).unwrap_or_default();
                text.push_str(&format!(
                    "{},{},{},{},{},{},{},{},{},{},{}\n",
                    r.setting.fr_dist,
                    r.setting.alpha,
                    r.setting.dir_factor,
                    r.setting.dir_ratio,
                    m.scenario,
                    m.completed,
                    f(m.mission_time_s),
                    f(m.baseline_time_s),
                    f(m.overhead_s),
                    f(m.min_separation_m),
                    m.possible_collisions
                ));
            }
        }
        std::fs::write(path, text)
            .map_err(|e| Error::new(format!("{path}: cannot write ({e})")))?;
    }
    experiments::rank(&mut rows);
    let missions = rows.len() * experiments::SWEEP_MISSIONS.len();
    if c.json {
        #[derive(serde::Serialize)]
        struct Out<'a> {
            missions: usize,
            wall_time_s: f64,
            safe_settings: usize,
            ranked: &'a [experiments::SweepRow],
        }
        let safe = rows.iter().filter(|r| r.safe).count();
        out(&json(&Out {
            missions,
            wall_time_s: wall,
            safe_settings: safe,
            ranked: &rows,
        }));
        return Ok(());
    }
    let safe = rows.iter().filter(|r| r.safe).count();
    out(&format!(
        "Sweep of table 4.1: {} settings x {} missions = {missions} missions in {wall:.2} s wall time (ArduSim: 12.3 h).",
        rows.len(),
        experiments::SWEEP_MISSIONS.len()
    ));
    out(&format!(
        "{safe} settings keep all four missions at or above {} m. Ranked by total overhead:",
        params.metrics.collision_distance_m
    ));
    out("rank  fr_dist  alpha  dir_factor  dir_ratio  total ST s  min sep m  safe   CR90 / SD45 / OD45 / HO ST s");
    for (k, r) in rows.iter().take(top).enumerate() {
        let per: Vec<String> = r.runs.iter().map(|m| opt(m.overhead_s, 0, 2)).collect();
        out(&format!(
            "{:>4} {:>8} {:>6} {:>11} {:>10} {} {} {:>5}   {}",
            k + 1,
            r.setting.fr_dist,
            r.setting.alpha,
            r.setting.dir_factor,
            r.setting.dir_ratio,
            opt(r.total_overhead_s, 11, 2),
            opt(r.min_separation_m, 10, 2),
            if r.safe { "yes" } else { "no" },
            per.join(" / ")
        ));
    }
    let thesis = rows.iter().position(|r| {
        r.setting
            == experiments::Setting {
                fr_dist: 70.0,
                alpha: 30.0,
                dir_factor: 6.0,
                dir_ratio: 0.2,
            }
    });
    if let Some(k) = thesis {
        let r = &rows[k];
        out(&format!(
            "The thesis's choice (70, 30, 6, 0.2) ranks {} of {}: total ST {} s, min sep {} m, {}.",
            k + 1,
            rows.len(),
            opt(r.total_overhead_s, 0, 2),
            opt(r.min_separation_m, 0, 2),
            if r.safe {
                "safe"
            } else {
                "below 10 m or incomplete here"
            }
        ));
    }
    Ok(())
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
    let mut rows = Vec::new();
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
        rows.push(BenchRow {
            drones: n,
            simulated_s: sim_s,
            wall_s: wall,
            steps_per_s: done as f64 / wall,
            drone_steps_per_s: (done as f64 * n as f64) / wall,
            real_time_factor: sim_s / wall,
        });
    }
    let (_, sweep_wall) = run_sweep(&params, random::DEFAULT_SEED)?;
    if as_json {
        out(&json(
            &serde_json::json!({ "random_dffp": rows, "sweep_missions": 324, "sweep_wall_s": sweep_wall }),
        ));
        return Ok(());
    }
    out(&format!(
        "D-FFP random missions, {seconds} simulated s each, physics step {} s:",
        params.drone.physics_dt_s
    ));
    out("drones   wall s   steps/s   drone-steps/s   real-time factor");
    for r in &rows {
        out(&format!(
            "{:>6} {:>8.3} {:>9.0} {:>15.0} {:>17.1}x",
            r.drones, r.wall_s, r.steps_per_s, r.drone_steps_per_s, r.real_time_factor
        ));
    }
    out(&format!(
        "Sweep (324 missions): {sweep_wall:.2} s wall time."
    ));
    Ok(())
}

fn cmd_scenarios(as_json: bool) -> Result<()> {
    let list: Vec<Scenario> = builtin_names()
        .iter()
        .filter_map(|n| scenario::builtin(n))
        .collect();
    if as_json {
        #[derive(serde::Serialize)]
        struct Item<'a> {
            name: &'a str,
            description: &'a str,
            drones: usize,
        }
        let v: Vec<Item> = list
            .iter()
            .map(|s| Item {
                name: &s.name,
                description: &s.description,
                drones: s.drones.len(),
            })
            .collect();
        out(&json(&v));
        return Ok(());
    }
    for s in &list {
        out(&format!(
            "{:<5} {} drone(s)  {}",
            s.name,
            s.drones.len(),
            s.description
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
        } => load_scenario(scenario, *drones, *seed).map(|s| out(&s.to_json_pretty())),
        Cmd::Params => {
            out(&Params::default().to_json_pretty());
            Ok(())
        }
        Cmd::Run {
            scenario,
            protocol,
            drones,
            common,
        } => cmd_run(scenario, protocol, *drones, common),
        Cmd::Table { common } => cmd_table(common),
        Cmd::Random { common } => cmd_random(common),
        Cmd::Sweep { common, csv, top } => cmd_sweep(common, csv, *top),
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
