//! Seeded random streams for the what-if: one independent stream per scenario.
//!
//! Each scenario draws everything random about it (its pose within the ranges and every
//! sensor's noise) from its own stream, derived from `(seed, scenario index)` alone. The
//! results therefore do not depend on how many threads run the sweep or in which order the
//! scenarios finish. The generator is SplitMix64 (Steele, Lea, Flood 2014): tiny, fast, and
//! good enough for Monte Carlo inputs; the stream key is itself mixed by the SplitMix
//! finaliser so neighbouring indices give unrelated streams.

/// A SplitMix64 stream.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Stream {
    state: u64,
}

const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

fn finalise(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Stream {
    /// The stream of scenario `index` in a sweep seeded with `seed`.
    pub fn for_scenario(seed: u64, index: u64) -> Stream {
        let key = finalise(seed.wrapping_mul(GOLDEN) ^ finalise(index.wrapping_add(GOLDEN)));
        Stream { state: key }
    }

    /// The next raw 64-bit value.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(GOLDEN);
        finalise(self.state)
    }

    /// Uniform in [0, 1), 53 bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi); `lo` when the interval is empty.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// A standard normal draw (Box-Muller, one value per call so streams stay simple).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.unit(); // (0, 1]: the log is finite.
        let u2 = self.unit();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// A normal draw with standard deviation `sigma` (exactly 0 when `sigma` is 0, so a
    /// noise-free run is bit-for-bit noise-free).
    pub fn gauss(&mut self, sigma: f64) -> f64 {
        let z = self.normal();
        if sigma == 0.0 { 0.0 } else { sigma * z }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_depend_only_on_seed_and_index() {
        let a: Vec<u64> = (0..4)
            .map(|_| Stream::for_scenario(7, 3).next_u64())
            .collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        let mut s = Stream::for_scenario(7, 3);
        let mut t = Stream::for_scenario(7, 4);
        assert_ne!(s.next_u64(), t.next_u64());
        assert_ne!(
            Stream::for_scenario(7, 0).next_u64(),
            Stream::for_scenario(8, 0).next_u64()
        );
    }

    #[test]
    fn normal_has_unit_variance() {
        let mut s = Stream::for_scenario(1, 0);
        let n = 20_000;
        let xs: Vec<f64> = (0..n).map(|_| s.normal()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(
            mean.abs() < 0.03 && (var - 1.0).abs() < 0.04,
            "{mean} {var}"
        );
    }
}
