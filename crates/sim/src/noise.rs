//! Pseudo-random numbers without a dependency, and the sensor noise built on
//! them. [`SplitMix64`] (Steele, Lea, Flood 2014: a 64-bit counter through a
//! fixed finaliser) is small, fast and fully specified by its seed, so a stream
//! is the same on every platform and in every release; it is the generator of
//! the scenario's `sensor_noise` and of rotorproof-campaign's sampler.
//! Gaussian draws use Box–Muller (f64 `ln`, `sqrt`, `cos`): deterministic on
//! one platform and toolchain.

/// The SplitMix64 generator.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

/// The golden-ratio increment of SplitMix64.
const GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's finaliser: a bijection of u64 that mixes every bit into every bit.
pub fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl SplitMix64 {
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(GAMMA);
        mix64(self.state)
    }

    /// Uniform in [0, 1): the top 53 bits as a fraction.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi] (lo when the interval is empty).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo).max(0.0) * self.unit()
    }

    /// Uniform in 0..n (n ≥ 1), by rejection so every value is equally likely.
    pub fn below(&mut self, n: usize) -> usize {
        assert!(n > 0, "below(0)");
        let n = n as u64;
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let x = self.next_u64();
            if x < zone {
                return (x % n) as usize;
            }
        }
    }

    /// True with probability p.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// A standard normal draw (Box–Muller, the cosine branch).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.unit(); // in (0, 1]: ln is finite
        let u2 = self.unit();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// The shape of the sensor noise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Distribution {
    Gaussian,
    /// Uniform on [−√3·σ, √3·σ]: standard deviation σ.
    Uniform,
}

impl Distribution {
    pub fn name(self) -> &'static str {
        match self {
            Distribution::Gaussian => "gaussian",
            Distribution::Uniform => "uniform",
        }
    }
}

/// Noise added to the state the controller sees (never to the plant or the
/// measured errors): one draw per state per controller sample, standard
/// deviations per group of x_p (3.10).
#[derive(Clone, Debug, PartialEq)]
pub struct SensorNoise {
    pub seed: u64,
    pub distribution: Distribution,
    /// σ of x_E, y_E, z_E (m).
    pub position: f64,
    /// σ of ẋ_E, ẏ_E, ż_E (m/s).
    pub velocity: f64,
    /// σ of φ, θ, ψ (rad).
    pub attitude: f64,
    /// σ of p, q, r (rad/s).
    pub rate: f64,
}

impl SensorNoise {
    /// σ of each state of x_p, in its order.
    pub fn sigmas(&self) -> [f64; crate::STATES] {
        let g = [self.position, self.velocity, self.attitude, self.rate];
        std::array::from_fn(|i| g[i / 3])
    }
}

/// A run's noise stream.
pub(crate) struct NoiseState {
    rng: SplitMix64,
    sigma: [f64; crate::STATES],
    distribution: Distribution,
}

impl NoiseState {
    pub fn new(n: &SensorNoise) -> NoiseState {
        NoiseState {
            rng: SplitMix64::new(n.seed),
            sigma: n.sigmas(),
            distribution: n.distribution,
        }
    }

    /// x plus one draw per state.
    pub fn seen(&mut self, x: &[f64; crate::STATES]) -> [f64; crate::STATES] {
        let mut out = *x;
        for (o, s) in out.iter_mut().zip(self.sigma) {
            let d = match self.distribution {
                Distribution::Gaussian => self.rng.normal(),
                Distribution::Uniform => 3f64.sqrt() * (2.0 * self.rng.unit() - 1.0),
            };
            *o += s * d;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_matches_the_reference_stream() {
        // The first outputs of the reference implementation (Vigna's splitmix64.c) from seed 0.
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(r.next_u64(), 0x06C4_5D18_8009_454F);
    }

    #[test]
    fn draws_have_their_moments() {
        let mut r = SplitMix64::new(7);
        let n = 20_000;
        let (mut s1, mut s2) = (0.0, 0.0);
        for _ in 0..n {
            let x = r.normal();
            s1 += x;
            s2 += x * x;
        }
        let mean = s1 / n as f64;
        let var = s2 / n as f64 - mean * mean;
        assert!(
            mean.abs() < 0.03 && (var - 1.0).abs() < 0.05,
            "{mean} {var}"
        );
        let noise = SensorNoise {
            seed: 3,
            distribution: Distribution::Uniform,
            position: 1.0,
            velocity: 0.0,
            attitude: 0.0,
            rate: 0.0,
        };
        let mut st = NoiseState::new(&noise);
        let mut s2 = 0.0;
        for _ in 0..n {
            let x = st.seen(&[0.0; crate::STATES]);
            assert!(x[0].abs() <= 3f64.sqrt() && x[3..].iter().all(|v| *v == 0.0));
            s2 += x[0] * x[0];
        }
        assert!((s2 / n as f64 - 1.0).abs() < 0.05, "{}", s2 / n as f64);
        let counts = (0..6000).fold([0; 3], |mut c, _| {
            c[r.below(3)] += 1;
            c
        });
        assert!(
            counts.iter().all(|c| (1800..2200).contains(c)),
            "{counts:?}"
        );
    }
}
