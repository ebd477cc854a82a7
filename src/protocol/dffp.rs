//! D-FFP, the Directional Force Field Protocol (thesis, chapter 4): a weak omnidirectional
//! field with a strong lobe along each drone's heading, plus virtual vertical limits.
//!
//! The lobe is [`lobe`]; the per-obstacle strength is gamma(d) * max(F1, F2) (`strength`).

use super::{escape_direction, gamma, heading_vector, unit_or_else, Obstacle, Ownship};
use crate::params::{DffpParams, Params};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The angle between heading `h` and the vector `d`, in [0, pi]:
/// theta = atan2(|H x D|, H . D), H = (sin h, cos h, 0). Three-dimensional, as the thesis's code.
pub fn theta(h: f64, d: DVec3) -> f64 {
    theta_of(heading_vector(h), d)
}

/// [`theta`] from the heading's unit vector, so that a drone's own is worked out once a step.
fn theta_of(hv: DVec3, d: DVec3) -> f64 {
    libm::atan2(hv.cross(d).length(), hv.dot(d))
}

/// The directional lobe F(theta) = max(L, dir_ratio), with L = cos(dir_factor * theta) inside
/// the lobe (theta < pi / (2 dir_factor)) and 0 outside it.
pub fn lobe(theta: f64, dir_factor: f64, dir_ratio: f64) -> f64 {
    let l = if theta < PI / (2.0 * dir_factor) {
        libm::cos(dir_factor * theta)
    } else {
        0.0
    };
    l.max(dir_ratio)
}

/// F(h, D): the lobe of a drone heading `h` toward a point at offset `d` from it.
pub(crate) fn directional_factor(h: f64, d: DVec3, p: &DffpParams) -> f64 {
    lobe(theta(h, d), p.dir_factor, p.dir_ratio)
}

/// The dimensionless strength of one obstacle: gamma(|D|) * max(F(self.heading, D), F(o.heading, -D)),
/// with D = obstacle - self. Symmetric: each drone sees the other in its own lobe or the other's.
pub(crate) fn strength(
    self_pos: DVec3,
    self_heading: f64,
    o_pos: DVec3,
    o_heading: f64,
    p: &DffpParams,
) -> f64 {
    strength_of(self_pos, heading_vector(self_heading), o_pos, o_heading, p)
}

/// [`strength`] with the drone's own heading as its unit vector.
fn strength_of(
    self_pos: DVec3,
    self_hv: DVec3,
    o_pos: DVec3,
    o_heading: f64,
    p: &DffpParams,
) -> f64 {
    let d = o_pos - self_pos;
    let g = gamma(d.length(), p.fr_dist, p.alpha);
    if g == 0.0 {
        return 0.0;
    }
    let f1 = lobe(theta_of(self_hv, d), p.dir_factor, p.dir_ratio);
    let f2 = directional_factor(o_heading, -d, p);
    combine(g, f1, f2)
}

/// The strength from its parts: gamma * max(F1, F2), exactly 0 where gamma is.
pub(crate) fn combine(gamma: f64, f1: f64, f2: f64) -> f64 {
    if gamma == 0.0 {
        0.0
    } else {
        gamma * f1.max(f2)
    }
}

/// The virtual floor and ceiling, m above ground: D-FFP never pushes a drone through them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct VirtualLimits {
    /// Virtual floor, m.
    pub floor: f64,
    /// Virtual ceiling, m.
    pub ceiling: f64,
}

impl Default for VirtualLimits {
    /// floor_min = 10 m and ceiling_max = 120 m, the thesis's starting values.
    fn default() -> Self {
        let d = DffpParams::default();
        VirtualLimits {
            floor: d.floor_min,
            ceiling: d.ceiling_max,
        }
    }
}

impl VirtualLimits {
    /// The starting limits for a parameter set: (floor_min, ceiling_max).
    pub(crate) fn initial(p: &DffpParams) -> Self {
        VirtualLimits {
            floor: p.floor_min,
            ceiling: p.ceiling_max,
        }
    }
}

/// setUpVirtualLimits() of the thesis (figure 4.3), with current altitude `ca` and target `ta`:
/// below target the floor only rises and the ceiling sits above the target; above target the
/// mirror image; near the target both sit `limit_margin` from it; then clamped to [floor_min, ceiling_max].
pub(crate) fn update_limits(
    prev: VirtualLimits,
    ca: f64,
    ta: f64,
    p: &DffpParams,
) -> VirtualLimits {
    let m = p.limit_margin;
    let (floor, ceiling) = if ca < ta - p.altitude_band {
        (prev.floor.max(ca - m), ta + m)
    } else if ca > ta + p.altitude_band {
        (ta - m, prev.ceiling.min(ca + m))
    } else {
        (ta - m, ta + m)
    };
    VirtualLimits {
        floor: floor.max(p.floor_min),
        ceiling: ceiling.min(p.ceiling_max),
    }
}

/// The factor on one obstacle's vertical push, or `None` when it is left alone:
/// min(|ca - ceiling|, |ca - floor|) / |ca - ta|, applied only when ca != ta and it is below 1.
pub(crate) fn z_reduction(ca: f64, ta: f64, limits: VirtualLimits) -> Option<f64> {
    if ca == ta {
        return None;
    }
    let r = (ca - limits.ceiling).abs().min((ca - limits.floor).abs()) / (ca - ta).abs();
    (r < 1.0).then_some(r)
}

/// The total D-FFP repulsion, m/s: the sum over obstacles of unit(self - o) * strength, each with
/// its z reduced by `z_reduction`, times repulsion_gain * max_speed. `own.limits` must already be
/// this step's limits (`update_limits`).
pub fn repulsion(own: &Ownship, target_z: f64, obstacles: &[Obstacle], p: &Params) -> DVec3 {
    let reduction = z_reduction(own.pos.z, target_z, own.limits);
    let own_hv = heading_vector(own.heading);
    let mut total = DVec3::ZERO;
    for o in obstacles {
        let s = strength_of(own.pos, own_hv, o.pos, o.heading, &p.dffp);
        if let Some(r) = push(own, reduction, o, s) {
            total += r;
        }
    }
    total * super::push_scale(p)
}

/// One obstacle's D-FFP push before the gain (dimensionless, at most 1 long), given its
/// `strength` `s`: unit(self - o) * s, its z multiplied by `reduction` when there is one, or
/// `None` when `s` is zero. [`repulsion`] sums exactly these, in order, then applies the gain;
/// the lab's step inspector (`protocol::explain`) shows them one by one.
pub fn push(own: &Ownship, reduction: Option<f64>, o: &Obstacle, s: f64) -> Option<DVec3> {
    if s == 0.0 {
        return None;
    }
    // The escape direction only when the two coincide (it costs a sine and a cosine).
    let mut r = unit_or_else(own.pos - o.pos, || {
        escape_direction(own.heading, own.index, o.index)
    }) * s;
    if let Some(k) = reduction {
        r.z *= k;
    }
    Some(r)
}

/// One iso-line of a drone's own field, gamma(d) * F(theta) = `level`, in the horizontal plane
/// and in the drone's frame (x right, y forward), as `samples` + 1 points of a closed polar curve.
///
/// gamma falls monotonically beyond fr_dist, so in each direction the curve sits at
/// r = fr_dist + alpha * sqrt(1 - level / F(theta)) where F(theta) > level, and at the drone
/// (r = 0) where the field is weaker than `level` even at full strength. This is the real shape
/// that the thesis's prose calls an ellipse.
pub fn iso_line(level: f64, p: &DffpParams, samples: usize) -> Vec<[f64; 2]> {
    let n = samples.max(8);
    (0..=n)
        .map(|k| {
            // From straight behind round to straight behind, so the lobe sits in the middle.
            let a = -PI + 2.0 * PI * k as f64 / n as f64;
            let f = lobe(a.abs(), p.dir_factor, p.dir_ratio);
            let r = if f > level && level > 0.0 {
                p.fr_dist + p.alpha * (1.0 - level / f).sqrt()
            } else if level <= 0.0 {
                p.fr_dist + p.alpha
            } else {
                0.0
            };
            [r * libm::sin(a), r * libm::cos(a)]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: DffpParams = DffpParams {
        fr_dist: 70.0,
        alpha: 30.0,
        dir_factor: 6.0,
        dir_ratio: 0.2,
        floor_min: 10.0,
        ceiling_max: 120.0,
        limit_margin: 10.0,
        altitude_band: 3.0,
    };

    #[test]
    fn iso_line_is_the_level_set() {
        for level in [0.1, 0.5, 0.9] {
            for [x, y] in iso_line(level, &P, 720) {
                let r = (x * x + y * y).sqrt();
                if r > 0.0 {
                    // An obstacle on the line, seen by a drone heading north, has exactly that strength.
                    let s = gamma(r, P.fr_dist, P.alpha)
                        * directional_factor(0.0, DVec3::new(x, y, 0.0), &P);
                    assert!((s - level).abs() < 1e-9, "level {level}: {s} at ({x}, {y})");
                }
            }
        }
        // 0.1 is under the floor: a closed ring all round (r = 70 + 30 sqrt(0.5) behind).
        let ring = iso_line(0.1, &P, 720);
        assert!(ring
            .iter()
            .all(|p| (p[0] * p[0] + p[1] * p[1]).sqrt() > 90.0));
        // 0.5 is above the floor: only the lobe, reaching furthest straight ahead.
        let lobe_line = iso_line(0.5, &P, 720);
        assert_eq!(lobe_line[0], [0.0, 0.0]);
        let ahead = lobe_line[360];
        assert!(ahead[0].abs() < 1e-9 && (ahead[1] - (70.0 + 30.0 * 0.5f64.sqrt())).abs() < 1e-9);
    }

    #[test]
    fn lobe_by_hand() {
        assert_eq!(lobe(0.0, 6.0, 0.2), 1.0);
        // theta = 5 degrees: cos(30 degrees) = 0.866.
        assert!((lobe(5f64.to_radians(), 6.0, 0.2) - 0.75f64.sqrt()).abs() < 1e-12);
        // theta = 12 degrees: cos(72 degrees) = 0.309.
        assert!((lobe(12f64.to_radians(), 6.0, 0.2) - 0.309_016_994_374_947_4).abs() < 1e-12);
        // theta = 14 degrees: cos(84 degrees) = 0.1045 < floor.
        assert_eq!(lobe(14f64.to_radians(), 6.0, 0.2), 0.2);
        // The lobe edge, 15 degrees, and beyond: the floor.
        assert_eq!(lobe(PI / 12.0, 6.0, 0.2), 0.2);
        assert_eq!(lobe(PI / 2.0, 6.0, 0.2), 0.2);
        assert_eq!(lobe(PI, 6.0, 0.2), 0.2);
        assert_eq!(lobe(PI, 6.0, 0.0), 0.0);
    }

    #[test]
    fn theta_is_compass_and_3d() {
        // Heading north, obstacle due north: 0; due east: pi/2; due south: pi.
        assert_eq!(theta(0.0, DVec3::new(0.0, 10.0, 0.0)), 0.0);
        assert!((theta(0.0, DVec3::new(10.0, 0.0, 0.0)) - PI / 2.0).abs() < 1e-15);
        assert!((theta(0.0, DVec3::new(0.0, -10.0, 0.0)) - PI).abs() < 1e-15);
        // Heading east, obstacle east and 10 m up at 10 m: 45 degrees.
        assert!((theta(PI / 2.0, DVec3::new(10.0, 0.0, 10.0)) - PI / 4.0).abs() < 1e-12);
    }

    #[test]
    fn max_of_both_lobes() {
        // Self heads north with the obstacle 50 m east: F1 = floor. The obstacle heads west,
        // straight at self: F2 = 1. Strength = max = 1 (gamma 1 inside 70 m).
        let s = strength(DVec3::ZERO, 0.0, DVec3::new(50.0, 0.0, 0.0), 1.5 * PI, &P);
        assert!((s - 1.0).abs() < 1e-12);
        // Neither points at the other: the floor.
        let s = strength(DVec3::ZERO, 0.0, DVec3::new(50.0, 0.0, 0.0), 0.0, &P);
        assert!((s - 0.2).abs() < 1e-15);
        // In the lobe at 85 m: gamma 0.75.
        let s = strength(DVec3::ZERO, 0.0, DVec3::new(0.0, 85.0, 0.0), PI, &P);
        assert!((s - 0.75).abs() < 1e-12);
        assert_eq!(
            strength(DVec3::ZERO, 0.0, DVec3::new(0.0, 100.0, 0.0), PI, &P),
            0.0
        );
    }

    #[test]
    fn virtual_limits_each_branch() {
        let start = VirtualLimits::initial(&P);
        // Below target (25 < 40 - 3): floor max(10, 15) = 15, ceiling 50.
        assert_eq!(
            update_limits(start, 25.0, 40.0, &P),
            VirtualLimits {
                floor: 15.0,
                ceiling: 50.0
            }
        );
        // Below target, the floor never drops: previous floor 30 stays above 25 - 10.
        let prev = VirtualLimits {
            floor: 30.0,
            ceiling: 120.0,
        };
        assert_eq!(update_limits(prev, 25.0, 40.0, &P).floor, 30.0);
        // Above target (60 > 43): floor 30, ceiling min(120, 70) = 70.
        assert_eq!(
            update_limits(start, 60.0, 40.0, &P),
            VirtualLimits {
                floor: 30.0,
                ceiling: 70.0
            }
        );
        let prev = VirtualLimits {
            floor: 10.0,
            ceiling: 65.0,
        };
        assert_eq!(update_limits(prev, 60.0, 40.0, &P).ceiling, 65.0);
        // Near target: 30 and 50.
        assert_eq!(
            update_limits(start, 41.0, 40.0, &P),
            VirtualLimits {
                floor: 30.0,
                ceiling: 50.0
            }
        );
        // Clamps: target 15 gives floor max(10, 5) = 10; target 115 gives ceiling 120.
        assert_eq!(update_limits(start, 15.0, 15.0, &P).floor, 10.0);
        assert_eq!(update_limits(start, 115.0, 115.0, &P).ceiling, 120.0);
    }

    #[test]
    fn z_reduction_by_hand() {
        let lim = VirtualLimits {
            floor: 30.0,
            ceiling: 50.0,
        };
        assert_eq!(z_reduction(40.0, 40.0, lim), None);
        // 8 m above a 40 m target at 48 m: min(2, 18) / 8 = 0.25.
        assert_eq!(z_reduction(48.0, 40.0, lim), Some(0.25));
        // 1 m off target: min(9, 11) / 1 = 9, not applied.
        assert_eq!(z_reduction(41.0, 40.0, lim), None);
    }

    #[test]
    fn z_reduction_applies_per_obstacle() {
        let p = Params::default();
        let own = Ownship {
            pos: DVec3::new(0.0, 0.0, 48.0),
            heading: 0.0,
            index: 0,
            limits: VirtualLimits {
                floor: 30.0,
                ceiling: 50.0,
            },
        };
        // Obstacle 30 m straight below: unit (0,0,1), strength gamma 1 * max(F) where
        // theta = pi/2 for both (vertical offset): the floor 0.2. z reduced by 0.25:
        // 0.2 * 0.25 * 20 = 1 m/s up.
        let o = Obstacle {
            pos: DVec3::new(0.0, 0.0, 18.0),
            heading: 0.0,
            index: 1,
        };
        let r = repulsion(&own, 40.0, &[o], &p);
        assert!((r.z - 1.0).abs() < 1e-12, "{r}");
        assert!(r.x.abs() < 1e-12 && r.y.abs() < 1e-12);
    }

    #[test]
    fn head_on_lobe_stops_drone() {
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
        let r = repulsion(&own, 40.0, &[o], &p);
        assert!((r - DVec3::new(0.0, -20.0, 0.0)).length() < 1e-12, "{r}");
    }

    #[test]
    fn coincident_drones_no_nan() {
        let p = Params::default();
        let own = Ownship {
            pos: DVec3::splat(40.0),
            heading: 1.0,
            index: 3,
            limits: VirtualLimits::default(),
        };
        let o = Obstacle {
            pos: DVec3::splat(40.0),
            heading: 2.0,
            index: 1,
        };
        let r = repulsion(&own, 40.0, &[o], &p);
        assert!(r.is_finite());
        assert!((r.length() - 20.0).abs() < 1e-12);
    }
}
