//! Every tunable number of the model, with the thesis's and ArduCopter's defaults.
//!
//! A parameters file is JSON with this exact shape (see the README); every field is optional
//! and takes its default when absent, so an old or partial file still loads, and an unknown
//! field is an error so that a typo never silently does nothing.

use crate::error::{finite, in_range, non_negative, parse_json, positive, Error, Result};
use serde::{Deserialize, Serialize};
use ts_rs::TS;

/// The format tag a parameters file may carry.
pub const PARAMS_FORMAT: &str = "dffp-params/1";

/// All parameters of a run. Read by `read.rs` (one map reader over [`read::SECTIONS`] and
/// `slot()`, instead of a derived visitor per section, which cost the page 13 KB).
#[derive(Debug, Clone, Default, PartialEq, Serialize, TS)]
pub struct Params {
    /// Optional format tag; when present it must be `dffp-params/1`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub format: Option<String>,
    /// The omnidirectional protocol's field.
    pub ffp: FfpParams,
    /// The directional protocol's field and vertical limits.
    pub dffp: DffpParams,
    /// The control loop shared by both protocols.
    pub control: ControlParams,
    /// The multicopter's limits.
    pub drone: DroneParams,
    /// Beacons: period, timeout, loss, latency, noise.
    pub comms: CommsParams,
    /// Thresholds used only for measuring, never for flying.
    pub metrics: MetricsParams,
    /// Our safe variant of D-FFP (protocol `sdffp`): what it adds to the `dffp` section's field.
    pub sdffp: SdffpParams,
    /// The velocity-obstacle reference (protocol `orca`).
    pub orca: OrcaParams,
    /// The optional ArduSim-like model (off by default).
    pub ardusim: ArduSimParams,
}

/// FFP: gamma(d) = 1 inside `fr_dist`, falling as 1 - ((d - fr_dist)/alpha)^2 to 0 at fr_dist + alpha.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct FfpParams {
    /// Full-repulsion radius, m. 40 m: ArduSim magnetics `frd`.
    pub fr_dist: f64,
    /// Falloff length, m. 80.5 m = ArduSim's a = 18 times sqrt(20) (SPEC.md), so the field ends at 120.5 m.
    pub alpha: f64,
}

impl Default for FfpParams {
    fn default() -> Self {
        FfpParams {
            fr_dist: 40.0,
            alpha: 80.5,
        }
    }
}

/// D-FFP: gamma(d) times max(F1, F2) with the cos(dir_factor * theta) lobe and the dir_ratio floor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct DffpParams {
    /// Full-repulsion radius, m. 70 m: the thesis's tuned value (section 4.3.3).
    pub fr_dist: f64,
    /// Falloff length, m. 30 m: tuned, so nothing pushes beyond 100 m.
    pub alpha: f64,
    /// Lobe sharpness, dimensionless. 6: lobe half-width pi/12 = 15 degrees (tuned).
    pub dir_factor: f64,
    /// Omnidirectional floor of the lobe, in [0, 1]. 0.2: tuned; 4 m/s inside fr_dist.
    pub dir_ratio: f64,
    /// Lowest virtual floor, m above ground. 10 m: the thesis's `Math.max(10, vF)`.
    pub floor_min: f64,
    /// Highest virtual ceiling, m above ground. 120 m: the legal ceiling in the thesis's code.
    pub ceiling_max: f64,
    /// Distance of the virtual limits from the target or current altitude, m. 10 m as the thesis.
    pub limit_margin: f64,
    /// Half-width of the "at target altitude" band, m. 3 m as the thesis.
    pub altitude_band: f64,
}

impl Default for DffpParams {
    fn default() -> Self {
        DffpParams {
            fr_dist: 70.0,
            alpha: 30.0,
            dir_factor: 6.0,
            dir_ratio: 0.2,
            floor_min: 10.0,
            ceiling_max: 120.0,
            limit_margin: 10.0,
            altitude_band: 3.0,
        }
    }
}

/// The control loop common to both protocols.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct ControlParams {
    /// Speed cap of the command, m/s. 10 m/s as the thesis's missions.
    pub max_speed: f64,
    /// Distance to the waypoint inside which the attraction halves, m. 50 m as the thesis.
    pub t_dist: f64,
    /// Multiplier of the repulsion over the attraction. 2 so that repulsion dominates (thesis, algorithm 1).
    pub repulsion_gain: f64,
    /// A waypoint counts as reached inside this 3-D distance, m. 5 m as ArduSim's FFP code.
    pub waypoint_radius: f64,
    /// Control period, s. 0.2 s: the protocol's `sleep(200)`.
    pub period_s: f64,
}

impl Default for ControlParams {
    fn default() -> Self {
        ControlParams {
            max_speed: 10.0,
            t_dist: 50.0,
            repulsion_gain: 2.0,
            waypoint_radius: 5.0,
            period_s: 0.2,
        }
    }
}

/// The kinematic multicopter's limits (ArduCopter stock values).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct DroneParams {
    /// Horizontal acceleration limit, m/s^2. 2.5: WPNAV_ACCEL 250 cm/s^2.
    pub accel_h: f64,
    /// Climb rate limit, m/s. 2.5: WPNAV_SPEED_UP 250 cm/s.
    pub climb_rate: f64,
    /// Descent rate limit, m/s. 1.5: WPNAV_SPEED_DN 150 cm/s.
    pub descent_rate: f64,
    /// Vertical acceleration limit, m/s^2. 1.0: WPNAV_ACCEL_Z 100 cm/s^2.
    pub accel_z: f64,
    /// Yaw rate limit, degrees/s. 60: ATC_SLEW_YAW 6000 cdeg/s.
    pub yaw_rate_deg_s: f64,
    /// Physics step, s. 0.02 s (50 Hz); must divide the control and beacon periods.
    pub physics_dt_s: f64,
}

impl Default for DroneParams {
    fn default() -> Self {
        DroneParams {
            accel_h: 2.5,
            climb_rate: 2.5,
            descent_rate: 1.5,
            accel_z: 1.0,
            yaw_rate_deg_s: 60.0,
            physics_dt_s: 0.02,
        }
    }
}

/// Beacons between drones.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct CommsParams {
    /// Beacon period, s. 0.2 s: ArduSim's beaconingTime 200 ms.
    pub beacon_period_s: f64,
    /// A receiver forgets a sender this long after its last beacon arrived, s. 5 s.
    pub timeout_s: f64,
    /// Probability that one receiver misses one beacon, in [0, 1]. 0: ArduSim's default.
    pub loss: f64,
    /// Delay from sending to receiving, s (rounded to the physics step). 0 by default.
    pub latency_s: f64,
    /// Standard deviation of the Gaussian noise on each beaconed coordinate, m. 0.5 m; it is what
    /// breaks the exact head-on symmetry, as ArduSim's sensors and whole-metre beacons did.
    pub noise_sigma_m: f64,
}

impl Default for CommsParams {
    fn default() -> Self {
        CommsParams {
            beacon_period_s: 0.2,
            timeout_s: 5.0,
            loss: 0.0,
            latency_s: 0.0,
            noise_sigma_m: 0.5,
        }
    }
}

/// Thresholds for the metrics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct MetricsParams {
    /// Two airborne drones closer than this are a possible collision (and a loss of separation),
    /// m. 10 m: ArduSim's threshold.
    pub collision_distance_m: f64,
    /// How far ahead a conflict is predicted, s: a pair whose straight-line extrapolation comes
    /// inside the collision distance within this time is in conflict. 30 s: a few times the
    /// 4 to 8 s two of these drones need to stop or swerve at 10 m/s (issue 10's setting;
    /// BlueSky's 300 s is for airliners).
    pub lookahead_s: f64,
    /// How often conflicts are detected, s: a multiple of the physics step. 1 s, BlueSky's
    /// `asas_dt`; the prediction looks 30 s ahead, so a finer interval changes little but costs.
    pub conflict_interval_s: f64,
    /// A drone that gets no closer to its waypoint for this long is stalled, s. 30 s: six beacon
    /// timeouts; long enough that no D-FFP manoeuvre of table 5.1 counts (the longest overhead
    /// is 14 s), short enough that FFP's head-on stand-off (the two drones held face to face
    /// for 44 s until the noise tips them aside) does.
    pub stall_s: f64,
}

impl Default for MetricsParams {
    fn default() -> Self {
        MetricsParams {
            collision_distance_m: 10.0,
            lookahead_s: 30.0,
            conflict_interval_s: 1.0,
            stall_s: 30.0,
        }
    }
}

pub mod read;
mod research;
pub use research::{ArduSimParams, OrcaParams, SdffpParams};

/// The longest control or beacon period accepted, s.
pub const MAX_PERIOD_S: f64 = 60.0;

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

    /// Checks every field; the first problem found is the error.
    pub fn validate(&self) -> Result<()> {
        if let Some(f) = &self.format {
            if f != PARAMS_FORMAT {
                return Err(Error::field(
                    "format",
                    format!("must be \"{PARAMS_FORMAT}\" (got \"{f}\")"),
                ));
            }
        }
        positive("ffp.fr_dist", self.ffp.fr_dist)?;
        positive("ffp.alpha", self.ffp.alpha)?;
        let d = &self.dffp;
        positive("dffp.fr_dist", d.fr_dist)?;
        positive("dffp.alpha", d.alpha)?;
        positive("dffp.dir_factor", d.dir_factor)?;
        in_range("dffp.dir_ratio", d.dir_ratio, 0.0, 1.0)?;
        non_negative("dffp.floor_min", d.floor_min)?;
        positive("dffp.ceiling_max", d.ceiling_max)?;
        if d.ceiling_max <= d.floor_min {
            return Err(Error::field(
                "dffp.ceiling_max",
                format!(
                    "must be above dffp.floor_min = {} (got {})",
                    d.floor_min, d.ceiling_max
                ),
            ));
        }
        non_negative("dffp.limit_margin", d.limit_margin)?;
        non_negative("dffp.altitude_band", d.altitude_band)?;
        let c = &self.control;
        positive("control.max_speed", c.max_speed)?;
        non_negative("control.t_dist", c.t_dist)?;
        non_negative("control.repulsion_gain", c.repulsion_gain)?;
        positive("control.waypoint_radius", c.waypoint_radius)?;
        // A minute at most: a drone that decides (or beacons) less often flies blind.
        in_range("control.period_s", c.period_s, 0.0, MAX_PERIOD_S)?;
        positive("control.period_s", c.period_s)?;
        let m = &self.drone;
        positive("drone.accel_h", m.accel_h)?;
        positive("drone.climb_rate", m.climb_rate)?;
        positive("drone.descent_rate", m.descent_rate)?;
        positive("drone.accel_z", m.accel_z)?;
        positive("drone.yaw_rate_deg_s", m.yaw_rate_deg_s)?;
        in_range("drone.physics_dt_s", m.physics_dt_s, 0.001, 0.1)?;
        let k = &self.comms;
        in_range(
            "comms.beacon_period_s",
            k.beacon_period_s,
            0.0,
            MAX_PERIOD_S,
        )?;
        positive("comms.beacon_period_s", k.beacon_period_s)?;
        // At most a day: a beacon older than any run is never forgotten anyway, and the bound
        // keeps the timeout in physics steps far from u64's end (found by fuzzing).
        positive("comms.timeout_s", k.timeout_s)?;
        in_range("comms.timeout_s", k.timeout_s, 0.0, 86_400.0)?;
        in_range("comms.loss", k.loss, 0.0, 1.0)?;
        in_range("comms.latency_s", k.latency_s, 0.0, 60.0)?;
        in_range("comms.noise_sigma_m", k.noise_sigma_m, 0.0, 1000.0)?;
        positive(
            "metrics.collision_distance_m",
            self.metrics.collision_distance_m,
        )?;
        in_range("metrics.lookahead_s", self.metrics.lookahead_s, 0.0, 3600.0)?;
        positive(
            "metrics.conflict_interval_s",
            self.metrics.conflict_interval_s,
        )?;
        self.validate_research()?;
        in_range(
            "metrics.stall_s",
            self.metrics.stall_s,
            m.physics_dt_s,
            86_400.0,
        )?;
        ticks_of("control.period_s", c.period_s, m.physics_dt_s)?;
        ticks_of(
            "metrics.conflict_interval_s",
            self.metrics.conflict_interval_s,
            m.physics_dt_s,
        )?;
        ticks_of("comms.beacon_period_s", k.beacon_period_s, m.physics_dt_s)?;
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

    /// The number at a dotted path (`dffp.fr_dist`), or `None` when there is no such parameter.
    /// Every numeric field is here (a test checks it against the serialised form); a plain
    /// match, because a trip through `serde_json::Value` cost the page 5 KB for two lookups.
    // Not inlined: one copy of the match for get, set and values.
    #[inline(never)]
    fn slot(&mut self, path: &str) -> Option<&mut f64> {
        let (f, d, c, m, k) = (
            &mut self.ffp,
            &mut self.dffp,
            &mut self.control,
            &mut self.drone,
            &mut self.comms,
        );
        Some(match path {
            "ffp.fr_dist" => &mut f.fr_dist,
            "ffp.alpha" => &mut f.alpha,
            "dffp.fr_dist" => &mut d.fr_dist,
            "dffp.alpha" => &mut d.alpha,
            "dffp.dir_factor" => &mut d.dir_factor,
            "dffp.dir_ratio" => &mut d.dir_ratio,
            "dffp.floor_min" => &mut d.floor_min,
            "dffp.ceiling_max" => &mut d.ceiling_max,
            "dffp.limit_margin" => &mut d.limit_margin,
            "dffp.altitude_band" => &mut d.altitude_band,
            "control.max_speed" => &mut c.max_speed,
            "control.t_dist" => &mut c.t_dist,
            "control.repulsion_gain" => &mut c.repulsion_gain,
            "control.waypoint_radius" => &mut c.waypoint_radius,
            "control.period_s" => &mut c.period_s,
            "drone.accel_h" => &mut m.accel_h,
            "drone.climb_rate" => &mut m.climb_rate,
            "drone.descent_rate" => &mut m.descent_rate,
            "drone.accel_z" => &mut m.accel_z,
            "drone.yaw_rate_deg_s" => &mut m.yaw_rate_deg_s,
            "drone.physics_dt_s" => &mut m.physics_dt_s,
            "comms.beacon_period_s" => &mut k.beacon_period_s,
            "comms.timeout_s" => &mut k.timeout_s,
            "comms.loss" => &mut k.loss,
            "comms.latency_s" => &mut k.latency_s,
            "comms.noise_sigma_m" => &mut k.noise_sigma_m,
            "metrics.collision_distance_m" => &mut self.metrics.collision_distance_m,
            "metrics.lookahead_s" => &mut self.metrics.lookahead_s,
            "metrics.conflict_interval_s" => &mut self.metrics.conflict_interval_s,
            "metrics.stall_s" => &mut self.metrics.stall_s,
            // Our additions (src/params/research.rs).
            "sdffp.core_m" => &mut self.sdffp.core_m,
            "sdffp.reaction_s" => &mut self.sdffp.reaction_s,
            "sdffp.core_falloff_m" => &mut self.sdffp.core_falloff_m,
            "sdffp.horizon_s" => &mut self.sdffp.horizon_s,
            "sdffp.protected_m" => &mut self.sdffp.protected_m,
            "sdffp.velocity_window_s" => &mut self.sdffp.velocity_window_s,
            "orca.time_horizon_s" => &mut self.orca.time_horizon_s,
            "orca.radius_m" => &mut self.orca.radius_m,
            "orca.velocity_window_s" => &mut self.orca.velocity_window_s,
            "ardusim.velocity_tau_s" => &mut self.ardusim.velocity_tau_s,
            "ardusim.beacon_quantum_m" => &mut self.ardusim.beacon_quantum_m,
            "ardusim.telemetry_period_s" => &mut self.ardusim.telemetry_period_s,
            _ => return None,
        })
    }

    /// Reads one parameter by its dotted path (`dffp.fr_dist`), for the lab's sliders.
    pub fn get(&self, path: &str) -> Result<f64> {
        self.clone()
            .slot(path)
            .map(|v| *v)
            .ok_or_else(|| Error::field(path, "no such parameter"))
    }

    /// Every number in [`PATHS`] order (the runs CSV's parameter columns).
    pub fn values(&self) -> Vec<f64> {
        let mut p = self.clone();
        PATHS
            .iter()
            .map(|path| p.slot(path).map_or(f64::NAN, |v| *v))
            .collect()
    }

    /// Sets one parameter by its dotted path and checks the result; on error `self` is unchanged.
    pub fn set(&mut self, path: &str, value: f64) -> Result<()> {
        finite(path, value)?;
        let mut next = self.clone();
        *next
            .slot(path)
            .ok_or_else(|| Error::field(path, "no such parameter"))? = value;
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

/// Every numeric parameter by its dotted path, in the order of the file format (a test checks
/// that each number is listed once): the parameter columns of the runs CSV.
pub const PATHS: [&str; 42] = [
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
    "metrics.collision_distance_m",
    "metrics.lookahead_s",
    "metrics.conflict_interval_s",
    "metrics.stall_s",
    "sdffp.core_m",
    "sdffp.reaction_s",
    "sdffp.core_falloff_m",
    "sdffp.horizon_s",
    "sdffp.protected_m",
    "sdffp.velocity_window_s",
    "orca.time_horizon_s",
    "orca.radius_m",
    "orca.velocity_window_s",
    "ardusim.velocity_tau_s",
    "ardusim.beacon_quantum_m",
    "ardusim.telemetry_period_s",
];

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
}

/// The parameters the lab offers as live sliders: every field parameter of both protocols,
/// the speed cap, the gain, the noise and the packet loss.
pub fn slider_params() -> Vec<ParamInfo> {
    let d = Params::default();
    let row = |path, label, unit, min, max, step| ParamInfo {
        path,
        label,
        unit,
        min,
        max,
        step,
        default: d.get(path).unwrap_or(0.0),
    };
    vec![
        row(
            "ffp.fr_dist",
            "FFP full-repulsion radius",
            "m",
            5.0,
            150.0,
            0.5,
        ),
        row("ffp.alpha", "FFP falloff length", "m", 1.0, 150.0, 0.5),
        row(
            "dffp.fr_dist",
            "D-FFP full-repulsion radius",
            "m",
            5.0,
            150.0,
            0.5,
        ),
        row("dffp.alpha", "D-FFP falloff length", "m", 1.0, 150.0, 0.5),
        row("dffp.dir_factor", "D-FFP lobe factor", "", 0.5, 12.0, 0.1),
        row("dffp.dir_ratio", "D-FFP omni floor", "", 0.0, 1.0, 0.01),
        row("control.t_dist", "Slow-down distance", "m", 0.0, 150.0, 1.0),
        row("control.max_speed", "Max speed", "m/s", 1.0, 20.0, 0.5),
        row(
            "control.repulsion_gain",
            "Repulsion gain",
            "",
            0.0,
            5.0,
            0.1,
        ),
        row("sdffp.core_m", "SD-FFP core radius", "m", 0.0, 50.0, 0.5),
        row(
            "sdffp.protected_m",
            "SD-FFP protected radius",
            "m",
            0.0,
            60.0,
            0.5,
        ),
        row(
            "orca.time_horizon_s",
            "ORCA time horizon",
            "s",
            0.5,
            20.0,
            0.5,
        ),
        row("orca.radius_m", "ORCA radius", "m", 1.0, 30.0, 0.5),
        row("comms.loss", "Packet loss", "", 0.0, 1.0, 0.01),
        row("comms.noise_sigma_m", "Position noise", "m", 0.0, 5.0, 0.1),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_round_trip() {
        let p = Params::default();
        p.validate().unwrap();
        let back = Params::from_json(&p.to_json_pretty()).unwrap();
        assert_eq!(back.dffp, p.dffp);
        assert_eq!(p.control_ticks(), 10);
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
    fn set_by_path() {
        let mut p = Params::default();
        p.set("dffp.dir_factor", 4.0).unwrap();
        assert_eq!(p.dffp.dir_factor, 4.0);
        assert!(p.set("dffp.dir_factor", 0.0).is_err());
        assert_eq!(p.dffp.dir_factor, 4.0);
        assert!(p.set("dffp.nope", 1.0).is_err());
    }

    #[test]
    fn every_number_has_a_path() {
        // The serialised form lists every field: each number in it must be reachable by path.
        fn leaves(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, f64)>) {
            if let Some(obj) = v.as_object() {
                for (k, v) in obj {
                    let path = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    leaves(&path, v, out);
                }
            } else if let Some(x) = v.as_f64() {
                out.push((prefix.to_string(), x));
            }
        }
        let p = Params::default();
        let mut all = Vec::new();
        leaves("", &serde_json::to_value(&p).unwrap(), &mut all);
        assert!(all.len() >= 28);
        let mut listed: Vec<&str> = all.iter().map(|(p, _)| p.as_str()).collect();
        let mut paths = PATHS.to_vec();
        listed.sort_unstable();
        paths.sort_unstable();
        assert_eq!(listed, paths, "PATHS must list every number once");
        for (path, value) in all {
            assert_eq!(p.get(&path).unwrap(), value, "{path}");
        }
    }
}
