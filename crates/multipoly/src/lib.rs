//! Exact multivariate algebra over Q in named parameters: variables
//! ([`Var`], [`Monomial`]), sparse polynomials ([`MPoly`]) with exact division,
//! derivatives and substitution, a multivariate [`gcd`], and the field of
//! rational functions [`RatFunc`] = Q(m, J_x, c_t, t, ...), which implements
//! [`rotorproof_field::Field`] so it can be a matrix entry or the coefficient
//! field of the univariate `s`-polynomials built elsewhere.
//!
//! Invariants: everything is exact and canonical. Monomials are sorted by
//! variable name, polynomial terms by decreasing graded-lex monomial with no
//! zero coefficients, and a rational function is reduced (numerator and
//! denominator coprime) with its denominator in unit normal form (coprime
//! integer coefficients, positive leading coefficient). Hence `==` is
//! mathematical equality, whatever sequence of operations produced a value,
//! and `Display` is deterministic. Heuristics inside the gcd only ever affect
//! speed: every result they produce is verified exactly.
//!
//! This crate deliberately knows nothing of univariate polynomials in `s`
//! (rotorproof-poly), matrices (rotorproof-matrix) or aircraft.

mod coef;
mod gcd;
mod modgcd;
mod mpoly;
mod packed;
mod ratfunc;
mod sparse;
mod var;

pub use mpoly::{MPoly, gcd, lcm, var};
pub use ratfunc::RatFunc;
pub use var::{Monomial, Var};

/// Single gcd strategies, exposed only so tests can cross-check them against
/// the combined [`gcd`]. Not part of the supported API.
#[doc(hidden)]
pub mod internals {
    use crate::sparse::{from_integer, to_integer};
    use crate::{MPoly, gcd as full_gcd};

    /// The subresultant PRS alone at the top level (normalised like [`full_gcd`]).
    pub fn gcd_prs(a: &MPoly, b: &MPoly) -> MPoly {
        if a.is_zero() || b.is_zero() || a.is_constant() || b.is_constant() {
            return full_gcd(a, b);
        }
        let (za, zb) = (to_integer(&a.0).1, to_integer(&b.0).1);
        MPoly(from_integer(&crate::gcd::prs(&za, &zb)))
    }

    /// Brown's modular algorithm alone (`None` when out of its range).
    pub fn gcd_modular(a: &MPoly, b: &MPoly) -> Option<MPoly> {
        if a.is_zero() || b.is_zero() || a.is_constant() || b.is_constant() {
            return Some(full_gcd(a, b));
        }
        let (za, zb) = (to_integer(&a.0).1, to_integer(&b.0).1);
        let vars: Vec<_> = za.variables().union(&zb.variables()).cloned().collect();
        crate::modgcd::modular_gcd(&za, &zb, &vars).map(|h| MPoly(from_integer(&h.normalized())))
    }

    /// The heuristic alone: a verified common divisor, normalised, or `None`.
    pub fn gcd_heu(a: &MPoly, b: &MPoly) -> Option<MPoly> {
        if a.is_zero() || b.is_zero() {
            return None;
        }
        let (za, zb) = (to_integer(&a.0).1, to_integer(&b.0).1);
        crate::gcd::heu_top(&za, &zb).map(|h| MPoly(from_integer(&h)))
    }
}
