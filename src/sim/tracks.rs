//! What a drone can tell of the others' motion from their beacons alone: each obstacle's
//! velocity, the difference of the beacon it holds now and the one it held a window ago over
//! the time between them. Used by the protocols that need velocities (SD-FFP, ORCA); the
//! beacons carry no velocity, as ArduSim's carry none. With the default 0.5 m noise and a 1 s
//! window the estimate is off by about 0.7 m/s per axis; lost beacons only stretch the span.

use crate::comms::Channel;
use crate::params::Params;
use crate::protocol::{Obstacle, Protocol};
use glam::DVec3;

/// The velocity window of `protocol` in physics steps (SD-FFP's or ORCA's `velocity_window_s`).
pub(crate) fn window_ticks(protocol: Protocol, p: &Params) -> u64 {
    let window = match protocol {
        Protocol::Orca => p.orca.velocity_window_s,
        _ => p.sdffp.velocity_window_s,
    };
    (window / p.drone.physics_dt_s).round() as u64
}

/// Fills `out` with one velocity per obstacle (m/s, zero when drone `i` has not held two
/// different beacons of it `window_ticks` apart), in the obstacles' order.
pub(crate) fn estimate(
    i: usize,
    obstacles: &[Obstacle],
    channel: &mut Channel,
    tick: u64,
    window_ticks: u64,
    dt: f64,
    out: &mut Vec<DVec3>,
) {
    out.clear();
    for o in obstacles {
        let now = channel.heard(i, o.index, tick);
        let then = channel.heard(i, o.index, tick.saturating_sub(window_ticks));
        let v = match (now, then) {
            (Some(a), Some(b)) if b.seq < a.seq && a.sent_tick > b.sent_tick => {
                (a.pos - b.pos) / ((a.sent_tick - b.sent_tick) as f64 * dt)
            }
            _ => DVec3::ZERO,
        };
        out.push(v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_velocity_is_recovered() {
        let mut p = Params::default();
        p.comms.noise_sigma_m = 0.0;
        let mut c = Channel::new(2, &p, 1);
        // Drone 1 flies east at 8 m/s, beaconing every 10 steps of 0.02 s.
        for k in 0..20u64 {
            let t = k * 10;
            c.send(
                1,
                t,
                DVec3::new(8.0 * t as f64 * 0.02, 0.0, 40.0),
                0.0,
                false,
            );
        }
        let o = [Obstacle {
            pos: DVec3::ZERO,
            heading: 0.0,
            index: 1,
        }];
        let mut out = Vec::new();
        estimate(0, &o, &mut c, 190, 50, 0.02, &mut out);
        assert!(
            (out[0] - DVec3::new(8.0, 0.0, 0.0)).length() < 1e-9,
            "{}",
            out[0]
        );
        // Only one beacon so far: unknown, zero.
        let mut c = Channel::new(2, &p, 1);
        c.send(1, 0, DVec3::ZERO, 0.0, false);
        estimate(0, &o, &mut c, 5, 50, 0.02, &mut out);
        assert_eq!(out[0], DVec3::ZERO);
    }
}
