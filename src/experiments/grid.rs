//! A sweep grid the user sets: for each of the four D-FFP parameters a list of values or a range
//! with a step, from a `dffp-grid/1` file (`dffp sweep --grid FILE`), the command line's
//! `--fr-dist 50:70:10` options, or the page's form and `dffp.sweep({grid})`.
//!
//! ```json
//! {"format": "dffp-grid/1",
//!  "fr_dist": [50, 60, 70],
//!  "alpha": {"from": 10, "to": 30, "step": 5},
//!  "dir_factor": [4, 6],
//!  "dir_ratio": {"from": 0.2, "to": 0.4, "step": 0.1}}
//! ```
//!
//! An axis left out keeps table 4.1's values, so a file that names one axis refines that one.
//! A range holds `from`, `from + step`, ... up to `to` (inclusive, with a 1e-9 tolerance on the
//! count so that 0.2 to 0.4 by 0.1 holds 0.4), each rounded to 1e-9 so that 0.2 + 0.1 is 0.3 and
//! the thesis's own setting is found in the grid.

use super::sweep::SweepGrid;
use crate::error::{finite, parse_json, Error, Result};
use crate::params::Params;
use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};
use std::fmt;
use ts_rs::TS;

/// The format tag a grid file may carry.
pub const GRID_FORMAT: &str = "dffp-grid/1";
/// Most values on one axis (a step of 1e-6 by mistake would otherwise ask for millions).
pub const MAX_AXIS_VALUES: usize = 10_000;

/// `from` to `to` (inclusive) by `step`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, TS)]
#[serde(deny_unknown_fields)]
pub struct Range {
    /// The first value.
    pub from: f64,
    /// The last value at most.
    pub to: f64,
    /// The step, > 0.
    pub step: f64,
}

/// One axis of a grid: a list of values or a range.
#[derive(Debug, Clone, PartialEq, Serialize, TS)]
#[serde(untagged)]
pub enum Axis {
    /// These values, in this order.
    Values(Vec<f64>),
    /// A range with a step.
    Range(Range),
}

impl<'de> Deserialize<'de> for Axis {
    // By hand rather than untagged, so that a bad field inside a range keeps its own message.
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Axis;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a list of numbers or {\"from\", \"to\", \"step\"}")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> std::result::Result<Axis, A::Error> {
                Vec::<f64>::deserialize(de::value::SeqAccessDeserializer::new(seq))
                    .map(Axis::Values)
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> std::result::Result<Axis, A::Error> {
                Range::deserialize(de::value::MapAccessDeserializer::new(map)).map(Axis::Range)
            }
        }
        d.deserialize_any(V)
    }
}

/// Rounds to 1e-9, so that 0.2 + 0.1 is the 0.3 a user typed.
fn round9(x: f64) -> f64 {
    (x * 1e9).round() / 1e9
}

impl Axis {
    /// The values this axis stands for; `name` names it in errors.
    pub fn values(&self, name: &str) -> Result<Vec<f64>> {
        match self {
            Axis::Values(v) => {
                if v.len() > MAX_AXIS_VALUES {
                    return Err(Error::field(
                        name,
                        format!("at most {MAX_AXIS_VALUES} values (got {})", v.len()),
                    ));
                }
                Ok(v.clone())
            }
            Axis::Range(r) => {
                let from = finite(&format!("{name}.from"), r.from)?;
                let to = finite(&format!("{name}.to"), r.to)?;
                let step = finite(&format!("{name}.step"), r.step)?;
                if step <= 0.0 {
                    return Err(Error::field(
                        &format!("{name}.step"),
                        format!("must be greater than 0 (got {step})"),
                    ));
                }
                if to < from {
                    return Err(Error::field(
                        &format!("{name}.to"),
                        format!("must be at least from ({from}) (got {to})"),
                    ));
                }
                let count = ((to - from) / step + 1e-9).floor() + 1.0;
                if count > MAX_AXIS_VALUES as f64 {
                    return Err(Error::field(
                        name,
                        format!("{from} to {to} by {step} is more than {MAX_AXIS_VALUES} values"),
                    ));
                }
                Ok((0..count as usize)
                    .map(|k| round9(from + k as f64 * step))
                    .collect())
            }
        }
    }

    /// The command line's form: `50,60,70` (values) or `10:30:5` (from:to:step).
    pub fn parse(name: &str, text: &str) -> Result<Axis> {
        let num = |s: &str| -> Result<f64> {
            let v: f64 = s.trim().parse().map_err(|_| {
                Error::field(
                    name,
                    format!("\"{}\" is not a number (in \"{text}\")", s.trim()),
                )
            })?;
            finite(name, v)
        };
        if text.contains(':') {
            let parts: Vec<&str> = text.split(':').collect();
            let [from, to, step] = parts.as_slice() else {
                return Err(Error::field(
                    name,
                    format!("a range is from:to:step (got \"{text}\")"),
                ));
            };
            return Ok(Axis::Range(Range {
                from: num(from)?,
                to: num(to)?,
                step: num(step)?,
            }));
        }
        text.split(',')
            .map(num)
            .collect::<Result<Vec<f64>>>()
            .map(Axis::Values)
    }
}

/// A grid as a file, `dffp.sweep({grid})` or the page's form gives it; axes left out keep
/// table 4.1's values.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize, TS)]
#[serde(default, deny_unknown_fields)]
pub struct GridSpec {
    /// Optional format tag; when present it must be `dffp-grid/1`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub format: Option<String>,
    /// Full-repulsion radius, m.
    #[ts(optional)]
    pub fr_dist: Option<Axis>,
    /// Falloff length, m.
    #[ts(optional)]
    pub alpha: Option<Axis>,
    /// Lobe sharpness.
    #[ts(optional)]
    pub dir_factor: Option<Axis>,
    /// Omnidirectional floor.
    #[ts(optional)]
    pub dir_ratio: Option<Axis>,
}

impl GridSpec {
    /// Reads a grid file's text.
    pub fn from_json(text: &str) -> Result<GridSpec> {
        parse_json(text)
    }

    /// The grid of values, checked against `params` (every value a valid D-FFP setting).
    pub fn resolve(&self, params: &Params) -> Result<SweepGrid> {
        if let Some(f) = &self.format {
            if f != GRID_FORMAT {
                return Err(Error::field(
                    "format",
                    format!("must be \"{GRID_FORMAT}\" (got \"{f}\")"),
                ));
            }
        }
        let base = SweepGrid::default();
        let axis = |name: &str, a: &Option<Axis>, default: Vec<f64>| match a {
            Some(a) => a.values(name),
            None => Ok(default),
        };
        let grid = SweepGrid {
            fr_dist: axis("fr_dist", &self.fr_dist, base.fr_dist)?,
            alpha: axis("alpha", &self.alpha, base.alpha)?,
            dir_factor: axis("dir_factor", &self.dir_factor, base.dir_factor)?,
            dir_ratio: axis("dir_ratio", &self.dir_ratio, base.dir_ratio)?,
        };
        grid.validate(params)?;
        Ok(grid)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_hold_their_ends_exactly() {
        let r = Axis::Range(Range {
            from: 0.2,
            to: 0.4,
            step: 0.1,
        });
        assert_eq!(r.values("dir_ratio").unwrap(), vec![0.2, 0.3, 0.4]);
        let r = Axis::parse("alpha", "10:30:5").unwrap();
        assert_eq!(
            r.values("alpha").unwrap(),
            vec![10.0, 15.0, 20.0, 25.0, 30.0]
        );
        assert_eq!(
            Axis::parse("fr_dist", "50, 70").unwrap(),
            Axis::Values(vec![50.0, 70.0])
        );
        let one = Axis::Range(Range {
            from: 3.0,
            to: 3.0,
            step: 1.0,
        });
        assert_eq!(one.values("x").unwrap(), vec![3.0]);
    }

    #[test]
    fn files_and_defaults() {
        let g = GridSpec::from_json(
            r#"{"format": "dffp-grid/1", "alpha": {"from": 10, "to": 30, "step": 10}, "dir_factor": [6]}"#,
        )
        .unwrap();
        let grid = g.resolve(&Params::default()).unwrap();
        assert_eq!(grid.alpha, vec![10.0, 20.0, 30.0]);
        assert_eq!(grid.dir_factor, vec![6.0]);
        assert_eq!(grid.fr_dist, SweepGrid::default().fr_dist);
        assert_eq!(grid.settings().len(), 27);
        assert_eq!(
            GridSpec::default().resolve(&Params::default()).unwrap(),
            SweepGrid::default()
        );
    }

    #[test]
    fn bad_grids_say_where() {
        let p = Params::default();
        let msg = |text: &str| {
            GridSpec::from_json(text)
                .and_then(|g| g.resolve(&p))
                .unwrap_err()
                .message()
                .to_string()
        };
        assert_eq!(
            msg(r#"{"alpha": {"from": 10, "to": 30, "step": 0}}"#),
            "alpha.step: must be greater than 0 (got 0)"
        );
        assert_eq!(
            msg(r#"{"alpha": {"from": 30, "to": 10, "step": 5}}"#),
            "alpha.to: must be at least from (30) (got 10)"
        );
        assert!(
            msg(r#"{"alpha": {"from": 10, "to": 30, "stp": 5}}"#).contains("unknown field `stp`")
        );
        assert!(msg(r#"{"alhpa": [1]}"#).contains("unknown field `alhpa`"));
        assert_eq!(
            msg(r#"{"dir_ratio": [0.2, 1.5]}"#),
            "dir_ratio[1]: dffp.dir_ratio: must be between 0 and 1 (got 1.5)"
        );
        assert_eq!(
            msg(r#"{"format": "dffp-grid/2"}"#),
            "format: must be \"dffp-grid/1\" (got \"dffp-grid/2\")"
        );
        assert!(
            msg(r#"{"fr_dist": {"from": 1, "to": 100000, "step": 0.001}}"#)
                .contains("more than 10000 values")
        );
        assert!(msg(r#"{"fr_dist": "50"}"#).starts_with("fr_dist: invalid type"));
        assert_eq!(
            Axis::parse("alpha", "10:x:5").unwrap_err().message(),
            "alpha: \"x\" is not a number (in \"10:x:5\")"
        );
        assert_eq!(
            Axis::parse("alpha", "10:20").unwrap_err().message(),
            "alpha: a range is from:to:step (got \"10:20\")"
        );
    }
}
