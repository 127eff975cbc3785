{{ banner }}
//! The generated controller against simulations built here from the baked matrices:
//! never panics on random or non-finite inputs, reproduces the nominal discrete closed
//! loop exactly, and tracks the reference model W_m on the ZOH-discretised plant.

// The simulations and the reference law index on purpose: independent of the iterators.
#![allow(clippy::needless_range_loop)]

use {{ lib }}::constants::*;
use {{ lib }}::{Controller, Gains, OUT, sqrt};

{% include "common/test_support.rs" %}

{%- if rotors %}
/// The wrench the rotors produce: C_a (I − σ) v (3.43) with a healthy set `working`,
/// plus C_a σ ū for the failed rotors' values `stuck`. No thrust limits: the linear
/// plant of the tracking tests.
fn wrench(v: &[f64; OUT], working: &[bool; OUT], stuck: &[f64; OUT]) -> [f64; M] {
    let mut w = [0.0; M];
    for i in 0..M {
        w[i] = (0..OUT)
            .map(|j| CA[i][j] * if working[j] { v[j] } else { stuck[j] })
            .sum();
    }
    w
}

/// The same with every thrust TRIM_ROTOR + v clipped to [F_MIN, F_MAX]: real motors.
fn wrench_clipped(v: &[f64; OUT]) -> [f64; M] {
    let sat: [f64; OUT] =
        core::array::from_fn(|j| (TRIM_ROTOR[j] + v[j]).clamp(F_MIN[j], F_MAX[j]) - TRIM_ROTOR[j]);
    wrench(&sat, &[true; OUT], &[0.0; OUT])
}

/// The allocation's directions: the distributor.
const ALLOC: [[f64; 4]; NR] = CD;

/// How far the rotor thrusts TRIM_ROTOR + v leave [F_MIN, F_MAX] (N; 0 or less: never)
/// on the linear plant without limits, over random reference steps of `amp` (m, rad)
/// held 5 s.
fn thrust_excursion(gains: Gains, seed: u64, seconds: f64, amp: f64) -> f64 {
    let mut rng = Rng(seed);
    let steps = (seconds / SAMPLE_TIME) as usize;
    let hold = (5.0 / SAMPLE_TIME) as usize;
    let mut c = Controller::with_gains(gains);
    let mut x = [0.0; N];
    let mut worst = f64::NEG_INFINITY;
    for r in references(&mut rng, steps, hold) {
        let v = c.step(&x, &r.map(|v| amp * v));
        for j in 0..OUT {
            let f = TRIM_ROTOR[j] + v[j];
            worst = worst.max(F_MIN[j] - f).max(f - F_MAX[j]);
        }
        x = plant_step(&x, &wrench(&v, &[true; OUT], &[0.0; OUT]));
    }
    worst
}

/// Command shaping keeps what the reference asks for inside the thrust ranges: the
/// frozen controller with its reference rate-limited to RATE_LIMIT never leaves
/// [F_MIN, F_MAX] on reference steps of up to 1 (m, rad) in every channel, on the linear
/// plant without limits and without the allocation; unshaped, the same steps leave them.
#[test]
fn shaped_reference_stays_within_the_thrust_ranges() {
    let frozen = Gains {
        allocate: false,
        ..Gains::ZERO
    };
    for seed in 1..=3 {
        let shaped = thrust_excursion(frozen, seed, 30.0, 1.0);
        assert!(shaped <= 0.0, "seed {seed}: shaped, {shaped} N outside");
        let raw = thrust_excursion(
            Gains {
                shape: false,
                ..frozen
            },
            seed,
            30.0,
            1.0,
        );
        assert!(raw > 1.0, "seed {seed}: unshaped only {raw} N outside");
    }
}

{% include "common/allocate_test.rs" %}
{%- else %}
/// The wrench is the command itself.
fn wrench(v: &[f64; OUT], _working: &[bool; OUT], _stuck: &[f64; OUT]) -> [f64; M] {
    *v
}
{%- endif %}

fn plant_step(x: &[f64; N], u: &[f64; M]) -> [f64; N] {
    let mut next = [0.0; N];
    for i in 0..N {
        next[i] = (0..N).map(|j| PLANT_AD[i][j] * x[j]).sum::<f64>()
            + (0..M).map(|j| PLANT_BD[i][j] * u[j]).sum::<f64>();
    }
    next
}

/// W_c from the baked realisation (the identity without a compensator).
struct Compensator(Vec<f64>);

impl Compensator {
    fn new() -> Self {
        Compensator(vec![0.0; NC])
    }

    #[allow(unused_mut, clippy::let_and_return)]
    fn step(&mut self, u: &[f64; M]) -> [f64; M] {
        let mut y = *u;
{%- if compensator %}
        let z = self.0.clone();
        for i in 0..M {
            y[i] = (0..NC).map(|j| COMP_C[i][j] * z[j]).sum::<f64>()
                + (0..M).map(|j| COMP_D[i][j] * u[j]).sum::<f64>();
        }
        for i in 0..NC {
            self.0[i] = (0..NC).map(|j| COMP_AD[i][j] * z[j]).sum::<f64>()
                + (0..M).map(|j| COMP_BD[i][j] * u[j]).sum::<f64>();
        }
{%- endif %}
        y
    }
}

#[test]
fn step_never_panics_and_holds_on_non_finite_input() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..50 {
        let mut c = Controller::new();
        for _ in 0..200 {
            let x: [f64; N] = core::array::from_fn(|_| rng.wild());
            let r: [f64; M] = core::array::from_fn(|_| rng.wild());
            let before = c.last_command();
            let u = c.step(&x, &r);
            assert!(u.iter().all(|v| v.is_finite()), "command not finite: {u:?}");
            let bad = x.iter().chain(&r).any(|v| !v.is_finite());
            if bad {
                assert!(c.fault(), "non-finite input must raise the flag");
                assert_eq!(u, before, "non-finite input must hold the last command");
            }
        }
    }
}

#[test]
fn reset_restores_the_initial_state() {
    let mut c = Controller::new();
    c.step(&[0.1; N], &[0.2; M]);
    c.step(&[f64::NAN; N], &[0.0; M]);
    c.reset();
    assert_eq!(c, Controller::new());
}

#[test]
fn frozen_controller_is_the_nominal_law() {
    let mut rng = Rng(7);
    let mut c = Controller::with_gains(FROZEN);
    let mut reference_compensator = Compensator::new();
    for _ in 0..100 {
        let x: [f64; N] = core::array::from_fn(|_| rng.unit());
        let r: [f64; M] = core::array::from_fn(|_| rng.unit());
        let v = c.step(&x, &r);
        let (u, omega) = (c.signals().u, c.signals().omega);
        assert_eq!(&omega[..N], &x[..], "omega starts with x");
        let scaled: [f64; M] = core::array::from_fn(|i| r[i] * R_SCALE[i]);
        assert_eq!(
            &omega[N + NC..N + NC + M],
            &scaled[..],
            "then x_c, then diag(a^k) r"
        );
        assert_eq!(omega[P - 1], 1.0, "and ends with 1");
        for i in 0..M {
            let expect: f64 = (0..P).map(|j| THETA_T0[i][j] * omega[j]).sum();
            assert!(
                (u[i] - expect).abs() <= 1e-9 * (1.0 + expect.abs()),
                "u[{i}] = {} vs {expect}",
                u[i]
            );
        }
        // The command delivers W_c[u] exactly through the healthy rotors.
        let w = wrench(&v, &[true; OUT], &[0.0; OUT]);
        let applied = reference_compensator.step(&u);
        for i in 0..M {
            assert!(
                (w[i] - applied[i]).abs() <= 1e-9 * (1.0 + applied[i].abs()),
                "wrench {w:?} vs {applied:?}"
            );
        }
        assert_eq!(
            c.theta_t(),
            &THETA_T0,
            "zero gains must freeze the estimates"
        );
    }
}

/// Largest |y − y_m| over a run of the closed loop from rest.
fn tracking_error(gains: Gains, seed: u64, seconds: f64) -> f64 {
    let mut rng = Rng(seed);
    let steps = (seconds / SAMPLE_TIME) as usize;
    let hold = (5.0 / SAMPLE_TIME) as usize;
    let mut c = Controller::with_gains(gains);
    let mut model = Reference([[0.0; K]; M]);
    let mut x = [0.0; N];
    let mut worst: f64 = 0.0;
    for r in references(&mut rng, steps, hold) {
        let y = output(&x);
        let y_m = model.step(&r);
        let u = c.step(&x, &r);
        assert!(!c.fault());
        worst = (0..M).map(|i| (y[i] - y_m[i]).abs()).fold(worst, f64::max);
        x = plant_step(&x, &wrench(&u, &[true; OUT], &[0.0; OUT]));
    }
    worst
}

/// The continuous loop equals W_m exactly (checked by the generator); sampling the
/// state feedback and the reference model separately leaves a mismatch of order
/// a·T (the reference model's bandwidth times the sample time), here bounded by
/// 5·a·T for references of size ≤ 1. Measured at 1 kHz: about 0.1·T at a = 1 (quad),
/// 0.2–0.35·a·T at a = 8 (hexa, octo).
#[test]
fn nominal_loop_tracks_the_reference_model() {
    for seed in 1..=5 {
        let worst = tracking_error(FROZEN, seed, 30.0);
        assert!(
            worst < TRACKING_BOUND,
            "seed {seed}: |y - y_m| reached {worst}"
        );
    }
}

/// 5·a·T (see above).
const TRACKING_BOUND: f64 = 5.0 * SHIFT * SAMPLE_TIME;

/// The defaults for the linear plant, which has no motors: the saturation-aware error
/// would model clipping that this plant does not do, and the allocation would keep
/// thrust ranges it does not have.
const LINEAR: Gains = Gains {
    saturation_aware: false,
    allocate: false,
    shape: false,
    ..Gains::DEFAULT
};

/// The nominal law (6.12) for the linear plant: nothing adapts, nothing allocated.
const FROZEN: Gains = Gains {
    allocate: false,
    shape: false,
    ..Gains::ZERO
};

/// With adaptation on and Θ(0) = Θ*, the law reacts to the sampling mismatch but
/// tracking stays within the same 5·a·T: at 1 kHz, gains 1, the mismatch does not
/// destabilise it. Measured: under 2·T at a = 1 (quad); 0.3–0.5·a·T at a = 8 (hexa,
/// octo). Not so at gains 3 and 10 with a = 8: 19·a·T, and a divergence (hexa).
#[test]
fn adaptive_loop_tracks_the_reference_model() {
    for seed in 1..=3 {
        let worst = tracking_error(LINEAR, seed, 30.0);
        assert!(
            worst < TRACKING_BOUND,
            "seed {seed}: |y - y_m| reached {worst}"
        );
    }
}

/// The law straight from (7.48)–(7.58) with dynamic matrices and plain indices,
/// independent of the controller's fixed-size iterator code.
struct ReferenceLaw {
    gains: Gains,
    theta_t: Vec<Vec<f64>>,
    theta_l: Vec<Vec<f64>>,
    psi: Vec<Vec<f64>>,
    ref_z: Vec<Vec<f64>>,
    ebar_z: Vec<Vec<f64>>,
    zeta_z: Vec<Vec<f64>>,
    hu_z: Vec<Vec<f64>>,
    steps: u64,
    compensator: Compensator,
}

fn rows<const R: usize, const C: usize>(a: &[[f64; C]; R]) -> Vec<Vec<f64>> {
    a.iter().map(|r| r.to_vec()).collect()
}

fn mv(a: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    a.iter()
        .map(|row| (0..v.len()).map(|j| row[j] * v[j]).sum())
        .collect()
}

fn filt(
    ad: &[[f64; K]; K],
    bd: &[f64; K],
    cd: &[f64; K],
    dd: f64,
    z: &mut Vec<f64>,
    u: f64,
) -> f64 {
    let y = (0..K).map(|j| cd[j] * z[j]).sum::<f64>() + dd * u;
    let next: Vec<f64> = (0..K)
        .map(|i| (0..K).map(|j| ad[i][j] * z[j]).sum::<f64>() + bd[i] * u)
        .collect();
    *z = next;
    y
}

impl ReferenceLaw {
    fn new(gains: Gains) -> Self {
        ReferenceLaw {
            gains,
            theta_t: rows(&THETA_T0),
            theta_l: rows(&THETA_L0),
            psi: rows(&PSI0),
            ref_z: vec![vec![0.0; K]; M],
            ebar_z: vec![vec![0.0; K]; M],
            zeta_z: vec![vec![0.0; K]; P],
            hu_z: vec![vec![0.0; K]; M],
            steps: 0,
            compensator: Compensator::new(),
        }
    }

    fn step(&mut self, x: &[f64; N], r: &[f64; M]) -> Vec<f64> {
        let r = &core::array::from_fn::<f64, M, _>(|i| r[i] * R_SCALE[i]);
        let t = self.steps as f64 * SAMPLE_TIME;
        self.steps += 1;
        let beta = BASIS_FREQ
            .iter()
            .flat_map(|w| [(w * t).sin(), (w * t).cos()]);
        let xc = self.compensator.0.clone();
        let omega: Vec<f64> = x
            .iter()
            .chain(&xc)
            .chain(r)
            .copied()
            .chain(beta)
            .chain([1.0])
            .collect();
        let y = mv(&rows(&PLANT_C), x);
        let mut e = [0.0; M];
        let mut e_bar = [0.0; M];
        for i in 0..M {
            let y_m = filt(
                &REF_AD[i],
                &REF_BD[i],
                &REF_CD[i],
                REF_DD[i],
                &mut self.ref_z[i],
                r[i],
            );
            e[i] = y[i] - y_m;
            e_bar[i] = filt(
                &EBAR_AD[i],
                &EBAR_BD[i],
                &EBAR_CD[i],
                EBAR_DD[i],
                &mut self.ebar_z[i],
                e[i],
            );
        }
        let zeta: Vec<f64> = (0..P)
            .map(|j| filt(&H_AD, &H_BD, &H_CD, H_DD, &mut self.zeta_z[j], omega[j]))
            .collect();
        let u = mv(&self.theta_t, &omega);
        let h_u: Vec<f64> = (0..M)
            .map(|i| filt(&H_AD, &H_BD, &H_CD, H_DD, &mut self.hu_z[i], u[i]))
            .collect();
        let theta_zeta = mv(&self.theta_t, &zeta);
        let xi: Vec<f64> = (0..M).map(|i| theta_zeta[i] - h_u[i]).collect();
        let (l_e, p_xi) = (mv(&self.theta_l, &e_bar), mv(&self.psi, &xi));
        let eps: Vec<f64> = (0..M).map(|i| e_bar[i] + l_e[i] + p_xi[i]).collect();
        let mut m2 =
            1.0 + zeta.iter().map(|v| v * v).sum::<f64>() + xi.iter().map(|v| v * v).sum::<f64>();
        for i in 1..M {
            m2 += (0..i).map(|j| e_bar[j] * e_bar[j]).sum::<f64>();
        }
        let t = SAMPLE_TIME / m2;
        for i in 0..M {
            for j in 0..i {
                self.theta_l[i][j] -= t * self.gains.l * eps[i] * e_bar[j];
            }
            for j in 0..P {
                self.theta_t[i][j] -= t * self.gains.theta * DS[i] * eps[i] * zeta[j];
            }
            for j in 0..M {
                self.psi[i][j] -= t * self.gains.psi * eps[i] * xi[j];
            }
        }
        let u: [f64; M] = core::array::from_fn(|i| u[i]);
        self.compensator.step(&u);
        u.to_vec()
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

/// step() equals the reference law within 1e-9 relative for random states,
/// references, gains and step counts; so do the estimates afterwards.
#[test]
fn step_equals_the_reference_law() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for case in 0..40 {
        let g = 1.0 + 50.0 * (rng.unit() + 1.0);
        let gains = Gains {
            theta: g,
            l: g * (rng.unit() + 1.0),
            psi: g * (rng.unit() + 1.0),
            ..Gains::UNMODIFIED
        };
        let mut c = Controller::with_gains(gains);
        let mut reference = ReferenceLaw::new(gains);
        let steps = 1 + (rng.next() % 300) as usize;
        for k in 0..steps {
            let x: [f64; N] = core::array::from_fn(|_| rng.unit());
            let r: [f64; M] = core::array::from_fn(|_| rng.unit());
            c.step(&x, &r);
            let (u, v) = (c.signals().u, reference.step(&x, &r));
            assert!(
                (0..M).all(|i| close(u[i], v[i])),
                "case {case}, step {k}: {u:?} vs {v:?}"
            );
        }
        let est = c.theta_t().iter().zip(&reference.theta_t);
        assert!(
            est.flat_map(|(a, b)| a.iter().zip(b))
                .all(|(a, b)| close(*a, *b)),
            "case {case}: Theta"
        );
        let l = c.theta_l().iter().zip(&reference.theta_l);
        assert!(
            l.flat_map(|(a, b)| a.iter().zip(b))
                .all(|(a, b)| close(*a, *b)),
            "case {case}: theta_i"
        );
        let p = c.psi().iter().zip(&reference.psi);
        assert!(
            p.flat_map(|(a, b)| a.iter().zip(b))
                .all(|(a, b)| close(*a, *b)),
            "case {case}: Psi"
        );
        assert!(c.theta_t() != &THETA_T0, "case {case}: the law must adapt");
    }
}

/// Projection keeps θ_l and Ψ in their boxes (Ψ's diagonal on the side of D_s) and Θᵀ in
/// its S-ball, however hard the law is driven (radii 0: the estimates stay at Θ(0)).
#[test]
fn projection_holds_the_convex_set() {
    let mut rng = Rng(99);
    let mut c = Controller::with_gains(Gains {
        theta: 50.0,
        l: 50.0,
        psi: 50.0,
        projection: true,
        ..Gains::UNMODIFIED
    });
    for _ in 0..2000 {
        let x: [f64; N] = core::array::from_fn(|_| 5.0 * rng.unit());
        let r: [f64; M] = core::array::from_fn(|_| 5.0 * rng.unit());
        c.step(&x, &r);
    }
    let gap = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let tol = 1e-9 * (1.0 + RADII[2]);
    assert!(gap(c.theta_l().as_flattened(), THETA_L0.as_flattened()) <= RADII[0] + tol);
    assert!(gap(c.psi().as_flattened(), PSI0.as_flattened()) <= RADII[1] + tol);
    for i in 0..M {
        assert!(
            c.psi()[i][i] * DS[i] >= 0.0,
            "Psi[{i}][{i}] crossed the sign of D_s"
        );
    }
    let mut n2 = 0.0;
    for j in 0..P {
        let x: Vec<f64> = (0..M).map(|i| c.theta_t()[i][j] - THETA_T0[i][j]).collect();
        n2 += (0..M)
            .map(|i| x[i] * (0..M).map(|k| S_LDS[i][k] * x[k]).sum::<f64>())
            .sum::<f64>();
    }
    assert!(
        n2.sqrt() <= RADII[2] + tol,
        "Theta left its S-ball: {} > {}",
        n2.sqrt(),
        RADII[2]
    );
    let moved = gap(c.theta_t().as_flattened(), THETA_T0.as_flattened());
    assert_eq!(
        moved > 0.0,
        RADII[2] > 0.0,
        "the law adapts exactly when the ball is not a point"
    );
}

/// The `no_std` square root of the projection agrees with std's.
#[test]
fn sqrt_matches_std() {
    let mut rng = Rng(5);
    for _ in 0..10_000 {
        let x = 10f64.powf(300.0 * rng.unit()) * (1.5 + rng.unit());
        let (got, want) = (sqrt(x), x.sqrt());
        assert!(
            (got - want).abs() <= 4.0 * f64::EPSILON * want,
            "sqrt({x}) = {got}, not {want}"
        );
    }
    assert_eq!(sqrt(0.0), 0.0);
    assert!(sqrt(-1.0).is_nan() && sqrt(f64::NAN).is_nan());
}
{%- if modified %}

/// The random-reference test that makes the unmodified law diverge at gains 3 and 10
/// (measured on hexa NNPPNP at a = 8: |y − y_m| of metres, then non-finite): with the
/// robust defaults gains up to 10 stay within the nominal loop's 5·a·T.
#[test]
fn robust_defaults_stay_bounded_at_high_gain() {
    for g in [1.0, 3.0, 10.0] {
        for seed in 1..=3 {
            let gains = Gains {
                theta: g,
                l: g,
                psi: g,
                ..LINEAR
            };
            let worst = tracking_error(gains, seed, 30.0);
            assert!(
                worst < TRACKING_BOUND,
                "gain {g}, seed {seed}: |y - y_m| reached {worst}"
            );
        }
    }
}
{%- endif %}
{%- if rotors %}

/// C_a (I − σ) C_d is invertible for every baked pattern (Prop. 4, (9.14)), here
/// re-checked in f64 by Gaussian elimination with partial pivoting.
#[test]
fn distributor_serves_every_compensable_pattern() {
    for (k, failed) in COMPENSABLE.iter().enumerate() {
        let mut a = [[0.0; M]; M];
        for i in 0..M {
            for j in 0..M {
                a[i][j] = (0..OUT)
                    .filter(|&r| !failed[r])
                    .map(|r| CA[i][r] * CD[r][j])
                    .sum();
            }
        }
        let mut det = 1.0;
        for col in 0..M {
            let p = (col..M)
                .max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))
                .unwrap();
            a.swap(col, p);
            det *= a[col][col];
            assert!(a[col][col].abs() > 1e-9, "pattern {k}: singular");
            for row in col + 1..M {
                let f = a[row][col] / a[col][col];
                for j in col..M {
                    a[row][j] -= f * a[col][j];
                }
            }
        }
        assert!(
            det.is_finite() && det.abs() > 1e-9,
            "pattern {k}: det {det}"
        );
    }
}

/// Largest |y − y_m| over the last `tail` seconds of a run in which a random
/// compensable pattern fails at a random time, each failed rotor stuck at a
/// random thrust deviation (lock-in-place, (3.50)).
fn error_after_failure(gains: Gains, failures: usize, seed: u64, seconds: f64, tail: f64) -> f64 {
    let mut rng = Rng(seed);
    let steps = (seconds / SAMPLE_TIME) as usize;
    let singles: Vec<&[bool; OUT]> = COMPENSABLE
        .iter()
        .filter(|p| p.iter().filter(|f| **f).count() == failures)
        .collect();
    let failed = *singles[(rng.next() as usize) % singles.len()];
    let at = ((2.0 + 3.0 * (rng.unit() + 1.0)) / SAMPLE_TIME) as usize;
    let stuck: [f64; OUT] = core::array::from_fn(|_| STUCK * rng.unit());
    let mut working = [true; OUT];
    let mut c = Controller::with_gains(gains);
    let mut model = Reference([[0.0; K]; M]);
    let mut x = [0.0; N];
    let mut worst: f64 = 0.0;
    let r = [0.2, -0.2, 0.3, 0.1];
    for k in 0..steps {
        if k == at {
            for j in 0..OUT {
                working[j] = !failed[j];
            }
        }
        let y = output(&x);
        let y_m = model.step(&r);
        let v = c.step(&x, &r);
        assert!(!c.fault(), "seed {seed}: the controller rejected a step");
        if k as f64 * SAMPLE_TIME >= seconds - tail {
            worst = (0..M).map(|i| (y[i] - y_m[i]).abs()).fold(worst, f64::max);
        }
        x = plant_step(&x, &wrench(&v, &working, &stuck));
        assert!(
            x.iter().all(|v| v.abs() < 1e3),
            "seed {seed}: the state left |x| < 1e3"
        );
    }
    worst
}

/// Under a random single-rotor compensable failure the adaptive loop keeps the
/// signals bounded and takes out most of the offset the frozen nominal controller
/// is left with. Measured at 1 kHz over 1000 s (seeds 1–4, last 20 s): with the
/// shipped `--pole 8` and gains 1 the frozen loop ends 0.2–8.5 mm off and the
/// adaptive one at 2e-7 of that (hexa NNPPNP and octo NNPPNNPP alike); with the
/// text's poles at −1, 25–41 m and 0.005–0.18 of that after transients of tens of
/// metres. Not asserted, because measured otherwise: at poles −1, gains of 3
/// diverge (hexa) and some double failures diverge (octo NNPPNNPP) — the law has no
/// robustness modification beyond the optional projection.
#[test]
fn adaptive_loop_recovers_from_a_compensable_failure() {
    for seed in 1..=4 {
        let adaptive = error_after_failure(Gains::DEFAULT, 1, seed, 1000.0, 20.0);
        let frozen = error_after_failure(Gains::ZERO, 1, seed, 1000.0, 20.0);
        // The dead zone stops adaptation once |ε|/m ≤ d₀: below that the law does not act.
        assert!(
            adaptive < 0.5 * frozen || adaptive < 2.0 * DEAD_ZONE,
            "seed {seed}: adaptive {adaptive} vs frozen {frozen}"
        );
    }
}

/// Lock-in-place values: up to STUCK newtons from the rotor's trim thrust.
const STUCK: f64 = 0.05;

/// Largest |y − y_m| over random reference steps of `amp` on the plant with the motors'
/// limits (None when the state leaves |x| < 1e3).
fn clipped_tracking(gains: Gains, seed: u64, seconds: f64, amp: f64) -> Option<f64> {
    let mut rng = Rng(seed);
    let steps = (seconds / SAMPLE_TIME) as usize;
    let hold = (5.0 / SAMPLE_TIME) as usize;
    let mut c = Controller::with_gains(gains);
    let mut model = Reference([[0.0; K]; M]);
    let mut x = [0.0; N];
    let mut worst: f64 = 0.0;
    for r in references(&mut rng, steps, hold) {
        let r = r.map(|v| amp * v);
        let (y, y_m) = (output(&x), model.step(&r));
        let v = c.step(&x, &r);
        worst = (0..M).map(|i| (y[i] - y_m[i]).abs()).fold(worst, f64::max);
        x = plant_step(&x, &wrench_clipped(&v));
        if c.fault() || !x.iter().all(|v| v.abs() < 1e3) {
            return None;
        }
    }
    Some(worst)
}

/// Reference steps of 0.3 saturate these motors (thrust limits of the model) several
/// per cent of the time. The saturation-aware robust law at gain 1000 stays bounded and
/// within the frozen controller's error (the clipped part of the command is no parameter
/// error, so it does not adapt on it); the unmodified law at gain 1000 winds up: measured,
/// it doubles the frozen error for some seed, and at 10000 diverges for every seed (hexa
/// NNPPNP at T/W 5/2; the balanced rows all adapt at the slowest row's rate, so below
/// gain 100 neither law winds up here). The robust and frozen loops allocate (the error
/// reads the allocated thrusts) but do not shape the reference: shaped, these steps
/// would hardly saturate.
#[test]
fn saturation_aware_law_does_not_wind_up() {
    let high = |g: Gains| Gains {
        theta: 1000.0,
        l: 1000.0,
        psi: 1000.0,
        ..g
    };
    let unshaped = |g: Gains| Gains { shape: false, ..g };
    let mut wound_up = false;
    for seed in 1..=3 {
        let frozen = clipped_tracking(unshaped(Gains::ZERO), seed, 30.0, 0.3)
            .expect("the frozen loop stays bounded");
        let robust = clipped_tracking(high(unshaped(Gains::DEFAULT)), seed, 30.0, 0.3);
        assert!(
            robust.is_some_and(|e| e <= 1.5 * frozen + TRACKING_BOUND),
            "seed {seed}: robust {robust:?} vs frozen {frozen}"
        );
        let plain = clipped_tracking(high(Gains::UNMODIFIED), seed, 30.0, 0.3);
        wound_up |= plain.is_none_or(|e| e > 2.0 * frozen);
    }
    assert!(
        wound_up,
        "the unmodified law never wound up: the test has no teeth here"
    );
}
{%- endif %}

