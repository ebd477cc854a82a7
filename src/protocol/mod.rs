//! The control law shared by both protocols (attraction, clamp, yaw) and the protocol switch.
//!
//! - [`ffp`]: the omnidirectional Force Field Protocol (horizontal-only repulsion).
//! - [`dffp`]: the Directional Force Field Protocol; its lobe is [`dffp::lobe`].
//! - [`sdffp`]: our safe variant of D-FFP (not the thesis's).
//! - [`orca`]: horizontal ORCA, the velocity-obstacle reference.
//! - [`sequencing`]: SD-FFP's first-come-first-served rule at shared waypoints and ends.
//! - `none`: attraction only, the baseline for the time overhead.
//! - [`explain`]: one control step taken apart term by term, for the lab's step inspector.
//! - [`field_map`]: the repulsion a test drone would feel over a grid, for the lab's field view.

pub mod dffp;
pub mod explain;
pub mod ffp;
pub mod field_map;
pub mod orca;
pub mod sdffp;
pub mod sequencing;

use crate::error::{Error, Result};
use crate::params::Params;
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt;

pub use dffp::VirtualLimits;

/// How hard a field strength of 1 pushes, m/s: `repulsion_gain * max_speed` (20 m/s with the
/// defaults). Every field protocol scales its sum of gamma(d) F(theta) by it, and the page's
/// field map reads it to scale its colours and iso-lines, so it is written once.
pub fn push_scale(p: &Params) -> f64 {
    p.control.repulsion_gain * p.control.max_speed
}

/// Which avoidance law a cooperating drone flies. Written (JSON, reports, files) as its name,
/// `none`, `ffp`, `dffp`, `sdffp` or `orca`; read in any case, `d-ffp` and `sd-ffp` too.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, ts_rs::TS)]
#[serde(rename_all = "lowercase")]
pub enum Protocol {
    /// Attraction only: the no-avoidance baseline.
    None,
    /// The omnidirectional Force Field Protocol.
    Ffp,
    /// The Directional Force Field Protocol.
    Dffp,
    /// SD-FFP, our safe variant of D-FFP (see [`sdffp`]).
    Sdffp,
    /// Horizontal ORCA, the velocity-obstacle reference (see [`orca`]).
    Orca,
}

impl Protocol {
    /// Every protocol, in the order the tables print them (and their codes in the lab's flat
    /// records: the place in this list).
    pub const ALL: [Protocol; 5] = [
        Protocol::None,
        Protocol::Ffp,
        Protocol::Dffp,
        Protocol::Sdffp,
        Protocol::Orca,
    ];

    /// The thesis's three, as table 5.1 prints them.
    pub const THESIS: [Protocol; 3] = [Protocol::None, Protocol::Ffp, Protocol::Dffp];

    /// The thesis's comparison, FFP against D-FFP (table 5.1's columns besides none): the lab's
    /// two panes, left to right, when nothing else is asked.
    pub const COMPARED: [Protocol; 2] = [Protocol::Ffp, Protocol::Dffp];

    /// The name used on the command line and in JSON: `none`, `ffp`, `dffp`, `sdffp`, `orca`.
    pub fn name(self) -> &'static str {
        match self {
            Protocol::None => "none",
            Protocol::Ffp => "ffp",
            Protocol::Dffp => "dffp",
            Protocol::Sdffp => "sdffp",
            Protocol::Orca => "orca",
        }
    }

    /// Parses a protocol name (any case; `d-ffp` and `sd-ffp` too).
    pub fn parse(s: &str) -> Result<Protocol> {
        Protocol::of_name(s).ok_or_else(|| Error::field("protocol", unknown_protocol(s)))
    }

    fn of_name(s: &str) -> Option<Protocol> {
        match s.to_ascii_lowercase().as_str() {
            "none" => Some(Protocol::None),
            "ffp" => Some(Protocol::Ffp),
            "dffp" | "d-ffp" => Some(Protocol::Dffp),
            "sdffp" | "sd-ffp" => Some(Protocol::Sdffp),
            "orca" => Some(Protocol::Orca),
            _ => None,
        }
    }

    /// Parses a comma-separated list (`ffp,dffp,orca`), each name once.
    pub fn parse_list(s: &str) -> Result<Vec<Protocol>> {
        Protocol::parse_names(s.split(',').map(str::trim).filter(|n| !n.is_empty()))
    }

    /// Parses a list of names (`--protocols`, an experiment's `protocols`), each name once, at
    /// least one.
    pub(crate) fn parse_names<'a>(
        names: impl IntoIterator<Item = &'a str>,
    ) -> Result<Vec<Protocol>> {
        let mut out: Vec<Protocol> = Vec::new();
        for name in names {
            let p = Protocol::parse(name).map_err(|e| e.context("protocols"))?;
            if out.contains(&p) {
                return Err(Error::field(
                    "protocols",
                    format!("\"{name}\" is listed twice"),
                ));
            }
            out.push(p);
        }
        if out.is_empty() {
            return Err(Error::field("protocols", "needs at least one protocol"));
        }
        Ok(out)
    }

    /// Distance beyond which an obstacle contributes exactly nothing, m (fr_dist + alpha for
    /// the fields; what can be reached within the time horizon for ORCA).
    pub(crate) fn cutoff(self, p: &Params) -> f64 {
        match self {
            Protocol::None => 0.0,
            Protocol::Ffp => p.ffp.fr_dist + p.ffp.alpha,
            Protocol::Dffp => p.dffp.fr_dist + p.dffp.alpha,
            Protocol::Sdffp => sdffp::reach(p) + tracked_margin(p),
            Protocol::Orca => orca::reach(p) + tracked_margin(p),
        }
    }

    /// The potential field this protocol flies, named by the protocol whose parameter section
    /// shapes it: FFP's and D-FFP's are their own; SD-FFP flies D-FFP's (its braking core and
    /// conflict resolution come on top); ORCA and no avoidance have none. The lab draws it round
    /// each drone.
    pub fn field(self) -> Option<Protocol> {
        match self {
            Protocol::Ffp => Some(Protocol::Ffp),
            Protocol::Dffp | Protocol::Sdffp => Some(Protocol::Dffp),
            Protocol::None | Protocol::Orca => None,
        }
    }

    /// Whether the protocol uses velocities (its own and the obstacles' estimated from
    /// their beacons), so that the run loop estimates them only when they are used.
    pub(crate) fn uses_motion(self) -> bool {
        matches!(self, Protocol::Sdffp | Protocol::Orca)
    }
}

/// What is wrong with a protocol name that is none of them.
fn unknown_protocol(s: &str) -> String {
    let names: Vec<&str> = Protocol::ALL.iter().map(|p| p.name()).collect();
    let expected = match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => names.concat(),
    };
    format!("unknown protocol \"{s}\" (expected {expected})")
}

/// Its name, padded as a text table asks (`{:<8}`).
impl fmt::Display for Protocol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.name())
    }
}

/// Read from any name [`Protocol::parse`] takes, with its message (a `dffp step` line, a
/// `dffp.run` request, a report read back).
impl<'de> Deserialize<'de> for Protocol {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct Name;
        impl serde::de::Visitor<'_> for Name {
            type Value = Protocol;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a protocol name")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> std::result::Result<Protocol, E> {
                Protocol::of_name(s).ok_or_else(|| E::custom(unknown_protocol(s)))
            }
        }
        d.deserialize_str(Name)
    }
}

/// What a drone knows of motion, beyond positions and headings: its own velocity (its flight
/// controller's) and each obstacle's, estimated from its beacons (`sim::tracks`), with how
/// uncertain each obstacle's position is. Only `Protocol::uses_motion` protocols read it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Motion<'a> {
    /// The deciding drone's velocity, m/s.
    pub own_vel: DVec3,
    /// Each obstacle's estimated velocity, m/s, in the order of the obstacles; shorter (or
    /// empty) when unknown, and a missing one counts as hovering.
    pub obstacle_vel: &'a [DVec3],
    /// The standard deviation of each obstacle's position on each axis, m, as the tracker has
    /// it, in the order of the obstacles; a missing one counts as 0 (exactly known).
    pub obstacle_sigma: &'a [f64],
}

impl Motion<'_> {
    /// Obstacle `k`'s velocity, or zero when it is not known.
    pub fn of(&self, k: usize) -> DVec3 {
        self.obstacle_vel.get(k).copied().unwrap_or(DVec3::ZERO)
    }

    /// How much farther from obstacle `k` the protocol keeps for its position's uncertainty,
    /// m: `tracker.widen_sigmas` standard deviations, at most [`MAX_WIDENING_M`].
    pub fn widening(&self, k: usize, p: &Params) -> f64 {
        let sigma = self.obstacle_sigma.get(k).copied().unwrap_or(0.0);
        (p.tracker.widen_sigmas * sigma).min(MAX_WIDENING_M)
    }
}

/// The most a tracked position's uncertainty widens the distances kept, m: one collision
/// distance. A neighbour known worse than that has not been heard for seconds; the bound keeps
/// the protocols' reach (what they gather) a fixed distance.
pub const MAX_WIDENING_M: f64 = 10.0;

/// How much farther SD-FFP and ORCA look with the tracker, m: the widest widening.
fn tracked_margin(p: &Params) -> f64 {
    if p.tracker.enabled {
        MAX_WIDENING_M
    } else {
        0.0
    }
}

/// What a drone knows of one other drone: its last beaconed position and heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obstacle {
    /// Beaconed position, m.
    pub pos: DVec3,
    /// Beaconed compass heading, rad.
    pub heading: f64,
    /// The sender's order in the scenario; breaks the tie when two drones coincide.
    pub index: usize,
}

/// The deciding drone's own state, as it knows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ownship {
    /// Position, m.
    pub pos: DVec3,
    /// Compass heading, rad.
    pub heading: f64,
    /// Order in the scenario (see [`Obstacle::index`]).
    pub index: usize,
    /// D-FFP's virtual floor and ceiling from the previous step.
    pub limits: VirtualLimits,
}

/// One control step's output, every vector in m/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Control {
    /// Pull toward the waypoint.
    pub attraction: DVec3,
    /// Total push away from the obstacles, after the gain.
    pub repulsion: DVec3,
    /// attraction + repulsion, rescaled to max_speed if longer.
    pub command: DVec3,
    /// Yaw command, rad in [0, 2 pi).
    pub yaw: f64,
    /// The virtual limits after this step (updated by D-FFP only).
    pub limits: VirtualLimits,
}

/// The unit compass vector of heading `h`: (sin h, cos h, 0).
pub(crate) fn heading_vector(h: f64) -> DVec3 {
    DVec3::new(libm::sin(h), libm::cos(h), 0.0)
}

/// `a.rem_euclid(2 pi)`, bit for bit, without the software `fmod` for the angles a step
/// produces (within one turn of [0, 2 pi)): there the remainder is `a`, `a + 2 pi` or `a - 2 pi`,
/// and `a - 2 pi` is exact for a in [2 pi, 4 pi) (Sterbenz), as `fmod` is.
#[inline]
pub(crate) fn rem_turn(a: f64) -> f64 {
    const TAU: f64 = 2.0 * PI;
    if (0.0..TAU).contains(&a) {
        a
    } else if a > -TAU && a < 0.0 {
        // rem_euclid: fmod gives a itself, then adds 2 pi (-2 pi itself gives -0).
        a + TAU
    } else if (TAU..2.0 * TAU).contains(&a) {
        a - TAU
    } else {
        a.rem_euclid(TAU)
    }
}

/// Wraps an angle to [0, 2 pi).
pub(crate) fn wrap_angle(a: f64) -> f64 {
    let w = rem_turn(a);
    if w >= 2.0 * PI {
        0.0
    } else {
        w
    }
}

/// The field's distance falloff, shared by FFP and D-FFP: 1 inside `fr_dist`, then
/// max(1 - ((d - fr_dist) / alpha)^2, 0).
pub fn gamma(d: f64, fr_dist: f64, alpha: f64) -> f64 {
    if d <= fr_dist {
        1.0
    } else {
        let x = (d - fr_dist) / alpha;
        (1.0 - x * x).max(0.0)
    }
}

/// Where to push when two drones are at the same point (the thesis leaves it undefined):
/// sideways, perpendicular to the drone's own heading, to its right if it comes first in the
/// scenario and to its left otherwise, so two coincident drones with one heading split apart.
pub(crate) fn escape_direction(heading: f64, self_index: usize, other_index: usize) -> DVec3 {
    let right = DVec3::new(libm::cos(heading), -libm::sin(heading), 0.0);
    if self_index <= other_index {
        right
    } else {
        -right
    }
}

/// Below this length a direction is taken as undefined (m); far below any noise or step.
pub(crate) const DEGENERATE_M: f64 = 1e-9;

/// `v` normalised, or `fallback` when `v` is too short to have a direction.
pub(crate) fn unit_or(v: DVec3, fallback: DVec3) -> DVec3 {
    unit_or_else(v, || fallback)
}

/// As [`unit_or`], working the fallback out only when it is needed (the escape direction costs
/// a sine and a cosine per obstacle).
pub(crate) fn unit_or_else(v: DVec3, fallback: impl FnOnce() -> DVec3) -> DVec3 {
    let len = v.length();
    if len > DEGENERATE_M {
        v / len
    } else {
        fallback()
    }
}

/// The attraction's slow-down factor at `dist` m from the waypoint: 1 from t_dist on, 0.5 inside.
pub(crate) fn beta(dist: f64, p: &Params) -> f64 {
    if dist >= p.control.t_dist {
        1.0
    } else {
        0.5
    }
}

/// attraction = unit(target - pos) * max_speed * beta, beta = 1 beyond t_dist and 0.5 inside.
pub fn attraction(pos: DVec3, target: DVec3, p: &Params) -> DVec3 {
    let to = target - pos;
    unit_or(to, DVec3::ZERO) * (p.control.max_speed * beta(to.length(), p))
}

/// `v` rescaled to `max` if it is longer.
pub(crate) fn clamp_speed(v: DVec3, max: f64) -> DVec3 {
    let len = v.length();
    if len > max {
        v * (max / len)
    } else {
        v
    }
}

/// yaw = atan2(command.x, command.y); a command with no horizontal part keeps `current`
/// (atan2(0, 0) would snap every hovering drone to north).
pub(crate) fn yaw_command(command: DVec3, current: f64) -> f64 {
    if command.x.abs() < DEGENERATE_M && command.y.abs() < DEGENERATE_M {
        current
    } else {
        wrap_angle(libm::atan2(command.x, command.y))
    }
}

/// One control step of a cooperating drone: attraction plus the protocol's repulsion, with what
/// it knows of motion (read only by SD-FFP and ORCA).
pub(crate) fn control_step(
    protocol: Protocol,
    own: &Ownship,
    target: DVec3,
    obstacles: &[Obstacle],
    motion: &Motion,
    p: &Params,
) -> Control {
    let mut limits = own.limits;
    let attraction = attraction(own.pos, target, p);
    let repulsion = match protocol {
        Protocol::None => DVec3::ZERO,
        Protocol::Ffp => ffp::repulsion(own, obstacles, p),
        Protocol::Dffp => {
            limits = dffp::update_limits(own.limits, own.pos.z, target.z, &p.dffp);
            dffp::repulsion(&Ownship { limits, ..*own }, target.z, obstacles, p)
        }
        Protocol::Sdffp => {
            limits = dffp::update_limits(own.limits, own.pos.z, target.z, &p.dffp);
            sdffp::repulsion(&Ownship { limits, ..*own }, target, obstacles, motion, p)
        }
        Protocol::Orca => return orca::control(own, attraction, obstacles, motion, p),
    };
    let command = clamp_speed(attraction + repulsion, p.control.max_speed);
    Control {
        attraction,
        repulsion,
        command,
        yaw: yaw_command(command, own.heading),
        limits,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_by_hand() {
        assert_eq!(gamma(0.0, 40.0, 80.5), 1.0);
        assert_eq!(gamma(40.0, 40.0, 80.5), 1.0);
        // d = 80.25: x = 40.25 / 80.5 = 0.5, gamma = 0.75.
        assert!((gamma(80.25, 40.0, 80.5) - 0.75).abs() < 1e-15);
        assert_eq!(gamma(120.5, 40.0, 80.5), 0.0);
        assert_eq!(gamma(500.0, 40.0, 80.5), 0.0);
        // D-FFP: d = 85: x = 0.5, gamma = 0.75; d = 100: 0.
        assert!((gamma(85.0, 70.0, 30.0) - 0.75).abs() < 1e-15);
        assert_eq!(gamma(100.0, 70.0, 30.0), 0.0);
    }

    #[test]
    fn attraction_halves_inside_t_dist() {
        let p = Params::default();
        let a = attraction(DVec3::ZERO, DVec3::new(0.0, 100.0, 0.0), &p);
        assert_eq!(a, DVec3::new(0.0, 10.0, 0.0));
        let a = attraction(DVec3::ZERO, DVec3::new(30.0, 0.0, 0.0), &p);
        assert_eq!(a, DVec3::new(5.0, 0.0, 0.0));
        assert_eq!(attraction(DVec3::ONE, DVec3::ONE, &p), DVec3::ZERO);
    }

    #[test]
    fn clamp_rescales_only_when_longer() {
        assert_eq!(
            clamp_speed(DVec3::new(30.0, 40.0, 0.0), 10.0),
            DVec3::new(6.0, 8.0, 0.0)
        );
        assert_eq!(
            clamp_speed(DVec3::new(3.0, 4.0, 0.0), 10.0),
            DVec3::new(3.0, 4.0, 0.0)
        );
    }

    #[test]
    fn yaw_is_compass() {
        assert_eq!(yaw_command(DVec3::new(0.0, 1.0, 0.0), 1.0), 0.0);
        assert!((yaw_command(DVec3::new(1.0, 0.0, 0.0), 0.0) - PI / 2.0).abs() < 1e-15);
        assert!((yaw_command(DVec3::new(-1.0, 0.0, 0.0), 0.0) - 1.5 * PI).abs() < 1e-15);
        assert_eq!(yaw_command(DVec3::new(0.0, 0.0, 2.0), 0.7), 0.7);
    }

    #[test]
    fn rem_turn_is_rem_euclid() {
        let tau = 2.0 * PI;
        let mut edges = vec![
            0.0,
            -0.0,
            tau,
            -tau,
            2.0 * tau,
            -2.0 * tau,
            1e-300,
            -1e-300,
            7e5,
        ];
        for e in [0.0, tau, -tau, 2.0 * tau] {
            let mut up = e;
            let mut down = e;
            for _ in 0..4 {
                up = f64::from_bits(f64::to_bits(up) + 1);
                down = if down == 0.0 {
                    -1e-320
                } else {
                    f64::from_bits(f64::to_bits(down) - 1)
                };
                edges.extend([up, down, -up, -down]);
            }
        }
        let mut s = 1u64;
        for _ in 0..200_000 {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            edges.push(((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 8.0 * tau);
        }
        for a in edges {
            assert_eq!(rem_turn(a).to_bits(), a.rem_euclid(tau).to_bits(), "{a:e}");
        }
    }

    #[test]
    fn escape_sides_differ() {
        let a = escape_direction(0.0, 0, 1);
        let b = escape_direction(0.0, 1, 0);
        assert_eq!(a, DVec3::new(1.0, 0.0, 0.0));
        assert_eq!(b, -a);
    }

    #[test]
    fn protocol_names() {
        for p in Protocol::ALL {
            assert_eq!(Protocol::parse(p.name()).unwrap(), p);
        }
        assert_eq!(
            Protocol::parse("magnet").unwrap_err().message(),
            "protocol: unknown protocol \"magnet\" (expected none, ffp, dffp, sdffp or orca)"
        );
        // JSON: written as the name, read as parse reads it, with its message.
        for p in Protocol::ALL {
            let text = serde_json::to_string(&p).unwrap();
            assert_eq!(text, format!("\"{}\"", p.name()));
            assert_eq!(serde_json::from_str::<Protocol>(&text).unwrap(), p);
        }
        assert_eq!(
            serde_json::from_str::<Protocol>("\"D-FFP\"").unwrap(),
            Protocol::Dffp
        );
        let e = crate::error::parse_json::<Protocol>("\"magnet\"").unwrap_err();
        assert!(
            e.message().starts_with("unknown protocol \"magnet\""),
            "{e}"
        );
        assert_eq!(format!("[{:<6}]", Protocol::Ffp), "[ffp   ]");
    }
}
