//! The priority allocation (`rotorproof_codegen::allocate`) on the shipped airframes'
//! distributors: always inside the ranges, the demand itself whenever attainable, and
//! the priorities (yaw given up first, then thrust shifted, roll/pitch scaled last)
//! checked against an oracle written here; a wrong order fails the same check; the
//! generated crates' `desaturate` is the same function.

// The oracle indexes on purpose: written apart from the allocator's steps.
#![allow(clippy::needless_range_loop)]

use proptest::prelude::*;
use rotorproof_codegen::allocate::{Priority, desaturate, desaturate_in_order};

/// One airframe's distributor D (rows), C_a (rows of wrench axes), ranges and trim.
struct Frame {
    cd: Vec<[f64; 4]>,
    ca: Vec<Vec<f64>>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    trim: Vec<f64>,
}

macro_rules! frame {
    ($krate:ident, $d:expr) => {{
        use $krate::constants::{CA, F_MAX, F_MIN, TRIM_ROTOR};
        Frame {
            cd: $d.to_vec(),
            ca: CA.iter().map(|r| r.to_vec()).collect(),
            lo: F_MIN.to_vec(),
            hi: F_MAX.to_vec(),
            trim: TRIM_ROTOR.to_vec(),
        }
    }};
}

fn frames() -> Vec<Frame> {
    vec![
        frame!(
            hexa_nnppnp_distributed,
            hexa_nnppnp_distributed::constants::CD
        ),
        frame!(
            octo_nnppnnpp_distributed,
            octo_nnppnnpp_distributed::constants::CD
        ),
        frame!(
            hexa_nnppnp_failure,
            hexa_nnppnp_failure::constants::LAMBDAS[0]
        ),
    ]
}

/// Slack of the oracle's decisions and of the comparisons (forces in N, torques in N·m).
const TOL: f64 = 1e-9;

impl Frame {
    fn rotors(&self) -> usize {
        self.cd.len()
    }

    /// base + D·w, rotor by rotor.
    fn thrusts(&self, base: &[f64], w: &[f64; 4]) -> Vec<f64> {
        (0..self.rotors())
            .map(|j| base[j] + (0..4).map(|k| self.cd[j][k] * w[k]).sum::<f64>())
            .collect()
    }

    /// C_a·(f − base): the wrench deviation the thrusts f deliver.
    fn wrench(&self, f: &[f64], base: &[f64]) -> [f64; 4] {
        std::array::from_fn(|i| {
            (0..self.rotors())
                .map(|j| self.ca[i][j] * (f[j] - base[j]))
                .sum()
        })
    }

    /// Inside the ranges shrunk by `margin` (negative: widened).
    fn inside(&self, f: &[f64], margin: f64) -> bool {
        (0..self.rotors()).all(|j| self.lo[j] + margin <= f[j] && f[j] <= self.hi[j] - margin)
    }

    /// The thrusts F for which base + D·(F, x, y, 0) is inside the ranges shrunk by
    /// `margin`, as [low, high] (empty: low > high): one interval per rotor, intersected.
    fn thrust_interval(&self, base: &[f64], x: f64, y: f64, margin: f64) -> (f64, f64) {
        let (mut low, mut high) = (f64::NEG_INFINITY, f64::INFINITY);
        for j in 0..self.rotors() {
            let rest = base[j] + self.cd[j][1] * x + self.cd[j][2] * y;
            let (a, b) = (self.lo[j] + margin - rest, self.hi[j] - margin - rest);
            let d = self.cd[j][0];
            if d == 0.0 {
                if a > 0.0 || b < 0.0 {
                    return (1.0, 0.0);
                }
                continue;
            }
            low = low.max((a / d).min(b / d));
            high = high.min((a / d).max(b / d));
        }
        (low, high)
    }

    /// A demand scale per axis: the largest |w_k| the trim reaches along axis k alone.
    fn reach(&self) -> [f64; 4] {
        std::array::from_fn(|k| {
            (0..self.rotors())
                .filter(|&j| self.cd[j][k] != 0.0)
                .map(|j| {
                    (self.hi[j] - self.trim[j]).min(self.trim[j] - self.lo[j]) / self.cd[j][k].abs()
                })
                .fold(f64::INFINITY, f64::min)
        })
    }
}

/// Which priority case a demand falls in, by the oracle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Case {
    Attainable,
    YawCut,
    ThrustShifted,
    RollPitchScaled,
    /// Too close to a case boundary for the oracle to tell (only the ranges are checked).
    Boundary,
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= TOL * (1.0 + scale)
}

/// The allocation's promises for demand w about `base`, given the delivered thrusts f.
fn check(fr: &Frame, base: &[f64], w: &[f64; 4], f: &[f64]) -> Result<Case, String> {
    if !fr.inside(f, 0.0) {
        return Err(format!("outside the ranges: {f:?}"));
    }
    let scale = w.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
    let wanted = fr.thrusts(base, w);
    let got = fr.wrench(f, base);
    if fr.inside(&wanted, 0.0) {
        return if wanted == f {
            Ok(Case::Attainable)
        } else {
            Err(format!("attainable demand changed: {wanted:?} -> {f:?}"))
        };
    }
    let yaw_free = fr.thrusts(base, &[w[0], w[1], w[2], 0.0]);
    if fr.inside(&yaw_free, TOL) {
        let kept = (0..3).all(|k| close(got[k], w[k], scale));
        let yaw_scaled = got[3] * w[3] >= -TOL && got[3].abs() <= w[3].abs() + TOL * (1.0 + scale);
        return if kept && yaw_scaled {
            Ok(Case::YawCut)
        } else {
            Err(format!(
                "yaw-free demand attainable, {w:?} delivered as {got:?}"
            ))
        };
    }
    if fr.inside(&yaw_free, -TOL) {
        return Ok(Case::Boundary);
    }
    let (low, high) = fr.thrust_interval(base, w[1], w[2], TOL);
    if low <= high {
        let (low, high) = fr.thrust_interval(base, w[1], w[2], 0.0);
        let nearest = w[0].clamp(low, high);
        let kept = close(got[1], w[1], scale) && close(got[2], w[2], scale);
        return if kept && close(got[0], nearest, scale) {
            Ok(Case::ThrustShifted)
        } else {
            Err(format!(
                "roll/pitch attainable at thrust {nearest}: {w:?} delivered as {got:?}"
            ))
        };
    }
    let (low, high) = fr.thrust_interval(base, w[1], w[2], -TOL);
    if low <= high {
        return Ok(Case::Boundary);
    }
    // Roll and pitch delivered as s·(w_1, w_2), s the largest attainable factor.
    let norm2 = w[1] * w[1] + w[2] * w[2];
    let s = (got[1] * w[1] + got[2] * w[2]) / norm2;
    let parallel = close(got[1], s * w[1], scale) && close(got[2], s * w[2], scale);
    let (low, high) = fr.thrust_interval(base, s * w[1], s * w[2], -TOL);
    let attained = low <= high;
    let s_more = s + 1e-6;
    let (low, high) = fr.thrust_interval(base, s_more * w[1], s_more * w[2], -TOL);
    let maximal = low > high;
    if parallel && (-TOL..=1.0).contains(&s) && attained && maximal {
        Ok(Case::RollPitchScaled)
    } else {
        Err(format!(
            "roll/pitch scaled by {s} (parallel {parallel}, attained {attained}, maximal {maximal}): {w:?} delivered as {got:?}"
        ))
    }
}

/// A demand of up to `size` times each axis' reach, from unit numbers.
fn demand(fr: &Frame, unit: [f64; 4], size: f64) -> [f64; 4] {
    let reach = fr.reach();
    std::array::from_fn(|k| size * unit[k] * reach[k])
}

/// A base inside the ranges near the trim (a failure law's null-space part moves it).
fn base_near_trim(fr: &Frame, unit: &[f64]) -> Vec<f64> {
    (0..fr.rotors())
        .map(|j| {
            let b = fr.trim[j] + 0.5 * unit[j] * (fr.hi[j] - fr.lo[j]).min(2.0 * fr.trim[j]);
            b.clamp(fr.lo[j], fr.hi[j])
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn allocation_keeps_its_promises(
        which in 0usize..3,
        unit in prop::array::uniform4(-1.0..1.0f64),
        size in prop_oneof![0.0..1.0f64, 0.0..4.0f64, 0.0..20.0f64],
        shift in prop::collection::vec(-1.0..1.0f64, 8),
        moved in any::<bool>(),
    ) {
        let fr = &frames()[which];
        let base = if moved { base_near_trim(fr, &shift) } else { fr.trim.clone() };
        let w = demand(fr, unit, size);
        let f = desaturate(&fr.cd, &fr.lo, &fr.hi, &base, &w);
        prop_assert!(check(fr, &base, &w, &f).is_ok(), "{:?}", check(fr, &base, &w, &f));
    }
}

/// The deterministic demands the order tests below use.
fn sample(fr: &Frame, count: usize) -> Vec<[f64; 4]> {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut unit = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    (0..count)
        .map(|i| demand(fr, [unit(), unit(), unit(), unit()], [0.5, 2.0, 8.0][i % 3]))
        .collect()
}

/// The property test is not vacuous: each case of the priority order occurs often.
#[test]
fn every_case_is_reached() {
    for fr in &frames() {
        let mut seen = std::collections::BTreeMap::new();
        for w in sample(fr, 3000) {
            let f = desaturate(&fr.cd, &fr.lo, &fr.hi, &fr.trim, &w);
            let case = check(fr, &fr.trim, &w, &f).expect("promises kept");
            *seen.entry(format!("{case:?}")).or_insert(0) += 1;
        }
        for case in ["Attainable", "YawCut", "ThrustShifted", "RollPitchScaled"] {
            let n = seen.get(case).copied().unwrap_or(0);
            assert!(
                n >= 30,
                "{} rotors: {case} only {n} times: {seen:?}",
                fr.rotors()
            );
        }
    }
}

/// A wrong priority (roll and pitch given up first, yaw kept) or none at all (each
/// thrust clipped, as the plant would) breaks the promises: the check has teeth.
#[test]
fn a_wrong_priority_fails_the_check() {
    let wrong = Priority {
        first: &[1, 2],
        shift: 0,
        last: &[3],
    };
    for fr in &frames() {
        let demands = sample(fr, 600);
        let broken = demands
            .iter()
            .filter(|w| {
                let f = desaturate_in_order(&fr.cd, &fr.lo, &fr.hi, &fr.trim, w, wrong);
                check(fr, &fr.trim, w, &f).is_err()
            })
            .count();
        assert!(
            broken >= 30,
            "{} rotors: the wrong order broke only {broken} demands",
            fr.rotors()
        );
        let clipped = demands
            .iter()
            .filter(|w| {
                let f: Vec<f64> = fr
                    .thrusts(&fr.trim, w)
                    .iter()
                    .zip(fr.lo.iter().zip(&fr.hi))
                    .map(|(f, (lo, hi))| f.clamp(*lo, *hi))
                    .collect();
                check(fr, &fr.trim, w, &f).is_err()
            })
            .count();
        assert!(
            clipped >= 30,
            "{} rotors: clipping broke only {clipped} demands",
            fr.rotors()
        );
    }
}

/// The generated crates' `desaturate` is this one, bit for bit.
#[test]
fn the_crates_allocate_alike() {
    let frames = frames();
    for (which, fr) in frames.iter().enumerate() {
        for (i, w) in sample(fr, 3000).into_iter().enumerate() {
            let base = if i % 2 == 0 {
                fr.trim.clone()
            } else {
                let unit: Vec<f64> = (0..fr.rotors())
                    .map(|j| ((i * 7 + j * 3) % 11) as f64 / 5.5 - 1.0)
                    .collect();
                base_near_trim(fr, &unit)
            };
            let want = desaturate(&fr.cd, &fr.lo, &fr.hi, &base, &w);
            let got: Vec<f64> = match which {
                0 => hexa_nnppnp_distributed::desaturate(&base.clone().try_into().unwrap(), &w)
                    .to_vec(),
                1 => octo_nnppnnpp_distributed::desaturate(&base.clone().try_into().unwrap(), &w)
                    .to_vec(),
                _ => {
                    hexa_nnppnp_failure::desaturate(&base.clone().try_into().unwrap(), &w).to_vec()
                }
            };
            assert_eq!(got, want, "frame {which}, demand {w:?}");
        }
    }
}
