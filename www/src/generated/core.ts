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
collision_distance_m: number, };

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
 * The figures of one run, exactly what `dffp run --json` and `dffp.run()` print (read back
 * when the page hands a worker's runs to the core to assemble or export).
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
min_separation_m: number | null, };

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
 * With `seeds`: the spread over the seeds.
 */
stats?: SweepStats, 
/**
 * The runs, in [`SWEEP_MISSIONS`] order (and, with several seeds, seed order within each).
 */
runs: Array<RunReport>, };

/**
 * A whole sweep's result, as `dffp sweep --json` prints it.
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
 * A sweep row's figures, from its runs' numbers.
 */
export type RowFigures = { 
/**
 * See [`SweepRow::total_overhead_s`].
 */
total_overhead_s: number | null, 
/**
 * See [`SweepRow::min_separation_m`].
 */
min_separation_m: number | null, 
/**
 * See [`SweepRow::safe`].
 */
safe: boolean, 
/**
 * See [`SweepRow::stats`].
 */
stats?: SweepStats, };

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
 * Every numeric field of the reports ([`numeric_fields`]) summarised over the seeds.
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
 * `none`, `ffp` or `dffp`.
 */
protocol: string, 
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
 * Every numeric field of the reports ([`numeric_fields`]) summarised over the seeds.
 */
stats: { [field: string]: Summary }, };

/**
 * An experiment flown with several seeds, as `dffp table|random|run --seeds N --json` print it.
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
 * An experiment's result: the command line's `--json`.
 */
export type Output = Array<RunReport> | SeededResult | SweepResult;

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
    "noise_sigma_m": 0.5
  },
  "metrics": {
    "collision_distance_m": 10.0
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
    "default": 40.0
  },
  {
    "path": "ffp.alpha",
    "label": "FFP falloff length",
    "unit": "m",
    "min": 1.0,
    "max": 150.0,
    "step": 0.5,
    "default": 80.5
  },
  {
    "path": "dffp.fr_dist",
    "label": "D-FFP full-repulsion radius",
    "unit": "m",
    "min": 5.0,
    "max": 150.0,
    "step": 0.5,
    "default": 70.0
  },
  {
    "path": "dffp.alpha",
    "label": "D-FFP falloff length",
    "unit": "m",
    "min": 1.0,
    "max": 150.0,
    "step": 0.5,
    "default": 30.0
  },
  {
    "path": "dffp.dir_factor",
    "label": "D-FFP lobe factor",
    "unit": "",
    "min": 0.5,
    "max": 12.0,
    "step": 0.1,
    "default": 6.0
  },
  {
    "path": "dffp.dir_ratio",
    "label": "D-FFP omni floor",
    "unit": "",
    "min": 0.0,
    "max": 1.0,
    "step": 0.01,
    "default": 0.2
  },
  {
    "path": "control.t_dist",
    "label": "Slow-down distance",
    "unit": "m",
    "min": 0.0,
    "max": 150.0,
    "step": 1.0,
    "default": 50.0
  },
  {
    "path": "control.max_speed",
    "label": "Max speed",
    "unit": "m/s",
    "min": 1.0,
    "max": 20.0,
    "step": 0.5,
    "default": 10.0
  },
  {
    "path": "control.repulsion_gain",
    "label": "Repulsion gain",
    "unit": "",
    "min": 0.0,
    "max": 5.0,
    "step": 0.1,
    "default": 2.0
  },
  {
    "path": "comms.loss",
    "label": "Packet loss",
    "unit": "",
    "min": 0.0,
    "max": 1.0,
    "step": 0.01,
    "default": 0.0
  },
  {
    "path": "comms.noise_sigma_m",
    "label": "Position noise",
    "unit": "m",
    "min": 0.0,
    "max": 5.0,
    "step": 0.1,
    "default": 0.5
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
  "possible_collisions"
];

/** Numbers per summary in the core's flat form. */
export const SUMMARY_WIDTH: number = 8;

/** How the statistics' intervals are computed. */
export const INTERVAL: string = "Student t 95 % confidence interval of the mean";

/** The runs CSV's header line, as the core writes it. */
export const RUNS_CSV_HEADER: string = "scenario,protocol,seed,ffp.fr_dist,ffp.alpha,dffp.fr_dist,dffp.alpha,dffp.dir_factor,dffp.dir_ratio,dffp.floor_min,dffp.ceiling_max,dffp.limit_margin,dffp.altitude_band,control.max_speed,control.t_dist,control.repulsion_gain,control.waypoint_radius,control.period_s,drone.accel_h,drone.climb_rate,drone.descent_rate,drone.accel_z,drone.yaw_rate_deg_s,drone.physics_dt_s,comms.beacon_period_s,comms.timeout_s,comms.loss,comms.latency_s,comms.noise_sigma_m,metrics.collision_distance_m,completed,mission_time_s,baseline_time_s,overhead_s,min_separation_m,possible_collisions,drone,drone_completed,drone_time_s,drone_path_length_m,drone_min_separation_m\n";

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
  "metrics.collision_distance_m"
];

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
