//! Seeded randomness that does not depend on the order things are asked in.
//!
//! Every random draw (a beacon's noise, one receiver missing one beacon, a random mission) comes
//! from ChaCha8 addressed by (purpose, stream, counter), so the same seed gives the same run on
//! native and WebAssembly, whichever subset of draws a run actually makes. Gaussians use
//! Box-Muller through `libm` so that they agree to the bit as well.

use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What a stream of numbers is for; each purpose has its own key.
#[derive(Debug, Clone, Copy)]
pub enum Purpose {
    /// Position noise on beacons; stream = sender, counter = beacon number.
    Noise = 1,
    /// Packet loss; stream = sender << 32 | receiver, counter = beacon number.
    Loss = 2,
    /// Random missions; one sequential stream.
    Mission = 3,
}

/// A keyed family of ChaCha8 streams.
#[derive(Debug, Clone)]
pub struct Streams {
    rng: ChaCha8Rng,
}

/// Words reserved for each counter slot: 8 u64 draws, enough for 3 Gaussians and spare.
const WORDS_PER_SLOT: u128 = 16;

impl Streams {
    /// The streams for `purpose` under `seed`.
    pub fn new(seed: u64, purpose: Purpose) -> Self {
        let key = seed ^ (purpose as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        Streams {
            rng: ChaCha8Rng::seed_from_u64(key),
        }
    }

    /// The generator positioned at slot `counter` of stream `stream`.
    pub fn at(&mut self, stream: u64, counter: u64) -> &mut ChaCha8Rng {
        self.rng.set_stream(stream);
        self.rng.set_word_pos(counter as u128 * WORDS_PER_SLOT);
        &mut self.rng
    }

    /// The generator where it is, for sequential use.
    pub fn sequential(&mut self) -> &mut ChaCha8Rng {
        &mut self.rng
    }
}

/// A uniform number in [0, 1) with 53 random bits.
pub fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Two independent standard normal numbers (Box-Muller).
pub fn gaussian_pair(rng: &mut ChaCha8Rng) -> (f64, f64) {
    // 1 - u lies in (0, 1], so the logarithm is finite.
    let u1 = 1.0 - uniform(rng);
    let u2 = uniform(rng);
    let r = (-2.0 * libm::log(u1)).sqrt();
    let a = 2.0 * std::f64::consts::PI * u2;
    (r * libm::cos(a), r * libm::sin(a))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn addressed_draws_repeat() {
        let mut s = Streams::new(5, Purpose::Noise);
        let a = uniform(s.at(3, 17));
        let _ = uniform(s.at(4, 1));
        let b = uniform(s.at(3, 17));
        assert_eq!(a, b);
        let c = uniform(s.at(3, 18));
        assert_ne!(a, c);
        assert_ne!(uniform(Streams::new(6, Purpose::Noise).at(3, 17)), a);
    }

    #[test]
    fn gaussian_moments() {
        let mut s = Streams::new(1, Purpose::Mission);
        let (mut sum, mut sq) = (0.0, 0.0);
        let n = 20000;
        for _ in 0..n {
            let (a, b) = gaussian_pair(s.sequential());
            sum += a + b;
            sq += a * a + b * b;
        }
        let mean = sum / (2 * n) as f64;
        let var = sq / (2 * n) as f64 - mean * mean;
        assert!(mean.abs() < 0.03, "{mean}");
        assert!((var - 1.0).abs() < 0.03, "{var}");
    }
}
