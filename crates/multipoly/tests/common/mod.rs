//! Strategies and helpers shared by the integration tests.
#![allow(dead_code)]

use proptest::prelude::*;
use rotorproof_field::testing::{small_nonzero_q, small_q};
use rotorproof_field::{Field, Q};
use rotorproof_multipoly::{MPoly, Monomial, RatFunc, Var};
use std::collections::BTreeMap;

pub fn x() -> Var {
    Var::new("x")
}
pub fn y() -> Var {
    Var::new("y")
}
pub fn z() -> Var {
    Var::new("z")
}

pub fn xyz() -> [Var; 3] {
    [x(), y(), z()]
}

pub fn v(name: &str) -> MPoly {
    rotorproof_multipoly::var(name)
}

pub fn q(n: i64, d: i64) -> Q {
    Q::new(n, d)
}

pub fn c(n: i64) -> MPoly {
    MPoly::constant(Q::from(n))
}

/// Polynomials in the given variables, up to `max_terms` terms, each exponent ≤ `max_exp`.
pub fn poly_over(vars: Vec<Var>, max_exp: u32, max_terms: usize) -> impl Strategy<Value = MPoly> {
    let n = vars.len();
    prop::collection::vec(
        (prop::collection::vec(0..=max_exp, n), small_q()),
        0..=max_terms,
    )
    .prop_map(move |ts| {
        MPoly::from_terms(
            ts.into_iter()
                .map(|(es, c)| (Monomial::new(vars.iter().cloned().zip(es)), c)),
        )
    })
}

/// Small polynomials in x, y, z: up to 4 terms, exponents ≤ 2.
pub fn small_poly() -> impl Strategy<Value = MPoly> {
    poly_over(xyz().to_vec(), 2, 4)
}

pub fn nonzero_poly() -> impl Strategy<Value = MPoly> {
    small_poly().prop_filter("nonzero", |p| !p.is_zero())
}

pub fn nonconstant_poly() -> impl Strategy<Value = MPoly> {
    small_poly().prop_filter("nonconstant", |p| !p.is_constant())
}

/// Small rational functions in x, y, z, including polynomials and constants.
pub fn small_ratfunc() -> impl Strategy<Value = RatFunc> {
    prop_oneof![
        1 => small_q().prop_map(RatFunc::constant),
        1 => small_poly().prop_map(RatFunc::from_poly),
        4 => (poly_over(xyz().to_vec(), 2, 3), poly_over(xyz().to_vec(), 1, 3))
            .prop_filter_map("zero denominator", |(n, d)| RatFunc::new(n, d)),
    ]
}

pub fn nonzero_ratfunc() -> impl Strategy<Value = RatFunc> {
    small_ratfunc().prop_filter("nonzero", |r| !r.is_zero())
}

/// A point assigning nonzero small rationals to x, y, z.
pub fn point() -> impl Strategy<Value = BTreeMap<Var, Q>> {
    (small_nonzero_q(), small_nonzero_q(), small_nonzero_q())
        .prop_map(|(a, b, c)| xyz().into_iter().zip([a, b, c]).collect())
}

/// Unit normal form: coprime integer coefficients, positive leading coefficient.
pub fn is_normal(p: &MPoly) -> bool {
    let Some((_, lc)) = p.leading_term() else {
        return true;
    };
    let integral = p.terms().all(|(_, c)| c.is_integer());
    integral && p.content().is_one() && *lc > Q::zero()
}

/// The canonical-form invariants of a rational function.
pub fn is_canonical(r: &RatFunc) -> bool {
    let coprime = rotorproof_multipoly::gcd(r.numer(), r.denom()).is_one() || r.numer().is_zero();
    let zero_ok = !r.numer().is_zero() || r.denom().is_one();
    coprime && zero_ok && is_normal(r.denom()) && !r.denom().is_zero()
}
