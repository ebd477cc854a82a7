//! The field's metrics of a run (issue 10), gathered for the report: losses of separation,
//! conflicts, IPR, DEP and route efficiency, for the run and per drone. Kept beside
//! `report.rs` so that the report only places them.

use super::report::round6;
use super::World;
use crate::metrics::route::{efficiency, planned_length};

/// One drone's field metrics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct DroneField {
    pub los_events: u64,
    pub los_time_s: f64,
    pub max_intrusion: f64,
    pub conflicts: u64,
    pub route_efficiency: Option<f64>,
    pub extra_distance_m: Option<f64>,
}

/// The run's field metrics and each drone's.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct FieldMetrics {
    pub los_events: u64,
    pub los_time_s: f64,
    pub max_intrusion: f64,
    pub conflicts: u64,
    pub ipr: Option<f64>,
    pub dep: Option<f64>,
    pub route_efficiency: Option<f64>,
    pub extra_distance_m: Option<f64>,
    pub drones: Vec<DroneField>,
}

impl World {
    /// The field metrics so far. `baseline_conflicts`: the `none` run's conflicts, for DEP;
    /// `any_coop`: whether some drone cooperates (then only those count in the run's route
    /// figures, as only they count in the mission time).
    pub(crate) fn field_metrics(
        &self,
        baseline_conflicts: Option<u64>,
        any_coop: bool,
    ) -> FieldMetrics {
        let dt = self.params.drone.physics_dt_s;
        let r = self.los.collision_distance();
        let radius = self.params.control.waypoint_radius;
        let drones: Vec<DroneField> = self
            .drones
            .iter()
            .zip(&self.scenario.drones)
            .enumerate()
            .map(|(i, (d, spec))| {
                let l = self.los.of(i);
                let planned = planned_length(&spec.route, radius);
                let done = d.finished_tick.is_some();
                DroneField {
                    los_events: l.events,
                    los_time_s: round6(l.pair_steps as f64 * dt),
                    max_intrusion: round6(l.max_intrusion(r)),
                    conflicts: self.conflicts.of(i),
                    route_efficiency: efficiency(planned, d.path_length)
                        .filter(|_| done)
                        .map(round6),
                    extra_distance_m: planned.filter(|_| done).map(|p| round6(d.path_length - p)),
                }
            })
            .collect();
        let mission: Vec<&DroneField> = drones
            .iter()
            .zip(&self.scenario.drones)
            .filter(|(_, s)| !any_coop || s.avoids)
            .map(|(f, _)| f)
            .collect();
        let effs: Vec<f64> = mission.iter().filter_map(|f| f.route_efficiency).collect();
        let extra: Vec<f64> = mission.iter().filter_map(|f| f.extra_distance_m).collect();
        let total = self.los.total();
        let conflicts = self.conflicts.events();
        FieldMetrics {
            los_events: total.events,
            los_time_s: round6(total.pair_steps as f64 * dt),
            max_intrusion: round6(total.max_intrusion(r)),
            conflicts,
            ipr: (conflicts > 0)
                .then(|| round6((conflicts as f64 - total.events as f64) / conflicts as f64)),
            dep: baseline_conflicts
                .filter(|&b| b > 0)
                .map(|b| round6(conflicts as f64 / b as f64 - 1.0)),
            route_efficiency: (!effs.is_empty())
                .then(|| round6(effs.iter().sum::<f64>() / effs.len() as f64)),
            extra_distance_m: (!extra.is_empty()).then(|| round6(extra.iter().sum::<f64>())),
            drones,
        }
    }
}
