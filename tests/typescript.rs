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

use dffp::experiments::sweep::{Setting, SweepGrid, SweepResult, SweepRow};
use dffp::metrics::stalls::Ended;
use dffp::params::{
    CommsParams, ControlParams, DffpParams, DroneParams, FfpParams, MetricsParams, ParamInfo,
    Params,
};
use dffp::scenario::builtin::ScenarioInfo;
use dffp::scenario::{DroneSpec, Scenario};
use dffp::sim::{frame, DroneReport, RunReport, StallReport, Status};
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
        decl::<ParamInfo>(&cfg),
        decl::<Scenario>(&cfg),
        decl::<DroneSpec>(&cfg),
        decl::<ScenarioInfo>(&cfg),
        decl::<RunReport>(&cfg),
        decl::<DroneReport>(&cfg),
        decl::<StallReport>(&cfg),
        decl::<Ended>(&cfg),
        decl::<Setting>(&cfg),
        decl::<SweepGrid>(&cfg),
        decl::<SweepRow>(&cfg),
        decl::<SweepResult>(&cfg),
    ]);
    let mut state = String::from(
        "/** Offsets into the per-frame state, `STATE.STRIDE` numbers per drone (src/sim/frame.rs). */\nexport const STATE = {\n",
    );
    state.push_str(&format!("  STRIDE: {},\n", frame::STRIDE));
    for (name, at) in frame::FIELDS {
        state.push_str(&format!("  {name}: {at},\n"));
    }
    state.push_str("} as const;");
    parts.push(state);
    let mut status =
        String::from("/** The status codes in `STATE.STATUS` (src/sim/mission.rs). */\nexport const STATUS = {\n");
    for s in Status::ALL {
        status.push_str(&format!("  {}: {},\n", s.name(), s.code()));
    }
    status.push_str("} as const;\nexport type StatusCode = (typeof STATUS)[keyof typeof STATUS];");
    parts.push(status);
    parts.join("\n\n") + "\n"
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
