//! Shared helpers: symbols, the half-angle sine/cosine, comparisons by
//! difference (never `==`, which would depend on canonical forms).
#![allow(dead_code)]

use rotorproof_design::symbolic_interactor;
use rotorproof_dynamics::{Condition, Drag, Model, RatFunc};
use rotorproof_field::{Field, Q};
use rotorproof_interactor::Interactor;
use rotorproof_matrix::Matrix;
use rotorproof_poly::Poly;

/// Every physical parameter must be positive for the certificates.
pub const POSITIVE: [&str; 5] = ["m", "J_x", "J_y", "J_z", "g"];

pub fn v(name: &str) -> RatFunc {
    RatFunc::var(name)
}

pub fn r(n: i64) -> RatFunc {
    RatFunc::from(n)
}

/// (sin, cos, tan) of 2·atan(t).
pub fn trig(t: &RatFunc) -> (RatFunc, RatFunc, RatFunc) {
    let one = RatFunc::one();
    let t2 = t.clone() * t.clone();
    let den = one.clone() + t2.clone();
    let s = r(2) * t.clone() / den.clone();
    let c = (one.clone() - t2.clone()) / den;
    let tan = r(2) * t.clone() / (one - t2);
    (s, c, tan)
}

pub fn same(a: &RatFunc, b: &RatFunc) -> bool {
    (a.clone() - b.clone()).is_zero()
}

pub fn same_matrix(a: &Matrix<RatFunc>, b: &Matrix<RatFunc>) -> bool {
    a.shape() == b.shape()
        && a.as_slice()
            .iter()
            .zip(b.as_slice())
            .all(|(x, y)| same(x, y))
}

pub fn same_poly_matrix<F: Field>(a: &Matrix<Poly<F>>, b: &Matrix<Poly<F>>) -> bool {
    a.shape() == b.shape()
        && a.as_slice()
            .iter()
            .zip(b.as_slice())
            .all(|(x, y)| x.sub_ref(y).is_zero())
}

/// (s + 1)^k over any field.
pub fn lin_pow<F: Field>(k: u32) -> Poly<F> {
    Poly::from_coeffs(vec![F::one(), F::one()]).pow(k)
}

/// diag((s+1)^{k_1}, …).
pub fn diag_xi<F: Field>(ks: &[u32]) -> Matrix<Poly<F>> {
    let n = ks.len();
    Matrix::from_fn(
        n,
        n,
        |i, j| if i == j { lin_pow(ks[i]) } else { Poly::zero() },
    )
}

pub fn matrix(rows: Vec<Vec<RatFunc>>) -> Matrix<RatFunc> {
    Matrix::from_rows(rows).expect("rectangular literal")
}

pub fn under() -> Model {
    Model::under_actuated(Drag::Absolute)
}

pub fn interactor(model: &Model, cond: &Condition) -> Interactor<RatFunc> {
    symbolic_interactor(model, cond).unwrap_or_else(|e| panic!("{}: {e}", cond.name))
}

pub fn q(n: i64, d: i64) -> Q {
    Q::new(n, d)
}
