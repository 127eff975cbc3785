//! Strategies and builders shared by the integration tests.
#![allow(dead_code)]

use proptest::prelude::*;
use rotorproof_field::testing::{small_q, small_q23};
use rotorproof_field::{Field, Q, Q23};
use rotorproof_poly::Poly;

pub fn q(n: i64, d: i64) -> Q {
    Q::new(n, d)
}

pub fn qi(n: i64) -> Q {
    Q::from(n)
}

/// A polynomial over Q from integer coefficients, low to high.
pub fn pq(c: &[i64]) -> Poly<Q> {
    Poly::from_coeffs(c.iter().map(|&x| Q::from(x)).collect())
}

/// Random polynomials over Q with at most `len` coefficients (often with trailing zeros).
pub fn poly_q(len: usize) -> impl Strategy<Value = Poly<Q>> {
    prop::collection::vec(small_q(), 0..=len).prop_map(Poly::from_coeffs)
}

pub fn nonzero_poly_q(len: usize) -> impl Strategy<Value = Poly<Q>> {
    poly_q(len).prop_filter("nonzero", |p| !p.is_zero())
}

pub fn poly_q23(len: usize) -> impl Strategy<Value = Poly<Q23>> {
    prop::collection::vec(small_q23(), 0..=len).prop_map(Poly::from_coeffs)
}

/// `s − r`.
pub fn lin<F: Field>(r: &F) -> Poly<F> {
    Poly::from_coeffs(vec![-r.clone(), F::one()])
}

/// `Π (s − rᵢ)^mᵢ`.
pub fn from_roots_mult<F: Field>(roots: &[(F, usize)]) -> Poly<F> {
    roots
        .iter()
        .fold(Poly::one(), |acc, (r, m)| acc * lin(r).pow(*m as u32))
}

/// Small rationals n/d with |n| ≤ 8, d ≤ 3, with multiplicity 1..=3, deduplicated.
pub fn rational_roots(max: usize) -> impl Strategy<Value = Vec<(Q, usize)>> {
    prop::collection::vec((-8i64..=8, 1i64..=3, 1usize..=3), 0..=max).prop_map(|v| {
        let mut out: Vec<(Q, usize)> = Vec::new();
        for (n, d, m) in v {
            let r = Q::new(n, d);
            if !out.iter().any(|(x, _)| *x == r) {
                out.push((r, m));
            }
        }
        out
    })
}
