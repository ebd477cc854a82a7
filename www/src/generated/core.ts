// Generated from the Rust core by tests/typescript.rs (`npm run gen-types`); do not edit.
// A type or offset renamed in Rust changes this file, and `tsc` then points at every use.

/**
 * All parameters of a run.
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
metrics: MetricsParams, };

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
 * Two airborne drones closer than this are a possible collision, m. 10 m: ArduSim's threshold.
 */
collision_distance_m: number, 
/**
 * A drone that gets no closer to its waypoint for this long is stalled, s. 30 s: six beacon
 * timeouts; long enough that no D-FFP manoeuvre of table 5.1 counts (the longest overhead
 * is 14 s), short enough that FFP's head-on stand-off (the two drones held face to face
 * for 44 s until the noise tips them aside) does.
 */
stall_s: number, };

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
min_separation_m: number | null, };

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

/** The status codes in `STATE.STATUS` (src/sim/mission.rs). */
export const STATUS = {
  Waiting: 0,
  Flying: 1,
  Landing: 2,
  Landed: 3,
  Hovering: 4,
} as const;
export type StatusCode = (typeof STATUS)[keyof typeof STATUS];
