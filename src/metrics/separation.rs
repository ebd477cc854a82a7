//! The thesis's measures, taken on true positions every physics step: minimum separation
//! (overall and per drone) and possible collisions (pairs closer than 10 m, each counted once),
//! and the distance from each drone to its nearest neighbour now, for the lab's frame.

use crate::spatial::Grid;
use glam::DVec3;
use std::collections::BTreeSet;

/// Running separation measures over the airborne drones.
#[derive(Debug, Clone)]
pub struct Separation {
    collision_distance: f64,
    per_drone: Vec<f64>,
    pairs: BTreeSet<(u32, u32)>,
    grid: Grid,
    /// The airborne drones of the last snapshot, (index, x, y), as indexed in `grid`.
    points: Vec<(u32, f64, f64)>,
    /// Every drone's position and whether it was airborne, at the last snapshot.
    pos: Vec<DVec3>,
    air: Vec<bool>,
    /// Side of the square holding every indexed drone, m: no nearest-neighbour search goes past it.
    extent: f64,
    near: Vec<u32>,
    /// The pairs closer than the collision distance at the last observation, (i, j, d), i < j.
    inside: Vec<(u32, u32, f64)>,
}

/// Cell size of the separation grid, m: a few collision distances, so that the usual query
/// (a drone's minimum so far) spans one to four cells.
const CELL_M: f64 = 50.0;

impl Separation {
    /// Nothing measured yet for `n` drones; pairs closer than `collision_distance` m count.
    pub fn new(n: usize, collision_distance: f64) -> Self {
        Separation {
            collision_distance,
            per_drone: vec![f64::INFINITY; n],
            pairs: BTreeSet::new(),
            grid: Grid::default(),
            points: Vec::new(),
            pos: Vec::new(),
            air: Vec::new(),
            extent: 0.0,
            near: Vec::new(),
            inside: Vec::new(),
        }
    }

    /// Takes a snapshot of `(position, airborne)` per drone and indexes the airborne ones,
    /// measuring nothing.
    pub fn reindex(&mut self, drones: impl IntoIterator<Item = (DVec3, bool)>) {
        self.pos.clear();
        self.air.clear();
        self.points.clear();
        for (i, (p, a)) in drones.into_iter().enumerate() {
            self.pos.push(p);
            self.air.push(a);
            if a {
                self.points.push((i as u32, p.x, p.y));
            }
        }
        let (x0, y0, x1, y1) = self.points.iter().fold(
            (
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ),
            |(a, b, c, d), &(_, x, y)| (a.min(x), b.min(y), c.max(x), d.max(y)),
        );
        self.extent = if self.points.is_empty() {
            0.0
        } else {
            (x1 - x0).max(y1 - y0)
        };
        self.grid.build(&self.points, CELL_M);
    }

    /// Takes one snapshot of `(position, airborne)` per drone and measures it.
    ///
    /// Exact without comparing all pairs: a drone only looks for neighbours closer than its own
    /// minimum so far (or the collision distance), which after the first steps is a few cells.
    pub fn observe(&mut self, drones: impl IntoIterator<Item = (DVec3, bool)>) {
        self.reindex(drones);
        self.inside.clear();
        if self.points.len() < 2 {
            return;
        }
        for &(i, x, y) in &self.points {
            let i = i as usize;
            let (Some(&best), Some(&pi)) = (self.per_drone.get(i), self.pos.get(i)) else {
                continue;
            };
            let r = best.max(self.collision_distance);
            self.near.clear();
            self.grid.query(x, y, r, &mut self.near);
            let mut best = best;
            for &j in &self.near {
                let j = j as usize;
                let Some(&pj) = self.pos.get(j) else { continue };
                if j == i {
                    continue;
                }
                let d = pi.distance(pj);
                if d < best {
                    best = d;
                }
                if d < self.collision_distance && i < j {
                    self.pairs.insert((i as u32, j as u32));
                    self.inside.push((i as u32, j as u32, d));
                }
            }
            if let Some(slot) = self.per_drone.get_mut(i) {
                *slot = best;
            }
        }
    }

    /// Distance from drone `i` to the nearest other airborne drone at the last snapshot, m;
    /// `None` when `i` is on the ground or alone in the air.
    ///
    /// Searches squares of growing half-side r on the snapshot's grid: every drone within r in
    /// 3-D lies inside the square, so the first square holding one within r is exact.
    pub fn nearest(&self, i: usize) -> Option<f64> {
        if !self.air.get(i).copied().unwrap_or(false) || self.points.len() < 2 {
            return None;
        }
        let pi = *self.pos.get(i)?;
        let mut r = CELL_M;
        loop {
            let mut best = f64::INFINITY;
            self.grid.visit(pi.x, pi.y, r, |j| {
                if j as usize != i {
                    if let Some(pj) = self.pos.get(j as usize) {
                        best = best.min(pi.distance(*pj));
                    }
                }
            });
            // Past the extent the square holds every indexed drone.
            if best <= r || r > self.extent {
                return best.is_finite().then_some(best);
            }
            r *= 2.0;
        }
    }

    /// Smallest distance between two airborne drones so far, m; `None` before two were airborne.
    pub fn min(&self) -> Option<f64> {
        let m = self.per_drone.iter().copied().fold(f64::INFINITY, f64::min);
        m.is_finite().then_some(m)
    }

    /// Drone i's smallest distance to any other airborne drone so far, m.
    pub fn of(&self, i: usize) -> Option<f64> {
        let m = *self.per_drone.get(i)?;
        m.is_finite().then_some(m)
    }

    /// Distinct pairs that came closer than the collision distance.
    pub fn collisions(&self) -> usize {
        self.pairs.len()
    }

    /// The pairs closer than the collision distance at the last observation, (i, j, d) with
    /// i < j: what the loss-of-separation measures ([`super::Los`]) count.
    pub fn inside(&self) -> &[(u32, u32, f64)] {
        &self.inside
    }

    /// The pairs themselves, as drone indices (lower first).
    pub fn collision_pairs(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.pairs.iter().map(|&(a, b)| (a as usize, b as usize))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_brute_force() {
        let mut s = 7u64;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let n = 120;
        let mut m = Separation::new(n, 10.0);
        let mut best = vec![f64::INFINITY; n];
        let mut pairs = BTreeSet::new();
        let (mut last_pos, mut last_air) = (Vec::new(), Vec::new());
        for _ in 0..20 {
            let pos: Vec<DVec3> = (0..n)
                .map(|_| DVec3::new(next() * 600.0, next() * 600.0, 40.0 + next() * 5.0))
                .collect();
            let air: Vec<bool> = (0..n).map(|i| i % 9 != 0).collect();
            m.observe(pos.iter().copied().zip(air.iter().copied()));
            for i in 0..n {
                for j in 0..n {
                    if i != j && air[i] && air[j] {
                        let d = pos[i].distance(pos[j]);
                        best[i] = best[i].min(d);
                        if d < 10.0 && i < j {
                            pairs.insert((i as u32, j as u32));
                        }
                    }
                }
            }
            (last_pos, last_air) = (pos, air);
        }
        for (i, b) in best.iter().enumerate() {
            assert_eq!(m.of(i), b.is_finite().then_some(*b));
        }
        // The nearest neighbour now, against all pairs of the last snapshot.
        for i in 0..n {
            let want = (0..n)
                .filter(|&j| j != i && last_air[i] && last_air[j])
                .map(|j| last_pos[i].distance(last_pos[j]))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(m.nearest(i), want.is_finite().then_some(want), "drone {i}");
        }
        assert_eq!(m.pairs, pairs);
    }
}
