//! The sampler: one run seed → one scenario, every value from its stated range.

use rotorproof_airframe::Airframe;
use rotorproof_failures::{FailureAnalysis, Pattern};
use rotorproof_field::{OrderedField, Q};
use rotorproof_sim::{
    Acceptance, Distribution, Failure, FailureKind, PlantOverrides, Reference, Scenario, Segment,
    SensorNoise, Signal, Sine, SplitMix64,
};
use std::collections::BTreeSet;

/// The stated ranges of a campaign (docs/simulation.md, "Campaigns"). Intervals are
/// `[lo, hi]`, drawn uniformly; "h" is the hover thrust per rotor m·g/n of the
/// design airframe.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Ranges {
    /// Probability that a compensable run fails no rotor at all.
    pub empty_probability: f64,
    /// Run i is a control (a non-compensable pattern) when i mod `control_every`
    /// = `control_every` − 1 and the analysis has a non-compensable pattern; 0: no controls.
    pub control_every: usize,
    /// Failure times, fractions of the horizon (rounded to 1 ms).
    pub failure_time: [f64; 2],
    /// loss_of_effectiveness: the delivered fraction k (3 decimals).
    pub effectiveness: [f64; 2],
    /// lock_in_place: probability of a random lock thrust (else the thrust at the failure instant).
    pub lock_random_probability: f64,
    /// The random lock thrust in multiples of h, within the rotor's [f_min, f_max] (4 decimals).
    pub lock_thrust: [f64; 2],
    /// loss_of_control: probability of a sine (else the rotor stops, u0 = 0).
    pub loc_sine_probability: f64,
    /// The sine's offset u0 and amplitude, multiples of h (4 decimals), and ω (rad/s, 3 decimals).
    pub loc_offset: [f64; 2],
    pub loc_amplitude: [f64; 2],
    pub loc_omega: [f64; 2],
    /// mass_scale, inertia_scale and cm_scale of the plant, each drawn alone (4 decimals, exact).
    pub scale: [f64; 2],
    /// When the reference manoeuvre starts, fractions of the horizon (1 ms).
    pub manoeuvre_time: [f64; 2],
    /// The largest step or sine amplitude of z_E, y_E, x_E (m) and ψ (rad); each output
    /// is 0, a step of U[−a, a] or a sine of amplitude U[0, a], one third each.
    pub amplitude: [f64; 4],
    /// The reference sines' ω (rad/s); each starts at 0 when the manoeuvre does.
    pub reference_omega: [f64; 2],
    /// The largest σ of the Gaussian sensor noise per group (position m, velocity m/s,
    /// attitude rad, rate rad/s); a run scales all four by one s ∈ U[0, 1] (3 decimals).
    pub noise: [f64; 4],
    /// The acceptance: final window (s, at most the horizon), final |e_i| bounds per
    /// output (z_E, y_E, x_E, ψ) and the state bound.
    pub window: f64,
    pub final_error: [f64; 4],
    pub bound: f64,
}

impl Ranges {
    pub const DEFAULT: Ranges = Ranges {
        empty_probability: 0.1,
        control_every: 10,
        failure_time: [0.2, 0.6],
        effectiveness: [0.5, 0.9],
        lock_random_probability: 0.5,
        lock_thrust: [0.0, 2.0],
        loc_sine_probability: 0.5,
        loc_offset: [0.5, 1.5],
        loc_amplitude: [0.1, 0.5],
        loc_omega: [0.5, 2.0],
        scale: [0.9, 1.1],
        manoeuvre_time: [0.05, 0.3],
        amplitude: [0.5, 0.5, 0.5, 0.2],
        reference_omega: [0.2, 1.0],
        noise: [0.01, 0.02, 0.002, 0.01],
        window: 5.0,
        final_error: [0.2, 0.2, 0.2, 0.1],
        bound: 100.0,
    };
}

impl Default for Ranges {
    fn default() -> Self {
        Ranges::DEFAULT
    }
}

/// The analysis's patterns with at least one failed rotor, by size.
#[derive(Clone, Debug, PartialEq)]
pub struct Patterns {
    /// The analysis depth K (patterns of 1..=K failed rotors).
    pub depth: usize,
    /// Whether the intact airframe (the empty pattern) is compensable: it can hover.
    pub hovers: bool,
    compensable: Vec<Vec<Pattern>>,
    noncompensable: Vec<Vec<Pattern>>,
    compensable_set: BTreeSet<Pattern>,
}

impl Patterns {
    pub fn of(an: &FailureAnalysis) -> Patterns {
        let mut p = Patterns {
            depth: an.max_failures,
            hovers: false,
            compensable: vec![Vec::new(); an.max_failures],
            noncompensable: vec![Vec::new(); an.max_failures],
            compensable_set: BTreeSet::new(),
        };
        for v in &an.verdicts {
            if v.compensable {
                p.compensable_set.insert(v.pattern);
            }
            match (v.pattern.len(), v.compensable) {
                (0, ok) => p.hovers = ok,
                (k, true) => p.compensable[k - 1].push(v.pattern),
                (k, false) => p.noncompensable[k - 1].push(v.pattern),
            }
        }
        p
    }

    /// Whether the failed rotors (from 1) form a compensable pattern of the analysis.
    pub fn is_compensable(&self, failed: &[usize]) -> bool {
        self.compensable_set.contains(&Pattern::from_failed(failed))
    }

    /// The compensable patterns with ≥ 1 failed rotor, by size, then in the analysis order.
    pub fn compensable(&self) -> impl Iterator<Item = Pattern> + '_ {
        self.compensable.iter().flatten().copied()
    }

    /// The non-compensable patterns within the depth.
    pub fn noncompensable(&self) -> impl Iterator<Item = Pattern> + '_ {
        self.noncompensable.iter().flatten().copied()
    }

    pub fn has_controls(&self) -> bool {
        self.noncompensable().next().is_some()
    }
}

/// The seed of run `index` of a campaign seeded `campaign`: output `index`
/// (from 0) of SplitMix64 seeded with `campaign`.
pub fn run_seed(campaign: u64, index: usize) -> u64 {
    let mut r =
        SplitMix64::new(campaign.wrapping_add((index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)));
    r.next_u64()
}

/// One sampled run.
#[derive(Clone, Debug, PartialEq)]
pub struct Draw {
    pub index: usize,
    pub seed: u64,
    /// A control run: its failed set is not compensable.
    pub control: bool,
    /// The failed rotors (from 1) in the order they fail.
    pub failed: Vec<usize>,
    /// The factor s of the noise's σ (σ = s·`Ranges::noise`).
    pub noise_scale: f64,
    pub scenario: Scenario,
}

/// Draws scenarios for one airframe, controller and horizon.
#[derive(Clone, Debug)]
pub struct Sampler {
    patterns: Patterns,
    ranges: Ranges,
    horizon: f64,
    hover: f64,
    rotor_ranges: Vec<(f64, f64)>,
    controller: String,
    model: Option<String>,
}

/// `x` rounded to `places` decimals.
fn dec(x: f64, places: i32) -> f64 {
    let p = 10f64.powi(places);
    (x * p).round() / p
}

impl Sampler {
    /// `model` is the file name the scenarios name (the replay's MODEL argument).
    pub fn new(
        a: &Airframe,
        patterns: Patterns,
        ranges: Ranges,
        horizon: f64,
        controller: &str,
        model: Option<String>,
    ) -> Sampler {
        let n = a.rotor_count();
        Sampler {
            patterns,
            ranges,
            horizon,
            hover: (a.mass.clone() * a.g.clone()).to_f64() / n as f64,
            rotor_ranges: a
                .rotors
                .iter()
                .map(|r| {
                    let hi = r.f_max.as_ref().map_or(f64::INFINITY, OrderedField::to_f64);
                    (r.f_min.to_f64(), hi)
                })
                .collect(),
            controller: controller.to_string(),
            model,
        }
    }

    pub fn patterns(&self) -> &Patterns {
        &self.patterns
    }

    pub fn ranges(&self) -> &Ranges {
        &self.ranges
    }

    /// The hover thrust per rotor h = m·g/n (N).
    pub fn hover_thrust(&self) -> f64 {
        self.hover
    }

    /// The lock thrusts a random lock_in_place may hold on rotor `j` (0-based).
    pub fn lock_range(&self, j: usize) -> (f64, f64) {
        let (lo, hi) = self.rotor_ranges[j];
        let [a, b] = self.ranges.lock_thrust;
        (lo.max(a * self.hover), hi.min(b * self.hover))
    }

    /// Whether run `index` is a control run.
    pub fn is_control(&self, index: usize) -> bool {
        let every = self.ranges.control_every;
        every > 0 && index % every == every - 1 && self.patterns.has_controls()
    }

    /// The scenario of run `index` with run seed `seed`.
    pub fn draw(&self, index: usize, seed: u64) -> Draw {
        let mut rng = SplitMix64::new(seed);
        let control = self.is_control(index);
        let failed = self.failed_rotors(&mut rng, control);
        let failures = self.failures(&mut rng, &failed);
        let overrides = self.overrides(&mut rng);
        let reference = self.reference(&mut rng);
        let (noise, noise_scale) = self.noise(&mut rng);
        let r = &self.ranges;
        let scenario = Scenario {
            name: format!("campaign run {index} (seed {seed})"),
            note: format!(
                "rotorproof campaign run {index}, run seed {seed}: {}, failed rotors {failed:?} in failure order",
                if control {
                    "a control (not compensable)"
                } else {
                    "compensable"
                }
            ),
            model: self.model.clone(),
            controller: self.controller.clone(),
            horizon: self.horizon,
            plant_step: 0.0005,
            record_every: 0.01,
            overrides,
            initial_state: [0.0; 12],
            reference,
            failures,
            acceptance: Acceptance {
                window: r.window.min(self.horizon),
                final_error: Some(r.final_error),
                bound: r.bound,
            },
            sensor_noise: Some(noise),
        };
        Draw {
            index,
            seed,
            control,
            failed,
            noise_scale,
            scenario,
        }
    }

    /// A pattern (empty sometimes for a compensable run), as rotors from 1 in failure order.
    fn failed_rotors(&self, rng: &mut SplitMix64, control: bool) -> Vec<usize> {
        let by_size = if control {
            &self.patterns.noncompensable
        } else {
            if rng.chance(self.ranges.empty_probability) {
                return Vec::new();
            }
            &self.patterns.compensable
        };
        let sizes: Vec<&Vec<Pattern>> = by_size.iter().filter(|p| !p.is_empty()).collect();
        if sizes.is_empty() {
            return Vec::new();
        }
        let of_size = sizes[rng.below(sizes.len())];
        let mut failed = of_size[rng.below(of_size.len())].failed();
        // Every failed set reached on the way must be compensable too (the
        // simulator's gate): for a compensable pattern every order passes when
        // compensability is monotone, which it is (a subset keeps more rotors).
        for _ in 0..100 {
            shuffle(rng, &mut failed);
            if control || self.prefixes_compensable(&failed) {
                return failed;
            }
        }
        failed.sort_unstable();
        failed
    }

    fn prefixes_compensable(&self, failed: &[usize]) -> bool {
        (1..=failed.len()).all(|k| self.patterns.is_compensable(&failed[..k]))
    }

    fn failures(&self, rng: &mut SplitMix64, failed: &[usize]) -> Vec<Failure> {
        let r = &self.ranges;
        let [t0, t1] = r.failure_time.map(|f| f * self.horizon);
        let mut times: Vec<f64> = failed
            .iter()
            .map(|_| dec(rng.range(t0, t1), 3).clamp(t0, t1))
            .collect();
        times.sort_by(f64::total_cmp);
        failed
            .iter()
            .zip(times)
            .map(|(&rotor, time)| Failure {
                rotor: rotor - 1,
                time,
                kind: self.kind(rng, rotor - 1),
            })
            .collect()
    }

    fn kind(&self, rng: &mut SplitMix64, j: usize) -> FailureKind {
        let r = &self.ranges;
        let h = self.hover;
        let pick = |rng: &mut SplitMix64, [lo, hi]: [f64; 2], places| {
            dec(rng.range(lo, hi), places).clamp(lo, hi)
        };
        match rng.below(3) {
            0 => FailureKind::LossOfEffectiveness {
                k: pick(rng, r.effectiveness, 3),
            },
            1 => {
                let value = rng.chance(r.lock_random_probability).then(|| {
                    let (lo, hi) = self.lock_range(j);
                    dec(rng.range(lo, hi), 4).clamp(lo, hi)
                });
                FailureKind::LockInPlace { value }
            }
            _ if rng.chance(r.loc_sine_probability) => FailureKind::LossOfControl {
                u0: dec(pick(rng, r.loc_offset, 4) * h, 4),
                terms: vec![Sine {
                    amplitude: dec(pick(rng, r.loc_amplitude, 4) * h, 4),
                    omega: pick(rng, r.loc_omega, 3),
                    phase: dec(rng.range(0.0, std::f64::consts::TAU), 4),
                }],
            },
            _ => FailureKind::LossOfControl {
                u0: 0.0,
                terms: vec![],
            },
        }
    }

    fn overrides(&self, rng: &mut SplitMix64) -> PlantOverrides {
        let [lo, hi] = self.ranges.scale;
        let mut scale = || {
            let x = dec(rng.range(lo, hi), 4).clamp(lo, hi);
            Q::new((x * 1e4).round() as i64, 10_000)
        };
        PlantOverrides {
            mass_scale: scale(),
            inertia_scale: scale(),
            cm_scale: scale(),
        }
    }

    fn reference(&self, rng: &mut SplitMix64) -> Reference {
        let r = &self.ranges;
        let [t0, t1] = r.manoeuvre_time.map(|f| f * self.horizon);
        let from = dec(rng.range(t0, t1), 3).clamp(t0, t1).max(0.001);
        let zero = || Signal::Const(0.0);
        let outputs: [Signal; 4] = std::array::from_fn(|i| {
            let a = r.amplitude[i];
            match rng.below(3) {
                0 => zero(),
                1 => Signal::Const(dec(rng.range(-a, a), 4).clamp(-a, a)),
                _ => {
                    let [w0, w1] = r.reference_omega;
                    let omega = dec(rng.range(w0, w1), 3).clamp(w0, w1);
                    Signal::Sine {
                        offset: 0.0,
                        amplitude: dec(rng.range(0.0, a), 4).clamp(0.0, a),
                        omega,
                        // sin(ω(t − from)): the sine starts at 0 with the manoeuvre.
                        phase: -omega * from,
                    }
                }
            }
        });
        Reference {
            segments: vec![
                Segment {
                    from: 0.0,
                    outputs: std::array::from_fn(|_| zero()),
                },
                Segment { from, outputs },
            ],
        }
    }

    fn noise(&self, rng: &mut SplitMix64) -> (SensorNoise, f64) {
        let seed = rng.next_u64();
        let s = dec(rng.unit(), 3);
        let [p, v, a, w] = self.ranges.noise.map(|m| m * s);
        let noise = SensorNoise {
            seed,
            distribution: Distribution::Gaussian,
            position: p,
            velocity: v,
            attitude: a,
            rate: w,
        };
        (noise, s)
    }
}

/// Fisher–Yates.
fn shuffle(rng: &mut SplitMix64, v: &mut [usize]) {
    for i in (1..v.len()).rev() {
        v.swap(i, rng.below(i + 1));
    }
}
