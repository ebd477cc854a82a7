//! Which beacons a deciding drone has to look at: a grid over the newest beacon of every sender,
//! so that a drone gathers only the senders near enough to push it instead of all N.
//!
//! Without packet loss every receiver hears each sender's newest delivered beacon, so the grid
//! need not follow every beacon: each beacon sent since the grid was built (and each one in
//! flight then) widens the queries by its distance from where its sender is indexed, and the
//! grid is rebuilt once that slack passes [`REBUILD_SLACK_M`]. Queries stay exact supersets.
//! With loss receivers differ, and the grid is rebuilt at every step.

use crate::comms::Channel;
use crate::protocol::Obstacle;
use crate::spatial::Grid;
use glam::DVec3;

/// How far a beacon may lie from where its sender is indexed before the grid is rebuilt, m:
/// about a second of flight at 10 m/s; queries widen by up to this much meanwhile.
pub(crate) const REBUILD_SLACK_M: f64 = 10.0;

/// The horizontal distance from `p` to (x, y), m, a millimetre long so that round-off never
/// makes the slack short.
fn horizontal(p: DVec3, x: f64, y: f64) -> f64 {
    ((p.x - x).powi(2) + (p.y - y).powi(2)).sqrt() + 1e-3
}

/// The spatial index over the newest delivered beacons.
#[derive(Debug, Clone, Default)]
pub(crate) struct BeaconIndex {
    grid: Grid,
    /// How far a beacon some receiver holds may lie from the indexed one, m.
    slack: f64,
    points: Vec<(u32, f64, f64)>,
    /// Where each sender's beacon is indexed (None: it had none delivered then).
    indexed: Vec<Option<(f64, f64)>>,
    /// The cell size of the last build, m (0 before the first, or after [`Self::invalidate`]).
    cell: f64,
    /// A sender not in the grid has sent (or had a beacon in flight): rebuild before the next query.
    unindexed: bool,
    near: Vec<u32>,
}

impl BeaconIndex {
    /// Notes that `sender` has just beaconed `pos`.
    pub(crate) fn sent(&mut self, sender: usize, pos: DVec3) {
        match self.indexed.get(sender) {
            Some(Some((x, y))) => self.slack = self.slack.max(horizontal(pos, *x, *y)),
            _ => self.unindexed = true,
        }
    }

    /// Forgets the grid (the channel's latency or timeout changed): rebuilt at the next update.
    pub(crate) fn invalidate(&mut self) {
        self.cell = 0.0;
    }

    /// Brings the index up to date for the `n` senders at `tick`, in cells of about `cell`
    /// metres (the protocol's cut-off, so that a query spans a few cells), rebuilding it when
    /// the module says.
    pub(crate) fn update(&mut self, channel: &Channel, n: usize, tick: u64, cell: f64) {
        if channel.lossy()
            || cell != self.cell
            || n != self.indexed.len()
            || self.unindexed
            || self.slack > REBUILD_SLACK_M
        {
            self.rebuild(channel, n, tick, cell);
        }
    }

    /// Indexes the newest delivered beacon of each of the `n` senders at `tick`; the slack
    /// starts at how far any beacon a receiver may hold (with loss) or may yet hear (in flight)
    /// lies from the indexed one.
    fn rebuild(&mut self, channel: &Channel, n: usize, tick: u64, cell: f64) {
        self.points.clear();
        self.indexed.clear();
        self.unindexed = false;
        let mut slack: f64 = 0.0;
        for j in 0..n {
            let at = channel
                .newest_delivered(j, tick)
                .map(|b| (b.pos.x, b.pos.y));
            for b in channel.in_flight(j, tick) {
                match at {
                    Some((x, y)) => slack = slack.max(horizontal(b.pos, x, y)),
                    None => self.unindexed = true,
                }
            }
            if let Some((x, y)) = at {
                self.points.push((j as u32, x, y));
                slack = slack.max(channel.spread(j, tick));
            }
            self.indexed.push(at);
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
