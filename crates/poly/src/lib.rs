//! Exact univariate polynomials and rational functions over any
//! [`rotorproof_field::Field`]: the dense polynomial [`Poly`] with Euclidean
//! division, gcd, Bézout coefficients and square-free parts; the fraction
//! field [`RatFn`] = F(s), itself a `Field`, so `Poly<RatFn<Q>>` and matrices
//! over rational functions work; exact real-root counting and isolation by
//! Sturm sequences ([`count_real_roots`], [`isolate_real_roots`]); and the
//! Routh–Hurwitz test with its first-column certificate ([`routh_hurwitz`],
//! [`half_plane_roots`]).
//!
//! Invariants: a `Poly` is always trimmed (no trailing zero coefficients, the
//! zero polynomial stores none), and a `RatFn` is always in lowest terms with
//! a monic denominator (zero is 0/1), so `==` is mathematical equality for
//! both. Everything is exact: algebra is written once over `F: Field` and
//! never inspects signs; only root counting and stability need
//! `F: OrderedField`, whose signs are exact, and they probe polynomials at
//! rational points through `F::from_q`. Floats appear only as a starting
//! guess that is then checked exactly.
//!
//! This crate deliberately knows nothing of matrices, multivariate
//! polynomials or aircraft; the variable has no name (it prints as `s` by
//! default, or any name through `display_with`).
//!
//! ```
//! use rotorproof_field::Q;
//! use rotorproof_poly::{Interval, Poly, RatFn, count_real_roots, routh_hurwitz};
//!
//! let s = Poly::<Q>::x();
//! let c = |n: i64| Poly::constant(Q::from(n));
//! let p = (&s + &c(1)) * (&s + &c(2)); // roots −1, −2
//! assert!(routh_hurwitz(&p).is_hurwitz());
//! assert_eq!(count_real_roots(&p, &Interval::negative()), Some(2));
//! let r = RatFn::new(p, &s * &s - c(1)).expect("nonzero denominator");
//! assert_eq!(r.to_string(), "(s + 2)/(s - 1)");
//! ```

mod display;
mod euclid;
mod ops;
mod poly;
mod ratfn;
mod real_roots;
mod routh;

pub use display::PolyDisplay;
pub use poly::Poly;
pub use ratfn::{RatFn, RatFnDisplay};
pub use real_roots::{
    Bound, Interval, RootInterval, cauchy_root_bound, count_real_roots,
    count_real_roots_with_multiplicity, isolate_real_roots, sign_at, sign_variations,
    sturm_sequence,
};
pub use routh::{
    HalfPlaneRoots, HurwitzVerdict, NotHurwitz, RouthArray, column_signs, count_rhp_roots,
    half_plane_roots, routh_array, routh_hurwitz,
};
