//! Rotors locked in place against an independent oracle: an LP (microlp, in
//! f64) that maximises the margin δ of thrusts u with A·u = w − t·a_i and
//! lo_j + δ ≤ u_j ≤ hi_j − δ. The wrench is interior iff δ* > 0, and δ*(t) is
//! concave in t, so the set of good lock thrusts is found by a ternary search
//! for its peak and bisection on each side; its ends must match the exact
//! interval. Stopped rotors are rotors locked at 0 (the analysis's verdict),
//! and a box of lock values is decided at its corners.

use microlp::{ComparisonOp, OptimizationDirection, Problem, SolveOutcome};
use rotorproof_airframe::{Airframe, parse_model};
use rotorproof_failures::{
    Fixed, LockedPlant, Pattern, analyze, decide_locked, lock_interval, thrust_ranges,
};
use rotorproof_field::{OrderedField, Q, Q23};

fn model(text: &str) -> Airframe {
    parse_model(text).expect("a shipped model parses")
}

fn hexa() -> Airframe {
    model(include_str!("../../../models/flight/hexa-nnppnp-tw25.json"))
}

fn octo() -> Airframe {
    model(include_str!(
        "../../../models/flight/octo-nnppnnpp-tw26.json"
    ))
}

/// δ* for lock thrust t of rotor i (the others working), in f64.
fn margin(a: &Airframe, i: usize, t: f64) -> f64 {
    let ca = a.effectiveness();
    let w = a.hover_wrench();
    let mut p = Problem::new(OptimizationDirection::Maximize);
    let delta = p.add_var(1.0, (-1e4, 1e4));
    let mut u = Vec::new();
    for (j, r) in a.rotors.iter().enumerate().filter(|(j, _)| *j != i) {
        let x = p.add_var(0.0, (f64::NEG_INFINITY, f64::INFINITY));
        let hi = r.f_max.as_ref().expect("limits").to_f64();
        p.add_constraint(
            [(x, 1.0), (delta, -1.0)],
            ComparisonOp::Ge,
            r.f_min.to_f64(),
        );
        p.add_constraint([(x, 1.0), (delta, 1.0)], ComparisonOp::Le, hi);
        u.push((j, x));
    }
    for row in 0..4 {
        let terms: Vec<_> = u
            .iter()
            .map(|(j, x)| (*x, ca[(row, *j)].to_f64()))
            .collect();
        let rhs = w[row].to_f64() - t * ca[(row, i)].to_f64();
        p.add_constraint(terms, ComparisonOp::Eq, rhs);
    }
    match p.solve() {
        Ok(SolveOutcome::Solution(s)) => s.objective(),
        other => panic!("the LP has a solution (δ free below): {other:?}"),
    }
}

/// The oracle's interval of lock thrusts with δ* > 0 within [lo, hi], or None.
fn oracle(a: &Airframe, i: usize) -> Option<(f64, f64)> {
    let r = &a.rotors[i];
    let (lo, hi) = (r.f_min.to_f64(), r.f_max.as_ref().expect("limits").to_f64());
    let (mut l, mut h) = (lo, hi);
    for _ in 0..100 {
        let (m1, m2) = (l + (h - l) / 3.0, h - (h - l) / 3.0);
        if margin(a, i, m1) < margin(a, i, m2) {
            l = m1;
        } else {
            h = m2;
        }
    }
    let peak = (l + h) / 2.0;
    if margin(a, i, peak) <= 1e-9 {
        return None;
    }
    let cross = |mut inside: f64, mut outside: f64| {
        if margin(a, i, outside) > 0.0 {
            return outside;
        }
        for _ in 0..60 {
            let mid = (inside + outside) / 2.0;
            if margin(a, i, mid) > 0.0 {
                inside = mid;
            } else {
                outside = mid;
            }
        }
        (inside + outside) / 2.0
    };
    Some((cross(peak, lo), cross(peak, hi)))
}

fn check_against_oracle(a: &Airframe) {
    let ca = a.effectiveness();
    let ranges = thrust_ranges(a);
    let mut nonempty = 0;
    for i in 0..a.rotor_count() {
        let exact = lock_interval(&ca, &a.hover_wrench(), ranges.as_ref(), &[], i);
        let got = oracle(a, i);
        match (&exact.interval, got) {
            (None, None) => {}
            (Some((lo, hi)), Some((ol, oh))) => {
                nonempty += 1;
                let l = lo.value.as_ref().expect("finite").to_f64();
                let h = hi.value.as_ref().expect("finite").to_f64();
                assert!(
                    (l - ol).abs() < 1e-6 && (h - oh).abs() < 1e-6,
                    "{}: rotor {}: exact ({l}, {h}), LP ({ol}, {oh})",
                    a.name,
                    i + 1
                );
            }
            (e, o) => panic!("{}: rotor {}: exact {e:?}, LP {o:?}", a.name, i + 1),
        }
    }
    assert!(nonempty > 0, "{}: no rotor can lock anywhere", a.name);
}

#[test]
fn single_lock_intervals_match_an_lp_with_bisection() {
    check_against_oracle(&hexa());
    check_against_oracle(&octo());
}

/// A stopped rotor is a rotor locked at 0: the interval holds 0 iff the
/// analysis calls the single failure compensable.
#[test]
fn a_stopped_rotor_is_a_lock_at_zero() {
    for a in [hexa(), octo()] {
        let an = analyze(&a, 1).expect("analysis");
        let ca = a.effectiveness();
        let ranges = thrust_ranges(&a);
        for i in 0..a.rotor_count() {
            let iv = lock_interval(&ca, &a.hover_wrench(), ranges.as_ref(), &[], i);
            let stopped = an
                .get(Pattern(1 << i))
                .expect("single failures analysed")
                .compensable;
            assert_eq!(
                iv.contains(&Q23::from(0)),
                stopped,
                "{} rotor {}",
                a.name,
                i + 1
            );
        }
    }
}

/// Inside the interval the plant is decided compensable, at and beyond its ends not.
#[test]
fn the_interval_agrees_with_the_corner_decision() {
    for a in [hexa(), octo()] {
        let ca = a.effectiveness();
        let ranges = thrust_ranges(&a);
        for i in 0..a.rotor_count() {
            let iv = lock_interval(&ca, &a.hover_wrench(), ranges.as_ref(), &[], i);
            let f_max = Q23::from(a.rotors[i].f_max.clone().expect("limits"));
            let steps = 24;
            for k in 0..=steps {
                let t = f_max.clone() * Q23::from(Q::new(k, steps));
                let plant = LockedPlant {
                    ca: ca.clone(),
                    wrench: a.hover_wrench(),
                    ranges: ranges.clone(),
                    lost: vec![],
                    fixed: vec![Fixed {
                        rotor: i,
                        lo: t.clone(),
                        hi: t.clone(),
                    }],
                };
                let v = decide_locked(&plant);
                assert_eq!(
                    v.compensable,
                    iv.contains(&t),
                    "{} rotor {} t {t}",
                    a.name,
                    i + 1
                );
                if let Some(s) = &v.min_scale {
                    assert_eq!(v.compensable, *s < Q23::from(1), "s* {s}");
                }
            }
        }
    }
}

/// A box of lock values is compensable iff each of its corners is; a box
/// reaching past an open end of a rotor's interval (a facet crossing) is not.
#[test]
fn a_box_is_decided_at_its_corners() {
    let mut crossings = 0;
    for a in [hexa(), octo()] {
        let ca = a.effectiveness();
        let ranges = thrust_ranges(&a);
        for i in 0..a.rotor_count() {
            let iv = lock_interval(&ca, &a.hover_wrench(), ranges.as_ref(), &[], i);
            let Some((lo, hi)) = iv.interval.clone() else {
                continue;
            };
            let (l, h) = (lo.value.expect("finite"), hi.value.expect("finite"));
            let step = (h.clone() - l.clone()) / Q23::from(4);
            let plant = |lo: Q23, hi: Q23| LockedPlant {
                ca: ca.clone(),
                wrench: a.hover_wrench(),
                ranges: ranges.clone(),
                lost: vec![],
                fixed: vec![Fixed { rotor: i, lo, hi }],
            };
            let inner = decide_locked(&plant(l.clone() + step.clone(), h.clone() - step.clone()));
            assert!(
                inner.compensable && inner.corners == 2,
                "{} rotor {}",
                a.name,
                i + 1
            );
            if !hi.closed {
                crossings += 1;
                let wide =
                    decide_locked(&plant(l.clone() + step.clone(), h.clone() + step.clone()));
                assert!(!wide.compensable && wide.reason.is_some());
            }
            if !lo.closed {
                crossings += 1;
                let wide =
                    decide_locked(&plant(l.clone() - step.clone(), h.clone() - step.clone()));
                assert!(!wide.compensable && wide.reason.is_some());
            }
        }
    }
    assert!(crossings > 0, "no interval ends at a facet crossing");
}
