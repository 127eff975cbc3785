//! Realisations of 1/(s + a)^k and their zero-order-hold discretisation.

use nalgebra::DMatrix;
use rotorproof_field::{Field, Q};
use rotorproof_matrix::Matrix;
use rotorproof_poly::Poly;

/// (A, B, C, D) of a single-input single-output system, exact.
#[derive(Clone, Debug, PartialEq)]
pub struct Realization {
    pub a: Matrix<Q>,
    pub b: Matrix<Q>,
    pub c: Matrix<Q>,
    pub d: Q,
}

/// 1/(s + a)^k as a chain of k first-order lags, z_1' = −a·z_1 + u,
/// z_j' = z_{j−1} − a·z_j, y = z_k: exact, well conditioned for the
/// exponential (a companion form of (s + 1)^4 is not). k = 0 is the identity.
pub fn lag_chain(shift: &Q, k: usize) -> Realization {
    let mut a = Matrix::zeros(k, k);
    let mut b = Matrix::zeros(k, 1);
    let mut c = Matrix::zeros(1, k);
    for j in 0..k {
        a[(j, j)] = -shift.clone();
        if j > 0 {
            a[(j, j - 1)] = Q::one();
        }
    }
    if k > 0 {
        b[(0, 0)] = Q::one();
        c[(0, k - 1)] = Q::one();
    }
    Realization {
        a,
        b,
        c,
        d: if k == 0 { Q::one() } else { Q::zero() },
    }
}

/// The transfer function of a realisation, c·adj(sI − A)·b / det(sI − A) + d,
/// checked by the tests against (s + a)^−k; here: its denominator.
pub fn chain_denominator(shift: &Q, k: usize) -> Poly<Q> {
    (0..k).fold(Poly::one(), |p, _| {
        &p * &Poly::from_coeffs(vec![shift.clone(), Q::one()])
    })
}

/// Zero-order hold at sample time `t`: [Ad Bd; 0 I] = exp([A B; 0 0]·t),
/// computed in f64 by nalgebra's Padé exponential (the only f64 step of the
/// generator; the exact A, B are its input).
pub fn zoh(a: &Matrix<Q>, b: &Matrix<Q>, t: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, m) = (a.rows(), b.cols());
    let mut big = DMatrix::zeros(n + m, n + m);
    big.view_mut((0, 0), (n, n))
        .copy_from(&(a.to_nalgebra() * t));
    big.view_mut((0, n), (n, m))
        .copy_from(&(b.to_nalgebra() * t));
    let e = big.exp();
    (
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotorproof_field::OrderedField;

    /// det(sI − A) of the chain is (s + a)^k, and c·A^j·b is zero until j = k − 1:
    /// the realisation has relative degree k and unit high-frequency gain.
    #[test]
    fn chain_is_one_over_s_plus_a_to_the_k() {
        let a = Q::from(3) / Q::from(2);
        for k in 0..5 {
            let r = lag_chain(&a, k);
            assert_eq!(
                Poly::from_coeffs(r.a.characteristic_polynomial_coeffs()),
                chain_denominator(&a, k),
                "k = {k}"
            );
            let mut ajb = r.b.clone();
            for j in 0..k {
                let markov = &r.c * &ajb;
                assert_eq!(
                    markov[(0, 0)],
                    if j + 1 == k { Q::one() } else { Q::zero() },
                    "k = {k}, j = {j}"
                );
                ajb = &r.a * &ajb;
            }
        }
    }

    /// First order: Ad = e^{−aT}, Bd = (1 − e^{−aT})/a.
    #[test]
    fn zoh_of_a_first_order_lag() {
        let r = lag_chain(&Q::from(2), 1);
        let (ad, bd) = zoh(&r.a, &r.b, 0.01);
        let e = (-0.02f64).exp();
        assert!((ad[(0, 0)] - e).abs() < 1e-15 && (bd[(0, 0)] - (1.0 - e) / 2.0).abs() < 1e-15);
        assert!(Q::from(2).to_f64() == 2.0);
    }
}
