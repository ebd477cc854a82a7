//! The command line as a script would use it: JSON out, one-line errors with exit code 2.
#![cfg(not(target_arch = "wasm32"))]
// Test code: a panic is how a test fails.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn dffp(args: &[&str], stdin: Option<&str>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_dffp"));
    c.args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let mut child = c.spawn().unwrap();
    let mut input = child.stdin.take().unwrap();
    if let Some(s) = stdin {
        input.write_all(s.as_bytes()).unwrap();
    }
    drop(input);
    child.wait_with_output().unwrap()
}

fn temp(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("dffp-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

/// Asserts exit code 2 and one stderr line starting `error:` that contains `want`.
fn fails(args: &[&str], stdin: Option<&str>, want: &str) {
    let o = dffp(args, stdin);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{args:?}: {err}");
    assert!(
        lines[0].starts_with("error: ") && lines[0].contains(want),
        "{args:?}: {err}\n want: {want}"
    );
    assert!(!err.contains("panicked") && !err.contains("RUST_BACKTRACE"));
}

#[test]
fn run_json_has_the_documented_fields() {
    let o = dffp(
        &["run", "--scenario", "CR90", "--protocol", "dffp", "--json"],
        None,
    );
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for k in [
        "scenario",
        "protocol",
        "seed",
        "completed",
        "mission_time_s",
        "baseline_time_s",
        "overhead_s",
        "min_separation_m",
        "possible_collisions",
        "drones",
        "ended",
        "stalls",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["ended"], "completed");
    assert_eq!(v["stalls"], serde_json::json!([]));
    assert_eq!(v["scenario"], "CR90");
    assert_eq!(v["drones"].as_array().unwrap().len(), 2);
    for k in ["id", "time_s", "path_length_m", "min_separation_m"] {
        assert!(v["drones"][0].get(k).is_some(), "missing drones[0].{k}");
    }
    let lib = dffp::run(
        &dffp::scenario::builtin("CR90").unwrap(),
        dffp::Protocol::Dffp,
        &dffp::Params::default(),
        5,
    )
    .unwrap();
    assert_eq!(
        v,
        serde_json::to_value(lib).unwrap(),
        "the CLI is a thin shell over the core"
    );
}

#[test]
fn scenario_files_and_kml_load() {
    let json = temp(
        "two.json",
        r#"{"format": "dffp-scenario/1", "name": "two", "drones": [
        {"id": "a", "route": [[0, 0, 40], [0, 300, 40]]},
        {"id": "b", "route": [[-150, 150, 40], [150, 150, 40]], "avoids": false}]}"#,
    );
    let o = dffp(
        &["run", "--scenario", &json, "--protocol", "ffp", "--json"],
        None,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let kml = format!(
        "{}/src/scenario/ardusim/headon.kml",
        env!("CARGO_MANIFEST_DIR")
    );
    let o = dffp(&["run", "--scenario", &kml, "--json"], None);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["scenario"], "HO");
    let o = dffp(
        &[
            "run",
            "--scenario",
            "random",
            "--drones",
            "12",
            "--seed",
            "3",
            "--json",
        ],
        None,
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["drones"].as_array().unwrap().len(), 12);
}

#[test]
fn step_answers_each_line() {
    let input = concat!(
        r#"{"protocol": "dffp", "self": {"pos": [0, 0, 40], "heading": 0}, "target": [0, 200, 40], "others": [{"pos": [0, 60, 40], "heading": 3.14159}]}"#,
        "\n",
        r#"{"protocol": "ffp", "self": {"pos": [0, 0, 40], "heading": 0}, "target": [0, 20, 40]}"#,
        "\n"
    );
    let o = dffp(&["step"], Some(input));
    assert!(o.status.success());
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&o.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2);
    assert_eq!(lines[1]["attraction"], serde_json::json!([0.0, 5.0, 0.0]));
    assert_eq!(lines[1]["virtual_floor"], 10.0);
    assert!((lines[0]["command"][1].as_f64().unwrap() + 10.0).abs() < 1e-6);
}

#[test]
fn every_bad_input_is_one_line_and_exit_2() {
    let scen = |body: &str| temp(&format!("s{}.json", body.len()), body);
    let params = |body: &str| temp(&format!("p{}.json", body.len()), body);
    let ok_drone = r#"{"id": "a", "route": [[0,0,40],[100,0,40]]}"#;
    fails(
        &["run", "--scenario", "NOPE"],
        None,
        "unknown scenario \"NOPE\"",
    );
    fails(
        &["run", "--scenario", "CR90", "--protocol", "magnet"],
        None,
        "unknown protocol \"magnet\"",
    );
    fails(
        &["run", "--scenario", "/nonexistent/x.json"],
        None,
        "/nonexistent/x.json: cannot read",
    );
    fails(
        &["run", "--scenario", &scen(r#"{"drones": [ {"id": "a""#)],
        None,
        "EOF",
    );
    fails(
        &["run", "--scenario", &scen("{\"drones\": [], \"extra\": 1}")],
        None,
        "unknown field `extra`",
    );
    fails(
        &["run", "--scenario", &scen(r#"{"drones": []}"#)],
        None,
        "drones: the scenario has no drones",
    );
    fails(
        &[
            "run",
            "--scenario",
            &scen(r#"{"drones": [{"id": "a", "route": [[0,0,40]]}]}"#),
        ],
        None,
        "drones[0].route: needs at least 2 points",
    );
    fails(
        &[
            "run",
            "--scenario",
            &scen(&format!(r#"{{"drones": [{ok_drone}, {ok_drone}]}}"#)),
        ],
        None,
        "drones[1].id: duplicate id",
    );
    fails(
        &[
            "run",
            "--scenario",
            &scen(&format!(
                r#"{{"drones": [{ok_drone}], "time_limit_s": 1e999}}"#
            )),
        ],
        None,
        "time_limit_s",
    );
    fails(
        &["run", "--scenario", "random", "--drones", "10001"],
        None,
        "at most 10000 drones",
    );
    fails(
        &["run", "--scenario", "random", "--drones", "0"],
        None,
        "at least 1 drone",
    );
    fails(
        &[
            "run",
            "--scenario",
            &temp("bad.kml", "<kml><Document></Document></kml>"),
        ],
        None,
        "no Placemark with a LineString",
    );
    fails(
        &["run", "--scenario", &temp("junk.kml", "<kml")],
        None,
        "not valid KML",
    );
    let cr = ["run", "--scenario", "CR90", "--params"];
    for (body, want) in [
        (
            r#"{"ffp": {"fr_dist": 0}}"#,
            "ffp.fr_dist: must be greater than 0 (got 0)",
        ),
        (
            r#"{"dffp": {"alpha": -3}}"#,
            "dffp.alpha: must be greater than 0",
        ),
        (
            r#"{"dffp": {"dir_factor": 0}}"#,
            "dffp.dir_factor: must be greater than 0",
        ),
        (
            r#"{"dffp": {"dir_ratio": 1.2}}"#,
            "dffp.dir_ratio: must be between 0 and 1",
        ),
        (
            r#"{"comms": {"loss": -0.1}}"#,
            "comms.loss: must be between 0 and 1",
        ),
        (
            r#"{"control": {"max_speed": 0}}"#,
            "control.max_speed: must be greater than 0",
        ),
        (
            r#"{"comms": {"beacon_period_s": 0}}"#,
            "comms.beacon_period_s: must be greater than 0",
        ),
        (
            r#"{"drone": {"accel_h": -1}}"#,
            "drone.accel_h: must be greater than 0",
        ),
        (r#"{"dffp": {"fr_dist": 1e400}}"#, "number out of range"),
        (r#"{"dffp": {"frdist": 10}}"#, "unknown field `frdist`"),
        (r#"{"dffp": 3}"#, "dffp: invalid type"),
    ] {
        let f = params(body);
        let mut args = cr.to_vec();
        args.push(&f);
        fails(&args, None, want);
        assert!(
            String::from_utf8_lossy(&dffp(&args, None).stderr).contains(&f),
            "error names the file"
        );
    }
    // The seed and the drone count are checked by the same core functions as in the browser.
    fails(
        &["run", "--scenario", "CR90", "--seed", "abc"],
        None,
        "error: seed: must be a whole number from 0 to 2^53 - 1 (got abc)",
    );
    fails(
        &["run", "--scenario", "CR90", "--seed=-1"],
        None,
        "seed: must be a whole number from 0 to 2^53 - 1 (got -1)",
    );
    fails(
        &["table", "--seed", "9007199254740992"],
        None,
        "seed: must be a whole number",
    );
    fails(
        &["run", "--scenario", "HO", "--drones", "3"],
        None,
        "error: drones: only applies to the scenario \"random\"",
    );
    fails(&["run"], None, "--scenario");
    fails(&["frobnicate"], None, "unrecognized subcommand");
    fails(
        &["step"],
        Some("{\"protocol\": \"dffp\"\n"),
        "stdin line 1:",
    );
    fails(&["step"], Some("{\"protocol\": \"x\", \"self\": {\"pos\": [0,0,0], \"heading\": 0}, \"target\": [0,0,0]}\n"), "stdin line 1: protocol: unknown protocol");
    fails(
        &["bench", "--seconds=-1"],
        None,
        "--seconds: must be in (0, 3600]",
    );
    fails(
        &["run", "--scenario", "HO", "--area", "auto"],
        None,
        "area: only applies to the scenario \"random\"",
    );
    fails(
        &["run", "--scenario", "random", "--area", "wide"],
        None,
        "area: must be \"ardusim\" or \"auto\" (got \"wide\")",
    );
    fails(
        &[
            "run",
            "--scenario",
            "random",
            "--area",
            "auto",
            "--density",
            "9",
        ],
        None,
        "cannot be used with",
    );
    fails(
        &["run", "--scenario", "random", "--density", "0"],
        None,
        "density: must be a number of drones per km² above 0",
    );
    fails(&["merge"], None, "required");
}

#[test]
fn bench_json_has_the_10000_drone_row() {
    // A tenth of a simulated second each: the rows, not the speed, are what is checked here.
    let o = dffp(&["bench", "--json", "--seconds", "0.1"], None);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v["random_dffp"].as_array().unwrap();
    let sizes: Vec<(u64, &str)> = rows
        .iter()
        .map(|r| (r["drones"].as_u64().unwrap(), r["area"].as_str().unwrap()))
        .collect();
    assert_eq!(
        sizes,
        [
            (2, "ardusim"),
            (10, "ardusim"),
            (50, "ardusim"),
            (200, "ardusim"),
            (1000, "ardusim"),
            (1000, "auto"),
            (10_000, "auto")
        ]
    );
    for r in rows {
        assert!(
            (r["simulated_s"].as_f64().unwrap() - 0.1).abs() < 1e-9,
            "{r}"
        );
        assert!(r["real_time_factor"].as_f64().unwrap() > 0.0, "{r}");
    }
}

#[test]
fn table_and_random_json_are_arrays_of_runs() {
    let o = dffp(&["table", "--json"], None);
    let v: Vec<serde_json::Value> = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v.len(), 15);
    assert!(!String::from_utf8_lossy(&o.stdout).contains("NaN"));
    let o = dffp(&["table"], None);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("mean") && text.contains("46.45"), "{text}");
}

#[test]
fn inspect_gives_a_step_line_that_step_answers_the_same() {
    let o = dffp(
        &[
            "inspect",
            "--scenario",
            "HO",
            "--time",
            "20",
            "--drone",
            "uav1",
            "--json",
        ],
        None,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["id"], "uav1");
    assert_eq!(v["explanation"]["obstacles"][0]["catch"], "own");
    let line = serde_json::to_string(&v["input"]).unwrap();
    let s = dffp(&["step"], Some(&line));
    assert!(s.status.success());
    let got: serde_json::Value = serde_json::from_slice(&s.stdout).unwrap();
    assert_eq!(got, v["output"]);
    // The text form names the obstacle and the catch, with units.
    let t = dffp(
        &[
            "inspect",
            "--scenario",
            "HO",
            "--time",
            "20",
            "--drone",
            "0",
        ],
        None,
    );
    let text = String::from_utf8_lossy(&t.stdout);
    assert!(
        text.contains("uav2 heard at") && text.contains(", own,"),
        "{text}"
    );
    assert!(text.contains("m/s"));
    // Waiting to depart: said in words; bad input: one line, exit 2.
    let w = dffp(
        &[
            "inspect",
            "--scenario",
            "3D",
            "--time",
            "1",
            "--drone",
            "down2",
        ],
        None,
    );
    assert!(String::from_utf8_lossy(&w.stdout).contains("no control step to show"));
    fails(
        &[
            "inspect",
            "--scenario",
            "HO",
            "--time",
            "20",
            "--drone",
            "x",
        ],
        None,
        "drone: no drone \"x\"",
    );
    fails(
        &[
            "inspect",
            "--scenario",
            "HO",
            "--time",
            "9999",
            "--drone",
            "0",
        ],
        None,
        "time: must be from 0 to the time limit",
    );
}
