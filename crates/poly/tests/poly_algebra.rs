//! Ring laws, Euclidean division, gcd, derivatives, composition and square-free parts.
#![allow(clippy::eq_op)] // a − a = 0 is one of the laws under test

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::{small_nonzero_q, small_q, small_q23};
use rotorproof_field::{Field, Q, Q23};
use rotorproof_poly::Poly;

fn check_ring_laws<F: Field>(a: &Poly<F>, b: &Poly<F>, c: &Poly<F>) {
    assert_eq!(a + b, b + a);
    assert_eq!(a * b, b * a);
    assert_eq!((a + b) + c, a + (b + c));
    assert_eq!((a * b) * c, a * (b * c));
    assert_eq!(a * (b + c), a * b + a * c);
    assert_eq!(a + &Poly::zero(), a.clone());
    assert_eq!(a * &Poly::one(), a.clone());
    assert!((a - a).is_zero());
    assert_eq!(a + &(-a), Poly::zero());
    assert_eq!(a - b, a + &(-b));
}

/// Evaluation is a ring map: checks the operations against the field itself.
fn check_eval_hom<F: Field>(a: &Poly<F>, b: &Poly<F>, x: &F) {
    assert_eq!((a + b).eval(x), a.eval(x) + b.eval(x));
    assert_eq!((a * b).eval(x), a.eval(x) * b.eval(x));
    assert_eq!((a - b).eval(x), a.eval(x) - b.eval(x));
}

fn check_trimmed<F: Field>(p: &Poly<F>) {
    match p.degree() {
        None => assert!(p.coeffs().is_empty()),
        Some(d) => {
            assert_eq!(p.coeffs().len(), d + 1);
            assert!(!p.leading_coeff().expect("nonzero").is_zero());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn ring_laws_q(a in poly_q(5), b in poly_q(5), c in poly_q(5)) {
        check_ring_laws(&a, &b, &c);
        for p in [&a, &b, &c, &(&a - &a), &(&a * &b), &(&a + &b)] {
            check_trimmed(p);
        }
    }

    #[test]
    fn ring_laws_q23(a in poly_q23(3), b in poly_q23(3), c in poly_q23(3)) {
        check_ring_laws(&a, &b, &c);
        check_trimmed(&(&a * &b));
    }

    #[test]
    fn eval_is_a_ring_map_q(a in poly_q(5), b in poly_q(5), x in small_q()) {
        check_eval_hom(&a, &b, &x);
    }

    #[test]
    fn eval_is_a_ring_map_q23(a in poly_q23(3), b in poly_q23(3), x in small_q23()) {
        check_eval_hom(&a, &b, &x);
    }

    #[test]
    fn trailing_zeros_do_not_matter(c in prop::collection::vec(small_q(), 0..5), extra in 0usize..4) {
        let mut padded = c.clone();
        padded.extend(std::iter::repeat_n(Q::zero(), extra));
        prop_assert_eq!(Poly::from_coeffs(padded), Poly::from_coeffs(c));
    }

    #[test]
    fn scalar_mul_matches_constant_mul(a in poly_q(5), k in small_q()) {
        prop_assert_eq!(a.scale(&k), &a * &Poly::constant(k.clone()));
        prop_assert_eq!(a.clone() * k.clone(), a.scale(&k));
    }

    #[test]
    fn division_identity_q(a in poly_q(7), b in nonzero_poly_q(4)) {
        let (q, r) = a.div_rem(&b).expect("nonzero divisor");
        prop_assert_eq!(&q * &b + &r, a.clone());
        prop_assert!(r.is_zero() || r.degree() < b.degree());
        prop_assert_eq!((&a * &b).div_exact(&b), Some(a.clone()));
    }

    #[test]
    fn division_identity_q23(a in poly_q23(4), b in poly_q23(3).prop_filter("nonzero", |p| !p.is_zero())) {
        let (q, r) = a.div_rem(&b).expect("nonzero divisor");
        prop_assert_eq!(&q * &b + &r, a.clone());
        prop_assert!(r.is_zero() || r.degree() < b.degree());
    }

    #[test]
    fn gcd_properties(a in poly_q(5), b in poly_q(5), c in nonzero_poly_q(3)) {
        let g = a.gcd(&b);
        if a.is_zero() && b.is_zero() {
            prop_assert!(g.is_zero());
        } else {
            prop_assert!(g.is_monic());
            prop_assert!(a.is_divisible_by(&g));
            prop_assert!(b.is_divisible_by(&g));
            // Greatest: any common divisor divides g, e.g. c in gcd(a·c, b·c).
            let gc = (&a * &c).gcd(&(&b * &c));
            prop_assert_eq!(gc, (&g * &c).monic());
        }
        prop_assert_eq!(a.gcd(&b), b.gcd(&a));
    }

    #[test]
    fn extended_gcd_bezout(a in poly_q(5), b in poly_q(5)) {
        let (g, u, v) = a.extended_gcd(&b);
        prop_assert_eq!(&g, &a.gcd(&b));
        prop_assert_eq!(&u * &a + &v * &b, g);
    }

    #[test]
    fn extended_gcd_bezout_q23(a in poly_q23(3), b in poly_q23(3)) {
        let (g, u, v) = a.extended_gcd(&b);
        prop_assert!(g.is_zero() || g.is_monic());
        prop_assert_eq!(&u * &a + &v * &b, g.clone());
        prop_assert!(a.is_divisible_by(&g) && b.is_divisible_by(&g));
    }

    #[test]
    fn derivative_product_rule(a in poly_q(5), b in poly_q(5)) {
        prop_assert_eq!((&a * &b).derivative(), &a.derivative() * &b + &a * &b.derivative());
        prop_assert_eq!((&a + &b).derivative(), a.derivative() + b.derivative());
    }

    #[test]
    fn derivative_of_power(k in 0usize..7, c in small_nonzero_q()) {
        let p = Poly::monomial(c.clone(), k);
        let expected = if k == 0 { Poly::zero() } else { Poly::monomial(c * Q::from(k as i64), k - 1) };
        prop_assert_eq!(p.derivative(), expected);
    }

    #[test]
    fn taylor_shift_is_composition(p in poly_q(6), a in small_q(), x in small_q()) {
        let shifted = p.taylor_shift(&a);
        prop_assert_eq!(&shifted, &p.compose(&Poly::from_coeffs(vec![a.clone(), Q::one()])));
        prop_assert_eq!(shifted.eval(&x), p.eval(&(&x + &a)));
        prop_assert_eq!(shifted.taylor_shift(&-a), p);
    }

    #[test]
    fn taylor_shift_q23(p in poly_q23(3), a in small_q23(), x in small_q23()) {
        prop_assert_eq!(p.taylor_shift(&a).eval(&x), p.eval(&(x + a)));
    }

    #[test]
    fn compose_evaluates(p in poly_q(4), r in poly_q(3), x in small_q()) {
        prop_assert_eq!(p.compose(&r).eval(&x), p.eval(&r.eval(&x)));
        prop_assert_eq!(p.eval_poly(&r), p.compose(&r));
    }

    #[test]
    fn reflect_and_pow(p in poly_q(5), x in small_q(), e in 0u32..4) {
        prop_assert_eq!(p.reflect().eval(&x), p.eval(&-x.clone()));
        prop_assert_eq!(p.pow(e).eval(&x), p.eval(&x).pow(e));
    }

    #[test]
    fn square_free_part_of_known_roots(roots in rational_roots(4), k in small_nonzero_q()) {
        let p = from_roots_mult(&roots).scale(&k);
        let distinct: Vec<Q> = roots.iter().map(|(r, _)| r.clone()).collect();
        let sf = p.square_free_part();
        prop_assert_eq!(&sf, &Poly::from_roots(&distinct));
        prop_assert!(sf.is_square_free());
        for r in &distinct {
            prop_assert!(sf.eval(r).is_zero());
        }
        let expect_sf = roots.iter().all(|(_, m)| *m == 1);
        prop_assert_eq!(p.is_square_free(), expect_sf);
    }

    #[test]
    fn square_free_part_general(p in nonzero_poly_q(6)) {
        let sf = p.square_free_part();
        prop_assert!(sf.is_square_free() || sf.degree() == Some(0));
        // Same roots: sf | p, and p | sf^deg p.
        prop_assert!(p.is_divisible_by(&sf));
        let n = p.degree().unwrap_or(0) as u32;
        prop_assert!(sf.pow(n.max(1)).is_divisible_by(&p) || p.degree() == Some(0));
    }

    #[test]
    fn square_free_decomposition_rebuilds(roots in rational_roots(4), k in small_nonzero_q()) {
        let p = from_roots_mult(&roots).scale(&k);
        let parts = p.square_free_decomposition();
        let rebuilt = parts.iter().fold(Poly::constant(k.clone()), |acc, (f, m)| acc * f.pow(*m as u32));
        prop_assert_eq!(rebuilt, p);
        for (f, m) in &parts {
            prop_assert!(f.is_monic() && f.is_square_free());
            // Each factor holds exactly the roots of that multiplicity.
            let expected: Vec<Q> = roots.iter().filter(|(_, mm)| mm == m).map(|(r, _)| r.clone()).collect();
            prop_assert_eq!(f, &Poly::from_roots(&expected));
        }
    }
}

#[test]
fn basic_constructors() {
    let s = Poly::<Q>::x();
    assert_eq!(s.degree(), Some(1));
    assert_eq!(Poly::<Q>::zero().degree(), None);
    assert_eq!(Poly::<Q>::one().degree(), Some(0));
    assert_eq!(Poly::monomial(qi(3), 2), pq(&[0, 0, 3]));
    assert!(Poly::monomial(qi(0), 4).is_zero());
    assert_eq!(pq(&[1, 2, 0, 0]).degree(), Some(1));
    assert_eq!(pq(&[1, 2]).coeff(5), qi(0));
    assert_eq!(pq(&[1, 2, 3]).leading_coeff(), Some(&qi(3)));
    assert_eq!(pq(&[2, 4]).monic(), Poly::from_coeffs(vec![q(1, 2), qi(1)]));
    assert!(pq(&[5, 1]).is_monic() && !pq(&[5, 2]).is_monic() && !Poly::<Q>::zero().is_monic());
    assert_eq!(Poly::from_roots(&[qi(1), qi(2)]), pq(&[2, -3, 1]));
    assert_eq!(pq(&[1, 1]).pow(3), pq(&[1, 3, 3, 1]));
    assert_eq!(pq(&[1, 1]).mul_x_pow(2), pq(&[0, 0, 1, 1]));
}

#[test]
fn division_by_zero_is_none() {
    assert!(pq(&[1, 2]).div_rem(&Poly::zero()).is_none());
    assert!(pq(&[1, 2]).div_exact(&Poly::zero()).is_none());
    assert_eq!(pq(&[1, 0, 1]).div_exact(&pq(&[1, 1])), None);
    // (s³ − 1) = (s − 1)(s² + s + 1)
    assert_eq!(
        pq(&[-1, 0, 0, 1]).div_exact(&pq(&[-1, 1])),
        Some(pq(&[1, 1, 1]))
    );
    let (q0, r0) = pq(&[1, 0, 1]).div_rem(&pq(&[0, 2])).expect("nonzero");
    assert_eq!(
        (q0, r0),
        (Poly::from_coeffs(vec![qi(0), q(1, 2)]), pq(&[1]))
    );
}

#[test]
fn gcd_examples() {
    // gcd((s−1)(s+2), (s−1)(s−3)) = s − 1
    let a = pq(&[-1, 1]) * pq(&[2, 1]);
    let b = pq(&[-1, 1]).scale(&qi(5)) * pq(&[-3, 1]);
    assert_eq!(a.gcd(&b), pq(&[-1, 1]));
    assert_eq!(pq(&[1, 1]).gcd(&pq(&[2, 1])), Poly::one());
    assert!(Poly::<Q>::zero().gcd(&Poly::zero()).is_zero());
    assert_eq!(
        Poly::zero().gcd(&pq(&[3, 6])),
        Poly::from_coeffs(vec![q(1, 2), qi(1)])
    );
    let (g, u, v) = Poly::<Q>::zero().extended_gcd(&Poly::zero());
    assert!(g.is_zero() && u.is_zero() && v.is_zero());
}

#[test]
fn square_free_examples() {
    // (s − 1)²(s + 2)³ → (s − 1)(s + 2)
    let p = pq(&[-1, 1]).pow(2) * pq(&[2, 1]).pow(3);
    assert_eq!(p.square_free_part(), pq(&[-2, 1, 1]));
    assert_eq!(
        p.square_free_decomposition(),
        vec![(pq(&[-1, 1]), 2), (pq(&[2, 1]), 3)]
    );
    assert!(Poly::<Q>::zero().square_free_part().is_zero());
    assert_eq!(pq(&[7]).square_free_part(), Poly::one());
    assert!(pq(&[7]).square_free_decomposition().is_empty());
    // s² + 1 has no real roots but is square-free.
    assert!(pq(&[1, 0, 1]).is_square_free());
    assert!(!pq(&[1, 2, 1]).is_square_free());
}

#[test]
fn q23_products_are_exact() {
    let r2 = Q23::sqrt2();
    let r3 = Q23::sqrt3();
    // (s + √2)(s − √2) = s² − 2
    let p = lin(&-r2.clone()) * lin(&r2);
    assert_eq!(
        p,
        Poly::from_coeffs(vec![Q23::from(-2), Q23::zero(), Q23::one()])
    );
    // (s + √2)(s + √3) = s² + (√2 + √3)s + √6
    let p = lin(&-r2.clone()) * lin(&-r3.clone());
    assert_eq!(
        p.coeffs(),
        &[Q23::sqrt6(), r2.clone() + r3.clone(), Q23::one()]
    );
    assert!(p.eval(&-r3.clone()).is_zero());
    assert_eq!(p.gcd(&(lin(&-r2.clone()) * lin(&r3))), lin(&-r2));
}

#[test]
fn display() {
    assert_eq!(pq(&[2, -3, 1]).to_string(), "s^2 - 3s + 2");
    assert_eq!(pq(&[-1, 0, -1]).to_string(), "-s^2 - 1");
    assert_eq!(pq(&[0, 1]).to_string(), "s");
    assert_eq!(Poly::<Q>::zero().to_string(), "0");
    assert_eq!(pq(&[-4]).to_string(), "-4");
    assert_eq!(
        Poly::from_coeffs(vec![q(3, 4), q(-1, 2), qi(1)]).to_string(),
        "s^2 - (1/2)s + 3/4"
    );
    assert_eq!(
        pq(&[1, 2, 0, 5]).display_with("z").to_string(),
        "5z^3 + 2z + 1"
    );
    let p = Poly::from_coeffs(vec![Q23::one() + Q23::sqrt3(), Q23::sqrt2()]);
    assert_eq!(p.to_string(), "(√2)s + (1 + √3)");
    assert_eq!(
        Poly::from_coeffs(vec![Q23::zero(), -Q23::sqrt2()]).to_string(),
        "-(√2)s"
    );
}
