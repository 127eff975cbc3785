//! The multivariate gcd: divisibility, maximality, normalisation, and
//! agreement of the individual strategies.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::small_nonzero_q;
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::internals::{gcd_heu, gcd_modular, gcd_prs};
use rotorproof_multipoly::{MPoly, gcd, lcm};

fn divides(d: &MPoly, p: &MPoly) -> bool {
    p.div_exact(d).is_some()
}

/// Irreducible by construction: degree 1 in `lead` with coefficient 1.
fn linear_in(lead: &str, tail: MPoly) -> MPoly {
    v(lead) + tail
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn gcd_divides_both_and_leaves_coprime_cofactors(a in small_poly(), b in small_poly()) {
        let g = gcd(&a, &b);
        prop_assert!(is_normal(&g));
        if a.is_zero() && b.is_zero() {
            prop_assert!(g.is_zero());
        } else {
            prop_assert!(divides(&g, &a) && divides(&g, &b));
            let (ca, cb) = (a.div_exact(&g).unwrap(), b.div_exact(&g).unwrap());
            prop_assert!(gcd(&ca, &cb).is_one() || ca.is_zero() || cb.is_zero());
        }
    }

    #[test]
    fn common_factors_are_found(a in nonzero_poly(), b in nonzero_poly(), f in nonzero_poly()) {
        let g = gcd(&(&a * &f), &(&b * &f));
        prop_assert!(divides(&f, &g), "gcd {} misses the factor {}", g, f);
        prop_assert!(divides(&g, &(&a * &f)) && divides(&g, &(&b * &f)));
        prop_assert!(divides(&gcd(&a, &b), &g.div_exact(&f.normalized()).unwrap()));
    }

    #[test]
    fn planted_gcd_is_recovered_exactly(
        ga in poly_over(vec![y(), z()], 2, 3),
        hb in poly_over(vec![x(), z()], 2, 3),
        f in nonzero_poly(),
    ) {
        // x + ga(y, z) and y + hb(x, z) are irreducible (degree 1 in x, resp. y,
        // with a constant leading coefficient), hence coprime unless associate.
        let a = linear_in("x", ga);
        let b = linear_in("y", hb);
        prop_assume!(a.normalized() != b.normalized());
        prop_assert_eq!(gcd(&(&a * &f), &(&b * &f)), f.normalized());
        // gcd(a² f, a b f) = a f · gcd(a, b) = a f.
        prop_assert_eq!(gcd(&(&a * &a * &f), &(&a * &b * &f)), (&a * &f).normalized());
    }

    #[test]
    fn normalisation_is_independent_of_scale_and_order(a in small_poly(), b in small_poly(), k in small_nonzero_q()) {
        let g = gcd(&a, &b);
        prop_assert_eq!(gcd(&b, &a), g.clone());
        prop_assert_eq!(gcd(&a.scale(&k), &b), g.clone());
        prop_assert_eq!(gcd(&a, &MPoly::zero()), a.normalized());
        prop_assert_eq!(gcd(&a, &a), a.normalized());
    }

    #[test]
    fn strategies_agree(a in small_poly(), b in small_poly(), f in nonconstant_poly()) {
        let (af, bf) = (&a * &f, &b * &f);
        let g = gcd(&af, &bf);
        prop_assert_eq!(gcd_prs(&af, &bf), g.clone());
        prop_assert_eq!(gcd_modular(&af, &bf), Some(g.clone()));
        if let Some(h) = gcd_heu(&af, &bf) {
            // The heuristic alone only promises a common divisor.
            prop_assert!(divides(&h, &af) && divides(&h, &bf) && divides(&h, &g));
        }
    }

    #[test]
    fn lcm_is_the_least_common_multiple(a in nonzero_poly(), b in nonzero_poly()) {
        let l = lcm(&a, &b);
        prop_assert!(divides(&a, &l) && divides(&b, &l));
        prop_assert_eq!((&l * &gcd(&a, &b)).normalized(), (&a * &b).normalized());
    }
}

fn five_vars() -> Vec<rotorproof_multipoly::Var> {
    ["u", "w", "x", "y", "z"]
        .map(rotorproof_multipoly::Var::new)
        .to_vec()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Five variables and larger factors: the modular method is the main
    /// path here; it must agree with the PRS and find the planted factor.
    #[test]
    fn modular_and_prs_agree_in_five_variables(
        a in poly_over(five_vars(), 2, 5),
        b in poly_over(five_vars(), 2, 5),
        f in poly_over(five_vars(), 2, 4),
    ) {
        prop_assume!(!f.is_zero() && !a.is_zero() && !b.is_zero());
        let (af, bf) = (&a * &f, &b * &f);
        let g = gcd(&af, &bf);
        prop_assert!(divides(&f, &g) && divides(&g, &af) && divides(&g, &bf));
        prop_assert_eq!(gcd_modular(&af, &bf), Some(g.clone()));
        prop_assert_eq!(gcd_prs(&af, &bf), g);
    }
}

#[test]
fn difference_of_squares() {
    let (m, j) = (v("m"), v("J"));
    let g = gcd(&(&m * &m - &j * &j), &(&m - &j));
    // J sorts before m, so J is the leading term of the normal form.
    assert_eq!(g, &j - &m);
    assert_eq!(g.to_string(), "J - m");
}

#[test]
fn trivial_cases() {
    let p = v("x") * c(6) + c(4);
    assert_eq!(gcd(&MPoly::zero(), &MPoly::zero()), MPoly::zero());
    assert_eq!(gcd(&p, &MPoly::zero()), v("x") * c(3) + c(2));
    assert_eq!(gcd(&p, &c(5)), MPoly::one());
    assert_eq!(gcd(&MPoly::constant(q(1, 2)), &c(3)), MPoly::one());
    // Monomial factors.
    let xy2 = v("x") * v("y").pow(2);
    assert_eq!(
        gcd(&(&xy2 * &v("z")), &(v("y").pow(3) * c(-2))),
        v("y").pow(2)
    );
    assert_eq!(gcd(&(&xy2 + &v("y")), &(v("y") * v("z") - v("y"))), v("y"));
}

#[test]
fn multiplicities() {
    let p = v("x") * v("y") - v("z") + c(2);
    let qq = v("x").pow(2) + v("y");
    let r = v("z").pow(2) - v("x");
    let g = gcd(&(p.pow(3) * &qq), &(p.pow(2) * &r * &qq));
    assert_eq!(g, (p.pow(2) * &qq).normalized());
}

#[test]
fn airframe_sized_planted_factor() {
    // Six parameters, a shared factor and coprime cofactors of moderate degree.
    let (m, g, ct, cr, jx, jy, jz, t) = (
        v("m"),
        v("g"),
        v("c_t"),
        v("c_r"),
        v("J_x"),
        v("J_y"),
        v("J_z"),
        v("t"),
    );
    let f = &m * &g + &ct * &jx - t.pow(2) + c(3);
    let u = (&jy + &jz * &m + c(1)).pow(2) * (&t - &cr);
    let w = (&jx - &jy * &t + &cr) * (&m * &m - &jz * &ct + c(2));
    assert_eq!(gcd(&(&f * &u), &(&f * &w)), f.normalized());
    assert_eq!(gcd_prs(&(&f * &u), &(&f * &w)), f.normalized());
    // A coprime pair of the same size is proven coprime cheaply.
    assert!(gcd(&u, &w).is_one());
    let big_a = (&f * &u).pow(2);
    let big_b = (&f * &w).pow(2) * (&t + c(1));
    assert_eq!(gcd(&big_a, &big_b), f.pow(2).normalized());
}

#[test]
fn rational_coefficients_are_cleared() {
    let a = (v("x").scale(&q(1, 2)) + v("y").scale(&q(2, 3))) * (v("x") - c(1));
    let b = (v("x").scale(&q(3, 4)) + v("y")) * (v("y") + c(1));
    // x/2 + 2y/3 and 3x/4 + y are both associates of 3x + 4y.
    assert_eq!(gcd(&a, &b), v("x") * c(3) + v("y") * c(4));
    assert_eq!(gcd(&a, &b).leading_coeff(), Q::from(3));
    assert!(gcd(&a, &b).content().is_one());
}
