//! The rational-function field F(s): field laws, canonical form, evaluation,
//! properness helpers, and polynomials over it.
#![allow(clippy::eq_op)] // a − a = 0 is one of the laws under test

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::{small_nonzero_q, small_q};
use rotorproof_field::{Field, Q};
use rotorproof_poly::{Poly, RatFn};

fn ratfn() -> impl Strategy<Value = RatFn<Q>> {
    (poly_q(4), nonzero_poly_q(4)).prop_map(|(n, d)| RatFn::new(n, d).expect("nonzero denominator"))
}

fn nonzero_ratfn() -> impl Strategy<Value = RatFn<Q>> {
    ratfn().prop_filter("nonzero", |r| !r.is_zero())
}

fn rf(num: &[i64], den: &[i64]) -> RatFn<Q> {
    RatFn::new(pq(num), pq(den)).expect("nonzero denominator")
}

fn check_canonical(r: &RatFn<Q>) {
    assert!(r.denom().is_monic());
    assert_eq!(
        r.numer().gcd(r.denom()).degree(),
        Some(0),
        "not in lowest terms: {r}"
    );
    if r.is_zero() {
        assert_eq!(r.denom(), &Poly::one());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn field_laws(a in ratfn(), b in ratfn(), c in ratfn()) {
        prop_assert_eq!(&a + &b, &b + &a);
        prop_assert_eq!(&a * &b, &b * &a);
        prop_assert_eq!((&a + &b) + &c, &a + &(&b + &c));
        prop_assert_eq!((&a * &b) * &c, &a * &(&b * &c));
        prop_assert_eq!(&a * &(&b + &c), &a * &b + &a * &c);
        prop_assert!((&a - &a).is_zero());
        prop_assert_eq!(&a + &RatFn::zero(), a.clone());
        prop_assert_eq!(&a * &RatFn::one(), a.clone());
        for r in [&a + &b, &a * &b, &a - &c, -a.clone()] {
            check_canonical(&r);
        }
    }

    #[test]
    fn inverses(a in nonzero_ratfn(), b in nonzero_ratfn()) {
        let ai = a.inv().expect("nonzero");
        prop_assert!((&a * &ai).is_one());
        prop_assert_eq!(&(&a / &b) * &b, a.clone());
        prop_assert_eq!(a.checked_div(&b), Some(&a / &b));
        prop_assert_eq!(a.checked_div(&RatFn::zero()), None);
        check_canonical(&ai);
        check_canonical(&(&a / &b));
    }

    /// Agrees with evaluating numerator and denominator as given (away from their poles).
    #[test]
    fn eval_matches_the_quotient(n in poly_q(4), d in nonzero_poly_q(4), x in small_q()) {
        let r = RatFn::new(n.clone(), d.clone()).expect("nonzero");
        let dx = d.eval(&x);
        if !dx.is_zero() {
            prop_assert_eq!(r.eval(&x), Some(n.eval(&x) / dx));
        }
    }

    /// Arithmetic is the pointwise arithmetic of functions.
    #[test]
    fn eval_is_a_field_map(a in ratfn(), b in ratfn(), x in small_q()) {
        if let (Some(ax), Some(bx)) = (a.eval(&x), b.eval(&x)) {
            prop_assert_eq!((&a + &b).eval(&x), Some(ax.clone() + bx.clone()));
            prop_assert_eq!((&a * &b).eval(&x), Some(ax.clone() * bx.clone()));
            if !bx.is_zero() {
                prop_assert_eq!((&a / &b).eval(&x), Some(ax / bx));
            }
        }
    }

    #[test]
    fn common_factors_cancel(n in poly_q(4), d in nonzero_poly_q(3), k in nonzero_poly_q(3), c in small_nonzero_q()) {
        let r = RatFn::new(n.clone(), d.clone()).expect("nonzero");
        let r2 = RatFn::new((&n * &k).scale(&c), (&d * &k).scale(&c)).expect("nonzero");
        prop_assert_eq!(&r, &r2);
        check_canonical(&r);
        // Cross-multiplication: n·den(r) = num(r)·d.
        prop_assert_eq!(&n * r.denom(), r.numer() * &d);
    }

    #[test]
    fn quotient_rule(a in ratfn(), b in ratfn()) {
        prop_assert_eq!((&a * &b).derivative(), &a.derivative() * &b + &a * &b.derivative());
    }

    #[test]
    fn relative_degree_adds(a in nonzero_ratfn(), b in nonzero_ratfn()) {
        let ra = a.relative_degree().expect("nonzero");
        let rb = b.relative_degree().expect("nonzero");
        prop_assert_eq!((&a * &b).relative_degree(), Some(ra + rb));
        prop_assert_eq!((&a * &b).leading_ratio(), Some(a.leading_ratio().expect("nonzero") * b.leading_ratio().expect("nonzero")));
    }

    /// Polynomials over F(s) have a working Euclidean algorithm too.
    #[test]
    fn division_over_ratfn_coefficients(a in prop::collection::vec(ratfn(), 0..3), b in prop::collection::vec(ratfn(), 1..3)) {
        let a = Poly::from_coeffs(a);
        let b = Poly::from_coeffs(b);
        if let Some((q, r)) = a.div_rem(&b) {
            prop_assert_eq!(&q * &b + &r, a);
            prop_assert!(r.is_zero() || r.degree() < b.degree());
        } else {
            prop_assert!(b.is_zero());
        }
    }
}

#[test]
fn canonical_examples() {
    // (s² − 1)/(s − 1) = s + 1
    assert_eq!(rf(&[-1, 0, 1], &[-1, 1]), RatFn::from_poly(pq(&[1, 1])));
    // (2s + 2)/(4s + 8) = (1/2)(s + 1)/(s + 2)
    let r = rf(&[2, 2], &[8, 4]);
    assert_eq!(r.denom(), &pq(&[2, 1]));
    assert_eq!(r.numer(), &Poly::from_coeffs(vec![q(1, 2), q(1, 2)]));
    assert!(RatFn::<Q>::new(pq(&[1]), Poly::zero()).is_none());
    let z = RatFn::new(Poly::zero(), pq(&[3, 1])).expect("nonzero denominator");
    assert!(z.is_zero());
    assert_eq!(z.denom(), &Poly::one());
    assert_eq!(RatFn::<Q>::from_q(&q(3, 7)), RatFn::constant(q(3, 7)));
    // 1/(s − 1) − 1/(s + 1) = 2/(s² − 1)
    assert_eq!(
        rf(&[1], &[-1, 1]) - rf(&[1], &[1, 1]),
        rf(&[2], &[-1, 0, 1])
    );
}

#[test]
fn evaluation_and_poles() {
    let r = rf(&[1, 1], &[-2, 1]); // (s + 1)/(s − 2)
    assert_eq!(r.eval(&qi(2)), None);
    assert_eq!(r.eval(&qi(3)), Some(qi(4)));
    // The removable singularity of (s² − 1)/(s − 1) is gone after reduction.
    assert_eq!(rf(&[-1, 0, 1], &[-1, 1]).eval(&qi(1)), Some(qi(2)));
}

#[test]
fn properness_and_limits() {
    let r = rf(&[1, 2], &[3, 0, 1]); // (2s + 1)/(s² + 3)
    assert_eq!(r.relative_degree(), Some(1));
    assert_eq!(r.leading_ratio(), Some(qi(2)));
    assert_eq!(r.high_frequency_coeff(), Some(qi(2)));
    assert_eq!(r.limit_at_infinity(0), Some(qi(0)));
    assert_eq!(r.limit_at_infinity(1), Some(qi(2)));
    assert_eq!(r.limit_at_infinity(2), None);
    assert!(r.is_proper() && r.is_strictly_proper() && !r.is_biproper());
    let b = rf(&[1, 3], &[2, 2]); // (3s + 1)/(2s + 2)
    assert_eq!(b.leading_ratio(), Some(q(3, 2)));
    assert!(b.is_proper() && !b.is_strictly_proper() && b.is_biproper());
    let improper = rf(&[0, 0, 1], &[1, 1]);
    assert_eq!(improper.relative_degree(), Some(-1));
    assert!(!improper.is_proper());
    let zero = RatFn::<Q>::zero();
    assert_eq!(zero.relative_degree(), None);
    assert_eq!(zero.leading_ratio(), None);
    assert!(zero.is_strictly_proper());
    assert_eq!(zero.limit_at_infinity(5), Some(qi(0)));
}

#[test]
fn derivative_example() {
    // d/ds 1/s = −1/s²
    assert_eq!(rf(&[1], &[0, 1]).derivative(), rf(&[-1], &[0, 0, 1]));
}

#[test]
fn display() {
    assert_eq!(
        rf(&[2, 1], &[1, 3, 1]).to_string(),
        "(s + 2)/(s^2 + 3s + 1)"
    );
    assert_eq!(rf(&[1], &[1, 1]).to_string(), "1/(s + 1)");
    assert_eq!(rf(&[-1], &[0, 1]).to_string(), "-1/s");
    assert_eq!(rf(&[1, 1], &[1]).to_string(), "s + 1");
    assert_eq!(
        rf(&[0, 1], &[0, 0, 0, 1]).display_with("p").to_string(),
        "1/(p^2)"
    );
    assert_eq!(RatFn::<Q>::zero().to_string(), "0");
}

/// A polynomial in s over Q(m): the gcd of (s + m)(s + 1) and (s + m)(s − 2) is s + m.
#[test]
fn polynomial_over_a_rational_function_field() {
    let m = RatFn::<Q>::x();
    let c = |n: i64| RatFn::<Q>::from_i64(n);
    let s_plus_m = Poly::from_coeffs(vec![m.clone(), c(1)]);
    let a = &s_plus_m * &Poly::from_coeffs(vec![c(1), c(1)]);
    let b = &s_plus_m * &Poly::from_coeffs(vec![c(-2), c(1)]);
    assert_eq!(a.gcd(&b), s_plus_m);
    // (s + m)(s + 1) at s = −m vanishes; at s = 1/m gives (1/m + m)(1/m + 1).
    assert!(a.eval(&-m.clone()).is_zero());
    let inv_m = m.inv().expect("m ≠ 0");
    let expected = (&inv_m + &m) * (&inv_m + &c(1));
    assert_eq!(a.eval(&inv_m), expected);
    assert_eq!(a.derivative(), Poly::from_coeffs(vec![&m + &c(1), c(2)]));
}
