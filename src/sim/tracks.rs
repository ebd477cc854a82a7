//! What a drone can tell of the others' motion from their beacons alone (the beacons carry no
//! velocity, as ArduSim's carry none), for the protocols that read motion (SD-FFP, ORCA).
//!
//! - The tracker ([`Track`], the default): one Kalman filter per neighbour, fed every beacon the
//!   drone received from it, at the time the beacon was sent, and predicted to each control
//!   step, so that a late beacon counts for its age and a lost one leaves the track coasting
//!   with its covariance growing. Its position and velocity replace the raw beacon's, and its
//!   position uncertainty widens the distances the protocols keep ([`Tracks::follow`]).
//! - Without it (`tracker.enabled` false): the velocity is the difference of the beacon held now
//!   and the one held a window ago over the time between them ([`estimate`]). With the default
//!   0.5 m noise and a 1 s window that is off by about 0.7 m/s per axis; lost beacons only
//!   stretch the span, and a neighbour heard once is taken as hovering.
//!
//! The filter is a constant-velocity model on each axis with a third state, the sender's GNSS
//! error: a Gauss-Markov process of the channel's sigma and correlation time, which the beacon
//! adds to the position with the white noise. The receiver is taken to know the senders'
//! error model (as ADS-B and Remote ID messages carry a position's accuracy). Without that state
//! the filter would average the slowly wandering error as if it were white, and its covariance
//! would claim a precision the beacons do not have. The three axes have the same noise and the
//! same beacons, so they share one covariance (3 x 3).

use crate::comms::{Beacon, Channel};
use crate::params::Params;
use crate::protocol::{Obstacle, Protocol};
use glam::{DMat3, DVec3};

/// The velocity window of `protocol` in physics steps (SD-FFP's or ORCA's `velocity_window_s`).
pub(crate) fn window_ticks(protocol: Protocol, p: &Params) -> u64 {
    let window = match protocol {
        Protocol::Orca => p.orca.velocity_window_s,
        _ => p.sdffp.velocity_window_s,
    };
    (window / p.drone.physics_dt_s).round() as u64
}

/// Fills `out` with one velocity per obstacle (m/s, zero when drone `i` has not held two
/// different beacons of it `window_ticks` apart), in the obstacles' order.
pub(crate) fn estimate(
    i: usize,
    obstacles: &[Obstacle],
    channel: &Channel,
    tick: u64,
    window_ticks: u64,
    dt: f64,
    out: &mut Vec<DVec3>,
) {
    out.clear();
    for o in obstacles {
        let now = channel.heard(i, o.index, tick);
        let then = channel.heard(i, o.index, tick.saturating_sub(window_ticks));
        let v = match (now, then) {
            (Some(a), Some(b)) if b.seq < a.seq && a.sent_tick > b.sent_tick => {
                (a.pos - b.pos) / ((a.sent_tick - b.sent_tick) as f64 * dt)
            }
            _ => DVec3::ZERO,
        };
        out.push(v);
    }
}

/// The smallest white measurement variance the filter assumes, m² (1 cm): a channel without
/// noise still leaves the gain below 1, so the covariance never collapses to exactly 0.
const MIN_VARIANCE_M2: f64 = 1e-4;

/// What the filter assumes of the neighbours and their beacons, from the parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Model {
    /// White acceleration density, m²/s³ (`tracker.accel_m_s2` squared, per second).
    accel_density: f64,
    /// Variance of a beacon's white error on one axis, m²: the noise and the truncation to
    /// the resolution (uniform over it: q²/12).
    white: f64,
    /// The GNSS error's stationary variance, m², and correlation time, s.
    gnss: f64,
    gnss_tau_s: f64,
    /// Variance of a new track's velocity, (m/s)²: anything up to the top speed.
    first_vel: f64,
    /// Physics step, s.
    dt: f64,
}

impl Model {
    /// The model of `p`, beacons travelling at `resolution_m` (0: exact).
    pub(crate) fn of(p: &Params, resolution_m: f64) -> Model {
        let c = &p.comms;
        Model {
            accel_density: p.tracker.accel_m_s2 * p.tracker.accel_m_s2,
            white: (c.noise_sigma_m * c.noise_sigma_m).max(MIN_VARIANCE_M2)
                + resolution_m * resolution_m / 12.0,
            gnss: c.gnss_sigma_m * c.gnss_sigma_m,
            gnss_tau_s: c.gnss_tau_s,
            first_vel: p.control.max_speed * p.control.max_speed,
            dt: p.drone.physics_dt_s,
        }
    }
}

/// What a track says of its neighbour at one time: m, m/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Estimate {
    /// Position.
    pub(crate) pos: DVec3,
    /// Velocity.
    pub(crate) vel: DVec3,
    /// Standard deviation of the position on each axis.
    pub(crate) pos_sigma: f64,
    /// Standard deviation of the velocity on each axis.
    pub(crate) vel_sigma: f64,
}

/// One neighbour's track: (position, velocity, GNSS error) on each axis, and their covariance
/// on one axis in that order, as of the send time of the last beacon taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Track {
    pos: DVec3,
    vel: DVec3,
    gnss: DVec3,
    cov: DMat3,
    /// The send tick and number of the last beacon taken.
    tick: u64,
    seq: u64,
}

impl Track {
    /// A track from its first beacon: the position is the beacon's less an unknown GNSS error
    /// and white error; the velocity is unknown (zero, with the top speed as its sigma).
    pub(crate) fn start(b: &Beacon, m: &Model) -> Track {
        let (w, g) = (m.white, m.gnss);
        Track {
            pos: b.pos,
            vel: DVec3::ZERO,
            gnss: DVec3::ZERO,
            // pos = beacon - gnss - white: var w + g, and covariance -g with the GNSS error.
            cov: DMat3::from_cols(
                DVec3::new(w + g, 0.0, -g),
                DVec3::new(0.0, m.first_vel, 0.0),
                DVec3::new(-g, 0.0, g),
            ),
            tick: b.sent_tick,
            seq: b.seq,
        }
    }

    /// The number of the last beacon taken.
    pub(crate) fn seq(&self) -> u64 {
        self.seq
    }

    /// The track moved on to `tick` (never back): the position by the velocity, the GNSS error
    /// decaying toward 0, and the covariance grown by the white acceleration and the GNSS
    /// error's innovation (the exact discretisation of both).
    pub(crate) fn predicted(&self, tick: u64, m: &Model) -> Track {
        let dt = tick.saturating_sub(self.tick) as f64 * m.dt;
        if dt <= 0.0 {
            return *self;
        }
        let phi = if m.gnss > 0.0 {
            libm::exp(-dt / m.gnss_tau_s)
        } else {
            0.0
        };
        let f = DMat3::from_cols(
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(dt, 1.0, 0.0),
            DVec3::new(0.0, 0.0, phi),
        );
        let q = m.accel_density;
        let (dt2, dt3) = (dt * dt, dt * dt * dt);
        let noise = DMat3::from_cols(
            DVec3::new(q * dt3 / 3.0, q * dt2 / 2.0, 0.0),
            DVec3::new(q * dt2 / 2.0, q * dt, 0.0),
            DVec3::new(0.0, 0.0, m.gnss * (1.0 - phi * phi)),
        );
        Track {
            pos: self.pos + self.vel * dt,
            vel: self.vel,
            gnss: self.gnss * phi,
            cov: f * self.cov * f.transpose() + noise,
            tick,
            seq: self.seq,
        }
    }

    /// Takes beacon `b` (a later one than the last taken; an earlier one is ignored): the track
    /// is predicted to the time `b` was sent and corrected by it, the beacon being position
    /// plus GNSS error plus white error. Joseph's form keeps the covariance symmetric and
    /// positive semi-definite whatever the round-off.
    pub(crate) fn take(&mut self, b: &Beacon, m: &Model) {
        if b.seq <= self.seq || b.sent_tick < self.tick {
            return;
        }
        let mut t = self.predicted(b.sent_tick, m);
        let h = DVec3::new(1.0, 0.0, 1.0);
        let ph = t.cov * h;
        let s = h.dot(ph) + m.white;
        let k = ph / s;
        let innovation = b.pos - (t.pos + t.gnss);
        t.pos += innovation * k.x;
        t.vel += innovation * k.y;
        t.gnss += innovation * k.z;
        let a = DMat3::IDENTITY - outer(k, h);
        t.cov = a * t.cov * a.transpose() + outer(k, k) * m.white;
        t.seq = b.seq;
        *self = t;
    }

    /// What the track says at `tick`.
    pub(crate) fn estimate(&self, tick: u64, m: &Model) -> Estimate {
        let t = self.predicted(tick, m);
        Estimate {
            pos: t.pos,
            vel: t.vel,
            pos_sigma: t.cov.x_axis.x.max(0.0).sqrt(),
            vel_sigma: t.cov.y_axis.y.max(0.0).sqrt(),
        }
    }
}

/// The outer product `a bᵀ`.
fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

/// One track of a receiver: the sender, its track and what it said at the last control step.
type Held = (usize, Track, Estimate);

/// Every drone's tracks of the neighbours it looked at in its last control step.
#[derive(Debug, Clone, Default)]
pub(crate) struct Tracks {
    /// Per receiver, its tracks in sender order.
    of: Vec<Vec<Held>>,
    /// Reused by every update, so that stepping allocates nothing.
    next: Vec<Held>,
    beacons: Vec<Beacon>,
}

impl Tracks {
    /// No tracks yet, for `n` drones.
    pub(crate) fn new(n: usize) -> Tracks {
        Tracks {
            of: vec![Vec::new(); n],
            ..Tracks::default()
        }
    }

    /// Brings drone `i`'s tracks to `tick` for `obstacles` (the neighbours it heard, in sender
    /// order, each with a beacon held): every beacon received since the last one taken is
    /// taken (all held, for a new track), then the track is predicted to `tick`. Writes each
    /// obstacle's tracked position over its beaconed one, and fills `vel` and `sigma` (the
    /// position's standard deviation, m) in the obstacles' order. The tracks of any other
    /// sender are dropped: a neighbour out of reach, landed or timed out starts afresh from
    /// the beacons held when it is back.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn follow(
        &mut self,
        i: usize,
        obstacles: &mut [Obstacle],
        channel: &Channel,
        tick: u64,
        model: &Model,
        vel: &mut Vec<DVec3>,
        sigma: &mut Vec<f64>,
    ) {
        vel.clear();
        sigma.clear();
        let Tracks { of, next, beacons } = self;
        let Some(held) = of.get_mut(i) else {
            return;
        };
        next.clear();
        let mut old = held.iter().peekable();
        for o in obstacles.iter_mut() {
            while old.next_if(|h| h.0 < o.index).is_some() {}
            let before = old.next_if(|h| h.0 == o.index).map(|h| h.1);
            channel.received(i, o.index, tick, before.map(|t| t.seq()), beacons);
            let mut track = before;
            for b in beacons.iter() {
                match &mut track {
                    Some(t) => t.take(b, model),
                    None => track = Some(Track::start(b, model)),
                }
            }
            let (pos, e) = match track {
                Some(t) => {
                    let e = t.estimate(tick, model);
                    next.push((o.index, t, e));
                    (e.pos, e)
                }
                // Not reached: an obstacle is a neighbour with a beacon held.
                None => (o.pos, Estimate::default()),
            };
            o.pos = pos;
            vel.push(e.vel);
            sigma.push(e.pos_sigma);
        }
        std::mem::swap(held, next);
    }

    /// What drone `i`'s track of `sender` said at its last control step, if it had one.
    pub(crate) fn said(&self, i: usize, sender: usize) -> Option<Estimate> {
        let held = self.of.get(i)?;
        let at = held.binary_search_by_key(&sender, |h| h.0).ok()?;
        held.get(at).map(|h| h.2)
    }

    /// Drops drone `i`'s tracks (it stepped without them).
    pub(crate) fn forget(&mut self, i: usize) {
        if let Some(held) = self.of.get_mut(i) {
            held.clear();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_velocity_is_recovered() {
        let mut p = Params::default();
        p.comms.noise_sigma_m = 0.0;
        let mut c = Channel::new(2, &p, 1);
        // Drone 1 flies east at 8 m/s, beaconing every 10 steps of 0.02 s.
        for k in 0..20u64 {
            let t = k * 10;
            let pos = DVec3::new(8.0 * t as f64 * 0.02, 0.0, 40.0);
            c.send(1, t, pos, pos, crate::comms::Said::default());
        }
        let o = [Obstacle {
            pos: DVec3::ZERO,
            heading: 0.0,
            index: 1,
        }];
        let mut out = Vec::new();
        estimate(0, &o, &c, 190, 50, 0.02, &mut out);
        assert!(
            (out[0] - DVec3::new(8.0, 0.0, 0.0)).length() < 1e-9,
            "{}",
            out[0]
        );
        // Only one beacon so far: unknown, zero.
        let mut c = Channel::new(2, &p, 1);
        c.send(
            1,
            0,
            DVec3::ZERO,
            DVec3::ZERO,
            crate::comms::Said::default(),
        );
        estimate(0, &o, &c, 5, 50, 0.02, &mut out);
        assert_eq!(out[0], DVec3::ZERO);
    }

    /// Beacon `seq` sent at `tick` from `pos` (no error recorded: the tests know the truth).
    fn beacon(seq: u64, tick: u64, pos: DVec3) -> Beacon {
        Beacon {
            seq,
            sent_tick: tick,
            pos,
            heading: 0.0,
            landed: false,
            intent: crate::comms::Intent::default(),
            error: DVec3::ZERO,
            truth: pos,
        }
    }

    /// A track fed `path(t)` (s to m) every beacon period of 10 steps of 0.02 s up to `end_s`,
    /// with `error(k)` (m) added to beacon k; `skip(k)` loses beacon k.
    fn flown(
        m: &Model,
        end_s: f64,
        path: impl Fn(f64) -> DVec3,
        error: impl Fn(u64) -> DVec3,
        skip: impl Fn(u64) -> bool,
    ) -> Option<Track> {
        let mut track: Option<Track> = None;
        for k in 0..=((end_s / 0.2).round() as u64) {
            if skip(k) {
                continue;
            }
            let b = beacon(k, k * 10, path(k as f64 * 0.2) + error(k));
            match &mut track {
                Some(t) => t.take(&b, m),
                None => track = Some(Track::start(&b, m)),
            }
        }
        track
    }

    fn model(noise: f64, gnss: f64) -> Model {
        let mut p = Params::default();
        p.comms.noise_sigma_m = noise;
        p.comms.gnss_sigma_m = gnss;
        Model::of(&p, 0.0)
    }

    /// Standard Gaussian draws for the tests, keyed like the channel's.
    fn normal(stream: u64, k: u64) -> DVec3 {
        let s = crate::rng::Streams::new(stream, crate::rng::Purpose::Noise);
        let mut r = s.at(stream, k);
        DVec3::new(
            crate::rng::gaussian(&mut r),
            crate::rng::gaussian(&mut r),
            crate::rng::gaussian(&mut r),
        )
    }

    #[test]
    fn a_straight_track_is_followed() {
        let m = model(0.5, 0.0);
        let path = |t: f64| DVec3::new(8.0 * t, 3.0, 40.0 - 0.5 * t);
        let t = flown(&m, 6.0, path, |_| DVec3::ZERO, |_| false).unwrap();
        let e = t.estimate(300, &m);
        assert!(
            (e.vel - DVec3::new(8.0, 0.0, -0.5)).length() < 0.05,
            "{e:?}"
        );
        assert!((e.pos - path(6.0)).length() < 0.05, "{e:?}");
        // It averaged 30 beacons: it claims to know the position better than one beacon does,
        // and the velocity about as well as two beacons 1 s apart (0.71 m/s).
        assert!(e.pos_sigma < 0.5 && e.vel_sigma < 0.8, "{e:?}");
    }

    #[test]
    fn a_turn_is_followed() {
        // A quarter circle of 40 m radius at 8 m/s (1.6 m/s^2 of centripetal acceleration),
        // from east to north, between 4 s and 4 s + 7.85 s; then straight north.
        let m = model(0.5, 0.0);
        let (r, v) = (40.0, 8.0);
        let quarter = std::f64::consts::FRAC_PI_2 * r / v;
        let path = move |t: f64| {
            if t < 4.0 {
                DVec3::new(v * (t - 4.0), -r, 40.0)
            } else if t < 4.0 + quarter {
                let a = (t - 4.0) * v / r;
                DVec3::new(r * libm::sin(a), -r * libm::cos(a), 40.0)
            } else {
                DVec3::new(r, v * (t - 4.0 - quarter), 40.0)
            }
        };
        let vel = move |t: f64| {
            let a = ((t - 4.0) * v / r).clamp(0.0, std::f64::consts::FRAC_PI_2);
            DVec3::new(v * libm::cos(a), v * libm::sin(a), 0.0)
        };
        // Mid-turn it lags, but by less than a second of the turn's velocity change
        // (1.6 m/s): two beacons' difference lags half a window and is noisier.
        let mid = 4.0 + quarter / 2.0;
        let t = flown(&m, mid, path, |_| DVec3::ZERO, |_| false).unwrap();
        let e = t.estimate((mid / 0.02).round() as u64, &m);
        assert!((e.vel - vel(mid)).length() < 1.6, "{e:?} vs {}", vel(mid));
        assert!((e.pos - path(mid)).length() < 1.0, "{e:?} vs {}", path(mid));
        // Three seconds after the turn it flies north with it.
        let end = 4.0 + quarter + 3.0;
        let t = flown(&m, end, path, |_| DVec3::ZERO, |_| false).unwrap();
        let e = t.estimate((end / 0.02).round() as u64, &m);
        assert!((e.vel - DVec3::new(0.0, v, 0.0)).length() < 0.3, "{e:?}");
        assert!((e.pos - path(end)).length() < 0.3, "{e:?}");
    }

    #[test]
    fn noise_is_averaged_and_the_covariance_is_honest() {
        // A neighbour flying straight, beacons with white noise of 2 m, or 0.5 m of white noise
        // and a 2 m GNSS error of 30 s: over many neighbours, the tracked position's error is
        // below one beacon's, and the covariance's sigma matches it (normalised squared error
        // near 1, as a consistent filter's; an overconfident one would be far above).
        for (noise, gnss) in [(2.0, 0.0), (0.5, 2.0)] {
            let m = model(noise, gnss);
            let mut p = Params::default();
            p.comms.noise_sigma_m = noise;
            p.comms.gnss_sigma_m = gnss;
            let (mut sq, mut nees, mut n) = (0.0, 0.0, 0.0);
            let runs = 200u64;
            for run in 0..runs {
                let mut c = Channel::new(2, &p, run);
                let path = |t: f64| DVec3::new(5.0 * t, 0.0, 40.0);
                let mut track: Option<Track> = None;
                for k in 0..100u64 {
                    let truth = path(k as f64 * 0.2);
                    let sent = c
                        .send(1, k * 10, truth, truth, crate::comms::Said::default())
                        .unwrap();
                    let b = beacon(k, k * 10, sent);
                    match &mut track {
                        Some(t) => t.take(&b, &m),
                        None => track = Some(Track::start(&b, &m)),
                    }
                }
                let e = track.unwrap().estimate(990, &m);
                let err = e.pos - path(19.8);
                for x in err.to_array() {
                    sq += x * x;
                    nees += (x / e.pos_sigma).powi(2);
                    n += 1.0;
                }
            }
            let rms = (sq / n).sqrt();
            let beacon_sigma = (noise * noise + gnss * gnss).sqrt();
            let nees = nees / n;
            assert!(rms < beacon_sigma, "noise {noise}, gnss {gnss}: rms {rms}");
            assert!(
                (0.6..1.6).contains(&nees),
                "noise {noise}, gnss {gnss}: NEES {nees}"
            );
        }
        // White noise alone averages down well below one beacon's, and the velocity far below
        // the 2.8 m/s per axis that two beacons 1 s apart give at 2 m.
        let m = model(2.0, 0.0);
        let t = flown(
            &m,
            10.0,
            |_| DVec3::new(0.0, 0.0, 40.0),
            |k| normal(7, k) * 2.0,
            |_| false,
        )
        .unwrap();
        let e = t.estimate(500, &m);
        assert!(e.pos_sigma < 1.2 && e.vel_sigma < 1.5, "{e:?}");
        assert!(e.pos.distance(DVec3::new(0.0, 0.0, 40.0)) < 3.0 * e.pos_sigma * 3f64.sqrt());
    }

    #[test]
    fn lost_beacons_coast() {
        // Beacons 21 to 30 (2 s) lost: the track goes on along its velocity, less and less sure.
        let m = model(0.5, 0.0);
        let path = |t: f64| DVec3::new(8.0 * t, 0.0, 40.0);
        let t = flown(&m, 8.0, path, |_| DVec3::ZERO, |k| (21..=30).contains(&k)).unwrap();
        let before = flown(&m, 4.0, path, |_| DVec3::ZERO, |_| false).unwrap();
        let mut last = before.estimate(200, &m).pos_sigma;
        for tick in [230, 260, 290, 300] {
            let e = before.estimate(tick, &m);
            assert!((e.pos - path(tick as f64 * 0.02)).length() < 0.1, "{e:?}");
            assert!(e.pos_sigma > last, "{tick}: {} after {last}", e.pos_sigma);
            last = e.pos_sigma;
        }
        // Back with beacons for 2 s, it is sure again.
        let e = t.estimate(400, &m);
        assert!(e.pos_sigma < last / 2.0, "{e:?}");
        assert!((e.vel - DVec3::new(8.0, 0.0, 0.0)).length() < 0.05, "{e:?}");
    }

    #[test]
    fn a_late_beacon_counts_for_its_age() {
        // Every beacon 0.5 s old when it arrives: predicted to now, the track is where the
        // neighbour is now, 4 m ahead of its last beacon.
        let m = model(0.5, 0.0);
        let path = |t: f64| DVec3::new(8.0 * t, 0.0, 40.0);
        let mut t = flown(&m, 5.0, path, |_| DVec3::ZERO, |_| false).unwrap();
        let now = 275;
        assert!((t.estimate(now, &m).pos - path(5.5)).length() < 0.05);
        // A beacon older than the last taken, arriving after it, is ignored.
        let taken = t;
        t.take(&beacon(20, 200, DVec3::new(99.0, 99.0, 99.0)), &m);
        assert_eq!(t, taken);
    }
}
