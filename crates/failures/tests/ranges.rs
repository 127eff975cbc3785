//! Per-rotor thrust ranges (reversible and unequal motors) against an
//! independent oracle. With 4 or 5 working rotors of a full-rank C_a the
//! thrusts giving the hover wrench are a point or a line u0 + t·k, so
//! "strictly inside the attainable set" is "some point of it lies in the open
//! box of ranges": an interval intersection, with no facets and no cones.
//! The printed threshold is then checked from both sides.

use rotorproof_airframe::{Airframe, builtin};
use rotorproof_failures::{Pattern, analyze};
use rotorproof_field::{Field, Q, Q23};
use rotorproof_matrix::Matrix;

/// The independent decision for patterns that leave 4 or 5 rotors working.
fn oracle(a: &Airframe, p: Pattern) -> bool {
    let ca = a.effectiveness();
    let cols: Vec<usize> = (0..ca.cols()).filter(|&j| p.0 >> j & 1 == 0).collect();
    let m = ca.select_columns(&cols);
    if m.rank() < 4 {
        return false;
    }
    let w = Matrix::column(a.hover_wrench().to_vec());
    let u0 = m.solve_any(&w).expect("rank 4 reaches every wrench");
    let k = m.nullspace();
    assert!(
        k.cols() <= 1,
        "the oracle handles at most one free direction"
    );
    let range = |j: usize| {
        let r = &a.rotors[cols[j]];
        let hi = Q23::from(r.f_max.clone().expect("the oracle needs limits"));
        (Q23::from(r.f_min.clone()), hi)
    };
    // lo_j < u0_j + t·k_j < hi_j for all j, as bounds on t.
    let (mut low, mut high): (Option<Q23>, Option<Q23>) = (None, None);
    for j in 0..cols.len() {
        let (lo, hi) = range(j);
        let u = u0[(j, 0)].clone();
        let kj = if k.cols() == 1 {
            k[(j, 0)].clone()
        } else {
            Q23::zero()
        };
        if kj.is_zero() {
            if !(lo < u && u < hi) {
                return false;
            }
            continue;
        }
        let (a1, b1) = ((lo - u.clone()) / kj.clone(), (hi - u) / kj.clone());
        let (lower, upper) = if kj > Q23::zero() { (a1, b1) } else { (b1, a1) };
        low = Some(low.map_or(lower.clone(), |l| if lower > l { lower.clone() } else { l }));
        high = Some(high.map_or(upper.clone(), |h| if upper < h { upper.clone() } else { h }));
    }
    match (low, high) {
        (Some(l), Some(h)) => l < h,
        _ => true,
    }
}

/// Every rotor's range scaled by `c` (bigger motors of the same kind).
fn scaled(a: &Airframe, c: &Q) -> Airframe {
    let mut b = a.clone();
    for r in &mut b.rotors {
        r.f_max = r.f_max.clone().map(|f| f * c.clone());
        r.f_min = r.f_min.clone() * c.clone();
    }
    b
}

/// The model's n·max f_max/(m·g).
fn ttw(a: &Airframe) -> Q {
    a.largest_f_max().unwrap() * Q::from(a.rotor_count() as i64) / (a.mass.clone() * a.g.clone())
}

/// Hexarotors with reversible or unequal motors, T/W about 3.
fn frames() -> Vec<(String, Airframe)> {
    let q = |s: &str| Q::parse(s).unwrap();
    let mut out = Vec::new();
    for (arr, frac) in [("NPNPNP", "2/5"), ("NPNPNP", "1"), ("NNPPNP", "1/4")] {
        let mut a = builtin("hexa", arr).unwrap();
        a.set_thrust_range(Some(&q("10")), Some(&q(frac))).unwrap();
        out.push((format!("hexa {arr}, reversible {frac}"), a));
    }
    let mut a = builtin("hexa", "NNPPNP").unwrap();
    for (r, f) in a.rotors.iter_mut().zip(["10", "8", "10", "12", "9", "10"]) {
        r.f_max = Some(q(f));
    }
    out.push(("hexa NNPPNP, unequal motors".into(), a.clone()));
    a.rotors[2].f_min = q("-3");
    out.push(("hexa NNPPNP, unequal, rotor 3 reversible".into(), a));
    out
}

#[test]
fn verdicts_with_ranges_agree_with_the_line_oracle() {
    for (name, a) in frames() {
        let analysis = analyze(&a, 2).unwrap();
        for v in analysis.verdicts.iter().filter(|v| !v.pattern.is_empty()) {
            assert_eq!(v.compensable, oracle(&a, v.pattern), "{name} {}", v.pattern);
        }
    }
}

#[test]
fn thresholds_are_exact_from_both_sides() {
    let step = Q::new(1, 1000);
    let mut checked = 0;
    for (name, a) in frames() {
        let analysis = analyze(&a, 2).unwrap();
        let own = ttw(&a);
        for v in analysis.verdicts.iter().filter(|v| !v.pattern.is_empty()) {
            let Some(t) = &v.min_thrust_to_weight else {
                // Never compensable: not even with motors a thousand times larger.
                assert!(
                    !oracle(&scaled(&a, &Q::from(1000)), v.pattern),
                    "{name} {}",
                    v.pattern
                );
                continue;
            };
            let t = t.value().to_q().expect("hexa thresholds here are rational");
            for (factor, want) in [
                (Q::one() - step.clone(), false),
                (Q::one(), false),
                (Q::one() + step.clone(), true),
            ] {
                let b = scaled(&a, &(t.clone() * factor.clone() / own.clone()));
                let verdict = analyze(&b, 2).unwrap().get(v.pattern).unwrap().compensable;
                assert_eq!(verdict, want, "{name} {} at {factor}·{t}", v.pattern);
                assert_eq!(
                    oracle(&b, v.pattern),
                    want,
                    "oracle: {name} {} at {factor}·{t}",
                    v.pattern
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 30, "only {checked} thresholds checked");
}

#[test]
fn reversing_motors_lets_an_alternating_hexarotor_lose_a_rotor() {
    // PX4's CA_FAILURE_MODE 2 idea: NPNPNP loses no rotor with f_min = 0, every
    // one with reversible motors (any fraction > 0 here), at T/W above 3/2.
    let mut a = builtin("hexa", "NPNPNP").unwrap();
    a.set_thrust_range(Some(&Q::from(10)), None).unwrap();
    assert_eq!(analyze(&a, 1).unwrap().counts(), vec![(0, 1), (1, 0)]);
    a.set_thrust_range(None, Some(&Q::new(1, 10))).unwrap();
    let analysis = analyze(&a, 1).unwrap();
    assert_eq!(analysis.counts(), vec![(0, 1), (1, 6)]);
    let s = analysis.survival();
    assert_eq!(s.survives, Some(1));
    assert_eq!(s.thresholds[1], Some(Q23::from(Q::new(3, 2))));
}

#[test]
fn survival_is_the_worst_threshold_of_every_pattern_up_to_k() {
    for (name, a) in frames() {
        let analysis = analyze(&a, 2).unwrap();
        let s = analysis.survival();
        for k in 0..=2 {
            let upto: Vec<_> = analysis
                .verdicts
                .iter()
                .filter(|v| v.pattern.len() <= k)
                .collect();
            let want = if upto.iter().all(|v| v.compensable_unlimited) {
                upto.iter()
                    .filter_map(|v| v.min_thrust_to_weight.as_ref().map(|t| t.value()))
                    .reduce(|x, y| if y > x { y } else { x })
            } else {
                None
            };
            assert_eq!(s.thresholds[k], want, "{name} k = {k}");
        }
        let own = Q23::from(ttw(&a));
        let survives = (0..=2)
            .take_while(|&k| s.thresholds[k].as_ref().is_some_and(|t| own > *t))
            .last();
        assert_eq!(s.survives, survives, "{name}");
    }
}
