//! Seeded random missions (thesis table 5.2, ArduSim magnetics' `randomPath`): each drone has a
//! start and an end drawn uniformly in ArduSim's random area, starts at least 15 m apart, each
//! end more than 200 m from its start, all at 40 m.

use super::kml::{project, FLIGHT_ALTITUDE_M};
use super::{DroneSpec, Scenario, DEFAULT_TIME_LIMIT_S, MAX_DRONES, SCENARIO_FORMAT};
use crate::error::{Error, Result};
use crate::rng::{uniform, Purpose, Streams};
use crate::spatial::Grid;

/// ArduSim magnetics' random area, degrees: (SW lat, SW lon, NE lat, NE lon).
pub const AREA_DEG: (f64, f64, f64, f64) = (39.47, -0.34, 39.4825, -0.33087);
/// Least distance between two starts, m (ArduSim keeps take-off spots apart).
pub const MIN_START_SPACING_M: f64 = 15.0;
/// An end is more than this from its start, m: magnetics' `minFlightDistance`.
pub const MIN_FLIGHT_DISTANCE_M: f64 = 200.0;
/// Drones in a random mission when none is asked for (the thesis's smallest case).
pub const DEFAULT_DRONES: usize = 10;
/// Up to this many drones use ArduSim's area as it is; beyond, the area grows with N so that
/// 15 m start spacing stays possible (10,000 drones do not fit 15 m apart in 1.09 km^2).
pub const AREA_DRONES: usize = 1000;
/// The seed of the published-style tables when none is given: magnetics.properties' `seed`.
pub const DEFAULT_SEED: u64 = 5;

/// The random area's size, m (east-west, north-south): about 784 by 1390.
pub fn area_m() -> (f64, f64) {
    let (s, w, n, e) = AREA_DEG;
    let (lat0, lon0) = ((s + n) / 2.0, (w + e) / 2.0);
    let (x0, y0) = project(w, s, lon0, lat0);
    let (x1, y1) = project(e, n, lon0, lat0);
    (x1 - x0, y1 - y0)
}

/// A random mission of `n` drones from `seed`, centred on the origin.
pub fn generate(n: usize, seed: u64) -> Result<Scenario> {
    if n == 0 {
        return Err(Error::field(
            "drones",
            "a random mission needs at least 1 drone (got 0)",
        ));
    }
    if n > MAX_DRONES {
        return Err(Error::field(
            "drones",
            format!("at most {MAX_DRONES} drones (got {n})"),
        ));
    }
    let (w0, h0) = area_m();
    let grow = if n > AREA_DRONES {
        (n as f64 / AREA_DRONES as f64).sqrt()
    } else {
        1.0
    };
    let (w, h) = (w0 * grow, h0 * grow);
    let mut streams = Streams::new(seed, Purpose::Mission);
    let rng = streams.sequential();
    let mut draw = || ((uniform(rng) - 0.5) * w, (uniform(rng) - 0.5) * h);
    let mut starts: Vec<(f64, f64)> = Vec::with_capacity(n);
    let mut grid = Grid::default();
    let mut near = Vec::new();
    let mut drones = Vec::with_capacity(n);
    for i in 0..n {
        // Rebuilding the grid every 64 starts keeps the spacing check cheap; the rest are checked directly.
        if i % 64 == 0 {
            let pts: Vec<(u32, f64, f64)> = starts
                .iter()
                .enumerate()
                .map(|(k, p)| (k as u32, p.0, p.1))
                .collect();
            grid.build(&pts, MIN_START_SPACING_M * 4.0);
        }
        let indexed = i - i % 64;
        let mut start = None;
        for _ in 0..10_000 {
            let (x, y) = draw();
            near.clear();
            grid.query(x, y, MIN_START_SPACING_M, &mut near);
            let close = |p: &(f64, f64)| {
                ((p.0 - x).powi(2) + (p.1 - y).powi(2)).sqrt() < MIN_START_SPACING_M
            };
            if near
                .iter()
                .filter_map(|&k| starts.get(k as usize))
                .any(close)
                || starts.iter().skip(indexed).any(close)
            {
                continue;
            }
            start = Some((x, y));
            break;
        }
        let Some((sx, sy)) = start else {
            return Err(Error::field(
                "drones",
                format!("could not place {n} starts 15 m apart"),
            ));
        };
        starts.push((sx, sy));
        let end = loop {
            let (x, y) = draw();
            if ((x - sx).powi(2) + (y - sy).powi(2)).sqrt() > MIN_FLIGHT_DISTANCE_M {
                break (x, y);
            }
        };
        drones.push(DroneSpec {
            id: format!("uav{}", i + 1),
            route: vec![
                [sx, sy, FLIGHT_ALTITUDE_M],
                [end.0, end.1, FLIGHT_ALTITUDE_M],
            ],
            avoids: true,
            depart_s: 0.0,
            land: true,
        });
    }
    let s = Scenario {
        format: SCENARIO_FORMAT.into(),
        name: format!("random-{n}"),
        description: format!(
            "{n} drones with random routes in a {w:.0} m x {h:.0} m area, seed {seed}."
        ),
        drones,
        time_limit_s: DEFAULT_TIME_LIMIT_S,
    };
    s.validate()?;
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn area_is_arudsims() {
        let (w, h) = area_m();
        assert!(
            (w - 784.0).abs() < 3.0 && (h - 1390.0).abs() < 3.0,
            "{w} x {h}"
        );
    }

    #[test]
    fn constraints_hold_and_seed_repeats() {
        let s = generate(300, 3).unwrap();
        let (w, h) = area_m();
        for (i, a) in s.drones.iter().enumerate() {
            let (p, q) = (a.route[0], a.route[1]);
            assert!(p[0].abs() <= w / 2.0 && p[1].abs() <= h / 2.0);
            assert!(((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2)).sqrt() > 200.0);
            for b in &s.drones[..i] {
                let r = b.route[0];
                assert!(((r[0] - p[0]).powi(2) + (r[1] - p[1]).powi(2)).sqrt() >= 15.0);
            }
        }
        assert_eq!(generate(300, 3).unwrap(), s);
        assert_ne!(generate(300, 4).unwrap(), s);
    }

    #[test]
    fn bounds() {
        assert!(generate(0, 1).is_err());
        assert!(generate(10_001, 1).is_err());
    }
}
