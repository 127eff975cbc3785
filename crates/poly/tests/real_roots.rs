//! Sturm counting and root isolation against polynomials with known roots.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::{small_nonzero_q, small_q};
use rotorproof_field::{Field, OrderedField, Q, Q23, Sign};
use rotorproof_poly::{
    Bound, Interval, Poly, RootInterval, cauchy_root_bound, count_real_roots,
    count_real_roots_with_multiplicity, isolate_real_roots, sign_at, sturm_sequence,
};

/// Does `iv` contain the real number `x` (given in Q(√2, √3))?
fn contains23(iv: &Interval, x: &Q23) -> bool {
    let lo = match &iv.lo {
        Bound::NegInf => true,
        Bound::Open(a) => Q23::from(a.clone()) < *x,
        Bound::Closed(a) => Q23::from(a.clone()) <= *x,
        Bound::PosInf => false,
    };
    let hi = match &iv.hi {
        Bound::PosInf => true,
        Bound::Open(b) => *x < Q23::from(b.clone()),
        Bound::Closed(b) => *x <= Q23::from(b.clone()),
        Bound::NegInf => false,
    };
    lo && hi
}

fn ri_contains23(ri: &RootInterval, x: &Q23) -> bool {
    match ri {
        RootInterval::Exact(r) => Q23::from(r.clone()) == *x,
        RootInterval::Open { lo, hi } => Q23::from(lo.clone()) < *x && *x < Q23::from(hi.clone()),
    }
}

/// Bounds whose points are often roots: `pick < pool.len()` selects a root.
fn bound_strategy() -> impl Strategy<Value = (u8, usize, Q)> {
    (0u8..5, 0usize..6, small_q())
}

fn make_bound(kind: u8, pick: usize, fallback: Q, pool: &[Q], low_end: bool) -> Bound {
    let x = pool.get(pick).cloned().unwrap_or(fallback);
    match kind {
        0 => {
            if low_end {
                Bound::NegInf
            } else {
                Bound::PosInf
            }
        }
        1 | 2 => Bound::Open(x),
        _ => Bound::Closed(x),
    }
}

/// Checks an isolation against the known distinct roots (as Q(√2,√3) numbers).
fn check_isolation(out: &[RootInterval], roots_in: &[Q23], width: &Q) {
    assert_eq!(
        out.len(),
        roots_in.len(),
        "one interval per distinct root: {out:?} vs {roots_in:?}"
    );
    for ri in out {
        assert!(ri.lo() <= ri.hi());
        assert!(ri.width() <= *width, "interval {ri:?} wider than {width}");
        let inside = roots_in.iter().filter(|r| ri_contains23(ri, r)).count();
        assert_eq!(
            inside, 1,
            "interval {ri:?} must hold exactly one root of {roots_in:?}"
        );
    }
    for w in out.windows(2) {
        // Sorted and disjoint: touching is allowed only where an open end meets.
        assert!(w[0].hi() <= w[1].lo(), "overlap/unsorted: {w:?}");
        if w[0].hi() == w[1].lo() {
            assert!(
                !(matches!(w[0], RootInterval::Exact(_)) && matches!(w[1], RootInterval::Exact(_)))
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Distinct rational roots with multiplicities, times a nonreal quadratic.
    #[test]
    fn sturm_counts_known_rational_roots(
        roots in rational_roots(5),
        k in small_nonzero_q(),
        c in 0i64..4,
        (lk, lp, lq) in bound_strategy(),
        (hk, hp, hq) in bound_strategy(),
    ) {
        let mut p = from_roots_mult(&roots).scale(&k);
        if c > 0 {
            p *= pq(&[c, 0, 1]); // s² + c: no real roots
        }
        let pool: Vec<Q> = roots.iter().map(|(r, _)| r.clone()).collect();
        let iv = Interval::new(make_bound(lk, lp, lq, &pool, true), make_bound(hk, hp, hq, &pool, false));
        let expected = roots.iter().filter(|(r, _)| iv.contains(r)).count();
        let expected_mult: usize = roots.iter().filter(|(r, _)| iv.contains(r)).map(|(_, m)| m).sum();
        prop_assert_eq!(count_real_roots(&p, &iv), Some(expected), "p = {}, iv = {:?}", p, iv);
        prop_assert_eq!(count_real_roots_with_multiplicity(&p, &iv), Some(expected_mult));
        prop_assert_eq!(count_real_roots(&p, &Interval::all()), Some(roots.len()));
    }

    /// Irrational roots ±√2, ±√3 next to rational ones, counted over Q.
    #[test]
    fn sturm_counts_irrational_roots(
        roots in rational_roots(3),
        with2 in any::<bool>(),
        with3 in any::<bool>(),
        (lk, lp, lq) in bound_strategy(),
        (hk, hp, hq) in bound_strategy(),
    ) {
        let mut p = from_roots_mult(&roots);
        let mut truth: Vec<Q23> = roots.iter().map(|(r, _)| Q23::from(r.clone())).collect();
        if with2 {
            p *= pq(&[-2, 0, 1]);
            truth.extend([Q23::sqrt2(), -Q23::sqrt2()]);
        }
        if with3 {
            p *= pq(&[-3, 0, 1]).pow(2);
            truth.extend([Q23::sqrt3(), -Q23::sqrt3()]);
        }
        let pool: Vec<Q> = roots.iter().map(|(r, _)| r.clone()).collect();
        let iv = Interval::new(make_bound(lk, lp, lq, &pool, true), make_bound(hk, hp, hq, &pool, false));
        let expected = truth.iter().filter(|r| contains23(&iv, r)).count();
        prop_assert_eq!(count_real_roots(&p, &iv), Some(expected));
    }

    #[test]
    fn isolation_of_mixed_roots(
        roots in rational_roots(4),
        with2 in any::<bool>(),
        (lk, lp, lq) in bound_strategy(),
        (hk, hp, hq) in bound_strategy(),
        wn in 1i64..8,
        wd in 1i64..40,
    ) {
        let mut p = from_roots_mult(&roots);
        let mut truth: Vec<Q23> = roots.iter().map(|(r, _)| Q23::from(r.clone())).collect();
        if with2 {
            p = p * pq(&[-2, 0, 1]) * pq(&[1, 0, 1]);
            truth.extend([Q23::sqrt2(), -Q23::sqrt2()]);
        }
        let pool: Vec<Q> = roots.iter().map(|(r, _)| r.clone()).collect();
        let iv = Interval::new(make_bound(lk, lp, lq, &pool, true), make_bound(hk, hp, hq, &pool, false));
        let width = Q::new(wn, wd);
        let out = isolate_real_roots(&p, &iv, &width).expect("nonzero p, positive width");
        let inside: Vec<Q23> = truth.into_iter().filter(|r| contains23(&iv, r)).collect();
        check_isolation(&out, &inside, &width);
        for ri in &out {
            if let RootInterval::Exact(x) = ri {
                prop_assert!(iv.contains(x) && p.eval(x).is_zero());
            }
        }
    }

    /// Polynomials over Q(√2,√3) with roots a + b√2 + c√3.
    #[test]
    fn counting_and_isolation_over_q23(
        raw in prop::collection::vec((-3i64..=3, -2i64..=2, -1i64..=1, 1usize..=2), 1..4),
        (lk, lp, lq) in bound_strategy(),
        (hk, hp, hq) in bound_strategy(),
    ) {
        let mut roots: Vec<(Q23, usize)> = Vec::new();
        for (a, b, c, m) in raw {
            let r = Q23::new(Q::from(a), Q::from(b), Q::from(c), Q::zero());
            if !roots.iter().any(|(x, _)| *x == r) {
                roots.push((r, m));
            }
        }
        let p = from_roots_mult(&roots);
        let pool: Vec<Q> = roots.iter().filter_map(|(r, _)| r.to_q()).collect();
        let iv = Interval::new(make_bound(lk, lp, lq, &pool, true), make_bound(hk, hp, hq, &pool, false));
        let inside: Vec<Q23> = roots.iter().map(|(r, _)| r.clone()).filter(|r| contains23(&iv, r)).collect();
        prop_assert_eq!(count_real_roots(&p, &iv), Some(inside.len()));
        let width = Q::new(1, 8);
        let out = isolate_real_roots(&p, &iv, &width).expect("nonzero p");
        check_isolation(&out, &inside, &width);
    }

    /// Every root of an arbitrary polynomial lies strictly inside the Cauchy bound.
    #[test]
    fn cauchy_bound_encloses_all_roots(p in nonzero_poly_q(6)) {
        let b = cauchy_root_bound(&p).expect("nonzero");
        prop_assert!(b > Q::zero());
        let outside = Interval::new(Bound::NegInf, Bound::Closed(-b.clone()));
        prop_assert_eq!(count_real_roots(&p, &outside), Some(0));
        prop_assert_eq!(count_real_roots(&p, &Interval::new(Bound::Closed(b), Bound::PosInf)), Some(0));
    }

    #[test]
    fn cauchy_bound_known_roots(roots in rational_roots(5), k in small_nonzero_q()) {
        let p = from_roots_mult(&roots).scale(&k);
        let b = cauchy_root_bound(&p).expect("nonzero");
        for (r, _) in &roots {
            prop_assert!(r.abs() < b);
        }
    }

    /// The last Sturm member is a constant multiple of gcd(p, p').
    #[test]
    fn sturm_sequence_ends_in_the_gcd(p in nonzero_poly_q(6)) {
        let seq = sturm_sequence(&p);
        prop_assert_eq!(&seq[0], &p);
        let last = seq.last().expect("nonempty for nonzero p");
        prop_assert_eq!(last.monic(), p.gcd(&p.derivative()));
    }

    #[test]
    fn sign_at_matches_eval(p in poly_q(5), x in small_q()) {
        prop_assert_eq!(sign_at(&p, &x), p.eval(&x).sign());
    }
}

#[test]
fn hand_examples() {
    let all = Interval::all();
    // s² − 2: ±√2
    let p = pq(&[-2, 0, 1]);
    assert_eq!(count_real_roots(&p, &all), Some(2));
    assert_eq!(
        count_real_roots(&p, &Interval::closed(qi(1), qi(2))),
        Some(1)
    );
    assert_eq!(count_real_roots(&p, &Interval::positive()), Some(1));
    assert_eq!(count_real_roots(&p, &Interval::negative()), Some(1));
    assert_eq!(
        count_real_roots(&p, &Interval::open(q(-7, 5), q(7, 5))),
        Some(0)
    );
    // (s − 1)²(s − 2): roots at both ends of [1, 2].
    let p = pq(&[-1, 1]).pow(2) * pq(&[-2, 1]);
    assert_eq!(
        count_real_roots(&p, &Interval::closed(qi(1), qi(2))),
        Some(2)
    );
    assert_eq!(count_real_roots(&p, &Interval::open(qi(1), qi(2))), Some(0));
    assert_eq!(
        count_real_roots(&p, &Interval::new(Bound::Open(qi(1)), Bound::Closed(qi(2)))),
        Some(1)
    );
    assert_eq!(
        count_real_roots(&p, &Interval::new(Bound::Closed(qi(1)), Bound::Open(qi(2)))),
        Some(1)
    );
    assert_eq!(
        count_real_roots(&p, &Interval::closed(qi(1), qi(1))),
        Some(1)
    );
    assert_eq!(
        count_real_roots(&p, &Interval::new(Bound::Open(qi(1)), Bound::Closed(qi(1)))),
        Some(0)
    );
    assert_eq!(
        count_real_roots(&p, &Interval::closed(qi(2), qi(1))),
        Some(0)
    );
    assert_eq!(count_real_roots_with_multiplicity(&p, &all), Some(3));
    // s² + 1: none; constants: none; zero: undefined.
    assert_eq!(count_real_roots(&pq(&[1, 0, 1]), &all), Some(0));
    assert_eq!(count_real_roots(&pq(&[-3]), &all), Some(0));
    assert_eq!(count_real_roots(&Poly::<Q>::zero(), &all), None);
    assert_eq!(isolate_real_roots(&Poly::<Q>::zero(), &all, &qi(1)), None);
    assert_eq!(isolate_real_roots(&pq(&[-2, 1]), &all, &qi(0)), None);
}

#[test]
fn isolation_examples() {
    // s(s − 1)(s + 1) on [0, 1]: both ends are roots and are reported exactly.
    let p = Poly::from_roots(&[qi(0), qi(1), qi(-1)]);
    let out = isolate_real_roots(&p, &Interval::closed(qi(0), qi(1)), &q(1, 10)).expect("ok");
    assert_eq!(
        out,
        vec![RootInterval::Exact(qi(0)), RootInterval::Exact(qi(1))]
    );
    let out = isolate_real_roots(&p, &Interval::open(qi(0), qi(1)), &q(1, 10)).expect("ok");
    assert!(out.is_empty());
    // A closed upper end that is a root, with another root just inside.
    let p = Poly::from_roots(&[qi(-3), q(-8, 3)]);
    let out = isolate_real_roots(&p, &Interval::closed(qi(-4), q(-8, 3)), &q(1, 4)).expect("ok");
    assert_eq!(out.len(), 2);
    assert!(out[0].contains(&qi(-3)) && out[0].width() <= q(1, 4));
    assert_eq!(out[1], RootInterval::Exact(q(-8, 3)));
    let out = isolate_real_roots(&p, &Interval::closed(q(-8, 3), q(-8, 3)), &q(1, 4)).expect("ok");
    assert_eq!(out, vec![RootInterval::Exact(q(-8, 3))]);
    // √2 to within 1/1000, from the Q23 side.
    let out = isolate_real_roots(&pq(&[-2, 0, 1]), &Interval::positive(), &q(1, 1000)).expect("ok");
    assert_eq!(out.len(), 1);
    let (lo, hi) = (out[0].lo().clone(), out[0].hi().clone());
    assert!(&lo * &lo < qi(2) && qi(2) < &hi * &hi && &hi - &lo <= q(1, 1000));
}

/// (s + √2)(s + √3)(s − 1/2) over Q23: counts and isolation on each side of 0.
#[test]
fn q23_roots_example() {
    let p = lin(&-Q23::sqrt2()) * lin(&-Q23::sqrt3()) * lin(&Q23::from(q(1, 2)));
    assert_eq!(count_real_roots(&p, &Interval::negative()), Some(2));
    assert_eq!(count_real_roots(&p, &Interval::positive()), Some(1));
    assert_eq!(
        count_real_roots(&p, &Interval::open(q(-9, 5), q(-3, 2))),
        Some(1)
    ); // −√3 ≈ −1.732
    assert_eq!(
        count_real_roots(&p, &Interval::open(q(-17, 10), q(-3, 2))),
        Some(0)
    );
    assert_eq!(
        count_real_roots(&p, &Interval::open(q(-3, 2), q(-7, 5))),
        Some(1)
    ); // −√2 ≈ −1.414
    let out = isolate_real_roots(&p, &Interval::all(), &q(1, 100)).expect("ok");
    check_isolation(
        &out,
        &[-Q23::sqrt3(), -Q23::sqrt2(), Q23::from(q(1, 2))],
        &q(1, 100),
    );
    assert_eq!(sign_at(&p, &qi(0)), Sign::Negative); // √2·√3·(−1/2) < 0
}
