//! Beacons: each drone broadcasts its (noisy) position, heading and state every beacon period;
//! receivers keep the last one that reached them from each sender and forget it after the timeout.
//!
//! Nothing is stored per receiver: each sender keeps the beacons of the last `timeout + latency`,
//! and what a receiver has heard is worked out on demand, a lost packet being a keyed random draw
//! of (sender, receiver, beacon number). That keeps 1000 drones at O(N) memory.
//!
//! The realistic channel (off by default, the thesis's setting): a GNSS error per sender that
//! wanders slowly (a Gauss-Markov process, one state per sender), a range beyond which nothing is
//! received, and losses in bursts (a Gilbert-Elliott chain per link, drawn back from the beacon
//! asked about, so that it too needs no state per receiver: see `Losses`).
//!
//! Coordinates may travel at a resolution (`Channel::set_resolution`): ArduSim's messages
//! carry whole metres, which its model in the world asks for.

use crate::params::Params;
pub use crate::protocol::sequencing::Intent;
use crate::rng::{gaussian, gaussian_pair, uniform, Purpose, Streams};
use glam::DVec3;
use std::collections::VecDeque;

/// One broadcast.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Beacon {
    /// The sender's running beacon number.
    pub seq: u64,
    /// Physics step it was sent at.
    pub sent_tick: u64,
    /// Beaconed position, m (true position plus noise).
    pub pos: DVec3,
    /// Beaconed heading, rad.
    pub heading: f64,
    /// The sender has landed: it is no longer an obstacle.
    pub landed: bool,
    /// Where the sender is flying to and whether it has finished (what a sequencing rule
    /// reads, see [`Intent`]).
    pub intent: Intent,
    /// The error it carried, m: the white noise plus the sender's GNSS error (before any
    /// truncation to the resolution).
    pub error: DVec3,
    /// The sender's true position when it sent it, m: the channel's range is measured from it.
    pub truth: DVec3,
}

/// What a drone says of itself in a beacon, besides its position.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Said {
    /// Compass heading, rad.
    pub heading: f64,
    /// It has landed: no longer an obstacle.
    pub landed: bool,
    /// Its plan.
    pub intent: Intent,
}

/// How beacons are lost on a link (sender to receiver), at mean loss `loss`.
///
/// In bursts, a Gilbert-Elliott chain over the sender's beacon numbers: lost in its bad state,
/// which it leaves with probability r = 1 / burst and enters with q = loss r / (1 - loss), so
/// that the stationary loss is `loss` and a burst lasts `burst` beacons on average. The chain
/// is drawn as a coupling: at each beacon, with probability |rho| (rho = 1 - q - r) the state
/// is the last one's (rho > 0: a bursty link) or its opposite (rho < 0: bursts shorter than
/// independent losses give), and otherwise it is drawn afresh. So the state of one beacon is
/// found by walking back to the last fresh draw (1 / (1 - |rho|) beacons on average, and the
/// first beacon is drawn from the stationary loss): keyed draws, no state per link.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Losses {
    /// Each beacon lost with probability `loss`, independently.
    Independent,
    /// A Gilbert-Elliott chain.
    Bursty {
        /// |rho|: the chance a beacon's state follows the last one's.
        follow: f64,
        /// Whether following means taking the opposite state (rho < 0).
        flip: bool,
        /// The chance a fresh draw is bad.
        fresh: f64,
    },
}

impl Losses {
    /// The chain for mean loss `loss` and mean burst `burst` beacons (0: independent), as
    /// `Params::validate` admits them.
    fn new(loss: f64, burst: f64) -> Losses {
        if burst <= 0.0 || loss <= 0.0 || loss >= 1.0 {
            return Losses::Independent;
        }
        let r = (1.0 / burst).min(1.0);
        let q = (loss * r / (1.0 - loss)).min(1.0);
        let rho = 1.0 - q - r;
        Losses::Bursty {
            follow: rho.abs(),
            flip: rho < 0.0,
            // Following or not, the chain's chance of a bad state after a good one is q and
            // after a bad one 1 - r; these solve for the fresh draw's.
            fresh: if rho >= 0.0 {
                q / (q + r)
            } else {
                (1.0 - r) / (1.0 + rho)
            },
        }
    }
}

/// The shared radio channel.
#[derive(Debug, Clone)]
pub struct Channel {
    histories: Vec<VecDeque<Beacon>>,
    /// Each sender's newest beacon, side by side: without latency it is the newest delivered,
    /// read here without touching the sender's history (one cache line, not two).
    last: Vec<Option<Beacon>>,
    next_seq: Vec<u64>,
    noise: Streams,
    loss_streams: Streams,
    gnss_streams: Streams,
    loss: f64,
    losses: Losses,
    sigma: f64,
    gnss_sigma: f64,
    gnss_tau_s: f64,
    /// Each sender's GNSS error at its last beacon, and the tick it was sent at (`None` before
    /// its first, or while the error is off).
    gnss: Vec<Option<(u64, DVec3)>>,
    /// Beyond this no beacon is received, m (0: unlimited).
    range_m: f64,
    dt: f64,
    latency_ticks: u64,
    timeout_ticks: u64,
    /// Beaconed coordinates travel as multiples of this, m (0: as computed).
    resolution_m: f64,
    /// Beacons are kept this much past their timeout, so that what a drone heard at its last
    /// control step can be rebuilt (one control period), and a receiver's position when an old
    /// beacon was sent can be looked up (one beacon period). Changes no result: a timed-out
    /// beacon is never heard.
    replay_ticks: u64,
    beacon_ticks: u64,
}

/// `pos` truncated to multiples of `q` m (toward minus infinity, as ArduSim's `getInt`
/// truncates its positive UTM coordinates), or as it is when `q` is 0.
fn truncated(pos: DVec3, q: f64) -> DVec3 {
    if q > 0.0 {
        (pos / q).floor() * q
    } else {
        pos
    }
}

impl Channel {
    /// A silent channel for `n` drones.
    pub fn new(n: usize, p: &Params, seed: u64) -> Self {
        let mut c = Channel {
            histories: vec![VecDeque::new(); n],
            last: vec![None; n],
            next_seq: vec![0; n],
            noise: Streams::new(seed, Purpose::Noise),
            loss_streams: Streams::new(seed, Purpose::Loss),
            gnss_streams: Streams::new(seed, Purpose::Gnss),
            loss: 0.0,
            losses: Losses::Independent,
            sigma: 0.0,
            gnss_sigma: 0.0,
            gnss_tau_s: 1.0,
            gnss: vec![None; n],
            range_m: 0.0,
            dt: p.drone.physics_dt_s,
            latency_ticks: 0,
            timeout_ticks: 0,
            resolution_m: 0.0,
            replay_ticks: 0,
            beacon_ticks: 1,
        };
        c.set_params(p);
        c
    }

    /// Beaconed coordinates travel as multiples of `q` m from now on, truncated toward minus
    /// infinity (0: as computed, noise included).
    pub(crate) fn set_resolution(&mut self, q: f64) {
        self.resolution_m = q;
    }

    /// Takes new loss, noise, GNSS error, range, latency and timeout settings (the resolution
    /// stays); beacons already sent stay as they are, and each sender's GNSS error goes on from
    /// where it is.
    pub fn set_params(&mut self, p: &Params) {
        let c = &p.comms;
        self.loss = c.loss;
        self.losses = Losses::new(c.loss, c.loss_burst);
        self.sigma = c.noise_sigma_m;
        self.gnss_sigma = c.gnss_sigma_m;
        self.gnss_tau_s = c.gnss_tau_s;
        self.range_m = c.range_m;
        self.dt = p.drone.physics_dt_s;
        self.latency_ticks = p.latency_ticks();
        self.timeout_ticks = (c.timeout_s / p.drone.physics_dt_s).round() as u64;
        self.replay_ticks = p.control_ticks();
        self.beacon_ticks = p.beacon_ticks();
    }

    /// Whether receivers can hear differently (some packets lost, by chance or by range; when
    /// not, the newest delivered beacon is always heard).
    pub fn lossy(&self) -> bool {
        self.loss > 0.0 || self.range_m > 0.0
    }

    /// Broadcasts `sender`'s state at `tick`: its known position `pos` plus the white noise and
    /// its GNSS error (then truncated to the resolution), sent from its true position `truth`;
    /// returns the beaconed position (`None` for a sender that does not exist).
    pub(crate) fn send(
        &mut self,
        sender: usize,
        tick: u64,
        pos: DVec3,
        truth: DVec3,
        said: Said,
    ) -> Option<DVec3> {
        let next = self.next_seq.get_mut(sender)?;
        let seq = *next;
        *next += 1;
        let mut error = self.noise_of(sender, seq);
        if self.gnss_sigma > 0.0 {
            error += self.next_gnss(sender, seq, tick);
        } else if let Some(g) = self.gnss.get_mut(sender) {
            *g = None;
        }
        let pos = if self.sigma > 0.0 || self.gnss_sigma > 0.0 {
            pos + error
        } else {
            pos
        };
        let pos = truncated(pos, self.resolution_m);
        let h = self.histories.get_mut(sender)?;
        let b = Beacon {
            seq,
            sent_tick: tick,
            pos,
            heading: said.heading,
            landed: said.landed,
            intent: said.intent,
            error,
            truth,
        };
        h.push_back(b);
        if let Some(last) = self.last.get_mut(sender) {
            *last = Some(b);
        }
        // Kept one control period past the timeout, for the step inspector's rebuild, and a
        // beacon period more, for the range's look-up of a receiver's position.
        let keep = self
            .timeout_ticks
            .saturating_add(self.replay_ticks)
            .saturating_add(self.beacon_ticks);
        drop_used(h, tick, self.latency_ticks, keep);
        Some(pos)
    }

    /// The noise added to beacon `seq` of `sender`, m: a keyed draw, so that it does not depend
    /// on what else was drawn.
    fn noise_of(&self, sender: usize, seq: u64) -> DVec3 {
        if self.sigma <= 0.0 {
            return DVec3::ZERO;
        }
        let mut rng = self.noise.at(sender as u64, seq);
        let (a, b) = gaussian_pair(&mut rng);
        let c = gaussian(&mut rng);
        DVec3::new(a, b, c) * self.sigma
    }

    /// `sender`'s GNSS error at its beacon `seq` sent at `tick`, m, the process moved on from
    /// its last beacon: the exact discretisation of a first-order Gauss-Markov process over the
    /// time between them, e' = phi e + sigma sqrt(1 - phi^2) n with phi = exp(-dt / tau), so it
    /// keeps its stationary sigma whatever the beacon period; the first is drawn stationary.
    fn next_gnss(&mut self, sender: usize, seq: u64, tick: u64) -> DVec3 {
        let mut rng = self.gnss_streams.at(sender as u64, seq);
        let (a, b) = gaussian_pair(&mut rng);
        let n = DVec3::new(a, b, gaussian(&mut rng));
        let Some(slot) = self.gnss.get_mut(sender) else {
            return DVec3::ZERO;
        };
        let sigma = self.gnss_sigma;
        let e = match *slot {
            Some((then, e)) => {
                let dt = tick.saturating_sub(then) as f64 * self.dt;
                let phi = libm::exp(-dt / self.gnss_tau_s);
                e * phi + n * (sigma * (1.0 - phi * phi).sqrt())
            }
            None => n * sigma,
        };
        *slot = Some((tick, e));
        e
    }

    /// How far back, in physics steps, what a receiver heard can still be rebuilt exactly
    /// ([`Channel::heard`] at an earlier tick): one control period.
    pub(crate) fn replay_ticks(&self) -> u64 {
        self.replay_ticks
    }

    /// The beacons `sender` has sent that some receiver may still use, oldest first.
    fn history(&self, sender: usize) -> &VecDeque<Beacon> {
        static NONE: VecDeque<Beacon> = VecDeque::new();
        self.histories.get(sender).unwrap_or(&NONE)
    }

    fn usable(&self, b: &Beacon, tick: u64) -> Option<bool> {
        usable(b, tick, self.latency_ticks, self.timeout_ticks)
    }
}

/// Drops what no receiver can use any more: the oldest beacons of a history that have arrived
/// and timed out at `tick`, keeping at least the newest. At every send, so that a look-up at an
/// earlier tick (the velocity estimates' "a window ago") finds what it always found.
fn drop_used(h: &mut VecDeque<Beacon>, tick: u64, latency_ticks: u64, timeout_ticks: u64) {
    while let Some(front) = h.front() {
        let arrival = front.sent_tick + latency_ticks;
        if h.len() > 1 && arrival <= tick && tick - arrival > timeout_ticks {
            h.pop_front();
        } else {
            break;
        }
    }
}

/// Whether beacon `b` is usable at `tick`: `Some(true)` if it has arrived and is not timed out,
/// `Some(false)` if still on its way, `None` if timed out (and so is every older one).
fn usable(b: &Beacon, tick: u64, latency_ticks: u64, timeout_ticks: u64) -> Option<bool> {
    let arrival = b.sent_tick + latency_ticks;
    if arrival > tick {
        Some(false)
    } else if tick - arrival > timeout_ticks {
        None
    } else {
        Some(true)
    }
}

impl Channel {
    /// The newest beacon of `sender` that has arrived anywhere by `tick` and is not timed out;
    /// what every receiver hears when nothing is lost.
    pub(crate) fn newest_delivered(&self, sender: usize, tick: u64) -> Option<&Beacon> {
        if self.latency_ticks == 0 {
            // Every beacon arrives at once: the newest sent, unless it (and so all) timed out;
            // only a look-up at an earlier tick than it was sent needs the history.
            let b = self.last.get(sender)?.as_ref()?;
            match self.usable(b, tick) {
                Some(true) => return Some(b),
                None => return None,
                Some(false) => {}
            }
        }
        for b in self.history(sender).iter().rev() {
            match self.usable(b, tick) {
                Some(true) => return Some(b),
                Some(false) => continue,
                None => return None,
            }
        }
        None
    }

    /// The beacons of `sender` sent but not yet arrived at `tick` (with latency), newest first.
    pub(crate) fn in_flight(&self, sender: usize, tick: u64) -> impl Iterator<Item = &Beacon> {
        self.history(sender)
            .iter()
            .rev()
            .take_while(move |b| self.usable(b, tick) == Some(false))
    }

    /// How far any beacon `receiver` might be holding from `sender` lies from the newest delivered
    /// one, m: 0 without loss. Lets a spatial index on the newest beacons stay exact.
    pub fn spread(&self, sender: usize, tick: u64) -> f64 {
        if !self.lossy() {
            return 0.0;
        }
        let Some(reference) = self.newest_delivered(sender, tick) else {
            return 0.0;
        };
        let mut spread: f64 = 0.0;
        for b in self.history(sender).iter().rev() {
            match self.usable(b, tick) {
                Some(true) => spread = spread.max((b.pos - reference.pos).length()),
                Some(false) => continue,
                None => break,
            }
        }
        spread
    }

    /// Whether beacon `b` of `sender` reaches `receiver`: within range, and not lost.
    fn reaches(&self, receiver: usize, sender: usize, b: &Beacon) -> bool {
        if self.range_m > 0.0 && !self.within_range(receiver, b) {
            return false;
        }
        if self.loss <= 0.0 {
            return true;
        }
        let stream = ((sender as u64) << 32) | receiver as u64;
        match self.losses {
            Losses::Independent => uniform(&mut self.loss_streams.at(stream, b.seq)) >= self.loss,
            Losses::Bursty {
                follow,
                flip,
                fresh,
            } => {
                // Back to the last fresh draw (see `Losses`), flipping on the way if so.
                let (mut seq, mut flipped) = (b.seq, false);
                if follow >= 1.0 {
                    // Never drawn afresh (bursts of one at a loss of one half): it alternates.
                    (seq, flipped) = (0, flip && b.seq % 2 == 1);
                }
                loop {
                    let mut rng = self.loss_streams.at(stream, seq);
                    if seq == 0 || uniform(&mut rng) >= follow {
                        let bad = if seq == 0 { self.loss } else { fresh };
                        return (uniform(&mut rng) < bad) == flipped;
                    }
                    flipped ^= flip;
                    seq -= 1;
                }
            }
        }
    }

    /// Whether `receiver` was within range of beacon `b` when it was sent: from the sender's true
    /// position then to the receiver's at its own last beacon before (a beacon period at most
    /// earlier; its oldest kept one when there is none that old). A receiver that has sent
    /// nothing yet, and so whose position the channel does not know, hears everything.
    fn within_range(&self, receiver: usize, b: &Beacon) -> bool {
        let h = self.history(receiver);
        let at = h.partition_point(|r| r.sent_tick <= b.sent_tick);
        let own = at.checked_sub(1).and_then(|k| h.get(k)).or(h.front());
        own.is_none_or(|r| r.truth.distance(b.truth) <= self.range_m)
    }

    /// The beacon of `sender` that `receiver` holds at `tick`: the newest that arrived, was not
    /// lost on the way to this receiver, and is younger than the timeout.
    pub fn heard(&self, receiver: usize, sender: usize, tick: u64) -> Option<Beacon> {
        if !self.lossy() {
            return self.newest_delivered(sender, tick).copied();
        }
        let history = self.histories.get(sender)?;
        for b in history.iter().rev() {
            match usable(b, tick, self.latency_ticks, self.timeout_ticks) {
                Some(true) => {
                    if self.reaches(receiver, sender, b) {
                        return Some(*b);
                    }
                }
                Some(false) => continue,
                None => return None,
            }
        }
        None
    }

    /// Fills `out` with the beacons of `sender` that `receiver` holds at `tick` numbered above
    /// `after` (every one it holds when `None`), oldest first: what a tracker has not yet taken.
    pub(crate) fn received(
        &self,
        receiver: usize,
        sender: usize,
        tick: u64,
        after: Option<u64>,
        out: &mut Vec<Beacon>,
    ) {
        out.clear();
        for b in self.history(sender).iter().rev() {
            if after.is_some_and(|a| b.seq <= a) {
                break;
            }
            match self.usable(b, tick) {
                Some(true) => {
                    if !self.lossy() || self.reaches(receiver, sender, b) {
                        out.push(*b);
                    }
                }
                Some(false) => continue,
                None => break,
            }
        }
        out.reverse();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quiet() -> Params {
        let mut p = Params::default();
        p.comms.noise_sigma_m = 0.0;
        p
    }

    #[test]
    fn newest_heard_and_timeout() {
        let p = quiet();
        let mut c = Channel::new(2, &p, 1);
        c.send(0, 0, DVec3::X, DVec3::X, Said::default());
        c.send(0, 10, DVec3::Y, DVec3::Y, Said::default());
        assert_eq!(c.heard(1, 0, 10).unwrap().pos, DVec3::Y);
        // 5 s = 250 steps after arrival it is still held; one step later it is forgotten.
        assert!(c.heard(1, 0, 260).is_some());
        assert!(c.heard(1, 0, 261).is_none());
        assert!(c.heard(0, 1, 10).is_none());
    }

    #[test]
    fn coordinates_travel_at_the_resolution() {
        let mut c = Channel::new(2, &quiet(), 1);
        assert_eq!(
            c.send(
                0,
                0,
                DVec3::new(3.7, -0.2, 40.9),
                DVec3::new(3.7, -0.2, 40.9),
                Said::default()
            ),
            Some(DVec3::new(3.7, -0.2, 40.9))
        );
        c.set_resolution(1.0);
        assert_eq!(
            c.send(
                0,
                1,
                DVec3::new(3.7, -0.2, 40.9),
                DVec3::new(3.7, -0.2, 40.9),
                Said::default()
            ),
            Some(DVec3::new(3.0, -1.0, 40.0))
        );
        assert_eq!(c.heard(1, 0, 1).unwrap().pos, DVec3::new(3.0, -1.0, 40.0));
        // New loss or noise settings keep it.
        c.set_params(&quiet());
        assert_eq!(
            c.send(
                0,
                2,
                DVec3::new(0.5, 0.5, 0.5),
                DVec3::new(0.5, 0.5, 0.5),
                Said::default()
            ),
            Some(DVec3::ZERO)
        );
    }

    #[test]
    fn latency_delays() {
        let mut p = quiet();
        p.comms.latency_s = 0.1;
        let mut c = Channel::new(2, &p, 1);
        c.send(0, 0, DVec3::X, DVec3::X, Said::default());
        assert!(c.heard(1, 0, 4).is_none());
        assert_eq!(c.heard(1, 0, 5).unwrap().pos, DVec3::X);
    }

    #[test]
    fn loss_rate_and_determinism() {
        let mut p = quiet();
        p.comms.loss = 0.3;
        let mut c = Channel::new(2, &p, 9);
        let mut fresh = 0;
        for k in 0..4000u64 {
            c.send(
                0,
                k * 10,
                DVec3::splat(k as f64),
                DVec3::splat(k as f64),
                Said::default(),
            );
            if c.heard(1, 0, k * 10).map(|b| b.seq) == Some(k) {
                fresh += 1;
            }
        }
        let rate = 1.0 - fresh as f64 / 4000.0;
        assert!((rate - 0.3).abs() < 0.03, "{rate}");
        let again = c.clone().heard(1, 0, 39990);
        assert_eq!(c.heard(1, 0, 39990), again);
        p.comms.loss = 1.0;
        c.set_params(&p);
        assert!(c.heard(1, 0, 39990).is_none());
    }

    #[test]
    fn noise_has_sigma() {
        let p = Params::default();
        let mut c = Channel::new(1, &p, 3);
        let mut sq = 0.0;
        for k in 0..3000u64 {
            c.send(0, k, DVec3::ZERO, DVec3::ZERO, Said::default());
            sq += c.newest_delivered(0, k).unwrap().pos.x.powi(2);
        }
        let sigma = (sq / 3000.0).sqrt();
        assert!((sigma - 0.5).abs() < 0.03, "{sigma}");
    }

    #[test]
    fn the_newest_beacon_side_by_side_is_the_history_s() {
        // Look-ups at this tick and at earlier ones (the velocity estimates look a window back),
        // with latency and timeout changing mid-run: the side-by-side newest beacon gives what
        // a scan of the history gives.
        let mut p = quiet();
        let mut c = Channel::new(3, &p, 4);
        let mut s = 99u64;
        let mut next = |m: u64| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 33) % m
        };
        let mut sent = 0;
        for tick in 0..20_000u64 {
            for sender in 0..3 {
                if next(4) == 0 {
                    c.send(
                        sender,
                        tick,
                        DVec3::splat(tick as f64),
                        DVec3::splat(tick as f64),
                        Said::default(),
                    );
                    sent += 1;
                }
                for back in [0, 1, 37, 260] {
                    let t = tick.saturating_sub(back);
                    let (lat, out) = (c.latency_ticks, c.timeout_ticks);
                    let scan =
                        c.history(sender)
                            .iter()
                            .rev()
                            .find_map(|b| match usable(b, t, lat, out) {
                                Some(true) => Some(Some(*b)),
                                Some(false) => None,
                                None => Some(None),
                            });
                    assert_eq!(c.newest_delivered(sender, t).copied(), scan.flatten());
                    assert_eq!(c.heard(0, sender, t), scan.flatten());
                }
            }
            if next(500) == 0 {
                p.comms.latency_s = [0.0, 0.0, 0.1, 1.0][next(4) as usize];
                p.comms.timeout_s = [0.5, 2.0, 5.0, 9.0][next(4) as usize];
                c.set_params(&p);
            }
        }
        assert!(sent > 10_000);
    }

    /// Whether each of `n` beacons of sender 0, sent every 10 steps, reached each receiver
    /// 1..receivers (asked as each was sent): per receiver, true for a loss.
    fn losses(p: &Params, seed: u64, receivers: usize, n: u64) -> Vec<Vec<bool>> {
        let mut c = Channel::new(receivers + 1, p, seed);
        let mut lost = vec![Vec::new(); receivers];
        for k in 0..n {
            c.send(0, k * 10, DVec3::ZERO, DVec3::ZERO, Said::default());
            for (r, l) in lost.iter_mut().enumerate() {
                l.push(c.heard(r + 1, 0, k * 10).map(|b| b.seq) != Some(k));
            }
        }
        lost
    }

    /// Mean loss and mean burst length (runs of consecutive losses) of loss patterns.
    fn loss_figures(lost: &[Vec<bool>]) -> (f64, f64) {
        let (mut lossed, mut total, mut bursts) = (0usize, 0usize, 0usize);
        for l in lost {
            total += l.len();
            lossed += l.iter().filter(|&&x| x).count();
            bursts += l
                .iter()
                .enumerate()
                .filter(|&(k, &x)| x && (k == 0 || !l[k - 1]))
                .count();
        }
        (lossed as f64 / total as f64, lossed as f64 / bursts as f64)
    }

    #[test]
    fn bursts_have_the_mean_loss_and_length_asked() {
        // Bursty, anti-bursty (a burst of 1 at 30 %: every loss followed by a reception) and
        // the shortest burst a 60 % loss allows (1.5), each over 4 links of 15 000 beacons.
        for (loss, burst) in [(0.2, 3.0), (0.5, 8.0), (0.3, 1.0), (0.6, 1.5), (0.9, 12.0)] {
            let mut p = quiet();
            p.comms.loss = loss;
            p.comms.loss_burst = burst;
            p.validate().unwrap();
            let lost = losses(&p, 11, 4, 15_000);
            let (rate, mean_burst) = loss_figures(&lost);
            assert!(
                (rate - loss).abs() < 0.02,
                "loss {loss}, burst {burst}: {rate}"
            );
            assert!(
                (mean_burst - burst).abs() < 0.08 * burst,
                "loss {loss}, burst {burst}: bursts of {mean_burst}"
            );
            // Each link its own chain: two receivers do not lose the same beacons.
            let both = lost[0]
                .iter()
                .zip(&lost[1])
                .filter(|(a, b)| **a && **b)
                .count();
            let expect = loss * loss * lost[0].len() as f64;
            assert!(
                (both as f64 - expect).abs() < 0.1 * expect + 50.0,
                "{both} vs {expect}"
            );
        }
        // Independent losses (burst 0) last 1 / (1 - loss) on average, as before.
        let mut p = quiet();
        p.comms.loss = 0.5;
        let (rate, mean_burst) = loss_figures(&losses(&p, 11, 4, 15_000));
        assert!(
            (rate - 0.5).abs() < 0.02 && (mean_burst - 2.0).abs() < 0.1,
            "{mean_burst}"
        );
    }

    #[test]
    fn a_burst_too_short_for_its_loss_is_refused() {
        let mut p = quiet();
        p.comms.loss = 0.75;
        p.comms.loss_burst = 2.0;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("comms.loss_burst") && e.contains('3'), "{e}");
        p.comms.loss_burst = 0.5;
        assert!(p.validate().is_err());
        p.comms.loss_burst = 3.0;
        p.validate().unwrap();
    }

    #[test]
    fn gnss_error_has_its_sigma_and_correlation_time() {
        // sigma 1.5 m, tau 2 s = 10 beacon periods: 3 senders x 3 axes x 20 000 beacons, some
        // 9 000 correlation times, so the sample's sigma is within a few per cent and its
        // autocorrelation at tau within a few hundredths of exp(-1).
        let mut p = quiet();
        p.comms.gnss_sigma_m = 1.5;
        p.comms.gnss_tau_s = 2.0;
        let mut c = Channel::new(3, &p, 4);
        let n = 20_000usize;
        let mut series: Vec<Vec<f64>> = (0..9).map(|_| Vec::with_capacity(n)).collect();
        for k in 0..n as u64 {
            for s in 0..3 {
                let sent = c
                    .send(s, k * 10, DVec3::ZERO, DVec3::ZERO, Said::default())
                    .unwrap();
                for (axis, x) in sent.to_array().into_iter().enumerate() {
                    series[s * 3 + axis].push(x);
                }
            }
        }
        let (mut sq, mut lag, mut count, mut lag_count) = (0.0, 0.0, 0.0, 0.0);
        for x in &series {
            sq += x.iter().map(|v| v * v).sum::<f64>();
            count += x.len() as f64;
            lag += x.windows(11).map(|w| w[0] * w[10]).sum::<f64>();
            lag_count += (x.len() - 10) as f64;
        }
        let var = sq / count;
        let sigma = var.sqrt();
        let rho = lag / lag_count / var;
        assert!((sigma - 1.5).abs() < 0.06, "{sigma}");
        assert!((rho - libm::exp(-1.0)).abs() < 0.04, "{rho}");
        // The whole beacon's error is it, recorded with the beacon.
        let b = c.heard(1, 0, (n as u64 - 1) * 10).unwrap();
        assert_eq!(b.error, b.pos);
        // The same seed gives the same errors; another seed others.
        let mut again = Channel::new(3, &p, 4);
        let mut other = Channel::new(3, &p, 5);
        let first = again
            .send(0, 0, DVec3::ZERO, DVec3::ZERO, Said::default())
            .unwrap();
        assert_eq!(first, DVec3::new(series[0][0], series[1][0], series[2][0]));
        assert_ne!(
            other.send(0, 0, DVec3::ZERO, DVec3::ZERO, Said::default()),
            Some(first)
        );
    }

    #[test]
    fn nothing_is_heard_beyond_the_range() {
        let mut p = quiet();
        p.comms.range_m = 100.0;
        let mut c = Channel::new(3, &p, 1);
        // Receiver 1 at the origin, 2 at 150 m; the sender at 60 m from 1, 90 m from 2.
        c.send(1, 0, DVec3::ZERO, DVec3::ZERO, Said::default());
        c.send(
            2,
            0,
            DVec3::new(150.0, 0.0, 0.0),
            DVec3::new(150.0, 0.0, 0.0),
            Said::default(),
        );
        let at = DVec3::new(60.0, 0.0, 0.0);
        c.send(0, 1, at, at, Said::default());
        assert!(c.heard(1, 0, 1).is_some());
        assert!(c.heard(2, 0, 1).is_some());
        // It moves to -50 m: 50 m from 1, 200 m from 2, whose last beacon it no longer hears
        // (2 still holds the earlier one until the timeout).
        let at = DVec3::new(-50.0, 0.0, 0.0);
        c.send(0, 11, at, at, Said::default());
        assert_eq!(c.heard(1, 0, 11).map(|b| b.seq), Some(1));
        assert_eq!(c.heard(2, 0, 11).map(|b| b.seq), Some(0));
        // The range is the true positions': a beacon that claims to be near does not carry.
        let (truth, claimed) = (DVec3::new(400.0, 0.0, 0.0), DVec3::new(10.0, 0.0, 0.0));
        c.send(0, 21, claimed, truth, Said::default());
        assert_eq!(c.heard(1, 0, 21).map(|b| b.seq), Some(1));
    }
}
