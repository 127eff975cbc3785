{{ banner }}
//! The generated controller against simulations built here from the baked matrices:
//! never panics on random or non-finite inputs, reproduces the nominal discrete closed
//! loop exactly, and tracks the reference model W_m on the ZOH-discretised plant.

// The simulations and the reference law index on purpose: independent of the iterators.
#![allow(clippy::needless_range_loop)]

use {{ lib }}::constants::*;
use {{ lib }}::{Controller, Gains};

/// xorshift64*: reproducible randomness without dependencies.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Uniform in [-1, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// Mostly ordinary values, sometimes huge, NaN or infinite.
    fn wild(&mut self) -> f64 {
        match self.next() % 16 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 1e300 * self.unit(),
            4 => f64::MIN_POSITIVE * self.unit(),
            _ => 10.0 * self.unit(),
        }
    }
}

fn plant_step(x: &[f64; N], u: &[f64; M]) -> [f64; N] {
    let mut next = [0.0; N];
    for i in 0..N {
        next[i] = (0..N).map(|j| PLANT_AD[i][j] * x[j]).sum::<f64>()
            + (0..M).map(|j| PLANT_BD[i][j] * u[j]).sum::<f64>();
    }
    next
}

fn output(x: &[f64; N]) -> [f64; M] {
    let mut y = [0.0; M];
    for i in 0..M {
        y[i] = (0..N).map(|j| PLANT_C[i][j] * x[j]).sum();
    }
    y
}

/// W_m[r] from the baked realisation, written independently of the controller.
struct Reference([[f64; K]; M]);

impl Reference {
    fn step(&mut self, r: &[f64; M]) -> [f64; M] {
        let mut y = [0.0; M];
        for c in 0..M {
            let z = self.0[c];
            y[c] = (0..K).map(|j| REF_CD[c][j] * z[j]).sum::<f64>() + REF_DD[c] * r[c];
            for i in 0..K {
                self.0[c][i] =
                    (0..K).map(|j| REF_AD[c][i][j] * z[j]).sum::<f64>() + REF_BD[c][i] * r[c];
            }
        }
        y
    }
}

/// A piecewise-constant random reference, held for `hold` samples.
fn references(rng: &mut Rng, steps: usize, hold: usize) -> Vec<[f64; M]> {
    let mut r = [0.0; M];
    (0..steps)
        .map(|k| {
            if k % hold == 0 {
                r = core::array::from_fn(|_| rng.unit());
            }
            r
        })
        .collect()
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
    let mut c = Controller::with_gains(Gains::ZERO);
    for _ in 0..100 {
        let x: [f64; N] = core::array::from_fn(|_| rng.unit());
        let r: [f64; M] = core::array::from_fn(|_| rng.unit());
        let u = c.step(&x, &r);
        for i in 0..M {
            let expect: f64 = (0..N).map(|j| THETA_T0[i][j] * x[j]).sum::<f64>()
                + (0..M).map(|j| THETA_T0[i][N + j] * r[j]).sum::<f64>()
                + THETA_T0[i][N + M];
            assert!(
                (u[i] - expect).abs() <= 1e-9 * (1.0 + expect.abs()),
                "u[{i}] = {} vs {expect}",
                u[i]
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
        x = plant_step(&x, &u);
    }
    worst
}

/// The continuous loop equals W_m exactly (checked by the generator); sampling the
/// state feedback and the reference model separately leaves an O(T) mismatch, here
/// bounded by 2·T for references of size ≤ 1 (observed about 0.1·T at 1 kHz).
#[test]
fn nominal_loop_tracks_the_reference_model() {
    for seed in 1..=5 {
        let worst = tracking_error(Gains::ZERO, seed, 30.0);
        assert!(
            worst < 2.0 * SAMPLE_TIME,
            "seed {seed}: |y - y_m| reached {worst}"
        );
    }
}

/// With adaptation on and Θ(0) = Θ*, the estimates stay near Θ* and tracking stays
/// within the same bound; at 1 kHz the sampling mismatch does not destabilise the law.
#[test]
fn adaptive_loop_tracks_the_reference_model() {
    for seed in 1..=3 {
        let worst = tracking_error(Gains::DEFAULT, seed, 30.0);
        assert!(
            worst < 2.0 * SAMPLE_TIME,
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
        }
    }

    fn step(&mut self, x: &[f64; N], r: &[f64; M]) -> Vec<f64> {
        let omega: Vec<f64> = x.iter().chain(r).copied().chain([1.0]).collect();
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
        u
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
        };
        let mut c = Controller::with_gains(gains);
        let mut reference = ReferenceLaw::new(gains);
        let steps = 1 + (rng.next() % 300) as usize;
        for k in 0..steps {
            let x: [f64; N] = core::array::from_fn(|_| rng.unit());
            let r: [f64; M] = core::array::from_fn(|_| rng.unit());
            let (u, v) = (c.step(&x, &r), reference.step(&x, &r));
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
