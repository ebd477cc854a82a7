//! The mission state machine of one drone: hover until departure, fly the route waypoint by
//! waypoint, then land (or hover at the end). Checked at each of the drone's control steps.

use crate::drone::Multicopter;
use crate::params::{DroneParams, Params};
use crate::protocol::{Control, Ownship, Protocol, VirtualLimits};
use crate::scenario::DroneSpec;
use glam::DVec3;
use serde::Serialize;
use ts_rs::TS;

/// Where a drone is in its mission. The number is its code in the per-frame state
/// ([`super::frame::STATUS`]); the front end reads the codes from the generated types.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, TS)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Hovering at `route[0]` until its departure time.
    Waiting = 0,
    /// Flying its route.
    Flying = 1,
    /// Past its last waypoint, descending vertically; still an obstacle.
    Landing = 2,
    /// On the ground: no longer an obstacle nor counted in the metrics.
    Landed = 3,
    /// Past its last waypoint with `land: false`: hovering there, still an obstacle.
    Hovering = 4,
}

impl Status {
    /// Every status, in code order.
    pub const ALL: [Status; 5] = [
        Status::Waiting,
        Status::Flying,
        Status::Landing,
        Status::Landed,
        Status::Hovering,
    ];

    /// The code written into the per-frame state.
    pub fn code(self) -> u8 {
        self as u8
    }

    /// The name used in JSON and in the generated TypeScript (`Waiting`, `Flying`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Status::Waiting => "Waiting",
            Status::Flying => "Flying",
            Status::Landing => "Landing",
            Status::Landed => "Landed",
            Status::Hovering => "Hovering",
        }
    }

    /// Still in the air: an obstacle to the others and counted in the separation metrics.
    pub fn airborne(self) -> bool {
        self != Status::Landed
    }
}

/// One drone's dynamic state.
#[derive(Debug, Clone)]
pub struct Drone {
    /// The airframe.
    pub craft: Multicopter,
    /// Mission phase.
    pub status: Status,
    /// Index into the route of the waypoint being flown to.
    pub waypoint: usize,
    /// D-FFP's virtual floor and ceiling.
    pub limits: VirtualLimits,
    /// The last control step's vectors (attraction, repulsion, command, yaw).
    pub control: Control,
    /// Physics step at which the last waypoint was reached.
    pub finished_tick: Option<u64>,
    /// Distance flown until the last waypoint, m.
    pub path_length: f64,
    /// Held by the user at this position (the lab's drag); it hovers there and keeps beaconing.
    pub held: Option<DVec3>,
    /// The inputs of its last control step, so the step inspector can take it apart.
    pub last_step: Option<StepRecord>,
    pub(crate) control_phase: u64,
    pub(crate) beacon_phase: u64,
    pub(crate) depart_tick: u64,
}

/// What one control step started from: enough, with the beacons the channel still holds, to
/// compute it again term by term ([`super::World::inspect`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRecord {
    /// The physics step it was taken at.
    pub tick: u64,
    /// The law it ran (`None` for a drone that does not avoid).
    pub protocol: Protocol,
    /// The drone as it knew itself, with the virtual limits before the step.
    pub own: Ownship,
    /// The waypoint it flew to, m.
    pub target: DVec3,
    /// Its own velocity then, m/s (what SD-FFP and ORCA read of their own motion).
    pub own_vel: DVec3,
}

/// A route point as a vector.
pub(crate) fn v3(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

/// The vertical descent a landing drone flies, m/s: straight down at the descent-rate limit.
fn landing_command(p: &DroneParams) -> DVec3 {
    DVec3::new(0.0, 0.0, -p.descent_rate)
}

impl Drone {
    /// Drone `i` of `n` at t = 0, hovering at its start and facing its first leg.
    pub(crate) fn at_start(spec: &DroneSpec, i: usize, n: usize, params: &Params) -> Drone {
        let start = spec.route.first().copied().map(v3).unwrap_or_default();
        let first = spec.route.get(1).copied().map(v3).unwrap_or(start);
        let leg = first - start;
        let heading = if leg.x.abs() + leg.y.abs() > 0.0 {
            libm::atan2(leg.x, leg.y)
        } else {
            0.0
        };
        let depart_tick = (spec.depart_s / params.drone.physics_dt_s).ceil() as u64;
        let limits = VirtualLimits::initial(&params.dffp);
        let (ct, bt) = (params.control_ticks(), params.beacon_ticks());
        Drone {
            craft: Multicopter::hovering(start, heading),
            status: if depart_tick == 0 {
                Status::Flying
            } else {
                Status::Waiting
            },
            waypoint: 1,
            limits,
            control: Control {
                yaw: heading,
                limits,
                ..Control::default()
            },
            finished_tick: None,
            path_length: 0.0,
            held: None,
            last_step: None,
            control_phase: phase(i, n, ct),
            beacon_phase: phase(i, n, bt),
            depart_tick,
        }
    }

    /// At one of its control steps: departs when due, takes the next waypoint when inside
    /// `waypoint_radius` of this one, and after the last one starts landing (or hovering).
    /// Returns the waypoint to fly to, or `None` when the drone flies no leg now (its command is
    /// then already set: zero, or the vertical descent).
    pub(crate) fn advance_mission(
        &mut self,
        spec: &DroneSpec,
        tick: u64,
        p: &Params,
    ) -> Option<DVec3> {
        if self.status == Status::Waiting && tick >= self.depart_tick {
            self.status = Status::Flying;
        }
        match self.status {
            Status::Waiting | Status::Landed | Status::Hovering => {
                self.control.command = DVec3::ZERO;
                return None;
            }
            Status::Landing => {
                self.control.command = landing_command(&p.drone);
                return None;
            }
            Status::Flying => {}
        }
        let r = p.control.waypoint_radius;
        while let Some(&w) = spec.route.get(self.waypoint) {
            if self.craft.pos.distance(v3(w)) >= r {
                return Some(v3(w));
            }
            self.waypoint += 1;
        }
        // Past the last waypoint: the mission time stops here.
        self.waypoint = spec.route.len().saturating_sub(1);
        self.finished_tick = Some(tick);
        self.control = Control {
            yaw: self.craft.heading,
            limits: self.limits,
            ..Control::default()
        };
        if spec.land {
            self.status = Status::Landing;
            self.control.command = landing_command(&p.drone);
        } else {
            self.status = Status::Hovering;
        }
        None
    }

    /// What its beacons say of its plan: the waypoint it flies to (its last once finished, its
    /// first leg's end while it waits) and whether it has finished.
    pub(crate) fn intent(&self, spec: &DroneSpec) -> crate::comms::Intent {
        let finished = matches!(
            self.status,
            Status::Landing | Status::Landed | Status::Hovering
        );
        let to = spec
            .route
            .get(self.waypoint)
            .or(spec.route.last())
            .copied()
            .map(v3)
            .unwrap_or(self.craft.pos);
        crate::comms::Intent {
            to,
            finished,
            lands: spec.land,
        }
    }

    /// One physics step of the airframe, tracking `command` (its control's command, or what a
    /// lagged response makes of it); a held drone stays where the user put it, a landed one
    /// stays on the ground.
    pub(crate) fn fly(&mut self, p: &DroneParams, command: DVec3) {
        if let Some(at) = self.held {
            self.craft.pos = at;
            self.craft.vel = DVec3::ZERO;
            return;
        }
        if self.status == Status::Landed {
            return;
        }
        let moved = self.craft.step(command, self.control.yaw, p);
        if self.status == Status::Flying {
            self.path_length += moved;
        }
        if self.status == Status::Landing && self.craft.pos.z <= 0.0 {
            self.craft.pos.z = 0.0;
            self.craft.vel = DVec3::ZERO;
            self.status = Status::Landed;
        }
    }
}

/// Drone `i` of `n` acts at this offset within a period of `ticks`, so that the drones'
/// control steps and beacons are spread over the period instead of all falling on one tick.
pub(crate) fn phase(i: usize, n: usize, ticks: u64) -> u64 {
    // In 128 bits: i * ticks overflows 64 for the longest periods a file may ask for.
    (u128::from(i as u64) * u128::from(ticks) / (n.max(1) as u128)) as u64
}

/// Who acts at which tick of a period: the drones of each phase, in drone order, so that a step
/// visits the tenth of the drones that beacon (or decide) instead of checking all of them.
/// Only the phases some drone has are stored: a period may be far longer than the drone count.
#[derive(Debug, Clone, Default)]
pub(crate) struct Schedule {
    period: u64,
    /// (phase, the drones with it), by phase.
    by_phase: Vec<(u64, Vec<u32>)>,
}

impl Schedule {
    /// The schedule of drones with these `phases` (one per drone) in a period of `ticks`.
    pub(crate) fn new(phases: impl Iterator<Item = u64>, ticks: u64) -> Schedule {
        let mut by_phase: Vec<(u64, Vec<u32>)> = Vec::new();
        for (i, p) in phases.enumerate() {
            match by_phase.binary_search_by_key(&p, |e| e.0) {
                Ok(k) => {
                    if let Some(e) = by_phase.get_mut(k) {
                        e.1.push(i as u32);
                    }
                }
                Err(k) => by_phase.insert(k, (p, vec![i as u32])),
            }
        }
        Schedule {
            period: ticks.max(1),
            by_phase,
        }
    }

    /// The drones due at `tick`, in drone order: those whose phase is `tick` mod the period.
    pub(crate) fn due(&self, tick: u64) -> &[u32] {
        let p = tick % self.period.max(1);
        match self.by_phase.binary_search_by_key(&p, |e| e.0) {
            Ok(k) => self.by_phase.get(k).map_or(&[], |e| e.1.as_slice()),
            Err(_) => &[],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(route: Vec<[f64; 3]>, land: bool) -> DroneSpec {
        DroneSpec {
            id: "a".into(),
            route,
            avoids: true,
            depart_s: 1.0,
            land,
        }
    }

    #[test]
    fn waits_flies_and_lands() {
        let p = Params::default();
        let s = spec(
            vec![[0.0, 0.0, 40.0], [0.0, 3.0, 40.0], [0.0, 100.0, 40.0]],
            true,
        );
        let mut d = Drone::at_start(&s, 0, 1, &p);
        assert_eq!(d.status, Status::Waiting);
        assert_eq!(d.advance_mission(&s, 10, &p), None);
        assert_eq!(d.control.command, DVec3::ZERO);
        // Departs at 1 s (tick 50); the first waypoint is within 5 m, so it aims at the second.
        assert_eq!(
            d.advance_mission(&s, 50, &p),
            Some(DVec3::new(0.0, 100.0, 40.0))
        );
        assert_eq!((d.status, d.waypoint), (Status::Flying, 2));
        d.craft.pos = DVec3::new(0.0, 98.0, 40.0);
        assert_eq!(d.advance_mission(&s, 900, &p), None);
        assert_eq!(d.status, Status::Landing);
        assert_eq!(d.finished_tick, Some(900));
        assert_eq!(d.control.command, DVec3::new(0.0, 0.0, -1.5));
        // The landing command stays the same at every later control step.
        assert_eq!(d.advance_mission(&s, 910, &p), None);
        assert_eq!(d.control.command, DVec3::new(0.0, 0.0, -1.5));
    }

    #[test]
    fn hovers_at_the_end_without_landing() {
        let p = Params::default();
        let s = spec(vec![[0.0, 0.0, 40.0], [0.0, 1.0, 40.0]], false);
        let mut d = Drone::at_start(&s, 0, 1, &p);
        assert_eq!(d.advance_mission(&s, 50, &p), None);
        assert_eq!(d.status, Status::Hovering);
        assert_eq!(d.control.command, DVec3::ZERO);
    }

    #[test]
    fn phases_spread_over_the_period() {
        assert_eq!(
            (0..4).map(|i| phase(i, 4, 10)).collect::<Vec<_>>(),
            [0, 2, 5, 7]
        );
        assert_eq!(phase(0, 0, 10), 0);
    }

    #[test]
    fn the_schedule_is_the_phase_test() {
        for (n, ticks) in [(1, 10), (4, 10), (37, 10), (5, 1), (1000, 7), (3, 1 << 40)] {
            let s = Schedule::new((0..n).map(|i| phase(i, n, ticks)), ticks);
            for t in (0..3 * ticks.min(1000)).chain([ticks / 3, 2 * ticks / 3, ticks + 1]) {
                let want: Vec<u32> = (0..n)
                    .filter(|&i| t % ticks == phase(i, n, ticks))
                    .map(|i| i as u32)
                    .collect();
                assert_eq!(
                    s.due(t),
                    want.as_slice(),
                    "{n} drones, period {ticks}, tick {t}"
                );
            }
        }
    }
}
