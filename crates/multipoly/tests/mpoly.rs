//! Ring laws, evaluation, substitution, derivatives and normal forms of MPoly.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::small_q;
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::{MPoly, Monomial, Var};
use std::collections::BTreeMap;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn ring_laws(a in small_poly(), b in small_poly(), c in small_poly()) {
        prop_assert_eq!(&a + &b, &b + &a);
        prop_assert_eq!(&a * &b, &b * &a);
        prop_assert_eq!((&a + &b) + &c, &a + (&b + &c));
        prop_assert_eq!((&a * &b) * &c, &a * (&b * &c));
        prop_assert_eq!(&a * (&b + &c), &a * &b + &a * &c);
        prop_assert_eq!(&a + MPoly::zero(), a.clone());
        prop_assert_eq!(&a * MPoly::one(), a.clone());
        prop_assert!((&a - &a).is_zero());
        prop_assert_eq!(&a - &b, -(&b - &a));
        prop_assert_eq!(a.pow(3), &a * &a * &a);
    }

    #[test]
    fn evaluation_is_a_ring_homomorphism(a in small_poly(), b in small_poly(), p in point()) {
        let (ea, eb) = (a.eval(&p).unwrap(), b.eval(&p).unwrap());
        prop_assert_eq!((&a + &b).eval(&p).unwrap(), &ea + &eb);
        prop_assert_eq!((&a * &b).eval(&p).unwrap(), &ea * &eb);
        prop_assert_eq!((&a - &b).eval(&p).unwrap(), &ea - &eb);
    }

    #[test]
    fn exact_division_recovers_factors_and_rejects_the_rest(a in small_poly(), b in nonconstant_poly()) {
        prop_assert_eq!((&a * &b).div_exact(&b), Some(a.clone()));
        // b | a*b + 1 would force b | 1.
        prop_assert_eq!((&a * &b + c(1)).div_exact(&b), None);
        prop_assert_eq!(a.div_exact(&MPoly::zero()), None);
    }

    #[test]
    fn degrees_add_under_multiplication(a in nonzero_poly(), b in nonzero_poly()) {
        let ab = &a * &b;
        prop_assert_eq!(ab.total_degree(), a.total_degree() + b.total_degree());
        for w in xyz() {
            prop_assert_eq!(ab.degree_in(&w), a.degree_in(&w) + b.degree_in(&w));
        }
    }

    #[test]
    fn substitution_commutes_with_arithmetic(a in small_poly(), b in small_poly(), r in small_q(), p in small_poly()) {
        let x = x();
        prop_assert_eq!((&a * &b).substitute(&x, &r), a.substitute(&x, &r) * b.substitute(&x, &r));
        prop_assert_eq!((&a + &b).substitute(&x, &r), a.substitute(&x, &r) + b.substitute(&x, &r));
        prop_assert_eq!((&a * &b).substitute_poly(&x, &p), a.substitute_poly(&x, &p) * b.substitute_poly(&x, &p));
        prop_assert!(a.substitute(&x, &r).degree_in(&x) == 0);
        prop_assert_eq!(a.substitute(&x, &r), a.substitute_poly(&x, &MPoly::constant(r.clone())));
    }

    #[test]
    fn substitute_poly_matches_evaluation(a in small_poly(), p in small_poly(), pt in point()) {
        let x = x();
        let mut moved = pt.clone();
        moved.insert(x.clone(), p.eval(&pt).unwrap());
        prop_assert_eq!(a.substitute_poly(&x, &p).eval(&pt).unwrap(), a.eval(&moved).unwrap());
        // Partial substitution followed by the rest is full evaluation.
        let only_x: BTreeMap<Var, Q> = [(x.clone(), pt[&x].clone())].into();
        prop_assert_eq!(a.substitute_all(&only_x).eval(&pt), a.eval(&pt));
        prop_assert_eq!(a.substitute_all(&pt).as_constant(), a.eval(&pt));
    }

    #[test]
    fn derivative_rules(a in small_poly(), b in small_poly(), k in small_q()) {
        let x = x();
        prop_assert_eq!((&a * &b).derivative(&x), a.derivative(&x) * &b + &a * b.derivative(&x));
        prop_assert_eq!((a.scale(&k) + &b).derivative(&x), a.derivative(&x).scale(&k) + b.derivative(&x));
        // Mixed partials commute.
        prop_assert_eq!(a.derivative(&x).derivative(&y()), a.derivative(&y()).derivative(&x));
        // Chain rule for x := b.
        let lhs = a.substitute_poly(&x, &b).derivative(&y());
        let rhs = a.derivative(&x).substitute_poly(&x, &b) * b.derivative(&y()) + a.derivative(&y()).substitute_poly(&x, &b);
        prop_assert_eq!(lhs, rhs);
    }

    #[test]
    fn content_and_normal_form(a in nonzero_poly(), k in rotorproof_field::testing::small_nonzero_q()) {
        prop_assert_eq!(a.primitive_part().scale(&a.content()), a.clone());
        prop_assert!(a.content() > Q::zero());
        prop_assert!(a.primitive_part().terms().all(|(_, c)| c.is_integer()));
        prop_assert!(is_normal(&a.normalized()));
        prop_assert_eq!(a.scale(&k).normalized(), a.normalized());
        prop_assert_eq!(a.normalized().scale(&a.unit()), a.clone());
    }

    #[test]
    fn coefficient_views_round_trip(a in small_poly()) {
        for w in xyz() {
            let cs = a.coeffs_in(&w);
            prop_assert!(cs.iter().all(|c| c.degree_in(&w) == 0));
            prop_assert_eq!(MPoly::from_coeffs_in(&w, &cs), a.clone());
        }
        let rebuilt = MPoly::from_terms(a.terms().map(|(m, c)| (m.clone(), c.clone())).rev());
        prop_assert_eq!(rebuilt, a.clone());
        for (m, c) in a.terms() {
            prop_assert_eq!(&a.coeff(m), c);
        }
    }

    #[test]
    fn equal_polynomials_built_differently_are_identical(a in small_poly(), b in small_poly()) {
        let lhs = (&a + &b) * (&a - &b);
        let rhs = &a * &a - &b * &b;
        prop_assert_eq!(format!("{lhs}"), format!("{rhs}"));
        use std::hash::{BuildHasher, RandomState};
        let h = RandomState::new();
        prop_assert_eq!(h.hash_one(&lhs), h.hash_one(&rhs));
    }
}

#[test]
fn display_is_deterministic_and_readable() {
    let p = v("m") * v("J_x").pow(2) * c(2) - v("t").scale(&q(3, 2)) + c(1);
    // Variables sort by name (uppercase before lowercase), degree first.
    assert_eq!(p.to_string(), "2*J_x^2*m - 3/2*t + 1");
    assert_eq!(MPoly::zero().to_string(), "0");
    assert_eq!((-v("x")).to_string(), "-x");
    assert_eq!((v("x") - v("y")).pow(2).to_string(), "x^2 - 2*x*y + y^2");
    assert_eq!(MPoly::constant(q(-5, 3)).to_string(), "-5/3");
}

#[test]
fn monomial_order_is_graded_lex() {
    let m = |fs: &[(&str, u32)]| Monomial::new(fs.iter().map(|(n, e)| (Var::new(n), *e)));
    assert!(m(&[("x", 2)]) > m(&[("x", 1), ("y", 1)]));
    assert!(m(&[("x", 1), ("y", 1)]) > m(&[("y", 2)]));
    assert!(m(&[("z", 3)]) > m(&[("x", 2)]));
    assert!(m(&[("x", 1)]) > m(&[("y", 1)]));
    assert!(m(&[("y", 1)]) > Monomial::one());
    assert_eq!(m(&[("y", 1), ("x", 2), ("y", 2)]), m(&[("x", 2), ("y", 3)]));
    assert_eq!(
        m(&[("x", 2), ("y", 3)]).div(&m(&[("y", 3)])),
        Some(m(&[("x", 2)]))
    );
    assert_eq!(m(&[("x", 2)]).div(&m(&[("y", 1)])), None);
    assert!(Var::new("J_x") < Var::new("c_t") && Var::new("c_t") < Var::new("m"));
}

#[test]
fn basic_queries() {
    let p = v("x").pow(3) * v("y") + c(4);
    assert_eq!(p.degree_in(&x()), 3);
    assert_eq!(p.degree_in(&z()), 0);
    assert_eq!(p.total_degree(), 4);
    assert_eq!(
        p.variables().into_iter().collect::<Vec<_>>(),
        vec![x(), y()]
    );
    assert!(!p.is_constant());
    assert_eq!(p.as_constant(), None);
    assert_eq!(c(7).as_constant(), Some(Q::from(7)));
    assert_eq!(MPoly::zero().as_constant(), Some(Q::zero()));
    let incomplete: BTreeMap<Var, Q> = [(x(), Q::from(2))].into();
    assert_eq!(p.eval(&incomplete), None);
    assert_eq!(p.substitute(&x(), &Q::from(2)), v("y") * c(8) + c(4));
    assert_eq!(p.derivative(&x()), v("x").pow(2) * v("y") * c(3));
}

fn bigger_poly() -> impl Strategy<Value = MPoly> {
    poly_over(xyz().to_vec(), 3, 10)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// Products and quotients big enough for the packed fast paths agree with
    /// term-by-term multiplication (the general representation).
    #[test]
    fn packed_arithmetic_matches_the_general_path(a in bigger_poly(), b in bigger_poly(), pt in point()) {
        let termwise: MPoly = a.terms().map(|(m, c)| MPoly::monomial(m.clone(), c.clone()) * &b).sum();
        let ab = &a * &b;
        prop_assert_eq!(&ab, &termwise);
        prop_assert_eq!(ab.eval(&pt), Some(a.eval(&pt).unwrap() * b.eval(&pt).unwrap()));
        if !b.is_zero() {
            prop_assert_eq!(ab.div_exact(&b), Some(a.clone()));
            if !b.is_constant() {
                prop_assert_eq!((&ab + &c(1)).div_exact(&b), None);
                prop_assert_eq!((&ab + &v("x").pow(7)).div_exact(&b), (v("x").pow(7)).div_exact(&b).map(|q| &a + &q));
            }
        }
    }
}

#[test]
fn exponents_and_variable_counts_beyond_the_packing() {
    // Degree sums above 255 and more than 16 variables take the general path.
    let a = v("x").pow(130) + v("y") * c(3) + c(1);
    let b = v("x").pow(130) * v("y") - c(2);
    let ab = &a * &b;
    assert_eq!(ab.degree_in(&x()), 260);
    assert_eq!(ab.div_exact(&b), Some(a.clone()));
    assert_eq!(
        ab,
        a.terms()
            .map(|(m, k)| MPoly::monomial(m.clone(), k.clone()) * &b)
            .sum::<MPoly>()
    );
    let many: MPoly = (0..20).map(|i| v(&format!("p{i:02}")) * c(i + 1)).sum();
    let other: MPoly = (0..20)
        .map(|i| v(&format!("p{i:02}")).pow(2))
        .sum::<MPoly>()
        + c(1);
    let prod = &many * &other;
    assert_eq!(prod.div_exact(&other), Some(many.clone()));
    assert_eq!(prod.div_exact(&many), Some(other.clone()));
    assert_eq!(prod.num_terms(), 20 * 20 + 20);
}
