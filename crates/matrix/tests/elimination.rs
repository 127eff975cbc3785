//! rref, nullspace, solves, inverses and minimum-norm right inverses.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::{Field, Q, Q23};
use rotorproof_matrix::{Matrix, SolveError};

/// Checks the defining shape of a reduced row echelon form.
fn is_rref(r: &Matrix<Q>, pivots: &[usize]) -> bool {
    let ordered = pivots.windows(2).all(|w| w[0] < w[1]);
    let pivot_columns_are_unit = pivots.iter().enumerate().all(|(i, &p)| {
        (0..r.rows()).all(|k| r[(k, p)] == if k == i { Q::one() } else { Q::zero() })
    });
    let left_of_pivot_zero = pivots
        .iter()
        .enumerate()
        .all(|(i, &p)| (0..p).all(|j| r[(i, j)].is_zero()));
    let rest_zero = (pivots.len()..r.rows()).all(|i| r.row(i).iter().all(Q::is_zero));
    ordered && pivot_columns_are_unit && left_of_pivot_zero && rest_zero
}

#[test]
fn known_rref_and_nullspace() {
    let a = Matrix::from_rows(vec![vec![q(1), q(2), q(3)], vec![q(2), q(4), q(7)]]).unwrap();
    let (r, piv) = a.rref();
    assert_eq!(piv, vec![0, 2]);
    assert_eq!(
        r,
        Matrix::from_rows(vec![vec![q(1), q(2), q(0)], vec![q(0), q(0), q(1)]]).unwrap()
    );
    assert_eq!(a.nullspace(), Matrix::column(vec![q(-2), q(1), q(0)]));
}

#[test]
fn solve_reports_shape_errors() {
    let a: Matrix<Q> = Matrix::identity(2);
    assert_eq!(
        a.solve(&Matrix::zeros(3, 1)),
        Err(SolveError::DimensionMismatch {
            rows: 2,
            rhs_rows: 3
        })
    );
    let wide: Matrix<Q> = Matrix::zeros(2, 3);
    assert_eq!(
        wide.solve(&Matrix::zeros(2, 1)),
        Err(SolveError::NotSquare { rows: 2, cols: 3 })
    );
    assert!(wide.inverse().is_none());
}

#[test]
fn inconsistent_system_has_no_solution() {
    // Rows 0 and 1 agree on the left and disagree on the right.
    let a = Matrix::from_rows(vec![vec![q(1), q(1)], vec![q(1), q(1)], vec![q(0), q(1)]]).unwrap();
    assert_eq!(a.solve_any(&Matrix::column(vec![q(1), q(2), q(0)])), None);
    let x = a
        .solve_any(&Matrix::column(vec![q(3), q(3), q(1)]))
        .unwrap();
    assert_eq!(x, Matrix::column(vec![q(2), q(1)]));
}

#[test]
fn right_inverse_rejects_tall_and_rank_deficient() {
    let tall = Matrix::from_rows(vec![vec![q(1)], vec![q(2)]]).unwrap();
    assert!(tall.right_inverse_min_norm().is_none());
    let deficient =
        Matrix::from_rows(vec![vec![q(1), q(2), q(3)], vec![q(2), q(4), q(6)]]).unwrap();
    assert!(deficient.right_inverse_min_norm().is_none());
    let a = Matrix::from_rows(vec![vec![q(1), q(1)]]).unwrap();
    assert_eq!(
        a.right_inverse_min_norm().unwrap(),
        Matrix::column(vec![Q::new(1, 2), Q::new(1, 2)])
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn inverse_q(a in square_q(5)) {
        let n = a.rows();
        match a.inverse() {
            Some(inv) => {
                prop_assert_eq!(&a * &inv, Matrix::identity(n));
                prop_assert_eq!(&inv * &a, Matrix::identity(n));
                prop_assert_eq!(inv.determinant() * a.determinant(), Q::one());
            }
            None => prop_assert!(a.determinant().is_zero()),
        }
    }

    #[test]
    fn inverse_q23(a in square_q23(4)) {
        let n = a.rows();
        match a.inverse() {
            Some(inv) => {
                prop_assert_eq!(&a * &inv, Matrix::identity(n));
                prop_assert_eq!(&inv * &a, Matrix::identity(n));
            }
            None => prop_assert!(a.determinant().is_zero()),
        }
    }

    #[test]
    fn rref_is_reduced_and_row_equivalent(a in prop_oneof![rect_q(5), low_rank_q(5)]) {
        let (r, pivots) = a.rref();
        prop_assert!(is_rref(&r, &pivots));
        prop_assert_eq!(pivots.len(), a.rank());
        // Same row space: stacking adds no rank.
        prop_assert_eq!(a.vstack(&r).unwrap().rank(), a.rank());
        prop_assert_eq!(r.rref(), (r.clone(), pivots));
    }

    #[test]
    fn nullspace_is_a_basis_of_the_kernel(a in prop_oneof![rect_q(5), low_rank_q(5)]) {
        let ns = a.nullspace();
        prop_assert_eq!(ns.rows(), a.cols());
        prop_assert_eq!(a.rank() + ns.cols(), a.cols());
        prop_assert!((&a * &ns).is_zero());
        prop_assert_eq!(ns.rank(), ns.cols(), "basis vectors independent");
    }

    #[test]
    fn nullspace_q23(a in (1..=3usize, 1..=4usize).prop_flat_map(|(r, c)| mat_q23(r, c))
        .prop_map(|a| a.vstack(&a.select_rows(&[0]).scale(&Q23::sqrt2())).unwrap())) {
        let ns = a.nullspace();
        prop_assert_eq!(a.rank() + ns.cols(), a.cols());
        prop_assert!((&a * &ns).is_zero());
    }

    #[test]
    fn solve_gives_a_solution((a, b) in (1..=5usize, 1..=3usize).prop_flat_map(|(n, m)| (mat_q(n, n), mat_q(n, m)))) {
        match a.solve(&b) {
            Ok(x) => prop_assert_eq!(&a * &x, b),
            Err(e) => {
                prop_assert_eq!(e, SolveError::Singular);
                prop_assert!(a.determinant().is_zero());
            }
        }
    }

    #[test]
    fn solve_q23((a, b) in (1..=4usize).prop_flat_map(|n| (mat_q23(n, n), mat_q23(n, 1)))) {
        if let Ok(x) = a.solve(&b) {
            prop_assert_eq!(&a * &x, b);
        } else {
            prop_assert!(a.determinant().is_zero());
        }
    }

    #[test]
    fn solve_any_finds_solutions_of_consistent_systems(
        (a, x0) in (1..=5usize, 1..=5usize, 0..=3usize, 1..=2usize)
            .prop_flat_map(|(r, c, k, m)| ((mat_q(r, k), mat_q(k, c)), mat_q(c, m)))
            .prop_map(|((b, c), x0)| (&b * &c, x0))
    ) {
        let b = &a * &x0;
        let x = a.solve_any(&b);
        prop_assert!(x.is_some());
        let x = x.unwrap();
        prop_assert_eq!(&a * &x, b);
        // Adding a nullspace vector keeps it a solution; differences of solutions are in the kernel.
        prop_assert!((&a * &(&x - &x0)).is_zero());
    }

    #[test]
    fn solve_any_detects_inconsistency(a in singular_q(5), shift in 1i64..5) {
        // b = A·1 + shift·y with y ≠ 0 in the left nullspace (yᵀA = 0): then
        // yᵀb = shift·yᵀy ≠ 0, so b is outside the column space.
        let n = a.rows();
        let mut b = &a * &Matrix::column(vec![Q::one(); n]);
        let left = a.transpose().nullspace();
        let y = left.col(0);
        for (i, yi) in y.iter().enumerate() {
            b[(i, 0)] = b[(i, 0)].clone() + yi.clone() * q(shift);
        }
        prop_assert_eq!(a.solve_any(&b), None);
    }

    #[test]
    fn right_inverse_of_wide_full_row_rank(a in (1..=4usize, 1..=3usize).prop_flat_map(|(m, extra)| mat_q(m, m + extra))) {
        let m = a.rows();
        match a.right_inverse_min_norm() {
            Some(lambda) => {
                prop_assert_eq!(a.rank(), m);
                prop_assert_eq!(lambda.shape(), (a.cols(), m));
                prop_assert_eq!(&a * &lambda, Matrix::identity(m));
                // Minimum norm: the columns are orthogonal to the nullspace.
                prop_assert!((&a.nullspace().transpose() * &lambda).is_zero());
            }
            None => prop_assert!(a.rank() < m),
        }
    }

    #[test]
    fn right_inverse_q23(a in (1..=3usize).prop_flat_map(|m| mat_q23(m, m + 1))) {
        if let Some(lambda) = a.right_inverse_min_norm() {
            prop_assert_eq!(&a * &lambda, Matrix::identity(a.rows()));
        } else {
            prop_assert!(a.rank() < a.rows());
        }
    }
}
