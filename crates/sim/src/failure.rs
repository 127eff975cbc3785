//! The actuator failure model (3.43): u = (I − σ)v + σ·ū, rotor by rotor.
//!
//! Reading of the three types (3.49)–(3.51), as simulated here:
//! - loss of effectiveness (3.49): ū_j = k_j·v_j with k_j ∈ (0, 1), i.e. the
//!   rotor delivers the fraction k_j of its command. §9.5 Case I ("the rotor can
//!   only perform 80 % of command input") is k = 0.8; a "loss of 80 %" would be k = 0.2.
//!   The scenario field is `k`, the fraction delivered.
//! - lock-in-place (3.50): ū_j = ū_j0, a constant; by default the thrust the
//!   rotor delivered at the failure instant ("keeps rotating at the same speed").
//! - loss of control (3.51): ū_j(t) = ū_j0 + Σ_k a_k·sin(ω_k·t + φ_k), with t the
//!   simulation time (β_k known sinusoids; a constant is ω = 0, φ = π/2);
//!   "stops working" is ū_j0 = 0 with no terms.
//!
//! Saturation: the command v is clipped to the actuator range [f_min, f_max] before
//! the failure acts, and the delivered u is clipped again (a stuck or runaway
//! rotor still produces a physical thrust, never negative, never above f_max).

/// One known signal β_k(t) = amplitude·sin(omega·t + phase).
#[derive(Clone, Debug, PartialEq)]
pub struct Sine {
    pub amplitude: f64,
    pub omega: f64,
    pub phase: f64,
}

impl Sine {
    pub fn at(&self, t: f64) -> f64 {
        self.amplitude * (self.omega * t + self.phase).sin()
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum FailureKind {
    /// Delivers k·v (0 < k < 1).
    LossOfEffectiveness { k: f64 },
    /// Holds `value`, or the thrust at the failure instant when `None`.
    LockInPlace { value: Option<f64> },
    /// ū0 + Σ sines.
    LossOfControl { u0: f64, terms: Vec<Sine> },
}

/// A failure of rotor `rotor` (0-based here; files number from 1) from `time` on.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    pub rotor: usize,
    pub time: f64,
    pub kind: FailureKind,
}

/// Per-rotor failure state during a run.
#[derive(Clone, Debug)]
pub struct FailureState {
    failures: Vec<Failure>,
    /// The lock value taken at activation, per failure.
    locked: Vec<Option<f64>>,
    active: Vec<bool>,
}

/// A rotor's thrust range [f_min, f_max] in floating point (f_max = ∞ when unlimited).
pub type Range = (f64, f64);

/// Clips a thrust to its range.
pub fn clip(v: f64, (lo, hi): Range) -> f64 {
    v.max(lo).min(hi)
}

impl FailureState {
    pub fn new(failures: &[Failure]) -> FailureState {
        FailureState {
            failures: failures.to_vec(),
            locked: vec![None; failures.len()],
            active: vec![false; failures.len()],
        }
    }

    /// Activates the failures due at `t` (a later failure of the same rotor
    /// replaces an earlier one) and returns the delivered thrusts u for the
    /// commands v, each clipped to the actuator range.
    pub fn apply(&mut self, t: f64, v: &[f64], ranges: &[Range]) -> Vec<f64> {
        let v: Vec<f64> = v.iter().zip(ranges).map(|(x, r)| clip(*x, *r)).collect();
        let before = self.delivered(t, &v, ranges);
        for i in 0..self.failures.len() {
            if !self.active[i] && t >= self.failures[i].time {
                self.active[i] = true;
                if let FailureKind::LockInPlace { value } = &self.failures[i].kind {
                    let r = self.failures[i].rotor;
                    self.locked[i] = Some(value.unwrap_or(before[r]));
                }
            }
        }
        self.delivered(t, &v, ranges)
    }

    /// The thrust each lock-in-place failure holds (in scenario order; `None`
    /// for other kinds and for locks not yet active).
    pub fn lock_values(&self) -> &[Option<f64>] {
        &self.locked
    }

    /// u with the failures active now (the last active one per rotor wins).
    fn delivered(&self, t: f64, v: &[f64], ranges: &[Range]) -> Vec<f64> {
        let mut u = v.to_vec();
        for (i, f) in self.failures.iter().enumerate() {
            if !self.active[i] || f.rotor >= u.len() {
                continue;
            }
            u[f.rotor] = match &f.kind {
                FailureKind::LossOfEffectiveness { k } => k * v[f.rotor],
                FailureKind::LockInPlace { .. } => self.locked[i].unwrap_or(v[f.rotor]),
                FailureKind::LossOfControl { u0, terms } => {
                    u0 + terms.iter().map(|s| s.at(t)).sum::<f64>()
                }
            };
            u[f.rotor] = clip(u[f.rotor], ranges[f.rotor]);
        }
        u
    }

    /// The rotors failed at time t (0-based), in activation order.
    pub fn failed_by(failures: &[Failure], t: f64) -> Vec<usize> {
        let mut f: Vec<&Failure> = failures.iter().filter(|f| f.time <= t).collect();
        f.sort_by(|a, b| a.time.total_cmp(&b.time));
        let mut out: Vec<usize> = Vec::new();
        for x in f {
            if !out.contains(&x.rotor) {
                out.push(x.rotor);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(kind: FailureKind, f_max: Option<f64>) -> Vec<Vec<f64>> {
        let mut s = FailureState::new(&[Failure {
            rotor: 1,
            time: 1.0,
            kind,
        }]);
        [
            (0.5, [3.0, 4.0, 5.0]),
            (1.0, [3.0, 6.0, 5.0]),
            (2.0, [3.0, 9.0, 5.0]),
        ]
        .iter()
        .map(|(t, v)| s.apply(*t, v, &[(0.0, f_max.unwrap_or(f64::INFINITY)); 3]))
        .collect()
    }

    #[test]
    fn loss_of_effectiveness_delivers_k_v() {
        let u = run(FailureKind::LossOfEffectiveness { k: 0.8 }, None);
        assert_eq!(u[0], vec![3.0, 4.0, 5.0]);
        assert!(
            (u[1][1] - 4.8).abs() < 1e-12 && (u[2][1] - 7.2).abs() < 1e-12,
            "{u:?}"
        );
        assert_eq!((u[2][0], u[2][2]), (3.0, 5.0));
    }

    #[test]
    fn lock_in_place_holds_the_thrust_at_the_failure_instant() {
        let u = run(FailureKind::LockInPlace { value: None }, None);
        // At t = 1 the command is 6, the rotor was delivering 6 at that instant.
        assert_eq!((u[1][1], u[2][1]), (6.0, 6.0));
        let u = run(FailureKind::LockInPlace { value: Some(2.5) }, None);
        assert_eq!((u[0][1], u[1][1], u[2][1]), (4.0, 2.5, 2.5));
    }

    #[test]
    fn loss_of_control_follows_its_signal() {
        let terms = vec![Sine {
            amplitude: 1.0,
            omega: 1.0,
            phase: 0.0,
        }];
        let u = run(FailureKind::LossOfControl { u0: 2.0, terms }, None);
        assert!((u[2][1] - (2.0 + 2f64.sin())).abs() < 1e-12, "{u:?}");
        let u = run(
            FailureKind::LossOfControl {
                u0: 0.0,
                terms: vec![],
            },
            None,
        );
        assert_eq!((u[0][1], u[1][1], u[2][1]), (4.0, 0.0, 0.0));
    }

    #[test]
    fn saturation_clips_commands_and_delivered_thrust() {
        let u = run(FailureKind::LossOfEffectiveness { k: 0.5 }, Some(5.0));
        // Command 9 is clipped to 5 before the failure halves it.
        assert_eq!(u[2], vec![3.0, 2.5, 5.0]);
        assert_eq!(clip(-1.0, (0.0, f64::INFINITY)), 0.0);
        assert_eq!(clip(1e9, (0.0, f64::INFINITY)), 1e9);
        // A reversible motor delivers negative thrust down to its f_min.
        assert_eq!(clip(-3.0, (-2.0, 5.0)), -2.0);
        assert_eq!(clip(-1.5, (-2.0, 5.0)), -1.5);
        let u = run(
            FailureKind::LossOfControl {
                u0: 7.0,
                terms: vec![],
            },
            Some(5.0),
        );
        assert_eq!(u[2][1], 5.0);
    }

    #[test]
    fn failed_sets_in_time_order() {
        let f = |r, t| Failure {
            rotor: r,
            time: t,
            kind: FailureKind::LockInPlace { value: None },
        };
        let fs = [f(3, 30.0), f(0, 10.0)];
        assert_eq!(FailureState::failed_by(&fs, 5.0), Vec::<usize>::new());
        assert_eq!(FailureState::failed_by(&fs, 10.0), vec![0]);
        assert_eq!(FailureState::failed_by(&fs, 99.0), vec![0, 3]);
    }
}
