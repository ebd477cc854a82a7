//! The WebAssembly binding: thin `#[wasm_bindgen]` handles around the core, nothing else.
//!
//! Scenarios and parameters cross once, through serde-wasm-bindgen; each frame's state crosses as
//! one `Float64Array` (one copy of [`World::write_state`]'s buffer). Every error reaches JavaScript
//! as a thrown `Error` carrying the core's one-line message.
#![allow(missing_docs)]

use crate::error::Error;
use crate::params::{slider_params, Params};
use crate::protocol::dffp::iso_line;
use crate::protocol::Protocol;
use crate::request::{RunRequest, ScenarioArg};
use crate::scenario::{builtin, builtin_names, kml, Scenario};
use crate::sim::{baseline_time, layout, World};
use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;

fn js_err(e: Error) -> JsError {
    JsError::new(e.message())
}

fn from_js<T: DeserializeOwned>(v: JsValue, what: &str) -> Result<T, JsError> {
    if v.is_undefined() || v.is_function() || v.is_symbol() {
        return Err(js_err(Error::new(format!(
            "{what}: missing or not a JSON value"
        ))));
    }
    // Through JSON text, parsed by the same code as the CLI's files: serde-wasm-bindgen reads only
    // a struct's known keys, so an unknown field would pass silently, and the messages would differ.
    let text = js_sys::JSON::stringify(&v)
        .map_err(|_| js_err(Error::new(format!("{what}: cannot be read as JSON"))))?;
    let text: String = text.into();
    crate::error::parse_json(&text).map_err(|e| js_err(e.context(what)))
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

#[wasm_bindgen(start)]
fn start() {
    // The core never panics on any input; if it ever did, say so in the console, on one line.
    std::panic::set_hook(Box::new(|info| {
        web_sys::console::error_1(&format!("dffp internal error: {info}").into());
    }));
}

#[wasm_bindgen]
pub fn version() -> String {
    crate::VERSION.to_string()
}

#[derive(Serialize)]
struct ScenarioInfo {
    name: String,
    description: String,
    drones: usize,
}

/// The built-in scenarios: `[{name, description, drones}]`.
#[wasm_bindgen]
pub fn scenarios() -> JsValue {
    let v: Vec<ScenarioInfo> = builtin_names()
        .iter()
        .filter_map(|n| builtin(n))
        .map(|s| ScenarioInfo {
            name: s.name.clone(),
            description: s.description.clone(),
            drones: s.drones.len(),
        })
        .collect();
    to_js(&v)
}

/// A scenario object: a built-in name, or `random` with `drones` and `seed`.
#[wasm_bindgen(js_name = getScenario)]
pub fn get_scenario(
    name: &str,
    drones: Option<u32>,
    seed: Option<f64>,
) -> Result<JsValue, JsError> {
    let seed = seed.unwrap_or(crate::scenario::random::DEFAULT_SEED as f64);
    if !(seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= 9_007_199_254_740_991.0)
    {
        return Err(js_err(Error::field(
            "seed",
            format!("must be a whole number from 0 to 2^53 - 1 (got {seed})"),
        )));
    }
    let s =
        crate::scenario::by_name(name, drones.map(|d| d as usize), seed as u64).map_err(js_err)?;
    Ok(to_js(&s))
}

/// Imports KML text (from a file the user dropped) as a scenario object.
#[wasm_bindgen(js_name = importKml)]
pub fn import_kml(text: &str, name: &str) -> Result<JsValue, JsError> {
    kml::import(text, name)
        .map(|s| to_js(&s))
        .map_err(|e| js_err(e.context(name)))
}

/// Checks a scenario object (e.g. a dropped JSON file) and returns it with its defaults filled in.
#[wasm_bindgen(js_name = checkScenario)]
pub fn check_scenario(scenario: JsValue) -> Result<JsValue, JsError> {
    let s: Scenario = from_js(scenario, "scenario")?;
    s.validate().map_err(|e| js_err(e.context("scenario")))?;
    Ok(to_js(&s))
}

/// Every parameter with its default.
#[wasm_bindgen(js_name = defaultParams)]
pub fn default_params() -> JsValue {
    to_js(&Params::default())
}

/// The lab's sliders: `[{path, label, unit, min, max, step, default}]`.
#[wasm_bindgen]
pub fn sliders() -> JsValue {
    to_js(&slider_params())
}

#[derive(Serialize)]
struct Layout {
    stride: usize,
    x: usize,
    vx: usize,
    heading: usize,
    status: usize,
    held: usize,
    floor: usize,
    ceiling: usize,
    attraction: usize,
    repulsion: usize,
    command: usize,
    waypoint: usize,
    min_sep: usize,
    avoids: usize,
    violating: usize,
    nearest: usize,
}

/// Offsets into the per-frame state array.
#[wasm_bindgen(js_name = stateLayout)]
pub fn state_layout() -> JsValue {
    use layout::*;
    to_js(&Layout {
        stride: STRIDE,
        x: X,
        vx: VX,
        heading: HEADING,
        status: STATUS,
        held: HELD,
        floor: FLOOR,
        ceiling: CEILING,
        attraction: ATTRACTION,
        repulsion: REPULSION,
        command: COMMAND,
        waypoint: WAYPOINT,
        min_sep: MIN_SEP,
        avoids: AVOIDS,
        violating: VIOLATING,
        nearest: NEAREST,
    })
}

/// One iso-line of the D-FFP field for `params`, in the drone's frame (x right, y forward, m),
/// flattened as [x0, y0, x1, y1, ...].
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
    let r: RunRequest = from_js(request, "run")?;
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
    baseline_time(&s, &p, seed as u64).map_err(js_err)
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
    /// `scenario`: a scenario object or a name; `protocol`: none, ffp or dffp.
    #[wasm_bindgen(constructor)]
    pub fn new(
        scenario: JsValue,
        protocol: &str,
        params: JsValue,
        seed: f64,
    ) -> Result<Sim, JsError> {
        let arg: ScenarioArg = from_js(scenario, "scenario")?;
        let s = match arg {
            ScenarioArg::Name(n) => {
                crate::scenario::by_name(&n, None, seed as u64).map_err(js_err)?
            }
            ScenarioArg::Inline(s) => *s,
        };
        let p = params_from(params)?;
        let protocol = Protocol::parse(protocol).map_err(js_err)?;
        let world = World::new(&s, protocol, &p, seed as u64).map_err(js_err)?;
        Ok(Sim {
            world,
            buf: Vec::new(),
        })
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

    /// Advances `n` physics steps even past the end (drag after the mission ended).
    #[wasm_bindgen(js_name = stepAlways)]
    pub fn step_always(&mut self, n: u32) {
        self.world.advance(n as u64);
    }

    /// The state of every drone, `stateLayout().stride` numbers each.
    pub fn state(&mut self) -> Vec<f64> {
        self.world.write_state(&mut self.buf);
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

    /// Holds drone `i` at (x, y) m, at its altitude (the drag).
    pub fn hold(&mut self, i: u32, x: f64, y: f64) -> Result<(), JsError> {
        self.world.hold(i as usize, x, y).map_err(js_err)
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
