//! The thesis's measures, taken on true positions every physics step: minimum separation
//! (overall and per drone) and possible collisions (pairs closer than 10 m, each counted once).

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
    points: Vec<(u32, f64, f64)>,
    near: Vec<u32>,
}

impl Separation {
    /// Nothing measured yet for `n` drones; pairs closer than `collision_distance` m count.
    pub fn new(n: usize, collision_distance: f64) -> Self {
        Separation {
            collision_distance,
            per_drone: vec![f64::INFINITY; n],
            pairs: BTreeSet::new(),
            grid: Grid::default(),
            points: Vec::new(),
            near: Vec::new(),
        }
    }

    /// Takes one snapshot: `airborne[i]` says whether drone i counts.
    ///
    /// Exact without comparing all pairs: a drone only looks for neighbours closer than its own
    /// minimum so far (or the collision distance), which after the first steps is a few cells.
    pub fn observe(&mut self, pos: &[DVec3], airborne: &[bool]) {
        self.points.clear();
        for (i, p) in pos.iter().enumerate() {
            if airborne[i] {
                self.points.push((i as u32, p.x, p.y));
            }
        }
        if self.points.len() < 2 {
            return;
        }
        self.grid.build(&self.points, 50.0);
        for k in 0..self.points.len() {
            let i = self.points[k].0 as usize;
            let r = self.per_drone[i].max(self.collision_distance);
            self.near.clear();
            self.grid.query(pos[i].x, pos[i].y, r, &mut self.near);
            for &j in &self.near {
                let j = j as usize;
                if j == i {
                    continue;
                }
                let d = pos[i].distance(pos[j]);
                if d < self.per_drone[i] {
                    self.per_drone[i] = d;
                }
                if d < self.collision_distance && i < j {
                    self.pairs.insert((i as u32, j as u32));
                }
            }
        }
    }

    /// Smallest distance between two airborne drones so far, m; `None` before two were airborne.
    pub fn min(&self) -> Option<f64> {
        let m = self.per_drone.iter().copied().fold(f64::INFINITY, f64::min);
        m.is_finite().then_some(m)
    }

    /// Drone i's smallest distance to any other airborne drone so far, m.
    pub fn of(&self, i: usize) -> Option<f64> {
        let m = self.per_drone[i];
        m.is_finite().then_some(m)
    }

    /// Distinct pairs that came closer than the collision distance.
    pub fn collisions(&self) -> usize {
        self.pairs.len()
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
        for _ in 0..20 {
            let pos: Vec<DVec3> = (0..n)
                .map(|_| DVec3::new(next() * 600.0, next() * 600.0, 40.0 + next() * 5.0))
                .collect();
            let air: Vec<bool> = (0..n).map(|i| i % 9 != 0).collect();
            m.observe(&pos, &air);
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
        }
        for (i, b) in best.iter().enumerate() {
            assert_eq!(m.of(i), b.is_finite().then_some(*b));
        }
        assert_eq!(m.pairs, pairs);
    }
}
