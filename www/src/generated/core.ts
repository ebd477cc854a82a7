// Generated from the Rust core by tests/typescript.rs (`npm run gen-types`); do not edit.
// A type or offset renamed in Rust changes this file, and `tsc` then points at every use.

/**
 * All parameters of a run. Read by `read.rs` (one map reader over [`read::SECTIONS`] and
 * `slot()`, instead of a derived visitor per section, which cost the page 13 KB).
 */
export type Params = { 
/**
 * Optional format tag; when present it must be `dffp-params/1`.
 */
format?: string, 
/**
 * The omnidirectional protocol's field.
 */
ffp: FfpParams, 
/**
 * The directional protocol's field and vertical limits.
 */
dffp: DffpParams, 
/**
 * The control loop shared by both protocols.
 */
control: ControlParams, 
/**
 * The multicopter's limits.
 */
drone: DroneParams, 
/**
 * Beacons: period, timeout, loss, latency, noise.
 */
comms: CommsParams, 
/**
 * Thresholds used only for measuring, never for flying.
 */
metrics: MetricsParams, 
/**
 * Our safe variant of D-FFP (protocol `sdffp`): what it adds to the `dffp` section's field.
 */
sdffp: SdffpParams, 
/**
 * The velocity-obstacle reference (protocol `orca`).
 */
orca: OrcaParams, 
/**
 * The neighbour tracker that SD-FFP and ORCA read (`sim::tracks`).
 */
tracker: TrackerParams, 
/**
 * The optional ArduSim-like model (off by default).
 */
ardusim: ArduSimParams, };

/**
 * FFP: gamma(d) = 1 inside `fr_dist`, falling as 1 - ((d - fr_dist)/alpha)^2 to 0 at fr_dist + alpha.
 */
export type FfpParams = { 
/**
 * Full-repulsion radius, m. 40 m: ArduSim magnetics `frd`.
 */
fr_dist: number, 
/**
 * Falloff length, m. 80.5 m = ArduSim's a = 18 times sqrt(20) (SPEC.md), so the field ends at 120.5 m.
 */
alpha: number, };

/**
 * D-FFP: gamma(d) times max(F1, F2) with the cos(dir_factor * theta) lobe and the dir_ratio floor.
 */
export type DffpParams = { 
/**
 * Full-repulsion radius, m. 70 m: the thesis's tuned value (section 4.3.3).
 */
fr_dist: number, 
/**
 * Falloff length, m. 30 m: tuned, so nothing pushes beyond 100 m.
 */
alpha: number, 
/**
 * Lobe sharpness, dimensionless. 6: lobe half-width pi/12 = 15 degrees (tuned).
 */
dir_factor: number, 
/**
 * Omnidirectional floor of the lobe, in [0, 1]. 0.2: tuned; 4 m/s inside fr_dist.
 */
dir_ratio: number, 
/**
 * Lowest virtual floor, m above ground. 10 m: the thesis's `Math.max(10, vF)`.
 */
floor_min: number, 
/**
 * Highest virtual ceiling, m above ground. 120 m: the legal ceiling in the thesis's code.
 */
ceiling_max: number, 
/**
 * Distance of the virtual limits from the target or current altitude, m. 10 m as the thesis.
 */
limit_margin: number, 
/**
 * Half-width of the "at target altitude" band, m. 3 m as the thesis.
 */
altitude_band: number, };

/**
 * The control loop common to both protocols.
 */
export type ControlParams = { 
/**
 * Speed cap of the command, m/s. 10 m/s as the thesis's missions.
 */
max_speed: number, 
/**
 * Distance to the waypoint inside which the attraction halves, m. 50 m as the thesis.
 */
t_dist: number, 
/**
 * Multiplier of the repulsion over the attraction. 2 so that repulsion dominates (thesis, algorithm 1).
 */
repulsion_gain: number, 
/**
 * A waypoint counts as reached inside this 3-D distance, m. 5 m as ArduSim's FFP code.
 */
waypoint_radius: number, 
/**
 * Control period, s. 0.2 s: the protocol's `sleep(200)`.
 */
period_s: number, };

/**
 * The kinematic multicopter's limits (ArduCopter stock values).
 */
export type DroneParams = { 
/**
 * Horizontal acceleration limit, m/s^2. 2.5: WPNAV_ACCEL 250 cm/s^2.
 */
accel_h: number, 
/**
 * Climb rate limit, m/s. 2.5: WPNAV_SPEED_UP 250 cm/s.
 */
climb_rate: number, 
/**
 * Descent rate limit, m/s. 1.5: WPNAV_SPEED_DN 150 cm/s.
 */
descent_rate: number, 
/**
 * Vertical acceleration limit, m/s^2. 1.0: WPNAV_ACCEL_Z 100 cm/s^2.
 */
accel_z: number, 
/**
 * Yaw rate limit, degrees/s. 60: ATC_SLEW_YAW 6000 cdeg/s.
 */
yaw_rate_deg_s: number, 
/**
 * Physics step, s. 0.02 s (50 Hz); must divide the control and beacon periods.
 */
physics_dt_s: number, };

/**
 * Beacons between drones.
 */
export type CommsParams = { 
/**
 * Beacon period, s. 0.2 s: ArduSim's beaconingTime 200 ms.
 */
beacon_period_s: number, 
/**
 * A receiver forgets a sender this long after its last beacon arrived, s. 5 s.
 */
timeout_s: number, 
/**
 * Probability that one receiver misses one beacon, in [0, 1]. 0: ArduSim's default.
 */
loss: number, 
/**
 * Delay from sending to receiving, s (rounded to the physics step). 0 by default.
 */
latency_s: number, 
/**
 * Standard deviation of the Gaussian noise on each beaconed coordinate, m. 0.5 m; it is what
 * breaks the exact head-on symmetry, as ArduSim's sensors and whole-metre beacons did.
 */
noise_sigma_m: number, 
/**
 * Standard deviation of each drone's GNSS error on each coordinate, m: a first-order
 * Gauss-Markov process with correlation time `gnss_tau_s`, shared by every beacon the drone
 * sends, on top of the white noise. 0: the thesis's setting has only the white noise (the
 * `field` channel sets 2 m, a consumer receiver's 2.5 m CEP; see docs/beyond.md).
 */
gnss_sigma_m: number, 
/**
 * Correlation time of the GNSS error, s: how slowly it wanders (the error a beacon period
 * apart is correlated by exp(-period / tau)). 30 s: a stand-alone receiver's atmospheric
 * and orbit errors drift over tens of seconds to minutes; read only with a GNSS error.
 */
gnss_tau_s: number, 
/**
 * No beacon is received farther than this from its sender, m (true positions: the sender's
 * when it sent, the receiver's at its own last beacon before). 0: unlimited, as ArduSim.
 */
range_m: number, 
/**
 * Mean length of a burst of lost beacons on one sender-receiver link, beacons: losses follow
 * a Gilbert-Elliott chain (a beacon is lost in its bad state) whose stationary loss is `loss`.
 * 0: independent losses, ArduSim's (their bursts last 1 / (1 - loss) beacons on average).
 */
loss_burst: number, };

/**
 * Thresholds for the metrics.
 */
export type MetricsParams = { 
/**
 * Two airborne drones closer than this are a possible collision (and a loss of separation),
 * m. 10 m: ArduSim's threshold.
 */
collision_distance_m: number, 
/**
 * How far ahead a conflict is predicted, s: a pair whose straight-line extrapolation comes
 * inside the collision distance within this time is in conflict. 30 s: a few times the
 * 4 to 8 s two of these drones need to stop or swerve at 10 m/s (BlueSky's 300 s is
 * for airliners).
 */
lookahead_s: number, 
/**
 * How often conflicts are detected, s: a multiple of the physics step. 1 s, BlueSky's
 * `asas_dt`; the prediction looks 30 s ahead, so a finer interval changes little but costs.
 */
conflict_interval_s: number, 
/**
 * A drone that gets no closer to its waypoint for this long is stalled, s. 30 s: six beacon
 * timeouts; long enough that no D-FFP manoeuvre of table 5.1 counts (the longest overhead
 * is 14 s), short enough that FFP's head-on stand-off (the two drones held face to face
 * for 44 s until the noise tips them aside) does.
 */
stall_s: number, 
/**
 * Vertical half-height of the protected zone, m: with it, a pair is in LoS (and in conflict)
 * while it is closer than `collision_distance_m` horizontally and than this vertically
 * (BlueSky's cylinder). 0: the sphere of radius `collision_distance_m`, the thesis's measure.
 */
los_half_height_m: number, };

/**
 * SD-FFP, our safe variant of D-FFP (protocol `sdffp`). It flies the `dffp` section's lobe
 * (the thesis's law and defaults) and adds what is here; see `protocol::sdffp`.
 */
export type SdffpParams = { 
/**
 * Radius of the braking core for a pair that is not closing, m: inside it the obstacle
 * pushes at full strength (20 m/s, twice the pull) whatever the lobes. 12 m: the 10 m
 * collision distance and 2 m for the beacon noise.
 */
core_m: number, 
/**
 * What the drones fly before they react, s: the core grows by closing speed times this.
 * 0.4 s: a control period and a beacon period.
 */
reaction_s: number, 
/**
 * Beyond the core's full-strength radius the push falls linearly to 0 over this, m. 10 m.
 */
core_falloff_m: number, 
/**
 * How far ahead conflicts are predicted, s (never past the drone's waypoint). 10 s: a
 * drone at 10 m/s needs about 4 s to swerve 20 m within 2.5 m/s², so there is margin.
 */
horizon_s: number, 
/**
 * Protected radius of the predicted conflicts, m: a pair predicted to pass closer than this
 * within the horizon gets D-FFP's field (all of it below half this miss) and the velocity
 * change that moves its closest approach out to this. 20 m: twice the collision distance,
 * for the beacon noise and the velocity estimate's error.
 */
protected_m: number, 
/**
 * Without the tracker (`tracker.enabled` false), the window over which each obstacle's
 * velocity is estimated from its beacons, s (the difference of the beacon held now and the
 * one held this long ago). 1 s: five beacons, so the 0.5 m noise gives about 0.7 m/s of error.
 */
velocity_window_s: number, 
/**
 * Where a drone waits its turn for a shared waypoint or end, m from the point
 * (`protocol::sequencing`: first come, first served). 50 m: beyond the 12 m core and its
 * 10 m falloff from a drone at the point and from any other end within the 20 m of a
 * shared point, and spaced round a pad wide enough that eight waiting drones keep 15 m.
 * 0 switches the rule off.
 */
hold_m: number, };

/**
 * ORCA, the velocity-obstacle reference (protocol `orca`): horizontal ORCA (van den Berg et
 * al. 2011, through the `dodgy_2d` crate) on the same beacons and airframe.
 */
export type OrcaParams = { 
/**
 * How far ahead a velocity must stay collision-free, s. 5 s: long enough that two drones
 * closing at 20 m/s start to give way 100 m apart, short enough not to react to traffic
 * that will have moved on.
 */
time_horizon_s: number, 
/**
 * Each drone's radius, m; two drones keep 2 × radius apart. 7.5 m: the 10 m collision
 * distance plus 5 m for what ORCA does not model (2.5 m/s² of acceleration, 0.2 s of
 * control period, 0.5 m of beacon noise).
 */
radius_m: number, 
/**
 * The window of the beacon velocity estimate without the tracker, s, as
 * `sdffp.velocity_window_s`. 1 s.
 */
velocity_window_s: number, };

/**
 * What a drone makes of its neighbours' beacons: one constant-velocity Kalman filter per
 * neighbour, with the sender's GNSS error as a state, predicted to each control step.
 */
export type TrackerParams = { 
/**
 * Whether SD-FFP and ORCA see their neighbours through the tracker. true; false: the raw
 * beacons, with the velocity of two beacons a `velocity_window_s` apart.
 */
enabled: boolean, 
/**
 * How fast a neighbour's velocity may change, m/s^2: the filter's white acceleration has
 * this squared per second as its density. 1 m/s^2: at the default 0.5 m noise its velocity
 * is about as uncertain as two beacons 1 s apart give (0.76 against 0.71 m/s per axis) and
 * lags about as much in a 1.6 m/s^2 turn (0.9 m/s), while heavier noise is averaged far
 * better (1.2 against 4.2 m/s at 3 m); more follows a swerve sooner and is noisier.
 */
accel_m_s2: number, 
/**
 * Standard deviations of a neighbour's tracked position added to the distances kept, dimensionless:
 * SD-FFP's core and protected radius, the neighbour's radius in ORCA. 2: a pair of 2-sigma
 * errors; 0.7 m at the default 0.5 m noise, about 4 m with the `field` channel's GNSS error.
 */
widen_sigmas: number, };

/**
 * The ArduSim-like model, to test what explains FFP's gap to ArduSim's table 5.1. Off by
 * default; each part can be switched off alone by setting it to 0.
 */
export type ArduSimParams = { 
/**
 * Whether the model below is on. false: the documented model.
 */
enabled: boolean, 
/**
 * Time constant of the velocity response, s: the airframe's acceleration is
 * (command - velocity) / tau, still capped at `drone.accel_h`. 0.5 s = 1 / PSC_VELXY_P
 * (ArduCopter's velocity-loop gain, 2.0 per second). 0: no lag.
 */
velocity_tau_s: number, 
/**
 * Beaconed coordinates are truncated to multiples of this, m. 1 m: ArduSim's magnetics
 * protocol reads a beacon's x, y, z with `getInt` (Message.processLocation). 0: exact.
 */
beacon_quantum_m: number, 
/**
 * Whether a drone stops beaconing once its mission is done, as ArduSim's magnetics protocol
 * does (`communication.stopCommunication()` before `land()`): the others keep its last
 * beacon for the 5 s timeout and then forget it, while it is still descending. true.
 */
silent_landing: boolean, 
/**
 * A drone knows its own position (to beacon it and to compute its field) only as often
 * as this, s, rounded to the physics step. 0.25 s: ArduSim sets SR0_POSITION to 4 Hz
 * (GPSEnableThread). 0: always.
 */
telemetry_period_s: number, };

/**
 * One slider of the lab: a parameter's path, label, unit and sensible range.
 */
export type ParamInfo = { 
/**
 * Dotted path, as [`Params::get`] takes.
 */
path: string, 
/**
 * Short label.
 */
label: string, 
/**
 * Unit, empty when dimensionless.
 */
unit: string, 
/**
 * Slider minimum.
 */
min: number, 
/**
 * Slider maximum.
 */
max: number, 
/**
 * Slider step.
 */
step: number, 
/**
 * The default value.
 */
default: number, 
/**
 * The section it belongs to (`dffp`), the file's top-level key.
 */
section: string, 
/**
 * What it is, in one sentence: the first of its documentation.
 */
doc: string, };

/**
 * A scenario: the drones and their routes. Metres, x east, y north, z up.
 */
export type Scenario = { 
/**
 * Always `dffp-scenario/1`; optional in files.
 */
format: string, 
/**
 * Short name, e.g. `CR90`.
 */
name: string, 
/**
 * One line on what the scenario shows.
 */
description: string, 
/**
 * The drones, in order (the order breaks ties, see `protocol::escape_direction`).
 */
drones: Array<DroneSpec>, 
/**
 * The run stops here, s; a cooperating drone not at its last waypoint by then has not completed.
 */
time_limit_s: number, };

/**
 * One drone of a scenario.
 */
export type DroneSpec = { 
/**
 * Unique name.
 */
id: string, 
/**
 * `route[0]` is where it starts, hovering; then the waypoints in order. m.
 */
route: Array<[number, number, number]>, 
/**
 * Whether it runs the protocol; `false` flies its route regardless (an intruder).
 */
avoids: boolean, 
/**
 * When it leaves `route[0]`, s after the start; it hovers there until then.
 */
depart_s: number, 
/**
 * Whether it lands after its last waypoint; `false` hovers there (and stays an obstacle).
 */
land: boolean, };

/**
 * One line of the built-in catalogue, as `dffp scenarios --json` and `dffp.scenarios()` list it.
 */
export type ScenarioInfo = { 
/**
 * The name to load it by.
 */
name: string, 
/**
 * One line on what it shows.
 */
description: string, 
/**
 * How many drones fly it.
 */
drones: number, };

/**
 * The figures of one run, exactly what `dffp run --json` and `dffp.run()` print (read back
 * when the page hands a worker's runs to the core to assemble or export).
 */
export type RunReport = { 
/**
 * Scenario name.
 */
scenario: string, 
/**
 * The protocol the cooperating drones flew.
 */
protocol: Protocol, 
/**
 * Seed of the noise and loss draws.
 */
seed: number, 
/**
 * Every cooperating drone reached its last waypoint within the time limit.
 */
completed: boolean, 
/**
 * Until the last cooperating drone reached its last waypoint, s; null if not completed.
 */
mission_time_s: number | null, 
/**
 * The same scenario flown with protocol `none`, s.
 */
baseline_time_s: number | null, 
/**
 * mission_time_s - baseline_time_s (the thesis's "ST"), s.
 */
overhead_s: number | null, 
/**
 * Smallest 3-D distance between two airborne drones, m; null with fewer than two.
 */
min_separation_m: number | null, 
/**
 * Distinct pairs of airborne drones that came closer than 10 m.
 */
possible_collisions: number, 
/**
 * The protected zone the LoS, the intrusion and the conflicts are counted in: the sphere of
 * `metrics.collision_distance_m`, or the cylinder of `metrics.los_half_height_m`.
 */
los_zone: Zone, 
/**
 * Times a pair entered the protected zone (a loss of separation, LoS).
 */
los_events: number, 
/**
 * Pair-seconds inside the collision distance, s.
 */
los_time_s: number, 
/**
 * (R - d_min) / R over the LoS, 0 when there was none.
 */
max_intrusion: number, 
/**
 * Times a pair entered conflict: predicted, by straight lines, to come inside R within
 * `metrics.lookahead_s`.
 */
conflicts: number, 
/**
 * Intrusion prevention rate, (conflicts - los_events) / conflicts; null with no conflict.
 */
ipr: number | null, 
/**
 * Domino effect parameter, conflicts / conflicts of the `none` run - 1; null when that
 * run had none (or is not known).
 */
dep: number | null, 
/**
 * Mean over the mission's drones that finished of planned / flown path length.
 */
route_efficiency: number | null, 
/**
 * The mission's drones `route_efficiency` leaves out: those that did not finish (or had
 * nothing to fly).
 */
route_efficiency_left_out: number, 
/**
 * Sum over those drones of flown - planned path length, m.
 */
extra_distance_m: number | null, 
/**
 * Per drone, in scenario order.
 */
drones: Array<DroneReport>, 
/**
 * `completed`, `time_limit` (some unfinished drone was still getting closer) or `stalled`
 * (every unfinished drone was stalled); null while the run goes on.
 */
ended: Ended | null, 
/**
 * Every stall, in the order detected: a drone without progress toward its waypoint for
 * `metrics.stall_s` (see `metrics::stalls`). Empty when none.
 */
stalls: Array<StallReport>, };

/**
 * One drone's figures.
 */
export type DroneReport = { 
/**
 * Drone id.
 */
id: string, 
/**
 * When it reached its last waypoint, s; null if it did not.
 */
time_s: number | null, 
/**
 * Distance flown until then (or until the end), m.
 */
path_length_m: number, 
/**
 * Its smallest distance to another airborne drone, m.
 */
min_separation_m: number | null, 
/**
 * LoS entries of the pairs it is in.
 */
los_events: number, 
/**
 * Seconds in LoS, summed over the pairs it is in, s.
 */
los_time_s: number, 
/**
 * Its deepest intrusion, (R - d_min) / R, 0 when none.
 */
max_intrusion: number, 
/**
 * Conflict entries of the pairs it is in.
 */
conflicts: number, 
/**
 * Planned / flown path length; null if it did not finish.
 */
route_efficiency: number | null, 
/**
 * Flown - planned path length, m; null if it did not finish.
 */
extra_distance_m: number | null, };

/**
 * What the no-avoidance run of a scenario gives the others: its mission time (for the
 * overhead) and its conflicts (for the domino effect parameter).
 */
export type Baseline = { 
/**
 * Mission time with protocol `none`, s; null if even that does not complete.
 */
time_s: number | null, 
/**
 * Conflict events with protocol `none`.
 */
conflicts: number, };

/**
 * One stall.
 */
export type StallReport = { 
/**
 * Drone id.
 */
id: string, 
/**
 * Its last progress toward its waypoint before the stall, s.
 */
since_s: number, 
/**
 * When it made progress again (or was dropped by the user, or its mission ended), s; null
 * while still stalled at the end.
 */
until_s: number | null, 
/**
 * Where it was when the stall was detected (`metrics.stall_s` after `since_s`), m.
 */
pos: [number, number, number], };

/**
 * How a run ended, as `run --json` reports it.
 */
export type Ended = "completed" | "time_limit" | "stalled";

/**
 * One D-FFP setting of the sweep.
 */
export type Setting = { 
/**
 * Full-repulsion radius, m.
 */
fr_dist: number, 
/**
 * Falloff length, m.
 */
alpha: number, 
/**
 * Lobe sharpness, dimensionless.
 */
dir_factor: number, 
/**
 * Omnidirectional floor, dimensionless.
 */
dir_ratio: number, };

/**
 * The values each of the four parameters takes; the sweep flies every combination.
 */
export type SweepGrid = { 
/**
 * m
 */
fr_dist: Array<number>, 
/**
 * m
 */
alpha: Array<number>, 
/**
 * dimensionless
 */
dir_factor: Array<number>, 
/**
 * dimensionless
 */
dir_ratio: Array<number>, };

/**
 * One setting's missions.
 */
export type SweepRow = { 
/**
 * The setting.
 */
setting: Setting, 
/**
 * Sum of the overheads, s (null if a mission did not complete); with several seeds, the
 * mean over the seeds of that sum.
 */
total_overhead_s: number | null, 
/**
 * Smallest separation over the missions (and the seeds), m.
 */
min_separation_m: number | null, 
/**
 * Every mission completed and stayed at or above the collision distance (with every seed).
 */
safe: boolean, 
/**
 * Losses of separation over the missions (see `RunReport::los_events`).
 */
los_events: number, 
/**
 * With `seeds`: the spread over the seeds.
 */
stats?: SweepStats, 
/**
 * The runs, in [`SWEEP_MISSIONS`] order (and, with several seeds, seed order within each).
 */
runs: Array<RunReport>, };

/**
 * A whole sweep's result, as `dffp sweep --json` prints it (rows of type `W`: the core's
 * [`SweepRow`]; in the page, the rows its workers sent, handed through as they are).
 */
export type SweepResult = { 
/**
 * Missions flown (settings x missions x seeds).
 */
missions: number, 
/**
 * Wall time, s (0 where it is not measured).
 */
wall_time_s: number, 
/**
 * Settings that keep every mission at or above the collision distance.
 */
safe_settings: number, 
/**
 * With `seeds`: the seeds each setting flew.
 */
seeds?: number[], 
/**
 * Every setting, ranked.
 */
ranked: Array<SweepRow>, };

/**
 * Where a drone is in its mission. The number is its code in the per-frame state
 * ([`super::frame::STATUS`]); the front end reads the codes from the generated types.
 */
export type Status = "waiting" | "flying" | "landing" | "landed" | "hovering";

/**
 * Which avoidance law a cooperating drone flies. Written (JSON, reports, files) as its name,
 * `none`, `ffp`, `dffp`, `sdffp` or `orca`; read in any case, `d-ffp` and `sd-ffp` too.
 */
export type Protocol = "none" | "ffp" | "dffp" | "sdffp" | "orca";

/**
 * One drone's last control step, every number, and the `dffp step` line that reproduces it.
 */
export type Inspection = { 
/**
 * The drone's order in the scenario.
 */
drone: number, 
/**
 * Its id.
 */
id: string, 
/**
 * Its mission status now.
 */
status: Status, 
/**
 * Whether the user holds it now (a held drone takes no control step).
 */
held: boolean, 
/**
 * The physics step the control step was taken at.
 */
tick: number, 
/**
 * ... in s of simulated time.
 */
time_s: number, 
/**
 * The step's input, exactly as `dffp step` reads a line.
 */
input: StepInput, 
/**
 * What `dffp step` answers to it: the command the drone flies.
 */
output: StepOutput, 
/**
 * Every intermediate number of the step.
 */
explanation: Explanation, 
/**
 * The beacon behind each row of `explanation.obstacles`, in the same order.
 */
beacons: Array<HeardBeacon>, 
/**
 * Drones it had heard of that were beyond the field's reach (they push exactly nothing).
 */
heard_beyond: number, };

/**
 * What a drone knew of one obstacle: the beacon behind an inspector row.
 */
export type HeardBeacon = { 
/**
 * The sender's order in the scenario.
 */
index: number, 
/**
 * The sender's id.
 */
id: string, 
/**
 * How old the beacon was at the step, s (sent to used).
 */
age_s: number, 
/**
 * The error it carried: the white noise plus the sender's GNSS error, m (the heard position
 * less the sender's position when it sent it, before any truncation to whole metres).
 */
noise: [number, number, number], 
/**
 * What the drone's tracker made of this neighbour at the step (SD-FFP and ORCA with
 * `tracker.enabled`); absent otherwise.
 */
track?: Tracked, };

/**
 * One neighbour's track at a control step, beside the beacon heard: the position and velocity
 * the protocol used, with their uncertainty.
 */
export type Tracked = { 
/**
 * The position of the newest beacon heard, m.
 */
heard_pos: [number, number, number], 
/**
 * The tracked position at the step, m (the row's position).
 */
pos: [number, number, number], 
/**
 * The tracked velocity, m/s.
 */
vel: [number, number, number], 
/**
 * The standard deviation of the position on each axis, m.
 */
pos_sigma_m: number, 
/**
 * The standard deviation of the velocity on each axis, m/s.
 */
vel_sigma_m_s: number, };

/**
 * The protected zone of the LoS and conflict measures.
 */
export type Zone = { 
/**
 * Its radius (horizontal, for the cylinder), m.
 */
radius_m: number, 
/**
 * The cylinder's vertical half-height, m; null for the sphere.
 */
half_height_m: number | null, };

/**
 * One line of `dffp step`'s input: everything one control step depends on.
 */
export type StepInput = { 
/**
 * The law of the step: `none`, `ffp`, `dffp`, `sdffp` or `orca`.
 */
protocol: Protocol, 
/**
 * Parameters by flat name (`fr_dist`, `alpha`, `dir_factor`, ...; see `flat_params`);
 * the rest keep their defaults.
 */
params: Record<string, number>, 
/**
 * The deciding drone.
 */
self: SelfInput, 
/**
 * The waypoint it flies to, m.
 */
target: [number, number, number], 
/**
 * What it has heard of the others.
 */
others: Array<OtherInput>, };

/**
 * The deciding drone in a [`StepInput`].
 */
export type SelfInput = { 
/**
 * Position, m.
 */
pos: [number, number, number], 
/**
 * Compass heading, rad.
 */
heading: number, 
/**
 * Its velocity, m/s (read by sdffp and orca; at rest when absent).
 */
vel?: [number, number, number], 
/**
 * D-FFP's virtual floor before the step, m (floor_min when absent).
 */
virtual_floor: number | null, 
/**
 * D-FFP's virtual ceiling before the step, m (ceiling_max when absent).
 */
virtual_ceiling: number | null, };

/**
 * One obstacle heard, in a [`StepInput`].
 */
export type OtherInput = { 
/**
 * Beaconed position, m.
 */
pos: [number, number, number], 
/**
 * Beaconed heading, rad.
 */
heading: number, 
/**
 * Its velocity as estimated from its beacons, m/s (read by sdffp and orca; hovering when
 * absent).
 */
vel?: [number, number, number], 
/**
 * The standard deviation of its tracked position on each axis, m (sdffp and orca keep
 * `tracker.widen_sigmas` of them more; exactly known when absent).
 */
pos_sigma_m?: number, };

/**
 * The answer to one step, m/s and rad.
 */
export type StepOutput = { 
/**
 * Attraction toward the target.
 */
attraction: [number, number, number], 
/**
 * Total repulsion, after the gain.
 */
repulsion: [number, number, number], 
/**
 * The clamped command.
 */
command: [number, number, number], 
/**
 * Yaw command, rad.
 */
yaw: number, 
/**
 * Virtual floor after the step (updated by D-FFP only), m.
 */
virtual_floor: number, 
/**
 * Virtual ceiling after the step, m.
 */
virtual_ceiling: number, };

/**
 * A whole control step, every intermediate number. m, m/s, rad.
 */
export type Explanation = { 
/**
 * The law of the step.
 */
protocol: Protocol, 
/**
 * The drone's own position, m.
 */
pos: [number, number, number], 
/**
 * Its heading, rad.
 */
heading: number, 
/**
 * The waypoint it flies to, m.
 */
target: [number, number, number], 
/**
 * 3-D distance to the waypoint, m.
 */
to_target_m: number, 
/**
 * The slow-down factor: 1 from t_dist on, 0.5 inside.
 */
beta: number, 
/**
 * The pull toward the waypoint, m/s.
 */
attraction: [number, number, number], 
/**
 * repulsion_gain * max_speed: a strength of 1 pushes this hard, m/s.
 */
push_scale: number, 
/**
 * The obstacles heard, in sender order.
 */
obstacles: Array<ObstacleTerm>, 
/**
 * The sum of the pushes, m/s.
 */
repulsion: [number, number, number], 
/**
 * attraction + repulsion before the clamp, m/s.
 */
sum: [number, number, number], 
/**
 * Its length, m/s.
 */
sum_speed: number, 
/**
 * Whether the sum was longer than max_speed and rescaled to it.
 */
clamped: boolean, 
/**
 * The command flown, m/s.
 */
command: [number, number, number], 
/**
 * The yaw command, rad.
 */
yaw: number, 
/**
 * The virtual floor and ceiling before this step, m.
 */
limits_before: VirtualLimits, 
/**
 * ... and after it (updated by D-FFP only), m.
 */
limits_after: VirtualLimits, 
/**
 * D-FFP: the factor on every vertical push this step, or null when none applies.
 */
z_reduction: number | null, 
/**
 * D-FFP: the lobe's half-width pi / (2 dir_factor), rad; null otherwise.
 */
lobe_half_width: number | null, };

/**
 * One obstacle's row in the inspector. Angles in rad, distances in m, pushes in m/s.
 */
export type ObstacleTerm = { 
/**
 * The sender's order in the scenario.
 */
index: number, 
/**
 * The heard (beaconed) position, m.
 */
pos: [number, number, number], 
/**
 * The heard heading, rad.
 */
heading: number, 
/**
 * 3-D distance from this drone, m.
 */
distance: number, 
/**
 * gamma(d) of this protocol's field, in [0, 1].
 */
gamma: number, 
/**
 * Angle of the obstacle from this drone's heading, rad in [0, pi] (D-FFP's theta for F1;
 * shown for FFP too, which does not use it).
 */
theta_self: number, 
/**
 * Angle of this drone from the obstacle's heading, rad in [0, pi] (D-FFP's theta for F2).
 */
theta_other: number, 
/**
 * D-FFP: this drone's lobe toward the obstacle, F(theta_self); null for FFP.
 */
f1: number | null, 
/**
 * D-FFP: the obstacle's lobe toward this drone, F(theta_other); null for FFP.
 */
f2: number | null, 
/**
 * D-FFP: max(F1, F2); null for FFP.
 */
f_max: number | null, 
/**
 * The dimensionless strength: gamma for FFP, gamma * max(F1, F2) for D-FFP.
 */
strength: number, 
/**
 * Which part of the field caught it.
 */
catch: Catch, 
/**
 * D-FFP: the factor on this push's vertical part (the same for every obstacle), or null.
 */
z_factor: number | null, 
/**
 * Its push after the gain, m/s (what it adds to the repulsion; FFP's is horizontal).
 */
push: [number, number, number], };

/**
 * Which part of the field pushed an obstacle away, for the inspector's colours.
 */
export type Catch = "own" | "other" | "floor" | "omni" | "none";

/**
 * The virtual floor and ceiling, m above ground: D-FFP never pushes a drone through them.
 */
export type VirtualLimits = { 
/**
 * Virtual floor, m.
 */
floor: number, 
/**
 * Virtual ceiling, m.
 */
ceiling: number, };

/**
 * A setting's figures over several seeds (`--seeds N`).
 */
export type SweepStats = { 
/**
 * The total overhead of each seed (the sum over the missions), summarised over the seeds, s.
 */
total_overhead_s: Summary, 
/**
 * The smallest separation of each seed (over the missions), summarised over the seeds, m.
 */
min_separation_m: Summary, 
/**
 * The smallest separation of any run, m: the worst case.
 */
worst_min_separation_m: number | null, 
/**
 * Runs (missions x seeds) below the collision distance.
 */
below_collision_runs: number, 
/**
 * below_collision_runs / runs.
 */
below_collision_share: number, };

/**
 * A sample's summary. Values are rounded to 1e-6 like the reports; everything is null when no
 * run gave a value, and the spread and the interval are null with fewer than two values.
 */
export type Summary = { 
/**
 * Runs that gave a value.
 */
n: number, 
/**
 * Runs that gave none (null in the report: e.g. an overhead when the run did not complete).
 */
missing: number, 
/**
 * The mean.
 */
mean: number | null, 
/**
 * The sample standard deviation (n − 1 in the denominator).
 */
sd: number | null, 
/**
 * Student's t 95 % confidence interval of the mean, [low, high].
 */
ci95: [number, number] | null, 
/**
 * The smallest value.
 */
min: number | null, 
/**
 * The largest value.
 */
max: number | null, };

/**
 * The kinds of a checked number's error, a stable code for each of the message's fixed
 * wordings (`must be between {lo} and {hi} (got {v})`), so that a caller can word the same
 * error in another language from the message's field path and numbers.
 */
export type Problem = "not_finite" | "not_positive" | "negative" | "out_of_range" | "not_above" | "no_such_parameter";

/**
 * A cell's figures over its runs (one per seed).
 */
export type CellSummary = { 
/**
 * Runs that completed.
 */
completed_runs: number, 
/**
 * Runs whose minimum separation fell below the collision distance.
 */
below_collision_runs: number, 
/**
 * below_collision_runs / runs.
 */
below_collision_share: number, 
/**
 * The smallest minimum separation of any run, m.
 */
worst_min_separation_m: number | null, 
/**
 * Every numeric field of the reports (`NumericField`) summarised over the seeds.
 */
stats: { [field: string]: Summary }, };

/**
 * One cell (a scenario under a protocol) flown with several seeds.
 */
export type CellStats = { 
/**
 * Scenario name (the first seed's, for random missions whose name holds the drone count).
 */
scenario: string, 
/**
 * The protocol flown (the first seed's run's).
 */
protocol: Protocol, 
/**
 * The runs, one per seed, in seed order.
 */
runs: Array<RunReport>, 
/**
 * Runs that completed.
 */
completed_runs: number, 
/**
 * Runs whose minimum separation fell below the collision distance.
 */
below_collision_runs: number, 
/**
 * below_collision_runs / runs.
 */
below_collision_share: number, 
/**
 * The smallest minimum separation of any run, m.
 */
worst_min_separation_m: number | null, 
/**
 * Every numeric field of the reports (`NumericField`) summarised over the seeds.
 */
stats: { [field: string]: Summary }, };

/**
 * An experiment flown with several seeds, as `dffp table|random|run --seeds N --json` print it
 * (cells of type `C`: the core's [`CellStats`]; in the page, the cells its workers sent, handed
 * through as they are).
 */
export type SeededResult = { 
/**
 * The seeds flown, in order (the first is `--seed`, then one up each).
 */
seeds: number[], 
/**
 * The collision distance the shares are counted against, m.
 */
collision_distance_m: number, 
/**
 * How the intervals are computed.
 */
interval: string, 
/**
 * One per cell, in the experiment's order.
 */
cells: Array<CellStats>, };

/**
 * An experiment's result: the command line's `--json` (of runs `R`, cells `C` and sweep rows
 * `W`: the core's own, or in the page the JavaScript objects its workers sent).
 */
export type Output = Array<RunReport> | SeededResult | SweepResult;

/**
 * Which experiment.
 */
export type Kind = "table" | "random" | "sweep";

/**
 * How big an experiment is and what it flies: what the page splits over its workers, counts
 * on its progress bar and shows.
 */
export type PlanSize = { 
/**
 * Which experiment.
 */
kind: Kind, 
/**
 * Units of work ([`Plan::units`]).
 */
units: number, 
/**
 * Missions flown ([`Plan::missions`]).
 */
missions: number, 
/**
 * Missions each unit flies ([`Plan::missions_per_unit`]).
 */
missions_per_unit: number, 
/**
 * The seeds each cell flies.
 */
seeds: number[], 
/**
 * Whether the result carries statistics (`seeds` was given).
 */
seeded: boolean, 
/**
 * The protocols each table unit flies, in order (table 5.1: `none` first).
 */
protocols: Array<Protocol>, 
/**
 * Whether this is the thesis's own experiment ([`Plan::flies_thesis`]).
 */
thesis: boolean, };

/**
 * A grid as a file, `dffp.sweep({grid})` or the page's form gives it; axes left out keep
 * table 4.1's values.
 */
export type GridSpec = { 
/**
 * Optional format tag; when present it must be `dffp-grid/1`.
 */
format?: string, 
/**
 * Full-repulsion radius, m.
 */
fr_dist?: Axis, 
/**
 * Falloff length, m.
 */
alpha?: Axis, 
/**
 * Lobe sharpness.
 */
dir_factor?: Axis, 
/**
 * Omnidirectional floor.
 */
dir_ratio?: Axis, };

/**
 * One axis of a grid: a list of values or a range.
 */
export type Axis = Array<number> | Range;

/**
 * `from` to `to` (inclusive) by `step`.
 */
export type Range = { 
/**
 * The first value.
 */
from: number, 
/**
 * The last value at most.
 */
to: number, 
/**
 * The step, > 0.
 */
step: number, };

/**
 * One row of the thesis's table 5.1 (ArduSim, 2 drones).
 */
export type ThesisRow = { 
/**
 * Scenario name.
 */
scenario: string, 
/**
 * Time with no avoidance, s.
 */
min_time_s: number, 
/**
 * FFP time overhead, s.
 */
ffp_overhead_s: number, 
/**
 * FFP minimum distance, m.
 */
ffp_min_m: number, 
/**
 * D-FFP time overhead, s.
 */
dffp_overhead_s: number, 
/**
 * D-FFP minimum distance, m.
 */
dffp_min_m: number, };

/**
 * The thesis's published figures, for the page to print beside ours.
 */
export type ThesisFigures = { 
/**
 * Table 5.1.
 */
table_5_1: Array<ThesisRow>, 
/**
 * Table 5.2: (drones, total time s, mean minimum distance m, possible collisions).
 */
table_5_2: [number, number, number, number][], 
/**
 * The headline, %.
 */
overhead_cut_pct: number, };

/** The built-in scenarios (`dffp scenarios --json`). */
export const SCENARIOS: ScenarioInfo[] = [
  {
    "name": "CR90",
    "description": "Two tracks crossing at about 88 degrees, 200 m from both starts.",
    "drones": 2
  },
  {
    "name": "SD45",
    "description": "Crossing at 47 degrees, both flying the same general way.",
    "drones": 2
  },
  {
    "name": "OD45",
    "description": "Crossing with headings 133 degrees apart.",
    "drones": 2
  },
  {
    "name": "HO",
    "description": "Head-on: one track flown both ways, meeting in the middle.",
    "drones": 2
  },
  {
    "name": "TO",
    "description": "Takeover: one track, the second drone starts 179 m behind and ends 16 m short of the first.",
    "drones": 2
  },
  {
    "name": "3D",
    "description": "One D-FFP drone at 30 m; three non-avoiding drones on its track climb, descend, climb by 40 m as it approaches.",
    "drones": 4
  },
  {
    "name": "HOALT",
    "description": "Head-on 500 m apart while changing altitude, 30 to 70 m against 70 to 30 m: the lobes look through each other at a slant and D-FFP's vertical push shrinks near its virtual limits.",
    "drones": 2
  },
  {
    "name": "RING4",
    "description": "4 drones on a 200 m circle swap places: every track crosses the centre at once, where the pushes cancel (a local minimum of any radial field).",
    "drones": 4
  },
  {
    "name": "RING8",
    "description": "8 drones on a 200 m circle swap places: every track crosses the centre at once, where the pushes cancel (a local minimum of any radial field).",
    "drones": 8
  },
  {
    "name": "RING16",
    "description": "16 drones on a 200 m circle swap places: every track crosses the centre at once, where the pushes cancel (a local minimum of any radial field).",
    "drones": 16
  },
  {
    "name": "CROSS4",
    "description": "A 4-way crossing, arrivals 1.5 s apart: each drone's swerve puts it in the next one's way (the domino effect).",
    "drones": 4
  },
  {
    "name": "OVERTAKE",
    "description": "A drone at 5 m/s overtaken on its own track by a stream of four at 10 m/s: they close from behind, where its lobe does not look, and must pass it with little room.",
    "drones": 5
  },
  {
    "name": "INTRUDER",
    "description": "A drone that does not avoid crosses the tracks of a cooperative pair flying side by side 30 m apart: the pair must take all the avoidance without pushing each other into it.",
    "drones": 3
  },
  {
    "name": "CONVERGE",
    "description": "Two tracks crossing at 11 degrees: they close at 2 m/s, each sees the other far off its heading (only the omnidirectional floor pushes) and the closest approach is a long way ahead.",
    "drones": 2
  }
];

/** Every parameter with its default (`dffp params`). */
export const DEFAULT_PARAMS: Params = {
  "ffp": {
    "fr_dist": 40.0,
    "alpha": 80.5
  },
  "dffp": {
    "fr_dist": 70.0,
    "alpha": 30.0,
    "dir_factor": 6.0,
    "dir_ratio": 0.2,
    "floor_min": 10.0,
    "ceiling_max": 120.0,
    "limit_margin": 10.0,
    "altitude_band": 3.0
  },
  "control": {
    "max_speed": 10.0,
    "t_dist": 50.0,
    "repulsion_gain": 2.0,
    "waypoint_radius": 5.0,
    "period_s": 0.2
  },
  "drone": {
    "accel_h": 2.5,
    "climb_rate": 2.5,
    "descent_rate": 1.5,
    "accel_z": 1.0,
    "yaw_rate_deg_s": 60.0,
    "physics_dt_s": 0.02
  },
  "comms": {
    "beacon_period_s": 0.2,
    "timeout_s": 5.0,
    "loss": 0.0,
    "latency_s": 0.0,
    "noise_sigma_m": 0.5,
    "gnss_sigma_m": 0.0,
    "gnss_tau_s": 30.0,
    "range_m": 0.0,
    "loss_burst": 0.0
  },
  "metrics": {
    "collision_distance_m": 10.0,
    "lookahead_s": 30.0,
    "conflict_interval_s": 1.0,
    "stall_s": 30.0,
    "los_half_height_m": 0.0
  },
  "sdffp": {
    "core_m": 12.0,
    "reaction_s": 0.4,
    "core_falloff_m": 10.0,
    "horizon_s": 10.0,
    "protected_m": 20.0,
    "velocity_window_s": 1.0,
    "hold_m": 50.0
  },
  "orca": {
    "time_horizon_s": 5.0,
    "radius_m": 7.5,
    "velocity_window_s": 1.0
  },
  "tracker": {
    "enabled": true,
    "accel_m_s2": 1.0,
    "widen_sigmas": 2.0
  },
  "ardusim": {
    "enabled": false,
    "velocity_tau_s": 0.5,
    "beacon_quantum_m": 1.0,
    "silent_landing": true,
    "telemetry_period_s": 0.25
  }
};

/** The lab's sliders. */
export const SLIDERS: ParamInfo[] = [
  {
    "path": "ffp.fr_dist",
    "label": "FFP full-repulsion radius",
    "unit": "m",
    "min": 5.0,
    "max": 150.0,
    "step": 0.5,
    "default": 40.0,
    "section": "ffp",
    "doc": "Full-repulsion radius, m."
  },
  {
    "path": "ffp.alpha",
    "label": "FFP falloff length",
    "unit": "m",
    "min": 1.0,
    "max": 150.0,
    "step": 0.5,
    "default": 80.5,
    "section": "ffp",
    "doc": "Falloff length, m."
  },
  {
    "path": "dffp.fr_dist",
    "label": "D-FFP full-repulsion radius",
    "unit": "m",
    "min": 5.0,
    "max": 150.0,
    "step": 0.5,
    "default": 70.0,
    "section": "dffp",
    "doc": "Full-repulsion radius, m."
  },
  {
    "path": "dffp.alpha",
    "label": "D-FFP falloff length",
    "unit": "m",
    "min": 1.0,
    "max": 150.0,
    "step": 0.5,
    "default": 30.0,
    "section": "dffp",
    "doc": "Falloff length, m."
  },
  {
    "path": "dffp.dir_factor",
    "label": "D-FFP lobe factor",
    "unit": "",
    "min": 0.5,
    "max": 12.0,
    "step": 0.1,
    "default": 6.0,
    "section": "dffp",
    "doc": "Lobe sharpness, dimensionless."
  },
  {
    "path": "dffp.dir_ratio",
    "label": "D-FFP omni floor",
    "unit": "",
    "min": 0.0,
    "max": 1.0,
    "step": 0.01,
    "default": 0.2,
    "section": "dffp",
    "doc": "Omnidirectional floor of the lobe, in [0, 1]."
  },
  {
    "path": "control.t_dist",
    "label": "Slow-down distance",
    "unit": "m",
    "min": 0.0,
    "max": 150.0,
    "step": 1.0,
    "default": 50.0,
    "section": "control",
    "doc": "Distance to the waypoint inside which the attraction halves, m."
  },
  {
    "path": "control.max_speed",
    "label": "Max speed",
    "unit": "m/s",
    "min": 1.0,
    "max": 20.0,
    "step": 0.5,
    "default": 10.0,
    "section": "control",
    "doc": "Speed cap of the command, m/s."
  },
  {
    "path": "control.repulsion_gain",
    "label": "Repulsion gain",
    "unit": "",
    "min": 0.0,
    "max": 5.0,
    "step": 0.1,
    "default": 2.0,
    "section": "control",
    "doc": "Multiplier of the repulsion over the attraction."
  },
  {
    "path": "sdffp.core_m",
    "label": "SD-FFP core radius",
    "unit": "m",
    "min": 0.0,
    "max": 50.0,
    "step": 0.5,
    "default": 12.0,
    "section": "sdffp",
    "doc": "Radius of the braking core for a pair that is not closing, m: inside it the obstacle pushes at full strength (20 m/s, twice the pull) whatever the lobes."
  },
  {
    "path": "sdffp.protected_m",
    "label": "SD-FFP protected radius",
    "unit": "m",
    "min": 0.0,
    "max": 60.0,
    "step": 0.5,
    "default": 20.0,
    "section": "sdffp",
    "doc": "Protected radius of the predicted conflicts, m: a pair predicted to pass closer than this within the horizon gets D-FFP's field (all of it below half this miss) and the velocity change that moves its closest approach out to this."
  },
  {
    "path": "orca.time_horizon_s",
    "label": "ORCA time horizon",
    "unit": "s",
    "min": 0.5,
    "max": 20.0,
    "step": 0.5,
    "default": 5.0,
    "section": "orca",
    "doc": "How far ahead a velocity must stay collision-free, s."
  },
  {
    "path": "orca.radius_m",
    "label": "ORCA radius",
    "unit": "m",
    "min": 1.0,
    "max": 30.0,
    "step": 0.5,
    "default": 7.5,
    "section": "orca",
    "doc": "Each drone's radius, m; two drones keep 2 × radius apart."
  },
  {
    "path": "comms.loss",
    "label": "Packet loss",
    "unit": "",
    "min": 0.0,
    "max": 1.0,
    "step": 0.01,
    "default": 0.0,
    "section": "comms",
    "doc": "Probability that one receiver misses one beacon, in [0, 1]."
  },
  {
    "path": "comms.noise_sigma_m",
    "label": "Position noise",
    "unit": "m",
    "min": 0.0,
    "max": 5.0,
    "step": 0.1,
    "default": 0.5,
    "section": "comms",
    "doc": "Standard deviation of the Gaussian noise on each beaconed coordinate, m."
  }
];

/** The thesis's published figures. */
export const THESIS: ThesisFigures = {
  "table_5_1": [
    {
      "scenario": "CR90",
      "min_time_s": 46.45,
      "ffp_overhead_s": 27.07,
      "ffp_min_m": 62.62,
      "dffp_overhead_s": 5.8,
      "dffp_min_m": 20.79
    },
    {
      "scenario": "SD45",
      "min_time_s": 45.05,
      "ffp_overhead_s": 34.07,
      "ffp_min_m": 92.52,
      "dffp_overhead_s": 10.21,
      "dffp_min_m": 22.13
    },
    {
      "scenario": "OD45",
      "min_time_s": 44.85,
      "ffp_overhead_s": 24.87,
      "ffp_min_m": 26.57,
      "dffp_overhead_s": 4.21,
      "dffp_min_m": 12.08
    },
    {
      "scenario": "HO",
      "min_time_s": 45.09,
      "ffp_overhead_s": 16.02,
      "ffp_min_m": 20.68,
      "dffp_overhead_s": 3.57,
      "dffp_min_m": 13.87
    },
    {
      "scenario": "TO",
      "min_time_s": 155.77,
      "ffp_overhead_s": 23.27,
      "ffp_min_m": 11.02,
      "dffp_overhead_s": 14.91,
      "dffp_min_m": 64.31
    }
  ],
  "table_5_2": [
    [
      10,
      137.72,
      112.7,
      0
    ],
    [
      25,
      152.71,
      33.62,
      4
    ],
    [
      50,
      176.53,
      18.11,
      18
    ]
  ],
  "overhead_cut_pct": 69.11412609736631
};

/** Table 5.1's scenarios, in order. */
export const CANONICAL: string[] = [
  "CR90",
  "SD45",
  "OD45",
  "HO",
  "TO"
];

/** Table 5.2's drone counts. */
export const TABLE_5_2_SIZES: number[] = [
  10,
  25,
  50
];

/** The sweep's missions, in order. */
export const SWEEP_MISSIONS: string[] = [
  "CR90",
  "SD45",
  "OD45",
  "HO"
];

/** Table 4.1's grid, the sweep's default. */
export const TABLE_4_1_GRID: SweepGrid = {
  "fr_dist": [
    50.0,
    60.0,
    70.0
  ],
  "alpha": [
    10.0,
    20.0,
    30.0
  ],
  "dir_factor": [
    2.0,
    4.0,
    6.0
  ],
  "dir_ratio": [
    0.2,
    0.3,
    0.4
  ]
};

/** The numeric fields of a report that the statistics and the CSV read, in order. */
export const NUMERIC_FIELDS: string[] = [
  "mission_time_s",
  "baseline_time_s",
  "overhead_s",
  "min_separation_m",
  "possible_collisions",
  "los_events",
  "los_time_s",
  "max_intrusion",
  "conflicts",
  "ipr",
  "dep",
  "route_efficiency",
  "route_efficiency_left_out",
  "extra_distance_m"
];

/** How the statistics' intervals are computed. */
export const INTERVAL: string = "Student t 95 % confidence interval of the mean";

/** The runs CSV's header line, as the core writes it. */
export const RUNS_CSV_HEADER: string = "scenario,protocol,seed,ffp.fr_dist,ffp.alpha,dffp.fr_dist,dffp.alpha,dffp.dir_factor,dffp.dir_ratio,dffp.floor_min,dffp.ceiling_max,dffp.limit_margin,dffp.altitude_band,control.max_speed,control.t_dist,control.repulsion_gain,control.waypoint_radius,control.period_s,drone.accel_h,drone.climb_rate,drone.descent_rate,drone.accel_z,drone.yaw_rate_deg_s,drone.physics_dt_s,comms.beacon_period_s,comms.timeout_s,comms.loss,comms.latency_s,comms.noise_sigma_m,comms.gnss_sigma_m,comms.gnss_tau_s,comms.range_m,comms.loss_burst,metrics.collision_distance_m,metrics.lookahead_s,metrics.conflict_interval_s,metrics.stall_s,metrics.los_half_height_m,sdffp.core_m,sdffp.reaction_s,sdffp.core_falloff_m,sdffp.horizon_s,sdffp.protected_m,sdffp.velocity_window_s,sdffp.hold_m,orca.time_horizon_s,orca.radius_m,orca.velocity_window_s,tracker.accel_m_s2,tracker.widen_sigmas,ardusim.velocity_tau_s,ardusim.beacon_quantum_m,ardusim.telemetry_period_s,completed,mission_time_s,baseline_time_s,overhead_s,min_separation_m,possible_collisions,los_events,los_time_s,max_intrusion,conflicts,ipr,dep,route_efficiency,route_efficiency_left_out,extra_distance_m,drone,drone_completed,drone_time_s,drone_path_length_m,drone_min_separation_m\n";

/** Seconds between two trajectory rows, by default. */
export const TRAJECTORY_EVERY_S: number = 0.2;

/** Most seeds per cell. */
export const MAX_SEEDS: number = 10000;

/** Most settings per sweep. */
export const MAX_SETTINGS: number = 1000000;

/** Most values per grid axis. */
export const MAX_AXIS_VALUES: number = 10000;

/** Most drone counts per table 5.2. */
export const MAX_SIZES: number = 100;

/** A grid file's format tag. */
export const GRID_FORMAT: string = "dffp-grid/1";

/** Every numeric parameter by its dotted path (the share link's keys). */
export const PARAM_PATHS: string[] = [
  "ffp.fr_dist",
  "ffp.alpha",
  "dffp.fr_dist",
  "dffp.alpha",
  "dffp.dir_factor",
  "dffp.dir_ratio",
  "dffp.floor_min",
  "dffp.ceiling_max",
  "dffp.limit_margin",
  "dffp.altitude_band",
  "control.max_speed",
  "control.t_dist",
  "control.repulsion_gain",
  "control.waypoint_radius",
  "control.period_s",
  "drone.accel_h",
  "drone.climb_rate",
  "drone.descent_rate",
  "drone.accel_z",
  "drone.yaw_rate_deg_s",
  "drone.physics_dt_s",
  "comms.beacon_period_s",
  "comms.timeout_s",
  "comms.loss",
  "comms.latency_s",
  "comms.noise_sigma_m",
  "comms.gnss_sigma_m",
  "comms.gnss_tau_s",
  "comms.range_m",
  "comms.loss_burst",
  "metrics.collision_distance_m",
  "metrics.lookahead_s",
  "metrics.conflict_interval_s",
  "metrics.stall_s",
  "metrics.los_half_height_m",
  "sdffp.core_m",
  "sdffp.reaction_s",
  "sdffp.core_falloff_m",
  "sdffp.horizon_s",
  "sdffp.protected_m",
  "sdffp.velocity_window_s",
  "sdffp.hold_m",
  "orca.time_horizon_s",
  "orca.radius_m",
  "orca.velocity_window_s",
  "tracker.accel_m_s2",
  "tracker.widen_sigmas",
  "ardusim.velocity_tau_s",
  "ardusim.beacon_quantum_m",
  "ardusim.telemetry_period_s"
];

/** The seed when none is given (the command line's and the lab's). */
export const DEFAULT_SEED: number = 5;

/** The most drones the lab page flies live. */
export const MAX_PAGE_DRONES: number = 1000;

/** The named beacon channels (`--channel`, `ChannelPreset`), each with its `comms` section: what a channel picker loads. */
export const CHANNEL_PRESETS: { name: string; comms: CommsParams }[] = [
  {
    "comms": {
      "beacon_period_s": 0.2,
      "gnss_sigma_m": 0.0,
      "gnss_tau_s": 30.0,
      "latency_s": 0.0,
      "loss": 0.0,
      "loss_burst": 0.0,
      "noise_sigma_m": 0.5,
      "range_m": 0.0,
      "timeout_s": 5.0
    },
    "name": "thesis"
  },
  {
    "comms": {
      "beacon_period_s": 0.2,
      "gnss_sigma_m": 2.0,
      "gnss_tau_s": 30.0,
      "latency_s": 0.2,
      "loss": 0.2,
      "loss_burst": 3.0,
      "noise_sigma_m": 0.5,
      "range_m": 300.0,
      "timeout_s": 5.0
    },
    "name": "field"
  }
];

/** The protocols each experiment flies when none are chosen: the thesis's (`Kind::thesis_protocols`). */
export const DEFAULT_PROTOCOLS: Record<Kind, Protocol[]> = {
  "random": [
    "dffp"
  ],
  "sweep": [
    "dffp"
  ],
  "table": [
    "none",
    "ffp",
    "dffp"
  ]
};

/** Offsets into the per-frame state, `STATE.STRIDE` numbers per drone (src/sim/frame.rs). */
export const STATE = {
  STRIDE: 26,
  X: 0,
  VX: 3,
  HEADING: 6,
  STATUS: 7,
  HELD: 8,
  FLOOR: 9,
  CEILING: 10,
  ATTRACTION: 11,
  REPULSION: 14,
  COMMAND: 17,
  WAYPOINT: 20,
  MIN_SEP: 21,
  AVOIDS: 22,
  VIOLATING: 23,
  NEAREST: 24,
  STALLED: 25,
} as const;

/** The head of an inspected step's flat record (src/sim/inspect.rs `head`); `INSPECT_ROW.STRIDE` numbers per obstacle follow. */
export const INSPECT_HEAD = {
  STRIDE: 49,
  DRONE: 0,
  TICK: 1,
  PROTOCOL: 2,
  STATUS: 3,
  HELD: 4,
  POS: 5,
  HEADING: 8,
  TARGET: 9,
  TO_TARGET: 12,
  BETA: 13,
  ATTRACTION: 14,
  PUSH_SCALE: 17,
  REPULSION: 18,
  SUM: 21,
  SUM_SPEED: 24,
  CLAMPED: 25,
  COMMAND: 26,
  YAW: 29,
  FLOOR_BEFORE: 30,
  CEILING_BEFORE: 31,
  FLOOR_AFTER: 32,
  CEILING_AFTER: 33,
  Z_REDUCTION: 34,
  HALF_WIDTH: 35,
  HEARD_BEYOND: 36,
  ROWS: 37,
  PARAMS: 38,
} as const;

/** One obstacle row of an inspected step's flat record (src/sim/inspect.rs `row`). */
export const INSPECT_ROW = {
  STRIDE: 30,
  INDEX: 0,
  POS: 1,
  HEADING: 4,
  DISTANCE: 5,
  GAMMA: 6,
  THETA_SELF: 7,
  THETA_OTHER: 8,
  F1: 9,
  F2: 10,
  F_MAX: 11,
  STRENGTH: 12,
  CATCH: 13,
  Z_FACTOR: 14,
  PUSH: 15,
  AGE_S: 18,
  NOISE: 19,
  HEARD_POS: 22,
  TRACK_VEL: 25,
  POS_SIGMA: 28,
  VEL_SIGMA: 29,
} as const;

/** The head of a field map's flat record, the test drone (src/sim/field_map.rs `head`); `FIELD_ROW.STRIDE` numbers per obstacle it heard follow. */
export const FIELD_HEAD = {
  STRIDE: 6,
  Z: 0,
  HEADING: 1,
  TARGET_Z: 2,
  FLOOR: 3,
  CEILING: 4,
  PUSH_SCALE: 5,
} as const;

/** One obstacle a field map's test drone heard (src/sim/field_map.rs `row`). */
export const FIELD_ROW = {
  STRIDE: 4,
  POS: 0,
  HEADING: 3,
} as const;

/** The head of the law's curves' flat record (src/protocol/explain.rs `law_layout`); three curves of `N` samples follow: D-FFP's F(theta), FFP's and D-FFP's gamma(d). */
export const LAW = {
  STRIDE: 8,
  N: 0,
  HALF_WIDTH: 1,
  FLOOR: 2,
  REACH_FFP: 3,
  REACH_DFFP: 4,
  FULL_FFP: 5,
  FULL_DFFP: 6,
  TOP: 7,
} as const;

/** The thesis's table 5.1 (ArduSim, src/experiments/thesis.rs): no-avoidance time, overheads, minimum distances (s, m). */
export const THESIS_TABLE_5_1 = [{"scenario":"CR90","min_time_s":46.45,"ffp_overhead_s":27.07,"ffp_min_m":62.62,"dffp_overhead_s":5.8,"dffp_min_m":20.79},{"scenario":"SD45","min_time_s":45.05,"ffp_overhead_s":34.07,"ffp_min_m":92.52,"dffp_overhead_s":10.21,"dffp_min_m":22.13},{"scenario":"OD45","min_time_s":44.85,"ffp_overhead_s":24.87,"ffp_min_m":26.57,"dffp_overhead_s":4.21,"dffp_min_m":12.08},{"scenario":"HO","min_time_s":45.09,"ffp_overhead_s":16.02,"ffp_min_m":20.68,"dffp_overhead_s":3.57,"dffp_min_m":13.87},{"scenario":"TO","min_time_s":155.77,"ffp_overhead_s":23.27,"ffp_min_m":11.02,"dffp_overhead_s":14.91,"dffp_min_m":64.31}] as const;

/** Absent values in the flat records (src/layout.rs). */
export const NONE = -1;

/** `dffp step`'s flat parameter names, in the order of `INSPECT_HEAD.PARAMS` (src/step.rs). */
export const FLAT_NAMES = ['fr_dist', 'alpha', 'dir_factor', 'dir_ratio', 'floor_min', 'ceiling_max', 'limit_margin', 'altitude_band', 'max_speed', 't_dist', 'repulsion_gain'] as const;

/** The protocols by code, as `INSPECT_HEAD.PROTOCOL` gives it (`Protocol::ALL`). */
export const PROTOCOLS = ['none', 'ffp', 'dffp', 'sdffp', 'orca'] as const;

/** Every protocol but `none`, the no-avoidance baseline: those a table may fly besides it. */
export const AVOIDING_PROTOCOLS = ['ffp', 'dffp', 'sdffp', 'orca'] as const;

/** The four D-FFP parameters a sweep varies, outermost first (src/experiments/sweep.rs `AXES`). */
export const GRID_AXES = ['fr_dist', 'alpha', 'dir_factor', 'dir_ratio'] as const;
export type GridAxis = (typeof GRID_AXES)[number];

/** What caught an obstacle, by code, as `INSPECT_ROW.CATCH` gives it (`Catch::ALL`). */
export const CATCHES = ['own', 'other', 'floor', 'omni', 'none'] as const;

/** The thesis's comparison, the lab's two panes when nothing else is asked (`Protocol::COMPARED`). */
export const COMPARED_PROTOCOLS = ['ffp', 'dffp'] as const;

/** The field each protocol flies, by its parameter section, or null for none (`Protocol::field`): what the lab draws round each drone. */
export const FIELD_SECTION = { none: null, ffp: 'ffp', dffp: 'dffp', sdffp: 'dffp', orca: null } as const;

/** The status codes in `STATE.STATUS` (src/sim/mission.rs). */
export const STATUS = {
  Waiting: 0,
  Flying: 1,
  Landing: 2,
  Landed: 3,
  Hovering: 4,
} as const;
export type StatusCode = (typeof STATUS)[keyof typeof STATUS];
