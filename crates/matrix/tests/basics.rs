//! Construction, access, structure, predicates, Display and ring operations.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::{Field, Q};
use rotorproof_matrix::{Matrix, ShapeError};

fn m(rows: &[&[i64]]) -> Matrix<Q> {
    Matrix::from_rows(
        rows.iter()
            .map(|r| r.iter().map(|&x| q(x)).collect())
            .collect(),
    )
    .expect("rectangular")
}

#[test]
fn from_rows_rejects_ragged_input() {
    let err = Matrix::from_rows(vec![vec![q(1), q(2)], vec![q(3)]]).unwrap_err();
    assert_eq!(
        err,
        ShapeError::Ragged {
            row: 1,
            expected: 2,
            found: 1
        }
    );
    assert!(err.to_string().contains("row 1"));
}

#[test]
fn from_row_major_checks_length() {
    assert!(Matrix::from_row_major(2, 3, vec![q(0); 5]).is_err());
    let a = Matrix::from_row_major(2, 3, (0..6).map(q).collect()).unwrap();
    assert_eq!(a[(1, 0)], q(3));
    assert_eq!(a.shape(), (2, 3));
}

#[test]
fn empty_matrices_have_consistent_shapes() {
    let e: Matrix<Q> = Matrix::from_rows(vec![]).unwrap();
    assert_eq!(e.shape(), (0, 0));
    assert_eq!(e.determinant(), Q::one());
    assert_eq!(e.rank(), 0);
    assert_eq!(e.inverse(), Some(Matrix::identity(0)));
    assert_eq!(e.characteristic_polynomial_coeffs(), vec![Q::one()]);
    let wide: Matrix<Q> = Matrix::zeros(0, 3);
    assert_eq!(wide.nullspace(), Matrix::identity(3));
    assert_eq!(wide.to_string(), "[0x3 empty]");
}

#[test]
fn constructors_and_accessors() {
    let a = Matrix::from_fn(2, 3, |i, j| q((10 * i + j) as i64));
    assert_eq!(a.row(1), &[q(10), q(11), q(12)]);
    assert_eq!(a.col(2), vec![q(2), q(12)]);
    assert_eq!(a.get(1, 2), Some(&q(12)));
    assert_eq!(a.get(2, 0), None);
    assert_eq!(a.get(0, 3), None);
    assert_eq!(a.transpose().shape(), (3, 2));
    assert_eq!(a.transpose()[(2, 1)], q(12));
    assert_eq!(a.submatrix(&[1, 0], &[2, 2]), m(&[&[12, 12], &[2, 2]]));
    assert_eq!(a.select_columns(&[0, 2]), m(&[&[0, 2], &[10, 12]]));
    assert_eq!(a.select_rows(&[1]), m(&[&[10, 11, 12]]));
    assert_eq!(a.map(|x| x.clone() * q(2)), a.scale(&q(2)));
    assert_eq!(Matrix::diag(vec![q(1), q(2)]), m(&[&[1, 0], &[0, 2]]));
    assert_eq!(Matrix::<Q>::identity(2), m(&[&[1, 0], &[0, 1]]));
    assert_eq!(Matrix::column(vec![q(1), q(2)]).shape(), (2, 1));
    assert_eq!(Matrix::row_vector(vec![q(1), q(2)]).shape(), (1, 2));
    assert_eq!(a.leading_block(2), m(&[&[0, 1], &[10, 11]]));
}

#[test]
#[should_panic(expected = "out of range")]
fn index_out_of_range_panics_with_message() {
    let a: Matrix<Q> = Matrix::zeros(2, 2);
    let _ = &a[(0, 2)];
}

#[test]
fn swap_rows_swaps() {
    let mut a = m(&[&[1, 2], &[3, 4], &[5, 6]]);
    a.swap_rows(2, 0);
    assert_eq!(a, m(&[&[5, 6], &[3, 4], &[1, 2]]));
}

#[test]
fn stacking() {
    let a = m(&[&[1, 2], &[3, 4]]);
    let b = m(&[&[5], &[6]]);
    assert_eq!(a.hstack(&b).unwrap(), m(&[&[1, 2, 5], &[3, 4, 6]]));
    assert_eq!(
        a.vstack(&b.transpose()).unwrap(),
        m(&[&[1, 2], &[3, 4], &[5, 6]])
    );
    assert!(matches!(
        a.vstack(&b),
        Err(ShapeError::Mismatch { op: "vstack", .. })
    ));
    assert!(a.hstack(&m(&[&[1]])).is_err());
}

#[test]
fn predicates() {
    let lower = m(&[&[1, 0], &[5, 1]]);
    assert!(lower.is_lower_triangular() && lower.is_unit_lower_triangular());
    assert!(!lower.is_upper_triangular() && !lower.is_diagonal());
    assert!(lower.transpose().is_unit_upper_triangular());
    assert!(m(&[&[2, 0], &[0, 3]]).is_diagonal());
    assert!(!m(&[&[2, 0], &[0, 3]]).is_unit_lower_triangular());
    assert!(
        !m(&[&[1, 0, 0], &[0, 1, 0]]).is_diagonal(),
        "non-square is not diagonal"
    );
    assert!(Matrix::<Q>::zeros(2, 3).is_zero());
    assert!(!lower.is_zero());
    assert!(m(&[&[1, 2], &[2, 1]]).is_symmetric());
    assert!(!lower.is_symmetric());
    assert!(m(&[&[1, 2], &[3, 4]]).is_square());
}

#[test]
fn display_aligns_columns() {
    let a = Matrix::from_rows(vec![vec![q(1), Q::new(-2, 3)], vec![q(10), q(0)]]).unwrap();
    assert_eq!(a.to_string(), "[  1 -2/3 ]\n[ 10    0 ]");
}

#[test]
fn checked_operations_report_shapes() {
    let a = m(&[&[1, 2, 3]]);
    let err = a.checked_mul(&a).unwrap_err();
    assert_eq!(
        err,
        ShapeError::Mismatch {
            op: "mul",
            left: (1, 3),
            right: (1, 3)
        }
    );
    assert!(a.checked_add(&a.transpose()).is_err());
    assert!(a.checked_sub(&a.transpose()).is_err());
    assert_eq!(a.checked_mul(&a.transpose()).unwrap(), m(&[&[14]]));
}

#[test]
#[should_panic(expected = "incompatible shapes 1x3 and 1x3")]
fn operator_mismatch_panics_with_shapes() {
    let a = m(&[&[1, 2, 3]]);
    let _ = &a * &a;
}

#[test]
fn operators_on_values_and_refs_agree() {
    let a = m(&[&[1, 2], &[3, 4]]);
    let b = m(&[&[0, 1], &[1, 0]]);
    assert_eq!(&a * &b, m(&[&[2, 1], &[4, 3]]));
    assert_eq!(a.clone() * b.clone(), &a * &b);
    assert_eq!(a.clone() * &b, &a * b.clone());
    assert_eq!(&a + &b, m(&[&[1, 3], &[4, 4]]));
    assert_eq!(a.clone() - b.clone(), m(&[&[1, 1], &[2, 4]]));
    assert_eq!(-&a, m(&[&[-1, -2], &[-3, -4]]));
    assert_eq!(-a.clone(), -&a);
    assert_eq!(a.clone() * q(3), m(&[&[3, 6], &[9, 12]]));
    assert_eq!(&a * &q(3), a.clone() * q(3));
    assert_eq!(a.trace(), q(5));
    assert_eq!(a.pow(0), Matrix::identity(2));
    assert_eq!(a.pow(3), &(&a * &a) * &a);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn multiplication_is_associative_and_distributive(
        (a, b, c) in (1..=4usize, 1..=4usize, 1..=4usize, 1..=4usize)
            .prop_flat_map(|(r, k, l, s)| (mat_q(r, k), mat_q(k, l), mat_q(l, s)))
    ) {
        prop_assert_eq!(&(&a * &b) * &c, &a * &(&b * &c));
        let b2 = b.scale(&q(-3));
        prop_assert_eq!(&a * &(&b + &b2), &(&a * &b) + &(&a * &b2));
        prop_assert_eq!((&a * &b).transpose(), &b.transpose() * &a.transpose());
    }

    #[test]
    fn product_matches_entrywise_definition((a, b) in (1..=4usize, 1..=4usize, 1..=4usize)
        .prop_flat_map(|(r, k, c)| (mat_q(r, k), mat_q(k, c)))) {
        let p = &a * &b;
        for i in 0..a.rows() {
            for j in 0..b.cols() {
                let s = (0..a.cols()).fold(Q::zero(), |s, k| s + a[(i, k)].clone() * b[(k, j)].clone());
                prop_assert_eq!(&p[(i, j)], &s);
            }
        }
    }

    #[test]
    fn trace_is_cyclic_and_pow_is_repeated_product((a, b) in square_pair_q(4), e in 0u32..5) {
        prop_assert_eq!((&a * &b).trace(), (&b * &a).trace());
        let mut p = Matrix::identity(a.rows());
        for _ in 0..e {
            p = &p * &a;
        }
        prop_assert_eq!(a.pow(e), p);
    }

    #[test]
    fn transpose_is_an_involution_and_stacking_splits(a in rect_q(5), b in rect_q(5)) {
        prop_assert_eq!(a.transpose().transpose(), a.clone());
        if a.cols() == b.cols() {
            let s = a.vstack(&b).unwrap();
            let top: Vec<usize> = (0..a.rows()).collect();
            let bottom: Vec<usize> = (a.rows()..s.rows()).collect();
            prop_assert_eq!(s.select_rows(&top), a.clone());
            prop_assert_eq!(s.select_rows(&bottom), b.clone());
        }
        let h = a.hstack(&a).unwrap();
        prop_assert_eq!(h.transpose(), a.transpose().vstack(&a.transpose()).unwrap());
    }
}
