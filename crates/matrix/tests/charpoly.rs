//! Berkowitz characteristic polynomials: Cayley–Hamilton, known coefficients,
//! and agreement with det(x·I − A) evaluated at n + 1 points.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::{Field, Q};
use rotorproof_matrix::Matrix;

fn eval<F: Field>(coeffs: &[F], x: &F) -> F {
    coeffs
        .iter()
        .rev()
        .fold(F::zero(), |acc, c| acc * x.clone() + c.clone())
}

fn check_charpoly<F: Field>(a: &Matrix<F>) -> Result<(), TestCaseError> {
    let n = a.rows();
    let p = a.characteristic_polynomial_coeffs();
    prop_assert_eq!(p.len(), n + 1);
    prop_assert!(p[n].is_one(), "monic");
    prop_assert_eq!(&p[n - 1], &(-a.trace()));
    let det = a.determinant();
    prop_assert_eq!(&p[0], &(if n.is_multiple_of(2) { det } else { -det }));
    prop_assert!(a.eval_poly(&p).is_zero(), "Cayley–Hamilton");
    // n + 1 evaluations determine the polynomial: compare with det(xI − A).
    for x in 0..=n as i64 {
        let x = F::from_i64(x - 1);
        let shifted = &Matrix::identity(n).scale(&x) - a;
        prop_assert_eq!(eval(&p, &x), shifted.determinant());
    }
    Ok(())
}

#[test]
fn companion_matrix_has_its_polynomial() {
    // x³ − 2x² + 3x − 5 → companion with last column (5, −3, 2).
    let c = Matrix::from_rows(vec![
        vec![q(0), q(0), q(5)],
        vec![q(1), q(0), q(-3)],
        vec![q(0), q(1), q(2)],
    ])
    .unwrap();
    assert_eq!(
        c.characteristic_polynomial_coeffs(),
        vec![q(-5), q(3), q(-2), q(1)]
    );
    let two = Matrix::from_rows(vec![vec![q(1), q(2)], vec![q(3), q(4)]]).unwrap();
    assert_eq!(
        two.characteristic_polynomial_coeffs(),
        vec![q(-2), q(-5), q(1)]
    );
}

#[test]
fn eval_poly_matches_explicit_sum() {
    let a = Matrix::from_rows(vec![vec![q(1), q(2)], vec![q(0), q(3)]]).unwrap();
    let p = [q(4), q(-1), Q::new(1, 2)];
    let expect = &(&Matrix::identity(2).scale(&q(4)) - &a) + &a.pow(2).scale(&Q::new(1, 2));
    assert_eq!(a.eval_poly(&p), expect);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn charpoly_q(a in square_q(6)) {
        check_charpoly(&a)?;
    }

    #[test]
    fn charpoly_q23(a in square_q23(4)) {
        check_charpoly(&a)?;
    }

    #[test]
    fn charpoly_is_similarity_invariant((a, s) in square_pair_q(4)) {
        if let Some(si) = s.inverse() {
            let b = &(&s * &a) * &si;
            prop_assert_eq!(b.characteristic_polynomial_coeffs(), a.characteristic_polynomial_coeffs());
        }
    }
}
