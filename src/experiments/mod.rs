//! The thesis's experiments, reproduced on this model: table 5.1 (five conflicts under none,
//! FFP and D-FFP), table 5.2 (random missions) and the table 4.1 tuning sweep (324 missions).
//!
//! - [`thesis`]: the published figures, to print beside ours.
//! - [`sweep`]: the grid of D-FFP settings, run on every core, ranked; [`grid`]: a grid the user
//!   sets (a file, ranges and steps).
//! - [`stats`]: several seeds per cell (mean, spread, interval, worst case).
//! - [`plan`]: one experiment as units of work, so that the command line's threads and the
//!   page's workers split it the same way and assemble the same object.
//! - [`headline`]: table 5.1's means and headline, from one seed or several.
//! - [`thesis_tables`]: the thesis's figures as the command line prints them (one run, tables
//!   5.1, 5.2 and 4.1, with one seed or several); [`field_tables`]: the tables beyond its
//!   columns (each run's field metrics, any protocol set); `columns`: the cells both print.
//! - [`compare`]: beyond the thesis, every protocol on the canonical and hard cases and random
//!   missions over many seeds, with the field's metrics, on the design set and the held-out
//!   set (native only).
//! - [`degrade`]: every protocol's safety against one worsening channel figure at a time, as
//!   JSON, text and SVG plots (native only).
//! - `shard`: a sweep split over machines and merged back (native only).

#[cfg(not(target_arch = "wasm32"))]
pub mod compare;

#[cfg(not(target_arch = "wasm32"))]
pub mod degrade;

#[cfg(not(target_arch = "wasm32"))]
pub mod shard;

mod columns;
pub mod field_tables;
pub mod grid;
pub mod headline;
pub mod plan;
pub mod stats;
pub mod sweep;
pub mod thesis;
pub mod thesis_tables;

use crate::error::{Error, Result};
use crate::params::Params;
use crate::protocol::Protocol;
use crate::scenario::{builtin, Scenario};
use crate::sim::RunReport;
use std::sync::atomic::{AtomicUsize, Ordering};

pub(crate) use thesis::THESIS_TABLE_5_2;
pub use thesis::{ThesisRow, THESIS_TABLE_5_1};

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
    plan::Plan::single(plan::Kind::Table, params, seed)?
        .with_protocols(protocols)
        .runs(1)
}

/// The drone counts of table 5.2.
pub fn random_sizes() -> Vec<usize> {
    THESIS_TABLE_5_2.iter().map(|r| r.0).collect()
}

/// Missions flown so far by a long experiment, counted as each lands and read by whoever shows
/// progress (the command line's bar, from another thread). A plain counter: the core draws
/// nothing, and a caller that shows nothing passes a fresh one.
#[derive(Debug, Default)]
pub struct Progress(AtomicUsize);

impl Progress {
    /// `missions` more flown.
    pub fn add(&self, missions: usize) {
        self.0.fetch_add(missions, Ordering::Relaxed);
    }

    /// Missions flown so far.
    pub fn done(&self) -> usize {
        self.0.load(Ordering::Relaxed)
    }
}

/// Runs `f` for each of `0..n` on `threads` threads, in contiguous chunks; the results come back
/// in index order whatever the thread count. One thread runs here without spawning (the
/// browser's case: a worker has no threads).
pub fn parallel<T: Send>(
    n: usize,
    threads: usize,
    f: impl Fn(usize) -> Result<T> + Sync,
) -> Result<Vec<T>> {
    let threads = threads.clamp(1, n.max(1));
    if threads == 1 || cfg!(target_arch = "wasm32") {
        return (0..n).map(f).collect();
    }
    spread(n, threads, &f)
}

/// [`parallel`]'s threads: not in the WebAssembly build, where a worker has none (and the
/// thread code would cost the page 4 KB).
#[cfg(target_arch = "wasm32")]
fn spread<T: Send>(n: usize, _: usize, f: &(impl Fn(usize) -> Result<T> + Sync)) -> Result<Vec<T>> {
    (0..n).map(f).collect()
}

#[cfg(not(target_arch = "wasm32"))]
fn spread<T: Send>(
    n: usize,
    threads: usize,
    f: &(impl Fn(usize) -> Result<T> + Sync),
) -> Result<Vec<T>> {
    let chunk = n.div_ceil(threads);
    let parts: Vec<Result<Vec<T>>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..n)
            .step_by(chunk)
            .map(|from| s.spawn(move || (from..(from + chunk).min(n)).map(f).collect()))
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err(Error::new("an experiment thread failed")))
            })
            .collect()
    });
    let mut out = Vec::with_capacity(n);
    for p in parts {
        out.extend(p?);
    }
    Ok(out)
}

/// Runs `f` for each of `0..n` on `threads` threads that take the next index as each finishes
/// (a work queue: jobs of very different lengths, as a ring of 12 beside a head-on, balance
/// where [`parallel`]'s contiguous chunks would not); the results come back in index order,
/// and the first error by index is returned. Native only: the page's workers run one job each.
#[cfg(not(target_arch = "wasm32"))]
pub fn queue<T: Send>(
    n: usize,
    threads: usize,
    what: &str,
    f: impl Fn(usize) -> Result<T> + Sync,
) -> Result<Vec<T>> {
    use std::sync::Mutex;
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<T>>>> = Mutex::new((0..n).map(|_| None).collect());
    let work = || loop {
        let k = next.fetch_add(1, Ordering::Relaxed);
        if k >= n {
            break;
        }
        let r = f(k);
        if let Ok(mut all) = results.lock() {
            if let Some(slot) = all.get_mut(k) {
                *slot = Some(r);
            }
        }
    };
    let threads = threads.clamp(1, n.max(1));
    std::thread::scope(|s| {
        for _ in 1..threads {
            s.spawn(work);
        }
        work();
    });
    let results = results
        .into_inner()
        .map_err(|_| Error::new(format!("a {what} thread failed")))?;
    results
        .into_iter()
        .map(|r| r.ok_or_else(|| Error::new(format!("a {what} run is missing")))?)
        .collect()
}

/// The mean over drones of each drone's minimum separation, m (the thesis's "promedio dist. min.").
pub(crate) fn mean_min_separation(r: &RunReport) -> Option<f64> {
    let v: Vec<f64> = r.drones.iter().filter_map(|d| d.min_separation_m).collect();
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn queue_keeps_the_order_and_returns_the_first_error() {
        // Jobs of uneven length on three threads still come back in index order.
        let v = queue(50, 3, "test", |k| {
            std::thread::sleep(std::time::Duration::from_micros((k % 7) as u64 * 50));
            Ok(k * k)
        })
        .unwrap();
        assert_eq!(v, (0..50).map(|k| k * k).collect::<Vec<_>>());
        let e = queue(20, 4, "test", |k| {
            if k == 13 || k == 17 {
                Err(Error::new(format!("job {k}")))
            } else {
                Ok(k)
            }
        })
        .unwrap_err();
        assert_eq!(e.to_string(), "job 13");
        assert!(queue(0, 4, "test", Ok).unwrap().is_empty());
    }
}
