//! Which beacons a deciding drone has to look at: a grid over the newest beacon of every sender,
//! so that a drone gathers only the senders near enough to push it instead of all N.
//!
//! Without packet loss every receiver hears each sender's newest delivered beacon, so the grid
//! need not follow every beacon: it is rebuilt once some sender's newest beacon lies more than
//! [`REBUILD_SLACK_M`] from where it was indexed, and queries widen by that slack meanwhile,
//! which keeps them exact. With loss it is rebuilt at every step, as receivers differ.

use crate::comms::Channel;
use crate::protocol::Obstacle;
use crate::spatial::Grid;
use glam::DVec3;

/// How far a sender's newest beacon may drift from where it is indexed before the grid is
/// rebuilt, m: about a second of flight at 10 m/s; queries widen by up to this much meanwhile.
pub(crate) const REBUILD_SLACK_M: f64 = 10.0;

/// The spatial index over the newest delivered beacons.
#[derive(Debug, Clone, Default)]
pub(crate) struct BeaconIndex {
    grid: Grid,
    /// How far a beacon some receiver holds may lie from the indexed one, m.
    slack: f64,
    points: Vec<(u32, f64, f64)>,
    /// Where each sender's beacon is indexed (None: it had none delivered then).
    indexed: Vec<Option<(f64, f64)>>,
    /// The cell size of the last build, m (0 before the first).
    cell: f64,
    near: Vec<u32>,
}

impl BeaconIndex {
    /// Brings the index up to date with the newest delivered beacon of each of the `n` senders
    /// at `tick`, in cells of about `cell` metres (the protocol's cut-off, so that a query spans
    /// a few cells): rebuilt as the module says, else only the slack grows.
    pub(crate) fn update(&mut self, channel: &Channel, n: usize, tick: u64, cell: f64) {
        if channel.lossy() || cell != self.cell || n != self.indexed.len() {
            return self.rebuild(channel, n, tick, cell);
        }
        let mut slack2: f64 = 0.0;
        for (j, at) in self.indexed.iter().enumerate() {
            match (channel.newest_delivered(j, tick), at) {
                (Some(b), Some((x, y))) => {
                    let (dx, dy) = (b.pos.x - x, b.pos.y - y);
                    slack2 = slack2.max(dx * dx + dy * dy);
                }
                // A sender heard for the first time is not in the grid yet.
                (Some(_), None) => return self.rebuild(channel, n, tick, cell),
                // Nobody hears it now: a stale cell entry finds nothing.
                (None, _) => {}
            }
        }
        self.slack = slack2.sqrt();
        if self.slack > REBUILD_SLACK_M {
            self.rebuild(channel, n, tick, cell);
        }
    }

    /// Indexes the newest delivered beacon of each of the `n` senders at `tick`.
    fn rebuild(&mut self, channel: &Channel, n: usize, tick: u64, cell: f64) {
        self.points.clear();
        self.indexed.clear();
        let mut slack: f64 = 0.0;
        for j in 0..n {
            let b = channel.newest_delivered(j, tick);
            if let Some(b) = b {
                self.points.push((j as u32, b.pos.x, b.pos.y));
                slack = slack.max(channel.spread(j, tick));
            }
            self.indexed.push(b.map(|b| (b.pos.x, b.pos.y)));
        }
        self.slack = slack;
        self.cell = cell;
        self.grid.build(&self.points, cell);
    }

    /// Fills `out` with the airborne obstacles drone `i` at `pos` has heard of within `reach` m,
    /// in sender order, so that the repulsion sum does not depend on how the grid was searched.
    pub(crate) fn gather(
        &mut self,
        i: usize,
        pos: DVec3,
        reach: f64,
        channel: &Channel,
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
                if !b.landed {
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
