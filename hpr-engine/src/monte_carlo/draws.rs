//! The random numbers of one flight of a run.
//!
//! Flight `i` of a run with seed `s` draws from its own ChaCha20 stream: the key is `s`, the stream
//! number is `i`. ChaCha20's output is fixed by its specification (RFC 8439), so a run is the same
//! bit for bit on any number of threads, from any face, and a run flown in slices of `i` joins
//! into the same result. Normal deviates come from `rand_distr`'s ziggurat sampler, whose version
//! `Cargo.lock` holds; a test pins a seeded run's first deviates, so a release that moved them
//! would be caught rather than shift every Monte Carlo in silence.

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha20Rng;
use rand_distr::{Distribution, StandardNormal};

/// The generator of one flight: ChaCha20 keyed by the run's seed, on the flight's own stream.
#[derive(Debug, Clone)]
pub struct FlightRng {
    chacha: ChaCha20Rng,
}

impl FlightRng {
    /// The generator of flight `index` of a run seeded with `seed`.
    pub fn new(seed: u64, index: u64) -> Self {
        let mut key = [0_u8; 32];
        key[..8].copy_from_slice(&seed.to_le_bytes());
        let mut chacha = ChaCha20Rng::from_seed(key);
        chacha.set_stream(index);
        Self { chacha }
    }

    /// A standard normal deviate (mean 0, standard deviation 1), by the ziggurat method (Marsaglia
    /// and Tsang 2000, J. Stat. Softw. 5(8), as `rand_distr` implements it).
    pub fn standard_normal(&mut self) -> f64 {
        StandardNormal.sample(&mut self.chacha)
    }

    /// A whole number from 0 to `count` − 1 (`count` at least 1), each as likely to within
    /// `count`/2⁶⁴: the top 64 bits of the next 64-bit output times `count` (Lemire 2019, "Fast
    /// random integer generation in an interval", ACM TOMACS 29(1), without its rejection step,
    /// so it takes exactly one output and its result is fixed by ChaCha20's alone).
    pub fn below(&mut self, count: usize) -> usize {
        use rand_chacha::rand_core::RngCore;
        ((u128::from(self.chacha.next_u64()) * count as u128) >> 64) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_and_index_give_the_same_stream() {
        let mut a = FlightRng::new(2026, 7);
        let mut b = FlightRng::new(2026, 7);
        for _ in 0..100 {
            assert_eq!(a.standard_normal().to_bits(), b.standard_normal().to_bits());
        }
    }

    #[test]
    fn other_indices_and_seeds_give_other_streams() {
        let first = FlightRng::new(1, 0).standard_normal();
        assert_ne!(first, FlightRng::new(1, 1).standard_normal());
        assert_ne!(first, FlightRng::new(2, 0).standard_normal());
    }

    #[test]
    fn a_seeded_runs_first_deviates_are_pinned() {
        // Recorded with rand_distr 0.4.3: a sampler release that changes them changes every run.
        let mut rng = FlightRng::new(2026, 0);
        let first: Vec<f64> = (0..3).map(|_| rng.standard_normal()).collect();
        assert_eq!(first, [0.4947435428156837, 1.0552498812369104, -0.8608430901962906]);
    }

    #[test]
    fn the_stream_is_chacha20s_own() {
        use rand::RngCore;
        // RFC 8439 §2.3.2 keys ChaCha20 with 32 bytes; with an all-zero key, nonce and counter
        // its first block begins 76 b8 e0 ad a0 f1 3d 90 (RFC 8439 Appendix A.1, test vector 1).
        let mut rng = FlightRng::new(0, 0);
        assert_eq!(rng.chacha.next_u64().to_le_bytes(), [0x76, 0xb8, 0xe0, 0xad, 0xa0, 0xf1, 0x3d, 0x90]);
    }

    #[test]
    fn whole_numbers_below_a_count_cover_it_evenly_and_are_pinned() {
        let mut rng = FlightRng::new(2026, 0);
        let first: Vec<usize> = (0..8).map(|_| rng.below(5)).collect();
        // Recorded once; ChaCha20's stream alone fixes them (no sampler crate in between).
        assert_eq!(first, [4, 4, 0, 3, 4, 0, 4, 1]);
        // The first is the top of the stream's first output times 5, worked by hand here.
        use rand::RngCore;
        let word = FlightRng::new(2026, 0).chacha.next_u64();
        assert_eq!(first[0], (word / (u64::MAX / 5 + 1)) as usize);
        let mut counts = [0_usize; 5];
        for _ in 0..50_000 {
            counts[rng.below(5)] += 1;
        }
        // Each count is 10 000 ± 89 (one sd of a binomial); 5 sd either way would be a fault.
        assert!(counts.iter().all(|&c| c.abs_diff(10_000) < 450), "{counts:?}");
        assert_eq!(FlightRng::new(1, 1).below(1), 0);
    }

    #[test]
    fn normal_deviates_have_unit_spread() {
        let mut rng = FlightRng::new(42, 3);
        let n = 20_000;
        let samples: Vec<f64> = (0..n).map(|_| rng.standard_normal()).collect();
        let mean = samples.iter().sum::<f64>() / n as f64;
        let variance = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        // Sampling error of the mean is 1/sqrt(n) = 0.007; of the variance about sqrt(2/n) = 0.01.
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((variance - 1.0).abs() < 0.05, "variance {variance}");
    }
}
