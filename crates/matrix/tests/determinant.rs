//! Determinants, ranks and leading principal minors against independent oracles.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::testing::small_nonzero_q;
use rotorproof_field::{Field, OrderedField, Q, Q23, Sign};
use rotorproof_matrix::Matrix;

#[test]
fn known_determinants() {
    let a = Matrix::from_rows(vec![
        vec![q(2), q(-1), q(0)],
        vec![q(-1), q(2), q(-1)],
        vec![q(0), q(-1), q(2)],
    ])
    .unwrap();
    assert_eq!(a.determinant(), q(4));
    assert_eq!(a.leading_principal_minors(), vec![q(2), q(3), q(4)]);
    assert!(a.is_positive_definite());
    // Needs a row swap at the first step: det [[0,1],[1,0]] = -1.
    let p = Matrix::from_rows(vec![vec![q(0), q(1)], vec![q(1), q(0)]]).unwrap();
    assert_eq!(p.determinant(), q(-1));
    assert_eq!(p.leading_principal_minors(), vec![q(0), q(-1)]);
    assert_eq!(
        p.leading_principal_minor_signs(),
        vec![Sign::Zero, Sign::Negative]
    );
    assert!(!p.is_positive_definite());
    // Over Q(√2, √3): det [[√2, √3], [√3, √2]] = 2 − 3.
    let r = Matrix::from_rows(vec![
        vec![Q23::sqrt2(), Q23::sqrt3()],
        vec![Q23::sqrt3(), Q23::sqrt2()],
    ])
    .unwrap();
    assert_eq!(r.determinant(), Q23::from(-1));
}

#[test]
#[should_panic(expected = "determinant needs a square matrix, got 2x3")]
fn determinant_of_non_square_panics() {
    let _ = Matrix::<Q>::zeros(2, 3).determinant();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn determinant_matches_leibniz_q(a in square_q(5)) {
        prop_assert_eq!(a.determinant(), leibniz_det(&a));
    }

    #[test]
    fn determinant_matches_leibniz_q23(a in square_q23(4)) {
        prop_assert_eq!(a.determinant(), leibniz_det(&a));
    }

    #[test]
    fn determinant_is_multiplicative_q((a, b) in square_pair_q(5)) {
        prop_assert_eq!((&a * &b).determinant(), a.determinant() * b.determinant());
    }

    #[test]
    fn determinant_is_multiplicative_q23((a, b) in square_pair_q23(4)) {
        prop_assert_eq!((&a * &b).determinant(), a.determinant() * b.determinant());
    }

    #[test]
    fn determinant_of_transpose_q(a in square_q(5)) {
        prop_assert_eq!(a.transpose().determinant(), a.determinant());
    }

    #[test]
    fn determinant_of_transpose_q23(a in square_q23(4)) {
        prop_assert_eq!(a.transpose().determinant(), a.determinant());
    }

    #[test]
    fn row_swap_negates_and_scaling_scales(a in (2..=5usize).prop_flat_map(|n| mat_q(n, n)), k in small_nonzero_q()) {
        let n = a.rows();
        let mut s = a.clone();
        s.swap_rows(0, n - 1);
        prop_assert_eq!(s.determinant(), -a.determinant());
        prop_assert_eq!(a.scale(&k).determinant(), a.determinant() * k.pow(n as u32));
    }

    #[test]
    fn singular_matrices_have_zero_determinant_no_inverse_low_rank(a in singular_q(5)) {
        let n = a.rows();
        prop_assert!(a.determinant().is_zero());
        prop_assert!(a.inverse().is_none());
        prop_assert!(a.rank() < n);
        prop_assert_eq!(a.rank(), rank_by_minors(&a));
        prop_assert!(a.nullspace().cols() >= 1);
        prop_assert_eq!(a.solve(&Matrix::identity(n)), Err(rotorproof_matrix::SolveError::Singular));
    }

    #[test]
    fn rank_matches_minors(a in prop_oneof![rect_q(4), low_rank_q(4)]) {
        let r = a.rank();
        prop_assert_eq!(r, rank_by_minors(&a));
        prop_assert_eq!(a.transpose().rank(), r);
    }

    #[test]
    fn leading_principal_minors_match_direct_determinants(a in square_q(5)) {
        let direct: Vec<Q> = (1..=a.rows()).map(|k| leibniz_det(&a.leading_block(k))).collect();
        prop_assert_eq!(a.leading_principal_minors(), direct);
    }

    /// Zeroing a leading entry forces the fallback past a zero pivot.
    #[test]
    fn leading_principal_minors_survive_zero_pivots(
        a in (2..=5usize).prop_flat_map(|n| (mat_q(n, n), 0..n - 1))
            .prop_map(|(mut a, k)| {
                // Make Δ_{k+1} = 0 by copying row 0's leading entries into row k (k ≥ 1),
                // or zero a_00 when k = 0.
                if k == 0 {
                    a[(0, 0)] = Q::zero();
                } else {
                    for j in 0..=k {
                        a[(k, j)] = a[(0, j)].clone();
                    }
                }
                a
            })
    ) {
        let lpm = a.leading_principal_minors();
        prop_assert!(lpm.iter().any(Q::is_zero));
        let direct: Vec<Q> = (1..=a.rows()).map(|k| leibniz_det(&a.leading_block(k))).collect();
        prop_assert_eq!(lpm, direct);
    }

    #[test]
    fn positive_definite_iff_gram_of_nonsingular(a in square_q(4)) {
        // AᵀA is positive definite exactly when A is nonsingular.
        let g = &a.transpose() * &a;
        prop_assert_eq!(g.is_positive_definite(), !a.determinant().is_zero());
        prop_assert_eq!(g.leading_principal_minor_signs().len(), a.rows());
        prop_assert!(g.leading_principal_minors().iter().all(|d| d.sign() != Sign::Negative));
    }
}
