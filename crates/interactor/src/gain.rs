//! The high-frequency gain K_p: its leading principal minors, their sign
//! pattern, and the LDS decomposition K_p = L_s·D_s·S used by the adaptive
//! laws (Tao 2003; dissertation (7.42)–(7.43)).
//!
//! Construction (exact over any field once D_s is chosen). Let every Δ_k ≠ 0,
//! so K_p = L·D·U uniquely with L unit lower, U unit upper triangular and
//! D = diag(d_k), d_k = Δ_k/Δ_{k−1}. For any nonsingular diagonal
//! D_s = diag(σ_k) put D_+ = D_s⁻¹·D and
//!
//! ```text
//!   S   = Uᵀ·D_+·U                    (symmetric by construction)
//!   L_s = L·(D_s·U⁻ᵀ·D_s⁻¹)
//! ```
//!
//! Then L_s·D_s·S = L·D_s·U⁻ᵀ·Uᵀ·D_+·U = L·D·U = K_p. U⁻ᵀ is unit lower
//! triangular, conjugating it by a diagonal keeps it so, and a product of
//! unit lower triangular matrices is one: L_s is unit lower triangular. S is
//! congruent to D_+ (U is invertible), so by Sylvester's law of inertia S is
//! positive definite exactly when every d_k/σ_k > 0. The choice
//! σ_k = sign(d_k)·γ_k = sign(Δ_k/Δ_{k−1})·γ_k with γ_k > 0 — which is (7.43)
//! — makes d_k/σ_k = |d_k|/γ_k > 0, so S = Sᵀ > 0. (The dissertation allows
//! γ_k ≥ 0; γ_k = 0 would make D_s and hence K_p singular, so γ_k > 0 is
//! required.) Only the signs of D_s enter the adaptive laws, and those are
//! the sign changes along Δ_0 = 1, Δ_1, …, Δ_M.

use crate::LdsError;
use rotorproof_field::{Field, OrderedField, Sign};
use rotorproof_matrix::{Ldu, Matrix};

/// Δ_1..Δ_M of K_p.
pub fn leading_minors<F: Field>(kp: &Matrix<F>) -> Result<Vec<F>, LdsError> {
    if !kp.is_square() {
        return Err(LdsError::NotSquare {
            rows: kp.rows(),
            cols: kp.cols(),
        });
    }
    Ok(kp.leading_principal_minors())
}

/// (A4): every leading principal minor is nonzero (false for non-square K_p).
pub fn minors_nonzero<F: Field>(kp: &Matrix<F>) -> bool {
    leading_minors(kp).is_ok_and(|d| d.iter().all(|x| !x.is_zero()))
}

/// The signs of a list of exact reals as '+', '-', '0', e.g. "+---".
pub fn sign_pattern<F: OrderedField>(values: &[F]) -> String {
    values.iter().map(|x| x.sign().symbol()).collect()
}

/// K_p = L_s·D_s·S.
#[derive(Clone, Debug, PartialEq)]
pub struct Lds<F> {
    /// Unit lower triangular.
    pub ls: Matrix<F>,
    /// The diagonal of D_s.
    pub ds: Vec<F>,
    /// Symmetric; positive definite when D_s has the signs of d_k (see module docs).
    pub s: Matrix<F>,
}

impl<F: Field> Lds<F> {
    pub fn ds_matrix(&self) -> Matrix<F> {
        Matrix::diag(self.ds.clone())
    }

    /// L_s·D_s·S, which equals K_p exactly.
    pub fn reconstruct(&self) -> Matrix<F> {
        &(&self.ls * &self.ds_matrix()) * &self.s
    }
}

impl<F: OrderedField> Lds<F> {
    /// The signs of D_s, i.e. of Δ_k/Δ_{k−1}: what the adaptive laws use.
    pub fn ds_signs(&self) -> Vec<Sign> {
        self.ds.iter().map(F::sign).collect()
    }
}

/// The LDS decomposition with a prescribed nonsingular diagonal D_s, over any
/// field (e.g. symbolically, with the signs D_s known from the design). S is
/// always symmetric; it is positive definite iff d_k/σ_k > 0 for every k,
/// which over an ordered field [`lds`] guarantees.
pub fn lds_with_scale<F: Field>(kp: &Matrix<F>, ds: &[F]) -> Result<Lds<F>, LdsError> {
    let n = kp.rows();
    if !kp.is_square() {
        return Err(LdsError::NotSquare {
            rows: n,
            cols: kp.cols(),
        });
    }
    if ds.len() != n {
        return Err(LdsError::WrongLength {
            expected: n,
            found: ds.len(),
        });
    }
    let inv_ds: Vec<F> = ds
        .iter()
        .enumerate()
        .map(|(k, x)| x.inv().ok_or(LdsError::ZeroScale { k: k + 1 }))
        .collect::<Result<_, _>>()?;
    let (l, d, u) = ldu_all_minors_nonzero(kp)?.into_parts();
    let d_plus: Vec<F> = d
        .iter()
        .zip(&inv_ds)
        .map(|(dk, ik)| dk.mul_ref(ik))
        .collect();
    let s = &(&u.transpose() * &Matrix::diag(d_plus)) * &u;
    let w = unit_lower_inverse(&u.transpose());
    let conj = Matrix::from_fn(n, n, |i, j| ds[i].mul_ref(&w[(i, j)]).mul_ref(&inv_ds[j]));
    Ok(Lds {
        ls: &l * &conj,
        ds: ds.to_vec(),
        s,
    })
}

/// The LDS decomposition of (7.43): D_s = diag(sign(Δ_k/Δ_{k−1})·γ_k) with
/// every γ_k > 0, so S = Sᵀ > 0.
pub fn lds<F: OrderedField>(kp: &Matrix<F>, gammas: &[F]) -> Result<Lds<F>, LdsError> {
    if !kp.is_square() {
        return Err(LdsError::NotSquare {
            rows: kp.rows(),
            cols: kp.cols(),
        });
    }
    if gammas.len() != kp.rows() {
        return Err(LdsError::WrongLength {
            expected: kp.rows(),
            found: gammas.len(),
        });
    }
    if let Some(k) = gammas.iter().position(|g| !g.is_positive()) {
        return Err(LdsError::NonPositiveGamma { k: k + 1 });
    }
    let ldu = ldu_all_minors_nonzero(kp)?;
    let ds: Vec<F> = ldu
        .d()
        .iter()
        .zip(gammas)
        .map(|(dk, g)| {
            if dk.is_negative() {
                -g.clone()
            } else {
                g.clone()
            }
        })
        .collect();
    lds_with_scale(kp, &ds)
}

/// K_p = L·D·U, requiring every Δ_k ≠ 0 (including Δ_M,
/// which the matrix crate's `ldu` allows to vanish).
fn ldu_all_minors_nonzero<F: Field>(kp: &Matrix<F>) -> Result<Ldu<F>, LdsError> {
    let minors = kp.leading_principal_minors();
    if let Some(k) = minors.iter().position(F::is_zero) {
        return Err(LdsError::ZeroMinor { k: k + 1 });
    }
    // With every Δ_k ≠ 0 the factorisation exists.
    kp.ldu().ok_or(LdsError::ZeroMinor { k: 1 })
}

/// The inverse of a unit lower triangular matrix by forward substitution
/// (it always exists, so no failure path).
fn unit_lower_inverse<F: Field>(x: &Matrix<F>) -> Matrix<F> {
    let n = x.rows();
    let mut y = Matrix::identity(n);
    for i in 0..n {
        for j in 0..i {
            let acc = (j..i).fold(F::zero(), |acc, k| {
                acc.add_ref(&x[(i, k)].mul_ref(&y[(k, j)]))
            });
            y[(i, j)] = -acc;
        }
    }
    y
}
