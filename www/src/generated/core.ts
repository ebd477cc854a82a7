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
noise_sigma_m: number, };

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
 * 4 to 8 s two of these drones need to stop or swerve at 10 m/s (issue 10's setting;
 * BlueSky's 300 s is for airliners).
 */
lookahead_s: number, 
/**
 * How often conflicts are detected, s: a multiple of the physics step. 1 s, BlueSky's
 * `asas_dt`; the prediction looks 30 s ahead, so a finer interval changes little but costs.
 */
conflict_interval_s: number, };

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
 * The window over which each obstacle's velocity is estimated from its beacons, s (the
 * difference of the beacon held now and the one held this long ago). 1 s: five beacons,
 * so the 0.5 m noise gives about 0.7 m/s of error.
 */
velocity_window_s: number, };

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
 * The window of the beacon velocity estimate, s, as `sdffp.velocity_window_s`. 1 s.
 */
velocity_window_s: number, };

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
default: number, };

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
 * The figures of one run, exactly what `dffp run --json` and `dffp.run()` print.
 */
export type RunReport = { 
/**
 * Scenario name.
 */
scenario: string, 
/**
 * `none`, `ffp` or `dffp`.
 */
protocol: string, 
/**
 * Seed of the noise and loss draws.
 */
seed: bigint, 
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
possible_collisions: bigint, 
/**
 * Times a pair entered the collision distance (a loss of separation, LoS).
 */
los_events: bigint, 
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
conflicts: bigint, 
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
 * Sum over those drones of flown - planned path length, m.
 */
extra_distance_m: number | null, 
/**
 * Per drone, in scenario order.
 */
drones: Array<DroneReport>, };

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
los_events: bigint, 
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
conflicts: bigint, 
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
conflicts: bigint, };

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
 * Sum of the overheads, s (null if a mission did not complete).
 */
total_overhead_s: number | null, 
/**
 * Smallest separation over the missions, m.
 */
min_separation_m: number | null, 
/**
 * Every mission completed and stayed at or above the collision distance.
 */
safe: boolean, 
/**
 * Losses of separation over the missions (see `RunReport::los_events`).
 */
los_events: bigint, 
/**
 * The runs, in [`SWEEP_MISSIONS`] order.
 */
runs: Array<RunReport>, };

/**
 * A whole sweep's result, as `dffp sweep --json` prints it.
 */
export type SweepResult = { 
/**
 * Missions flown (settings x missions).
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
 * Every setting, ranked.
 */
ranked: Array<SweepRow>, };

/** Offsets into the per-frame state, `STATE.STRIDE` numbers per drone (src/sim/frame.rs). */
export const STATE = {
  STRIDE: 25,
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
} as const;

/** The status codes in `STATE.STATUS` (src/sim/mission.rs). */
export const STATUS = {
  Waiting: 0,
  Flying: 1,
  Landing: 2,
  Landed: 3,
  Hovering: 4,
} as const;
export type StatusCode = (typeof STATUS)[keyof typeof STATUS];
