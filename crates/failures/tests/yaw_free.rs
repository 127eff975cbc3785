//! Yaw given up, against an independent oracle on random frames: an LP
//! (microlp, in f64) over the thrusts alone, with no facet, cross product or
//! exact arithmetic. Hover with T_z free is strictly possible iff the LP
//! finds δ > 0 such that (m·g, 0, 0) ± δ·e_i is produced in all three rows
//! (six thrust vectors in their ranges: a cross-polytope around the hover
//! wrench inside the projected set); the least thrust-to-weight is the
//! scale where that margin crosses 0 (bisection, the margin grows with the
//! scale); the yaw torques at hover are the LP's min and max of the yaw row.

use crate::filtered::frame;
use microlp::{ComparisonOp, Error, OptimizationDirection, Problem, SolveOutcome};
use rotorproof_airframe::Airframe;
use rotorproof_failures::{
    FacetTable, Outputs, Pattern, analyze, analyze_outputs, thrust_ranges, yaw_torque,
};
use rotorproof_field::{OrderedField, Q, Q23};

/// The thrust bounds of the working rotors at `scale` (unit ranges without a limit).
fn bounds(a: &Airframe, p: Pattern, scale: f64) -> Vec<(usize, f64, f64)> {
    a.rotors
        .iter()
        .enumerate()
        .filter(|(j, _)| p.0 >> j & 1 == 0)
        .map(|(j, r)| {
            let hi = r.f_max.as_ref().map_or(1.0, Q::to_f64);
            (j, scale * r.f_min.to_f64(), scale * hi)
        })
        .collect()
}

/// The largest δ (capped at 1) of the cross-polytope, thrusts scaled by
/// `scale`: the least over the six directions ±e_i of how far the hover
/// wrench moves along it inside the set (both ways along an axis inside
/// means the wrench is inside, by convexity).
fn margin(a: &Airframe, p: Pattern, scale: f64) -> f64 {
    (0..3)
        .flat_map(|i| [(i, 1.0), (i, -1.0)])
        .map(|(axis, sign)| reach(a, p, scale, axis, sign))
        .fold(f64::INFINITY, f64::min)
}

/// max t with the hover wrench + t·sign·e_axis produced in the three rows.
fn reach(a: &Airframe, p: Pattern, scale: f64, axis: usize, sign: f64) -> f64 {
    let ca = a.effectiveness();
    let w = a.hover_wrench();
    let mut lp = Problem::new(OptimizationDirection::Maximize);
    let t = lp.add_var(1.0, (-1e3, 1.0));
    let u: Vec<_> = bounds(a, p, scale)
        .into_iter()
        .map(|(j, lo, hi)| (j, lp.add_var(0.0, (lo, hi))))
        .collect();
    for row in 0..3 {
        let mut terms: Vec<_> = u
            .iter()
            .map(|(j, x)| (*x, ca[(row, *j)].to_f64()))
            .collect();
        if row == axis {
            terms.push((t, -sign));
        }
        lp.add_constraint(terms, ComparisonOp::Eq, w[row].to_f64());
    }
    match lp.solve() {
        Ok(SolveOutcome::Solution(s)) => s.objective(),
        Err(Error::Infeasible) => f64::NEG_INFINITY,
        other => panic!("{}: {p}: reach LP: {other:?}", a.name),
    }
}

/// The LP's least scale with a positive margin, by bisection on [0, 1e4].
fn least_scale(a: &Airframe, p: Pattern) -> f64 {
    let (mut lo, mut hi) = (0.0, 1e4);
    for _ in 0..80 {
        let mid = (lo + hi) / 2.0;
        if margin(a, p, mid) > 1e-12 * mid.max(1.0) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// The LP's least and most yaw torque at hover (None: unbounded that way).
fn yaw_extremes(a: &Airframe, p: Pattern) -> (Option<f64>, Option<f64>) {
    let ca = a.effectiveness();
    let w = a.hover_wrench();
    let one = |dir| {
        let mut lp = Problem::new(dir);
        let u: Vec<_> = bounds(a, p, 1.0)
            .into_iter()
            .map(|(j, lo, hi)| {
                let hi = if a.rotors[j].f_max.is_some() {
                    hi
                } else {
                    f64::INFINITY
                };
                (j, lp.add_var(ca[(3, j)].to_f64(), (lo, hi)))
            })
            .collect();
        for row in 0..3 {
            let terms: Vec<_> = u
                .iter()
                .map(|(j, x)| (*x, ca[(row, *j)].to_f64()))
                .collect();
            lp.add_constraint(terms, ComparisonOp::Eq, w[row].to_f64());
        }
        match lp.solve() {
            Ok(SolveOutcome::Solution(s)) => Some(s.objective()),
            Err(Error::Unbounded) => None,
            other => panic!("{}: {p}: yaw LP: {other:?}", a.name),
        }
    };
    (
        one(OptimizationDirection::Minimize),
        one(OptimizationDirection::Maximize),
    )
}

/// A deterministic stream of frames: 4, 6 or 8 rotors at arbitrary 15°
/// steps, radii and spins, most with a thrust limit.
fn random_frames(count: usize) -> Vec<Airframe> {
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move |m: u64| {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 33) % m
    };
    (0..count)
        .map(|_| {
            let n = [4, 6, 8][next(3) as usize];
            let steps: Vec<i64> = (0..n).map(|_| next(24) as i64).collect();
            let radii: Vec<Q> = (0..n)
                .map(|_| Q::new(1 + next(9) as i64, 10 * (1 + next(4) as i64)))
                .collect();
            let spins: Vec<bool> = (0..n).map(|_| next(2) == 0).collect();
            let f_max = (next(5) != 0).then(|| Q::new(5 + next(60) as i64, 4));
            frame(n, &steps, &radii, &spins, f_max)
        })
        .collect()
}

fn close(x: f64, y: f64) -> bool {
    (x - y).abs() <= 1e-6 * (1.0 + x.abs().max(y.abs()))
}

/// One pattern's exact yaw-free verdict, threshold and torques against the
/// LP. Returns whether it hovers with yaw given up.
fn check(a: &Airframe, v: &rotorproof_failures::PatternVerdict, table: &FacetTable) -> bool {
    let p = v.pattern;
    let at_one = margin(a, p, 1.0);
    let limited = a.rotors[0].f_max.is_some();
    if limited {
        assert_eq!(
            v.compensable,
            at_one > 1e-9,
            "{}: {p}: LP margin {at_one}",
            a.name
        );
    }
    if v.compensable_unlimited {
        let per_scale = {
            let hi = a
                .rotors
                .iter()
                .map(|r| r.f_max.as_ref().map_or(1.0, Q::to_f64));
            hi.fold(0.0, f64::max) * a.rotor_count() as f64 / (a.mass.to_f64() * a.g.to_f64())
        };
        let exact = v
            .min_thrust_to_weight
            .as_ref()
            .expect("a threshold")
            .value()
            .to_f64();
        let lp = least_scale(a, p) * per_scale;
        assert!(
            close(exact, lp),
            "{}: {p}: threshold exact {exact}, LP {lp}",
            a.name
        );
    } else {
        assert!(
            margin(a, p, 1e3) <= 1e-9,
            "{}: {p}: hovers at some size",
            a.name
        );
    }
    if !v.compensable {
        return false;
    }
    let ca = a.effectiveness();
    let ranges = thrust_ranges(a);
    let t = yaw_torque(&ca, table, &a.hover_wrench(), ranges.as_ref(), p).expect("holds T_z");
    let (lo, hi) = yaw_extremes(a, p);
    let end = |e: &Option<Q23>, o: Option<f64>| match (e, o) {
        (Some(e), Some(o)) => close(e.to_f64(), o),
        (None, None) => true,
        _ => false,
    };
    assert!(
        end(&t.lo, lo) && end(&t.hi, hi),
        "{}: {p}: T_z exact {:?}, LP {lo:?}..{hi:?}",
        a.name,
        (
            t.lo.as_ref().map(Q23::to_f64),
            t.hi.as_ref().map(Q23::to_f64)
        )
    );
    true
}

#[test]
fn yaw_free_verdicts_thresholds_and_torques_match_an_lp() {
    let frames = random_frames(60);
    let (mut hovering, mut yaw_only) = (0, 0);
    for a in &frames {
        let k = a.rotor_count().saturating_sub(4).min(2);
        let full = analyze(a, k).expect("analysis");
        let free = analyze_outputs(a, k, Outputs::YawFree).expect("analysis");
        let table = FacetTable::new(&a.effectiveness(), &a.hover_wrench());
        for (v, f) in free.verdicts.iter().zip(&full.verdicts) {
            // Holding four outputs holds three.
            assert!(!f.compensable || v.compensable, "{}: {}", a.name, v.pattern);
            if check(a, v, &table) {
                hovering += 1;
                yaw_only += usize::from(!f.compensable);
            }
        }
    }
    // The frames exercise both answers and the case the analysis is for.
    assert!(
        hovering > 100 && yaw_only > 20,
        "{hovering} hover, {yaw_only} only yaw-free"
    );
}

/// Hexa X (PNPNPN, the built-in frame and PX4's 6001_hexa_x): no single
/// failure holds all four outputs at any size, every one hovers yaw free,
/// and the LP agrees on each verdict, threshold and yaw torque.
#[test]
fn hexa_x_single_failures_land_yaw_free() {
    let px4 =
        rotorproof_airframe::parse_model(include_str!("../../../models/real/px4-hexa-x.json"))
            .expect("a shipped model");
    for a in [
        rotorproof_airframe::builtin("hexa", "PNPNPN").expect("built-in"),
        px4,
    ] {
        let full = analyze(&a, 1).expect("analysis");
        let free = analyze_outputs(&a, 1, Outputs::YawFree).expect("analysis");
        let table = FacetTable::new(&a.effectiveness(), &a.hover_wrench());
        for (v, f) in free.verdicts.iter().zip(&full.verdicts).skip(1) {
            assert!(!f.compensable_unlimited, "{}: {}", a.name, v.pattern);
            assert!(
                check(&a, v, &table),
                "{}: {} does not land",
                a.name,
                v.pattern
            );
        }
    }
}

/// Least |T_z| is the end nearer 0, or 0 inside.
#[test]
fn least_torque_is_the_nearer_end() {
    use rotorproof_failures::YawTorque;
    let q = |n: i64| Some(Q23::from(n));
    let cases = [
        ((q(-2), q(3)), 0),
        ((q(2), q(3)), 2),
        ((q(-5), q(-1)), -1),
        ((None, q(-4)), -4),
    ];
    for ((lo, hi), least) in cases {
        assert_eq!(YawTorque { lo, hi }.least(), Q23::from(least));
    }
}
