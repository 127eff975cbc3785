//! Issue #14, item 5: rotorproof's exact failure analysis against a plain-f64
//! ACAI of the same patterns (Du, Quan & Cai; the same algorithm as
//! benches/acai_numpy.py, no exact arithmetic), both measured by criterion in
//! the same run, and the ratio exact/float printed after each pair:
//!
//! - octo NNPPNNPP (models/octo-nnppnnpp.json) to 4 failures;
//! - models/bench/irregular-10.json to 3 failures;
//! - models/bench/irregular-16.json at the default depth n − 4 (sample size 10);
//! - `search` hexa and octo at K = 2 (rotorproof_arrangements, one
//!   representative per symmetry class) against the float analysis of all 2^n
//!   spin strings.
//!
//! Before timing, each case asserts once that the float verdict counts equal
//! rotorproof's (for the searches: every class representative's counts).
//! `cargo bench --bench scale [-- FILTER]`; the ratio is printed when both
//! sides of a pair ran (it is the mean time per iteration criterion measured,
//! warm-up included). The 16-rotor case takes 11 exact runs (flat sampling);
//! `cargo bench --bench scale -- --test irregular-16` runs each side once. Whole-process figures and the growth table: benches/scale.py.

use criterion::{Bencher, Criterion, SamplingMode, criterion_group, criterion_main};
use rotorproof_airframe::{Airframe, Spin, builtin, parse_model};
use rotorproof_arrangements::{Group, Objective, search, spins_key};
use rotorproof_failures::analyze;
use rotorproof_field::OrderedField;
use std::cell::Cell;
use std::hint::black_box;
use std::time::{Duration, Instant};

/// Plain-f64 ACAI: what a float tool computes for the same patterns.
mod float {
    use super::*;

    /// Values within EPS (relative to m·g for wrenches) count as zero, as in
    /// acai_numpy.py: a regular frame's exact zeros come out as 1e-17.
    const EPS: f64 = 1e-9;

    pub struct Frame {
        pub n: usize,
        force: Vec<[f64; 3]>,
        cross: Vec<[f64; 3]>,
        c_m: Vec<f64>,
        lo: Vec<f64>,
        hi: Vec<f64>,
        limited: bool,
        weight: f64,
    }

    #[derive(Clone, Copy, Debug)]
    pub struct Verdict {
        pub failed: u32,
        pub compensable: bool,
        pub unlimited: bool,
        pub acai: f64,
        pub threshold: Option<f64>,
    }

    impl Frame {
        /// The airframe's geometry and motors in doubles (the spins are given
        /// to [`Frame::effectiveness`]).
        pub fn of(a: &Airframe) -> Frame {
            let f = |r: &rotorproof_airframe::Rotor| r.thrust_dir.clone().map(|x| x.to_f64());
            let force: Vec<[f64; 3]> = a.rotors.iter().map(f).collect();
            let cross = a
                .rotors
                .iter()
                .zip(&force)
                .map(|(r, n)| {
                    let p = [r.x.to_f64(), r.y.to_f64(), r.z.to_f64()];
                    [
                        p[1] * n[2] - p[2] * n[1],
                        p[2] * n[0] - p[0] * n[2],
                        p[0] * n[1] - p[1] * n[0],
                    ]
                })
                .collect();
            let limited = a.rotors.iter().all(|r| r.f_max.is_some());
            Frame {
                n: a.rotor_count(),
                force,
                cross,
                c_m: a.rotors.iter().map(|r| r.c_m.to_f64()).collect(),
                lo: a
                    .rotors
                    .iter()
                    .map(|r| if limited { r.f_min.to_f64() } else { 0.0 })
                    .collect(),
                hi: a
                    .rotors
                    .iter()
                    .map(|r| r.f_max.as_ref().map_or(1.0, |h| h.to_f64()))
                    .collect(),
                limited,
                weight: (a.mass.clone() * a.g.clone()).to_f64(),
            }
        }

        /// C_a by columns: (F_z, T_x, T_y, T_z) per unit thrust, yaw sign −1 for P.
        pub fn effectiveness(&self, spins: &[Spin]) -> Vec<[f64; 4]> {
            (0..self.n)
                .map(|j| {
                    let k = self.c_m[j] * spins[j].yaw_sign() as f64;
                    let (n, c) = (self.force[j], self.cross[j]);
                    [n[2], c[0] + k * n[0], c[1] + k * n[1], c[2] + k * n[2]]
                })
                .collect()
        }

        /// Every pattern of up to `max_failures` failed rotors, by size, each
        /// size in increasing order of the failed set's bit mask.
        pub fn analyze(&self, ca: &[[f64; 4]], max_failures: usize) -> Vec<Verdict> {
            let mut out = Vec::new();
            for k in 0..=max_failures {
                let mut masks: Vec<u32> = (0..1u32 << self.n)
                    .filter(|m| m.count_ones() as usize == k)
                    .collect();
                masks.sort_unstable();
                out.extend(masks.into_iter().map(|m| self.pattern(ca, m)));
            }
            out
        }

        fn pattern(&self, ca: &[[f64; 4]], failed: u32) -> Verdict {
            let w: Vec<usize> = (0..self.n).filter(|j| failed >> j & 1 == 0).collect();
            let mut rank4 = false;
            let mut unlimited = true;
            let mut acai = f64::INFINITY;
            let mut scale: f64 = 0.0;
            let norm = |v: &[f64; 4]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
            for (ai, &i) in w.iter().enumerate() {
                for (bj, &j) in w.iter().enumerate().skip(ai + 1) {
                    for &l in &w[bj + 1..] {
                        let mut xi = normal(&ca[i], &ca[j], &ca[l]);
                        let size = norm(&xi);
                        if size <= EPS * norm(&ca[i]) * norm(&ca[j]) * norm(&ca[l]) {
                            continue;
                        }
                        xi.iter_mut().for_each(|x| *x /= size);
                        let (mut up, mut down, mut pos, mut neg) = (0.0, 0.0, false, false);
                        for &r in &w {
                            let mut d: f64 = (0..4).map(|t| xi[t] * ca[r][t]).sum();
                            if d.abs() < EPS {
                                d = 0.0;
                            }
                            let (a, b) = (d * self.lo[r], d * self.hi[r]);
                            up += a.max(b);
                            down -= a.min(b);
                            let reverses = self.lo[r] < 0.0;
                            pos |= d > 0.0 || (d < 0.0 && reverses);
                            neg |= d < 0.0 || (d > 0.0 && reverses);
                        }
                        rank4 |= pos || neg;
                        let mut b = xi[0] * self.weight;
                        if b.abs() < EPS * self.weight {
                            b = 0.0;
                        }
                        unlimited &= if b > 0.0 {
                            pos
                        } else if b < 0.0 {
                            neg
                        } else {
                            pos && neg
                        };
                        if self.limited {
                            acai = acai.min(up - b).min(b + down);
                        } else if pos && !neg {
                            acai = acai.min(b);
                        } else if neg && !pos {
                            acai = acai.min(-b);
                        }
                        if b > 0.0 {
                            scale = scale.max(b / up);
                        } else if b < 0.0 {
                            scale = scale.max(-b / down);
                        }
                    }
                }
            }
            if !rank4 {
                return Verdict {
                    failed,
                    compensable: false,
                    unlimited: false,
                    acai: 0.0,
                    threshold: None,
                };
            }
            let acai = if acai.is_finite() { acai } else { 0.0 };
            let top = self.hi.iter().cloned().fold(0.0, f64::max);
            Verdict {
                failed,
                compensable: acai > EPS * self.weight && (unlimited || self.limited),
                unlimited,
                acai,
                threshold: unlimited.then(|| scale * self.n as f64 * top / self.weight),
            }
        }
    }

    /// ξ with ξ·v = det[v a b c] (cofactors along the first column).
    fn normal(a: &[f64; 4], b: &[f64; 4], c: &[f64; 4]) -> [f64; 4] {
        let det = |i: usize, j: usize, l: usize| {
            a[i] * (b[j] * c[l] - b[l] * c[j]) - a[j] * (b[i] * c[l] - b[l] * c[i])
                + a[l] * (b[i] * c[j] - b[j] * c[i])
        };
        [det(1, 2, 3), -det(0, 2, 3), det(0, 1, 3), -det(0, 1, 2)]
    }

    /// Entry k: [compensable, analysed].
    pub fn tallies(v: &[Verdict], max_failures: usize) -> Vec<[usize; 2]> {
        let mut t = vec![[0, 0]; max_failures + 1];
        for x in v {
            let k = x.failed.count_ones() as usize;
            t[k][0] += usize::from(x.compensable);
            t[k][1] += 1;
        }
        t
    }

    /// The survival thresholds (`None`: never), as `FailureAnalysis::survival`.
    pub fn thresholds(v: &[Verdict], max_failures: usize) -> Vec<Option<f64>> {
        let mut worst = Some(0.0f64);
        (0..=max_failures)
            .map(|k| {
                for x in v.iter().filter(|x| x.failed.count_ones() as usize == k) {
                    worst = match (worst, x.threshold) {
                        (Some(a), Some(t)) if x.unlimited => Some(a.max(t)),
                        _ => None,
                    };
                }
                worst
            })
            .collect()
    }

    /// Counts and thresholds of every one of the 2^n spin strings (key bit
    /// n−1−i is rotor i + 1, 1 for P, as in rotorproof_arrangements).
    pub type Metrics = (Vec<[usize; 2]>, Vec<Option<f64>>);

    pub fn search(frame: &Frame, max_failures: usize) -> Vec<Metrics> {
        let n = frame.n;
        (0..1u32 << n)
            .map(|key| {
                let spins: Vec<Spin> = (0..n)
                    .map(|i| {
                        if key >> (n - 1 - i) & 1 == 1 {
                            Spin::P
                        } else {
                            Spin::N
                        }
                    })
                    .collect();
                let v = frame.analyze(&frame.effectiveness(&spins), max_failures);
                (tallies(&v, max_failures), thresholds(&v, max_failures))
            })
            .collect()
    }
}

fn model(path: &str) -> Airframe {
    let full = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{full}: {e}"));
    parse_model(&text).unwrap_or_else(|e| panic!("{full}: {e}"))
}

fn spins(a: &Airframe) -> Vec<Spin> {
    a.rotors.iter().map(|r| r.spin).collect()
}

/// Total time and iterations criterion ran a function for.
#[derive(Default)]
struct Tally(Cell<(Duration, u64)>);

impl Tally {
    fn mean(&self) -> Option<f64> {
        let (d, n) = self.0.get();
        (n > 0).then(|| d.as_secs_f64() / n as f64)
    }
}

fn timed<T>(tally: &Tally, mut f: impl FnMut() -> T) -> impl FnMut(&mut Bencher) {
    move |b: &mut Bencher| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                black_box(f());
            }
            let d = start.elapsed();
            let (t, n) = tally.0.get();
            tally.0.set((t + d, n + iters));
            d
        })
    }
}

fn report(case: &str, exact: &Tally, float: &Tally) {
    if let (Some(e), Some(f)) = (exact.mean(), float.mean()) {
        println!(
            "RATIO | {case} | exact {:.3} ms | f64 {:.3} ms | exact/f64 {:.2} |",
            e * 1e3,
            f * 1e3,
            e / f
        );
    }
}

fn verify_cases(c: &mut Criterion) {
    let cases = [
        (
            "octo NNPPNNPP K=4",
            "models/octo-nnppnnpp.json",
            Some(4),
            20,
        ),
        (
            "irregular-10 K=3",
            "models/bench/irregular-10.json",
            Some(3),
            10,
        ),
        (
            "irregular-16 K=n-4",
            "models/bench/irregular-16.json",
            None,
            10,
        ),
    ];
    for (case, path, k, samples) in cases {
        let a = model(path);
        let k = k.unwrap_or_else(|| rotorproof_failures::default_max_failures(&a));
        let frame = float::Frame::of(&a);
        let ca = frame.effectiveness(&spins(&a));
        let mut g = c.benchmark_group(case);
        g.sample_size(samples);
        if k > 4 {
            // Seconds per iteration: 10 samples of one iteration each, not 1 + 2 + … + 10.
            g.sampling_mode(SamplingMode::Flat);
        }
        let (exact, float) = (Tally::default(), Tally::default());
        let mut checked = false;
        g.bench_function("f64 ACAI", timed(&float, || frame.analyze(&ca, k).len()));
        g.bench_function(
            "rotorproof analyze",
            timed(&exact, || {
                let got = analyze(&a, k).expect("valid depth");
                if !checked {
                    // Once: the float verdict counts and thresholds agree with the exact ones.
                    let v = frame.analyze(&ca, k);
                    assert_eq!(
                        float::tallies(&v, k),
                        got.tallies(),
                        "{case}: float and exact counts differ"
                    );
                    let by_mask: std::collections::HashMap<u32, f64> =
                        v.iter().map(|x| (x.failed, x.acai)).collect();
                    for e in &got.verdicts {
                        let f = by_mask[&e.pattern.0];
                        let close = (f - e.acai).abs() <= 1e-6 * e.acai.abs().max(1.0);
                        assert!(
                            close,
                            "{case} {}: ACAI {f} (f64), {} (exact)",
                            e.pattern, e.acai
                        );
                    }
                    let exact_t = got.survival().thresholds;
                    for (f, e) in float::thresholds(&v, k).iter().zip(&exact_t) {
                        let e = e.as_ref().map(|t| t.to_f64());
                        let close = match (f, e) {
                            (Some(f), Some(e)) => (f - e).abs() <= 1e-6 * e.abs().max(1.0),
                            (f, e) => f.is_none() && e.is_none(),
                        };
                        assert!(close, "{case}: thresholds {f:?} (f64) and {e:?} (exact)");
                    }
                    checked = true;
                }
                got.verdicts.len()
            }),
        );
        g.finish();
        report(case, &exact, &float);
    }
}

fn search_cases(c: &mut Criterion) {
    for (family, n) in [("hexa", 6), ("octo", 8)] {
        let k = 2;
        let case = format!("search {family} K={k}");
        let template = builtin(family, &"N".repeat(n)).expect("built-in frame");
        let group = Group::regular(n);
        let frame = float::Frame::of(&template);
        let mut g = c.benchmark_group(&case);
        g.sample_size(10);
        let (exact, float) = (Tally::default(), Tally::default());
        let mut checked = false;
        g.bench_function(
            "f64 ACAI, all 2^n strings",
            timed(&float, || float::search(&frame, k).len()),
        );
        g.bench_function(
            "rotorproof search (classes)",
            timed(&exact, || {
                let s = search(&template, &group, k, Objective::Front).expect("valid search");
                if !checked {
                    let all = float::search(&frame, k);
                    for class in &s.classes {
                        let key = spins_key(&class.spins).expect("N/P letters") as usize;
                        assert_eq!(all[key].0, class.metrics.counts, "{case}: {}", class.spins);
                    }
                    checked = true;
                }
                s.classes.len()
            }),
        );
        g.finish();
        report(&case, &exact, &float);
    }
}

criterion_group!(benches, verify_cases, search_cases);
criterion_main!(benches);
