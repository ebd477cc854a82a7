//! The world: drones, beacons and the clock, advanced one physics step at a time, and the
//! per-run report the command line and the browser both print.
//!
//! Each physics step (0.02 s): drones whose beacon phase is due broadcast; drones whose control
//! phase is due check their waypoint and compute a command from what they have heard; every
//! airframe integrates one step; the separation metrics look at the true positions.
//! Beacon and control phases are staggered by drone order so that drones do not all act at once.

use crate::comms::Channel;
use crate::drone::Multicopter;
use crate::error::{Error, Result};
use crate::metrics::Separation;
use crate::params::Params;
use crate::protocol::{control_step, Control, Obstacle, Ownship, Protocol, VirtualLimits};
use crate::scenario::Scenario;
use crate::spatial::Grid;
use glam::DVec3;
use serde::Serialize;

/// Where a drone is in its mission.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Hovering at route[0] until its departure time.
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
    control_phase: u64,
    beacon_phase: u64,
    depart_tick: u64,
}

/// Values per drone in [`World::write_state`], and their offsets.
pub mod layout {
    /// Values per drone.
    pub const STRIDE: usize = 25;
    /// Position x, y, z (m).
    pub const X: usize = 0;
    /// Velocity x, y, z (m/s).
    pub const VX: usize = 3;
    /// Heading (rad, compass).
    pub const HEADING: usize = 6;
    /// [`super::Status`] as a number.
    pub const STATUS: usize = 7;
    /// 1 while held by the user.
    pub const HELD: usize = 8;
    /// D-FFP virtual floor, ceiling (m).
    pub const FLOOR: usize = 9;
    /// See [`FLOOR`].
    pub const CEILING: usize = 10;
    /// Attraction x, y, z (m/s).
    pub const ATTRACTION: usize = 11;
    /// Repulsion x, y, z (m/s).
    pub const REPULSION: usize = 14;
    /// Command x, y, z (m/s).
    pub const COMMAND: usize = 17;
    /// Current waypoint index.
    pub const WAYPOINT: usize = 20;
    /// Minimum separation so far (m), -1 when none yet.
    pub const MIN_SEP: usize = 21;
    /// 1 if the drone runs the protocol.
    pub const AVOIDS: usize = 22;
    /// 1 while it is inside the collision distance of another airborne drone.
    pub const VIOLATING: usize = 23;
    /// Distance to the nearest other airborne drone now (m), -1 when there is none.
    pub const NEAREST: usize = 24;
}

/// A running simulation.
#[derive(Debug, Clone)]
pub struct World {
    scenario: Scenario,
    protocol: Protocol,
    params: Params,
    seed: u64,
    tick: u64,
    drones: Vec<Drone>,
    channel: Channel,
    separation: Separation,
    beacon_grid: Grid,
    beacon_slack: f64,
    scratch_points: Vec<(u32, f64, f64)>,
    scratch_near: Vec<u32>,
    scratch_obstacles: Vec<Obstacle>,
    scratch_pos: Vec<DVec3>,
    scratch_air: Vec<bool>,
}

fn v3(p: [f64; 3]) -> DVec3 {
    DVec3::new(p[0], p[1], p[2])
}

impl World {
    /// A world at t = 0: every drone hovering at its start, facing its first leg.
    pub fn new(
        scenario: &Scenario,
        protocol: Protocol,
        params: &Params,
        seed: u64,
    ) -> Result<World> {
        scenario.validate()?;
        params.validate()?;
        let n = scenario.drones.len();
        let ct = params.control_ticks();
        let bt = params.beacon_ticks();
        let dt = params.drone.physics_dt_s;
        let drones = scenario
            .drones
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let start = v3(d.route[0]);
                let leg = v3(d.route[1]) - start;
                let heading = if leg.x.abs() + leg.y.abs() > 0.0 {
                    libm::atan2(leg.x, leg.y)
                } else {
                    0.0
                };
                let depart_tick = (d.depart_s / dt).ceil() as u64;
                Drone {
                    craft: Multicopter::hovering(start, heading),
                    status: if depart_tick == 0 {
                        Status::Flying
                    } else {
                        Status::Waiting
                    },
                    waypoint: 1,
                    limits: VirtualLimits::initial(&params.dffp),
                    control: Control {
                        yaw: heading,
                        limits: VirtualLimits::initial(&params.dffp),
                        ..Control::default()
                    },
                    finished_tick: None,
                    path_length: 0.0,
                    held: None,
                    control_phase: (i as u64 * ct) / n as u64,
                    beacon_phase: (i as u64 * bt) / n as u64,
                    depart_tick,
                }
            })
            .collect();
        let mut w = World {
            scenario: scenario.clone(),
            protocol,
            params: params.clone(),
            seed,
            tick: 0,
            drones,
            channel: Channel::new(n, params, seed),
            separation: Separation::new(n, params.metrics.collision_distance_m),
            beacon_grid: Grid::default(),
            beacon_slack: 0.0,
            scratch_points: Vec::new(),
            scratch_near: Vec::new(),
            scratch_obstacles: Vec::new(),
            scratch_pos: Vec::new(),
            scratch_air: Vec::new(),
        };
        w.observe();
        Ok(w)
    }

    /// The scenario being flown.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The protocol the cooperating drones run.
    pub fn protocol(&self) -> Protocol {
        self.protocol
    }

    /// The parameters in force.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The seed of the noise and loss draws.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The drones' states, in scenario order.
    pub fn drones(&self) -> &[Drone] {
        &self.drones
    }

    /// Physics steps taken.
    pub fn tick(&self) -> u64 {
        self.tick
    }

    /// Simulated time, s.
    pub fn time_s(&self) -> f64 {
        self.tick as f64 * self.params.drone.physics_dt_s
    }

    /// The separation metrics so far.
    pub fn separation(&self) -> &Separation {
        &self.separation
    }

    /// Replaces the parameters mid-run (the lab's sliders). The physics step and the periods keep
    /// their phase; the virtual limits and beacons already sent are kept.
    pub fn set_params(&mut self, params: &Params) -> Result<()> {
        params.validate()?;
        if params.drone.physics_dt_s != self.params.drone.physics_dt_s {
            return Err(Error::field(
                "drone.physics_dt_s",
                "cannot change during a run",
            ));
        }
        let n = self.drones.len() as u64;
        let (ct, bt) = (params.control_ticks(), params.beacon_ticks());
        for (i, d) in self.drones.iter_mut().enumerate() {
            d.control_phase = (i as u64 * ct) / n;
            d.beacon_phase = (i as u64 * bt) / n;
        }
        self.channel.set_params(params);
        self.params = params.clone();
        Ok(())
    }

    /// Holds drone `i` at (x, y) at its current altitude, as the lab's drag does; it hovers
    /// there, keeps beaconing and is still measured. A landed drone cannot be picked up.
    pub fn hold(&mut self, i: usize, x: f64, y: f64) -> Result<()> {
        let d = self
            .drones
            .get_mut(i)
            .ok_or_else(|| Error::field("drone", format!("no drone {i}")))?;
        if !x.is_finite() || !y.is_finite() {
            return Err(Error::field("position", "must be finite"));
        }
        if d.status == Status::Landed {
            return Ok(());
        }
        let p = DVec3::new(x, y, d.craft.pos.z);
        d.held = Some(p);
        // Moved at once, so that the next frame shows it where the pointer is.
        d.craft.pos = p;
        d.craft.vel = DVec3::ZERO;
        Ok(())
    }

    /// Lets go of drone `i`: it resumes its mission from where it was dropped, from rest.
    pub fn release(&mut self, i: usize) {
        if let Some(d) = self.drones.get_mut(i) {
            d.held = None;
        }
    }

    /// Every drone is on the ground or hovering at its end (or the time limit has passed).
    pub fn done(&self) -> bool {
        self.time_s() >= self.scenario.time_limit_s
            || self
                .drones
                .iter()
                .all(|d| matches!(d.status, Status::Landed | Status::Hovering))
    }

    /// Advances until [`World::done`].
    pub fn run_to_end(&mut self) {
        while !self.done() {
            self.step();
        }
    }

    /// Advances `n` physics steps.
    pub fn advance(&mut self, n: u64) {
        for _ in 0..n {
            self.step();
        }
    }

    fn rebuild_beacon_index(&mut self) {
        self.scratch_points.clear();
        let mut slack: f64 = 0.0;
        for j in 0..self.drones.len() {
            if let Some(b) = self.channel.newest_delivered(j, self.tick) {
                self.scratch_points.push((j as u32, b.pos.x, b.pos.y));
                slack = slack.max(self.channel.spread(j, self.tick));
            }
        }
        self.beacon_slack = slack;
        let cell = self.protocol.cutoff(&self.params).max(10.0);
        self.beacon_grid.build(&self.scratch_points, cell);
    }

    /// The obstacles drone `i` knows of at this tick, in sender order (so that the repulsion sum
    /// does not depend on how the index was searched).
    fn gather_obstacles(&mut self, i: usize) {
        self.scratch_obstacles.clear();
        let pos = self.drones[i].craft.pos;
        let reach = self.protocol.cutoff(&self.params) + self.beacon_slack;
        self.scratch_near.clear();
        self.beacon_grid
            .query(pos.x, pos.y, reach, &mut self.scratch_near);
        self.scratch_near.sort_unstable();
        for k in 0..self.scratch_near.len() {
            let j = self.scratch_near[k] as usize;
            if j == i {
                continue;
            }
            if let Some(b) = self.channel.heard(i, j, self.tick) {
                if !b.landed {
                    self.scratch_obstacles.push(Obstacle {
                        pos: b.pos,
                        heading: b.heading,
                        index: j,
                    });
                }
            }
        }
    }

    fn control(&mut self, i: usize) {
        let route_len = self.scenario.drones[i].route.len();
        let (avoids, land) = (self.scenario.drones[i].avoids, self.scenario.drones[i].land);
        let d = &mut self.drones[i];
        if d.status == Status::Waiting && self.tick >= d.depart_tick {
            d.status = Status::Flying;
        }
        match d.status {
            Status::Waiting | Status::Landed | Status::Hovering => {
                d.control.command = DVec3::ZERO;
                return;
            }
            Status::Landing => {
                d.control.command = DVec3::new(0.0, 0.0, -self.params.drone.descent_rate);
                return;
            }
            Status::Flying => {}
        }
        let r = self.params.control.waypoint_radius;
        while d.waypoint < route_len
            && d.craft
                .pos
                .distance(v3(self.scenario.drones[i].route[d.waypoint]))
                < r
        {
            d.waypoint += 1;
        }
        if d.waypoint >= route_len {
            d.waypoint = route_len - 1;
            d.finished_tick = Some(self.tick);
            d.status = if land {
                Status::Landing
            } else {
                Status::Hovering
            };
            d.control = Control {
                yaw: d.craft.heading,
                limits: d.limits,
                ..Control::default()
            };
            if land {
                d.control.command = DVec3::new(0.0, 0.0, -self.params.drone.descent_rate);
            }
            return;
        }
        let target = v3(self.scenario.drones[i].route[d.waypoint]);
        let own = Ownship {
            pos: d.craft.pos,
            heading: d.craft.heading,
            index: i,
            limits: d.limits,
        };
        let protocol = if avoids {
            self.protocol
        } else {
            Protocol::None
        };
        if protocol != Protocol::None {
            self.gather_obstacles(i);
        } else {
            self.scratch_obstacles.clear();
        }
        let c = control_step(
            protocol,
            &own,
            target,
            &self.scratch_obstacles,
            &self.params,
        );
        let d = &mut self.drones[i];
        d.limits = c.limits;
        d.control = c;
    }

    /// One physics step.
    pub fn step(&mut self) {
        let t = self.tick;
        let (ct, bt) = (self.params.control_ticks(), self.params.beacon_ticks());
        for i in 0..self.drones.len() {
            let d = &self.drones[i];
            if t % bt == d.beacon_phase {
                let (pos, h, landed) = (d.craft.pos, d.craft.heading, d.status == Status::Landed);
                self.channel.send(i, t, pos, h, landed);
            }
        }
        let controlling: Vec<usize> = (0..self.drones.len())
            .filter(|&i| t % ct == self.drones[i].control_phase && self.drones[i].held.is_none())
            .collect();
        if !controlling.is_empty() && self.protocol != Protocol::None {
            self.rebuild_beacon_index();
        }
        for i in controlling {
            self.control(i);
        }
        let dp = self.params.drone.clone();
        for d in &mut self.drones {
            if let Some(p) = d.held {
                d.craft.pos = p;
                d.craft.vel = DVec3::ZERO;
                continue;
            }
            if d.status == Status::Landed {
                continue;
            }
            let moved = d.craft.step(d.control.command, d.control.yaw, &dp);
            if d.status == Status::Flying {
                d.path_length += moved;
            }
            if d.status == Status::Landing && d.craft.pos.z <= 0.0 {
                d.craft.pos.z = 0.0;
                d.craft.vel = DVec3::ZERO;
                d.status = Status::Landed;
            }
        }
        self.tick += 1;
        self.observe();
    }

    fn observe(&mut self) {
        self.scratch_pos.clear();
        self.scratch_air.clear();
        for d in &self.drones {
            self.scratch_pos.push(d.craft.pos);
            self.scratch_air.push(d.status != Status::Landed);
        }
        self.separation
            .observe(&self.scratch_pos, &self.scratch_air);
    }

    /// Writes every drone's state into `out` ([`layout::STRIDE`] values per drone, see [`layout`]):
    /// the one flat array the browser reads each frame.
    pub fn write_state(&self, out: &mut Vec<f64>) {
        use layout::*;
        out.clear();
        out.resize(self.drones.len() * STRIDE, 0.0);
        let cd = self.params.metrics.collision_distance_m;
        for (i, d) in self.drones.iter().enumerate() {
            let s = &mut out[i * STRIDE..(i + 1) * STRIDE];
            let put = |s: &mut [f64], at: usize, v: DVec3| {
                s[at] = v.x;
                s[at + 1] = v.y;
                s[at + 2] = v.z;
            };
            put(s, X, d.craft.pos);
            put(s, VX, d.craft.vel);
            s[HEADING] = d.craft.heading;
            s[STATUS] = d.status as u8 as f64;
            s[HELD] = if d.held.is_some() { 1.0 } else { 0.0 };
            s[FLOOR] = d.limits.floor;
            s[CEILING] = d.limits.ceiling;
            put(s, ATTRACTION, d.control.attraction);
            put(s, REPULSION, d.control.repulsion);
            put(s, COMMAND, d.control.command);
            s[WAYPOINT] = d.waypoint as f64;
            s[MIN_SEP] = self.separation.of(i).unwrap_or(-1.0);
            s[AVOIDS] = if self.scenario.drones[i].avoids {
                1.0
            } else {
                0.0
            };
            // All pairs: the lab shows at most a few hundred drones, and this runs once per frame.
            let nearest = if d.status == Status::Landed {
                f64::INFINITY
            } else {
                self.drones
                    .iter()
                    .enumerate()
                    .filter(|&(j, o)| j != i && o.status != Status::Landed)
                    .map(|(_, o)| o.craft.pos.distance(d.craft.pos))
                    .fold(f64::INFINITY, f64::min)
            };
            s[VIOLATING] = if nearest < cd { 1.0 } else { 0.0 };
            s[NEAREST] = if nearest.is_finite() { nearest } else { -1.0 };
        }
    }

    /// The run's figures so far (final once [`World::done`]); `baseline_time_s` comes from a
    /// separate run with protocol `none`, see [`run`].
    pub fn report(&self, baseline_time_s: Option<f64>) -> RunReport {
        let dt = self.params.drone.physics_dt_s;
        let any_coop = self.scenario.drones.iter().any(|d| d.avoids);
        let mission = |i: usize| !any_coop || self.scenario.drones[i].avoids;
        let completed = (0..self.drones.len())
            .filter(|&i| mission(i))
            .all(|i| self.drones[i].finished_tick.is_some());
        let mission_time_s = completed.then(|| {
            let last = (0..self.drones.len())
                .filter(|&i| mission(i))
                .filter_map(|i| self.drones[i].finished_tick)
                .max();
            round6(last.unwrap_or(0) as f64 * dt)
        });
        let overhead_s = match (mission_time_s, baseline_time_s) {
            (Some(m), Some(b)) => Some(round6(m - b)),
            _ => None,
        };
        RunReport {
            scenario: self.scenario.name.clone(),
            protocol: self.protocol.name().to_string(),
            seed: self.seed,
            completed,
            mission_time_s,
            baseline_time_s,
            overhead_s,
            min_separation_m: self.separation.min().map(round6),
            possible_collisions: self.separation.collisions() as u64,
            drones: self
                .drones
                .iter()
                .enumerate()
                .map(|(i, d)| DroneReport {
                    id: self.scenario.drones[i].id.clone(),
                    time_s: d.finished_tick.map(|t| round6(t as f64 * dt)),
                    path_length_m: round6(d.path_length),
                    min_separation_m: self.separation.of(i).map(round6),
                })
                .collect(),
        }
    }
}

/// Rounds to 1e-6, so that reports print as 45.66 and not 45.660000000000004 (and JSON
/// readers see the same decimal on every platform).
pub fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// The figures of one run, exactly what `dffp run --json` and `dffp.run()` print.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunReport {
    /// Scenario name.
    pub scenario: String,
    /// `none`, `ffp` or `dffp`.
    pub protocol: String,
    /// Seed of the noise and loss draws.
    pub seed: u64,
    /// Every cooperating drone reached its last waypoint within the time limit.
    pub completed: bool,
    /// Until the last cooperating drone reached its last waypoint, s; null if not completed.
    pub mission_time_s: Option<f64>,
    /// The same scenario flown with protocol `none`, s.
    pub baseline_time_s: Option<f64>,
    /// mission_time_s - baseline_time_s (the thesis's "ST"), s.
    pub overhead_s: Option<f64>,
    /// Smallest 3-D distance between two airborne drones, m; null with fewer than two.
    pub min_separation_m: Option<f64>,
    /// Distinct pairs of airborne drones that came closer than 10 m.
    pub possible_collisions: u64,
    /// Per drone, in scenario order.
    pub drones: Vec<DroneReport>,
}

/// One drone's figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DroneReport {
    /// Drone id.
    pub id: String,
    /// When it reached its last waypoint, s; null if it did not.
    pub time_s: Option<f64>,
    /// Distance flown until then (or until the end), m.
    pub path_length_m: f64,
    /// Its smallest distance to another airborne drone, m.
    pub min_separation_m: Option<f64>,
}

/// Flies `scenario` to the end under `protocol` and returns the report, the baseline included
/// (a second, protocol-`none` run with the same parameters and seed).
pub fn run(
    scenario: &Scenario,
    protocol: Protocol,
    params: &Params,
    seed: u64,
) -> Result<RunReport> {
    let baseline = baseline_time(scenario, params, seed)?;
    run_with_baseline(scenario, protocol, params, seed, baseline)
}

/// The no-avoidance mission time of `scenario`, s (None if even that does not complete).
pub fn baseline_time(scenario: &Scenario, params: &Params, seed: u64) -> Result<Option<f64>> {
    let mut w = World::new(scenario, Protocol::None, params, seed)?;
    w.run_to_end();
    Ok(w.report(None).mission_time_s)
}

/// As [`run`], with the baseline already known.
pub fn run_with_baseline(
    scenario: &Scenario,
    protocol: Protocol,
    params: &Params,
    seed: u64,
    baseline: Option<f64>,
) -> Result<RunReport> {
    let mut w = World::new(scenario, protocol, params, seed)?;
    w.run_to_end();
    Ok(w.report(baseline))
}
