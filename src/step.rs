//! `dffp step`: one control step from JSON, so that a student can work a step by hand and
//! check it. Input and output are documented in the README.

use crate::error::{finite, parse_json, Error, Result};
use crate::params::Params;
use crate::protocol::{control_step_with, Motion, Obstacle, Ownship, Protocol, VirtualLimits};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StepInput {
    protocol: String,
    #[serde(default)]
    params: BTreeMap<String, f64>,
    #[serde(rename = "self")]
    own: SelfInput,
    target: [f64; 3],
    #[serde(default)]
    others: Vec<OtherInput>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SelfInput {
    pos: [f64; 3],
    heading: f64,
    /// Its velocity, m/s (read by sdffp and orca; at rest when absent).
    vel: Option<[f64; 3]>,
    virtual_floor: Option<f64>,
    virtual_ceiling: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct OtherInput {
    pos: [f64; 3],
    heading: f64,
    /// Its velocity as estimated from its beacons, m/s (read by sdffp and orca; hovering when
    /// absent).
    vel: Option<[f64; 3]>,
}

/// The answer to one step, m/s and rad.
#[derive(Debug, Serialize, PartialEq)]
pub struct StepOutput {
    /// Attraction toward the target.
    pub attraction: [f64; 3],
    /// Total repulsion, after the gain.
    pub repulsion: [f64; 3],
    /// The clamped command.
    pub command: [f64; 3],
    /// Yaw command, rad.
    pub yaw: f64,
    /// Virtual floor after the step (updated by D-FFP only), m.
    pub virtual_floor: f64,
    /// Virtual ceiling after the step, m.
    pub virtual_ceiling: f64,
}

/// Coordinates beyond this are refused, m: far past any airspace, and small enough that no
/// difference or square of them overflows.
pub const MAX_COORDINATE_M: f64 = 1.0e7;

fn point(field: &str, p: [f64; 3]) -> Result<DVec3> {
    for (i, v) in p.iter().enumerate() {
        let v = finite(&format!("{field}[{i}]"), *v)?;
        if v.abs() > MAX_COORDINATE_M {
            return Err(Error::field(
                &format!("{field}[{i}]"),
                format!("must be within +-{MAX_COORDINATE_M} m (got {v})"),
            ));
        }
    }
    Ok(DVec3::from_array(p))
}

fn arr(v: DVec3) -> [f64; 3] {
    v.to_array()
}

/// Computes one step from one JSON line.
pub fn step_json(line: &str) -> Result<StepOutput> {
    let input: StepInput = parse_json(line)?;
    let protocol = Protocol::parse(&input.protocol)?;
    let mut params = Params::default();
    let section = if protocol == Protocol::Ffp {
        "ffp"
    } else {
        "dffp"
    };
    for (k, v) in &input.params {
        params.apply_flat(section, k, *v)?;
    }
    let pos = point("self.pos", input.own.pos)?;
    let heading = finite("self.heading", input.own.heading)?;
    let mut limits = VirtualLimits::initial(&params.dffp);
    if let Some(f) = input.own.virtual_floor {
        limits.floor = finite("self.virtual_floor", f)?;
    }
    if let Some(c) = input.own.virtual_ceiling {
        limits.ceiling = finite("self.virtual_ceiling", c)?;
    }
    let target = point("target", input.target)?;
    let mut others = Vec::with_capacity(input.others.len());
    let mut vels = Vec::with_capacity(input.others.len());
    for (i, o) in input.others.iter().enumerate() {
        others.push(Obstacle {
            pos: point(&format!("others[{i}].pos"), o.pos)?,
            heading: finite(&format!("others[{i}].heading"), o.heading)?,
            index: i + 1,
        });
        vels.push(match o.vel {
            Some(v) => point(&format!("others[{i}].vel"), v)?,
            None => DVec3::ZERO,
        });
    }
    let own_vel = match input.own.vel {
        Some(v) => point("self.vel", v)?,
        None => DVec3::ZERO,
    };
    let own = Ownship {
        pos,
        heading: crate::protocol::wrap_angle(heading),
        index: 0,
        limits,
    };
    let motion = Motion {
        own_vel,
        obstacle_vel: &vels,
    };
    let c = control_step_with(protocol, &own, target, &others, &motion, &params);
    let out = StepOutput {
        attraction: arr(c.attraction),
        repulsion: arr(c.repulsion),
        command: arr(c.command),
        yaw: c.yaw,
        virtual_floor: c.limits.floor,
        virtual_ceiling: c.limits.ceiling,
    };
    let finite_out = out
        .attraction
        .iter()
        .chain(&out.repulsion)
        .chain(&out.command)
        .chain([&out.yaw, &out.virtual_floor, &out.virtual_ceiling])
        .all(|v| v.is_finite());
    if !finite_out {
        return Err(Error::new("the step overflowed; use smaller numbers"));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worked_head_on() {
        let out = step_json(
            r#"{"protocol": "dffp", "self": {"pos": [0, 0, 40], "heading": 0}, "target": [0, 200, 40],
                "others": [{"pos": [0, 60, 40], "heading": 3.141592653589793}]}"#,
        )
        .unwrap();
        assert_eq!(out.attraction, [0.0, 10.0, 0.0]);
        assert!((out.repulsion[1] + 20.0).abs() < 1e-12);
        assert!((out.command[1] + 10.0).abs() < 1e-12);
        assert_eq!((out.virtual_floor, out.virtual_ceiling), (30.0, 50.0));
    }

    #[test]
    fn worked_sdffp_crossing() {
        // README, SD-FFP's worked step: a 90-degree crossing on a collision course, 60 m each
        // from the crossing point at 10 m/s. D-FFP's field gives 0.755 x 0.2 x 20 = 3.02 m/s
        // along the line of sight; the closest approach (6 s ahead, miss 0) adds 20 / 6 =
        // 3.33 m/s to the right (east); the command is (5.47, 7.87) m/s.
        let out = step_json(
            r#"{"protocol": "sdffp", "self": {"pos": [0, -60, 40], "heading": 0, "vel": [0, 10, 0]},
                "target": [0, 300, 40], "others": [{"pos": [-60, 0, 40], "heading": 1.5707963267948966, "vel": [10, 0, 0]}]}"#,
        )
        .unwrap();
        let g = 1.0 - ((60.0f64 * 2f64.sqrt() - 70.0) / 30.0).powi(2);
        let field = g * 0.2 * 20.0 / 2f64.sqrt();
        let want = [field + 20.0 / 6.0, 10.0 - field];
        assert!(
            (out.command[0] - want[0]).abs() < 1e-9,
            "{:?} {want:?}",
            out.command
        );
        assert!((out.command[1] - want[1]).abs() < 1e-9, "{:?}", out.command);
        assert!((out.command[0] - 5.465).abs() < 0.01 && (out.command[1] - 7.868).abs() < 0.01);
    }

    #[test]
    fn flat_params_apply() {
        // FFP with fr_dist 10: an obstacle 50 m away with alpha 80.5 gives gamma 1 - (40/80.5)^2.
        let out = step_json(
            r#"{"protocol": "ffp", "params": {"fr_dist": 10}, "self": {"pos": [0, 0, 40], "heading": 0},
                "target": [0, 200, 40], "others": [{"pos": [50, 0, 40], "heading": 0}]}"#,
        )
        .unwrap();
        let g = 1.0 - (40.0f64 / 80.5).powi(2);
        assert!((out.repulsion[0] + 20.0 * g).abs() < 1e-12);
        let e = step_json(r#"{"protocol": "ffp", "params": {"fr_dist": -1}, "self": {"pos": [0,0,0], "heading": 0}, "target": [0,0,0]}"#).unwrap_err();
        assert_eq!(
            e.message(),
            "params.fr_dist: must be greater than 0 (got -1)"
        );
        let e = step_json(r#"{"protocol": "ffp", "params": {"speed": 1}, "self": {"pos": [0,0,0], "heading": 0}, "target": [0,0,0]}"#).unwrap_err();
        assert_eq!(e.message(), "params.speed: unknown parameter");
    }

    #[test]
    fn bad_numbers() {
        let e = step_json(
            r#"{"protocol": "ffp", "self": {"pos": [1e300,0,0], "heading": 0}, "target": [0,0,0]}"#,
        )
        .unwrap_err();
        assert!(
            e.message().starts_with("self.pos[0]: must be within"),
            "{e}"
        );
        let e = step_json(r#"{"protocol": "ffp", "self": {"pos": [0,0,0]}, "target": [0,0,0]}"#)
            .unwrap_err();
        assert!(e.message().contains("missing field `heading`"), "{e}");
    }
}
