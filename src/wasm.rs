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
use crate::experiments::plan::{Kind, Options, Output, Part, Plan};
use crate::experiments::sweep::{Ranked, Setting};
use crate::export;
use crate::params::Params;
use crate::protocol::dffp::iso_line;
use crate::protocol::explain::law_curves;
use crate::protocol::Protocol;
use crate::request::{parse_request, resolve_run};
use crate::rng::seed_from_f64;
use crate::scenario::kml::Placemark;
use crate::scenario::random::Area;
use crate::scenario::source::{from_json_file, from_kml_placemarks, resolve, ScenarioSource};
use crate::scenario::Scenario;
use crate::sim::field_map::FieldProbe;
use crate::sim::timeline::Timeline;
use crate::sim::{baseline, Baseline};
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::sync::atomic::{AtomicBool, Ordering};
use wasm_bindgen::prelude::*;

/// The error as a JavaScript `Error` with the core's English message and its `kind`: the code
/// of a checked number's error (`out_of_range`), or null for any other, from which the page
/// words it in its language.
fn js_err(e: Error) -> JsValue {
    let out = js_sys::Error::new(e.message());
    // Always set (null without one), so that the page tells the core's errors from its own.
    let kind = e
        .kind()
        .map_or(JsValue::NULL, |k| JsValue::from_str(k.code()));
    // Setting a field of a fresh Error object cannot fail.
    let _ = js_sys::Reflect::set(&out, &JsValue::from_str("kind"), &kind);
    out.into()
}

fn json_text(v: &JsValue, what: &str) -> Result<String, JsValue> {
    if v.is_undefined() || v.is_function() || v.is_symbol() {
        return Err(js_err(Error::new(format!(
            "{what}: missing or not a JSON value"
        ))));
    }
    let text = js_sys::JSON::stringify(v)
        .map_err(|_| js_err(Error::new(format!("{what}: cannot be read as JSON"))))?;
    Ok(text.into())
}

fn from_js<T: DeserializeOwned>(v: JsValue, what: &str) -> Result<T, JsValue> {
    parse_json(&json_text(&v, what)?).map_err(|e| js_err(e.context(what)))
}

fn to_js<T: Serialize + ?Sized>(v: &T) -> JsValue {
    // json_compatible: None becomes null and maps become plain objects, as in the CLI's JSON.
    v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .unwrap_or(JsValue::NULL)
}

/// A plain object of these fields.
fn object(fields: &[(&str, &JsValue)]) -> JsValue {
    let out = js_sys::Object::new();
    for (k, v) in fields {
        // Setting a field of a fresh plain object cannot fail.
        let _ = js_sys::Reflect::set(&out, &JsValue::from_str(k), v);
    }
    out.into()
}

fn params_from(v: JsValue) -> Result<Params, JsValue> {
    if v.is_undefined() || v.is_null() {
        return Ok(Params::default());
    }
    let p: Params = from_js(v, "params")?;
    p.validate().map_err(|e| js_err(e.context("params")))?;
    Ok(p)
}

fn seed_from(v: Option<f64>) -> Result<Option<u64>, JsValue> {
    v.map(seed_from_f64).transpose().map_err(js_err)
}

/// Runs when the module is instantiated (wasm-bindgen's start); public so that a harness that
/// does not instantiate it that way (wasm-bindgen-test) can run it first.
#[wasm_bindgen(start)]
pub fn start() {
    // KML coordinates (and the built-in missions, read from ArduSim's KML) are read by
    // JavaScript's own decimal reader: see `scenario::kml`.
    crate::scenario::kml::set_number_reader(js_sys::parse_float);
    // The core never panics on any input; if it ever did, say so in the console, on one line
    // (the page then shows its own message with a reset button).
    std::panic::set_hook(Box::new(|info| {
        web_sys::console::error_1(&format!("dffp internal error: {info}").into());
    }));
}

/// Armed by [`arm_trap`]: the next `Sim.step` traps.
static TRAP: AtomicBool = AtomicBool::new(false);

/// For the end-to-end test of the crash screen only (not part of the API): the next call to
/// `Sim.step` panics, which aborts into a WebAssembly trap as any panic in the core would.
#[doc(hidden)]
#[wasm_bindgen(js_name = __armTrap)]
pub fn arm_trap() {
    TRAP.store(true, Ordering::Relaxed);
}

#[allow(clippy::panic)]
#[cold]
fn trap() -> ! {
    panic!("the test trap (__armTrap) went off")
}

#[wasm_bindgen]
pub fn version() -> String {
    crate::VERSION.to_string()
}

/// A scenario object: a built-in name, or `random` with `drones`, `seed` and `area` (`"ardusim"`
/// or `"auto"`) or `density` (drones per km²), resolved as the CLI resolves it.
#[wasm_bindgen(js_name = getScenario)]
pub fn get_scenario(
    name: &str,
    drones: Option<u32>,
    seed: Option<f64>,
    area: Option<String>,
    density: Option<f64>,
) -> Result<JsValue, JsValue> {
    let seed = seed_from(seed)?.unwrap_or(crate::scenario::random::DEFAULT_SEED);
    let area = Area::of(area.as_deref(), density).map_err(js_err)?;
    let s = resolve(
        &ScenarioSource::Name(name.to_string()),
        drones.map(|d| d as usize),
        area,
        seed,
    )
    .map_err(js_err)?;
    Ok(to_js(&s))
}

/// A scenario from a `dffp-scenario/1` JSON file's text (a file the user opened or dropped),
/// exactly as `dffp run --scenario FILE.json` reads it.
#[wasm_bindgen(js_name = scenarioFromJsonFile)]
pub fn scenario_from_json_file(file_name: &str, text: &str) -> Result<JsValue, JsValue> {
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
/// parser (www/src/io/kml.ts): the same projection and names as `dffp run --scenario FILE.kml`.
#[wasm_bindgen(js_name = scenarioFromPlacemarks)]
pub fn scenario_from_placemarks(file_name: &str, placemarks: JsValue) -> Result<JsValue, JsValue> {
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
pub fn check_scenario(scenario: JsValue) -> Result<JsValue, JsValue> {
    let s: Scenario = from_js(scenario, "scenario")?;
    s.validate().map_err(|e| js_err(e.context("scenario")))?;
    Ok(to_js(&s))
}

/// Checks a parameters object and returns it with its defaults filled in.
#[wasm_bindgen(js_name = checkParams)]
pub fn check_params(params: JsValue) -> Result<JsValue, JsValue> {
    params_from(params).map(|p| to_js(&p))
}

/// One iso-line of the D-FFP field for `params`, in the drone's frame (x right, y forward, m),
/// flattened as [x0, y0, x1, y1, ...]; at most 4096 samples whatever is asked.
#[wasm_bindgen(js_name = isoLine)]
pub fn iso_line_js(level: f64, params: JsValue, samples: u32) -> Result<Vec<f64>, JsValue> {
    let p = params_from(params)?;
    Ok(iso_line(level, &p.dffp, samples.min(4096) as usize)
        .into_iter()
        .flatten()
        .collect())
}

/// The law's curves for the plots: D-FFP's lobe F(theta) and both gamma(d), sampled by the
/// core's own functions (`samples` points each, at most 2048), as a flat record (`LAW` in the
/// generated types).
#[wasm_bindgen(js_name = lawCurves)]
pub fn law_curves_js(params: JsValue, samples: u32) -> Result<Vec<f64>, JsValue> {
    let p = params_from(params)?;
    Ok(law_curves(&p, samples.clamp(8, 2048) as usize))
}

/// `dffp run --json` in the browser: the same object, the same numbers.
#[wasm_bindgen]
pub fn run(request: JsValue) -> Result<JsValue, JsValue> {
    let r = parse_request(&json_text(&request, "run")?).map_err(js_err)?;
    r.execute().map(|rep| to_js(&rep)).map_err(js_err)
}

/// The no-avoidance run of a scenario object: `{time_s, conflicts}` (time null if even that
/// does not complete).
#[wasm_bindgen(js_name = baseline)]
pub fn baseline_js(scenario: JsValue, params: JsValue, seed: f64) -> Result<JsValue, JsValue> {
    let s: Scenario = from_js(scenario, "scenario")?;
    let p = params_from(params)?;
    let seed = seed_from_f64(seed).map_err(js_err)?;
    baseline(&s, &p, seed).map(|b| to_js(&b)).map_err(js_err)
}

/// `dffp.run`'s request flown (`result` is `dffp run --json`'s object, with its own baseline)
/// with its runs CSV records (`csv`, UTF-8 bytes: the page decodes them): the lab's runs export.
#[wasm_bindgen(js_name = runRecords)]
pub fn run_records(request: JsValue) -> Result<JsValue, JsValue> {
    let r = parse_request(&json_text(&request, "run")?)
        .and_then(|q| q.resolve())
        .map_err(js_err)?;
    let report = crate::sim::run(&r.scenario, r.protocol, &r.params, r.seed).map_err(js_err)?;
    let csv = export::runs_record_bytes(&[(&report, &r.params)]);
    Ok(object(&[
        ("result", &to_js(&report)),
        ("csv", &js_sys::Uint8Array::from(csv.as_slice()).into()),
    ]))
}

/// `params` with a sweep setting's four D-FFP values (`Setting::apply`; the values in
/// `GRID_AXES` order): what a sweep row's runs flew, to open one in the lab or load its setting
/// into the sliders.
#[wasm_bindgen(js_name = applySetting)]
pub fn apply_setting(params: JsValue, setting: Vec<f64>) -> Result<JsValue, JsValue> {
    let p = params_from(params)?;
    let s = Setting::from_values(&setting).map_err(js_err)?;
    Ok(to_js(&s.apply(&p)))
}

/// An experiment (table 5.1, table 5.2, a sweep) as the core plans it, from the options object
/// of `dffp.table(opts)`, `dffp.random(opts)` and `dffp.sweep(opts)`, checked with the command
/// line's rules and messages. The page makes one in the main thread for its size and, at the
/// end, the assembly of the parts; each worker job makes its own from the same options and
/// flies some of its units.
///
/// A part crosses from a worker as `{items, csv, keys}`: its results (runs, cells or rows, as
/// `dffp run --json` and `--seeds` print them), each one's runs CSV records (UTF-8 bytes), and
/// per result [`KEY_WIDTH`] numbers, for a sweep row the figures its ranking reads (safe 1 or 0,
/// total overhead or NaN, runs). The assembly reads only those numbers: the results themselves
/// are placed into the output as they came, never read back into the core.
#[wasm_bindgen]
#[derive(Debug)]
pub struct Experiment {
    plan: Plan,
}

/// Numbers per result in a part's `keys`.
const KEY_WIDTH: usize = 3;

/// A result a worker sent, by its place among all the parts' results; the assembled object
/// holds a null where it goes, which [`place`] fills.
#[derive(Debug, Clone, Copy)]
struct Sent {
    at: u32,
    key: (bool, Option<f64>),
    runs: usize,
}

impl Serialize for Sent {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_unit()
    }
}

impl Ranked for Sent {
    fn rank_key(&self) -> (bool, Option<f64>) {
        self.key
    }

    fn runs(&self) -> usize {
        self.runs
    }
}

/// `output` with its results in place: the one list of nulls in it (the whole object for plain
/// runs) becomes `results` in that order.
fn place(output: JsValue, results: js_sys::Array) -> Result<JsValue, JsValue> {
    if output.is_array() {
        return Ok(results.into());
    }
    let n = results.length();
    for entry in js_sys::Object::entries(&js_sys::Object::from(output.clone())).iter() {
        let pair = js_sys::Array::from(&entry);
        let list = pair.get(1);
        let nulls = list.is_array() && {
            let l = js_sys::Array::from(&list);
            l.length() == n && l.iter().all(|v| v.is_null())
        };
        if nulls {
            js_sys::Reflect::set(&output, &pair.get(0), &results)
                .map_err(|_| js_err(Error::new("experiment: cannot place the results")))?;
            return Ok(output);
        }
    }
    Err(js_err(Error::new("experiment: no place for the results")))
}

#[wasm_bindgen]
impl Experiment {
    /// `kind`: `table`, `random` or `sweep`; `options`: `{params, seed, seeds, drones, grid,
    /// protocols}` (any left out), as `Plan::new` reads them. A bad one throws the core's
    /// message after the kind (`table: seeds: must be ...`).
    #[wasm_bindgen(constructor)]
    pub fn new(kind: &str, options: JsValue) -> Result<Experiment, JsValue> {
        let k = Kind::parse(kind).map_err(js_err)?;
        let opts: Options = if options.is_undefined() || options.is_null() {
            Options::default()
        } else {
            from_js(options, kind)?
        };
        Plan::new(k, &opts)
            .map(|plan| Experiment { plan })
            .map_err(|e| js_err(e.context(kind)))
    }

    /// What it flies and how much of it (`PlanSize`).
    pub fn size(&self) -> JsValue {
        to_js(&self.plan.size())
    }

    /// The parameters it flies, defaults filled in (a sweep's, before each setting's).
    pub fn params(&self) -> JsValue {
        to_js(&self.plan.params)
    }

    /// The sweep's no-avoidance baselines (`Plan::baselines`), flown once for every unit: per
    /// mission and seed the time (NaN when it did not complete) and the conflicts. Empty for the
    /// tables.
    pub fn baselines(&self) -> Result<Vec<f64>, JsValue> {
        let mut out = Vec::new();
        for b in self.plan.baselines().map_err(js_err)?.iter().flatten() {
            out.extend([b.time_s.unwrap_or(f64::NAN), b.conflicts as f64]);
        }
        Ok(out)
    }

    /// Flies units `from..to` (one thread: a worker has no others) against `baselines` from
    /// [`Experiment::baselines`]; returns the part, `{items, csv, keys}`.
    #[wasm_bindgen(js_name = runUnits)]
    pub fn run_units(&self, from: u32, to: u32, baselines: Vec<f64>) -> Result<JsValue, JsValue> {
        let mut flat = Vec::new();
        for b in baselines.chunks_exact(2) {
            if let [t, c] = *b {
                flat.push(Baseline {
                    time_s: t.is_finite().then_some(t),
                    conflicts: c as u64,
                });
            }
        }
        let baselines: Vec<Vec<Baseline>> = flat
            .chunks(self.plan.seeds.len().max(1))
            .map(<[_]>::to_vec)
            .collect();
        let part = self
            .plan
            .run_units(from as usize, to as usize, &baselines, 1)
            .map_err(js_err)?;
        let csv = js_sys::Array::new();
        for r in export::part_records(&part, &self.plan.params) {
            csv.push(&js_sys::Uint8Array::from(r.as_slice()));
        }
        let mut keys = vec![0.0; KEY_WIDTH * csv.length() as usize];
        if let Part::Rows(rows) = &part {
            for (row, k) in rows.iter().zip(keys.chunks_exact_mut(KEY_WIDTH)) {
                let (safe, total) = row.rank_key();
                k.copy_from_slice(&[
                    if safe { 1.0 } else { 0.0 },
                    total.unwrap_or(f64::NAN),
                    row.runs.len() as f64,
                ]);
            }
        }
        Ok(object(&[
            ("items", &to_js(&part)),
            ("csv", &csv.into()),
            ("keys", &js_sys::Float64Array::from(keys.as_slice()).into()),
        ]))
    }

    /// The result from every unit's part, in unit order (`Plan::assemble`): `{output, order}`,
    /// the command line's `--json` object (a sweep ranked) and where each of the parts' results
    /// went, by its place among them all (the runs CSV follows that order).
    pub fn assemble(&self, parts: Vec<JsValue>, wall_time_s: f64) -> Result<JsValue, JsValue> {
        let all = js_sys::Array::new();
        let mut sent: Vec<Part<Sent, Sent, Sent>> = Vec::with_capacity(parts.len());
        for part in &parts {
            let get =
                |k: &str| js_sys::Reflect::get(part, &JsValue::from_str(k)).unwrap_or_default();
            let items = js_sys::Array::from(&get("items"));
            let keys = js_sys::Float64Array::new(&get("keys")).to_vec();
            if keys.len() != KEY_WIDTH * items.length() as usize {
                return Err(js_err(Error::field("part", "one set of keys per result")));
            }
            let mut results = Vec::with_capacity(keys.len() / KEY_WIDTH);
            for (item, k) in items.iter().zip(keys.chunks_exact(KEY_WIDTH)) {
                if let [safe, total, runs] = *k {
                    results.push(Sent {
                        at: all.push(&item) - 1,
                        key: (safe == 1.0, total.is_finite().then_some(total)),
                        runs: runs as usize,
                    });
                }
            }
            sent.push(match self.plan.kind {
                Kind::Sweep => Part::Rows(results),
                _ if self.plan.seeded => Part::Seeded(results),
                _ => Part::Runs(results),
            });
        }
        let output = self.plan.assemble(sent, wall_time_s).map_err(js_err)?;
        let order: Vec<u32> = match &output {
            Output::Runs(v) => v.iter().map(|s| s.at).collect(),
            Output::Seeded(s) => s.cells.iter().map(|s| s.at).collect(),
            Output::Sweep(s) => s.ranked.iter().map(|s| s.at).collect(),
        };
        let results: js_sys::Array = order.iter().map(|&k| all.get(k)).collect();
        Ok(object(&[
            ("output", &place(to_js(&output), results)?),
            ("order", &js_sys::Uint32Array::from(order.as_slice()).into()),
        ]))
    }
}

/// `dffp run --trajectory`'s CSV for a `dffp.run` request, one row every `every_s` (header
/// included; the page joins the panes' files under one header), as UTF-8 bytes.
#[wasm_bindgen(js_name = trajectoryCsv)]
pub fn trajectory_csv(request: JsValue, every_s: f64) -> Result<Vec<u8>, JsValue> {
    let r = parse_request(&json_text(&request, "run")?)
        .and_then(|q| q.resolve())
        .map_err(js_err)?;
    let mut sheet = export::TrajectorySheet::new();
    crate::World::new(&r.scenario, r.protocol, &r.params, r.seed)
        .and_then(|mut w| w.run_sampled(every_s, |w| sheet.add(w)))
        .map_err(js_err)?;
    Ok(sheet.into_bytes())
}

/// A live simulation for one pane, recorded (step back, scrub, key moments).
#[wasm_bindgen]
#[derive(Debug)]
pub struct Sim {
    run: Timeline,
    buf: Vec<f64>,
    field: Vec<f32>,
}

fn tick_from(v: f64) -> Result<u64, JsValue> {
    // 9e15 is below 2^53: every whole number up to it is exact.
    if (0.0..=9.0e15).contains(&v) && v.fract() == 0.0 {
        Ok(v as u64)
    } else {
        Err(js_err(Error::field(
            "tick",
            format!("must be a whole number of physics steps from 0 (got {v})"),
        )))
    }
}

#[wasm_bindgen]
impl Sim {
    /// `scenario`: a scenario object or a name (`random` with `drones`); `protocol`: none, ffp
    /// or dffp; `seed`: a whole number from 0 to 2^53 - 1. Resolved exactly as `dffp run`
    /// resolves its arguments: by name, a built-in or random mission is the command line's to
    /// the bit (an object's numbers cross as JSON text, which may round a 17-digit number).
    #[wasm_bindgen(constructor)]
    pub fn new(
        scenario: JsValue,
        protocol: &str,
        params: JsValue,
        seed: f64,
        drones: Option<u32>,
    ) -> Result<Sim, JsValue> {
        let source: ScenarioSource = from_js(scenario, "scenario")?;
        let params = params_from(params)?;
        let seed = seed_from(Some(seed))?;
        let drones = drones.map(|d| d as usize);
        let protocol = Protocol::parse(protocol).map_err(js_err)?;
        let r = resolve_run(&source, protocol, Some(params), seed, drones, None).map_err(js_err)?;
        let run = Timeline::new(&r.scenario, r.protocol, &r.params, r.seed).map_err(js_err)?;
        let mut sim = Sim {
            run,
            buf: Vec::new(),
            field: Vec::new(),
        };
        sim.refresh();
        Ok(sim)
    }

    /// Advances `n` physics steps (0.02 s each by default), stopping at the end of the run.
    pub fn step(&mut self, n: u32) {
        if TRAP.swap(false, Ordering::Relaxed) {
            trap();
        }
        for _ in 0..n {
            if self.run.world().done() {
                break;
            }
            self.run.step();
        }
    }

    /// Advances `n` physics steps even past the end (a drag after the mission ended).
    #[wasm_bindgen(js_name = stepAlways)]
    pub fn step_always(&mut self, n: u32) {
        for _ in 0..n {
            self.run.step();
        }
    }

    /// Goes to physics step `tick` of the recorded run (replaying it; past the furthest step
    /// recorded, the run goes on until then or its end). Returns the step reached.
    pub fn seek(&mut self, tick: f64) -> Result<f64, JsValue> {
        Ok(self.run.seek(tick_from(tick)?) as f64)
    }

    /// Physics steps taken.
    pub fn tick(&self) -> f64 {
        self.run.world().tick() as f64
    }

    /// The furthest physics step recorded (the time slider's end).
    pub fn horizon(&self) -> f64 {
        self.run.horizon() as f64
    }

    /// Drone `i`'s last control step taken apart, as a flat record (`INSPECT_HEAD`, then
    /// `INSPECT_ROW` per obstacle, in the generated types; www/src/model/inspect.ts rebuilds the
    /// `Inspection` object), or an empty array when it has none to show.
    pub fn inspect(&mut self, i: u32) -> Result<Vec<f64>, JsValue> {
        self.run
            .world_mut()
            .inspect_flat(i as usize)
            .map_err(js_err)
    }

    /// Writes the state of every drone into the buffer at [`Sim::state_ptr`].
    pub fn refresh(&mut self) {
        self.run.world().write_state(&mut self.buf);
    }

    /// Where the state buffer starts in WASM memory (bytes); valid until the next call into the core.
    #[wasm_bindgen(js_name = statePtr)]
    pub fn state_ptr(&self) -> *const f64 {
        self.buf.as_ptr()
    }

    /// Fills the field map's buffer (at [`Sim::field_ptr`], `nx` x `ny` f32, row j northward)
    /// with |repulsion|, m/s, over the grid with west and south edges (x0, y0) m and cells of
    /// `cell` m, for the test drone in the place of `drone` (none: one outside the scenario),
    /// its `heading` (rad) and altitude `z` (m) when given (see `sim::field_map`). Returns the
    /// test drone and what it heard as a flat record (`FIELD_HEAD`, then `FIELD_ROW` per obstacle,
    /// in the generated types): with a cell's centre, its `dffp step` input.
    #[wasm_bindgen(js_name = fieldMap)]
    #[allow(clippy::too_many_arguments)]
    pub fn field_map(
        &mut self,
        x0: f64,
        y0: f64,
        cell: f64,
        nx: u32,
        ny: u32,
        drone: Option<u32>,
        heading: Option<f64>,
        z: Option<f64>,
    ) -> Result<Vec<f64>, JsValue> {
        let probe = FieldProbe {
            drone: drone.map(|i| i as usize),
            heading,
            z,
        };
        let made = self
            .run
            .world()
            .field_map(
                x0,
                y0,
                cell,
                nx as usize,
                ny as usize,
                probe,
                &mut self.field,
            )
            .map_err(js_err)?;
        Ok(made.flat())
    }

    /// Where the field map's buffer starts in WASM memory (bytes); valid until the next call
    /// into the core.
    #[wasm_bindgen(js_name = fieldPtr)]
    pub fn field_ptr(&self) -> *const f32 {
        self.field.as_ptr()
    }

    /// Cells in the field map's buffer.
    #[wasm_bindgen(js_name = fieldLen)]
    pub fn field_len(&self) -> usize {
        self.field.len()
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
        self.run.world().time_s()
    }

    /// The physics step, s.
    pub fn dt(&self) -> f64 {
        self.run.world().params().drone.physics_dt_s
    }

    /// Every drone is down or hovering at its end, or the time limit passed.
    pub fn done(&self) -> bool {
        self.run.world().done()
    }

    #[wasm_bindgen(js_name = droneCount)]
    pub fn drone_count(&self) -> u32 {
        self.run.world().drones().len() as u32
    }

    /// The scenario object being flown.
    pub fn scenario(&self) -> JsValue {
        to_js(self.run.world().scenario())
    }

    /// Holds drone `i` at (x, y) m, at its altitude (the drag in the plan view).
    pub fn hold(&mut self, i: u32, x: f64, y: f64) -> Result<(), JsValue> {
        self.run.hold(i as usize, x, y).map_err(js_err)
    }

    /// Holds drone `i` at (x, y, z) m (the drag in the side view sets the altitude too).
    #[wasm_bindgen(js_name = holdAt)]
    pub fn hold_at(&mut self, i: u32, x: f64, y: f64, z: f64) -> Result<(), JsValue> {
        self.run.hold_at(i as usize, x, y, z).map_err(js_err)
    }

    /// Lets go of drone `i`.
    pub fn release(&mut self, i: u32) {
        self.run.release(i as usize);
    }

    /// New parameters, live.
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(&mut self, params: JsValue) -> Result<(), JsValue> {
        let p = params_from(params)?;
        self.run.set_params(&p).map_err(js_err)
    }

    /// The run's report so far (as `dffp run --json`), with the baseline's time and conflicts.
    pub fn report(&self, baseline_time: Option<f64>, baseline_conflicts: Option<f64>) -> JsValue {
        let b = baseline_time.map(|t| Baseline {
            time_s: Some(t),
            conflicts: baseline_conflicts.unwrap_or(0.0).max(0.0) as u64,
        });
        to_js(&self.run.world().report(b.as_ref()))
    }

    /// BlueSky's live counts: `[pairs in conflict at the last detection, pairs in LoS now]`.
    #[wasm_bindgen(js_name = liveCounts)]
    pub fn live_counts(&self) -> Vec<f64> {
        vec![
            self.run.world().conflicts().now() as f64,
            self.run.world().los().now() as f64,
        ]
    }
}
