//! Every tunable number of the model, with the thesis's and ArduCopter's defaults, each declared
//! once in the table below (`declare_params!`, in `params/declare.rs`, writes the code).
//!
//! # Adding a parameter
//! 1. In the table below, in its section, where it should sit in the file: its doc comment (what
//!    it is and its unit in the first sentence, then the reason for its default), then
//!    `name: f64 = default, "unit" [checks];` (the unit `""` when dimensionless).
//! 2. Checks run in the order written and the first that fails is the error: `positive`,
//!    `non_negative`, `in_range(lo, hi)`, `above(sibling_field)`. A rule on another section goes
//!    in [`Params::validate`], after every section's own checks.
//! 3. A slider in the lab: add `slider(position, "Label", min, max, step)` (positions 1, 2, ...
//!    in the lab's order). A switch is `name: bool = default;` and nothing more.
//! 4. The struct and its `Default`, the checks, `get`/`set`, `PATHS` (the runs CSV's columns),
//!    the file reader and the sliders follow. Run `npm run gen-types`; `cargo test` checks the
//!    rest.
//!
//! A parameters file is JSON with this exact shape (docs/formats.md); every field is optional
//! and takes its default when absent, so an old or partial file still loads, and an unknown
//! field is an error so that a typo never silently does nothing.

use crate::error::{finite, in_range, parse_json, Error, Problem, Result};
use declare::{declare_params, Slot};
use serde::Serialize;
use ts_rs::TS;

mod declare;
pub mod preset;
pub mod read;
pub use declare::{Declared, Kind, Slider};

/// The format tag a parameters file may carry.
pub const PARAMS_FORMAT: &str = "dffp-params/1";

/// The longest control or beacon period accepted, s: a drone that decides (or beacons) less
/// often than once a minute flies blind.
pub const MAX_PERIOD_S: f64 = 60.0;

declare_params! {
    /// All parameters of a run. Read by `read.rs` (one map reader over [`read::SECTIONS`] and
    /// `slot()`, instead of a derived visitor per section, which cost the page 13 KB).
    struct Params;

    /// The omnidirectional protocol's field.
    ffp:
    /// FFP: gamma(d) = 1 inside `fr_dist`, falling as 1 - ((d - fr_dist)/alpha)^2 to 0 at fr_dist + alpha.
    struct FfpParams {
        /// Full-repulsion radius, m. 40 m: ArduSim magnetics `frd`.
        fr_dist: f64 = 40.0, "m" [positive] slider(1, "FFP full-repulsion radius", 5.0, 150.0, 0.5);
        /// Falloff length, m. 80.5 m = ArduSim's a = 18 times sqrt(20) (SPEC.md), so the field ends at 120.5 m.
        alpha: f64 = 80.5, "m" [positive] slider(2, "FFP falloff length", 1.0, 150.0, 0.5);
    }

    /// The directional protocol's field and vertical limits.
    dffp:
    /// D-FFP: gamma(d) times max(F1, F2) with the cos(dir_factor * theta) lobe and the dir_ratio floor.
    struct DffpParams {
        /// Full-repulsion radius, m. 70 m: the thesis's tuned value (section 4.3.3).
        fr_dist: f64 = 70.0, "m" [positive]
            slider(3, "D-FFP full-repulsion radius", 5.0, 150.0, 0.5);
        /// Falloff length, m. 30 m: tuned, so nothing pushes beyond 100 m.
        alpha: f64 = 30.0, "m" [positive] slider(4, "D-FFP falloff length", 1.0, 150.0, 0.5);
        /// Lobe sharpness, dimensionless. 6: lobe half-width pi/12 = 15 degrees (tuned).
        dir_factor: f64 = 6.0, "" [positive] slider(5, "D-FFP lobe factor", 0.5, 12.0, 0.1);
        /// Omnidirectional floor of the lobe, in [0, 1]. 0.2: tuned; 4 m/s inside fr_dist.
        dir_ratio: f64 = 0.2, "" [in_range(0.0, 1.0)] slider(6, "D-FFP omni floor", 0.0, 1.0, 0.01);
        /// Lowest virtual floor, m above ground. 10 m: the thesis's `Math.max(10, vF)`.
        floor_min: f64 = 10.0, "m" [non_negative];
        /// Highest virtual ceiling, m above ground. 120 m: the legal ceiling in the thesis's code.
        ceiling_max: f64 = 120.0, "m" [positive, above(floor_min)];
        /// Distance of the virtual limits from the target or current altitude, m. 10 m as the thesis.
        limit_margin: f64 = 10.0, "m" [non_negative];
        /// Half-width of the "at target altitude" band, m. 3 m as the thesis.
        altitude_band: f64 = 3.0, "m" [non_negative];
    }

    /// The control loop shared by both protocols.
    control:
    /// The control loop common to both protocols.
    struct ControlParams {
        /// Speed cap of the command, m/s. 10 m/s as the thesis's missions.
        max_speed: f64 = 10.0, "m/s" [positive] slider(8, "Max speed", 1.0, 20.0, 0.5);
        /// Distance to the waypoint inside which the attraction halves, m. 50 m as the thesis.
        t_dist: f64 = 50.0, "m" [non_negative] slider(7, "Slow-down distance", 0.0, 150.0, 1.0);
        /// Multiplier of the repulsion over the attraction. 2 so that repulsion dominates (thesis, algorithm 1).
        repulsion_gain: f64 = 2.0, "" [non_negative] slider(9, "Repulsion gain", 0.0, 5.0, 0.1);
        /// A waypoint counts as reached inside this 3-D distance, m. 5 m as ArduSim's FFP code.
        waypoint_radius: f64 = 5.0, "m" [positive];
        /// Control period, s. 0.2 s: the protocol's `sleep(200)`.
        period_s: f64 = 0.2, "s" [in_range(0.0, MAX_PERIOD_S), positive];
    }

    /// The multicopter's limits.
    drone:
    /// The kinematic multicopter's limits (ArduCopter stock values).
    struct DroneParams {
        /// Horizontal acceleration limit, m/s^2. 2.5: WPNAV_ACCEL 250 cm/s^2.
        accel_h: f64 = 2.5, "m/s^2" [positive];
        /// Climb rate limit, m/s. 2.5: WPNAV_SPEED_UP 250 cm/s.
        climb_rate: f64 = 2.5, "m/s" [positive];
        /// Descent rate limit, m/s. 1.5: WPNAV_SPEED_DN 150 cm/s.
        descent_rate: f64 = 1.5, "m/s" [positive];
        /// Vertical acceleration limit, m/s^2. 1.0: WPNAV_ACCEL_Z 100 cm/s^2.
        accel_z: f64 = 1.0, "m/s^2" [positive];
        /// Yaw rate limit, degrees/s. 60: ATC_SLEW_YAW 6000 cdeg/s.
        yaw_rate_deg_s: f64 = 60.0, "degrees/s" [positive];
        /// Physics step, s. 0.02 s (50 Hz); must divide the control and beacon periods.
        physics_dt_s: f64 = 0.02, "s" [in_range(0.001, 0.1)];
    }

    /// Beacons: period, timeout, loss, latency, noise.
    comms:
    /// Beacons between drones.
    struct CommsParams {
        /// Beacon period, s. 0.2 s: ArduSim's beaconingTime 200 ms.
        beacon_period_s: f64 = 0.2, "s" [in_range(0.0, MAX_PERIOD_S), positive];
        // At most a day: a beacon older than any run is never forgotten anyway, and the bound
        // keeps the timeout in physics steps far from u64's end (found by fuzzing).
        /// A receiver forgets a sender this long after its last beacon arrived, s. 5 s.
        timeout_s: f64 = 5.0, "s" [positive, in_range(0.0, 86_400.0)];
        /// Probability that one receiver misses one beacon, in [0, 1]. 0: ArduSim's default.
        loss: f64 = 0.0, "" [in_range(0.0, 1.0)] slider(14, "Packet loss", 0.0, 1.0, 0.01);
        /// Delay from sending to receiving, s (rounded to the physics step). 0 by default.
        latency_s: f64 = 0.0, "s" [in_range(0.0, 60.0)];
        /// Standard deviation of the Gaussian noise on each beaconed coordinate, m. 0.5 m; it is what
        /// breaks the exact head-on symmetry, as ArduSim's sensors and whole-metre beacons did.
        noise_sigma_m: f64 = 0.5, "m" [in_range(0.0, 1000.0)]
            slider(15, "Position noise", 0.0, 5.0, 0.1);
        /// Standard deviation of each drone's GNSS error on each coordinate, m: a first-order
        /// Gauss-Markov process with correlation time `gnss_tau_s`, shared by every beacon the drone
        /// sends, on top of the white noise. 0: the thesis's setting has only the white noise (the
        /// `field` channel sets 2 m, a consumer receiver's 2.5 m CEP; see docs/beyond.md).
        gnss_sigma_m: f64 = 0.0, "m" [in_range(0.0, 1000.0)];
        /// Correlation time of the GNSS error, s: how slowly it wanders (the error a beacon period
        /// apart is correlated by exp(-period / tau)). 30 s: a stand-alone receiver's atmospheric
        /// and orbit errors drift over tens of seconds to minutes; read only with a GNSS error.
        gnss_tau_s: f64 = 30.0, "s" [positive, in_range(0.0, 86_400.0)];
        /// No beacon is received farther than this from its sender, m (true positions: the sender's
        /// when it sent, the receiver's at its own last beacon before). 0: unlimited, as ArduSim.
        range_m: f64 = 0.0, "m" [in_range(0.0, 1e7)];
        // "0 or at least max(1, loss / (1 - loss))" is checked in `Params::validate`: it reads
        // `loss`. At most 1000: finding one beacon's state walks back about burst (1 - loss) draws.
        /// Mean length of a burst of lost beacons on one sender-receiver link, beacons: losses follow
        /// a Gilbert-Elliott chain (a beacon is lost in its bad state) whose stationary loss is `loss`.
        /// 0: independent losses, ArduSim's (their bursts last 1 / (1 - loss) beacons on average).
        loss_burst: f64 = 0.0, "beacons" [in_range(0.0, 1000.0)];
    }

    /// Thresholds used only for measuring, never for flying.
    metrics:
    /// Thresholds for the metrics.
    struct MetricsParams {
        /// Two airborne drones closer than this are a possible collision (and a loss of separation),
        /// m. 10 m: ArduSim's threshold.
        collision_distance_m: f64 = 10.0, "m" [positive];
        /// How far ahead a conflict is predicted, s: a pair whose straight-line extrapolation comes
        /// inside the collision distance within this time is in conflict. 30 s: a few times the
        /// 4 to 8 s two of these drones need to stop or swerve at 10 m/s (BlueSky's 300 s is
        /// for airliners).
        lookahead_s: f64 = 30.0, "s" [in_range(0.0, 3600.0)];
        /// How often conflicts are detected, s: a multiple of the physics step. 1 s, BlueSky's
        /// `asas_dt`; the prediction looks 30 s ahead, so a finer interval changes little but costs.
        conflict_interval_s: f64 = 1.0, "s" [positive];
        // Checked in `Params::validate`, after every section: its lower bound is the physics step.
        /// A drone that gets no closer to its waypoint for this long is stalled, s. 30 s: six beacon
        /// timeouts; long enough that no D-FFP manoeuvre of table 5.1 counts (the longest overhead
        /// is 14 s), short enough that FFP's head-on stand-off (the two drones held face to face
        /// for 44 s until the noise tips them aside) does.
        stall_s: f64 = 30.0, "s" [];
        /// Vertical half-height of the protected zone, m: with it, a pair is in LoS (and in conflict)
        /// while it is closer than `collision_distance_m` horizontally and than this vertically
        /// (BlueSky's cylinder). 0: the sphere of radius `collision_distance_m`, the thesis's measure.
        los_half_height_m: f64 = 0.0, "m" [in_range(0.0, 10_000.0)];
    }

    /// Our safe variant of D-FFP (protocol `sdffp`): what it adds to the `dffp` section's field.
    sdffp:
    /// SD-FFP, our safe variant of D-FFP (protocol `sdffp`). It flies the `dffp` section's lobe
    /// (the thesis's law and defaults) and adds what is here; see `protocol::sdffp`.
    struct SdffpParams {
        /// Radius of the braking core for a pair that is not closing, m: inside it the obstacle
        /// pushes at full strength (20 m/s, twice the pull) whatever the lobes. 12 m: the 10 m
        /// collision distance and 2 m for the beacon noise.
        core_m: f64 = 12.0, "m" [non_negative] slider(10, "SD-FFP core radius", 0.0, 50.0, 0.5);
        /// What the drones fly before they react, s: the core grows by closing speed times this.
        /// 0.4 s: a control period and a beacon period.
        reaction_s: f64 = 0.4, "s" [in_range(0.0, 10.0)];
        /// Beyond the core's full-strength radius the push falls linearly to 0 over this, m. 10 m.
        core_falloff_m: f64 = 10.0, "m" [non_negative];
        /// How far ahead conflicts are predicted, s (never past the drone's waypoint). 10 s: a
        /// drone at 10 m/s needs about 4 s to swerve 20 m within 2.5 m/s², so there is margin.
        horizon_s: f64 = 10.0, "s" [non_negative];
        /// Protected radius of the predicted conflicts, m: a pair predicted to pass closer than this
        /// within the horizon gets D-FFP's field (all of it below half this miss) and the velocity
        /// change that moves its closest approach out to this. 20 m: twice the collision distance,
        /// for the beacon noise and the velocity estimate's error.
        protected_m: f64 = 20.0, "m" [non_negative]
            slider(11, "SD-FFP protected radius", 0.0, 60.0, 0.5);
        /// Without the tracker (`tracker.enabled` false), the window over which each obstacle's
        /// velocity is estimated from its beacons, s (the difference of the beacon held now and the
        /// one held this long ago). 1 s: five beacons, so the 0.5 m noise gives about 0.7 m/s of error.
        velocity_window_s: f64 = 1.0, "s" [in_range(0.0, 5.0)];
        /// Where a drone waits its turn for a shared waypoint or end, m from the point
        /// (`protocol::sequencing`: first come, first served). 50 m: beyond the 12 m core and its
        /// 10 m falloff from a drone at the point and from any other end within the 20 m of a
        /// shared point, and spaced round a pad wide enough that eight waiting drones keep 15 m.
        /// 0 switches the rule off.
        hold_m: f64 = 50.0, "m" [in_range(0.0, 1000.0)];
    }

    /// The velocity-obstacle reference (protocol `orca`).
    orca:
    /// ORCA, the velocity-obstacle reference (protocol `orca`): horizontal ORCA (van den Berg et
    /// al. 2011, through the `dodgy_2d` crate) on the same beacons and airframe.
    struct OrcaParams {
        /// How far ahead a velocity must stay collision-free, s. 5 s: long enough that two drones
        /// closing at 20 m/s start to give way 100 m apart, short enough not to react to traffic
        /// that will have moved on.
        time_horizon_s: f64 = 5.0, "s" [positive] slider(12, "ORCA time horizon", 0.5, 20.0, 0.5);
        /// Each drone's radius, m; two drones keep 2 × radius apart. 7.5 m: the 10 m collision
        /// distance plus 5 m for what ORCA does not model (2.5 m/s² of acceleration, 0.2 s of
        /// control period, 0.5 m of beacon noise).
        radius_m: f64 = 7.5, "m" [positive] slider(13, "ORCA radius", 1.0, 30.0, 0.5);
        /// The window of the beacon velocity estimate without the tracker, s, as
        /// `sdffp.velocity_window_s`. 1 s.
        velocity_window_s: f64 = 1.0, "s" [in_range(0.0, 5.0)];
    }

    /// The neighbour tracker that SD-FFP and ORCA read (`sim::tracks`).
    tracker:
    /// What a drone makes of its neighbours' beacons: one constant-velocity Kalman filter per
    /// neighbour, with the sender's GNSS error as a state, predicted to each control step.
    struct TrackerParams {
        /// Whether SD-FFP and ORCA see their neighbours through the tracker. true; false: the raw
        /// beacons, with the velocity of two beacons a `velocity_window_s` apart.
        enabled: bool = true;
        /// How fast a neighbour's velocity may change, m/s^2: the filter's white acceleration has
        /// this squared per second as its density. 1 m/s^2: at the default 0.5 m noise its velocity
        /// is about as uncertain as two beacons 1 s apart give (0.76 against 0.71 m/s per axis) and
        /// lags about as much in a 1.6 m/s^2 turn (0.9 m/s), while heavier noise is averaged far
        /// better (1.2 against 4.2 m/s at 3 m); more follows a swerve sooner and is noisier.
        accel_m_s2: f64 = 1.0, "m/s^2" [positive, in_range(0.0, 100.0)];
        /// Standard deviations of a neighbour's tracked position added to the distances kept, dimensionless:
        /// SD-FFP's core and protected radius, the neighbour's radius in ORCA. 2: a pair of 2-sigma
        /// errors; 0.7 m at the default 0.5 m noise, about 4 m with the `field` channel's GNSS error.
        widen_sigmas: f64 = 2.0, "" [in_range(0.0, 10.0)];
    }

    /// The optional ArduSim-like model (off by default).
    ardusim:
    /// The ArduSim-like model, to test what explains FFP's gap to ArduSim's table 5.1. Off by
    /// default; each part can be switched off alone by setting it to 0.
    struct ArduSimParams {
        /// Whether the model below is on. false: the documented model.
        enabled: bool = false;
        /// Time constant of the velocity response, s: the airframe's acceleration is
        /// (command - velocity) / tau, still capped at `drone.accel_h`. 0.5 s = 1 / PSC_VELXY_P
        /// (ArduCopter's velocity-loop gain, 2.0 per second). 0: no lag.
        velocity_tau_s: f64 = 0.5, "s" [in_range(0.0, 10.0)];
        /// Beaconed coordinates are truncated to multiples of this, m. 1 m: ArduSim's magnetics
        /// protocol reads a beacon's x, y, z with `getInt` (Message.processLocation). 0: exact.
        beacon_quantum_m: f64 = 1.0, "m" [in_range(0.0, 100.0)];
        /// Whether a drone stops beaconing once its mission is done, as ArduSim's magnetics protocol
        /// does (`communication.stopCommunication()` before `land()`): the others keep its last
        /// beacon for the 5 s timeout and then forget it, while it is still descending. true.
        silent_landing: bool = true;
        /// A drone knows its own position (to beacon it and to compute its field) only as often
        /// as this, s, rounded to the physics step. 0.25 s: ArduSim sets SR0_POSITION to 4 Hz
        /// (GPSEnableThread). 0: always.
        telemetry_period_s: f64 = 0.25, "s" [in_range(0.0, 10.0)];
    }
}

/// Every numeric parameter by its dotted path, in the order of the file format: the parameter
/// columns of the runs CSV.
pub const PATHS: [&str; declare::number_count(DECLARED)] = declare::number_paths(DECLARED);

/// Integer number of physics steps in `period`, or an error naming `field`.
fn ticks_of(field: &str, period: f64, dt: f64) -> Result<u64> {
    let n = (period / dt).round();
    if n < 1.0 || ((n * dt) - period).abs() > 1e-9 * period.max(1.0) {
        return Err(Error::field(
            field,
            format!("must be a whole multiple of drone.physics_dt_s = {dt} s (got {period})"),
        ));
    }
    Ok(n as u64)
}

/// A mean burst of `burst` lost beacons is possible at mean loss `loss`: a Gilbert-Elliott chain
/// that leaves its bad state with probability 1 / burst enters it with probability
/// loss / (burst (1 - loss)), which cannot exceed 1. So a burst (when not 0, independent losses)
/// lasts at least one beacon, and at a loss above one half at least loss / (1 - loss) (every
/// received beacon is then followed by a loss). A loss of 1 loses everything, whatever the burst.
fn check_burst(loss: f64, burst: f64) -> Result<()> {
    const FIELD: &str = "comms.loss_burst";
    if burst == 0.0 || loss >= 1.0 {
        return Ok(());
    }
    if burst < 1.0 {
        return Err(Error::field(
            FIELD,
            format!("must be 0 (independent losses) or at least 1 beacon (got {burst})"),
        ));
    }
    let shortest = loss / (1.0 - loss);
    if burst < shortest * (1.0 - 1e-12) {
        return Err(Error::field(
            FIELD,
            format!(
                "at comms.loss = {loss} a burst lasts at least {} beacons (got {burst})",
                (shortest * 1e4).round() / 1e4
            ),
        ));
    }
    Ok(())
}

impl Params {
    /// Reads a parameters file's text; every absent field keeps its default.
    pub fn from_json(text: &str) -> Result<Params> {
        let p: Params = parse_json(text)?;
        p.validate()?;
        Ok(p)
    }

    /// Pretty JSON with every field, the documented parameters file.
    pub fn to_json_pretty(&self) -> String {
        let mut p = self.clone();
        p.format = Some(PARAMS_FORMAT.to_string());
        serde_json::to_string_pretty(&p).unwrap_or_default()
    }

    /// Checks every field; the first problem found is the error: the format tag, each field's
    /// own checks in file order, then the rules that involve another section.
    pub fn validate(&self) -> Result<()> {
        if let Some(f) = &self.format {
            if f != PARAMS_FORMAT {
                return Err(Error::field(
                    "format",
                    format!("must be \"{PARAMS_FORMAT}\" (got \"{f}\")"),
                ));
            }
        }
        self.check_fields()?;
        let dt = self.drone.physics_dt_s;
        in_range("metrics.stall_s", self.metrics.stall_s, dt, 86_400.0)?;
        ticks_of("control.period_s", self.control.period_s, dt)?;
        ticks_of(
            "metrics.conflict_interval_s",
            self.metrics.conflict_interval_s,
            dt,
        )?;
        ticks_of("comms.beacon_period_s", self.comms.beacon_period_s, dt)?;
        check_burst(self.comms.loss, self.comms.loss_burst)?;
        Ok(())
    }

    /// Physics steps per control period (validated: at least 1).
    pub fn control_ticks(&self) -> u64 {
        ticks_of("", self.control.period_s, self.drone.physics_dt_s).unwrap_or(1)
    }

    /// Physics steps per beacon period (validated: at least 1).
    pub fn beacon_ticks(&self) -> u64 {
        ticks_of("", self.comms.beacon_period_s, self.drone.physics_dt_s).unwrap_or(1)
    }

    /// Physics steps between two conflict detections (validated: at least 1).
    pub fn conflict_ticks(&self) -> u64 {
        ticks_of(
            "",
            self.metrics.conflict_interval_s,
            self.drone.physics_dt_s,
        )
        .unwrap_or(1)
    }

    /// `metrics.stall_s` in whole physics steps (rounded; at least 1).
    pub fn stall_ticks(&self) -> u64 {
        (self.metrics.stall_s / self.drone.physics_dt_s)
            .round()
            .max(1.0) as u64
    }

    /// Latency in whole physics steps (rounded to the nearest step).
    pub fn latency_ticks(&self) -> u64 {
        (self.comms.latency_s / self.drone.physics_dt_s)
            .round()
            .max(0.0) as u64
    }

    /// Physics steps per telemetry sample of the ArduSim-like model (the period rounded to the
    /// step, at least one: 0.25 s is 13 steps of 0.02 s), or `None` when it is off (the drone
    /// knows its position at every step).
    pub fn telemetry_ticks(&self) -> Option<u64> {
        let a = &self.ardusim;
        if !a.enabled || a.telemetry_period_s <= 0.0 {
            return None;
        }
        Some(
            (a.telemetry_period_s / self.drone.physics_dt_s)
                .round()
                .max(1.0) as u64,
        )
    }

    /// The number at a dotted path (`dffp.fr_dist`), or `None` when there is no such number
    /// (a switch is not one). A plain match (`slot`), because a trip through
    /// `serde_json::Value` cost the page 5 KB for two lookups.
    fn number(&mut self, path: &str) -> Option<&mut f64> {
        // Not `split_once`: it brings a character searcher into the WebAssembly.
        let dot = path.bytes().position(|b| b == b'.')?;
        match self.slot(path.get(..dot)?, path.get(dot + 1..)?)? {
            Slot::Number(v) => Some(v),
            Slot::Flag(_) => None,
        }
    }

    /// Reads one parameter by its dotted path (`dffp.fr_dist`), for the lab's sliders.
    pub fn get(&self, path: &str) -> Result<f64> {
        self.clone()
            .number(path)
            .map(|v| *v)
            .ok_or_else(|| Error::checked(path, Problem::NoSuchParameter, "no such parameter"))
    }

    /// Sets one parameter by its dotted path and checks the result; on error `self` is unchanged.
    pub fn set(&mut self, path: &str, value: f64) -> Result<()> {
        finite(path, value)?;
        let mut next = self.clone();
        *next
            .number(path)
            .ok_or_else(|| Error::checked(path, Problem::NoSuchParameter, "no such parameter"))? =
            value;
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// Applies `dffp step`'s flat overrides (`fr_dist`, `alpha`, `dir_factor`, `dir_ratio`,
    /// `max_speed`, `t_dist`, `repulsion_gain`, `waypoint_radius`, `floor_min`, `ceiling_max`,
    /// `limit_margin`, `altitude_band`): the field radii go to the section of the protocol being
    /// stepped.
    pub fn apply_flat(&mut self, protocol_section: &str, key: &str, value: f64) -> Result<()> {
        let path = match key {
            "fr_dist" | "alpha" => format!("{protocol_section}.{key}"),
            "dir_factor" | "dir_ratio" | "floor_min" | "ceiling_max" | "limit_margin"
            | "altitude_band" => format!("dffp.{key}"),
            "max_speed" | "t_dist" | "repulsion_gain" | "waypoint_radius" => {
                format!("control.{key}")
            }
            _ => return Err(Error::field(&format!("params.{key}"), "unknown parameter")),
        };
        self.set(&path, value)
            .map_err(|e| Error::new(e.message().replacen(&path, &format!("params.{key}"), 1)))
    }
}

/// One slider of the lab: a parameter's path, label, unit and sensible range.
#[derive(Debug, Clone, Serialize, TS)]
pub struct ParamInfo {
    /// Dotted path, as [`Params::get`] takes.
    pub path: &'static str,
    /// Short label.
    pub label: &'static str,
    /// Unit, empty when dimensionless.
    pub unit: &'static str,
    /// Slider minimum.
    pub min: f64,
    /// Slider maximum.
    pub max: f64,
    /// Slider step.
    pub step: f64,
    /// The default value.
    pub default: f64,
    /// The section it belongs to (`dffp`), the file's top-level key.
    pub section: &'static str,
    /// What it is, in one sentence: the first of its documentation.
    pub doc: &'static str,
}

/// The first sentence of `doc`: up to the first full stop followed by a space.
fn first_sentence(doc: &'static str) -> &'static str {
    doc.find(". ")
        .and_then(|end| doc.get(..=end))
        .unwrap_or(doc)
}

/// The parameters the lab offers as live sliders, in their declared positions: every field
/// parameter of both protocols, the speed cap, the gain, the noise and the packet loss.
pub fn slider_params() -> Vec<ParamInfo> {
    let d = Params::default();
    let mut rows: Vec<(u32, ParamInfo)> = DECLARED
        .iter()
        .filter_map(|p| {
            let s = p.slider?;
            let row = ParamInfo {
                path: p.path,
                label: s.label,
                unit: p.unit,
                min: s.min,
                max: s.max,
                step: s.step,
                default: d.get(p.path).unwrap_or(0.0),
                section: p.section,
                doc: first_sentence(p.doc),
            };
            Some((s.position, row))
        })
        .collect();
    rows.sort_by_key(|(position, _)| *position);
    rows.into_iter().map(|(_, row)| row).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_round_trip() {
        let p = Params::default();
        p.validate().unwrap();
        let back = Params::from_json(&p.to_json_pretty()).unwrap();
        assert_eq!(p.control_ticks(), 10);
        let tagged = Params {
            format: Some(PARAMS_FORMAT.to_string()),
            ..p
        };
        assert_eq!(back, tagged);
    }

    #[test]
    fn partial_file_keeps_defaults() {
        let p = Params::from_json(r#"{"dffp": {"alpha": 20}}"#).unwrap();
        assert_eq!(p.dffp.alpha, 20.0);
        assert_eq!(p.dffp.fr_dist, 70.0);
    }

    #[test]
    fn bad_fields_are_named() {
        let e = Params::from_json(r#"{"dffp": {"alpah": 20}}"#).unwrap_err();
        assert!(
            e.message().starts_with("dffp.alpah") || e.message().contains("alpah"),
            "{e}"
        );
        let e = Params::from_json(r#"{"dffp": {"dir_ratio": 1.5}}"#).unwrap_err();
        assert_eq!(
            e.message(),
            "dffp.dir_ratio: must be between 0 and 1 (got 1.5)"
        );
        let e = Params::from_json(r#"{"control": {"period_s": 0.21}}"#).unwrap_err();
        assert!(
            e.message()
                .starts_with("control.period_s: must be a whole multiple"),
            "{e}"
        );
        // Found by fuzzing: a timeout of 5e84 s overflowed its count of physics steps.
        let e = Params::from_json(r#"{"comms": {"timeout_s": 5e84}}"#).unwrap_err();
        assert!(
            e.message()
                .starts_with("comms.timeout_s: must be between 0 and 86400 (got 5"),
            "{e}"
        );
    }

    #[test]
    fn checks_run_in_the_written_order() {
        // Two checks on one field: the first written is the one reported.
        let e = Params::from_json(r#"{"control": {"period_s": 0}}"#).unwrap_err();
        assert_eq!(
            e.message(),
            "control.period_s: must be greater than 0 (got 0)"
        );
        let e = Params::from_json(r#"{"control": {"period_s": -1}}"#).unwrap_err();
        assert_eq!(
            e.message(),
            "control.period_s: must be between 0 and 60 (got -1)"
        );
        let e = Params::from_json(r#"{"comms": {"timeout_s": -1}}"#).unwrap_err();
        assert_eq!(
            e.message(),
            "comms.timeout_s: must be greater than 0 (got -1)"
        );
        // A rule on a sibling field, checked in its place: before the later fields' own checks.
        let e = Params::from_json(
            r#"{"dffp": {"floor_min": 50, "ceiling_max": 40, "altitude_band": -1}}"#,
        )
        .unwrap_err();
        assert_eq!(
            e.message(),
            "dffp.ceiling_max: must be above dffp.floor_min = 50 (got 40)"
        );
        // Sections in file order; the rules across sections after every section's own.
        let e = Params::from_json(r#"{"ardusim": {"velocity_tau_s": -1}, "ffp": {"alpha": 0}}"#)
            .unwrap_err();
        assert!(e.message().starts_with("ffp.alpha:"), "{e}");
        let e = Params::from_json(
            r#"{"metrics": {"stall_s": 0.001}, "ardusim": {"velocity_tau_s": -1}}"#,
        )
        .unwrap_err();
        assert!(e.message().starts_with("ardusim.velocity_tau_s:"), "{e}");
        let e = Params::from_json(r#"{"metrics": {"stall_s": 0.001}}"#).unwrap_err();
        assert_eq!(
            e.message(),
            "metrics.stall_s: must be between 0.02 and 86400 (got 0.001)"
        );
    }

    #[test]
    fn set_by_path() {
        let mut p = Params::default();
        p.set("dffp.dir_factor", 4.0).unwrap();
        assert_eq!(p.dffp.dir_factor, 4.0);
        assert!(p.set("dffp.dir_factor", 0.0).is_err());
        assert_eq!(p.dffp.dir_factor, 4.0);
        assert!(p.set("dffp.nope", 1.0).is_err());
        // A switch is in the file, not among the numbers.
        assert!(p.get("ardusim.enabled").is_err());
    }

    /// Every leaf (number or switch) of the serialised form, by dotted path.
    fn leaves(p: &Params) -> Vec<(String, serde_json::Value)> {
        fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, serde_json::Value)>) {
            match v.as_object() {
                Some(obj) => {
                    for (k, v) in obj {
                        let path = if prefix.is_empty() {
                            k.clone()
                        } else {
                            format!("{prefix}.{k}")
                        };
                        walk(&path, v, out);
                    }
                }
                None => out.push((prefix.to_string(), v.clone())),
            }
        }
        let mut out = Vec::new();
        walk("", &serde_json::to_value(p).unwrap(), &mut out);
        out
    }

    #[test]
    fn every_number_has_a_path() {
        // The serialised form lists every field: each number in it must be reachable by path.
        let p = Params::default();
        let all: Vec<(String, f64)> = leaves(&p)
            .into_iter()
            .filter_map(|(path, v)| Some((path, v.as_f64()?)))
            .collect();
        assert!(all.len() >= 28);
        let mut listed: Vec<&str> = all.iter().map(|(p, _)| p.as_str()).collect();
        let mut paths = PATHS.to_vec();
        listed.sort_unstable();
        paths.sort_unstable();
        assert_eq!(listed, paths, "PATHS must list every number once");
        for (path, value) in all {
            assert_eq!(p.get(&path).unwrap(), value, "{path}");
        }
        // The runs CSV's columns: the numbers in PATHS order (each a different number here, so
        // that two columns swapped show).
        let mut p = Params::default();
        for (i, path) in PATHS.iter().enumerate() {
            *p.number(path).unwrap() = i as f64;
        }
        let in_order: Vec<f64> = (0..PATHS.len()).map(|i| i as f64).collect();
        assert_eq!(p.values(), in_order);
    }

    #[test]
    fn every_declared_parameter_is_reachable() {
        let numbers: Vec<&str> = DECLARED
            .iter()
            .filter(|d| d.kind == Kind::Number)
            .map(|d| d.path)
            .collect();
        assert_eq!(numbers, PATHS, "PATHS: the declared numbers, in file order");
        for d in DECLARED {
            assert_eq!(d.path, format!("{}.{}", d.section, d.field));
            // The lookup reaches exactly this field: a marker written through it changes this
            // one number of the serialised form and nothing else.
            let mut p = Params::default();
            match p.slot(d.section, d.field) {
                Some(Slot::Number(v)) => *v = 1234.5,
                Some(Slot::Flag(f)) => *f = !*f,
                None => panic!("{}: declared but not reachable", d.path),
            }
            let before = leaves(&Params::default());
            let after = leaves(&p);
            let changed: Vec<&str> = before
                .iter()
                .zip(&after)
                .filter(|(b, a)| b != a)
                .map(|(b, _)| b.0.as_str())
                .collect();
            assert_eq!(changed, [d.path], "{}", d.path);
            if d.kind == Kind::Number {
                assert_eq!(p.get(d.path).unwrap(), 1234.5, "{}", d.path);
                // The file reader reaches it too.
                let text = format!(r#"{{"{}": {{"{}": 1234.5}}}}"#, d.section, d.field);
                let read: Params = serde_json::from_str(&text).unwrap();
                assert_eq!(read, p, "{}", d.path);
            }
        }
    }

    #[test]
    fn declarations_are_complete() {
        for d in DECLARED {
            assert!(!d.doc.is_empty(), "{}: no doc comment", d.path);
            if d.kind == Kind::Number && !d.unit.is_empty() {
                // The doc comment's first sentence names the declared unit (", m." or ", m/s:").
                let first = first_sentence(d.doc);
                let named = first
                    .match_indices(&format!(", {}", d.unit))
                    .any(|(at, m)| {
                        first[at + m.len()..]
                            .chars()
                            .next()
                            .is_some_and(|c| ".,:;( ".contains(c))
                    });
                assert!(
                    named,
                    "{}: the doc does not say {:?}: {first}",
                    d.path, d.unit
                );
            }
            if d.kind == Kind::Flag {
                assert!(d.unit.is_empty() && d.slider.is_none(), "{}", d.path);
            }
        }
        // The sliders' positions are 1, 2, ... each once, and each range holds its default.
        let mut positions: Vec<u32> = DECLARED
            .iter()
            .filter_map(|d| d.slider.map(|s| s.position))
            .collect();
        positions.sort_unstable();
        let n = positions.len() as u32;
        assert_eq!(positions, (1..=n).collect::<Vec<_>>());
        for s in slider_params() {
            assert!(s.min <= s.default && s.default <= s.max, "{}", s.path);
            assert!(s.step > 0.0 && s.doc.ends_with('.'), "{}", s.path);
        }
    }
}
