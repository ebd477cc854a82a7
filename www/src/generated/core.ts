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
conflict_interval_s: number, 
/**
 * A drone that gets no closer to its waypoint for this long is stalled, s. 30 s: six beacon
 * timeouts; long enough that no D-FFP manoeuvre of table 5.1 counts (the longest overhead
 * is 14 s), short enough that FFP's head-on stand-off (the two drones held face to face
 * for 44 s until the noise tips them aside) does.
 */
stall_s: number, };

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

/**
 * Where a drone is in its mission. The number is its code in the per-frame state
 * ([`super::frame::STATUS`]); the front end reads the codes from the generated types.
 */
export type Status = "waiting" | "flying" | "landing" | "landed" | "hovering";

/**
 * Which avoidance law a cooperating drone flies.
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
 * The noise it carried: heard position minus the sender's true position when it sent it, m.
 */
noise: [number, number, number], };

/**
 * One line of `dffp step`'s input: everything one control step depends on.
 */
export type StepInput = { 
/**
 * `none`, `ffp` or `dffp`.
 */
protocol: string, 
/**
 * Parameters by flat name (`fr_dist`, `alpha`, `dir_factor`, ...; see [`flat_params`]);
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
vel?: [number, number, number], };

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
 * `none`, `ffp` or `dffp`.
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
  STRIDE: 22,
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

/** What caught an obstacle, by code, as `INSPECT_ROW.CATCH` gives it (`Catch::ALL`). */
export const CATCHES = ['own', 'other', 'floor', 'omni', 'none'] as const;

/** The status codes in `STATE.STATUS` (src/sim/mission.rs). */
export const STATUS = {
  Waiting: 0,
  Flying: 1,
  Landing: 2,
  Landed: 3,
  Hovering: 4,
} as const;
export type StatusCode = (typeof STATUS)[keyof typeof STATUS];
