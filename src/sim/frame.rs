//! The per-frame state the browser reads: one flat `f64` array, [`STRIDE`] values per drone.
//! The offsets are defined once, here; `tests/typescript.rs` writes them into the front end's
//! generated types, so a change here that the front end does not follow breaks `tsc`.

use super::World;
use crate::layout::layout;
use glam::DVec3;

layout! {
    /// Values per drone.
    stride = 26;
    /// Position x, y, z (m).
    X = 0;
    /// Velocity x, y, z (m/s).
    VX = 3;
    /// Heading (rad, compass).
    HEADING = 6;
    /// [`super::Status`] code.
    STATUS = 7;
    /// 1 while held by the user.
    HELD = 8;
    /// D-FFP virtual floor (m).
    FLOOR = 9;
    /// D-FFP virtual ceiling (m).
    CEILING = 10;
    /// Attraction x, y, z (m/s).
    ATTRACTION = 11;
    /// Repulsion x, y, z (m/s).
    REPULSION = 14;
    /// Command x, y, z (m/s).
    COMMAND = 17;
    /// Current waypoint index.
    WAYPOINT = 20;
    /// Minimum separation so far (m), -1 when none yet.
    MIN_SEP = 21;
    /// 1 if the drone runs the protocol.
    AVOIDS = 22;
    /// 1 while it is inside the collision distance of another airborne drone.
    VIOLATING = 23;
    /// Distance to the nearest other airborne drone now (m), -1 when there is none.
    NEAREST = 24;
    /// 1 while stalled: no progress toward its waypoint for `metrics.stall_s`.
    STALLED = 25;
}

fn put(s: &mut [f64], at: usize, v: DVec3) {
    if let Some(d) = s.get_mut(at..at + 3) {
        d.copy_from_slice(&v.to_array());
    }
}

fn flag(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

impl World {
    /// Writes every drone's state into `out` ([`STRIDE`] values per drone): the one flat array
    /// the browser reads each frame. The nearest-drone distance comes from the separation
    /// metrics' own index, so it costs a few grid cells per drone, not all pairs.
    pub fn write_state(&self, out: &mut Vec<f64>) {
        out.clear();
        out.resize(self.drones.len() * STRIDE, 0.0);
        let cd = self.params.metrics.collision_distance_m;
        let rows = out.chunks_exact_mut(STRIDE);
        for (i, ((d, spec), s)) in self
            .drones
            .iter()
            .zip(&self.scenario.drones)
            .zip(rows)
            .enumerate()
        {
            put(s, X, d.craft.pos);
            put(s, VX, d.craft.vel);
            put(s, ATTRACTION, d.control.attraction);
            put(s, REPULSION, d.control.repulsion);
            put(s, COMMAND, d.control.command);
            let nearest = self.separation.nearest(i);
            let scalars = [
                (HEADING, d.craft.heading),
                (STATUS, f64::from(d.status.code())),
                (HELD, flag(d.held.is_some())),
                (FLOOR, d.limits.floor),
                (CEILING, d.limits.ceiling),
                (WAYPOINT, d.waypoint as f64),
                (MIN_SEP, self.separation.of(i).unwrap_or(-1.0)),
                (AVOIDS, flag(spec.avoids)),
                (VIOLATING, flag(nearest.is_some_and(|m| m < cd))),
                (NEAREST, nearest.unwrap_or(-1.0)),
                (STALLED, flag(self.stalls.stalled(i))),
            ];
            for (at, v) in scalars {
                if let Some(slot) = s.get_mut(at) {
                    *slot = v;
                }
            }
        }
    }
}
