//! `dffp.run({scenario, protocol, params?, seed?, drones?})`: the browser's one-call run, with the
//! command line's defaults, so that both print the same object for the same run.

use crate::error::{Error, Result};
use crate::params::Params;
use crate::protocol::Protocol;
use crate::scenario::{by_name, random, Scenario};
use crate::sim::{run, RunReport};
use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::Deserialize;
use std::fmt;

/// A scenario given by name (`"CR90"`, `"random"`) or inline as a `dffp-scenario/1` object.
#[derive(Debug, Clone, PartialEq)]
pub enum ScenarioArg {
    /// A built-in name or `random`.
    Name(String),
    /// A scenario object.
    Inline(Box<Scenario>),
}

impl<'de> Deserialize<'de> for ScenarioArg {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = ScenarioArg;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a scenario name or a scenario object")
            }
            fn visit_str<E: de::Error>(self, s: &str) -> std::result::Result<ScenarioArg, E> {
                Ok(ScenarioArg::Name(s.to_string()))
            }
            fn visit_map<A: MapAccess<'de>>(
                self,
                map: A,
            ) -> std::result::Result<ScenarioArg, A::Error> {
                // Keeps the inner field's own error ("unknown field `x`"), which an untagged enum would lose.
                let s = Scenario::deserialize(de::value::MapAccessDeserializer::new(map))?;
                Ok(ScenarioArg::Inline(Box::new(s)))
            }
        }
        d.deserialize_any(V)
    }
}

fn default_protocol() -> String {
    "dffp".to_string()
}

/// What `dffp.run()` takes; the defaults are `dffp run`'s (protocol dffp, seed 5, default parameters).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunRequest {
    /// The scenario.
    pub scenario: ScenarioArg,
    /// `none`, `ffp` or `dffp`.
    #[serde(default = "default_protocol")]
    pub protocol: String,
    /// Parameters; absent fields keep their defaults.
    #[serde(default)]
    pub params: Option<Params>,
    /// Seed (default 5, as the command line).
    #[serde(default)]
    pub seed: Option<u64>,
    /// Drones, for `random`.
    #[serde(default)]
    pub drones: Option<usize>,
}

impl RunRequest {
    /// The scenario, protocol, parameters and seed this request stands for.
    pub fn resolve(&self) -> Result<(Scenario, Protocol, Params, u64)> {
        let seed = self.seed.unwrap_or(random::DEFAULT_SEED);
        let protocol = Protocol::parse(&self.protocol)?;
        let params = self.params.clone().unwrap_or_default();
        params.validate().map_err(|e| e.context("params"))?;
        let scenario = match &self.scenario {
            ScenarioArg::Name(n) => {
                if self.drones.is_some() && !n.eq_ignore_ascii_case("random") {
                    return Err(Error::field(
                        "drones",
                        "only applies to scenario \"random\"",
                    ));
                }
                by_name(n, self.drones, seed)?
            }
            ScenarioArg::Inline(s) => {
                s.validate().map_err(|e| e.context("scenario"))?;
                (**s).clone()
            }
        };
        Ok((scenario, protocol, params, seed))
    }

    /// Flies the run, baseline included.
    pub fn execute(&self) -> Result<RunReport> {
        let (s, p, params, seed) = self.resolve()?;
        run(&s, p, &params, seed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_objects_and_errors() {
        let r: RunRequest =
            crate::error::parse_json(r#"{"scenario": "HO", "protocol": "ffp"}"#).unwrap();
        assert_eq!(r.resolve().unwrap().3, 5);
        let r: RunRequest = crate::error::parse_json(
            r#"{"scenario": {"drones": [{"id": "a", "route": [[0,0,40],[50,0,40]]}]}}"#,
        )
        .unwrap();
        assert!(matches!(r.scenario, ScenarioArg::Inline(_)));
        assert!(r.execute().unwrap().completed);
        let e = crate::error::parse_json::<RunRequest>(r#"{"scenario": {"drones": [], "zzz": 1}}"#)
            .unwrap_err();
        assert!(e.message().contains("unknown field `zzz`"), "{e}");
        let e = crate::error::parse_json::<RunRequest>(r#"{"scenario": 3}"#).unwrap_err();
        assert!(e.message().starts_with("scenario: invalid type"), "{e}");
    }

    #[test]
    fn unknown_top_level_field() {
        let e = crate::error::parse_json::<RunRequest>(r#"{"scenario": "HO", "sneed": 3}"#);
        assert!(e.is_err(), "{e:?}");
        let v = serde_json::json!({"scenario": "HO", "sneed": 3});
        let r: std::result::Result<RunRequest, _> = serde_path_to_error::deserialize(v);
        assert!(r.is_err(), "via Value: {r:?}");
    }
}
