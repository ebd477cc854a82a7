//! The front end's types come from the Rust definitions: this test writes them (with
//! `DFFP_WRITE_TYPES=1`, which `npm run gen-types` sets) or fails when the committed file is
//! stale, so a field renamed in Rust breaks `tsc` instead of the page.
#![cfg(not(target_arch = "wasm32"))]
// Test code: a panic is how a test fails.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

use dffp::error::Problem;
use dffp::experiments::grid::{Axis, GridSpec, Range, GRID_FORMAT, MAX_AXIS_VALUES};
use dffp::experiments::headline::{thesis_figures, ThesisFigures};
use dffp::experiments::plan::{Kind, Output, PlanSize, MAX_SIZES};
use dffp::experiments::stats::{
    CellStats, CellSummary, SeededResult, Summary, INTERVAL, MAX_SEEDS, NUMERIC_FIELDS,
};
use dffp::experiments::sweep::{
    Setting, SweepGrid, SweepResult, SweepRow, SweepStats, AXES, MAX_SETTINGS, SWEEP_MISSIONS,
};
use dffp::experiments::thesis::ThesisRow;
use dffp::experiments::{random_sizes, CANONICAL};
use dffp::export::{runs_header_line, TRAJECTORY_EVERY_S};
use dffp::metrics::stalls::Ended;
use dffp::metrics::Zone;
use dffp::params::preset::ChannelPreset;
use dffp::params::{slider_params, PATHS};
use dffp::params::{
    ArduSimParams, CommsParams, ControlParams, DffpParams, DroneParams, FfpParams, MetricsParams,
    OrcaParams, ParamInfo, Params, SdffpParams, TrackerParams,
};
use dffp::protocol::explain::{Catch, Explanation, ObstacleTerm};
use dffp::protocol::VirtualLimits;
use dffp::scenario::builtin::catalog;
use dffp::scenario::builtin::ScenarioInfo;
use dffp::scenario::random::DEFAULT_SEED;
use dffp::scenario::{DroneSpec, Scenario, MAX_PAGE_DRONES};
use dffp::sim::inspect::{HeardBeacon, Inspection, Tracked};
use dffp::sim::{frame, Baseline, DroneReport, RunReport, StallReport, Status};
use dffp::step::{OtherInput, SelfInput, StepInput, StepOutput};
use std::path::Path;
use ts_rs::{Config, TS};

const FILE: &str = "www/src/generated/core.ts";

fn decl<T: TS>(cfg: &Config) -> String {
    let mut d = String::new();
    if let Some(doc) = T::docs() {
        d.push_str(&doc);
    }
    d.push_str("export ");
    d.push_str(&T::decl(cfg));
    d
}

fn generated() -> String {
    let cfg = Config::default();
    let mut parts = vec![
        "// Generated from the Rust core by tests/typescript.rs (`npm run gen-types`); do not edit.\n// A type or offset renamed in Rust changes this file, and `tsc` then points at every use.".to_string(),
    ];
    parts.extend([
        decl::<Params>(&cfg),
        decl::<FfpParams>(&cfg),
        decl::<DffpParams>(&cfg),
        decl::<ControlParams>(&cfg),
        decl::<DroneParams>(&cfg),
        decl::<CommsParams>(&cfg),
        decl::<MetricsParams>(&cfg),
        decl::<SdffpParams>(&cfg),
        decl::<OrcaParams>(&cfg),
        decl::<TrackerParams>(&cfg),
        decl::<ArduSimParams>(&cfg),
        decl::<ParamInfo>(&cfg),
        decl::<Scenario>(&cfg),
        decl::<DroneSpec>(&cfg),
        decl::<ScenarioInfo>(&cfg),
        decl::<RunReport>(&cfg),
        decl::<DroneReport>(&cfg),
        decl::<Baseline>(&cfg),
        decl::<StallReport>(&cfg),
        decl::<Ended>(&cfg),
        decl::<Setting>(&cfg),
        decl::<SweepGrid>(&cfg),
        decl::<SweepRow>(&cfg),
        decl::<SweepResult>(&cfg),
        decl::<Status>(&cfg),
        decl::<dffp::Protocol>(&cfg),
        decl::<Inspection>(&cfg),
        decl::<HeardBeacon>(&cfg),
        decl::<Tracked>(&cfg),
        decl::<Zone>(&cfg),
        decl::<StepInput>(&cfg),
        decl::<SelfInput>(&cfg),
        decl::<OtherInput>(&cfg),
        decl::<StepOutput>(&cfg),
        decl::<Explanation>(&cfg),
        decl::<ObstacleTerm>(&cfg),
        decl::<Catch>(&cfg),
        decl::<VirtualLimits>(&cfg),
        decl::<SweepStats>(&cfg),
        decl::<Summary>(&cfg),
        decl::<Problem>(&cfg),
        decl::<CellSummary>(&cfg),
        decl::<CellStats>(&cfg),
        decl::<SeededResult>(&cfg),
        decl::<Output>(&cfg),
        decl::<Kind>(&cfg),
        decl::<PlanSize>(&cfg),
        decl::<GridSpec>(&cfg),
        decl::<Axis>(&cfg),
        decl::<Range>(&cfg),
        decl::<ThesisRow>(&cfg),
        decl::<ThesisFigures>(&cfg),
    ]);
    parts.push(constants());
    let mut state = String::from(
        "/** Offsets into the per-frame state, `STATE.STRIDE` numbers per drone (src/sim/frame.rs). */\nexport const STATE = {\n",
    );
    state.push_str(&format!("  STRIDE: {},\n", frame::STRIDE));
    for (name, at) in frame::FIELDS {
        state.push_str(&format!("  {name}: {at},\n"));
    }
    state.push_str("} as const;");
    parts.push(state);
    for (name, doc, fields, stride) in [
        (
            "INSPECT_HEAD",
            "The head of an inspected step's flat record (src/sim/inspect.rs `head`); `INSPECT_ROW.STRIDE` numbers per obstacle follow.",
            dffp::sim::inspect::head::FIELDS,
            dffp::sim::inspect::head::STRIDE,
        ),
        (
            "INSPECT_ROW",
            "One obstacle row of an inspected step's flat record (src/sim/inspect.rs `row`).",
            dffp::sim::inspect::row::FIELDS,
            dffp::sim::inspect::row::STRIDE,
        ),
        (
            "FIELD_HEAD",
            "The head of a field map's flat record, the test drone (src/sim/field_map.rs `head`); `FIELD_ROW.STRIDE` numbers per obstacle it heard follow.",
            dffp::sim::field_map::head::FIELDS,
            dffp::sim::field_map::head::STRIDE,
        ),
        (
            "FIELD_ROW",
            "One obstacle a field map's test drone heard (src/sim/field_map.rs `row`).",
            dffp::sim::field_map::row::FIELDS,
            dffp::sim::field_map::row::STRIDE,
        ),
        (
            "LAW",
            "The head of the law's curves' flat record (src/protocol/explain.rs `law_layout`); three curves of `N` samples follow: D-FFP's F(theta), FFP's and D-FFP's gamma(d).",
            dffp::protocol::explain::law_layout::FIELDS,
            dffp::protocol::explain::law_layout::STRIDE,
        ),
    ] {
        let mut t = format!("/** {doc} */\nexport const {name} = {{\n  STRIDE: {stride},\n");
        for (field, at) in fields {
            t.push_str(&format!("  {field}: {at},\n"));
        }
        t.push_str("} as const;");
        parts.push(t);
    }
    parts.push(format!(
        "/** The thesis's table 5.1 (ArduSim, src/experiments/thesis.rs): no-avoidance time, overheads, minimum distances (s, m). */\nexport const THESIS_TABLE_5_1 = {} as const;",
        serde_json::to_string(&dffp::experiments::thesis::THESIS_TABLE_5_1).unwrap()
    ));
    parts.push(format!(
        "/** Absent values in the flat records (src/layout.rs). */\nexport const NONE = {};",
        dffp::layout::NONE
    ));
    parts.push(format!(
        "/** `dffp step`'s flat parameter names, in the order of `INSPECT_HEAD.PARAMS` (src/step.rs). */\nexport const FLAT_NAMES = [{}] as const;",
        dffp::step::FLAT_NAMES.map(|n| format!("'{n}'")).join(", ")
    ));
    parts.push(format!(
        "/** The protocols by code, as `INSPECT_HEAD.PROTOCOL` gives it (`Protocol::ALL`). */\nexport const PROTOCOLS = [{}] as const;",
        dffp::Protocol::ALL.map(|p| format!("'{}'", p.name())).join(", ")
    ));
    parts.push(format!(
        "/** Every protocol but `none`, the no-avoidance baseline: those a table may fly besides it. */\nexport const AVOIDING_PROTOCOLS = [{}] as const;",
        dffp::Protocol::ALL
            .iter()
            .filter(|&&p| p != dffp::Protocol::None)
            .map(|p| format!("'{}'", p.name()))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    parts.push(format!(
        "/** The four D-FFP parameters a sweep varies, outermost first (src/experiments/sweep.rs `AXES`). */\nexport const GRID_AXES = [{}] as const;\nexport type GridAxis = (typeof GRID_AXES)[number];",
        AXES.map(|a| format!("'{a}'")).join(", ")
    ));
    parts.push(format!(
        "/** What caught an obstacle, by code, as `INSPECT_ROW.CATCH` gives it (`Catch::ALL`). */\nexport const CATCHES = [{}] as const;",
        Catch::ALL.map(|c| format!("'{}'", c.name())).join(", ")
    ));
    parts.push(format!(
        "/** The thesis's comparison, the lab's two panes when nothing else is asked (`Protocol::COMPARED`). */\nexport const COMPARED_PROTOCOLS = [{}] as const;",
        dffp::Protocol::COMPARED.map(|p| format!("'{}'", p.name())).join(", ")
    ));
    parts.push(format!(
        "/** The field each protocol flies, by its parameter section, or null for none (`Protocol::field`): what the lab draws round each drone. */\nexport const FIELD_SECTION = {{ {} }} as const;",
        dffp::Protocol::ALL
            .map(|p| format!("{}: {}", p.name(), p.field().map_or("null".to_string(), |f| format!("'{}'", f.name()))))
            .join(", ")
    ));
    let mut status =
        String::from("/** The status codes in `STATE.STATUS` (src/sim/mission.rs). */\nexport const STATUS = {\n");
    for s in Status::ALL {
        status.push_str(&format!("  {}: {},\n", s.name(), s.code()));
    }
    status.push_str("} as const;\nexport type StatusCode = (typeof STATUS)[keyof typeof STATUS];");
    parts.push(status);
    parts.join("\n\n") + "\n"
}

/// `export const NAME: TYPE = value;`, the value as the core serialises it.
fn constant<T: serde::Serialize>(doc: &str, name: &str, ty: &str, value: &T) -> String {
    let json = serde_json::to_string_pretty(value).unwrap();
    format!("/** {doc} */\nexport const {name}: {ty} = {json};")
}

/// Every channel preset by name, with its `comms` section.
fn channel_presets() -> Vec<serde_json::Value> {
    ChannelPreset::ALL
        .map(|c| serde_json::json!({ "name": c.name(), "comms": c.comms() }))
        .to_vec()
}

/// `NAME: "TS type" = value, "doc";` lines to constants (a macro: one line each).
macro_rules! constants {
    ($($name:ident: $ty:literal = $value:expr, $doc:literal;)*) => {
        vec![$(constant($doc, stringify!($name), $ty, &$value)),*]
    };
}

/// Constant data the page would otherwise ask the WebAssembly for (keeping it out of the
/// .wasm saves the page about 3 KB gzipped), and the experiments' fixed lists.
fn constants() -> String {
    let header = runs_header_line().unwrap();
    constants! {
        SCENARIOS: "ScenarioInfo[]" = catalog(), "The built-in scenarios (`dffp scenarios --json`).";
        DEFAULT_PARAMS: "Params" = Params::default(), "Every parameter with its default (`dffp params`).";
        SLIDERS: "ParamInfo[]" = slider_params(), "The lab's sliders.";
        THESIS: "ThesisFigures" = thesis_figures(), "The thesis's published figures.";
        CANONICAL: "string[]" = CANONICAL, "Table 5.1's scenarios, in order.";
        TABLE_5_2_SIZES: "number[]" = random_sizes(), "Table 5.2's drone counts.";
        SWEEP_MISSIONS: "string[]" = SWEEP_MISSIONS, "The sweep's missions, in order.";
        TABLE_4_1_GRID: "SweepGrid" = SweepGrid::default(), "Table 4.1's grid, the sweep's default.";
        NUMERIC_FIELDS: "string[]" = NUMERIC_FIELDS, "The numeric fields of a report that the statistics and the CSV read, in order.";
        INTERVAL: "string" = INTERVAL, "How the statistics' intervals are computed.";
        RUNS_CSV_HEADER: "string" = header, "The runs CSV's header line, as the core writes it.";
        TRAJECTORY_EVERY_S: "number" = TRAJECTORY_EVERY_S, "Seconds between two trajectory rows, by default.";
        MAX_SEEDS: "number" = MAX_SEEDS, "Most seeds per cell.";
        MAX_SETTINGS: "number" = MAX_SETTINGS, "Most settings per sweep.";
        MAX_AXIS_VALUES: "number" = MAX_AXIS_VALUES, "Most values per grid axis.";
        MAX_SIZES: "number" = MAX_SIZES, "Most drone counts per table 5.2.";
        GRID_FORMAT: "string" = GRID_FORMAT, "A grid file's format tag.";
        PARAM_PATHS: "string[]" = PATHS.as_slice(), "Every numeric parameter by its dotted path (the share link's keys).";
        DEFAULT_SEED: "number" = DEFAULT_SEED, "The seed when none is given (the command line's and the lab's).";
        MAX_PAGE_DRONES: "number" = MAX_PAGE_DRONES, "The most drones the lab page flies live.";
        CHANNEL_PRESETS: "{ name: string; comms: CommsParams }[]" = channel_presets(), "The named beacon channels (`--channel`, `ChannelPreset`), each with its `comms` section: what a channel picker loads.";
        DEFAULT_PROTOCOLS: "Record<Kind, Protocol[]>" = default_protocols(), "The protocols each experiment flies when none are chosen: the thesis's (`Kind::thesis_protocols`).";
    }
    .join("\n\n")
}

/// Each experiment's default protocols by its name, in [`Kind::ALL`] order.
fn default_protocols() -> serde_json::Map<String, serde_json::Value> {
    Kind::ALL
        .iter()
        .map(|k| {
            (
                k.name().to_string(),
                serde_json::json!(k.thesis_protocols()),
            )
        })
        .collect()
}

#[test]
fn generated_types_are_fresh() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(FILE);
    let want = generated();
    if std::env::var_os("DFFP_WRITE_TYPES").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &want).unwrap();
        return;
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "{FILE} is stale: run `npm run gen-types` (DFFP_WRITE_TYPES=1 cargo test --test typescript) and commit it"
    );
}
