//! K = L·D·U: reconstruction, triangular shapes, D_k = Δ_k / Δ_{k−1}, and
//! existence exactly when Δ_1..Δ_{n−1} ≠ 0.

use crate::common;

use common::*;
use proptest::prelude::*;
use rotorproof_field::{Field, Q};
use rotorproof_matrix::{Ldu, Matrix};

fn check_ldu<F: Field>(k: &Matrix<F>, f: &Ldu<F>) -> Result<(), TestCaseError> {
    let n = k.rows();
    prop_assert_eq!(f.reconstruct(), k.clone());
    prop_assert_eq!(
        &(f.l() * &f.d_matrix()) * f.u(),
        k.clone(),
        "plain product agrees"
    );
    prop_assert!(f.l().is_unit_lower_triangular());
    prop_assert!(f.u().is_unit_upper_triangular());
    prop_assert!(f.d_matrix().is_diagonal());
    prop_assert_eq!(f.d().len(), n);
    // D_k = Δ_k / Δ_{k−1}, with minors computed directly.
    let mut prev = F::one();
    for (i, dk) in f.d().iter().enumerate() {
        let delta = leibniz_det(&k.leading_block(i + 1));
        prop_assert_eq!(dk.clone() * prev.clone(), delta.clone());
        prev = delta;
    }
    Ok(())
}

fn leading_minors_nonzero<F: Field>(k: &Matrix<F>) -> bool {
    (1..k.rows()).all(|i| !leibniz_det(&k.leading_block(i)).is_zero())
}

#[test]
fn known_ldu() {
    let k = Matrix::from_rows(vec![vec![q(4), q(2)], vec![q(2), q(3)]]).unwrap();
    let f = k.ldu().unwrap();
    assert_eq!(f.d(), &[q(4), q(2)]);
    assert_eq!(f.l()[(1, 0)], Q::new(1, 2));
    assert_eq!(f.u()[(0, 1)], Q::new(1, 2));
    let (l, d, u) = f.clone().into_parts();
    assert_eq!((&l, &d, &u), (f.l(), &f.d().to_vec(), f.u()));
    // Δ_1 = 0 with n = 2: no unique LDU.
    assert!(
        Matrix::from_rows(vec![vec![q(0), q(1)], vec![q(1), q(0)]])
            .unwrap()
            .ldu()
            .is_none()
    );
    // Only Δ_n = 0: fine, D_n = 0.
    let s = Matrix::from_rows(vec![vec![q(1), q(2)], vec![q(2), q(4)]]).unwrap();
    assert_eq!(s.ldu().unwrap().d(), &[q(1), q(0)]);
    assert!(Matrix::<Q>::zeros(2, 3).ldu().is_none());
    assert_eq!(Matrix::<Q>::zeros(1, 1).ldu().unwrap().d(), &[q(0)]);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn ldu_q(k in square_q(5)) {
        match k.ldu() {
            Some(f) => check_ldu(&k, &f)?,
            None => prop_assert!(!leading_minors_nonzero(&k)),
        }
    }

    #[test]
    fn ldu_q23(k in square_q23(4)) {
        match k.ldu() {
            Some(f) => check_ldu(&k, &f)?,
            None => prop_assert!(!leading_minors_nonzero(&k)),
        }
    }

    /// A vanishing Δ_{j+1} with j + 1 < n must make ldu() fail.
    #[test]
    fn ldu_absent_when_an_inner_minor_vanishes(
        k in (2..=5usize).prop_flat_map(|n| (mat_q(n, n), 0..n - 1)).prop_map(|(mut a, j)| {
            if j == 0 {
                a[(0, 0)] = Q::zero();
            } else {
                for c in 0..=j {
                    a[(j, c)] = a[(0, c)].clone();
                }
            }
            a
        })
    ) {
        prop_assert!(k.ldu().is_none());
    }

    /// A singular K whose only vanishing leading minor is Δ_n still decomposes.
    #[test]
    fn ldu_of_singular_with_last_minor_zero(a in (2..=5usize).prop_flat_map(|n| mat_q(n, n))) {
        let n = a.rows();
        let mut k = a;
        for c in 0..n {
            k[(n - 1, c)] = k[(0, c)].clone() * q(2);
        }
        prop_assert!(k.determinant().is_zero());
        if leading_minors_nonzero(&k) {
            let f = k.ldu();
            prop_assert!(f.is_some());
            let f = f.unwrap();
            check_ldu(&k, &f)?;
            prop_assert!(f.d()[n - 1].is_zero());
        } else {
            prop_assert!(k.ldu().is_none());
        }
    }

    #[test]
    fn ldu_of_symmetric_has_u_equal_l_transpose(a in square_q(4)) {
        let k = &a.transpose() * &a + Matrix::identity(a.rows());
        let f = k.ldu();
        prop_assert!(f.is_some(), "AᵀA + I is positive definite");
        let f = f.unwrap();
        prop_assert_eq!(f.u(), &f.l().transpose());
        prop_assert!(f.d().iter().all(rotorproof_field::OrderedField::is_positive));
    }
}
