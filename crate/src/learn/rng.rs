//! Portable, explicitly seeded randomness: the same numbers natively and in wasm.
//!
//! `rand`'s `SmallRng` differs between 32- and 64-bit targets, so every run uses a named
//! generator, PCG32 (`rand_pcg::Pcg32`), whose state and stream come from `(seed, run)`.
//! Any subset of runs can therefore be computed anywhere and give the same results.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg32;

/// SplitMix64's finaliser: spreads nearby seeds and run indices over the whole state space.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The random source of one run.
#[derive(Debug, Clone)]
pub struct RunRng(Pcg32);

impl RunRng {
    /// The generator of run `run` under experiment seed `seed`.
    pub fn for_run(seed: u64, run: u64) -> Self {
        RunRng(Pcg32::new(mix(seed ^ mix(run)), mix(run)))
    }

    /// A generator from a raw 64-bit seed (tests and tools).
    pub fn from_seed_u64(seed: u64) -> Self {
        RunRng(Pcg32::seed_from_u64(seed))
    }

    /// 32 uniformly random bits.
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        self.0.next_u32()
    }

    /// A uniform integer in `0..n` (`n ≥ 1`), exactly unbiased (Lemire's multiply-and-reject).
    #[inline]
    pub fn below(&mut self, n: u32) -> u32 {
        debug_assert!(n > 0);
        let mut m = u64::from(self.next_u32()) * u64::from(n);
        if (m as u32) < n {
            let threshold = n.wrapping_neg() % n;
            while (m as u32) < threshold {
                m = u64::from(self.next_u32()) * u64::from(n);
            }
        }
        (m >> 32) as u32
    }
}

/// A probability as a 32-bit threshold: `rng.next_u32() < t` happens with probability `p`
/// (to within 2⁻³²), with no float work in the hot loop. `p = 1` never fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Chance(u64);

impl Chance {
    /// The threshold for probability `p` in `[0, 1]`.
    pub fn new(p: f64) -> Self {
        Chance((p.clamp(0.0, 1.0) * 4_294_967_296.0).round() as u64)
    }

    /// Draws once: `true` with probability `p`.
    #[inline]
    pub fn happens(self, rng: &mut RunRng) -> bool {
        u64::from(rng.next_u32()) < self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_are_reproducible_and_distinct() {
        let a: Vec<u32> = (0..4).map(|_| RunRng::for_run(1, 0).next_u32()).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        assert_ne!(
            RunRng::for_run(1, 0).next_u32(),
            RunRng::for_run(1, 1).next_u32()
        );
        assert_ne!(
            RunRng::for_run(1, 0).next_u32(),
            RunRng::for_run(2, 0).next_u32()
        );
    }

    #[test]
    fn pcg32_stream_is_pinned() {
        // Guards native/wasm equality and reproducibility across releases of rand_pcg: the
        // first outputs of run 0 under seed 1, checked against an independent implementation
        // of PCG32 (XSH-RR, 64-bit LCG, increment `2·stream + 1`) and of `mix`. If this fails,
        // the generator changed and every seeded result with it.
        let mut r = RunRng::for_run(1, 0);
        let first: Vec<u32> = (0..4).map(|_| r.next_u32()).collect();
        assert_eq!(
            first,
            [291_742_856, 931_157_630, 2_161_314_041, 206_258_709]
        );
        let mut again = RunRng::for_run(1, 0);
        assert_eq!(first, (0..4).map(|_| again.next_u32()).collect::<Vec<_>>());
    }

    #[test]
    fn below_is_uniform_enough() {
        let mut r = RunRng::from_seed_u64(7);
        let mut counts = [0u32; 9];
        for _ in 0..90_000 {
            counts[r.below(9) as usize] += 1;
        }
        for c in counts {
            assert!((9_500..10_500).contains(&c), "{counts:?}");
        }
    }

    #[test]
    fn chance_extremes() {
        let mut r = RunRng::from_seed_u64(3);
        assert!((0..1000).all(|_| Chance::new(1.0).happens(&mut r)));
        assert!((0..1000).all(|_| !Chance::new(0.0).happens(&mut r)));
        let hits = (0..100_000)
            .filter(|_| Chance::new(0.1).happens(&mut r))
            .count();
        assert!((9_500..10_500).contains(&hits), "{hits}");
    }
}
