//! One control step taken apart, for the lab's step inspector: every intermediate number of
//! `control_step` (beta, the attraction, per obstacle d, gamma(d), theta,
//! F1, F2, the z reduction and its push; the sum, the clamp, the yaw, the virtual limits).
//!
//! It is computed by the very functions `control_step` calls, in the same order
//! ([`super::ffp::term`], [`super::dffp::push`], [`super::attraction`], `super::clamp_speed`,
//! `super::yaw_command`, `super::dffp::update_limits`), so its command is `control_step`'s to
//! the bit (a test checks it on random states); the extra numbers are read, never re-derived.

use super::dffp::{combine, lobe, theta, update_limits, z_reduction};
use super::{
    attraction, beta, clamp_speed, control_step, dffp, ffp, gamma, yaw_command, Motion, Obstacle,
    Ownship, Protocol, VirtualLimits,
};
use crate::params::Params;
use glam::DVec3;
use serde::Serialize;
use std::f64::consts::PI;
use ts_rs::TS;

/// Which part of the field pushed an obstacle away, for the inspector's colours.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, TS)]
#[serde(rename_all = "lowercase")]
pub enum Catch {
    /// D-FFP: inside this drone's own lobe (F1 above the floor and at least F2).
    Own,
    /// D-FFP: inside the other drone's lobe (F2 above the floor and above F1).
    Other,
    /// D-FFP: in neither lobe; only the omnidirectional floor dir_ratio pushes.
    Floor,
    /// FFP: the omnidirectional field, the same in every direction.
    Omni,
    /// Beyond the field (gamma = 0) or a zero strength: no push.
    None,
}

/// One obstacle's row in the inspector. Angles in rad, distances in m, pushes in m/s.
#[derive(Debug, Clone, PartialEq, Serialize, TS)]
pub struct ObstacleTerm {
    /// The sender's order in the scenario.
    pub index: usize,
    /// The heard (beaconed) position, m.
    pub pos: [f64; 3],
    /// The heard heading, rad.
    pub heading: f64,
    /// 3-D distance from this drone, m.
    pub distance: f64,
    /// gamma(d) of this protocol's field, in [0, 1].
    pub gamma: f64,
    /// Angle of the obstacle from this drone's heading, rad in [0, pi] (D-FFP's theta for F1;
    /// shown for FFP too, which does not use it).
    pub theta_self: f64,
    /// Angle of this drone from the obstacle's heading, rad in [0, pi] (D-FFP's theta for F2).
    pub theta_other: f64,
    /// D-FFP: this drone's lobe toward the obstacle, F(theta_self); null for FFP.
    pub f1: Option<f64>,
    /// D-FFP: the obstacle's lobe toward this drone, F(theta_other); null for FFP.
    pub f2: Option<f64>,
    /// D-FFP: max(F1, F2); null for FFP.
    pub f_max: Option<f64>,
    /// The dimensionless strength: gamma for FFP, gamma * max(F1, F2) for D-FFP.
    pub strength: f64,
    /// Which part of the field caught it.
    pub catch: Catch,
    /// D-FFP: the factor on this push's vertical part (the same for every obstacle), or null.
    pub z_factor: Option<f64>,
    /// Its push after the gain, m/s (what it adds to the repulsion; FFP's is horizontal).
    pub push: [f64; 3],
}

/// A whole control step, every intermediate number. m, m/s, rad.
#[derive(Debug, Clone, PartialEq, Serialize, TS)]
pub struct Explanation {
    /// The law of the step.
    pub protocol: Protocol,
    /// The drone's own position, m.
    pub pos: [f64; 3],
    /// Its heading, rad.
    pub heading: f64,
    /// The waypoint it flies to, m.
    pub target: [f64; 3],
    /// 3-D distance to the waypoint, m.
    pub to_target_m: f64,
    /// The slow-down factor: 1 from t_dist on, 0.5 inside.
    pub beta: f64,
    /// The pull toward the waypoint, m/s.
    pub attraction: [f64; 3],
    /// repulsion_gain * max_speed: a strength of 1 pushes this hard, m/s.
    pub push_scale: f64,
    /// The obstacles heard, in sender order.
    pub obstacles: Vec<ObstacleTerm>,
    /// The sum of the pushes, m/s.
    pub repulsion: [f64; 3],
    /// attraction + repulsion before the clamp, m/s.
    pub sum: [f64; 3],
    /// Its length, m/s.
    pub sum_speed: f64,
    /// Whether the sum was longer than max_speed and rescaled to it.
    pub clamped: bool,
    /// The command flown, m/s.
    pub command: [f64; 3],
    /// The yaw command, rad.
    pub yaw: f64,
    /// The virtual floor and ceiling before this step, m.
    pub limits_before: VirtualLimits,
    /// ... and after it (updated by D-FFP only), m.
    pub limits_after: VirtualLimits,
    /// D-FFP: the factor on every vertical push this step, or null when none applies.
    pub z_reduction: Option<f64>,
    /// D-FFP: the lobe's half-width pi / (2 dir_factor), rad; null otherwise.
    pub lobe_half_width: Option<f64>,
}

impl Catch {
    /// Every kind, in code order.
    pub const ALL: [Catch; 5] = [
        Catch::Own,
        Catch::Other,
        Catch::Floor,
        Catch::Omni,
        Catch::None,
    ];

    /// Its code in a flat record (see `crate::layout`).
    pub fn code(self) -> u8 {
        self as u8
    }

    /// The name used in JSON: `own`, `other`, `floor`, `omni`, `none`.
    pub fn name(self) -> &'static str {
        match self {
            Catch::Own => "own",
            Catch::Other => "other",
            Catch::Floor => "floor",
            Catch::Omni => "omni",
            Catch::None => "none",
        }
    }
}

fn catch_of(f1: f64, f2: f64, floor: f64, strength: f64) -> Catch {
    if strength == 0.0 {
        Catch::None
    } else if f1 > floor && f1 >= f2 {
        Catch::Own
    } else if f2 > floor && f2 > f1 {
        Catch::Other
    } else {
        Catch::Floor
    }
}

/// `super::control_step` with every intermediate number. SD-FFP and ORCA (ours, not the
/// thesis's) are given as their command, repulsion and limits, with no per-obstacle rows: their
/// terms (the braking core, the predicted closest approach, ORCA's half-planes) are not the
/// force field's rows, and the inspector says so.
pub fn explain(
    protocol: Protocol,
    own: &Ownship,
    target: DVec3,
    obstacles: &[Obstacle],
    motion: &Motion,
    p: &Params,
) -> Explanation {
    let scale = super::push_scale(p);
    let mut limits = own.limits;
    let mut reduction = None;
    let mut terms = Vec::with_capacity(obstacles.len());
    let mut repulsion = DVec3::ZERO;
    match protocol {
        Protocol::None => {}
        Protocol::Ffp => {
            for o in obstacles {
                let (row, push) = ffp_row(own, o, p);
                if let Some(v) = push {
                    repulsion += v;
                }
                terms.push(row);
            }
        }
        Protocol::Dffp => {
            limits = update_limits(own.limits, own.pos.z, target.z, &p.dffp);
            let own = Ownship { limits, ..*own };
            reduction = z_reduction(own.pos.z, target.z, limits);
            // Summed before the gain, as dffp::repulsion does, so the total is the same to the bit.
            let mut total = DVec3::ZERO;
            for o in obstacles {
                let (row, push) = dffp_row(&own, o, reduction, p, scale);
                if let Some(v) = push {
                    total += v;
                }
                terms.push(row);
            }
            repulsion = total * scale;
        }
        Protocol::Sdffp | Protocol::Orca => {
            let c = control_step(protocol, own, target, obstacles, motion, p);
            limits = c.limits;
            repulsion = c.repulsion;
        }
    }
    let attraction = attraction(own.pos, target, p);
    let sum = attraction + repulsion;
    let command = match protocol {
        // ORCA picks its own velocity; attraction + repulsion is that velocity by construction.
        Protocol::Orca => control_step(protocol, own, target, obstacles, motion, p).command,
        _ => clamp_speed(sum, p.control.max_speed),
    };
    Explanation {
        protocol,
        pos: own.pos.to_array(),
        heading: own.heading,
        target: target.to_array(),
        to_target_m: (target - own.pos).length(),
        beta: beta((target - own.pos).length(), p),
        attraction: attraction.to_array(),
        push_scale: scale,
        obstacles: terms,
        repulsion: repulsion.to_array(),
        sum: sum.to_array(),
        sum_speed: sum.length(),
        clamped: sum.length() > p.control.max_speed,
        command: command.to_array(),
        yaw: yaw_command(command, own.heading),
        limits_before: own.limits,
        limits_after: limits,
        z_reduction: reduction,
        lobe_half_width: (protocol == Protocol::Dffp).then(|| PI / (2.0 * p.dffp.dir_factor)),
    }
}

/// A row's geometry, the same under both laws: where the obstacle is, how far, at what angles;
/// no push yet.
fn row_base(own: &Ownship, o: &Obstacle, gamma: f64) -> ObstacleTerm {
    let d = o.pos - own.pos;
    ObstacleTerm {
        index: o.index,
        pos: o.pos.to_array(),
        heading: o.heading,
        distance: d.length(),
        gamma,
        theta_self: theta(own.heading, d),
        theta_other: theta(o.heading, -d),
        f1: None,
        f2: None,
        f_max: None,
        strength: gamma,
        catch: Catch::None,
        z_factor: None,
        push: [0.0; 3],
    }
}

fn ffp_row(own: &Ownship, o: &Obstacle, p: &Params) -> (ObstacleTerm, Option<DVec3>) {
    let g = gamma((o.pos - own.pos).length(), p.ffp.fr_dist, p.ffp.alpha);
    let push = ffp::term(own, o, p);
    let row = ObstacleTerm {
        catch: if push.is_some() {
            Catch::Omni
        } else {
            Catch::None
        },
        push: push.unwrap_or(DVec3::ZERO).to_array(),
        ..row_base(own, o, g)
    };
    (row, push)
}

fn dffp_row(
    own: &Ownship,
    o: &Obstacle,
    reduction: Option<f64>,
    p: &Params,
    scale: f64,
) -> (ObstacleTerm, Option<DVec3>) {
    let q = &p.dffp;
    let base = row_base(
        own,
        o,
        gamma((o.pos - own.pos).length(), q.fr_dist, q.alpha),
    );
    let (f1, f2) = (
        lobe(base.theta_self, q.dir_factor, q.dir_ratio),
        lobe(base.theta_other, q.dir_factor, q.dir_ratio),
    );
    // dffp::strength's own parts and combination, so the push is dffp::repulsion's to the bit.
    let strength = combine(base.gamma, f1, f2);
    let push = dffp::push(own, reduction, o, strength);
    let row = ObstacleTerm {
        f1: Some(f1),
        f2: Some(f2),
        f_max: Some(f1.max(f2)),
        strength,
        catch: catch_of(f1, f2, q.dir_ratio, strength),
        z_factor: reduction.filter(|_| push.is_some()),
        push: (push.unwrap_or(DVec3::ZERO) * scale).to_array(),
        ..base
    };
    (row, push)
}

/// The offsets of [`law_curves`]' flat record: these scalars, then `N` samples of each curve
/// in the order DFFP_F (D-FFP's F(theta) at theta = pi k / (N - 1), thesis figure 3.3; FFP's is
/// 1 in every direction), FFP_GAMMA and DFFP_GAMMA (at d = TOP k / (N - 1)).
pub mod law_layout {
    crate::layout::layout! {
        /// Numbers before the first curve.
        stride = 8;
        /// Samples per curve.
        N = 0;
        /// D-FFP's lobe half-width pi / (2 dir_factor), rad.
        HALF_WIDTH = 1;
        /// D-FFP's omnidirectional floor dir_ratio.
        FLOOR = 2;
        /// FFP's reach fr_dist + alpha, m.
        REACH_FFP = 3;
        /// D-FFP's reach, m.
        REACH_DFFP = 4;
        /// FFP's fr_dist, m.
        FULL_FFP = 5;
        /// D-FFP's fr_dist, m.
        FULL_DFFP = 6;
        /// The last distance sampled, 1.15 times the larger reach, m.
        TOP = 7;
    }
}

/// The law's curves for `p` as one flat record ([`law_layout`]), `n` samples each, computed by
/// the law's own functions ([`lobe`], [`gamma`]).
pub fn law_curves(p: &Params, n: usize) -> Vec<f64> {
    let n = n.max(2);
    let (f, q) = (&p.ffp, &p.dffp);
    let reach = [f.fr_dist + f.alpha, q.fr_dist + q.alpha];
    let top = reach[0].max(reach[1]) * 1.15;
    let at = |k: usize, span: f64| span * k as f64 / (n - 1) as f64;
    let mut v = vec![
        n as f64,
        PI / (2.0 * q.dir_factor),
        q.dir_ratio,
        reach[0],
        reach[1],
        f.fr_dist,
        q.fr_dist,
        top,
    ];
    v.extend((0..n).map(|k| lobe(at(k, PI), q.dir_factor, q.dir_ratio)));
    v.extend((0..n).map(|k| gamma(at(k, top), f.fr_dist, f.alpha)));
    v.extend((0..n).map(|k| gamma(at(k, top), q.fr_dist, q.alpha)));
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::control_step;

    /// A small deterministic generator, so the random states are the same on every run.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn point(&mut self, span: f64, z0: f64, dz: f64) -> DVec3 {
            DVec3::new(
                (self.next() - 0.5) * span,
                (self.next() - 0.5) * span,
                z0 + self.next() * dz,
            )
        }
    }

    #[test]
    fn the_term_by_term_step_is_control_step_to_the_bit() {
        // None, FFP and D-FFP are summed here row by row, apart from control_step: the two
        // must agree to the bit on random states, parameters and motion (which these laws do
        // not read). SD-FFP and ORCA are not: `explain` gives their control_step's command, so
        // comparing the two would compare a function with itself (see the World test below).
        let mut r = Lcg(11);
        let mut p = Params::default();
        let mut caught = [0usize; 4];
        for k in 0..4000 {
            // Vary the parameters too, so no branch is fitted to the defaults.
            p.dffp.dir_factor = 1.0 + r.next() * 8.0;
            p.dffp.dir_ratio = if k % 7 == 0 { 0.0 } else { r.next() * 0.6 };
            p.control.t_dist = r.next() * 100.0;
            let own = Ownship {
                pos: r.point(240.0, 5.0, 60.0),
                heading: r.next() * 2.0 * PI,
                index: k % 3,
                limits: VirtualLimits {
                    floor: 10.0 + r.next() * 30.0,
                    ceiling: 40.0 + r.next() * 60.0,
                },
            };
            let target = r.point(600.0, 5.0, 60.0);
            let n = (r.next() * 5.0) as usize;
            let obstacles: Vec<Obstacle> = (0..n)
                .map(|j| Obstacle {
                    pos: if j == 4 {
                        own.pos
                    } else {
                        own.pos + r.point(220.0, -30.0, 60.0)
                    },
                    heading: r.next() * 2.0 * PI,
                    index: j + 3,
                })
                .collect();
            let vels: Vec<DVec3> = (0..n).map(|_| r.point(20.0, -2.0, 4.0)).collect();
            let motion = Motion {
                own_vel: r.point(20.0, -2.0, 4.0),
                obstacle_vel: &vels,
                ..Motion::default()
            };
            for protocol in [Protocol::None, Protocol::Ffp, Protocol::Dffp] {
                let c = control_step(protocol, &own, target, &obstacles, &motion, &p);
                let e = explain(protocol, &own, target, &obstacles, &motion, &p);
                assert_eq!(e.command, c.command.to_array(), "{protocol:?} state {k}");
                assert_eq!(e.repulsion, c.repulsion.to_array());
                assert_eq!(e.attraction, c.attraction.to_array());
                assert_eq!(e.yaw.to_bits(), c.yaw.to_bits());
                assert_eq!(e.limits_after, c.limits);
                let rows = if protocol == Protocol::None { 0 } else { n };
                assert_eq!(e.obstacles.len(), rows);
                // Each row's push is the repulsion it adds: the rows sum to it.
                let sum = e
                    .obstacles
                    .iter()
                    .fold(DVec3::ZERO, |s, t| s + DVec3::from_array(t.push));
                assert!((sum - c.repulsion).length() <= 1e-9 * (1.0 + sum.length()));
                for t in &e.obstacles {
                    caught[match t.catch {
                        Catch::Own => 0,
                        Catch::Other => 1,
                        Catch::Floor => 2,
                        _ => 3,
                    }] += 1;
                }
            }
        }
        // Every kind of row came up, so every branch above was compared.
        assert!(caught.iter().all(|&c| c > 20), "{caught:?}");
    }

    #[test]
    fn sdffp_and_orca_explain_the_step_flown_with_real_velocities() {
        // SD-FFP and ORCA read velocities: their explanation, from the beacons the drone held
        // and the velocities it estimated from them (the inspector's input), is the command the
        // world flew, and without those velocities the command would have been another in
        // many of the steps, so the velocity code is what is compared.
        use crate::scenario::builtin;
        use crate::sim::{Status, World};
        let mut noisy = Params::default();
        noisy.comms.loss = 0.2;
        let cases = [
            (builtin("CR90").unwrap(), Params::default()),
            (builtin("HO").unwrap(), Params::default()),
            (builtin("RING8").unwrap(), noisy.clone()),
            (crate::scenario::random::generate(12, 3).unwrap(), noisy),
        ];
        for protocol in [Protocol::Sdffp, Protocol::Orca] {
            let (mut checked, mut moved_by_velocity) = (0, 0);
            for (scenario, params) in &cases {
                let mut w = World::new(scenario, protocol, params, 5).unwrap();
                while !w.done() && w.tick() < 4000 {
                    w.step();
                    for i in 0..w.drones().len() {
                        let d = &w.drones()[i];
                        let fresh = d.last_step.map(|r| r.tick + 1) == Some(w.tick());
                        if d.status != Status::Flying || !fresh {
                            continue;
                        }
                        let flown = d.control;
                        let rec = d.last_step.unwrap();
                        let got = w.inspect(i).unwrap().unwrap();
                        let obstacles: Vec<Obstacle> = got
                            .input
                            .others
                            .iter()
                            .zip(&got.beacons)
                            .map(|(o, b)| Obstacle {
                                pos: DVec3::from_array(o.pos),
                                heading: o.heading,
                                index: b.index,
                            })
                            .collect();
                        let vels: Vec<DVec3> = got
                            .input
                            .others
                            .iter()
                            .map(|o| DVec3::from_array(o.vel.unwrap()))
                            .collect();
                        let sigmas: Vec<f64> = got
                            .input
                            .others
                            .iter()
                            .map(|o| o.pos_sigma_m.unwrap())
                            .collect();
                        let own_vel = DVec3::from_array(got.input.own.vel.unwrap());
                        let motion = Motion {
                            own_vel,
                            obstacle_vel: &vels,
                            obstacle_sigma: &sigmas,
                        };
                        let e =
                            explain(protocol, &rec.own, rec.target, &obstacles, &motion, params);
                        assert_eq!(e.command, flown.command.to_array(), "{protocol:?} {i}");
                        assert_eq!(e.yaw.to_bits(), flown.yaw.to_bits());
                        assert_eq!(e.limits_after, flown.limits);
                        let still = explain(
                            protocol,
                            &rec.own,
                            rec.target,
                            &obstacles,
                            &Motion::default(),
                            params,
                        );
                        if still.command != e.command {
                            moved_by_velocity += 1;
                        }
                        checked += 1;
                    }
                }
            }
            assert!(
                checked > 1000 && moved_by_velocity > checked / 20,
                "{protocol:?}: {checked} steps, {moved_by_velocity} changed by the velocities"
            );
        }
    }

    #[test]
    fn worked_head_on_row() {
        // The README's worked step: obstacle 60 m dead ahead, coming straight back.
        let p = Params::default();
        let own = Ownship {
            pos: DVec3::new(0.0, 0.0, 40.0),
            heading: 0.0,
            index: 0,
            limits: VirtualLimits::default(),
        };
        let o = Obstacle {
            pos: DVec3::new(0.0, 60.0, 40.0),
            heading: PI,
            index: 1,
        };
        let e = explain(
            Protocol::Dffp,
            &own,
            DVec3::new(0.0, 200.0, 40.0),
            &[o],
            &Motion::default(),
            &p,
        );
        let t = &e.obstacles[0];
        assert_eq!((t.distance, t.gamma, t.theta_self), (60.0, 1.0, 0.0));
        assert_eq!((t.f1, t.catch), (Some(1.0), Catch::Own));
        assert!((t.push[1] + 20.0).abs() < 1e-12);
        assert_eq!(e.beta, 1.0);
        // 10 m/s forward and 20 back: 10 m/s backwards, exactly the cap, so not clamped.
        assert!(!e.clamped && (e.sum_speed - 10.0).abs() < 1e-12);
        assert_eq!((e.limits_after.floor, e.limits_after.ceiling), (30.0, 50.0));
        assert!((e.lobe_half_width.unwrap() - PI / 12.0).abs() < 1e-15);
        // FFP: the same obstacle is caught by the omnidirectional field.
        let f = explain(
            Protocol::Ffp,
            &own,
            DVec3::new(0.0, 200.0, 40.0),
            &[o],
            &Motion::default(),
            &p,
        );
        assert_eq!(f.obstacles[0].catch, Catch::Omni);
        assert_eq!(f.obstacles[0].f1, None);
    }

    #[test]
    fn law_curves_by_hand() {
        use law_layout as l;
        let n = 181;
        let v = law_curves(&Params::default(), n);
        assert_eq!(v.len(), l::STRIDE + 3 * n);
        let curve = |k: usize| &v[l::STRIDE + k * n..l::STRIDE + (k + 1) * n];
        let (f, gf, gd) = (curve(0), curve(1), curve(2));
        assert_eq!(
            (v[l::N], v[l::FLOOR], v[l::TOP]),
            (181.0, 0.2, 120.5 * 1.15)
        );
        assert!((v[l::HALF_WIDTH] - PI / 12.0).abs() < 1e-15);
        assert_eq!(
            [
                v[l::REACH_FFP],
                v[l::REACH_DFFP],
                v[l::FULL_FFP],
                v[l::FULL_DFFP]
            ],
            [120.5, 100.0, 40.0, 70.0]
        );
        // One degree a sample: 10 degrees is cos(60 degrees) = 0.5, 14 is under the floor.
        assert_eq!(f[0], 1.0);
        assert!((f[10] - 0.5).abs() < 1e-12);
        assert_eq!((f[14], f[180]), (0.2, 0.2));
        assert_eq!((gf[0], gf[180], gd[180]), (1.0, 0.0, 0.0));
        // 40 m is sample 40 / 138.575 * 180: inside FFP's full-repulsion radius.
        assert_eq!(gf[50], 1.0);
    }
}
