//! The world: drones, beacons and the clock, advanced one physics step at a time.
//!
//! Each physics step (0.02 s): drones whose beacon phase is due broadcast; drones whose control
//! phase is due check their mission and compute a command from what they have heard; every
//! airframe integrates one step; the separation metrics look at the true positions.
//! Beacon and control phases are staggered by drone order so that drones do not all act at once.
//!
//! One home per job: [`mission`] (the per-drone state machine), `neighbours` (which beacons a
//! drone looks at), [`drag`] (the lab's hold and release), [`frame`] (the flat per-frame state
//! the browser reads), [`report`] (the figures of a run), [`inspect`] (one drone's last control
//! step taken apart), [`timeline`] (the run recorded: step back, scrub, key moments); [`field_map`] (the
//! field a test drone would feel, over a grid); `tracks`
//! (each neighbour tracked from its beacons) serves the protocols that read velocities; `ardusim` (the optional
//! ArduSim-like model) is called at the points of a step where its effects act.

mod ardusim;
pub mod drag;
mod field;
pub mod field_map;
pub mod frame;
pub mod inspect;
pub mod mission;
pub(crate) mod neighbours;
pub mod report;
pub mod timeline;
pub(crate) mod tracks;

use crate::comms::Channel;
use crate::error::{positive, Error, Result};
use crate::metrics::stalls::Stalls;
use crate::metrics::{Conflicts, Los, Separation, Zone};
use crate::params::Params;
use crate::protocol::{control_step, Motion, Obstacle, Ownship, Protocol};
use crate::scenario::Scenario;
use ardusim::ArduSim;
use mission::{phase, Schedule};
use neighbours::BeaconIndex;

pub use mission::{Drone, Status, StepRecord};
pub(crate) use report::round6;
pub use report::{
    baseline, baseline_time, run, run_with_baseline, Baseline, DroneReport, RunReport, StallReport,
};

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
    stalls: Stalls,
    beacons: BeaconIndex,
    /// Who beacons and who decides at each tick of their periods.
    beacon_due: Schedule,
    control_due: Schedule,
    /// Reused by every control step, so that stepping allocates nothing.
    obstacles: Vec<Obstacle>,
    deciding: Vec<usize>,
    /// The field's metrics.
    los: Los,
    conflicts: Conflicts,
    /// The obstacles' velocities estimated at a control step, and their tracked positions'
    /// standard deviations (reused, as `obstacles`).
    motion: Vec<glam::DVec3>,
    sigmas: Vec<f64>,
    /// Each drone's tracks of the neighbours it looked at last (SD-FFP and ORCA).
    tracks: tracks::Tracks,
    ardusim: ArduSim,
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
        let drones: Vec<Drone> = scenario
            .drones
            .iter()
            .enumerate()
            .map(|(i, d)| Drone::at_start(d, i, n, params))
            .collect();
        let ardusim = ArduSim::new(params, &drones);
        let mut channel = Channel::new(n, params, seed);
        channel.set_resolution(ardusim.beacon_resolution_m());
        let zone = Zone::of(&params.metrics);
        let mut separation = Separation::new(n, params.metrics.collision_distance_m);
        separation.set_zone(zone);
        let mut w = World {
            scenario: scenario.clone(),
            protocol,
            params: params.clone(),
            seed,
            tick: 0,
            drones,
            channel,
            separation,
            stalls: Stalls::new(n),
            beacons: BeaconIndex::default(),
            beacon_due: Schedule::default(),
            control_due: Schedule::default(),
            obstacles: Vec::new(),
            deciding: Vec::new(),
            los: Los::new(n, params.metrics.collision_distance_m),
            conflicts: Conflicts::new(n, zone, params.metrics.lookahead_s),
            motion: Vec::new(),
            sigmas: Vec::new(),
            tracks: tracks::Tracks::new(n),
            ardusim,
        };
        w.schedule();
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

    /// The losses of separation so far (thresholds fixed when the world was made).
    pub fn los(&self) -> &Los {
        &self.los
    }

    /// The predicted conflicts so far.
    pub fn conflicts(&self) -> &Conflicts {
        &self.conflicts
    }

    /// The stalls so far (drones without progress toward their waypoint for `metrics.stall_s`).
    pub fn stalls(&self) -> &Stalls {
        &self.stalls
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
        let n = self.drones.len();
        let (ct, bt) = (params.control_ticks(), params.beacon_ticks());
        for (i, d) in self.drones.iter_mut().enumerate() {
            d.control_phase = phase(i, n, ct);
            d.beacon_phase = phase(i, n, bt);
        }
        self.ardusim
            .set_params(params, &self.drones, Some(&self.params));
        self.params = params.clone();
        self.schedule();
        self.channel.set_params(params);
        self.channel
            .set_resolution(self.ardusim.beacon_resolution_m());
        self.beacons.invalidate();
        Ok(())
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

    /// Flies to the end, showing the world to `at` at t = 0, every `every_s` (rounded to whole
    /// physics steps, at least one) and once done; stops at the first error `at` returns. What a
    /// trajectory file samples.
    pub fn run_sampled(
        &mut self,
        every_s: f64,
        mut at: impl FnMut(&World) -> Result<()>,
    ) -> Result<()> {
        positive("every", every_s)?;
        let steps = ((every_s / self.params.drone.physics_dt_s).round() as u64).max(1);
        loop {
            at(self)?;
            if self.done() {
                return Ok(());
            }
            for _ in 0..steps {
                if self.done() {
                    break;
                }
                self.step();
            }
        }
    }

    /// Sorts the drones by the ticks of their beacon and control periods they act at.
    fn schedule(&mut self) {
        let (ct, bt) = (self.params.control_ticks(), self.params.beacon_ticks());
        self.beacon_due = Schedule::new(self.drones.iter().map(|d| d.beacon_phase), bt);
        self.control_due = Schedule::new(self.drones.iter().map(|d| d.control_phase), ct);
    }

    /// One physics step.
    pub fn step(&mut self) {
        let t = self.tick;
        self.ardusim.sample(&self.drones, t);
        for &i in self.beacon_due.due(t) {
            let i = i as usize;
            let Some(d) = self.drones.get(i) else {
                continue;
            };
            if !self.ardusim.beacons(d) {
                continue;
            }
            let landed = d.status == Status::Landed;
            let pos = self.ardusim.known_pos(i, d.craft.pos);
            let sent = self
                .channel
                .send(i, t, pos, d.craft.pos, d.craft.heading, landed);
            if let Some(p) = sent {
                self.beacons.sent(i, p);
            }
        }
        self.deciding.clear();
        for &i in self.control_due.due(t) {
            if self
                .drones
                .get(i as usize)
                .is_some_and(|d| d.held.is_none())
            {
                self.deciding.push(i as usize);
            }
        }
        if !self.deciding.is_empty() && self.protocol != Protocol::None {
            let cell = self.protocol.cutoff(&self.params).max(10.0);
            self.beacons
                .update(&self.channel, self.drones.len(), t, cell);
        }
        for k in 0..self.deciding.len() {
            if let Some(&i) = self.deciding.get(k) {
                self.control(i);
            }
        }
        self.tick += 1;
        // Each airframe flies, then the metrics take its true position while it is in cache.
        let p = &self.params.drone;
        let model = &self.ardusim;
        self.separation.observe(self.drones.iter_mut().map(|d| {
            d.fly(p, model.tracked(d.control.command, d.craft.vel));
            (d.craft.pos, d.status.airborne())
        }));
        self.observe_field();
    }

    /// One control step of drone `i`: its mission, then the protocol's command from what it has
    /// heard.
    fn control(&mut self, i: usize) {
        let truth = self.drones.get(i).map(|d| d.craft.pos).unwrap_or_default();
        let known = self.ardusim.known_pos(i, truth);
        let (Some(spec), Some(d)) = (self.scenario.drones.get(i), self.drones.get_mut(i)) else {
            return;
        };
        let Some(target) = d.advance_mission(spec, self.tick, &self.params) else {
            self.stalls.settle(i, self.tick);
            return;
        };
        let own_vel = d.craft.vel;
        let stall_ticks = self.params.stall_ticks();
        let (pos, wp) = (d.craft.pos, d.waypoint);
        self.stalls
            .observe(i, wp, pos.distance(target), pos, self.tick, stall_ticks);
        let own = Ownship {
            pos: known,
            heading: d.craft.heading,
            index: i,
            limits: d.limits,
        };
        let protocol = if spec.avoids {
            self.protocol
        } else {
            Protocol::None
        };
        if protocol == Protocol::None {
            self.obstacles.clear();
        } else {
            let reach = protocol.cutoff(&self.params);
            self.beacons.gather(
                i,
                own.pos,
                reach,
                &self.channel,
                self.tick,
                &mut self.obstacles,
            );
        }
        self.motion.clear();
        self.sigmas.clear();
        if protocol.uses_motion() && self.params.tracker.enabled {
            let model = tracks::Model::of(&self.params, self.ardusim.beacon_resolution_m());
            self.tracks.follow(
                i,
                &mut self.obstacles,
                &self.channel,
                self.tick,
                &model,
                &mut self.motion,
                &mut self.sigmas,
            );
        } else {
            self.tracks.forget(i);
            if protocol.uses_motion() {
                tracks::estimate(
                    i,
                    &self.obstacles,
                    &self.channel,
                    self.tick,
                    tracks::window_ticks(protocol, &self.params),
                    self.params.drone.physics_dt_s,
                    &mut self.motion,
                );
            }
        }
        let motion = Motion {
            own_vel,
            obstacle_vel: &self.motion,
            obstacle_sigma: &self.sigmas,
        };
        let c = control_step(
            protocol,
            &own,
            target,
            &self.obstacles,
            &motion,
            &self.params,
        );
        if let Some(d) = self.drones.get_mut(i) {
            d.limits = c.limits;
            d.control = c;
            d.last_step = Some(StepRecord {
                tick: self.tick,
                protocol,
                own,
                target,
                own_vel,
            });
        }
    }

    /// Measures the true positions of this step.
    fn observe(&mut self) {
        let snap = self
            .drones
            .iter()
            .map(|d| (d.craft.pos, d.status.airborne()));
        self.separation.observe(snap);
        self.observe_field();
    }

    /// The field's measures of this step, from the separation just observed: losses of
    /// separation every step, predicted conflicts every `metrics.conflict_interval_s`.
    fn observe_field(&mut self) {
        self.los.observe(self.separation.in_zone(), self.tick > 0);
        if self.tick % self.params.conflict_ticks() == 0 {
            let snap = self
                .drones
                .iter()
                .map(|d| (d.craft.pos, d.craft.vel, d.status.airborne()));
            self.conflicts.observe(snap);
        }
    }

    /// Re-indexes the positions for the frame without measuring (after a drag).
    fn reindex(&mut self) {
        let snap = self
            .drones
            .iter()
            .map(|d| (d.craft.pos, d.status.airborne()));
        self.separation.reindex(snap);
    }
}
