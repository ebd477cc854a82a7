//! The optional ArduSim-like model (`ardusim.enabled`, off by default), to test what explains
//! our FFP's gap to ArduSim's table 5.1. Three effects, each from ArduSim's code or
//! ArduCopter's defaults (see `params::ArduSimParams`):
//!
//! - the velocity response lags: acceleration (command - velocity) / tau, capped as before;
//! - beaconed coordinates are truncated to whole metres (in `comms`);
//! - a drone knows its own position from 4 Hz telemetry: it beacons and computes its field from
//!   the last sample (`Telemetry`);
//! - a drone stops beaconing when its mission is done (in `World::step`), so the others forget
//!   it 5 s later while it is still coming down.

use super::mission::{phase, Drone};
use crate::params::Params;
use glam::DVec3;

/// The per-physics-step factor of the lagged velocity response, dt / tau (at most 1), or
/// `None` when the lag is off.
pub(crate) fn lag_factor(p: &Params) -> Option<f64> {
    let a = &p.ardusim;
    (a.enabled && a.velocity_tau_s > 0.0)
        .then(|| (p.drone.physics_dt_s / a.velocity_tau_s).min(1.0))
}

/// The horizontal command the airframe tracks this step under a first-order lag: the velocity
/// moves `k` of the way to `command`, so that the acceleration is (command - velocity) / tau
/// until the airframe's own cap takes over. The climb is left as it is.
pub(crate) fn lagged(command: DVec3, vel: DVec3, k: f64) -> DVec3 {
    DVec3::new(
        vel.x + (command.x - vel.x) * k,
        vel.y + (command.y - vel.y) * k,
        command.z,
    )
}

/// `pos` truncated to multiples of `q` m (toward minus infinity, as `getInt` truncates ArduSim's
/// positive UTM coordinates), or as it is when `q` is 0.
pub fn quantize(pos: DVec3, q: f64) -> DVec3 {
    if q > 0.0 {
        (pos / q).floor() * q
    } else {
        pos
    }
}

/// The positions the drones last had from their telemetry, sampled every `ticks` physics
/// steps with the phases staggered by drone order, as the control steps are.
#[derive(Debug, Clone)]
pub(crate) struct Telemetry {
    pos: Vec<DVec3>,
    ticks: u64,
}

impl Telemetry {
    /// Telemetry for `drones`, every `ticks` steps, first sample now.
    pub(crate) fn new(drones: &[Drone], ticks: u64) -> Self {
        Telemetry {
            pos: drones.iter().map(|d| d.craft.pos).collect(),
            ticks: ticks.max(1),
        }
    }

    /// Takes the samples due at `tick`.
    pub(crate) fn sample(&mut self, drones: &[Drone], tick: u64) {
        let n = drones.len();
        for (i, (d, slot)) in drones.iter().zip(&mut self.pos).enumerate() {
            if tick % self.ticks == phase(i, n, self.ticks) || d.held.is_some() {
                *slot = d.craft.pos;
            }
        }
    }

    /// Drone `i`'s last sampled position.
    pub(crate) fn pos(&self, i: usize) -> Option<DVec3> {
        self.pos.get(i).copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lag_and_truncation_by_hand() {
        let mut p = Params::default();
        assert_eq!(lag_factor(&p), None);
        p.ardusim.enabled = true;
        // 0.02 s / 0.5 s.
        assert!((lag_factor(&p).unwrap() - 0.04).abs() < 1e-15);
        // From rest toward 10 m/s north: 0.4 m/s this step (20 m/s² of demand; the airframe's
        // 2.5 m/s² cap then allows only 0.05 m/s).
        let c = lagged(DVec3::new(0.0, 10.0, -1.0), DVec3::ZERO, 0.04);
        assert_eq!(c, DVec3::new(0.0, 0.4, -1.0));
        assert_eq!(
            quantize(DVec3::new(3.7, -0.2, 40.9), 1.0),
            DVec3::new(3.0, -1.0, 40.0)
        );
        assert_eq!(
            quantize(DVec3::new(3.7, -0.2, 40.9), 0.0),
            DVec3::new(3.7, -0.2, 40.9)
        );
    }
}
