//! The field map: the repulsion a test drone would feel at every point of a horizontal grid,
//! from the obstacles it hears, worked out by the protocol's own control step
//! (`protocol::control_step`) at each cell, so that the picture is the law the drones fly and
//! not a copy of it.
//!
//! Each cell holds |repulsion| in m/s, the length of the velocity the protocol adds to the
//! pull toward the waypoint (after `repulsion_gain * max_speed`, before the clamp to
//! `max_speed`): a drone alone in a D-FFP lobe or an FFP disc feels `repulsion_gain *
//! max_speed` (20 m/s with the defaults), and several obstacles add up.
//!
//! FFP and D-FFP are maps of position and heading only. SD-FFP's braking core and conflict
//! terms read velocities, so it has no such map: its panes show the D-FFP field under them
//! ([`Protocol::field`]). ORCA and no avoidance have none.

use super::{control_step, Motion, Obstacle, Ownship, Protocol, VirtualLimits};
use crate::error::{finite, positive, Error, Result};
use crate::params::Params;
use glam::DVec3;

/// The most cells one map may have: 1024 x 1024, a screen at full resolution. A page at a
/// quarter of its resolution needs a few tens of thousands; the cap keeps a bad request from
/// asking the core for gigabytes.
pub const MAX_FIELD_CELLS: usize = 1 << 20;

/// Cells per side of the tiles the obstacles are sorted into: each tile keeps the obstacles
/// that can reach some cell of it, so that a cell looks only at those. 8 keeps a tile's extra
/// reach (its half diagonal) small against a field 100 m across at a quarter of the screen's
/// resolution, while a tile's list is made for 64 cells.
const TILE: usize = 8;

/// A horizontal grid of test points: cell (i, j), i along x (east) and j along y (north),
/// has its centre at (x0 + (i + 1/2) cell, y0 + (j + 1/2) cell, z); cell k = j nx + i.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldGrid {
    /// The grid's west edge, m.
    pub x0: f64,
    /// Its south edge, m.
    pub y0: f64,
    /// A cell's side, m.
    pub cell: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
    /// The test drone's altitude, m.
    pub z: f64,
}

impl FieldGrid {
    /// A grid, checked: a finite corner and altitude, a positive cell, a finite far corner, at
    /// least one cell and at most [`MAX_FIELD_CELLS`].
    pub fn new(x0: f64, y0: f64, cell: f64, nx: usize, ny: usize, z: f64) -> Result<FieldGrid> {
        finite("x0", x0)?;
        finite("y0", y0)?;
        finite("z", z)?;
        positive("cell", cell)?;
        let far = (x0 + cell * nx as f64, y0 + cell * ny as f64);
        if !(far.0.is_finite() && far.1.is_finite()) {
            return Err(Error::field(
                "cell",
                format!("{nx} x {ny} cells of {cell} m reach past any finite coordinate"),
            ));
        }
        if nx == 0 || ny == 0 {
            return Err(Error::field(
                "nx",
                format!("the grid needs at least one cell (got {nx} x {ny})"),
            ));
        }
        if nx.saturating_mul(ny) > MAX_FIELD_CELLS {
            return Err(Error::field(
                "nx",
                format!("{nx} x {ny} cells is more than {MAX_FIELD_CELLS}"),
            ));
        }
        Ok(FieldGrid {
            x0,
            y0,
            cell,
            nx,
            ny,
            z,
        })
    }

    /// Cells in the grid.
    pub fn len(&self) -> usize {
        self.nx.saturating_mul(self.ny)
    }

    /// Whether it has no cells (never, once made by [`FieldGrid::new`]).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The centre of cell (i, j), m.
    pub fn centre(&self, i: usize, j: usize) -> DVec3 {
        DVec3::new(
            self.x0 + (i as f64 + 0.5) * self.cell,
            self.y0 + (j as f64 + 0.5) * self.cell,
            self.z,
        )
    }
}

/// The test drone, the same at every cell but for its position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TestDrone {
    /// Compass heading, rad: D-FFP's own lobe looks along it.
    pub heading: f64,
    /// Its order in the scenario (which way it escapes from an obstacle at its very point).
    pub index: usize,
    /// D-FFP's virtual limits before the step.
    pub limits: VirtualLimits,
    /// The altitude of the waypoint it flies to, m: D-FFP damps the vertical push of a drone
    /// away from it (`dffp::z_reduction`).
    pub target_z: f64,
}

/// The law a pane's map is worked out with: FFP's for FFP, D-FFP's for D-FFP and SD-FFP, or an
/// error naming the protocol for those that fly no field.
pub fn field_law(protocol: Protocol) -> Result<Protocol> {
    protocol.field().ok_or_else(|| {
        Error::field(
            "protocol",
            format!("{} flies no potential field to map", protocol.name()),
        )
    })
}

/// The repulsion the test drone would feel at `pos` from `obstacles`, m/s: the control step of
/// `law` (FFP or D-FFP) from there, as a drone flying it computes it.
pub fn repulsion_at(
    law: Protocol,
    test: &TestDrone,
    pos: DVec3,
    obstacles: &[Obstacle],
    p: &Params,
) -> DVec3 {
    let own = Ownship {
        pos,
        heading: test.heading,
        index: test.index,
        limits: test.limits,
    };
    // Neither field reads the waypoint's horizontal place; the attraction the step also returns
    // (straight up or down here) is not read.
    let target = DVec3::new(pos.x, pos.y, test.target_z);
    control_step(law, &own, target, obstacles, &Motion::default(), p).repulsion
}

/// Fills `out` with |repulsion|, m/s, at every cell of `grid` (cell k = j nx + i), for the test
/// drone among `obstacles` under `law`'s field (see [`field_law`]).
///
/// Each cell sums the obstacles in the order given, as a control step does; those that cannot
/// reach a tile of cells (beyond `fr_dist + alpha` of all of it) are left out of that tile's
/// list, which changes no bit: they push exactly nothing.
pub fn fill(
    law: Protocol,
    test: &TestDrone,
    obstacles: &[Obstacle],
    grid: &FieldGrid,
    p: &Params,
    out: &mut Vec<f32>,
) {
    out.clear();
    // A grid made by hand rather than by `FieldGrid::new` is held to the same cap.
    out.resize(grid.len().min(MAX_FIELD_CELLS), 0.0);
    // A metre more than the field's end: an obstacle left out is beyond it from every cell.
    let reach = law.cutoff(p) + 1.0;
    let half = grid.cell * TILE as f64 / 2.0;
    let slack = reach + half * std::f64::consts::SQRT_2;
    let mut near: Vec<Obstacle> = Vec::new();
    for tj in (0..grid.ny).step_by(TILE) {
        for ti in (0..grid.nx).step_by(TILE) {
            let cx = grid.x0 + ti as f64 * grid.cell + half;
            let cy = grid.y0 + tj as f64 * grid.cell + half;
            near.clear();
            near.extend(
                obstacles
                    .iter()
                    .filter(|o| libm::hypot(o.pos.x - cx, o.pos.y - cy) <= slack),
            );
            for j in tj..(tj + TILE).min(grid.ny) {
                for i in ti..(ti + TILE).min(grid.nx) {
                    if let Some(v) = out.get_mut(j * grid.nx + i) {
                        *v = if near.is_empty() {
                            0.0
                        } else {
                            repulsion_at(law, test, grid.centre(i, j), &near, p).length() as f32
                        };
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn test_drone(heading: f64) -> TestDrone {
        TestDrone {
            heading,
            index: 9,
            limits: VirtualLimits::default(),
            target_z: 40.0,
        }
    }

    #[test]
    fn on_the_cores_iso_lines_the_map_has_their_level() {
        // One obstacle heading 30 degrees; the test drone at each point of the obstacle's iso-line
        // heads straight away from it, so that its own lobe sees the obstacle behind it (the
        // floor) and the map is gamma(d) * F(theta) of the obstacle's lobe, times the gain.
        let p = Params::default();
        let full = p.control.repulsion_gain * p.control.max_speed;
        let h = 30f64.to_radians();
        let o = Obstacle {
            pos: DVec3::new(500.0, -200.0, 40.0),
            heading: h,
            index: 0,
        };
        let (right, ahead) = (
            DVec3::new(libm::cos(h), -libm::sin(h), 0.0),
            DVec3::new(libm::sin(h), libm::cos(h), 0.0),
        );
        let mut checked = 0;
        for level in [0.9, 0.6, 0.3, 0.1] {
            for [x, y] in crate::protocol::dffp::iso_line(level, &p.dffp, 720) {
                if libm::hypot(x, y) < 1.0 {
                    continue;
                }
                let at = o.pos + right * x + ahead * y;
                let away = at - o.pos;
                let test = TestDrone {
                    heading: libm::atan2(away.x, away.y),
                    ..test_drone(0.0)
                };
                let grid = FieldGrid::new(at.x - 0.5, at.y - 0.5, 1.0, 1, 1, 40.0).unwrap();
                let mut out = Vec::new();
                fill(Protocol::Dffp, &test, &[o], &grid, &p, &mut out);
                let v = f64::from(out[0]);
                assert!(
                    (v - level * full).abs() < 1e-4,
                    "level {level} at ({x}, {y}): {v} m/s"
                );
                checked += 1;
            }
        }
        assert!(checked > 700, "{checked}");
    }

    #[test]
    fn bad_grids_name_the_field() {
        let msg = |r: Result<FieldGrid>| r.unwrap_err().message().to_string();
        assert!(msg(FieldGrid::new(f64::NAN, 0.0, 1.0, 4, 4, 40.0)).starts_with("x0:"));
        assert!(msg(FieldGrid::new(0.0, f64::NEG_INFINITY, 1.0, 4, 4, 40.0)).starts_with("y0:"));
        assert!(msg(FieldGrid::new(0.0, 0.0, 0.0, 4, 4, 40.0)).starts_with("cell:"));
        assert!(msg(FieldGrid::new(0.0, 0.0, 1e308, 4, 4, 40.0)).starts_with("cell:"));
        assert!(msg(FieldGrid::new(0.0, 0.0, 1.0, 0, 4, 40.0)).starts_with("nx:"));
        assert!(msg(FieldGrid::new(0.0, 0.0, 1.0, 2048, 1024, 40.0)).starts_with("nx:"));
        assert!(msg(FieldGrid::new(0.0, 0.0, 1.0, 4, 4, f64::INFINITY)).starts_with("z:"));
        assert_eq!(
            FieldGrid::new(0.0, 0.0, 1.0, 1024, 1024, 40.0)
                .unwrap()
                .len(),
            1 << 20
        );
        let e = field_law(Protocol::Orca).unwrap_err();
        assert_eq!(
            e.message(),
            "protocol: orca flies no potential field to map"
        );
        assert_eq!(field_law(Protocol::Sdffp).unwrap(), Protocol::Dffp);
    }

    #[test]
    fn tiles_leave_out_only_what_pushes_nothing() {
        // Obstacles spread over 1.2 km, a grid over all of it: each cell must equal the sum over
        // every obstacle, bit for bit, whichever tile it falls in.
        let p = Params::default();
        let obstacles: Vec<Obstacle> = (0..12)
            .map(|k| Obstacle {
                pos: DVec3::new(
                    100.0 * k as f64,
                    37.0 * (k % 5) as f64,
                    40.0 + (k % 3) as f64,
                ),
                heading: 0.5 * k as f64,
                index: k,
            })
            .collect();
        let grid = FieldGrid::new(-150.0, -150.0, 7.0, 190, 50, 40.0).unwrap();
        for law in [Protocol::Ffp, Protocol::Dffp] {
            let mut out = Vec::new();
            fill(law, &test_drone(1.0), &obstacles, &grid, &p, &mut out);
            let mut strong = 0;
            for j in 0..grid.ny {
                for i in 0..grid.nx {
                    let all =
                        repulsion_at(law, &test_drone(1.0), grid.centre(i, j), &obstacles, &p);
                    let v = out[j * grid.nx + i];
                    assert_eq!(
                        v.to_bits(),
                        (all.length() as f32).to_bits(),
                        "{law} ({i}, {j})"
                    );
                    strong += usize::from(v >= 3.9);
                }
            }
            // Not an empty map: a good part of it at D-FFP's floor (4 m/s) or more.
            assert!(strong > 1000, "{law}: {strong}");
        }
    }
}
