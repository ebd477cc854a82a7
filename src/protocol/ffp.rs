//! FFP, the omnidirectional Force Field Protocol (Wubben et al. 2023): every obstacle inside
//! fr_dist + alpha pushes horizontally away, with strength gamma(d) whatever its direction.

use super::{escape_direction, gamma, unit_or_else, Obstacle, Ownship};
use crate::params::Params;
use glam::DVec3;

/// The total FFP repulsion, m/s: for each obstacle at 3-D distance d,
/// unit((self - obstacle) with z = 0) * gamma(d) * repulsion_gain * max_speed. Never vertical.
pub fn repulsion(own: &Ownship, obstacles: &[Obstacle], p: &Params) -> DVec3 {
    let mut total = DVec3::ZERO;
    for o in obstacles {
        if let Some(push) = term(own, o, p) {
            total += push;
        }
    }
    total
}

/// One obstacle's FFP push, m/s: unit((self - o) with z = 0) * gamma(d) * repulsion_gain *
/// max_speed, or `None` beyond the field (gamma = 0). [`repulsion`] sums exactly these, in order,
/// and the lab's step inspector (`protocol::explain`) shows them one by one.
pub fn term(own: &Ownship, o: &Obstacle, p: &Params) -> Option<DVec3> {
    let scale = super::push_scale(p);
    let away = own.pos - o.pos;
    let g = gamma(away.length(), p.ffp.fr_dist, p.ffp.alpha);
    if g == 0.0 {
        return None;
    }
    let flat = DVec3::new(away.x, away.y, 0.0);
    let dir = unit_or_else(flat, || escape_direction(own.heading, own.index, o.index));
    Some(dir * (g * scale))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::protocol::VirtualLimits;

    fn own(pos: DVec3) -> Ownship {
        Ownship {
            pos,
            heading: 0.0,
            index: 0,
            limits: VirtualLimits::default(),
        }
    }

    fn obs(pos: DVec3) -> Obstacle {
        Obstacle {
            pos,
            heading: 0.0,
            index: 1,
        }
    }

    #[test]
    fn full_push_inside_fr_dist() {
        let p = Params::default();
        let r = repulsion(
            &own(DVec3::new(0.0, 0.0, 40.0)),
            &[obs(DVec3::new(0.0, 30.0, 40.0))],
            &p,
        );
        assert_eq!(r, DVec3::new(0.0, -20.0, 0.0));
    }

    #[test]
    fn falloff_and_cutoff() {
        let p = Params::default();
        // d = 80.25 m: gamma 0.75, 15 m/s.
        let r = repulsion(&own(DVec3::ZERO), &[obs(DVec3::new(80.25, 0.0, 0.0))], &p);
        assert!((r.x + 15.0).abs() < 1e-12 && r.y == 0.0);
        let r = repulsion(&own(DVec3::ZERO), &[obs(DVec3::new(121.0, 0.0, 0.0))], &p);
        assert_eq!(r, DVec3::ZERO);
    }

    #[test]
    fn never_pushes_in_z() {
        let p = Params::default();
        // Obstacle 20 m below and 10 m south: push is horizontal only, full strength.
        let r = repulsion(
            &own(DVec3::new(0.0, 0.0, 40.0)),
            &[obs(DVec3::new(0.0, -10.0, 20.0))],
            &p,
        );
        assert_eq!(r, DVec3::new(0.0, 20.0, 0.0));
        // Straight below: sideways escape, still no z.
        let r = repulsion(
            &own(DVec3::new(0.0, 0.0, 40.0)),
            &[obs(DVec3::new(0.0, 0.0, 20.0))],
            &p,
        );
        assert_eq!(r.z, 0.0);
        assert!((r.length() - 20.0).abs() < 1e-12);
    }

    #[test]
    fn coincident_drones_no_nan() {
        let p = Params::default();
        let r = repulsion(&own(DVec3::splat(5.0)), &[obs(DVec3::splat(5.0))], &p);
        assert!(r.is_finite());
        assert!((r.length() - 20.0).abs() < 1e-12);
    }
}
