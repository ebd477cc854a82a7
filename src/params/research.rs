//! The parameters of what this project adds beyond the thesis: the safe variant `sdffp`, the
//! ORCA reference and the ArduSim-like model. Every field is optional (its default when absent,
//! so parameter files written before these sections existed still load) and an unknown field
//! is an error, as in the other sections (all are read by `params::read`).

use super::{ticks_of, Params};
use crate::error::{in_range, non_negative, positive, Result};
use serde::{Deserialize, Serialize};
use ts_rs::TS;

/// SD-FFP, our safe variant of D-FFP (protocol `sdffp`). It flies the `dffp` section's lobe
/// (the thesis's law and defaults) and adds what is here; see `protocol::sdffp`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct SdffpParams {
    /// Radius of the braking core for a pair that is not closing, m: inside it the obstacle
    /// pushes at full strength (20 m/s, twice the pull) whatever the lobes. 12 m: the 10 m
    /// collision distance and 2 m for the beacon noise.
    pub core_m: f64,
    /// What the drones fly before they react, s: the core grows by closing speed times this.
    /// 0.4 s: a control period and a beacon period.
    pub reaction_s: f64,
    /// Beyond the core's full-strength radius the push falls linearly to 0 over this, m. 10 m.
    pub core_falloff_m: f64,
    /// How far ahead conflicts are predicted, s (never past the drone's waypoint). 10 s: a
    /// drone at 10 m/s needs about 4 s to swerve 20 m within 2.5 m/s², so there is margin.
    pub horizon_s: f64,
    /// Protected radius of the predicted conflicts, m: a pair predicted to pass closer than this
    /// within the horizon gets D-FFP's field (all of it below half this miss) and the velocity
    /// change that moves its closest approach out to this. 20 m: twice the collision distance,
    /// for the beacon noise and the velocity estimate's error.
    pub protected_m: f64,
    /// The window over which each obstacle's velocity is estimated from its beacons, s (the
    /// difference of the beacon held now and the one held this long ago). 1 s: five beacons,
    /// so the 0.5 m noise gives about 0.7 m/s of error.
    pub velocity_window_s: f64,
}

impl Default for SdffpParams {
    fn default() -> Self {
        SdffpParams {
            core_m: 12.0,
            reaction_s: 0.4,
            core_falloff_m: 10.0,
            horizon_s: 10.0,
            protected_m: 20.0,
            velocity_window_s: 1.0,
        }
    }
}

/// ORCA, the velocity-obstacle reference (protocol `orca`): horizontal ORCA (van den Berg et
/// al. 2011, through the `dodgy_2d` crate) on the same beacons and airframe.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct OrcaParams {
    /// How far ahead a velocity must stay collision-free, s. 5 s: long enough that two drones
    /// closing at 20 m/s start to give way 100 m apart, short enough not to react to traffic
    /// that will have moved on.
    pub time_horizon_s: f64,
    /// Each drone's radius, m; two drones keep 2 × radius apart. 7.5 m: the 10 m collision
    /// distance plus 5 m for what ORCA does not model (2.5 m/s² of acceleration, 0.2 s of
    /// control period, 0.5 m of beacon noise).
    pub radius_m: f64,
    /// The window of the beacon velocity estimate, s, as `sdffp.velocity_window_s`. 1 s.
    pub velocity_window_s: f64,
}

impl Default for OrcaParams {
    fn default() -> Self {
        OrcaParams {
            time_horizon_s: 5.0,
            radius_m: 7.5,
            velocity_window_s: 1.0,
        }
    }
}

/// The ArduSim-like model, to test what explains FFP's gap to ArduSim's table 5.1. Off by
/// default; each part can be switched off alone by setting it to 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct ArduSimParams {
    /// Whether the model below is on. false: the documented model.
    pub enabled: bool,
    /// Time constant of the velocity response, s: the airframe's acceleration is
    /// (command - velocity) / tau, still capped at `drone.accel_h`. 0.5 s = 1 / PSC_VELXY_P
    /// (ArduCopter's velocity-loop gain, 2.0 per second). 0: no lag.
    pub velocity_tau_s: f64,
    /// Beaconed coordinates are truncated to multiples of this, m. 1 m: ArduSim's magnetics
    /// protocol reads a beacon's x, y, z with `getInt` (Message.processLocation). 0: exact.
    pub beacon_quantum_m: f64,
    /// Whether a drone stops beaconing once its mission is done, as ArduSim's magnetics protocol
    /// does (`communication.stopCommunication()` before `land()`): the others keep its last
    /// beacon for the 5 s timeout and then forget it, while it is still descending. true.
    pub silent_landing: bool,
    /// A drone knows its own position (to beacon it and to compute its field) only as often
    /// as this, s, rounded to the physics step. 0.25 s: ArduSim sets SR0_POSITION to 4 Hz
    /// (GPSEnableThread). 0: always.
    pub telemetry_period_s: f64,
}

impl Default for ArduSimParams {
    fn default() -> Self {
        ArduSimParams {
            enabled: false,
            velocity_tau_s: 0.5,
            beacon_quantum_m: 1.0,
            silent_landing: true,
            telemetry_period_s: 0.25,
        }
    }
}

impl Params {
    /// Checks the sections of `research.rs`.
    pub(super) fn validate_research(&self) -> Result<()> {
        let s = &self.sdffp;
        non_negative("sdffp.core_m", s.core_m)?;
        in_range("sdffp.reaction_s", s.reaction_s, 0.0, 10.0)?;
        non_negative("sdffp.core_falloff_m", s.core_falloff_m)?;
        non_negative("sdffp.horizon_s", s.horizon_s)?;
        non_negative("sdffp.protected_m", s.protected_m)?;
        in_range("sdffp.velocity_window_s", s.velocity_window_s, 0.0, 5.0)?;
        let o = &self.orca;
        positive("orca.time_horizon_s", o.time_horizon_s)?;
        positive("orca.radius_m", o.radius_m)?;
        in_range("orca.velocity_window_s", o.velocity_window_s, 0.0, 5.0)?;
        let a = &self.ardusim;
        in_range("ardusim.velocity_tau_s", a.velocity_tau_s, 0.0, 10.0)?;
        in_range("ardusim.beacon_quantum_m", a.beacon_quantum_m, 0.0, 100.0)?;
        in_range(
            "ardusim.telemetry_period_s",
            a.telemetry_period_s,
            0.0,
            10.0,
        )?;
        Ok(())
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

    /// Physics steps between two conflict detections (validated: at least 1).
    pub fn conflict_ticks(&self) -> u64 {
        ticks_of(
            "",
            self.metrics.conflict_interval_s,
            self.drone.physics_dt_s,
        )
        .unwrap_or(1)
    }
}
