//! The field map of the world now: which test drone, which beacons it hears, then
//! [`crate::protocol::field_map::fill`].
//!
//! The test drone is one of the drones, placed in turn at every cell: it keeps its heading, its
//! altitude, its virtual limits and its waypoint's altitude, and hears what that drone holds now,
//! so the map shows what it would feel anywhere it could be. With no drone named it is a drone
//! outside the scenario at the airborne drones' mean altitude, heading north unless told, flying
//! level (its waypoint at its own altitude, so D-FFP damps no vertical push), hearing every
//! airborne sender's newest delivered beacon, what every receiver hears without loss.

use super::World;
use crate::error::{Error, Result};
use crate::protocol::field_map::{field_law, fill, FieldGrid, TestDrone};
use crate::protocol::{Obstacle, VirtualLimits};
use crate::scenario::MAX_COORDINATE_M;

/// Who the test drone is, and what of it is set by hand.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FieldProbe {
    /// The drone whose place it takes (its heading, altitude, limits, waypoint and beacons),
    /// or none: a drone outside the scenario.
    pub drone: Option<usize>,
    /// Its heading, rad, instead of the drone's (north for a drone outside the scenario).
    pub heading: Option<f64>,
    /// Its altitude, m, instead of the drone's (the airborne drones' mean for one outside).
    pub z: Option<f64>,
}

/// What a map was made with: the test drone as it was placed at every cell and what it heard,
/// enough to give `dffp step` the very step of any cell.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldMade {
    /// Altitude, m.
    pub z: f64,
    /// Compass heading, rad.
    pub heading: f64,
    /// Its waypoint's altitude, m.
    pub target_z: f64,
    /// D-FFP's virtual limits before the step.
    pub limits: VirtualLimits,
    /// The obstacles it heard, in sender order.
    pub heard: Vec<Obstacle>,
    /// How hard a field strength of 1 pushes, m/s ([`crate::protocol::push_scale`]).
    pub push_scale: f64,
}

/// The head of [`FieldMade::flat`]'s record; [`row::STRIDE`] numbers per obstacle heard follow.
pub mod head {
    crate::layout::layout! {
        /// Numbers before the first obstacle row.
        stride = 6;
        /// The test drone's altitude (m).
        Z = 0;
        /// Its heading (rad).
        HEADING = 1;
        /// Its waypoint's altitude (m).
        TARGET_Z = 2;
        /// D-FFP's virtual floor before the step (m).
        FLOOR = 3;
        /// D-FFP's virtual ceiling before the step (m).
        CEILING = 4;
        /// How hard a field strength of 1 pushes (m/s): the map's full push.
        PUSH_SCALE = 5;
    }
}

/// One obstacle heard, in [`FieldMade::flat`]'s record.
pub mod row {
    crate::layout::layout! {
        /// Numbers per obstacle.
        stride = 4;
        /// Beaconed position x, y, z (m).
        POS = 0;
        /// Beaconed heading (rad).
        HEADING = 3;
    }
}

impl FieldMade {
    /// As one flat record for the browser: [`head`], then a [`row`] per obstacle.
    pub fn flat(&self) -> Vec<f64> {
        let head: [f64; head::STRIDE] = [
            self.z,
            self.heading,
            self.target_z,
            self.limits.floor,
            self.limits.ceiling,
            self.push_scale,
        ];
        let mut out = head.to_vec();
        for o in &self.heard {
            let r: [f64; row::STRIDE] = [o.pos.x, o.pos.y, o.pos.z, o.heading];
            out.extend(r);
        }
        out
    }
}

impl World {
    /// Fills `out` with |repulsion| (m/s) at each cell of the grid with west and south edges
    /// (x0, y0) m, cells of `cell` m, `nx` x `ny` of them (cell k = j nx + i, j northward), for
    /// the test drone `probe` under the field this world's protocol flies.
    #[allow(clippy::too_many_arguments)]
    pub fn field_map(
        &self,
        x0: f64,
        y0: f64,
        cell: f64,
        nx: usize,
        ny: usize,
        probe: FieldProbe,
        out: &mut Vec<f32>,
    ) -> Result<FieldMade> {
        let law = field_law(self.protocol)?;
        let n = self.drones.len();
        let (mut test, z, obstacles) = match probe.drone {
            Some(i) => {
                let d = self.drones.get(i).ok_or_else(|| {
                    Error::field("drone", format!("no drone {i} (the scenario has {n})"))
                })?;
                let z = d.craft.pos.z;
                let target_z = self
                    .scenario
                    .drones
                    .get(i)
                    .and_then(|s| s.route.get(d.waypoint))
                    .map_or(z, |w| w[2]);
                let test = TestDrone {
                    heading: d.craft.heading,
                    index: i,
                    limits: d.limits,
                    target_z,
                };
                let heard = (0..n)
                    .filter(|&j| j != i)
                    .filter_map(|j| self.channel.heard(i, j, self.tick).map(|b| (j, b)));
                (test, z, obstacles_of(heard))
            }
            None => {
                let airborne: Vec<f64> = self
                    .drones
                    .iter()
                    .filter(|d| d.status.airborne())
                    .map(|d| d.craft.pos.z)
                    .collect();
                let z = if airborne.is_empty() {
                    0.0
                } else {
                    airborne.iter().sum::<f64>() / airborne.len() as f64
                };
                let test = TestDrone {
                    heading: 0.0,
                    index: n,
                    limits: VirtualLimits::initial(&self.params.dffp),
                    target_z: z,
                };
                let heard = (0..n)
                    .filter_map(|j| self.channel.newest_delivered(j, self.tick).map(|b| (j, *b)));
                (test, z, obstacles_of(heard))
            }
        };
        if let Some(h) = probe.heading {
            test.heading = crate::error::finite("heading", h)?;
        }
        let z = probe.z.unwrap_or(z);
        if probe.drone.is_none() {
            test.target_z = z;
        }
        for (name, v) in [("x0", x0), ("y0", y0), ("z", z)] {
            if v.abs() > MAX_COORDINATE_M {
                return Err(Error::field(
                    name,
                    format!("must be within +-{MAX_COORDINATE_M} m (got {v})"),
                ));
            }
        }
        let grid = FieldGrid::new(x0, y0, cell, nx, ny, z)?;
        fill(law, &test, &obstacles, &grid, &self.params, out);
        Ok(FieldMade {
            z,
            heading: test.heading,
            target_z: test.target_z,
            limits: test.limits,
            heard: obstacles,
            push_scale: crate::protocol::push_scale(&self.params),
        })
    }
}

/// The airborne obstacles among the beacons heard, in sender order.
fn obstacles_of(heard: impl Iterator<Item = (usize, crate::comms::Beacon)>) -> Vec<Obstacle> {
    heard
        .filter(|(_, b)| !b.landed)
        .map(|(j, b)| Obstacle {
            pos: b.pos,
            heading: b.heading,
            index: j,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;
    use crate::protocol::Protocol;
    use crate::scenario::builtin;
    use crate::step::{step_json, OtherInput, SelfInput, StepInput};

    /// The world `name` flown with `protocol` until its first two drones are within `d` m.
    fn close_world(name: &str, protocol: Protocol, d: f64) -> World {
        let mut w = World::new(&builtin(name).unwrap(), protocol, &Params::default(), 5).unwrap();
        while w.drones[0].craft.pos.distance(w.drones[1].craft.pos) > d {
            w.step();
            assert!(w.tick < 100_000, "{name}: never within {d} m");
        }
        w
    }

    #[test]
    fn each_cell_is_what_dffp_step_says_from_there() {
        for (name, protocol) in [
            ("CR90", Protocol::Dffp),
            ("HO", Protocol::Ffp),
            ("RING8", Protocol::Dffp),
        ] {
            let w = close_world(name, protocol, 110.0);
            let me = &w.drones[0];
            let (cx, cy) = (me.craft.pos.x, me.craft.pos.y);
            for probe in [
                FieldProbe {
                    drone: Some(0),
                    ..FieldProbe::default()
                },
                FieldProbe {
                    heading: Some(2.0),
                    ..FieldProbe::default()
                },
            ] {
                let (nx, ny, cell) = (61, 47, 5.0);
                let mut out = Vec::new();
                let made = w
                    .field_map(cx - 150.0, cy - 110.0, cell, nx, ny, probe, &mut out)
                    .unwrap();
                assert_eq!(out.len(), nx * ny);
                // What the test drone hears, as `dffp step`'s `others`.
                let others: Vec<OtherInput> = (0..w.drones.len())
                    .filter(|&j| probe.drone != Some(j))
                    .filter_map(|j| match probe.drone {
                        Some(i) => w.channel.heard(i, j, w.tick),
                        None => w.channel.newest_delivered(j, w.tick).copied(),
                    })
                    .filter(|b| !b.landed)
                    .map(|b| OtherInput {
                        pos: b.pos.to_array(),
                        heading: b.heading,
                        vel: None,
                        pos_sigma_m: None,
                    })
                    .collect();
                assert!(!others.is_empty());
                let (limits, target_z) = match probe.drone {
                    Some(_) => (me.limits, w.scenario.drones[0].route[me.waypoint][2]),
                    None => (VirtualLimits::initial(&w.params.dffp), made.z),
                };
                assert_eq!((made.limits, made.target_z), (limits, target_z));
                assert_eq!(made.heard.len(), others.len());
                let grid = FieldGrid::new(cx - 150.0, cy - 110.0, cell, nx, ny, made.z).unwrap();
                let (mut sampled, mut strong) = (0, 0);
                for k in (0..nx * ny).step_by(7) {
                    let at = grid.centre(k % nx, k / nx);
                    let input = StepInput {
                        protocol,
                        params: Default::default(),
                        own: SelfInput {
                            pos: at.to_array(),
                            heading: made.heading,
                            vel: None,
                            virtual_floor: Some(limits.floor),
                            virtual_ceiling: Some(limits.ceiling),
                        },
                        target: [at.x, at.y, target_z],
                        others: others.clone(),
                    };
                    let line = serde_json::to_string(&input).unwrap();
                    let r = step_json(&line).unwrap().repulsion;
                    let len = glam::DVec3::from_array(r).length() as f32;
                    assert_eq!(
                        out[k].to_bits(),
                        len.to_bits(),
                        "{name} {probe:?} cell {k}: {line}"
                    );
                    sampled += 1;
                    strong += usize::from(len >= 3.9);
                }
                assert!(
                    sampled > 400 && strong > 20,
                    "{name} {probe:?}: {strong} of {sampled}"
                );
            }
        }
    }

    #[test]
    fn the_probe_is_checked() {
        let w = close_world("CR90", Protocol::Orca, 1e9);
        let mut out = Vec::new();
        let e = w.field_map(0.0, 0.0, 5.0, 4, 4, FieldProbe::default(), &mut out);
        assert_eq!(
            e.unwrap_err().message(),
            "protocol: orca flies no potential field to map"
        );
        let w = close_world("CR90", Protocol::Sdffp, 1e9);
        let probe = FieldProbe {
            drone: Some(7),
            ..FieldProbe::default()
        };
        let e = w
            .field_map(0.0, 0.0, 5.0, 4, 4, probe, &mut out)
            .unwrap_err();
        assert_eq!(e.message(), "drone: no drone 7 (the scenario has 2)");
        let e = w
            .field_map(2e7, 0.0, 5.0, 4, 4, FieldProbe::default(), &mut out)
            .unwrap_err();
        assert_eq!(
            e.message(),
            "x0: must be within +-10000000 m (got 20000000)"
        );
        let probe = FieldProbe {
            heading: Some(f64::NAN),
            ..FieldProbe::default()
        };
        let e = w
            .field_map(0.0, 0.0, 5.0, 4, 4, probe, &mut out)
            .unwrap_err();
        assert!(e.message().starts_with("heading:"), "{e}");
        // SD-FFP's pane maps D-FFP's field; the free test drone flies at the drones' altitude.
        let made = w
            .field_map(0.0, 0.0, 5.0, 4, 4, FieldProbe::default(), &mut out)
            .unwrap();
        let mean = (w.drones[0].craft.pos.z + w.drones[1].craft.pos.z) / 2.0;
        assert_eq!((made.z, made.heading), (mean, 0.0));
    }
}
