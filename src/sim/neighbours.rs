//! Which beacons a deciding drone has to look at: a grid over the newest beacon of every sender,
//! rebuilt once per physics step in which some drone decides, so that a drone gathers only the
//! senders near enough to push it instead of all N.

use crate::comms::Channel;
use crate::protocol::Obstacle;
use crate::spatial::Grid;
use glam::DVec3;

/// The spatial index over the newest delivered beacons.
#[derive(Debug, Clone, Default)]
pub(crate) struct BeaconIndex {
    grid: Grid,
    /// How far a beacon some receiver holds may lie from the indexed one, m (0 without loss).
    slack: f64,
    points: Vec<(u32, f64, f64)>,
    near: Vec<u32>,
}

impl BeaconIndex {
    /// Indexes the newest delivered beacon of each of the `n` senders at `tick`, in cells of
    /// about `cell` metres (the protocol's cut-off, so that a query spans a few cells).
    pub(crate) fn rebuild(&mut self, channel: &Channel, n: usize, tick: u64, cell: f64) {
        self.points.clear();
        let mut slack: f64 = 0.0;
        for j in 0..n {
            if let Some(b) = channel.newest_delivered(j, tick) {
                self.points.push((j as u32, b.pos.x, b.pos.y));
                slack = slack.max(channel.spread(j, tick));
            }
        }
        self.slack = slack;
        self.grid.build(&self.points, cell);
    }

    /// Fills `out` with the airborne obstacles drone `i` at `pos` has heard of within `reach` m,
    /// in sender order, so that the repulsion sum does not depend on how the grid was searched.
    pub(crate) fn gather(
        &mut self,
        i: usize,
        pos: DVec3,
        reach: f64,
        channel: &mut Channel,
        tick: u64,
        out: &mut Vec<Obstacle>,
    ) {
        out.clear();
        self.near.clear();
        self.grid
            .query(pos.x, pos.y, reach + self.slack, &mut self.near);
        self.near.sort_unstable();
        for &j in &self.near {
            let j = j as usize;
            if j == i {
                continue;
            }
            if let Some(b) = channel.heard(i, j, tick) {
                // Within the protocol's reach in 3-D: beyond it an obstacle pushes nothing, and
                // a set that does not depend on the grid's cells is one the inspector can
                // rebuild exactly (sim/inspect.rs uses the same test).
                if !b.landed && b.pos.distance(pos) <= reach {
                    out.push(Obstacle {
                        pos: b.pos,
                        heading: b.heading,
                        index: j,
                    });
                }
            }
        }
    }
}
