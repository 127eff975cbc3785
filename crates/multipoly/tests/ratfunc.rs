//! RatFunc: field laws, canonical forms, substitution, derivatives, evaluation.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::small_q;
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::{MPoly, RatFunc, Var};
use std::collections::BTreeMap;
use std::hash::{BuildHasher, RandomState};

fn r(p: MPoly) -> RatFunc {
    RatFunc::from_poly(p)
}

fn frac(n: MPoly, d: MPoly) -> RatFunc {
    RatFunc::new(n, d).expect("nonzero denominator")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn field_laws(a in small_ratfunc(), b in small_ratfunc(), c in small_ratfunc()) {
        prop_assert_eq!(&a + &b, &b + &a);
        prop_assert_eq!(&a * &b, &b * &a);
        prop_assert_eq!((&a + &b) + &c, &a + (&b + &c));
        prop_assert_eq!((&a * &b) * &c, &a * (&b * &c));
        prop_assert_eq!(&a * (&b + &c), &a * &b + &a * &c);
        prop_assert!((&a - &a).is_zero());
        // Undoing an operation must cancel back to the same canonical value.
        prop_assert_eq!(&(&a + &b) - &b, a.clone());
        prop_assert_eq!(&a + RatFunc::zero(), a.clone());
        prop_assert_eq!(&a * RatFunc::one(), a.clone());
        for x in [&a, &b, &c, &(&a + &b), &(&a * &c), &(&b - &c)] {
            prop_assert!(is_canonical(x), "not canonical: {}", x);
        }
    }

    #[test]
    fn inverses(a in nonzero_ratfunc(), b in small_ratfunc()) {
        let inv = a.inv().unwrap();
        prop_assert!(is_canonical(&inv));
        prop_assert!((&a * &inv).is_one());
        prop_assert_eq!(&(&b / &a) * &a, b.clone());
        prop_assert_eq!(b.checked_div(&a), Some(&b * &inv));
        prop_assert_eq!(b.checked_div(&RatFunc::zero()), None);
        prop_assert_eq!(Field::pow(&a, 3), &a * &a * &a);
        prop_assert_eq!(a.powi(-2), Some(Field::pow(&inv, 2)));
    }

    #[test]
    fn equal_functions_compare_equal(n in small_poly(), d in nonzero_poly(), f in nonzero_poly(), k in rotorproof_field::testing::small_nonzero_q()) {
        let base = frac(n.clone(), d.clone());
        prop_assert_eq!(frac(&n * &f, &d * &f), base.clone());
        prop_assert_eq!(frac(n.scale(&k), d.scale(&k)), base.clone());
        prop_assert_eq!(r(n.clone()) / r(d.clone()), base.clone());
        let h = RandomState::new();
        prop_assert_eq!(h.hash_one(frac(&n * &f, &d * &f)), h.hash_one(&base));
        prop_assert_eq!(frac(&n * &f, &d * &f).to_string(), base.to_string());
    }

    #[test]
    fn sums_in_any_order_agree(a in small_ratfunc(), b in small_ratfunc(), c in small_ratfunc(), d in small_ratfunc()) {
        let s1 = ((&a + &b) + &c) + &d;
        let s2 = (&d + &b) + (&c + &a);
        let s3 = [&c, &a, &d, &b].into_iter().cloned().sum::<RatFunc>();
        prop_assert_eq!(&s1, &s2);
        prop_assert_eq!(&s1, &s3);
        // a·b − b·a and (a + b)² − a² − 2ab − b² vanish identically.
        prop_assert!((&a * &b - &b * &a).is_zero());
        let sq = Field::pow(&(&a + &b), 2) - &a * &a - (&a * &b) * RatFunc::from_i64(2) - &b * &b;
        prop_assert!(sq.is_zero(), "left {}", sq);
    }

    #[test]
    fn evaluation_matches_arithmetic(a in small_ratfunc(), b in small_ratfunc(), p in point()) {
        if let (Some(ea), Some(eb)) = (a.eval(&p), b.eval(&p)) {
            prop_assert_eq!((&a + &b).eval(&p), Some(&ea + &eb));
            prop_assert_eq!((&a - &b).eval(&p), Some(&ea - &eb));
            // The reduced product may be defined where a factor was not, never the reverse.
            prop_assert_eq!((&a * &b).eval(&p), Some(&ea * &eb));
            if !eb.is_zero() {
                prop_assert_eq!((&a / &b).eval(&p), Some(&ea / &eb));
            }
        }
    }

    #[test]
    fn substitution_commutes_with_arithmetic(a in small_ratfunc(), b in small_ratfunc(), k in small_q()) {
        let x = x();
        let sub = |f: &RatFunc| f.substitute(&x, &k);
        if let (Some(sa), Some(sb)) = (sub(&a), sub(&b)) {
            prop_assert!(is_canonical(&sa));
            prop_assert!(!sa.variables().contains(&x));
            if let Some(sab) = sub(&(&a * &b)) {
                prop_assert_eq!(sab, &sa * &sb);
            }
            if let Some(s) = sub(&(&a + &b)) {
                prop_assert_eq!(s, &sa + &sb);
            }
        }
    }

    #[test]
    fn substitute_ratfunc_matches_composition(a in small_ratfunc(), b in small_ratfunc(), s in small_ratfunc(), p in point()) {
        let x = x();
        if let (Some(sa), Some(sb), Some(sab)) =
            (a.substitute_ratfunc(&x, &s), b.substitute_ratfunc(&x, &s), (&a * &b).substitute_ratfunc(&x, &s))
        {
            prop_assert!(is_canonical(&sa));
            prop_assert_eq!(sab, &sa * &sb);
            // Evaluating the composite equals evaluating a at the moved point.
            if let (Some(es), Some(ecomp)) = (s.eval(&p), sa.eval(&p)) {
                let mut moved = p.clone();
                moved.insert(x.clone(), es);
                if let Some(ea) = a.eval(&moved) {
                    prop_assert_eq!(ecomp, ea);
                }
            }
        }
        // Substituting a constant agrees with the scalar substitution.
        if let Some(k) = s.as_constant() {
            prop_assert_eq!(a.substitute_ratfunc(&x, &s), a.substitute(&x, &k));
        }
    }

    #[test]
    fn derivative_rules(a in small_ratfunc(), b in nonzero_ratfunc()) {
        let x = x();
        let d = |f: &RatFunc| f.derivative(&x);
        prop_assert_eq!(d(&(&a * &b)), d(&a) * &b + &a * d(&b));
        prop_assert_eq!(d(&(&a / &b)), (d(&a) * &b - &a * d(&b)) / (&b * &b));
        prop_assert_eq!(d(&(&a + &b)), d(&a) + d(&b));
        prop_assert!(is_canonical(&d(&a)));
        prop_assert_eq!(d(&a).derivative(&y()), a.derivative(&y()).derivative(&x));
    }

    #[test]
    fn constants_behave_like_rationals(p in small_q(), k in small_q()) {
        let (rp, rk) = (RatFunc::constant(p.clone()), RatFunc::from_q(&k));
        prop_assert_eq!((&rp + &rk).as_constant(), Some(&p + &k));
        prop_assert_eq!((&rp * &rk).as_constant(), Some(&p * &k));
        prop_assert_eq!((&rp - &rk).as_constant(), Some(&p - &k));
        prop_assert_eq!(rp.checked_div(&rk).map(|x| x.as_constant()), k.inv().map(|ki| Some(&p * &ki)));
    }
}

#[test]
fn cancellation_examples() {
    let (m, j) = (v("m"), v("J"));
    assert_eq!(frac(&m * &m - &j * &j, &m - &j), r(&m + &j));
    assert_eq!(frac(&m - &j, &j - &m), RatFunc::from_i64(-1));
    let sum = frac(m.clone(), &m + &j) + frac(j.clone(), &m + &j);
    assert!(sum.is_one());
    // g = gcd(m(m+1), m) = m cancels against the numerator -m.
    assert_eq!(
        frac(c(1), &m * (&m + c(1))) - frac(c(1), m.clone()),
        frac(c(-1), &m + c(1))
    );
    let lhs = r(c(1)) / r(m.clone()) - r(c(1)) / r(j.clone());
    assert_eq!(lhs, frac(&j - &m, &m * &j));
    // 1/(m-J) + 1/(m+J) = 2m/(m^2 - J^2), denominator normal form -J^2 + m^2 → J^2 - m^2.
    let s = frac(c(1), &m - &j) + frac(c(1), &m + &j);
    assert_eq!(s.denom(), &(&j * &j - &m * &m));
    assert_eq!(s.numer(), &(m.scale(&Q::from(-2))));
}

#[test]
fn canonical_denominator_carries_no_scale() {
    let (m, g, jx) = (v("m"), v("g"), v("J_x"));
    let f = frac(&m * &g, jx.scale(&q(-3, 2)));
    assert_eq!(f.denom(), &jx);
    assert_eq!(f.numer(), &(&m * &g).scale(&q(-2, 3)));
    assert_eq!(RatFunc::zero().denom(), &MPoly::one());
    assert!((f.clone() - f).denom().is_one());
}

#[test]
fn display_examples() {
    let (m, g, jx, jy) = (v("m"), v("g"), v("J_x"), v("J_y"));
    assert_eq!(frac(&m * &g, jx.clone()).to_string(), "g*m/J_x");
    assert_eq!(frac(&m + c(1), &jx * &jy).to_string(), "(m + 1)/(J_x*J_y)");
    assert_eq!(frac(c(-1), m.scale(&q(2, 1))).to_string(), "-1/2/m");
    assert_eq!(frac(c(1), &m + &g).to_string(), "1/(g + m)");
    assert_eq!(frac(c(1), m.pow(2)).to_string(), "1/m^2");
    assert_eq!(r(m.clone()).to_string(), "m");
    assert_eq!(RatFunc::zero().to_string(), "0");
}

#[test]
fn poles_and_queries() {
    let (x, y) = (v("x"), v("y"));
    let f = frac(x.clone(), &y - c(1));
    let at = |a: i64, b: i64| -> BTreeMap<Var, Q> {
        [(common::x(), Q::from(a)), (common::y(), Q::from(b))].into()
    };
    assert_eq!(f.eval(&at(3, 1)), None);
    assert_eq!(f.eval(&at(3, 2)), Some(Q::from(3)));
    assert_eq!(f.substitute(&common::y(), &Q::from(1)), None);
    assert_eq!(
        f.substitute(&common::y(), &Q::from(3)),
        Some(frac(x.clone(), c(2)))
    );
    // The numerator's image can cancel against a denominator free of the variable.
    let h = frac(&x + &y, y.clone());
    assert_eq!(h.substitute(&common::x(), &Q::zero()), Some(RatFunc::one()));
    assert_eq!(
        frac(&x * &y + c(1), y.clone()).derivative(&common::x()),
        RatFunc::one()
    );
    assert_eq!(
        r(x.clone()).substitute_ratfunc(&common::x(), &frac(c(1), y.clone())),
        Some(frac(c(1), y.clone()))
    );
    assert_eq!(f.substitute_ratfunc(&common::y(), &r(c(1))), None);
    assert_eq!(f.variables().len(), 2);
    assert!(!f.is_constant() && f.as_constant().is_none() && !f.is_polynomial());
    assert_eq!(frac(c(3), c(6)).as_constant(), Some(q(1, 2)));
}

#[test]
#[should_panic(expected = "division by zero")]
fn division_by_zero_panics() {
    let _ = RatFunc::one() / RatFunc::zero();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn simultaneous_substitution_matches_evaluation(a in small_ratfunc(), rx in small_ratfunc(), ry in small_ratfunc(), p in point()) {
        let map: BTreeMap<Var, RatFunc> = [(x(), rx.clone()), (y(), ry.clone())].into();
        let Some(s) = a.substitute_many(&map) else { return Ok(()) };
        prop_assert!(is_canonical(&s));
        if let (Some(ex), Some(ey), Some(es)) = (rx.eval(&p), ry.eval(&p), s.eval(&p)) {
            let mut moved = p.clone();
            moved.insert(x(), ex);
            moved.insert(y(), ey);
            if let Some(ea) = a.eval(&moved) {
                prop_assert_eq!(es, ea);
            }
        }
        // Swapping x and y twice is the identity.
        let swap: BTreeMap<Var, RatFunc> = [(x(), RatFunc::var(y())), (y(), RatFunc::var(x()))].into();
        let twice = a.substitute_many(&swap).and_then(|b| b.substitute_many(&swap));
        prop_assert_eq!(twice, Some(a.clone()));
    }
}

/// A sum whose common factor sits in the gcd of the denominators must still
/// come out reduced (reported once by the interactor work).
#[test]
fn sums_are_reduced_through_the_denominator_gcd() {
    let (jx, jy, t) = (RatFunc::var("J_x"), RatFunc::var("J_y"), RatFunc::var("t"));
    let one = RatFunc::one();
    let a = (&jx * &t + &jy * &t) / (&jx * &jy * (&t * &t + &one));
    let b = -(t.clone()) / (&jy * (&t * &t + &one));
    let expect = &t / &(&jx * (&t * &t + &one));
    assert_eq!(a + b, expect);
}
