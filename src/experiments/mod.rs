//! The thesis's experiments, reproduced on this model: table 5.1 (five conflicts under none,
//! FFP and D-FFP), table 5.2 (random missions) and the table 4.1 tuning sweep (324 missions).
//!
//! - [`thesis`]: the published figures, to print beside ours.
//! - [`sweep`]: the grid of D-FFP settings, run on every core, ranked.
//! - [`text`]: the tables as the command line prints them.
//! - [`compare`]: beyond the thesis, every protocol on the canonical and hard cases and random
//!   missions over many seeds, with the field's metrics (native only).
//! - `shard`: a sweep split over machines and merged back (native only).

#[cfg(not(target_arch = "wasm32"))]
pub mod compare;

#[cfg(not(target_arch = "wasm32"))]
pub mod shard;
pub mod sweep;
pub mod tables;
pub mod text;
pub mod thesis;

use crate::error::{Error, Result};
use crate::params::Params;
use crate::protocol::Protocol;
use crate::scenario::{builtin, random, Scenario};
use crate::sim::{baseline, run_with_baseline, RunReport};

pub use thesis::{ThesisRow, THESIS_TABLE_5_1, THESIS_TABLE_5_2};

/// The five canonical scenarios, in the thesis's order.
pub const CANONICAL: [&str; 5] = ["CR90", "SD45", "OD45", "HO", "TO"];

/// A built-in scenario the experiments name.
pub(crate) fn canonical(name: &str) -> Result<Scenario> {
    builtin(name).ok_or_else(|| Error::field("scenario", format!("no built-in \"{name}\"")))
}

/// Table 5.1 on this model: for each canonical scenario, runs under none, FFP and D-FFP.
pub fn table(params: &Params, seed: u64) -> Result<Vec<RunReport>> {
    table_of(params, seed, &[Protocol::Ffp, Protocol::Dffp])
}

/// Table 5.1 with any protocols: for each canonical scenario the `none` run, then one run per
/// protocol of `protocols` (in that order; `none` there is not flown twice).
pub fn table_of(params: &Params, seed: u64, protocols: &[Protocol]) -> Result<Vec<RunReport>> {
    let mut out = Vec::new();
    for name in CANONICAL {
        let s = canonical(name)?;
        let base = baseline(&s, params, seed)?;
        out.push(run_with_baseline(&s, Protocol::None, params, seed, &base)?);
        for &p in protocols.iter().filter(|&&p| p != Protocol::None) {
            out.push(run_with_baseline(&s, p, params, seed, &base)?);
        }
    }
    Ok(out)
}

/// The drone counts of table 5.2.
pub fn random_sizes() -> impl Iterator<Item = usize> {
    THESIS_TABLE_5_2.iter().map(|r| r.0)
}

/// Table 5.2 on this model: D-FFP random missions of 10, 25 and 50 drones from one seed.
pub fn random_table(params: &Params, seed: u64) -> Result<Vec<RunReport>> {
    random_table_of(params, seed, &[Protocol::Dffp])
}

/// Table 5.2 with any protocols: for each size, one run per protocol, in that order.
pub fn random_table_of(
    params: &Params,
    seed: u64,
    protocols: &[Protocol],
) -> Result<Vec<RunReport>> {
    let mut out = Vec::new();
    for n in random_sizes() {
        let s = random::generate(n, seed)?;
        let base = baseline(&s, params, seed)?;
        for &p in protocols {
            out.push(run_with_baseline(&s, p, params, seed, &base)?);
        }
    }
    Ok(out)
}

/// The mean over drones of each drone's minimum separation, m (the thesis's "promedio dist. min.").
pub fn mean_min_separation(r: &RunReport) -> Option<f64> {
    let v: Vec<f64> = r.drones.iter().filter_map(|d| d.min_separation_m).collect();
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}
