//! SD-FFP, our safe variant of D-FFP (not the thesis's protocol). It keeps D-FFP's field (the
//! lobe, the floor, gamma, the virtual limits, the yaw along the command, every parameter of
//! the `dffp` section) and changes when and how hard it pushes, with what a drone can tell
//! from the beacons: its own velocity and the others', estimated from their beacons.
//!
//! 1. **A braking core.** Inside a radius every obstacle pushes at full strength (20 m/s,
//!    twice the pull), whatever the lobes: `core_m` (12 m) plus the distance the pair needs to
//!    cancel its closing speed braking at 2.5 m/s² each, plus a reaction's travel. D-FFP's
//!    4 m/s floor is weaker than its 10 m/s pull, and a lobe that has swung away pushes no
//!    more than the floor: the core does not depend on either.
//! 2. **D-FFP's field only for predicted conflicts.** The lobe and the floor act on a pair in
//!    proportion to how close its straight-line closest approach within `horizon_s` (never past
//!    the drone's waypoint) comes: all of it below `protected_m / 2`, none beyond
//!    `protected_m`. D-FFP pushes every drone its lobe sees within 70 m, even one it is
//!    leaving behind; near shared destinations that holds drones off their ends for ever.
//! 3. **A predicted-conflict resolution.** For such a pair the drone adds the velocity change
//!    that moves the closest approach out to `protected_m` in the time left (the Modified
//!    Voltage Potential, Eby 1994, BlueSky's default resolution), along the predicted miss.
//!    On an exact collision course the miss has no direction and the push falls back on
//!    `escape_direction`: the drone's right if it comes first in the scenario, its left
//!    otherwise. In an exact head-on the headings are opposite, so the first drone's right and
//!    the second's left are one direction in the world: both are pushed the same way and the
//!    rule does not break the symmetry. What does is the beacon noise, or without noise the
//!    drones' control steps and beacons, which fall at different ticks by drone order.
//!
//! 4. **Settling at the waypoint.** Within `core_falloff_m` of its waypoint, a hovering
//!    obstacle (tracked speed under [`HOVERING_M_S`]) pushes only inside its full-strength
//!    radius, without the falloff beyond. A waypoint 12-22 m from a hovering drone is a safe
//!    place to be, but the falloff's push there outweighs the pull, which fades near the
//!    waypoint: the drone would hover for good a few metres outside the waypoint's radius.
//!    The full-strength radius (the core, its braking distance and the tracker's widening)
//!    still keeps it off; a moving obstacle keeps its falloff.
//! 5. **Sequencing at shared points** (waypoints or ends within 20 m of each other: a
//!    junction, a landing pad): first come, first served, the others waiting at a hold point
//!    ([`super::sequencing`], applied by the simulation before the step: it changes the
//!    waypoint flown to, not the field).
//!
//! Every term is a sum over obstacles of a vector from what the drone hears: still a field,
//! but one that reads velocities (docs/beyond.md says what each cure buys and what did not work).

use super::dffp::{self, z_reduction};
use super::{escape_direction, unit_or, Motion, Obstacle, Ownship};
use crate::params::Params;
use glam::DVec3;

/// How far an obstacle can matter, m: the D-FFP field, the braking core at twice the top
/// speed, or a conflict predicted within the horizon at twice the top speed.
pub(crate) fn reach(p: &Params) -> f64 {
    let s = &p.sdffp;
    let field = p.dffp.fr_dist + p.dffp.alpha;
    let core = braking_radius(2.0 * p.control.max_speed, p) + s.core_falloff_m;
    let predicted = s.protected_m + 2.0 * p.control.max_speed * s.horizon_s;
    field.max(core).max(predicted)
}

/// The braking core's full-strength radius for a pair closing at `closing` m/s (radial,
/// positive when closing): `core_m` plus the distance both drones need to cancel that closing
/// speed braking at `drone.accel_h` each, plus what is flown before they react.
pub(crate) fn braking_radius(closing: f64, p: &Params) -> f64 {
    let s = &p.sdffp;
    let v = closing.max(0.0);
    s.core_m + v * v / (2.0 * 2.0 * p.drone.accel_h) + v * s.reaction_s
}

/// The core's strength at distance `d` with full-strength radius `r`: 1 inside, falling
/// linearly to 0 over `core_falloff_m`.
pub fn core(d: f64, r: f64, p: &crate::params::SdffpParams) -> f64 {
    core_over(d, r, p.core_falloff_m)
}

/// Below this tracked speed an obstacle counts as hovering for the settling at the waypoint,
/// m/s: 1 m/s, twice the velocity error the tracker leaves from 0.5 m of beacon noise, and a
/// tenth of the top speed.
pub const HOVERING_M_S: f64 = 1.0;

/// The core's strength at distance `d` with full-strength radius `r` and falloff `falloff`
/// m: 1 inside, falling linearly to 0 over the falloff (none beyond `r` when it is 0).
fn core_over(d: f64, r: f64, falloff: f64) -> f64 {
    if d <= r {
        1.0
    } else if falloff > 0.0 {
        (1.0 - (d - r) / falloff).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// The closest approach of a pair moving in straight lines over `horizon` s: (t*, m) with
/// `rel` = self - obstacle, `w` = own velocity - obstacle velocity, m = rel + w t*.
pub(crate) fn closest(rel: DVec3, w: DVec3, horizon: f64) -> (f64, DVec3) {
    let ww = w.length_squared();
    let t = if ww > 1e-12 {
        (-rel.dot(w) / ww).clamp(0.0, horizon.max(0.0))
    } else {
        0.0
    };
    (t, rel + w * t)
}

/// The predicted-conflict term for one obstacle, m/s: when the closest approach `(t, m)` is
/// closer than the pair's protected radius `protected` (protected_m, widened for the
/// obstacle's tracked uncertainty), the velocity change that moves it out to that radius in
/// t: unit(m) (protected - |m|) / t, t no shorter than a control period.
pub fn predicted(t: f64, m: DVec3, escape: DVec3, protected: f64, p: &Params) -> DVec3 {
    let dm = m.length();
    // Only an approach still to come: a pair already at its closest is the core's business.
    if protected <= 0.0 || dm >= protected || t <= 0.0 {
        return DVec3::ZERO;
    }
    unit_or(m, escape) * ((protected - dm) / t.max(p.control.period_s))
}

/// How much of D-FFP's field acts on a pair whose closest approach misses by `miss` m, with
/// protected radius `protected` m: all of it below half the radius, none beyond it, linear
/// between.
pub(crate) fn gate(miss: f64, protected: f64) -> f64 {
    if protected <= 0.0 {
        return 1.0;
    }
    ((protected - miss) / (protected / 2.0)).clamp(0.0, 1.0)
}

/// The total SD-FFP repulsion, m/s: D-FFP's field gated by the predicted conflicts and raised
/// to the braking core, times repulsion_gain * max_speed, plus the conflicts' resolutions.
/// `own.limits` must already be this step's virtual limits (`dffp::update_limits`).
pub fn repulsion(
    own: &Ownship,
    target: DVec3,
    obstacles: &[Obstacle],
    motion: &Motion,
    p: &Params,
) -> DVec3 {
    let sp = &p.sdffp;
    let reduction = z_reduction(own.pos.z, target.z, own.limits);
    // The prediction looks no further than the waypoint: the drone stops there.
    let speed = motion.own_vel.length().max(0.5);
    let to_target = own.pos.distance(target);
    let horizon = sp.horizon_s.min(to_target / speed);
    let settling = to_target < sp.core_falloff_m;
    let mut field = DVec3::ZERO;
    let mut resolution = DVec3::ZERO;
    for (k, o) in obstacles.iter().enumerate() {
        let rel = own.pos - o.pos;
        let d = rel.length();
        let escape = escape_direction(own.heading, own.index, o.index);
        let w = motion.own_vel - motion.of(k);
        let closing = if d > 0.0 { -rel.dot(w) / d } else { 0.0 };
        let (t, m) = closest(rel, w, horizon);
        // The core and the protected radius both grow with how uncertain the obstacle is.
        let widening = motion.widening(k, p);
        let protected = sp.protected_m + widening;
        let falloff = if settling && motion.of(k).length() < HOVERING_M_S {
            0.0
        } else {
            sp.core_falloff_m
        };
        let c = core_over(d, braking_radius(closing, p) + widening, falloff);
        let lobe = dffp::strength(own.pos, own.heading, o.pos, o.heading, &p.dffp)
            * gate(m.length(), protected);
        let s = lobe.max(c);
        if s > 0.0 {
            let mut r = unit_or(rel, escape) * s;
            if let Some(k) = reduction {
                r.z *= k;
            }
            field += r;
        }
        resolution += predicted(t, m, escape, protected, p);
    }
    field * super::push_scale(p) + resolution
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::VirtualLimits;

    #[test]
    fn core_by_hand() {
        let p = Params::default();
        let s = &p.sdffp;
        // Hovering pair: the core is core_m; closing at 20 m/s it grows by 20² / (2 · 5) = 40 m
        // of braking and 20 × reaction_s of reaction.
        assert_eq!(braking_radius(-3.0, &p), s.core_m);
        let r = braking_radius(20.0, &p);
        assert!(
            (r - (s.core_m + 40.0 + 20.0 * s.reaction_s)).abs() < 1e-12,
            "{r}"
        );
        assert_eq!(core(5.0, 12.0, s), 1.0);
        assert!((core(12.0 + s.core_falloff_m / 2.0, 12.0, s) - 0.5).abs() < 1e-12);
        assert_eq!(core(12.0 + s.core_falloff_m, 12.0, s), 0.0);
    }

    #[test]
    fn predicted_by_hand() {
        let p = Params::default();
        // 100 m apart head-on, closing at 20 m/s, offset 5 m sideways: t* = 5 s, miss 5 m,
        // so the change is 15 m / 5 s = 3 m/s sideways (away from the other's track).
        let rel = DVec3::new(-5.0, -100.0, 0.0);
        let w = DVec3::new(0.0, 20.0, 0.0);
        let (t, m) = closest(rel, w, 10.0);
        assert!((t - 5.0).abs() < 1e-12 && (m - DVec3::new(-5.0, 0.0, 0.0)).length() < 1e-12);
        let dv = predicted(t, m, DVec3::X, p.sdffp.protected_m, &p);
        assert!((dv - DVec3::new(-3.0, 0.0, 0.0)).length() < 1e-12, "{dv}");
        // Diverging: the closest approach is now, 100 m away: nothing.
        let (t, m) = closest(rel, -w, 10.0);
        assert_eq!(
            predicted(t, m, DVec3::X, p.sdffp.protected_m, &p),
            DVec3::ZERO
        );
        // The gate: all of D-FFP's field at a 5 m miss, half at 15 m, none at 20 m.
        let protected = p.sdffp.protected_m;
        assert_eq!(gate(5.0, protected), 1.0);
        assert!((gate(15.0, protected) - 0.5).abs() < 1e-12);
        assert_eq!(gate(20.0, protected), 0.0);
    }

    #[test]
    fn core_pushes_whatever_the_lobes() {
        // A hovering obstacle 11 m to the east of a drone flying north: neither lobe sees it
        // (both at 90 degrees), no conflict is predicted, but it is inside the 12 m core: the
        // push is the full 20 m/s, west.
        let p = Params::default();
        let own = Ownship {
            pos: DVec3::new(0.0, 0.0, 40.0),
            heading: 0.0,
            index: 0,
            limits: VirtualLimits::default(),
        };
        let o = Obstacle {
            pos: DVec3::new(11.0, 0.0, 40.0),
            heading: 0.0,
            index: 1,
        };
        let target = DVec3::new(0.0, 300.0, 40.0);
        let motion = Motion {
            own_vel: DVec3::new(0.0, 10.0, 0.0),
            ..Motion::default()
        };
        let r = repulsion(&own, target, &[o], &motion, &p);
        assert!((r - DVec3::new(-20.0, 0.0, 0.0)).length() < 1e-9, "{r}");
        // 40 m east instead: outside the core (12 + 10 m of falloff), no conflict: nothing,
        // where D-FFP would push with its 4 m/s floor.
        let far = Obstacle {
            pos: DVec3::new(40.0, 0.0, 40.0),
            ..o
        };
        assert_eq!(repulsion(&own, target, &[far], &motion, &p), DVec3::ZERO);
    }
}
