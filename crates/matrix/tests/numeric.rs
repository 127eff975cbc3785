//! The f64 bridges, and a numeric cross-check of exact results against faer
//! and nalgebra.

use crate::common;

use common::*;
use faer::linalg::solvers::DenseSolveCore;
use proptest::prelude::*;
use rotorproof_field::{Field, OrderedField, Q, Q23};
use rotorproof_matrix::{FromF64Error, Matrix};

/// The nearest doubles, as a faer matrix (the bridge lives here: only the tests use faer).
fn to_faer<F: OrderedField>(a: &Matrix<F>) -> faer::Mat<f64> {
    faer::Mat::from_fn(a.rows(), a.cols(), |i, j| a[(i, j)].to_f64())
}

/// A faer matrix read exactly, through the library's exact f64 reader.
fn from_faer_exact(m: faer::MatRef<'_, f64>) -> Result<Matrix<Q>, FromF64Error> {
    let row_major: Vec<f64> = (0..m.nrows())
        .flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)]))
        .collect();
    Matrix::from_f64_exact(m.nrows(), m.ncols(), &row_major)
}

fn frobenius(m: &nalgebra::DMatrix<f64>) -> f64 {
    m.iter().map(|x| x * x).sum::<f64>().sqrt()
}

#[test]
fn from_f64_is_exact_and_round_trips() {
    let a = Matrix::from_f64_exact(2, 2, &[0.5, -3.0, 0.1, 1e-300]).unwrap();
    assert_eq!(a[(0, 0)], Q::new(1, 2));
    assert_eq!(a[(0, 1)], q(-3));
    // 0.1 is not 1/10 as a double; the exact value has a power-of-two denominator.
    assert_ne!(a[(1, 0)], Q::new(1, 10));
    assert!(a[(1, 0)].denom().bits() > 50);
    assert_eq!(
        a.to_nalgebra(),
        nalgebra::DMatrix::from_row_slice(2, 2, &[0.5, -3.0, 0.1, 1e-300])
    );
    assert_eq!(Matrix::from_nalgebra_exact(&a.to_nalgebra()).unwrap(), a);
    assert_eq!(from_faer_exact(to_faer(&a).as_ref()).unwrap(), a);
}

#[test]
fn from_f64_rejects_non_finite_and_bad_lengths() {
    let err = Matrix::from_f64_exact(1, 2, &[1.0, f64::NAN]).unwrap_err();
    assert!(matches!(
        err,
        FromF64Error::NonFinite { row: 0, col: 1, .. }
    ));
    assert!(matches!(
        Matrix::from_f64_exact(1, 2, &[1.0]),
        Err(FromF64Error::Shape(_))
    ));
}

#[test]
fn q23_converts_to_nearby_doubles() {
    let a = Matrix::from_rows(vec![vec![Q23::sqrt2(), Q23::sqrt6()]]).unwrap();
    let f = to_faer(&a);
    assert!((f[(0, 0)] - 2f64.sqrt()).abs() < 1e-15);
    assert!((f[(0, 1)] - 6f64.sqrt()).abs() < 1e-15);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn exact_determinant_and_inverse_agree_with_faer_and_nalgebra(a in square_q(6)) {
        let n = a.rows();
        let det = a.determinant().to_f64();
        let na = a.to_nalgebra();
        let fa = to_faer(&a);
        // Hadamard's bound scales the absolute error of a floating determinant.
        let hadamard: f64 = na.row_iter().map(|r| r.norm()).product();
        let tol = 1e-12 * hadamard.max(1.0);
        prop_assert!((na.determinant() - det).abs() <= tol, "nalgebra {} vs exact {}", na.determinant(), det);
        prop_assert!((fa.as_ref().determinant() - det).abs() <= tol, "faer {} vs exact {}", fa.as_ref().determinant(), det);

        match a.inverse() {
            None => prop_assert!(det == 0.0),
            Some(inv) => {
                let exact = inv.to_nalgebra();
                let kappa = frobenius(&na) * frobenius(&exact);
                prop_assume!(kappa < 1e8);
                let faer_inv = fa.partial_piv_lu().inverse();
                let faer_inv = nalgebra::DMatrix::from_fn(n, n, |i, j| faer_inv[(i, j)]);
                let nalg_inv = na.clone().try_inverse();
                prop_assert!(nalg_inv.is_some());
                let scale = 1e-13 * kappa * frobenius(&exact);
                prop_assert!(frobenius(&(&faer_inv - &exact)) <= scale);
                prop_assert!(frobenius(&(nalg_inv.unwrap() - &exact)) <= scale);
                prop_assert!(!inv.determinant().is_zero());
            }
        }
    }
}
