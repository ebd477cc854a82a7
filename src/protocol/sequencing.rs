//! Sequencing at a shared point: SD-FFP's rule for drones whose waypoints or ends lie within a
//! few metres of each other (a junction, a landing pad). A field alone holds such drones off
//! the point for good: each one's push keeps the others out, and none can be there first. The
//! rule is the one a tower applies to a runway: **first come, first served, one at a time.**
//!
//! - **Who shares.** A neighbour shares the point P a drone flies to when the waypoint its
//!   beacon says it flies to ([`Intent`]) lies within `sdffp.protected_m` (20 m)
//!   of P: two drones at points closer than that push each other off them.
//! - **Who comes first.** The one nearer its point (what its time to the point is at a common
//!   speed); two whose distances differ by less than [`TIE_S`] of flight at `control.max_speed`
//!   are taken as level and the one earlier in the scenario goes first. A neighbour that has
//!   finished there and is landing comes before everyone while it is within `sdffp.core_m`
//!   (12 m) of P: closer, a drone at P would be inside its full-strength core. Once it is
//!   farther (a lander that has come down that far, or one whose end is 12 m or more from P)
//!   or landed (its beacons say so, and a landed drone is no obstacle) it no longer counts.
//!   A neighbour that has finished and hovers there for good (its route does not end with a
//!   landing) is not waited for: it would never clear. It is left to SD-FFP's field, which
//!   takes the drone to its point when that can be done 10 m from it (an end 15 m above a
//!   hovering drone is), and holds it off otherwise, as without the rule.
//! - **What the others do.** A drone with a sharing neighbour ahead of it flies, instead of to
//!   P, to its hold point: `sdffp.hold_m` (50 m) from P on the line from P to where it is, and
//!   waits there (SD-FFP's field still acting, so the waiting drones keep apart) until no
//!   neighbour ahead of it shares P. A drone already inside the hold distance backs out to it.
//!
//! Each drone decides alone from what it has heard, so two drones can see their order
//! differently near the tie; if both wait, both reach their hold points, where their distances
//! are level and the scenario order decides the same way for both.

use crate::params::Params;
use glam::DVec3;

/// What a beacon says of its sender's plan besides where it is: the waypoint it is flying to
/// (its end once it has finished) and whether it has finished its route (landing or hovering
/// at its end). As a manned aircraft's intent travels in ADS-B's target-state messages and a
/// U-space flight's in its shared operational plan, so that drones converging on one point can
/// be sequenced (this module's rule). Sent without noise: it is a plan, not a
/// measurement.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Intent {
    /// The waypoint the sender flies to, m (its last one once finished).
    pub to: DVec3,
    /// The sender has passed its last waypoint (landing or hovering there).
    pub finished: bool,
    /// Its route ends with a landing (otherwise it hovers at its end for good).
    pub lands: bool,
}

/// Two drones whose times to their points differ by less than this are level, s: the order is
/// then the scenario's. 1 s: 10 m at the 10 m/s top speed, several times the beacon noise's
/// and the tracker's error, so the two drones rarely see the order differently.
pub const TIE_S: f64 = 1.0;

/// A neighbour as the deciding drone knows it: its place in the scenario, its (tracked)
/// position, m, and the intent its newest beacon carried.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Claim {
    /// The neighbour's order in the scenario.
    pub index: usize,
    /// Where it is believed to be, m.
    pub pos: DVec3,
    /// Where it said it flies to.
    pub intent: Intent,
}

/// A drone giving way: to whom, and where it waits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Yield {
    /// The neighbour ahead of it (the nearest its point, when several are).
    pub to: usize,
    /// The hold point it flies to instead of its waypoint, m.
    pub hold: DVec3,
}

/// Whether the drone `index` at `pos`, flying to `point`, gives way, and where it waits; `None`
/// when it may go on (or when `sdffp.hold_m` is 0: the rule off).
pub fn give_way(
    index: usize,
    pos: DVec3,
    point: DVec3,
    neighbours: impl IntoIterator<Item = Claim>,
    p: &Params,
) -> Option<Yield> {
    let s = &p.sdffp;
    if s.hold_m <= 0.0 {
        return None;
    }
    let share = s.protected_m;
    let tie = TIE_S * p.control.max_speed;
    let mine = pos.distance(point);
    let mut ahead: Option<(f64, usize)> = None;
    for o in neighbours {
        if o.intent.to.distance(point) >= share {
            continue;
        }
        let (first, key) = if o.intent.finished {
            if !o.intent.lands {
                continue;
            }
            let at = o.pos.distance(point);
            (at < s.core_m, at)
        } else {
            let theirs = o.pos.distance(o.intent.to);
            let first = if (theirs - mine).abs() <= tie {
                o.index < index
            } else {
                theirs < mine
            };
            (first, theirs)
        };
        if first && ahead.is_none_or(|(k, _)| key < k) {
            ahead = Some((key, o.index));
        }
    }
    let (_, to) = ahead?;
    let away = pos - point;
    let dir = if away.length_squared() > 1e-12 {
        away.normalize()
    } else {
        DVec3::X
    };
    Some(Yield {
        to,
        hold: point + dir * s.hold_m,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn claim(index: usize, pos: DVec3, to: DVec3, finished: bool) -> Claim {
        Claim {
            index,
            pos,
            intent: Intent {
                to,
                finished,
                lands: true,
            },
        }
    }

    const P: DVec3 = DVec3::new(0.0, 0.0, 40.0);

    #[test]
    fn the_nearer_goes_first_and_the_other_holds_on_its_line() {
        let p = Params::default();
        // Drone 0 is 200 m south of the pad, drone 1 120 m east, both bound for it.
        let south = P + DVec3::new(0.0, -200.0, 0.0);
        let east = P + DVec3::new(120.0, 0.0, 0.0);
        let y = give_way(0, south, P, [claim(1, east, P, false)], &p).unwrap();
        assert_eq!(y.to, 1);
        assert!((y.hold - (P + DVec3::new(0.0, -50.0, 0.0))).length() < 1e-9);
        // Drone 1 sees drone 0 farther: it goes.
        assert_eq!(give_way(1, east, P, [claim(0, south, P, false)], &p), None);
    }

    #[test]
    fn level_drones_go_in_scenario_order_and_both_agree() {
        let p = Params::default();
        let a = P + DVec3::new(0.0, -100.0, 0.0);
        let b = P + DVec3::new(104.0, 0.0, 0.0);
        // 4 m apart in distance, under the 10 m tie: drone 0 first, whoever asks.
        assert_eq!(give_way(0, a, P, [claim(3, b, P, false)], &p), None);
        assert_eq!(
            give_way(3, b, P, [claim(0, a, P, false)], &p).unwrap().to,
            0
        );
        // 11 m apart: the nearer goes first whatever its index.
        let b = P + DVec3::new(89.0, 0.0, 0.0);
        assert_eq!(
            give_way(0, a, P, [claim(3, b, P, false)], &p).unwrap().to,
            3
        );
        assert_eq!(give_way(3, b, P, [claim(0, a, P, false)], &p), None);
    }

    #[test]
    fn only_points_within_the_protected_radius_are_shared() {
        let p = Params::default();
        let me = P + DVec3::new(0.0, -200.0, 0.0);
        let other = P + DVec3::new(30.0, 0.0, 0.0);
        // Its point 19 m from mine: shared; 21 m: not.
        let near = P + DVec3::new(19.0, 0.0, 0.0);
        let far = P + DVec3::new(21.0, 0.0, 0.0);
        assert!(give_way(0, me, P, [claim(1, other, near, false)], &p).is_some());
        assert_eq!(give_way(0, me, P, [claim(1, other, far, false)], &p), None);
    }

    #[test]
    fn a_finished_drone_holds_the_point_until_it_has_come_down_clear() {
        let p = Params::default();
        // I am 10 m from the pad, a drone that has finished there is landing 5 m off it: I
        // back out to 50 m, though it is level with me and later in the scenario.
        let me = P + DVec3::new(0.0, -10.0, 0.0);
        let lander = P + DVec3::new(3.0, 0.0, -4.0);
        let y = give_way(0, me, P, [claim(1, lander, P, true)], &p).unwrap();
        assert!((y.hold - (P + DVec3::new(0.0, -50.0, 0.0))).length() < 1e-9);
        // 12 m below the pad, outside the 12 m core, it no longer counts.
        let low = P + DVec3::new(0.0, 0.0, -12.0);
        assert_eq!(give_way(0, me, P, [claim(1, low, P, true)], &p), None);
        // One that hovers at its end for good is not waited for: it would never clear.
        let mut hoverer = claim(1, lander, P, true);
        hoverer.intent.lands = false;
        assert_eq!(give_way(0, me, P, [hoverer], &p), None);
    }

    #[test]
    fn the_rule_can_be_switched_off_and_ignores_passers_by() {
        let mut p = Params::default();
        let me = P + DVec3::new(0.0, -100.0, 0.0);
        // A drone at the point bound elsewhere does not hold it (the field deals with it).
        let passer = claim(1, P, P + DVec3::new(300.0, 0.0, 0.0), false);
        assert_eq!(give_way(0, me, P, [passer], &p), None);
        let rival = claim(1, P + DVec3::new(10.0, 0.0, 0.0), P, false);
        assert!(give_way(0, me, P, [rival], &p).is_some());
        p.sdffp.hold_m = 0.0;
        assert_eq!(give_way(0, me, P, [rival], &p), None);
    }

    #[test]
    fn with_several_ahead_it_names_the_nearest_its_point() {
        let p = Params::default();
        let me = P + DVec3::new(0.0, -200.0, 0.0);
        let a = claim(4, P + DVec3::new(80.0, 0.0, 0.0), P, false);
        let b = claim(5, P + DVec3::new(-30.0, 0.0, 0.0), P, false);
        assert_eq!(give_way(0, me, P, [a, b], &p).unwrap().to, 5);
    }
}
