//! The binding layer in a real browser (wasm-pack test --headless --chrome): every scenario loads
//! and steps, state reads back, bad input throws an Error carrying the core's message.
#![cfg(target_arch = "wasm32")]
// Test code: a panic is how a test fails.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use dffp::sim::frame::STRIDE;
use dffp::wasm::{baseline_js, get_scenario, run, scenario_from_placemarks, Sim};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn message(e: JsValue) -> String {
    js_sys::Error::from(e).message().into()
}

/// The `kind` the core's error carries: a checked number's code, or null.
fn kind(e: &JsValue) -> Option<String> {
    js_sys::Reflect::get(e, &JsValue::from_str("kind"))
        .ok()
        .and_then(|k| k.as_string())
}

fn get(obj: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(obj, &key.into()).unwrap()
}

#[wasm_bindgen_test]
fn every_scenario_loads_steps_and_reads_back() {
    dffp::wasm::start();
    let stride = STRIDE;
    for name in ["CR90", "SD45", "OD45", "HO", "TO", "3D"] {
        for protocol in ["ffp", "dffp"] {
            let scenario = get_scenario(name, None, None, None, None).unwrap();
            let n = js_sys::Array::from(&get(&scenario, "drones")).length() as usize;
            let mut sim = Sim::new(scenario, protocol, JsValue::UNDEFINED, 5.0, None).unwrap();
            let before = sim.state();
            sim.step(500);
            let after = sim.state();
            assert_eq!(after.len(), n * stride, "{name}");
            assert!((sim.time() - 10.0).abs() < 1e-9);
            assert!(after.iter().all(|v| v.is_finite()));
            assert_ne!(before[1], after[1], "{name}: uav1 moved");
        }
    }
}

#[wasm_bindgen_test]
fn drag_holds_a_drone() {
    dffp::wasm::start();
    let mut sim = Sim::new(
        JsValue::from_str("CR90"),
        "dffp",
        JsValue::UNDEFINED,
        5.0,
        None,
    )
    .unwrap();
    sim.hold(0, 12.0, 34.0).unwrap();
    sim.step(50);
    let s = sim.state();
    assert_eq!((s[0], s[1]), (12.0, 34.0));
    sim.release(0);
    sim.step(50);
    assert_ne!(sim.state()[1], 34.0);
    assert!(message(sim.hold(9, 0.0, 0.0).unwrap_err()).contains("no drone 9"));
}

#[wasm_bindgen_test]
fn run_matches_the_native_core() {
    dffp::wasm::start();
    let req = js_sys::JSON::parse(r#"{"scenario": "OD45", "protocol": "ffp"}"#).unwrap();
    let r = run(req).unwrap();
    let native = dffp::run(
        &dffp::scenario::builtin("OD45").unwrap(),
        dffp::Protocol::Ffp,
        &dffp::Params::default(),
        5,
    )
    .unwrap();
    assert_eq!(get(&r, "mission_time_s").as_f64(), native.mission_time_s);
    assert_eq!(
        get(&r, "min_separation_m").as_f64(),
        native.min_separation_m
    );
    assert_eq!(get(&r, "seed").as_f64(), Some(5.0));
}

#[wasm_bindgen_test]
fn bad_input_throws_the_core_message() {
    dffp::wasm::start();
    let e = Sim::new(
        JsValue::from_str("NOPE"),
        "dffp",
        JsValue::UNDEFINED,
        5.0,
        None,
    )
    .unwrap_err();
    assert!(message(e).starts_with("scenario: unknown scenario \"NOPE\""));
    let e = Sim::new(
        JsValue::from_str("HO"),
        "magnet",
        JsValue::UNDEFINED,
        5.0,
        None,
    )
    .unwrap_err();
    assert_eq!(
        message(e),
        "protocol: unknown protocol \"magnet\" (expected none, ffp, dffp, sdffp or orca)"
    );
    let params = js_sys::JSON::parse(r#"{"dffp": {"dir_ratio": 2}}"#).unwrap();
    let e = Sim::new(JsValue::from_str("HO"), "dffp", params, 5.0, None).unwrap_err();
    // The page words it in its language from this code and the message's numbers.
    assert_eq!(kind(&e).as_deref(), Some("out_of_range"));
    assert_eq!(
        message(e),
        "params: dffp.dir_ratio: must be between 0 and 1 (got 2)"
    );
    let params = js_sys::JSON::parse(r#"{"dffp": {"alpha": "wide"}}"#).unwrap();
    let e = Sim::new(JsValue::from_str("HO"), "dffp", params, 5.0, None).unwrap_err();
    // Not a checked number: no kind, the page shows the core's English as it is.
    assert_eq!(kind(&e), None);
    let m = message(e);
    assert!(m.starts_with("params: dffp.alpha: "), "{m}");
    let bad = js_sys::JSON::parse(r#"{"drones": [{"id": "a", "route": [[0, 0, 40]]}]}"#).unwrap();
    let e = Sim::new(bad, "dffp", JsValue::UNDEFINED, 5.0, None).unwrap_err();
    assert!(message(e).starts_with("scenario: drones[0].route: needs at least 2 points"));
    match run(js_sys::JSON::parse(r#"{"scenario": "HO", "sneed": 3}"#).unwrap()) {
        Ok(v) => panic!("accepted: {:?}", js_sys::JSON::stringify(&v)),
        Err(e) => {
            let m = message(e);
            assert!(m.contains("unknown field `sneed`"), "{m}");
        }
    }
    let e = get_scenario("random", Some(0), None, None, None).unwrap_err();
    assert!(message(e).contains("at least 1 drone"));
    // Seeds are checked as the command line checks them, not cast.
    for bad in [f64::NAN, -1.0, 2.5] {
        let e = Sim::new(
            JsValue::from_str("HO"),
            "dffp",
            JsValue::UNDEFINED,
            bad,
            None,
        )
        .unwrap_err();
        assert!(
            message(e).starts_with("seed: must be a whole number from 0 to 2^53 - 1"),
            "{bad}"
        );
    }
    let e = get_scenario("HO", Some(3), None, None, None).unwrap_err();
    assert_eq!(
        message(e),
        "drones: only applies to the scenario \"random\""
    );
}

#[wasm_bindgen_test]
fn placemarks_import_like_the_command_line() {
    dffp::wasm::start();
    // What the page's XML reader hands over for ArduSim's headon.kml (its two placemarks, as
    // text): the core names the file HO and projects it to the very built-in the CLI has.
    let list = js_sys::JSON::parse(
        r#"[{"name": "uav1", "coordinates": " -0.3417782030306915,39.48603108074253,0 -0.3417902983910748,39.48242372233139,0 "},
            {"name": "uav2", "coordinates": "-0.3417902983910748,39.48242372233139,0 -0.3417782030306915,39.48603108074253,0"},
            {"name": "no line", "coordinates": null}]"#,
    )
    .unwrap();
    let got = scenario_from_placemarks("x/headon.kml", list).unwrap();
    let want = dffp::scenario::builtin("HO").unwrap();
    assert_eq!(get(&got, "name").as_string().unwrap(), "HO");
    let drones = js_sys::Array::from(&get(&got, "drones"));
    assert_eq!(drones.length(), 2);
    for (k, d) in want.drones.iter().enumerate() {
        let route = js_sys::Array::from(&get(&drones.get(k as u32), "route"));
        for (j, p) in d.route.iter().enumerate() {
            let q = js_sys::Array::from(&route.get(j as u32));
            for (c, v) in p.iter().enumerate() {
                assert_eq!(q.get(c as u32).as_f64().unwrap(), *v, "drone {k} point {j}");
            }
        }
    }
    let e = scenario_from_placemarks("x/mine.kml", js_sys::JSON::parse("[]").unwrap()).unwrap_err();
    assert_eq!(
        message(e),
        "x/mine.kml: no Placemark with a LineString in the KML"
    );
}

#[wasm_bindgen_test]
fn a_run_and_a_stepped_sim_agree() {
    dffp::wasm::start();
    // The same lossy, delayed random run two ways in the browser: `dffp.run` (the request
    // parsed as JSON) and a live Sim stepped to its end with the baseline from a worker's call.
    let params = r#"{"comms": {"loss": 0.2, "latency_s": 0.2}, "metrics": {"stall_s": 15}}"#;
    let req = format!(
        r#"{{"scenario": "random", "drones": 20, "seed": 3, "protocol": "ffp", "params": {params}}}"#
    );
    let one = run(js_sys::JSON::parse(&req).unwrap()).unwrap();
    let scenario = get_scenario("random", Some(20), Some(3.0), None, None).unwrap();
    let p = || js_sys::JSON::parse(params).unwrap();
    let base = baseline_js(scenario.clone(), p(), 3.0).unwrap();
    let field = |k: &str| js_sys::Reflect::get(&base, &k.into()).unwrap().as_f64();
    let mut sim = Sim::new(scenario, "ffp", p(), 3.0, None).unwrap();
    while !sim.done() {
        sim.step(1000);
    }
    let two = sim.report(field("time_s"), field("conflicts"));
    let text = |v: &JsValue| String::from(js_sys::JSON::stringify(v).unwrap());
    assert_eq!(text(&one), text(&two));
    assert!(text(&one).contains("\"ended\":"), "{}", text(&one));
}

#[wasm_bindgen_test]
fn run_records_and_trajectory_match_the_core() {
    dffp::wasm::start();
    use dffp::wasm::{run_records, trajectory_csv};
    let req =
        || js_sys::JSON::parse(r#"{"scenario": "HO", "protocol": "ffp", "seed": 3}"#).unwrap();
    let native = dffp::run(
        &dffp::scenario::builtin("HO").unwrap(),
        dffp::Protocol::Ffp,
        &dffp::Params::default(),
        3,
    )
    .unwrap();
    let bytes = |v: JsValue| js_sys::Uint8Array::new(&v).to_vec();
    let a = run_records(req()).unwrap();
    let want = dffp::export::runs_records(&[(&native, &dffp::Params::default())]).unwrap();
    assert_eq!(bytes(get(&a, "csv")), want.as_bytes());
    assert_eq!(
        text(&get(&a, "result")),
        js_text(&serde_json::to_string(&native).unwrap())
    );
    // The trajectory starts with its header.
    let t = String::from_utf8(trajectory_csv(req(), 1.0).unwrap()).unwrap();
    assert!(
        t.starts_with("protocol,t_s,id,x_m,y_m,z_m,heading_deg,speed_m_s\nffp,0,"),
        "{t}"
    );
    let e = message(
        run_records(js_sys::JSON::parse(r#"{"scenario": "HO", "seed": -1}"#).unwrap()).unwrap_err(),
    );
    assert!(e.starts_with("run: seed: must be a whole number"), "{e}");
}

/// A JavaScript value as JSON text.
fn text(v: &JsValue) -> String {
    js_sys::JSON::stringify(v).unwrap().into()
}

/// JSON text (the core's serde_json) as JavaScript would write it: the same values, the same
/// text as [`text`] of the page's object when they are equal.
fn js_text(json: &str) -> String {
    text(&js_sys::JSON::parse(json).unwrap())
}

/// An experiment flown as the page flies it (the units in uneven slices, each by its own
/// `Experiment` as in a worker, assembled by another) against the core's plan flown whole.
fn page_and_core(kind: &str, options: &str, slices: &[(u32, u32)]) {
    use dffp::experiments::plan::{Kind, Options, Plan};
    use dffp::wasm::Experiment;
    let opts = || js_sys::JSON::parse(options).unwrap();
    let main = Experiment::new(kind, opts()).unwrap();
    let plan = Plan::new(
        Kind::parse(kind).unwrap(),
        &dffp::error::parse_json::<Options>(options).unwrap(),
    )
    .unwrap();
    assert_eq!(
        text(&main.size()),
        js_text(&serde_json::to_string(&plan.size()).unwrap())
    );
    assert_eq!(slices.last().unwrap().1 as usize, plan.units());
    let baselines = Experiment::new(kind, opts()).unwrap().baselines().unwrap();
    assert_eq!(
        baselines.len(),
        if kind == "sweep" {
            8 * plan.seeds.len()
        } else {
            0
        }
    );
    let parts: Vec<JsValue> = slices
        .iter()
        .map(|&(a, b)| {
            let worker = Experiment::new(kind, opts()).unwrap();
            worker.run_units(a, b, baselines.clone()).unwrap()
        })
        .collect();
    // Each result's CSV records, in the order of the parts, as the page collects them.
    let records: Vec<Vec<u8>> = parts
        .iter()
        .flat_map(|p| js_sys::Array::from(&get(p, "csv")).to_vec())
        .map(|b| js_sys::Uint8Array::new(&b).to_vec())
        .collect();
    let got = main.assemble(parts, 0.0).unwrap();
    let want = plan.run_all(1, || 0.0).unwrap();
    assert_eq!(
        text(&get(&got, "output")),
        js_text(&serde_json::to_string(&want).unwrap()),
        "{kind} {options}"
    );
    let mut csv = dffp::export::runs_header_line().unwrap().into_bytes();
    for k in js_sys::Uint32Array::new(&get(&got, "order")).to_vec() {
        csv.extend(&records[k as usize]);
    }
    let want_csv = dffp::export::output_csv(&want, &plan.params).unwrap();
    assert_eq!(
        String::from_utf8(csv).unwrap(),
        want_csv,
        "{kind} {options}"
    );
}

#[wasm_bindgen_test]
fn experiments_assemble_as_the_core() {
    dffp::wasm::start();
    page_and_core("table", "{}", &[(0, 2), (2, 5)]);
    page_and_core(
        "table",
        r#"{"seeds": 2, "seed": 3, "protocols": ["orca", "dffp"]}"#,
        &[(0, 1), (1, 4), (4, 5)],
    );
    page_and_core(
        "random",
        r#"{"drones": [3, 6], "seeds": 2}"#,
        &[(0, 1), (1, 2)],
    );
    // A sweep whose ranking differs from its grid order, with and without statistics.
    let grid = r#""grid": {"fr_dist": [50, 70], "alpha": [10, 30], "dir_factor": [2, 6], "dir_ratio": [0.2]}"#;
    page_and_core("sweep", &format!("{{{grid}}}"), &[(0, 3), (3, 3), (3, 8)]);
    page_and_core(
        "sweep",
        &format!(r#"{{{grid}, "seeds": 2}}"#),
        &[(0, 5), (5, 8)],
    );
}

#[wasm_bindgen_test]
fn experiment_options_get_the_core_messages() {
    dffp::wasm::start();
    use dffp::experiments::plan::{Kind, Options, Plan};
    use dffp::wasm::Experiment;
    for (kind, options) in [
        ("table", r#"{"seeds": 0}"#),
        ("table", r#"{"sedes": 3}"#),
        ("table", r#"{"drones": [10]}"#),
        ("random", r#"{"drones": [10, 0]}"#),
        ("random", r#"{"protocols": ["dffp", "dffp"]}"#),
        ("table", r#"{"protocols": ["ffp", "dfp"]}"#),
        (
            "sweep",
            r#"{"grid": {"alpha": {"from": 10, "to": 30, "step": 0}}}"#,
        ),
        ("sweep", r#"{"protocols": ["dffp"]}"#),
        ("sweep", r#"{"seed": 0.5}"#),
        ("table", r#"{"params": {"dffp": {"alpha": -1}}}"#),
    ] {
        let e = message(Experiment::new(kind, js_sys::JSON::parse(options).unwrap()).unwrap_err());
        // The page's options reach the core as JSON.stringify's text, which the positions in a
        // message count in.
        let sent =
            String::from(js_sys::JSON::stringify(&js_sys::JSON::parse(options).unwrap()).unwrap());
        let want = dffp::error::parse_json::<Options>(&sent)
            .and_then(|o| Plan::new(Kind::parse(kind).unwrap(), &o))
            .unwrap_err();
        assert_eq!(e, format!("{kind}: {want}"), "{options}");
    }
    let e = message(Experiment::new("tabel", JsValue::UNDEFINED).unwrap_err());
    assert_eq!(
        e,
        "experiment: must be table, random or sweep (got \"tabel\")"
    );
    // Parts that do not add up to the plan are refused.
    let x = Experiment::new("table", JsValue::UNDEFINED).unwrap();
    let part = x.run_units(0, 2, Vec::new()).unwrap();
    let e = message(x.assemble(vec![part], 0.0).unwrap_err());
    assert_eq!(e, "experiment: expected 15 results (got 6)");
    assert!(x.run_units(4, 6, Vec::new()).is_err());
}

#[wasm_bindgen_test]
fn a_setting_applies_as_in_the_core() {
    dffp::wasm::start();
    use dffp::experiments::sweep::Setting;
    let s = r#"{"fr_dist": 55, "alpha": 12.5, "dir_factor": 3, "dir_ratio": 0.35}"#;
    let got = dffp::wasm::apply_setting(
        js_sys::JSON::parse(r#"{"comms": {"loss": 0.1}}"#).unwrap(),
        vec![55.0, 12.5, 3.0, 0.35],
    )
    .unwrap();
    let mut base = dffp::Params::default();
    base.comms.loss = 0.1;
    let want = serde_json::from_str::<Setting>(s).unwrap().apply(&base);
    assert_eq!(text(&got), js_text(&serde_json::to_string(&want).unwrap()));
}
