//! The WebAssembly binding: thin `#[wasm_bindgen]` handles around the core, nothing else.
//!
//! Constant data (the built-in catalogue, the default parameters, the sliders, the thesis's
//! figures, the CSV header) is not here: tests/typescript.rs writes it into the page's
//! generated/core.ts at build time, which keeps it out of the WebAssembly.
//!
//! Scenarios and parameters cross once, as JSON text parsed by the command line's own parser
//! (so an unknown field is an error here too, with the same message). Each frame's state stays in
//! WASM memory: `refresh()` writes it and JavaScript reads it through a `Float64Array` view at
//! `statePtr()`, so a frame costs no copy and no allocation. Every error reaches JavaScript as a
//! thrown `Error` carrying the core's one-line message.
#![allow(missing_docs)]

use crate::error::{parse_json, Error};
use crate::experiments::stats::CellSummary;
use crate::experiments::sweep::row_figures;
use crate::export;
use crate::params::Params;
use crate::protocol::dffp::iso_line;
use crate::request::{parse_request, resolve_run};
use crate::scenario::kml::Placemark;
use crate::scenario::source::{
    from_json_file, from_kml_placemarks, resolve, seed_from_f64, ScenarioSource,
};
use crate::scenario::Scenario;
use crate::sim::{baseline_time, run_with_baseline, RunReport, World};
use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

fn js_err(e: Error) -> JsError {
    JsError::new(e.message())
}

fn json_text(v: &JsValue, what: &str) -> Result<String, JsError> {
    if v.is_undefined() || v.is_function() || v.is_symbol() {
        return Err(js_err(Error::new(format!(
            "{what}: missing or not a JSON value"
        ))));
    }
    let text = js_sys::JSON::stringify(v)
        .map_err(|_| js_err(Error::new(format!("{what}: cannot be read as JSON"))))?;
    Ok(text.into())
}

fn from_js<T: DeserializeOwned>(v: JsValue, what: &str) -> Result<T, JsError> {
    parse_json(&json_text(&v, what)?).map_err(|e| js_err(e.context(what)))
}

fn to_js<T: Serialize + ?Sized>(v: &T) -> JsValue {
    // json_compatible: None becomes null and maps become plain objects, as in the CLI's JSON.
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap_or(JsValue::NULL)
}

fn params_from(v: JsValue) -> Result<Params, JsError> {
    if v.is_undefined() || v.is_null() {
        return Ok(Params::default());
    }
    let p: Params = from_js(v, "params")?;
    p.validate().map_err(|e| js_err(e.context("params")))?;
    Ok(p)
}

fn seed_from(v: Option<f64>) -> Result<Option<u64>, JsError> {
    v.map(seed_from_f64).transpose().map_err(js_err)
}

#[wasm_bindgen(start)]
fn start() {
    // The core never panics on any input; if it ever did, say so in the console, on one line
    // (the page then shows its own message with a reset button).
    std::panic::set_hook(Box::new(|info| {
        web_sys::console::error_1(&format!("dffp internal error: {info}").into());
    }));
}

#[wasm_bindgen]
pub fn version() -> String {
    crate::VERSION.to_string()
}

/// A scenario object: a built-in name, or `random` with `drones` and `seed` (as the CLI resolves it).
#[wasm_bindgen(js_name = getScenario)]
pub fn get_scenario(
    name: &str,
    drones: Option<u32>,
    seed: Option<f64>,
) -> Result<JsValue, JsError> {
    let seed = seed_from(seed)?.unwrap_or(crate::scenario::random::DEFAULT_SEED);
    let s = resolve(
        &ScenarioSource::Name(name.to_string()),
        drones.map(|d| d as usize),
        seed,
    )
    .map_err(js_err)?;
    Ok(to_js(&s))
}

/// A scenario from a `dffp-scenario/1` JSON file's text (a file the user opened or dropped),
/// exactly as `dffp run --scenario FILE.json` reads it.
#[wasm_bindgen(js_name = scenarioFromJsonFile)]
pub fn scenario_from_json_file(file_name: &str, text: &str) -> Result<JsValue, JsError> {
    from_json_file(file_name, text)
        .map(|s| to_js(&s))
        .map_err(js_err)
}

/// One Placemark as the page's XML reader hands it over.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct PlacemarkIn {
    name: Option<String>,
    coordinates: Option<String>,
}

/// A scenario from a KML file's placemarks `[{name, coordinates}]`, read by the browser's XML
/// parser (www/src/kml.ts): the same projection and names as `dffp run --scenario FILE.kml`.
#[wasm_bindgen(js_name = scenarioFromPlacemarks)]
pub fn scenario_from_placemarks(file_name: &str, placemarks: JsValue) -> Result<JsValue, JsError> {
    let list: Vec<PlacemarkIn> = from_js(placemarks, file_name)?;
    let list: Vec<Placemark> = list
        .into_iter()
        .map(|p| Placemark {
            name: p.name,
            coordinates: p.coordinates,
        })
        .collect();
    from_kml_placemarks(file_name, &list)
        .map(|s| to_js(&s))
        .map_err(js_err)
}

/// Checks a scenario object and returns it with its defaults filled in.
#[wasm_bindgen(js_name = checkScenario)]
pub fn check_scenario(scenario: JsValue) -> Result<JsValue, JsError> {
    let s: Scenario = from_js(scenario, "scenario")?;
    s.validate().map_err(|e| js_err(e.context("scenario")))?;
    Ok(to_js(&s))
}

/// Checks a parameters object and returns it with its defaults filled in.
#[wasm_bindgen(js_name = checkParams)]
pub fn check_params(params: JsValue) -> Result<JsValue, JsError> {
    params_from(params).map(|p| to_js(&p))
}

/// One iso-line of the D-FFP field for `params`, in the drone's frame (x right, y forward, m),
/// flattened as [x0, y0, x1, y1, ...]; at most 4096 samples whatever is asked.
#[wasm_bindgen(js_name = isoLine)]
pub fn iso_line_js(level: f64, params: JsValue, samples: u32) -> Result<Vec<f64>, JsError> {
    let p = params_from(params)?;
    Ok(iso_line(level, &p.dffp, samples.min(4096) as usize)
        .into_iter()
        .flatten()
        .collect())
}

/// `dffp run --json` in the browser: the same object, the same numbers.
#[wasm_bindgen]
pub fn run(request: JsValue) -> Result<JsValue, JsError> {
    let r = parse_request(&json_text(&request, "run")?).map_err(js_err)?;
    r.execute().map(|rep| to_js(&rep)).map_err(js_err)
}

/// The no-avoidance mission time of a scenario object, s (null if even that does not complete).
#[wasm_bindgen(js_name = baselineTime)]
pub fn baseline_time_js(
    scenario: JsValue,
    params: JsValue,
    seed: f64,
) -> Result<Option<f64>, JsError> {
    let s: Scenario = from_js(scenario, "scenario")?;
    let p = params_from(params)?;
    let seed = seed_from_f64(seed).map_err(js_err)?;
    baseline_time(&s, &p, seed).map_err(js_err)
}

/// `dffp.run`'s request flown (`result` is `dffp run --json`'s object) with its runs CSV
/// records (`csv`). `baseline`: the no-avoidance time when already known (NaN: it did not
/// complete), so that a table's or a sweep's runs share their mission's baseline as on the
/// command line; absent, it is flown too.
#[wasm_bindgen(js_name = runRecords)]
pub fn run_records(request: JsValue, baseline: Option<f64>) -> Result<JsValue, JsError> {
    let r = parse_request(&json_text(&request, "run")?)
        .and_then(|q| q.resolve())
        .map_err(js_err)?;
    let report = match baseline {
        Some(b) => run_with_baseline(
            &r.scenario,
            r.protocol,
            &r.params,
            r.seed,
            b.is_finite().then_some(b),
        ),
        None => crate::sim::run(&r.scenario, r.protocol, &r.params, r.seed),
    }
    .map_err(js_err)?;
    let csv = Utf8(export::runs_record_bytes(&[(&report, &r.params)]));
    Ok(to_js(&RunWithCsv {
        result: report,
        csv,
    }))
}

/// [`run_records`]' answer.
#[derive(serde::Serialize)]
struct RunWithCsv {
    result: RunReport,
    csv: Utf8,
}

/// CSV text as UTF-8 bytes (a `Uint8Array`; the page decodes it with `TextDecoder`): the text
/// is UTF-8 by construction, and checking it again here would cost the page 1 KB.
struct Utf8(Vec<u8>);

impl Serialize for Utf8 {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_bytes(&self.0)
    }
}

/// A cell's figures over several seeds from its runs' numbers (`flat_numbers`: per run 1 or 0
/// for completed, then the numeric fields in `NUMERIC_FIELDS` order, NaN for null), as
/// `CellSummary::to_flat`'s numbers.
#[wasm_bindgen(js_name = cellSummary)]
pub fn cell_summary(values: Vec<f64>, collision_distance_m: f64) -> Vec<f64> {
    CellSummary::of_flat(&values, collision_distance_m).to_flat()
}

/// A sweep row's figures from its runs' numbers (as [`cell_summary`]'s, missions in order and
/// the seeds within each), as `RowFigures::to_flat`'s numbers.
#[wasm_bindgen(js_name = rowFigures)]
pub fn row_figures_js(
    values: Vec<f64>,
    seeds: u32,
    collision_distance_m: f64,
    seeded: bool,
) -> Vec<f64> {
    row_figures(&values, seeds as usize, collision_distance_m, seeded).to_flat()
}

/// `dffp run --trajectory`'s CSV for a `dffp.run` request, one row every `every_s` (header
/// included; the page joins the panes' files under one header), as UTF-8 bytes.
#[wasm_bindgen(js_name = trajectoryCsv)]
pub fn trajectory_csv(request: JsValue, every_s: f64) -> Result<Vec<u8>, JsError> {
    let r = parse_request(&json_text(&request, "run")?)
        .and_then(|q| q.resolve())
        .map_err(js_err)?;
    export::trajectory_bytes(&r.scenario, &[r.protocol], &r.params, r.seed, every_s).map_err(js_err)
}

/// A live simulation for one pane.
#[wasm_bindgen]
#[derive(Debug)]
pub struct Sim {
    world: World,
    buf: Vec<f64>,
}

#[wasm_bindgen]
impl Sim {
    /// `scenario`: a scenario object or a name; `protocol`: none, ffp or dffp; `seed`: a whole
    /// number from 0 to 2^53 - 1. Resolved exactly as `dffp run` resolves its arguments.
    #[wasm_bindgen(constructor)]
    pub fn new(
        scenario: JsValue,
        protocol: &str,
        params: JsValue,
        seed: f64,
    ) -> Result<Sim, JsError> {
        let source: ScenarioSource = from_js(scenario, "scenario")?;
        let params = params_from(params)?;
        let seed = seed_from(Some(seed))?;
        let r = resolve_run(&source, protocol, Some(params), seed, None).map_err(js_err)?;
        let world = World::new(&r.scenario, r.protocol, &r.params, r.seed).map_err(js_err)?;
        let mut sim = Sim {
            world,
            buf: Vec::new(),
        };
        sim.refresh();
        Ok(sim)
    }

    /// Advances `n` physics steps (0.02 s each by default), stopping at the end of the run.
    pub fn step(&mut self, n: u32) {
        for _ in 0..n {
            if self.world.done() {
                break;
            }
            self.world.step();
        }
    }

    /// Advances `n` physics steps even past the end (a drag after the mission ended).
    #[wasm_bindgen(js_name = stepAlways)]
    pub fn step_always(&mut self, n: u32) {
        self.world.advance(u64::from(n));
    }

    /// Writes the state of every drone into the buffer at [`Sim::state_ptr`].
    pub fn refresh(&mut self) {
        self.world.write_state(&mut self.buf);
    }

    /// Where the state buffer starts in WASM memory (bytes); valid until the next call into the core.
    #[wasm_bindgen(js_name = statePtr)]
    pub fn state_ptr(&self) -> *const f64 {
        self.buf.as_ptr()
    }

    /// Numbers in the state buffer: `STATE.STRIDE` per drone.
    #[wasm_bindgen(js_name = stateLen)]
    pub fn state_len(&self) -> usize {
        self.buf.len()
    }

    /// A copy of the state buffer (for tests and the scripting API; the page reads the view).
    pub fn state(&mut self) -> Vec<f64> {
        self.refresh();
        self.buf.clone()
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.world.time_s()
    }

    /// The physics step, s.
    pub fn dt(&self) -> f64 {
        self.world.params().drone.physics_dt_s
    }

    /// Every drone is down or hovering at its end, or the time limit passed.
    pub fn done(&self) -> bool {
        self.world.done()
    }

    #[wasm_bindgen(js_name = droneCount)]
    pub fn drone_count(&self) -> u32 {
        self.world.drones().len() as u32
    }

    /// The scenario object being flown.
    pub fn scenario(&self) -> JsValue {
        to_js(self.world.scenario())
    }

    /// Holds drone `i` at (x, y) m, at its altitude (the drag in the plan view).
    pub fn hold(&mut self, i: u32, x: f64, y: f64) -> Result<(), JsError> {
        self.world.hold(i as usize, x, y).map_err(js_err)
    }

    /// Holds drone `i` at (x, y, z) m (the drag in the side view sets the altitude too).
    #[wasm_bindgen(js_name = holdAt)]
    pub fn hold_at(&mut self, i: u32, x: f64, y: f64, z: f64) -> Result<(), JsError> {
        self.world.hold_at(i as usize, x, y, z).map_err(js_err)
    }

    /// Lets go of drone `i`.
    pub fn release(&mut self, i: u32) {
        self.world.release(i as usize);
    }

    /// New parameters, live.
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(&mut self, params: JsValue) -> Result<(), JsError> {
        let p = params_from(params)?;
        self.world.set_params(&p).map_err(js_err)
    }

    /// The run's report so far (as `dffp run --json`), with the given baseline time.
    pub fn report(&self, baseline: Option<f64>) -> JsValue {
        to_js(&self.world.report(baseline))
    }
}
