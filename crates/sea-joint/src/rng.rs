//! A small, fixed, seeded random generator for sensor noise.
//!
//! The algorithm is pinned here (xoshiro256++ seeded through SplitMix64, Gaussian by the polar
//! Box–Muller method) instead of taken from `rand`, whose default generators may change between
//! releases: the same scenario and seed must give the same log across dependency upgrades.

/// xoshiro256++ with a cached second Gaussian deviate.
#[derive(Debug, Clone)]
pub(crate) struct NoiseRng {
    s: [u64; 4],
    spare: Option<f64>,
}

use crate::joint::state::{Reader, StateError, Writer};

impl NoiseRng {
    /// Writes the generator's words and its cached deviate (flat state).
    pub(crate) fn save(&self, w: &mut Writer<'_>) {
        for x in self.s {
            w.u64(x);
        }
        w.opt(self.spare);
    }

    /// Reads what [`NoiseRng::save`] wrote; refuses the all-zero state, from which xoshiro
    /// only ever returns zero (and the Gaussian's rejection loop would never end).
    pub(crate) fn load(&mut self, r: &mut Reader<'_>) -> Result<(), StateError> {
        let at = r.position();
        let mut s = [0u64; 4];
        for x in &mut s {
            *x = r.u64("noise generator word")?;
        }
        if s == [0; 4] {
            return Err(StateError::Value {
                index: at,
                field: "noise generator word",
                value: 0.0,
                rule: "the four words must not all be zero",
            });
        }
        self.s = s;
        self.spare = r.opt("noise spare deviate")?;
        Ok(())
    }

    /// Seeds the four state words from `seed` through SplitMix64, as the xoshiro authors advise.
    pub(crate) fn new(seed: u64) -> Self {
        let mut x = seed;
        let mut next = || {
            x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        };
        Self {
            s: [next(), next(), next(), next()],
            spare: None,
        }
    }

    fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform in [0, 1) with 53 random bits.
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal deviate.
    pub(crate) fn gaussian(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        loop {
            let u = 2.0 * self.uniform() - 1.0;
            let v = 2.0 * self.uniform() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let m = (-2.0 * s.ln() / s).sqrt();
                self.spare = Some(v * m);
                return u * m;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::NoiseRng;

    #[test]
    fn same_seed_same_sequence_and_unit_variance() {
        let mut a = NoiseRng::new(7);
        let mut b = NoiseRng::new(7);
        let n = 200_000;
        let (mut sum, mut sq) = (0.0, 0.0);
        for _ in 0..n {
            let x = a.gaussian();
            assert_eq!(x.to_bits(), b.gaussian().to_bits());
            sum += x;
            sq += x * x;
        }
        let mean = sum / n as f64;
        let var = sq / n as f64 - mean * mean;
        // Standard error of the mean is 1/sqrt(n) ≈ 0.0022; of the variance sqrt(2/n) ≈ 0.0032.
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((var - 1.0).abs() < 0.015, "variance {var}");
    }
}
